// One streamed pass over a whole run: every frame, every field and the body poses read once,
// checked, and what `stripview info` and `stripview study` report of it: the ranges of the
// kinematics and the fields, and the worst plate of strain and of each field (envelope.hpp's
// pass, fed the same frames). Nothing of a frame is kept.
//
// How to use:
//   std::unique_ptr<FrameSource> source = openResults(path);
//   RunSummary m = summarizeRun(path, *source, [](size_t done, size_t total) { return true; });
//   m.strain.hi;                                      // largest L/pitch - 1, m.strain.hiPlate
//   WorstPlate w = worstPlate(m.envelopes[1], source->info());   // field 0's worst plate
//   m.findings;                                       // chain/plausibility.hpp, one line each
//   // more from the same pass (a study's chain map): each frame's states as each field reads them
//   summarizeRun(path, *source, {}, [&](size_t frame, size_t field, const std::vector<StripState>& s) { ... });
//
// A plate whose state is NaN or Inf, or a bad body pose, is a FormatError naming the file
// (`name`), the frame and the plate.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "analysis/envelope.hpp"
#include "chain/chain.hpp"
#include "chain/quantity_spec.hpp"

namespace stripview {

// Minimum and maximum of one quantity and where they are (frame, plate or body).
struct ValueRange {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    size_t loFrame = 0, loPlate = 0, hiFrame = 0, hiPlate = 0;
    void add(double v, size_t frame, size_t plate) {
        if (v < lo) lo = v, loFrame = frame, loPlate = plate;
        if (v > hi) hi = v, hiFrame = frame, hiPlate = plate;
    }
};

// Everything one streamed pass over the frames finds.
struct RunSummary {
    ValueRange box[3], strain, twist, du0, du1;  // box: of A and B per axis
    std::vector<ValueRange> f0, f1;              // per field: the values at the plates' ends
    ValueRange bodyBox[3], bodyField;
    std::vector<EnvelopeResult> envelopes;       // worstQuantities' order: strain, then each field
    std::vector<std::string> findings;           // chain/plausibility.hpp, over every frame
};

// What the summary names the worst plate of: strain, then every field in the file's order.
std::vector<QuantitySpec> worstQuantities(const ChainInfo& info);

// What else a pass does with the states it reads: frame k's, read with field `field` (checked).
using FrameHook = std::function<void(size_t frame, size_t field, const std::vector<StripState>& states)>;

// Reads every frame of `source` once (each field, then the body poses). progress (optional)
// after each frame; it cannot stop the pass (its return value is ignored). onFrame
// (optional) sees every read. Throws FormatError.
RunSummary summarizeRun(const std::string& name, FrameSource& source, const PassProgress& progress = {},
                        const FrameHook& onFrame = {});

}  // namespace stripview
