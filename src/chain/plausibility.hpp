// Plausibility checks of a run: honest mistakes that every reader accepts, because each
// number is valid on its own, but that no real chain gives (docs/limits.md, "Plausibility"):
//   - a strain L/l - 1 beyond ±kPlausibleStrain: positions in mm with the plate types in m
//     (strain ~999), the pitch in mm (~-0.999), position columns mislabelled (anything else);
//   - a chord longer than the plate type's whole outline (its `length`);
//   - a field that is 0 everywhere, of a run of several (its columns missing in a CSV; a run
//     of one field of zeros is a run without a field);
//   - a body orientation whose length is off 1 by more than kPlausibleQuaternionError (the
//     readers normalise it; a .svr that stripview wrote holds unit ones);
//   - declared body types but no bodies (the body table missing), or a declared body field
//     that is 0 everywhere.
// Plates that are not drawable (NaN, beyond the bounds) are left to their own warning.
// Each finding is one line with a count and the first frame and plate (or field). `info` runs
// the pass over every frame; other commands over the first (openedRunWarnings); `info
// --strict` makes the findings errors (exit 2).
//
//   PlausibilityPass p(info);
//   for each frame k, field c: p.addPlates(k, c, states);  and  p.addBodies(k, poses);
//   for (const std::string& line : p.findings()) warn(path + ": " + line);
#pragma once

#include <string>
#include <vector>

#include "chain/chain.hpp"

namespace stripview {

// The strain beyond which a plate is implausible: steel plates yield near 0.2 %; 5 % leaves
// room for any real run, and is 50 times a zoomed picture's largest.
constexpr double kPlausibleStrain = 0.05;
// How far from 1 a body orientation's length may be: a quaternion written with 6 digits is
// within 1e-5; more is a quaternion of another convention or of the wrong columns.
constexpr double kPlausibleQuaternionError = 1e-4;

class PlausibilityPass {
public:
    explicit PlausibilityPass(const ChainInfo& info);
    // Frame `frame` of field `field` (the kinematics are read from field 0's).
    void addPlates(size_t frame, size_t field, const std::vector<StripState>& states);
    void addBodies(size_t frame, const std::vector<BodyPose>& poses);
    // One line per finding, in the order above; empty when the run is plausible. The field and
    // body checks speak of "everywhere": they hold for the frames added.
    std::vector<std::string> findings() const;

private:
    struct Count {
        size_t n = 0, frame = 0, index = 0;
        double value = 0;  // of the first
        void add(size_t k, size_t i, double v) {
            if (n++ == 0) frame = k, index = i, value = v;
        }
    };
    const ChainInfo& info_;
    size_t plateFrames_ = 0, framesAdded_ = 0;
    Count strain_, tooLong_, notUnit_;
    size_t strainNear1000_ = 0, strainNearMinus1_ = 0;  // of strain_.n
    std::vector<uint8_t> fieldNonZero_;
    bool bodyFieldNonZero_ = false;
};

// The findings of a run's first frame: what opening a run checks (`info` checks every frame).
// Nothing for a run without frames or whose first frame is not read yet (a stream).
std::vector<std::string> firstFrameFindings(FrameSource& source);

}  // namespace stripview
