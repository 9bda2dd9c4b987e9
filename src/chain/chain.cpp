#include "chain/chain.hpp"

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

}  // namespace stripview
