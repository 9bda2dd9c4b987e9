// A FrameSource over states held in memory: what the CSV reader produces, and what tests
// build by hand.
//
//   MemorySource src(info, states);   // states: frameCount() * plateCount(), frame after frame
//   src.readFrame(k, out);            // a copy of frame k
#pragma once

#include <vector>

#include "chain/chain.hpp"

namespace stripview {

class MemorySource final : public FrameSource {
public:
    // Throws std::invalid_argument when states.size() != frameCount() * plateCount().
    // The ChainInfo itself is taken as is (validateChainInfo checks it).
    MemorySource(ChainInfo info, std::vector<StripState> states);

    const ChainInfo& info() const override { return info_; }
    // Throws std::out_of_range for frame >= frameCount().
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override;

    // Frame k without a copy: plateCount() states.
    const StripState* frame(size_t k) const { return states_.data() + k * info_.plateCount(); }

private:
    ChainInfo info_;
    std::vector<StripState> states_;
};

}  // namespace stripview
