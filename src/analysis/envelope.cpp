#include "analysis/envelope.hpp"

#include <algorithm>
#include <cmath>

#include "chain/results_file.hpp"

namespace stripview {

std::vector<size_t> framesInWindow(const ChainInfo& info, const TimeWindow& window) {
    std::vector<size_t> frames;
    for (size_t k = 0; k < info.frameCount(); ++k)
        if (window.contains(info.frameTimes[k])) frames.push_back(k);
    return frames;
}

double EnvelopeResult::value(size_t plate, Envelope e) const {
    switch (e) {
        case Envelope::Min: return min.at(plate);
        case Envelope::Range: return max.at(plate) - min.at(plate);
        case Envelope::Max:
        case Envelope::None: break;
    }
    return max.at(plate);
}

WorstPlate worstPlate(const EnvelopeResult& e, const ChainInfo& info) {
    WorstPlate w;
    double worst = -1;
    for (size_t i = 0; i < e.max.size(); ++i) {
        if (std::isnan(e.max[i])) continue;
        // Ties go to the lower plate index and, within a plate, to the max.
        for (const auto& [v, frame] : {std::pair<double, uint32_t>{e.max[i], e.maxFrame[i]}, {e.min[i], e.minFrame[i]}})
            if (std::abs(v) > worst) {
                worst = std::abs(v);
                w = {true, i, frame, v, info.frameTimes.at(frame)};
            }
    }
    return w;
}

void applyEnvelope(std::vector<StripState>& states, const EnvelopeResult& e, Envelope which) {
    for (size_t i = 0; i < states.size() && i < e.max.size(); ++i) setField(states[i], constantHermite(e.value(i, which)));
}

bool envelopeRange(const EnvelopeResult& e, Envelope which, double& lo, double& hi) {
    lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < e.max.size(); ++i) {
        const double v = e.value(i, which);
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    return lo <= hi;
}

EnvelopePass::EnvelopePass(const ChainInfo& info, std::vector<QuantitySpec> quantities) : info_(info) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (QuantitySpec& q : quantities) {
        q.envelope = Envelope::None;
        EnvelopeResult r;
        r.quantity = q;
        r.max.assign(info.plateCount(), nan);
        r.min.assign(info.plateCount(), nan);
        r.maxFrame.assign(info.plateCount(), 0);
        r.minFrame.assign(info.plateCount(), 0);
        results_.push_back(std::move(r));
        fields_.push_back(q.field);
    }
    std::sort(fields_.begin(), fields_.end());
    fields_.erase(std::unique(fields_.begin(), fields_.end()), fields_.end());
}

void EnvelopePass::add(size_t frame, size_t field, const std::vector<StripState>& states) {
    const size_t plates = std::min(states.size(), info_.plateCount());
    std::vector<char> drawable(plates);
    for (size_t i = 0; i < plates; ++i) drawable[i] = isDrawable(states[i]);
    for (EnvelopeResult& r : results_) {
        if (r.quantity.field != field) continue;
        ++r.frames;
        for (size_t i = 0; i < plates; ++i) {
            if (!drawable[i]) continue;
            const HermiteValues h = plateHermite(info_, i, states[i], r.quantity);
            double lo = 0, hi = 0;
            hermiteRange(h, lo, hi);
            // plateValue is the extreme of larger magnitude: lo or hi, unless they tie (then
            // plateValue's own order decides). One pass over the candidates, not two.
            const double v = std::abs(hi) > std::abs(lo) ? hi : std::abs(lo) > std::abs(hi) ? lo : plateValue(h);
            if (!std::isfinite(v)) continue;
            // NaN compares false: the first valid value always enters.
            if (!(v <= r.max[i])) r.max[i] = v, r.maxFrame[i] = uint32_t(frame);
            if (!(v >= r.min[i])) r.min[i] = v, r.minFrame[i] = uint32_t(frame);
            if (!(lo >= r.globalMin)) r.globalMin = lo;
            if (!(hi <= r.globalMax)) r.globalMax = hi;
        }
    }
}

std::vector<EnvelopeResult> EnvelopePass::results(bool complete) const {
    std::vector<EnvelopeResult> out = results_;
    for (EnvelopeResult& r : out) r.complete = complete;
    return out;
}

std::vector<EnvelopeResult> computeEnvelopes(FrameSource& source, const std::vector<QuantitySpec>& quantities,
                                             const TimeWindow& window, const PassProgress& progress) {
    const ChainInfo& info = source.info();
    EnvelopePass pass(info, quantities);
    const std::vector<size_t> frames = framesInWindow(info, window);
    std::vector<StripState> states;
    for (size_t n = 0; n < frames.size(); ++n) {
        for (size_t field : pass.fields()) {
            source.readFrame(frames[n], states, field);
            pass.add(frames[n], field, states);
        }
        if (progress && !progress(n + 1, frames.size())) return pass.results(n + 1 == frames.size());
    }
    return pass.results(true);
}

EnvelopeResult computeEnvelope(FrameSource& source, const QuantitySpec& quantity, const TimeWindow& window,
                               const PassProgress& progress) {
    return computeEnvelopes(source, {quantity}, window, progress).front();
}

}  // namespace stripview
