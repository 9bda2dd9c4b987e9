// The demo chain generator: geometry, lacing, closure, deformation magnitudes, field,
// determinism and continuity in time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "chain/demo_chain.hpp"
#include "chain/results_file.hpp"
#include "support/temp_dir.hpp"

using namespace stripview;
using glm::dvec2;
using glm::dvec3;

namespace {

constexpr double kYoungMPa = 210e3;

// One shared default chain: building it solves the geometry, cheap but not free.
const DemoChain& defaultChain() {
    static const DemoChain chain{DemoParams{}};
    return chain;
}

// A few times spread over the recording and beyond it (the chain runs on).
std::vector<double> sampleTimes() { return {0.0, 0.137, 0.5, 1.01, 1.7, 3.3, 7.9}; }

double pinPitch(const DemoChain& c, size_t link) { return c.linkPitch(link); }

bool bothPinsOn(const DemoPose& pose, size_t link, DemoSegment seg) {
    const size_t n = pose.pins.size();
    return pose.pins[link].segment == seg && pose.pins[(link + 1) % n].segment == seg;
}

double distanceToLine(dvec2 p, dvec2 a, dvec2 b) {
    const dvec2 d = glm::normalize(b - a), ap = p - a;
    return std::abs(ap.x * d.y - ap.y * d.x);
}

}  // namespace

TEST(DemoChain, PlateCountAndLacing) {
    const DemoChain& c = defaultChain();
    const ChainInfo& info = c.info();
    const size_t links = size_t(c.links()), across = size_t(c.platesAcross());
    EXPECT_EQ(links, 100u);
    ASSERT_EQ(info.plateCount(), links * across);
    ASSERT_EQ(info.types.size(), 2u);
    EXPECT_DOUBLE_EQ(info.types[0].pitch, 0.0087);
    EXPECT_DOUBLE_EQ(info.types[1].pitch, 0.0095);
    EXPECT_EQ(info.fields[0].name, "stress");
    EXPECT_EQ(info.fields[0].unit, "MPa");

    std::vector<std::set<int>> slots(links);
    for (size_t i = 0; i < info.plateCount(); ++i) {
        const size_t k = i / across;
        EXPECT_TRUE(slots[k].insert(c.plateSlot(i)).second) << "plate " << i << " shares a slot in its link";
        EXPECT_EQ(info.plateType[i], info.plateType[k * across]) << "a link's plates share a type";
        EXPECT_DOUBLE_EQ(info.types[info.plateType[i]].pitch, c.linkPitch(k));
    }
    for (size_t k = 0; k < links; ++k) {
        const std::set<int>& next = slots[(k + 1) % links];
        for (int s : slots[k]) EXPECT_EQ(next.count(s), 0u) << "links " << k << " and " << k + 1 << " share slot " << s;
    }

    // Every plate's A and B are the pins of its link, offset by the plate's slot along z.
    const DemoPose pose = c.poseAt(0.37);
    std::vector<StripState> states;
    c.statesFromPose(pose, states);
    for (size_t i = 0; i < states.size(); ++i) {
        const size_t k = i / across;
        const dvec3 off(0, 0, c.plateZ(i));
        ASSERT_LT(glm::length(states[i].A - off - pose.pins[k].position), 1e-15) << "plate " << i;
        ASSERT_LT(glm::length(states[i].B - off - pose.pins[(k + 1) % links].position), 1e-15) << "plate " << i;
    }
}

TEST(DemoChain, ChordLengthsFollowTheTension) {
    const DemoChain& c = defaultChain();
    const size_t across = size_t(c.platesAcross());
    for (double t : sampleTimes()) {
        const DemoPose pose = c.poseAt(t);
        std::vector<StripState> states;
        c.statesFromPose(pose, states);
        double tight = 0, slack = 0;
        int nTight = 0, nSlack = 0;
        for (size_t i = 0; i < states.size(); ++i) {
            const size_t k = i / across;
            const double strain = glm::length(states[i].B - states[i].A) / pinPitch(c, k) - 1;
            ASSERT_GE(strain, 0.0) << "plate " << i << " t " << t;
            ASSERT_LE(strain, 3e-3) << "plate " << i << " t " << t;
            ASSERT_NEAR(strain, pose.strain[k], 1e-11) << "plate " << i;
            if (bothPinsOn(pose, k, DemoSegment::TightSpan)) tight += strain, ++nTight;
            if (bothPinsOn(pose, k, DemoSegment::SlackSpan)) slack += strain, ++nSlack;
        }
        ASSERT_GT(nTight, 0);
        ASSERT_GT(nSlack, 0);
        EXPECT_GT(tight / nTight, 4 * (slack / nSlack)) << "t " << t;
        EXPECT_GT(slack / nSlack, 1e-5);  // the slack span still carries a preload
        // Along the wraps the tension climbs (driven) and falls (driver) between the two.
        const size_t n = pose.strain.size();
        for (size_t k = 0; k < n; ++k) {
            const size_t next = (k + 1) % n;
            if (bothPinsOn(pose, k, DemoSegment::DrivenArc) && bothPinsOn(pose, next, DemoSegment::DrivenArc)) {
                ASSERT_GT(pose.strain[next], pose.strain[k]) << "link " << k << " t " << t;
            }
            if (bothPinsOn(pose, k, DemoSegment::DriverArc) && bothPinsOn(pose, next, DemoSegment::DriverArc)) {
                ASSERT_LT(pose.strain[next], pose.strain[k]) << "link " << k << " t " << t;
            }
        }
    }
}

TEST(DemoChain, PinsLieOnThePulleyCirclesAndTheTangentLines) {
    const DemoChain& c = defaultChain();
    for (double t : sampleTimes()) {
        const DemoPose pose = c.poseAt(t);
        const DemoGeometry& g = pose.geometry;
        int count[4] = {0, 0, 0, 0};
        for (const DemoPin& pin : pose.pins) {
            const dvec2 xy(pin.position);
            const int seg = int(pin.segment);
            ++count[seg];
            switch (pin.segment) {
                case DemoSegment::DriverArc:
                    ASSERT_NEAR(glm::length(xy - g.driverCentre), g.driverRadius, 1e-12);
                    ASSERT_LE(xy.x, g.segmentStart[3].x + 1e-12);  // on the wrapped (left) side
                    break;
                case DemoSegment::DrivenArc:
                    ASSERT_NEAR(glm::length(xy - g.drivenCentre), g.drivenRadius, 1e-12);
                    ASSERT_GE(xy.x, g.segmentStart[1].x - 1e-12);
                    break;
                default: {
                    const dvec2 a = g.segmentStart[seg], b = g.segmentStart[(seg + 1) % 4];
                    ASSERT_LT(distanceToLine(xy, a, b), 1e-12);
                    const double along = glm::dot(xy - a, glm::normalize(b - a));
                    ASSERT_GE(along, -1e-12);
                    ASSERT_LE(along, g.spanLength + 1e-12);
                }
            }
            // Pins on the wraps sit in the groove planes: z = 0 (driver), misalignment (driven).
            if (pin.segment == DemoSegment::DriverArc) {
                ASSERT_EQ(pin.position.z, 0.0);
            }
            if (pin.segment == DemoSegment::DrivenArc) {
                ASSERT_EQ(pin.position.z, c.params().misalignment);
            }
        }
        for (int seg = 0; seg < 4; ++seg) EXPECT_GT(count[seg], 5) << "segment " << seg << " t " << t;
        // The tangents touch both circles.
        EXPECT_NEAR(glm::length(g.segmentStart[0] - g.driverCentre), g.driverRadius, 1e-12);
        EXPECT_NEAR(glm::length(g.segmentStart[1] - g.drivenCentre), g.drivenRadius, 1e-12);
        EXPECT_NEAR(glm::length(g.segmentStart[2] - g.drivenCentre), g.drivenRadius, 1e-12);
        EXPECT_NEAR(glm::length(g.segmentStart[3] - g.driverCentre), g.driverRadius, 1e-12);
        // The driven radius only breathes (chordal action) around its nominal value.
        EXPECT_NEAR(g.drivenRadius, c.nominalGeometry().drivenRadius, 2e-5);
        EXPECT_EQ(g.driverRadius, c.nominalGeometry().driverRadius);
    }
    const DemoGeometry& n = c.nominalGeometry();
    EXPECT_NEAR(n.drivenRadius / n.driverRadius, c.params().ratio, 1e-12);
}

TEST(DemoChain, ChainClosesWithTheSumOfItsPitches) {
    const DemoChain& c = defaultChain();
    const size_t links = size_t(c.links());
    double sum = 0;
    for (size_t k = 0; k < links; ++k) sum += c.linkPitch(k);
    EXPECT_NEAR(c.chainLength(), sum, 1e-12);
    for (double t : sampleTimes()) {
        const DemoPose pose = c.poseAt(t);
        // Each link, the closing one (last pin -> pin 0) included, has its loaded length.
        double unloaded = 0;
        for (size_t k = 0; k < links; ++k) {
            const double len = glm::length(pose.pins[(k + 1) % links].position - pose.pins[k].position);
            ASSERT_NEAR(len, c.linkPitch(k) * (1 + pose.strain[k]), 1e-12) << "link " << k << " t " << t;
            unloaded += len / (1 + pose.strain[k]);
        }
        EXPECT_NEAR(unloaded, c.chainLength(), 1e-10);
        // The smooth pitch line (arcs instead of chords) is slightly longer than the polygon.
        const double polygonExcess = pose.geometry.pathLength / c.chainLength() - 1;
        EXPECT_GT(polygonExcess, 0.0);
        EXPECT_LT(polygonExcess, 3e-3);
        // Pins run in order along the path, about one lap.
        for (size_t k = 1; k < links; ++k) ASSERT_GT(pose.pins[k].s, pose.pins[k - 1].s);
        EXPECT_LT(pose.pins.back().s - pose.pins.front().s, pose.geometry.pathLength);
    }
}

TEST(DemoChain, SlopesAndTwistAreSmallNonzeroAndWhereTheyBelong) {
    const DemoChain& c = defaultChain();
    const size_t across = size_t(c.platesAcross());
    double maxDu = 0, maxPhi = 0;
    size_t twistDiffers = 0, plates = 0;
    for (double t : sampleTimes()) {
        const DemoPose pose = c.poseAt(t);
        std::vector<StripState> states;
        c.statesFromPose(pose, states);
        for (size_t i = 0; i < states.size(); ++i) {
            const StripState& s = states[i];
            const size_t k = i / across;
            maxDu = std::max({maxDu, std::abs(s.du0), std::abs(s.du1)});
            maxPhi = std::max({maxPhi, std::abs(s.phi0), std::abs(s.phi1)});
            twistDiffers += std::abs(s.phi1 - s.phi0) > 1e-6;
            ++plates;
            // On a wrap the sheaves hold the chain in their plane: no lateral bending.
            if (bothPinsOn(pose, k, DemoSegment::DriverArc) || bothPinsOn(pose, k, DemoSegment::DrivenArc)) {
                ASSERT_EQ(s.du0, 0.0);
                ASSERT_EQ(s.du1, 0.0);
            }
            // In a span the local curvature bends a plate into a C: slopes of opposite signs.
            if (bothPinsOn(pose, k, DemoSegment::TightSpan) && std::abs(s.du0) > 1e-4) {
                EXPECT_LT(s.du0 * s.du1, 0.0);
            }
        }
        // Across the width the edge plates bend less than the middle ones.
        for (size_t k = 0; k < pose.pins.size(); ++k) {
            const double edge = std::abs(states[k * across].du0), middle = std::abs(states[k * across + across / 2].du0);
            if (middle > 1e-5) {
                EXPECT_LT(edge, middle) << "link " << k;
            }
        }
    }
    EXPECT_GT(maxDu, 3e-4);
    EXPECT_LT(maxDu, 3e-3);
    EXPECT_GT(maxPhi, 5e-4);
    EXPECT_LT(maxPhi, 3e-3);
    EXPECT_GT(twistDiffers, plates * 9 / 10);
}

TEST(DemoChain, FieldIsTheStressFromStrainAndBending) {
    const DemoChain& c = defaultChain();
    const size_t across = size_t(c.platesAcross());
    const double thickness = c.info().types[0].thickness;
    const DemoPose pose = c.poseAt(0.8);
    std::vector<StripState> states;
    c.statesFromPose(pose, states);
    double maxBending = 0;
    for (size_t i = 0; i < states.size(); ++i) {
        const StripState& s = states[i];
        const double L = glm::length(s.B - s.A);
        const double strain = L / c.linkPitch(i / across) - 1;
        // Bending stress at the face, E (t/2) u'' at each end of the plate.
        const double e = kYoungMPa * thickness / (2 * L);
        const double bend = e * std::max(std::abs(4 * s.du0 + 2 * s.du1), std::abs(2 * s.du0 + 4 * s.du1));
        maxBending = std::max(maxBending, bend);
        ASSERT_LE(std::abs(s.f0 - kYoungMPa * strain), bend + 1e-6) << "plate " << i;
        ASSERT_LE(std::abs(s.f1 - kYoungMPa * strain), bend + 1e-6) << "plate " << i;
        // Linear along the plate: the Hermite derivatives are the difference of the ends, and
        // the mean is the membrane stress plus the mean bending term.
        ASSERT_EQ(s.g0, s.f1 - s.f0);
        ASSERT_EQ(s.g1, s.f1 - s.f0);
        ASSERT_NEAR(0.5 * (s.f0 + s.f1), kYoungMPa * strain + e * (s.du0 - s.du1), 1e-6) << "plate " << i;
    }
    EXPECT_GT(maxBending, 5.0);    // MPa: the bending shows in the field
    EXPECT_LT(maxBending, 100.0);
}

TEST(DemoChain, SameParamsGiveBitwiseIdenticalFrames) {
    DemoParams p;
    p.frames = 6;
    DemoChain a(p), b(p);
    std::vector<StripState> sa, sb;
    for (size_t f = 0; f < a.info().frameCount(); ++f) {
        a.readFrame(f, sa);
        b.readFrame(f, sb);
        ASSERT_EQ(sa.size(), sb.size());
        ASSERT_EQ(std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(StripState)), 0) << "frame " << f;
    }
    EXPECT_EQ(a.info().plateType, b.info().plateType);

    DemoParams q = p;
    q.seed = 2;
    const DemoChain other(q);
    EXPECT_NE(a.info().plateType, other.info().plateType);
    // Mixing changes the pitch sequence only, not the rough share of long links.
    size_t longs = 0;
    for (uint32_t t : a.info().plateType) longs += t;
    EXPECT_GT(longs, a.info().plateCount() / 5);
    EXPECT_LT(longs, a.info().plateCount() * 3 / 5);
}

TEST(DemoChain, SinglePitchWithoutMixing) {
    DemoParams p;
    p.mixedPitch = false;
    const DemoChain c(p);
    ASSERT_EQ(c.info().types.size(), 1u);
    for (uint32_t t : c.info().plateType) ASSERT_EQ(t, 0u);
    EXPECT_NEAR(c.chainLength(), 100 * 0.0087, 1e-12);
}

TEST(DemoChain, ContinuousInTimeAndFramesMatchStatesAt) {
    DemoChain c{DemoParams{}};
    std::vector<StripState> s0, s1;
    for (double t : sampleTimes()) {
        c.statesAt(t, s0);
        c.statesAt(t + 1e-6, s1);
        ASSERT_EQ(s0.size(), s1.size());
        for (size_t i = 0; i < s0.size(); ++i) {
            // 1 us at 0.2 m/s moves a pin 0.2 um along the path.
            ASSERT_LT(glm::length(s1[i].A - s0[i].A), 1e-6) << "plate " << i << " t " << t;
            ASSERT_LT(glm::length(s1[i].B - s0[i].B), 1e-6);
            ASSERT_LT(std::abs(s1[i].du0 - s0[i].du0), 1e-7);
            ASSERT_LT(std::abs(s1[i].du1 - s0[i].du1), 1e-7);
            ASSERT_LT(std::abs(s1[i].phi0 - s0[i].phi0), 1e-7);
            ASSERT_LT(std::abs(s1[i].phi1 - s0[i].phi1), 1e-7);
            ASSERT_LT(std::abs(s1[i].f0 - s0[i].f0), 0.05);
            ASSERT_LT(std::abs(s1[i].f1 - s0[i].f1), 0.05);
        }
    }
    // Consecutive frames: each pin moves by about speed * frame interval, nothing jumps.
    const ChainInfo& info = c.info();
    const double step = c.params().speed * (info.frameTimes[1] - info.frameTimes[0]);
    c.readFrame(0, s0);
    for (size_t f = 1; f < info.frameCount(); f += 7) {
        c.readFrame(f - 1, s0);
        c.readFrame(f, s1);
        for (size_t i = 0; i < s0.size(); ++i) {
            const double moved = glm::length(s1[i].A - s0[i].A);
            ASSERT_GT(moved, 0.9 * step) << "frame " << f << " plate " << i;
            ASSERT_LT(moved, 1.1 * step) << "frame " << f << " plate " << i;
        }
    }
    std::vector<StripState> viaTime;
    for (size_t f = 0; f < info.frameCount(); f += 13) {
        c.readFrame(f, s0);
        c.statesAt(info.frameTimes[f], viaTime);
        ASSERT_EQ(std::memcmp(s0.data(), viaTime.data(), s0.size() * sizeof(StripState)), 0) << "frame " << f;
    }
    EXPECT_THROW(c.readFrame(info.frameCount(), s0), std::out_of_range);
}

TEST(DemoChain, EveryStateFiniteAndFrameTimesIncreasing) {
    DemoChain c{DemoParams{}};
    const ChainInfo& info = c.info();
    ASSERT_EQ(info.frameCount(), 120u);
    EXPECT_EQ(info.frameTimes.front(), 0.0);
    EXPECT_LT(info.frameTimes.back(), c.params().duration);
    for (size_t f = 1; f < info.frameCount(); ++f) ASSERT_GT(info.frameTimes[f], info.frameTimes[f - 1]);
    std::vector<StripState> s;
    for (size_t f = 0; f < info.frameCount(); f += 11) {
        c.readFrame(f, s);
        ASSERT_EQ(s.size(), info.plateCount());
        for (size_t i = 0; i < s.size(); ++i) ASSERT_TRUE(isFinite(s[i])) << "frame " << f << " plate " << i;
    }
}

TEST(DemoChain, OtherRatiosAndSizesBuild) {
    for (double ratio : {0.4, 1.0, 2.5}) {
        DemoParams p;
        p.ratio = ratio;
        const DemoChain c(p);
        const DemoGeometry& g = c.nominalGeometry();
        EXPECT_NEAR(g.drivenRadius / g.driverRadius, ratio, 1e-12);
        std::vector<StripState> s;
        c.statesAt(0.3, s);
        for (const StripState& st : s) ASSERT_TRUE(isFinite(st));
    }
    DemoParams p;
    p.plates = 1234;
    p.platesAcross = 10;
    EXPECT_EQ(demoLinkCount(p), 124);
    p.plates = 500;
    EXPECT_EQ(demoLinkCount(p), 50);
    p.platesAcross = 1;
    p.plates = 0;
    p.links = 60;
    const DemoChain narrow(p);
    EXPECT_EQ(narrow.info().plateCount(), 60u);
    EXPECT_NE(narrow.plateZ(0), narrow.plateZ(1));  // still laced: alternating slots
    p.links = 50;
    p.platesAcross = 10;
    p.centreDistance = 0.13;
    const DemoChain fixed(p);
    EXPECT_EQ(fixed.nominalGeometry().centreDistance, 0.13);
}

TEST(DemoChain, InvalidParamsThrowNamingTheParameter) {
    struct Case {
        const char* name;
        std::function<void(DemoParams&)> set;
    };
    const std::vector<Case> cases = {
        {"links", [](DemoParams& p) { p.links = 20; }},
        {"links", [](DemoParams& p) { p.links = 101; }},
        {"plates", [](DemoParams& p) { p.plates = 100; }},
        {"plates", [](DemoParams& p) { p.plates = -1; }},
        {"platesAcross", [](DemoParams& p) { p.platesAcross = 0; }},
        {"frames", [](DemoParams& p) { p.frames = 0; }},
        {"duration", [](DemoParams& p) { p.duration = 0; }},
        {"duration", [](DemoParams& p) { p.duration = std::nan(""); }},
        {"ratio", [](DemoParams& p) { p.ratio = 0.2; }},
        {"ratio", [](DemoParams& p) { p.ratio = 3; }},
        {"ratio", [](DemoParams& p) { p.ratio = std::nan(""); }},
        {"centreDistance", [](DemoParams& p) { p.centreDistance = -1; }},
        {"centreDistance", [](DemoParams& p) { p.centreDistance = 0.05; }},  // pulleys overlap
        {"centreDistance", [](DemoParams& p) { p.centreDistance = 0.6; }},   // chain too short
        {"speed", [](DemoParams& p) { p.speed = -1; }},
        {"tightTension", [](DemoParams& p) { p.tightTension = 1e5; }},
        {"slackTension", [](DemoParams& p) { p.slackTension = 0; }},
        {"slackTension", [](DemoParams& p) { p.slackTension = 1400; }},  // > tight (1 - ripple)
        {"torqueRipple", [](DemoParams& p) { p.torqueRipple = 0.9; }},
        {"misalignment", [](DemoParams& p) { p.misalignment = 0.1; }},
        {"pinTilt", [](DemoParams& p) { p.pinTilt = 1; }},
        {"pinTiltScatter", [](DemoParams& p) { p.pinTiltScatter = -1e-4; }},
        {"longFraction", [](DemoParams& p) { p.longFraction = 1.5; }},
    };
    for (const Case& k : cases) {
        DemoParams p;
        k.set(p);
        try {
            DemoChain c(p);
            ADD_FAILURE() << k.name << ": no exception";
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(std::string(e.what()).rfind(std::string(k.name) + ": ", 0), 0u)
                << "expected '" << k.name << ": ...', got '" << e.what() << "'";
        }
    }
    DemoChain c{DemoParams{}};
    std::vector<StripState> s;
    EXPECT_THROW(c.statesAt(INFINITY, s), std::invalid_argument);
}

// The default chain's headline numbers, printed, and the relations DemoParams promises
// between them: the plate count, the mixed pitch, R2 = ratio R1, C a quarter of the chain, the
// open-belt span, and strain (elastic, linear in the span tensions) from slack to tight.
TEST(DemoChain, Summary) {
    const DemoChain& c = defaultChain();
    const DemoParams p;
    const DemoPose pose = c.poseAt(0);
    const auto [lo, hi] = std::minmax_element(pose.strain.begin(), pose.strain.end());
    const DemoGeometry& g = c.nominalGeometry();
    std::printf("demo chain: %zu plates, %d links x %d, chain %.4f m, R1 %.2f mm, R2 %.2f mm, C %.1f mm, "
                "span %.1f mm, strain %.3g..%.3g\n",
                c.info().plateCount(), c.links(), c.platesAcross(), c.chainLength(), g.driverRadius * 1e3,
                g.drivenRadius * 1e3, g.centreDistance * 1e3, g.spanLength * 1e3, *lo, *hi);
    EXPECT_EQ(c.links(), p.links);
    EXPECT_EQ(c.platesAcross(), p.platesAcross);
    EXPECT_EQ(c.info().plateCount(), size_t(p.links) * size_t(p.platesAcross));
    // Mixed 8.7 and 9.5 mm links: strictly between the all-short and all-long chains.
    EXPECT_GT(c.chainLength(), p.links * 0.0087);
    EXPECT_LT(c.chainLength(), p.links * 0.0095);
    EXPECT_NEAR(g.drivenRadius / g.driverRadius, p.ratio, 1e-9);
    EXPECT_NEAR(g.centreDistance, 0.25 * c.chainLength(), 1e-12);
    EXPECT_LT(g.driverRadius + g.drivenRadius, g.centreDistance);  // the pulleys do not touch
    const double dr = g.drivenRadius - g.driverRadius;
    EXPECT_NEAR(g.spanLength, std::sqrt(g.centreDistance * g.centreDistance - dr * dr), 1e-12);
    EXPECT_GT(*lo, 0);     // every link under tension
    EXPECT_LT(*hi, 4e-3);  // and elastic: a working chain's 1e-3 (several hundred MPa)
    EXPECT_GT(*hi, 1e-3);
    EXPECT_NEAR(*hi / *lo, p.tightTension / p.slackTension, 0.15 * p.tightTension / p.slackTension);
}

TEST(DemoChain, WritesAsAResultsFile) {
    DemoParams p;
    p.frames = 3;
    DemoChain c(p);
    validateChainInfo(c.info(), "demo");  // throws FormatError on anything a file cannot hold
    const test::TempDir tmp;
    const std::string path = tmp / "demo_chain_test.svr";
    writeResults(path, c);
    auto file = ResultsFile::open(path);
    ASSERT_EQ(file->info().plateCount(), c.info().plateCount());
    ASSERT_EQ(file->info().frameCount(), 3u);
    std::vector<StripState> stored, direct;
    file->readFrame(2, stored);
    c.readFrame(2, direct);
    for (size_t i = 0; i < direct.size(); ++i) ASSERT_LT(glm::length(stored[i].A - direct[i].A), 1e-7);  // float32
}
