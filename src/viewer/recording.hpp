// A video of the viewer: which time (and, for the zoom sweep, which zoom) each frame shows,
// and the frames themselves, drawn offscreen one by one at the video's size so the result is
// frame-exact however slow the GL is. `stripview video`, the native viewer's record key and
// the web page's "Record video" all go through here; the encoding is theirs (FFmpeg natively,
// src/video/; WebCodecs in the browser).
//
// How to use (a Viewer with a chain open):
//   VideoPlan plan;                            // from, to (s), speed, fps; or a zoom sweep
//   plan.from = 0; plan.to = 2; plan.fps = 30;
//   checkVideoPlan(plan, viewer.info());       // InputError for a bad plan
//   VideoRecorder rec(viewer, plan, 1280, 720, true);   // true: legend and chain map as set
//   for (int i = 0; i < rec.frameCount(); ++i) encoder.addFrame(rec.frame(i));
//   // a streamed file: while (!rec.ready(i)) waitForItsBytes(); before rec.frame(i)
//   // ~VideoRecorder puts the viewer's settings back as they were
//
// Frame i of a time plan shows t = from + i * speed / fps, for round((to - from) / speed * fps)
// frames: the video lasts (to - from) / speed seconds, exactly frameCount / fps. The sweep holds
// the time and zooms from 0 to sweepZoom and back, z_i = K (1 - cos(2 pi i / N)) / 2 over
// N = round(sweepSeconds * fps) frames: frame 0 is zoom 0, the rigid placement of every plate.
// The camera is the viewer's: as set (a state's cam, a preset view fitted at the first frame
// drawn), moving with a plate when the settings track one.
#pragma once

#include <memory>

#include "image/image.hpp"
#include "render/render_target.hpp"
#include "viewer/viewer.hpp"

namespace stripview {

struct VideoPlan {
    double from = 0, to = 0;  // s of simulation time
    double speed = 1;         // simulation seconds per video second
    int fps = 30;
    bool sweep = false;       // the zoom sweep: time held at `from`
    double sweepZoom = 100;   // K
    double sweepSeconds = 2;  // of video
};

// Throws InputError naming the option: from/to outside the chain's times or not increasing,
// speed not > 0, fps outside 1..240, a sweep's K outside 0..1e6 or duration outside (0, 3600],
// more than 100000 frames.
void checkVideoPlan(const VideoPlan& plan, const ChainInfo& info);

int videoFrameCount(const VideoPlan& plan);

struct VideoFrameAt {
    double time = 0;
    double zoom = -1;  // the sweep's zoom; < 0: the settings' zoom
};
VideoFrameAt videoFrameAt(const VideoPlan& plan, int frame);

class VideoRecorder {
public:
    VideoRecorder(Viewer& viewer, const VideoPlan& plan, int width, int height, bool legend);
    ~VideoRecorder();  // the viewer's settings as they were (time, zoom, camera)
    VideoRecorder(const VideoRecorder&) = delete;
    VideoRecorder& operator=(const VideoRecorder&) = delete;

    int frameCount() const { return videoFrameCount(plan_); }
    // Whether frame i can be drawn now: the chain's frames at its time are ready (always, but
    // for a streamed file: then they are asked for; ask again after Viewer::dataArrived).
    bool ready(int i);
    // Frame i, drawn now (top-down RGBA, width x height). Throws std::logic_error when it is
    // not ready (ask ready(i) first), std::runtime_error when it cannot be read or drawn.
    Image frame(int i);

private:
    Viewer& viewer_;
    VideoPlan plan_;
    int width_, height_;
    bool legend_;
    std::string saved_;
    bool playing_;
};

}  // namespace stripview
