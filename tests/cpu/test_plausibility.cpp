// Plausibility checks (chain/plausibility.hpp): each honest mistake of issue 32 gives its one
// finding with its count, first frame and plate and likely cause; the demo and a correct run
// give none.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "chain/demo_chain.hpp"
#include "chain/memory_source.hpp"
#include "chain/plausibility.hpp"
#include "support/small_demo.hpp"

using namespace stripview;

namespace plausibility_test {

// Every frame of `source` through the pass.
std::vector<std::string> findingsOf(FrameSource& source) {
    const ChainInfo& info = source.info();
    PlausibilityPass pass(info);
    std::vector<StripState> states;
    std::vector<BodyPose> poses;
    for (size_t k = 0; k < info.frameCount(); ++k) {
        for (size_t c = 0; c < info.fieldCount(); ++c) {
            source.readFrame(k, states, c);
            pass.addPlates(k, c, states);
        }
        source.readBodyPoses(k, poses);
        pass.addBodies(k, poses);
    }
    return pass.findings();
}

// The demo's states (field 0), changed by `edit`, with its info changed by `editInfo`.
template <class Edit, class EditInfo>
MemorySource demoEdited(Edit edit, EditInfo editInfo) {
    DemoParams p = test::shortDemo(1, 3, 0.1);
    p.pins = p.pulleys = false;
    DemoChain demo(p);
    ChainInfo info = demo.info();
    std::vector<StripState> all, frame;
    for (size_t k = 0; k < info.frameCount(); ++k) {
        demo.readFrame(k, frame);
        for (StripState s : frame) {
            edit(s);
            all.push_back(s);
        }
    }
    editInfo(info);
    const size_t more = info.fieldCount() - 1;
    return MemorySource(info, all, std::vector<glm::dvec4>(all.size() * more, glm::dvec4(1.0)), {});
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace plausibility_test

using plausibility_test::contains;
using plausibility_test::demoEdited;
using plausibility_test::findingsOf;

TEST(Plausibility, TheDemoAndItsBodiesGiveNone) {
    DemoChain demo(test::smallDemo(4, true));
    EXPECT_EQ(findingsOf(demo), std::vector<std::string>{});
    EXPECT_EQ(firstFrameFindings(demo), std::vector<std::string>{});
}

TEST(Plausibility, PositionsInMmWithTypesInMAreNamedWithTheirCause) {
    MemorySource run = demoEdited([](StripState& s) { s.A *= 1000.0, s.B *= 1000.0; }, [](ChainInfo&) {});
    const std::vector<std::string> f = findingsOf(run);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_TRUE(contains(f[0], "strain beyond ±5 % in 150 of 150 plate frames (the first: frame 0, plate 0, strain 999"))
        << f[0];
    EXPECT_TRUE(contains(f[0], "the positions look like mm while the plate types are in m")) << f[0];
    EXPECT_TRUE(contains(f[1], "a chord longer than its plate type's outline in 150 plate frames")) << f[1];
    EXPECT_EQ(firstFrameFindings(run).size(), 2u) << "opening a run checks its first frame";
}

TEST(Plausibility, APitchInMmIsNamedWithItsCause) {
    MemorySource run = demoEdited([](StripState&) {}, [](ChainInfo& info) {
        for (PlateType& t : info.types) t.pitch *= 1000, t.length *= 1000;
    });
    const std::vector<std::string> f = findingsOf(run);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_TRUE(contains(f[0], "strain -0.999")) << f[0];
    EXPECT_TRUE(contains(f[0], "the plate types look like mm while the positions are in m")) << f[0];
}

TEST(Plausibility, MislabelledColumnsPointAtTheColumns) {
    MemorySource run = demoEdited([](StripState& s) { std::swap(s.A.y, s.B.x); }, [](ChainInfo&) {});
    const std::vector<std::string> f = findingsOf(run);
    ASSERT_GE(f.size(), 1u);
    EXPECT_TRUE(contains(f[0], "check that the position columns are A then B")) << f[0];
}

TEST(Plausibility, OneStrainOverTheBoundIsCountedAlone) {
    int n = 0;
    MemorySource run = demoEdited([&](StripState& s) {
        if (n++ == 57) s.B = s.A + (s.B - s.A) * 1.06;  // frame 1, plate 7: strain 6 %
    }, [](ChainInfo&) {});
    const std::vector<std::string> f = findingsOf(run);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_TRUE(contains(f[0], "in 1 of 150 plate frames (the first: frame 1, plate 7, strain 0.06")) << f[0];
}

TEST(Plausibility, AFieldOfZerosAndBodyTypesWithoutBodiesAreNamed) {
    DemoParams p = test::shortDemo(1, 3, 0.1);
    p.pins = p.pulleys = false;
    DemoChain demo(p);
    ChainInfo info = demo.info();
    info.fields.push_back({"temperature", "°C"});
    info.bodyTypes.push_back(DemoChain(test::smallDemo(1, true)).info().bodyTypes.at(0));
    std::vector<StripState> all, frame;
    for (size_t k = 0; k < info.frameCount(); ++k) {
        demo.readFrame(k, frame);
        all.insert(all.end(), frame.begin(), frame.end());
    }
    std::vector<glm::dvec4> more;  // the demo's other fields 1, then the new one 0
    for (size_t n = 0; n < all.size(); ++n)
        for (size_t c = 1; c < info.fieldCount(); ++c) more.push_back(glm::dvec4(c + 1 < info.fieldCount() ? 1.0 : 0.0));
    MemorySource run(info, all, more, {});
    const std::vector<std::string> f = findingsOf(run);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0], "field temperature is 0 in every plate and frame read (are its columns missing?)");
    EXPECT_EQ(f[1], "1 body type is declared but the run has no bodies (is the body table missing?)");
}

TEST(Plausibility, AQuaternionFarFromUnitLengthIsNamed) {
    DemoChain demo(test::smallDemo(2, true));
    ChainInfo info = demo.info();
    std::vector<StripState> all, frame;
    std::vector<BodyPose> poses, pose;
    for (size_t k = 0; k < info.frameCount(); ++k) {
        demo.readFrame(k, frame);
        all.insert(all.end(), frame.begin(), frame.end());
        demo.readBodyPoses(k, pose);
        poses.insert(poses.end(), pose.begin(), pose.end());
    }
    poses[info.bodyCount() + 3].orientation *= 1.001;  // frame 1, body 3
    std::vector<glm::dvec4> more;
    for (size_t n = 0; n < all.size() * (info.fieldCount() - 1); ++n) more.push_back(glm::dvec4(1.0));
    MemorySource run(info, all, more, poses);
    const std::vector<std::string> f = findingsOf(run);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_TRUE(contains(f[0], "not a unit quaternion in 1 body poses (the first: frame 1, body 3, length 1.001)")) << f[0];
}
