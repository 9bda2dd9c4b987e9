#include "viewer/recording.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "io/json_input.hpp"
#include "io/number_format.hpp"

namespace stripview {

namespace {

constexpr int kMaxVideoFrames = 100000;  // an hour at 30 fps is 108000: bounded, still long

std::string num(double v) { return exactNumber(v); }

}  // namespace

int videoFrameCount(const VideoPlan& p) {
    const double seconds = p.sweep ? p.sweepSeconds : (p.to - p.from) / p.speed;
    return std::max(p.sweep ? 2 : 1, int(std::lround(seconds * p.fps)));
}

void checkVideoPlan(const VideoPlan& p, const ChainInfo& info) {
    const double t0 = info.frameTimes.front(), t1 = info.frameTimes.back();
    if (!(p.fps >= 1 && p.fps <= 240)) throw InputError("--fps: expected 1..240, got " + std::to_string(p.fps));
    const char* held = p.sweep ? "--time: " : "--from: ";  // the sweep holds --time (or --frame)'s time
    if (!(p.from >= t0 && p.from <= t1))
        throw InputError(held + num(p.from) + " s is outside the chain's times " + num(t0) + " .. " + num(t1));
    if (p.sweep) {
        if (!(p.sweepZoom >= 0 && p.sweepZoom <= 1e6))
            throw InputError("--sweep-zoom: expected 0:K with K in 0..1e6, got " + num(p.sweepZoom));
        if (!(p.sweepSeconds > 0 && p.sweepSeconds <= 3600))
            throw InputError("--duration: expected 0 < s <= 3600, got " + num(p.sweepSeconds));
    } else {
        if (!(p.to >= t0 && p.to <= t1))
            throw InputError("--to: " + num(p.to) + " s is outside the chain's times " + num(t0) + " .. " + num(t1));
        if (!(p.to > p.from)) throw InputError("--to: must be after --from (" + num(p.from) + " s), got " + num(p.to));
        if (!(p.speed > 0 && std::isfinite(p.speed))) throw InputError("--speed: expected > 0, got " + num(p.speed));
    }
    const double seconds = p.sweep ? p.sweepSeconds : (p.to - p.from) / p.speed;
    if (seconds * p.fps > kMaxVideoFrames)
        throw InputError(std::string(p.sweep ? "--duration: " : "--speed: ") + num(seconds) + " s of video at " + std::to_string(p.fps) + " fps is more than " +
                         std::to_string(kMaxVideoFrames) + " frames");
}

VideoFrameAt videoFrameAt(const VideoPlan& p, int i) {
    VideoFrameAt f;
    if (p.sweep) {
        const double kPi = 3.14159265358979323846;
        f.time = p.from;
        f.zoom = p.sweepZoom * 0.5 * (1 - std::cos(2 * kPi * double(i) / double(videoFrameCount(p))));
        if (i == 0) f.zoom = 0;  // exactly
    } else {
        f.time = std::min(p.to, p.from + double(i) * p.speed / double(p.fps));
    }
    return f;
}

VideoRecorder::VideoRecorder(Viewer& viewer, const VideoPlan& plan, int width, int height, bool legend)
    : viewer_(viewer), plan_(plan), width_(width), height_(height), legend_(legend), saved_(viewer.state()),
      playing_(viewer.status().playing) {
    checkVideoPlan(plan_, viewer_.info());
    if (playing_) viewer_.command(Command::Pause);
}

VideoRecorder::~VideoRecorder() {
    viewer_.setState(saved_);  // the same checked words: nothing is refused
    if (playing_) viewer_.command(Command::Play);
}

bool VideoRecorder::ready(int i) { return viewer_.readyAt(videoFrameAt(plan_, i).time); }

Image VideoRecorder::frame(int i) {
    const VideoFrameAt at = videoFrameAt(plan_, i);
    if (!viewer_.readyAt(at.time))
        throw std::logic_error("video: frame " + std::to_string(i) + " drawn before it is ready (ask ready(i))");
    viewer_.set("time", num(at.time));
    if (at.zoom >= 0) viewer_.set("zoom", num(at.zoom));
    // The still picture (what `render` draws), not a frame while moving: a video is looked at
    // frame by frame.
    Image image = viewer_.screenshot(width_, height_, false, legend_);
    const ViewerStatus st = viewer_.status();
    if (!st.error.empty()) throw std::runtime_error("video: " + st.error);
    return image;
}

}  // namespace stripview
