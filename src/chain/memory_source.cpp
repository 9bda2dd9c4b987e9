#include "chain/memory_source.hpp"

#include <stdexcept>
#include <string>

namespace stripview {

MemorySource::MemorySource(ChainInfo info, std::vector<StripState> states)
    : info_(std::move(info)), states_(std::move(states)) {
    if (states_.size() != info_.frameCount() * info_.plateCount())
        throw std::invalid_argument("MemorySource: " + std::to_string(states_.size()) + " states for " +
                                    std::to_string(info_.frameCount()) + " frames of " +
                                    std::to_string(info_.plateCount()) + " plates");
}

void MemorySource::readPlates(size_t k, size_t field, std::vector<StripState>& out) {
    if (k >= info_.frameCount())
        throw std::out_of_range("MemorySource: frame " + std::to_string(k) + " of " +
                                std::to_string(info_.frameCount()));
    if (field >= info_.fieldCount())
        throw std::out_of_range(std::string("MemorySource") + ": field " + std::to_string(field) + " of " +
                                std::to_string(info_.fieldCount()));
    const StripState* f = frame(k);
    out.assign(f, f + info_.plateCount());
}

}  // namespace stripview
