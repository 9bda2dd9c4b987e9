// Envelopes over a run: per plate the largest and smallest value of a quantity over all frames
// (or a time window), their range, the global range of the quantity, and the worst plate.
// One streamed pass: each frame is read once per field the quantities need, never kept.
//
// How to use:
//   QuantitySpec strain = parseQuantitySpec(info, "strain");
//   EnvelopeResult e = computeEnvelope(source, strain);          // every frame
//   double m = e.value(560, Envelope::Max);                      // plate 560's max strain
//   WorstPlate w = worstPlate(e, info);                          // largest |value|, frame, time
//
//   // Several quantities, a window, progress and cancellation (the browser calls this per slice):
//   auto all = computeEnvelopes(source, {strain, stress}, {0.1, 0.3},
//                               [](size_t done, size_t total) { return !cancelled; });
//   if (!all.front().complete) ...;                              // stopped: partial, say so
//
//   // Or feed frames you already read (`stripview info` reads every field anyway; a browser
//   // reading File.slice by slice feeds each frame when it arrives):
//   EnvelopePass pass(info, {strain, stress});
//   pass.add(k, field, states);                                  // the quantities of that field
//   std::vector<EnvelopeResult> r = pass.results();
//
// A plate's value in a frame is its one number of chain/quantity_spec.hpp (plateQuantity: the
// signed peak along the plate). Plates that are not drawable in a frame (NaN, beyond the
// bounds: results_file.hpp's isDrawable) are left out of that frame, as the renderer skips
// them; a plate never valid has NaN max and min. The global range is over every vertex
// (hermiteRange: the Hermite curve between the ends), what a global colour range of the
// quantity needs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "chain/chain.hpp"
#include "chain/quantity_spec.hpp"

namespace stripview {

// Frames whose time t has from <= t <= to. The default: every frame.
struct TimeWindow {
    double from = -std::numeric_limits<double>::infinity();
    double to = std::numeric_limits<double>::infinity();
    bool contains(double t) const { return t >= from && t <= to; }
};

// The frame indices of `info` inside the window, in order (empty when none).
std::vector<size_t> framesInWindow(const ChainInfo& info, const TimeWindow& window);

// Called after each frame: frames done and total; return false to stop the pass there.
using PassProgress = std::function<bool(size_t done, size_t total)>;

struct EnvelopeResult {
    QuantitySpec quantity;             // its envelope member is ignored
    std::vector<double> max, min;      // per plate; NaN where the plate was never valid
    std::vector<uint32_t> maxFrame, minFrame;  // the frame of each
    double globalMin = std::numeric_limits<double>::quiet_NaN();
    double globalMax = std::numeric_limits<double>::quiet_NaN();
    size_t frames = 0;                 // frames taken
    bool complete = true;              // false: the progress callback stopped the pass
    // max, min or max - min of plate `plate` (Envelope::None: max).
    double value(size_t plate, Envelope e) const;
};

// The plate with the largest |value| over the run (its max or its min, whichever is larger
// in magnitude), with the value's sign, frame and time. found is false when no plate was valid.
struct WorstPlate {
    bool found = false;
    size_t plate = 0, frame = 0;
    double value = 0, time = 0;
};
WorstPlate worstPlate(const EnvelopeResult& e, const ChainInfo& info);

// Colouring by an envelope (`--color-by max:strain`): every plate drawn in one colour, its
// envelope value (core/quantity.hpp constantHermite through setField), over the colour range
// of those values. A plate never valid keeps NaN: the renderer skips it like a NaN plate.
void applyEnvelope(std::vector<StripState>& states, const EnvelopeResult& e, Envelope which);
// The smallest and largest envelope value over the plates (false when no plate is valid).
bool envelopeRange(const EnvelopeResult& e, Envelope which, double& lo, double& hi);

// The accumulator of one pass: give it each frame's states once per field it needs.
class EnvelopePass {
public:
    EnvelopePass(const ChainInfo& info, std::vector<QuantitySpec> quantities);
    // The distinct fields the quantities read (QuantitySpec::field), ascending.
    const std::vector<size_t>& fields() const { return fields_; }
    // Adds frame `frame`'s states read with field `field` to every quantity of that field.
    void add(size_t frame, size_t field, const std::vector<StripState>& states);
    // After the last frame: complete says whether every frame meant was added.
    std::vector<EnvelopeResult> results(bool complete = true) const;

private:
    const ChainInfo& info_;
    std::vector<EnvelopeResult> results_;
    std::vector<size_t> fields_;
};

// Reads every frame of the window once per needed field and returns one result per quantity,
// in the order given. progress (optional) after each frame; returning false stops the pass
// and the results say complete = false.
std::vector<EnvelopeResult> computeEnvelopes(FrameSource& source, const std::vector<QuantitySpec>& quantities,
                                             const TimeWindow& window = {}, const PassProgress& progress = {});
EnvelopeResult computeEnvelope(FrameSource& source, const QuantitySpec& quantity, const TimeWindow& window = {},
                               const PassProgress& progress = {});

}  // namespace stripview
