#include "chain/plausibility.hpp"

#include <cmath>

#include "chain/results_file.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"

namespace stripview {

PlausibilityPass::PlausibilityPass(const ChainInfo& info) : info_(info), fieldNonZero_(info.fieldCount(), 0) {}

void PlausibilityPass::addPlates(size_t frame, size_t field, const std::vector<StripState>& states) {
    if (field < fieldNonZero_.size() && !fieldNonZero_[field])
        for (const StripState& s : states)
            if (s.f0 != 0 || s.g0 != 0 || s.f1 != 0 || s.g1 != 0) {
                fieldNonZero_[field] = 1;
                break;
            }
    if (field != 0) return;
    ++framesAdded_;
    plateFrames_ += states.size();
    for (size_t i = 0; i < states.size() && i < info_.plateCount(); ++i) {
        if (!isDrawable(states[i])) continue;  // skipped with a warning of its own
        const PlateType& t = info_.types[info_.plateType[i]];
        const double L = glm::length(states[i].B - states[i].A), e = L / t.pitch - 1;
        if (!(std::fabs(e) <= kPlausibleStrain) && std::isfinite(e)) {
            strain_.add(frame, i, e);
            strainNear1000_ += e > 500 && e < 2000;
            strainNearMinus1_ += e > -0.9995 && e < -0.998;
        }
        if (L > t.length) tooLong_.add(frame, i, L);
    }
}

void PlausibilityPass::addBodies(size_t frame, const std::vector<BodyPose>& poses) {
    for (size_t j = 0; j < poses.size(); ++j) {
        const BodyPose& p = poses[j];
        bodyFieldNonZero_ = bodyFieldNonZero_ || p.field != 0;
        const double length = glm::length(p.orientation);
        if (std::fabs(length - 1) > kPlausibleQuaternionError) notUnit_.add(frame, j, length);
    }
}

namespace {

std::string firstOf(size_t frame, size_t plate) {
    return "the first: frame " + std::to_string(frame) + ", plate " + std::to_string(plate);
}

}  // namespace

std::vector<std::string> PlausibilityPass::findings() const {
    std::vector<std::string> out;
    if (strain_.n > 0) {
        std::string cause = "check that the position columns are A then B, each x, y, z";
        if (strainNear1000_ * 2 > strain_.n) cause = "the positions look like mm while the plate types are in m";
        else if (strainNearMinus1_ * 2 > strain_.n) cause = "the plate types look like mm while the positions are in m";
        out.push_back("strain beyond ±" + formatValue(kPlausibleStrain * 100) + " % in " + std::to_string(strain_.n) +
                      " of " + std::to_string(plateFrames_) + " plate frames (" + firstOf(strain_.frame, strain_.index) +
                      ", strain " + formatValue(strain_.value) + "): " + cause);
    }
    if (tooLong_.n > 0) {
        const PlateType& t = info_.types[info_.plateType[tooLong_.index]];
        out.push_back("a chord longer than its plate type's outline in " + std::to_string(tooLong_.n) + " plate frames (" +
                      firstOf(tooLong_.frame, tooLong_.index) + ": " + formatValue(tooLong_.value) + " m, type " +
                      printable(t.name) + " is " + formatValue(t.length) + " m long)");
    }
    if (framesAdded_ > 0 && fieldNonZero_.size() > 1)  // one field of zeros: a run without one
        for (size_t c = 0; c < fieldNonZero_.size(); ++c)
            if (!fieldNonZero_[c])
                out.push_back("field " + printable(info_.fields[c].name) + " is 0 in every plate and frame read" +
                              " (are its columns missing?)");
    if (notUnit_.n > 0)
        out.push_back("an orientation that is not a unit quaternion in " + std::to_string(notUnit_.n) +
                      " body poses (the first: frame " + std::to_string(notUnit_.frame) + ", body " +
                      std::to_string(notUnit_.index) + ", length " + formatValue(notUnit_.value) +
                      "): it is normalised; check that the columns are qw, qx, qy, qz");
    if (!info_.bodyTypes.empty() && info_.bodyCount() == 0)
        out.push_back(std::to_string(info_.bodyTypes.size()) +
                      (info_.bodyTypes.size() == 1 ? " body type is" : " body types are") +
                      " declared but the run has no bodies (is the body table missing?)");
    if (info_.bodiesHaveField && info_.bodyCount() > 0 && framesAdded_ > 0 && !bodyFieldNonZero_)
        out.push_back("body field " + printable(info_.bodyField.name) + " is 0 for every body and frame read" +
                      " (is its column missing?)");
    return out;
}

std::vector<std::string> firstFrameFindings(FrameSource& source) {
    const ChainInfo& info = source.info();
    if (info.frameCount() == 0 || !source.frameReady(0)) return {};
    PlausibilityPass pass(info);
    std::vector<StripState> states;
    for (size_t c = 0; c < info.fieldCount(); ++c) {
        source.readFrame(0, states, c);
        pass.addPlates(0, c, states);
    }
    std::vector<BodyPose> poses;
    source.readBodyPoses(0, poses);
    pass.addBodies(0, poses);
    return pass.findings();
}

}  // namespace stripview
