#include "chain/chain.hpp"

#include <stdexcept>
#include <string>

namespace stripview {

ChainInfo platesOnly(ChainInfo info) {
    info.fields.resize(1);
    info.bodyTypes.clear();
    info.bodyType.clear();
    info.bodiesHaveField = false;
    info.bodyField = FieldInfo{"", ""};
    return info;
}

const char* bodyKindName(BodyKind kind) {
    switch (kind) {
        case BodyKind::Pin: return "pin";
        case BodyKind::Sheave: return "sheave";
        case BodyKind::Mesh: return "mesh";
    }
    return nullptr;
}

void FrameSource::readBodies(size_t, std::vector<BodyPose>& out) { out.clear(); }

void FrameSource::notReady(size_t frame) const {
    throw std::logic_error("frame " + std::to_string(frame) + " read before it is ready (ask frameReady first)");
}

void FrameSource::readSelected(size_t frame, size_t field, const std::vector<size_t>& plates,
                               std::vector<StripState>& out) {
    std::vector<StripState> all;
    readPlates(frame, field, all);
    out.resize(plates.size());
    for (size_t j = 0; j < plates.size(); ++j) {
        if (plates[j] >= all.size())
            throw std::out_of_range("plate " + std::to_string(plates[j]) + " of " + std::to_string(all.size()));
        out[j] = all[plates[j]];
    }
}

}  // namespace stripview
