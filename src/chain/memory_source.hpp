// A FrameSource over states held in memory: what the CSV reader produces, and what tests
// build by hand.
//
//   MemorySource src(info, states);   // states: frameCount() * plateCount(), frame after frame
//   src.readFrame(k, out);            // a copy of frame k
//
//   // Several fields and rigid bodies (info.fields, info.bodyType set):
//   MemorySource src(info, states, fields, poses);
//   src.readFrame(k, out, 2);         // frame k, f0 g0 f1 g1 of field 2
//   src.readBodyPoses(k, bodies);     // frame k's poses
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "chain/chain.hpp"

namespace stripview {

class MemorySource final : public FrameSource {
public:
    // Throws std::invalid_argument when states.size() != frameCount() * plateCount().
    // The ChainInfo itself is taken as is (validateChainInfo checks it).
    MemorySource(ChainInfo info, std::vector<StripState> states);
    // Field 0 is the states' own f0 g0 f1 g1; `fields` holds fields 1 .. fieldCount() - 1 as
    // (f0, g0, f1, g1), frame after frame, plate after plate, field after field (the CSV
    // row's order): frameCount() * plateCount() * (fieldCount() - 1) of them. `poses`: frameCount() *
    // bodyCount(), frame after frame. Throws std::invalid_argument for other sizes; the poses
    // are taken as they are (writers check them: bodyPoseIssue).
    MemorySource(ChainInfo info, std::vector<StripState> states, std::vector<glm::dvec4> fields,
                 std::vector<BodyPose> poses);

    const ChainInfo& info() const override { return info_; }
    // Throws std::out_of_range for frame >= frameCount() or field >= fieldCount().
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override;
    void readBodies(size_t frame, std::vector<BodyPose>& out) override;

    // Frame k without a copy: plateCount() states, with field 0.
    const StripState* frame(size_t k) const { return states_.data() + k * info_.plateCount(); }

private:
    ChainInfo info_;
    std::vector<StripState> states_;
    std::vector<glm::dvec4> fields_;
    std::vector<BodyPose> poses_;
};

}  // namespace stripview
