#include "viewer/playback.hpp"

#include <algorithm>
#include <cmath>

namespace stripview {

namespace {

// Frame times a hair apart from `time` count as that frame (times read back from text).
double tolerance(const std::vector<double>& t) { return 1e-9 * std::max(1.0, std::abs(t.back() - t.front())); }

}  // namespace

double nextFrameTime(const std::vector<double>& t, double time) {
    const auto it = std::upper_bound(t.begin(), t.end(), time + tolerance(t));
    return it == t.end() ? t.back() : *it;
}

double previousFrameTime(const std::vector<double>& t, double time) {
    const auto it = std::lower_bound(t.begin(), t.end(), time - tolerance(t));
    return it == t.begin() ? t.front() : *(it - 1);
}

size_t frameAtOrAfter(const std::vector<double>& t, double time) {
    const auto it = std::lower_bound(t.begin(), t.end(), time - tolerance(t));
    return std::min(size_t(it - t.begin()), t.size() - 1);
}

PlaybackStep advancePlayback(const std::vector<double>& t, double time, double wallSeconds, double speed, bool loop) {
    PlaybackStep s;
    s.time = time + std::clamp(wallSeconds, 0.0, kMaxTickSeconds) * speed;
    if (s.time <= t.back()) return s;
    const double span = t.back() - t.front();
    if (loop && span > 0) {
        s.time = t.front() + std::fmod(s.time - t.front(), span);
    } else {
        s.time = t.back();
        s.stopped = true;
    }
    return s;
}

}  // namespace stripview
