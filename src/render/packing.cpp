#include "render/packing.hpp"

#include <algorithm>
#include <iterator>

namespace stripview {

int stripsPerBatch(int maxVertexUniformVectors, int cap) {
    return std::clamp((maxVertexUniformVectors - kGlobalVertexUniformRows) / kRowsPerStrip, 1, cap);
}

void packStrip(const StripFrame<double>& f, const glm::dvec3& origin, uint32_t pickId, float* out) {
    const glm::dvec3 M = f.M - origin;
    const float rows[kFloatsPerStrip] = {
        float(M.x),         float(M.y),         float(M.z),         float(f.chord.L),
        float(f.chord.tau.x), float(f.chord.tau.y), float(f.chord.tau.z), float(f.phi0),
        float(f.dphi),      float(f.du0),       float(f.du1),       float(pickId),
        float(f.f0),        float(f.g0),        float(f.f1),        float(f.g1),
    };
    std::copy(std::begin(rows), std::end(rows), out);
}

int bodiesPerBatch(int maxVertexUniformVectors, int cap) {
    return std::clamp((maxVertexUniformVectors - kGlobalBodyUniformRows) / kRowsPerBody, 1, cap);
}

void packBody(const BodyPose& pose, const glm::dvec3& origin, uint32_t pickId, float* out) {
    const glm::dvec3 p = pose.position - origin;
    const glm::dquat& q = pose.orientation;
    const float rows[kFloatsPerBody] = {
        float(p.x), float(p.y), float(p.z), float(pose.field),
        float(q.x), float(q.y), float(q.z), float(q.w),
        float(pickId), 0.0f, 0.0f, 0.0f,
    };
    std::copy(std::begin(rows), std::end(rows), out);
}

}  // namespace stripview
