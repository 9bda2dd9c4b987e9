// A video file from a Viewer: the recorder's frames (viewer/recording.hpp) through the FFmpeg
// encoder (video/video_encoder.hpp), all or nothing on disk. What `stripview video` and the
// native viewer's record key both call.
#pragma once

#include <functional>
#include <string>

#include "video/video_encoder.hpp"
#include "viewer/recording.hpp"

namespace stripview::app {

struct VideoOutput {
    std::string path;  // .mp4 | .webm | .gif
    VideoParams params;  // size, fps (plan.fps wins), crf
    bool legend = true;
    // After each frame (done, total), and (verbose) the frame's time, zoom and camera.
    std::function<void(int done, int total)> progress;
    std::function<void(int frame, const VideoFrameAt& at, const Camera& camera)> drawn;
};

// Throws InputError (plan, size, extension), OutputError, VideoError, GL errors; on any of
// them (and on Ctrl-C) the output is not there.
void writeVideo(Viewer& viewer, const VideoPlan& plan, const VideoOutput& out);

// "stripview video: frame 12/60" on a terminal (standard error), cleared by clear().
struct FrameProgress {
    const char* what;
    bool on;
    int shown = -1;
    explicit FrameProgress(const char* what);
    void operator()(int done, int total);
    void clear();
};

}  // namespace stripview::app
