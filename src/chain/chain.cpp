#include "chain/chain.hpp"

namespace stripview {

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
