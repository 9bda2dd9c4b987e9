// Milliseconds since a time of the steady clock: what the scan, the analysis jobs and the
// drawer measure their time slices and frames with (internal, not installed).
#pragma once

#include <chrono>

namespace stripview {

using SteadyClock = std::chrono::steady_clock;

inline double msSince(SteadyClock::time_point t0) {
    return std::chrono::duration<double, std::milli>(SteadyClock::now() - t0).count();
}

}  // namespace stripview
