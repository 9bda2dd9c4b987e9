// A chain frame as a Scene, without GL (viewer/chain_view.hpp): the auto zoom, the field
// range modes, skipped plates, the close-up and the legend.
#include <gtest/gtest.h>

#include <cmath>

#include "chain/demo_chain.hpp"
#include "chain/memory_source.hpp"
#include "io/json_input.hpp"
#include "viewer/chain_view.hpp"
#include "viewer/settings.hpp"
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
    // Automatic ranges are widened to the legend's enclosing round ticks (io/ticks.hpp).
    const AxisTicks g = widenedTicks(global.min, global.max, v.ticks);
    ChainFrame f = chainFrame(demo, "demo", 0, v, cache, meshes);
    EXPECT_EQ(f.fieldRange.min, g.lo);
    EXPECT_EQ(f.fieldRange.max, g.hi);
    EXPECT_LE(f.fieldRange.min, global.min);
    EXPECT_GE(f.fieldRange.max, global.max);
    EXPECT_EQ(legendTicks(f.legend).values.front(), g.lo);  // the bar's ends are ticks
    EXPECT_EQ(legendTicks(f.legend).values.back(), g.hi);
    v.range = RangeMode::Frame;
    f = chainFrame(demo, "demo", 0, v, cache, meshes);
    std::vector<StripState> s;
    demo.readFrame(0, s);
    const FieldRange frame = frameFieldRange(s);
    EXPECT_EQ(f.fieldRange.min, widenedTicks(frame.min, frame.max, v.ticks).lo);
    EXPECT_GE(f.fieldRange.min, g.lo);
    EXPECT_LE(f.fieldRange.max, g.hi);
    v.range = RangeMode::Fixed;
    v.fixedMin = -5;
    v.fixedMax = 7;
    f = chainFrame(demo, "demo", 0, v, cache, meshes);
    EXPECT_EQ(f.scene.field.min, -5);
    EXPECT_EQ(f.scene.field.max, 7);
    EXPECT_EQ(f.legend.min, -5);
    EXPECT_EQ(f.legend.title, "stress [MPa]");
}

// range=auto: a signed quantity on a diverging map is centred at zero; on a sequential map, or
// a stored field, it is the run's range; range=symmetric centres any quantity.
TEST(ChainView, ASignedQuantityOnADivergingMapIsCentredAtZero) {
    DemoChain demo(viewDemo());
    FrameCache cache;
    const std::vector<SceneMesh> meshes = plateMeshes(demo.info(), "coarse");
    for (const char* name : {"curvature", "twist", "slope", "max:curvature"}) {
        SCOPED_TRACE(name);
        ChainView v;
        v.colorBy = name;
        v.map = ColorMap::Vik;
        EXPECT_EQ(v.range, RangeMode::Auto);  // the default
        const QuantitySpec q = parseQuantitySpec(demo.info(), name);
        EXPECT_TRUE(quantitySigned(q));
        EXPECT_EQ(effectiveRange(v, q), RangeMode::Symmetric);
        ChainFrame f = chainFrame(demo, "demo", 0, v, cache, meshes);
        EXPECT_EQ(f.fieldRange.min, -f.fieldRange.max);
        EXPECT_GT(f.fieldRange.max, 0);
        const AxisTicks t = legendTicks(f.legend);
        ASSERT_EQ(t.values.size() % 2, 1u);
        EXPECT_EQ(t.values[t.values.size() / 2], 0.0);  // zero is the middle tick, the map's centre
        EXPECT_GE(t.values.size(), 5u);
        EXPECT_LE(t.values.size(), 7u);
        v.map = ColorMap::Viridis;  // a sequential map: the run's range
        EXPECT_EQ(effectiveRange(v, q), RangeMode::Global);
    }
    ChainView v;  // a stored field is not declared signed: global even on a diverging map
    v.map = ColorMap::CoolWarm;
    EXPECT_EQ(effectiveRange(v, parseQuantitySpec(demo.info(), "")), RangeMode::Global);
    EXPECT_FALSE(quantitySigned(parseQuantitySpec(demo.info(), "range:curvature")));
    v.range = RangeMode::Symmetric;  // asked for: centred whatever the quantity
    const ChainFrame f = chainFrame(demo, "demo", 0, v, cache, meshes);
    EXPECT_EQ(f.fieldRange.min, -f.fieldRange.max);
    ViewSettings s;  // the settings key takes it, as the CLI and the page do
    applySetting(s, "range", "symmetric");
    EXPECT_EQ(s.view.range, RangeMode::Symmetric);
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
    ASSERT_EQ(part.scene.camera.focusFirst, 10u);
    ASSERT_EQ(part.scene.camera.focusCount, 4u);
    const glm::dvec3 m = (part.scene.strips.states[11].A + part.scene.strips.states[12].B) * 0.5;
    EXPECT_LT(glm::length(sceneCamera(part.scene).target - m), 0.02);  // looks at plates 10..13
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
