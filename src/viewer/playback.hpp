// Playback over a run's real frame times (which need not be uniform): stepping to the next or
// previous stored frame, and advancing the time by a wall-clock interval with loop or stop.
// Pure functions of the frame times, so every front end steps and plays the same way.
#pragma once

#include <cstddef>
#include <vector>

namespace stripview {

// A long gap between two ticks (a background tab, a debugger, a slow frame) advances the
// time by at most this many wall-clock seconds.
constexpr double kMaxTickSeconds = 0.25;

// The first stored frame time after `time` (the last one when there is none); `times` sorted.
double nextFrameTime(const std::vector<double>& times, double time);
// The last stored frame time before `time` (the first one when there is none).
double previousFrameTime(const std::vector<double>& times, double time);

// The stored frame at or after `time` (the last one past the end), for messages and status.
size_t frameAtOrAfter(const std::vector<double>& times, double time);

struct PlaybackStep {
    double time = 0;
    bool stopped = false;  // reached the end with loop off
};

// `time` advanced by min(wallSeconds, kMaxTickSeconds) * speed. Past the last frame it wraps
// round to the first (loop) or stops at the last.
PlaybackStep advancePlayback(const std::vector<double>& times, double time, double wallSeconds, double speed,
                             bool loop);

}  // namespace stripview
