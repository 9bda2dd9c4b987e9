#include "app/video_output.hpp"

#include <unistd.h>

#include <cstdio>

#include "io/json_input.hpp"
#include "render/camera.hpp"

namespace stripview::app {

void writeVideo(Viewer& viewer, const VideoPlan& plan, const VideoOutput& out) {
    if (!videoBuilt()) throw InputError(noVideoMessage());  // before any frame is drawn
    VideoParams params = out.params;
    params.fps = plan.fps;
    checkVideoPlan(plan, viewer.info());
    checkVideoParams(videoFormatOf(out.path), params);
    VideoRecorder recorder(viewer, plan, params.width, params.height, out.legend);
    VideoEncoder encoder(out.path, params);
    const int n = recorder.frameCount();
    for (int i = 0; i < n; ++i) {
        encoder.addFrame(recorder.frame(i));
        if (out.drawn) out.drawn(i, videoFrameAt(plan, i), viewer.viewCamera());
        if (out.progress) out.progress(i + 1, n);
    }
    encoder.finish();
}

FrameProgress::FrameProgress(const char* w) : what(w), on(::isatty(STDERR_FILENO) != 0) {}

void FrameProgress::operator()(int done, int total) {
    if (!on || done == shown) return;
    shown = done;
    std::fprintf(stderr, "\rstripview %s: frame %d/%d", what, done, total);
    std::fflush(stderr);
}

void FrameProgress::clear() {
    if (on && shown >= 0) std::fprintf(stderr, "\r%*s\r", 40, "");
    shown = -1;
}

}  // namespace stripview::app
