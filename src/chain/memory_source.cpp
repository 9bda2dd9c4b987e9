#include "chain/memory_source.hpp"

#include <stdexcept>
#include <string>

namespace stripview {

MemorySource::MemorySource(ChainInfo info, std::vector<StripState> states)
    : MemorySource(std::move(info), std::move(states), {}, {}) {}

MemorySource::MemorySource(ChainInfo info, std::vector<StripState> states, std::vector<glm::dvec4> fields,
                           std::vector<BodyPose> poses)
    : info_(std::move(info)), states_(std::move(states)), fields_(std::move(fields)), poses_(std::move(poses)) {
    const size_t frames = info_.frameCount(), plates = info_.plateCount();
    const size_t extra = info_.fieldCount() > 0 ? info_.fieldCount() - 1 : 0;
    if (states_.size() != frames * plates)
        throw std::invalid_argument("MemorySource: " + std::to_string(states_.size()) + " states for " +
                                    std::to_string(frames) + " frames of " + std::to_string(plates) + " plates");
    if (fields_.size() != extra * frames * plates)
        throw std::invalid_argument("MemorySource: " + std::to_string(fields_.size()) + " field values for " +
                                    std::to_string(extra) + " fields after the first, " + std::to_string(frames) +
                                    " frames of " + std::to_string(plates) + " plates");
    if (poses_.size() != frames * info_.bodyCount())
        throw std::invalid_argument("MemorySource: " + std::to_string(poses_.size()) + " body poses for " +
                                    std::to_string(frames) + " frames of " + std::to_string(info_.bodyCount()) +
                                    " bodies");
}

void MemorySource::readPlates(size_t k, size_t field, std::vector<StripState>& out) {
    if (k >= info_.frameCount())
        throw std::out_of_range("MemorySource: frame " + std::to_string(k) + " of " +
                                std::to_string(info_.frameCount()));
    if (field >= info_.fieldCount())
        throw std::out_of_range(std::string("MemorySource") + ": field " + std::to_string(field) + " of " +
                                std::to_string(info_.fieldCount()));
    const size_t plates = info_.plateCount();
    const StripState* f = frame(k);
    out.assign(f, f + plates);
    if (field == 0) return;
    const size_t extra = info_.fieldCount() - 1;
    const glm::dvec4* v = fields_.data() + k * plates * extra + (field - 1);
    for (size_t i = 0; i < plates; ++i, v += extra) {
        out[i].f0 = v->x;
        out[i].g0 = v->y;
        out[i].f1 = v->z;
        out[i].g1 = v->w;
    }
}

void MemorySource::readBodies(size_t k, std::vector<BodyPose>& out) {
    if (k >= info_.frameCount())
        throw std::out_of_range("MemorySource: frame " + std::to_string(k) + " of " +
                                std::to_string(info_.frameCount()));
    const size_t n = info_.bodyCount();
    out.assign(poses_.begin() + k * n, poses_.begin() + (k + 1) * n);
}

}  // namespace stripview
