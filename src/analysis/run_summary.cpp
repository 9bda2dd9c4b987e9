#include "analysis/run_summary.hpp"

#include <glm/glm.hpp>

#include "chain/plausibility.hpp"
#include "chain/results_file.hpp"
#include "io/text.hpp"

namespace stripview {

std::vector<QuantitySpec> worstQuantities(const ChainInfo& info) {
    std::vector<QuantitySpec> q;
    q.push_back(parseQuantitySpec(info, "strain"));
    for (size_t c = 0; c < info.fieldCount(); ++c) {
        QuantitySpec f;
        f.field = c;
        q.push_back(f);
    }
    return q;
}

RunSummary summarizeRun(const std::string& name, FrameSource& source, const PassProgress& progress,
                        const FrameHook& onFrame) {
    const ChainInfo& info = source.info();
    RunSummary m;
    m.f0.resize(info.fieldCount());
    m.f1.resize(info.fieldCount());
    std::vector<StripState> states;
    std::vector<BodyPose> poses;
    EnvelopePass worst(info, worstQuantities(info));  // the same pass: no frame read twice
    PlausibilityPass plausible(info);
    for (size_t k = 0; k < info.frameCount(); ++k) {
        for (size_t c = 0; c < info.fieldCount(); ++c) {
            source.readFrame(k, states, c);
            const std::vector<PlateIssue> bad = findInvalidPlates(states);
            if (!bad.empty())
                throw FormatError(describeIssue(printable(name), k, bad.front()) +
                                  (info.fieldCount() > 1 && (bad.front().field[0] == 'f' || bad.front().field[0] == 'g')
                                       ? " (field " + printable(info.fields[c].name) + ")" : ""));
            worst.add(k, c, states);
            if (onFrame) onFrame(k, c, states);
            plausible.addPlates(k, c, states);
            for (size_t i = 0; i < states.size(); ++i) {
                const StripState& s = states[i];
                m.f0[c].add(s.f0, k, i);
                m.f1[c].add(s.f1, k, i);
                if (c > 0) continue;  // the kinematics are the same in every field's read
                for (int a = 0; a < 3; ++a) {
                    m.box[a].add(s.A[a], k, i);
                    m.box[a].add(s.B[a], k, i);
                }
                m.strain.add(glm::length(s.B - s.A) / info.types[info.plateType[i]].pitch - 1, k, i);
                m.twist.add(s.phi1 - s.phi0, k, i);
                m.du0.add(s.du0, k, i);
                m.du1.add(s.du1, k, i);
            }
        }
        source.readBodyPoses(k, poses);  // a bad pose is a FormatError naming frame and body
        plausible.addBodies(k, poses);
        for (size_t j = 0; j < poses.size(); ++j) {
            for (int a = 0; a < 3; ++a) m.bodyBox[a].add(poses[j].position[a], k, j);
            m.bodyField.add(poses[j].field, k, j);
        }
        if (progress) progress(k + 1, info.frameCount());
    }
    m.envelopes = worst.results();
    m.findings = plausible.findings();
    return m;
}

}  // namespace stripview
