// A chain frame as a Scene, without GL (viewer/chain_view.hpp): the auto zoom, the field
// range modes, skipped plates, the close-up and the legend.
#include <gtest/gtest.h>

#include <cmath>

#include "chain/demo_chain.hpp"
#include "chain/memory_source.hpp"
#include "io/json_input.hpp"
#include "viewer/chain_view.hpp"
#include "support/small_demo.hpp"

using namespace stripview;

namespace {

DemoParams viewDemo() { return test::smallDemo(4, true); }

}  // namespace

TEST(ChainView, AutoZoomShowsTheLargestDeformationAsTheFractionOfAPitch) {
    DemoChain demo(DemoParams{});
    std::vector<StripState> s;
    demo.readFrame(0, s);
    for (double fraction : {0.05, 0.1, 0.5}) {
        const double k = autoZoomFactor(demo.info(), s, fraction);
        EXPECT_GT(k, 10);
        EXPECT_LT(k, 1e4);
        EXPECT_NEAR(largestDeformation(demo.info(), s) * k, fraction * 0.0095, 1e-12);  // 9.5 mm: the largest pitch
    }
    // Doubling every deformation halves the factor.
    std::vector<StripState> twice = s;
    for (size_t i = 0; i < s.size(); ++i) {
        const double l = demo.info().types[demo.info().plateType[i]].pitch;
        const glm::dvec3 m = (s[i].A + s[i].B) * 0.5, half = (s[i].B - s[i].A) * 0.5;
        const double L = 2 * glm::length(half);
        const glm::dvec3 h2 = half * ((2 * L - l) / L);  // |L - l| doubled
        twice[i].A = m - h2;
        twice[i].B = m + h2;
        twice[i].phi0 *= 2, twice[i].phi1 *= 2, twice[i].du0 *= 2, twice[i].du1 *= 2;
    }
    EXPECT_NEAR(autoZoomFactor(demo.info(), twice, 0.1) * 2, autoZoomFactor(demo.info(), s, 0.1), 1e-6);
}

TEST(ChainView, AutoZoomOfARigidChainIsOneAndInvalidPlatesDoNotCount) {
    DemoChain demo(viewDemo());
    std::vector<StripState> s;
    demo.readFrame(0, s);
    std::vector<StripState> rigid = s;
    for (size_t i = 0; i < rigid.size(); ++i) {
        const double l = demo.info().types[demo.info().plateType[i]].pitch;
        const glm::dvec3 m = (s[i].A + s[i].B) * 0.5, d = glm::normalize(s[i].B - s[i].A) * (l / 2);
        rigid[i] = s[i];
        rigid[i].A = m - d;
        rigid[i].B = m + d;
        rigid[i].phi0 = rigid[i].phi1 = rigid[i].du0 = rigid[i].du1 = 0;
    }
    EXPECT_EQ(autoZoomFactor(demo.info(), rigid, 0.1), 1.0);
    const double k = autoZoomFactor(demo.info(), s, 0.1);
    s[3].du0 = NAN;
    EXPECT_EQ(autoZoomFactor(demo.info(), s, 0.1), k);  // a NaN plate is skipped, not the largest
    s[4].du0 = 1e9;  // absurd (core/limits.hpp): skipped like NaN
    EXPECT_EQ(autoZoomFactor(demo.info(), s, 0.1), k);
}

TEST(ChainView, FieldRangeModes) {
    DemoChain demo(viewDemo());
    ChainView v;
    FrameCache cache;
    const std::vector<SceneMesh> meshes = plateMeshes(demo.info(), "coarse");
    const FieldRange global = sourceFieldRange(demo);
    ASSERT_FALSE(global.empty());
    ChainFrame f = chainFrame(demo, "demo", 0, v, cache, meshes);
    EXPECT_EQ(f.fieldRange.min, global.min);
    EXPECT_EQ(f.fieldRange.max, global.max);
    v.range = RangeMode::Frame;
    f = chainFrame(demo, "demo", 0, v, cache, meshes);
    std::vector<StripState> s;
    demo.readFrame(0, s);
    const FieldRange frame = frameFieldRange(s);
    EXPECT_EQ(f.fieldRange.min, frame.min);
    EXPECT_GE(f.fieldRange.min, global.min);
    EXPECT_LE(f.fieldRange.max, global.max);
    v.range = RangeMode::Fixed;
    v.fixedMin = -5;
    v.fixedMax = 7;
    f = chainFrame(demo, "demo", 0, v, cache, meshes);
    EXPECT_EQ(f.scene.field.min, -5);
    EXPECT_EQ(f.scene.field.max, 7);
    EXPECT_EQ(f.legend.min, -5);
    EXPECT_EQ(f.legend.title, "stress [MPa]");
}

TEST(ChainView, InvalidPlatesAreSkippedWithOneWarningEach) {
    DemoChain demo(viewDemo());
    std::vector<StripState> all, frame;
    for (size_t k = 0; k < demo.info().frameCount(); ++k) {
        demo.readFrame(k, frame);
        frame[7].phi1 = NAN;
        all.insert(all.end(), frame.begin(), frame.end());
    }
    MemorySource src(platesOnly(demo.info()), all);
    FrameCache cache;
    const ChainFrame f = chainFrame(src, "run.svr", demo.info().frameTimes[1], ChainView{}, cache,
                                    plateMeshes(demo.info(), "coarse"));
    ASSERT_EQ(f.warnings.size(), 1u);
    EXPECT_EQ(f.warnings[0], "run.svr: frame 1, plate 7: phi1 is NaN (skipped)");
    EXPECT_EQ(f.scene.strips.visible[7], 0);
    EXPECT_EQ(f.scene.strips.visible[6], 1);
}

TEST(ChainView, ACloseUpFramesItsPlatesAndAWrongOneNamesThem) {
    DemoChain demo(viewDemo());
    FrameCache cache;
    const std::vector<SceneMesh> meshes = plateMeshes(demo.info(), "coarse");
    ChainView v;
    const ChainFrame whole = chainFrame(demo, "demo", 0, v, cache, meshes);
    EXPECT_TRUE(whole.scene.camera.fit);
    v.focusFirst = 10;
    v.focusCount = 4;
    const ChainFrame part = chainFrame(demo, "demo", 0, v, cache, meshes);
    ASSERT_FALSE(part.scene.camera.fit);
    const glm::dvec3 m = (part.scene.strips.states[11].A + part.scene.strips.states[12].B) * 0.5;
    EXPECT_LT(glm::length(part.scene.camera.camera.target - m), 0.02);  // looks at plates 10..13
    v.focusFirst = 95;
    v.focusCount = 10;
    try {
        chainFrame(demo, "demo", 0, v, cache, meshes);
        ADD_FAILURE() << "a close-up past the last plate was taken";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "focus: plates 95..104 past the last plate 99");
    }
}

TEST(ChainView, TheLegendSaysZoomTimeAndPlates) {
    DemoChain demo(viewDemo());
    FrameCache cache;
    ChainView v;
    v.zoom = 250;
    v.autoZoom = false;
    v.kinematics.mode = KinematicsMode::Simplified;
    v.fieldColors = false;
    const ChainFrame f = chainFrame(demo, "demo", demo.info().frameTimes[2], v, cache, plateMeshes(demo.info(), "coarse"));
    ASSERT_EQ(f.legend.lines.size(), 3u);
    EXPECT_EQ(f.legend.lines[0], "zoom 250x");
    EXPECT_EQ(f.legend.lines[2], "100 plates, simplified");
    EXPECT_TRUE(f.legend.title.empty());  // no colour bar without field colours
    EXPECT_EQ(f.scene.layers.size(), 1u);
    v.undeformedOverlay = true;
    const Scene both = chainFrame(demo, "demo", 0, v, cache, plateMeshes(demo.info(), "coarse")).scene;
    ASSERT_EQ(both.layers.size(), 2u);
    // The plates are closed and opaque: their back faces are culled; the translucent overlay
    // shows its far side.
    EXPECT_TRUE(both.layers[0].style.cullBackFaces);
    EXPECT_FALSE(both.layers[1].style.cullBackFaces);
    EXPECT_LT(both.layers[1].style.color.a, 1.0f);
}
