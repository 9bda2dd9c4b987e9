#include "chain/chain.hpp"

namespace stripview {

void FrameSource::readBodies(size_t, std::vector<BodyPose>& out) { out.clear(); }

}  // namespace stripview
