// The bodies' own field shown (issue 32, item 5), GL-free: the demo's pin forces, the chain
// frame's body colours and their range (auto, symmetric, frame), the second colour bar of the
// legend (its box beside the first, none over it, shrunk away with it), the setting `bodyfield`
// through the model, and runs whose bodies carry no field drawn plain.
#include <gtest/gtest.h>

#include <cmath>

#include "chain/demo_chain.hpp"
#include "image/legend.hpp"
#include "support/small_demo.hpp"
#include "viewer/chain_view.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer_model.hpp"

using namespace stripview;

namespace body_field {

DemoParams forces() {
    DemoParams p = stripview::test::smallDemo(6, true);
    p.pinForces = true;
    return p;
}

ChainFrame frameOf(DemoChain& demo, const ChainView& view, double time = 0) {
    FrameCache cache;
    BodyCache bodies;
    const std::vector<Mesh> meshes = bodyMeshes(demo.info());
    return chainFrame(demo, "demo", time, view, cache, plateMeshes(demo.info(), "coarse"), nullptr, &meshes, &bodies);
}

bool overlap(const LegendBox& a, const LegendBox& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

}  // namespace body_field

using namespace body_field;

TEST(BodyField, TheDemoPinsCarryTheChainTensionAtTheirJoint) {
    DemoChain demo(forces());
    const ChainInfo& info = demo.info();
    ASSERT_TRUE(info.bodiesHaveField);
    EXPECT_EQ(info.bodyField.name, "contact force");
    EXPECT_EQ(info.bodyField.unit, "N");
    std::vector<BodyPose> poses;
    demo.readBodyPoses(0, poses);
    const DemoParams p = forces();
    double lo = 1e300, hi = -1e300;
    for (size_t i = 0; i < poses.size(); ++i) {
        if (info.bodyTypes[info.bodyType[i]].kind == BodyKind::Sheave) {
            EXPECT_EQ(poses[i].field, 0) << "body " << i;
            continue;
        }
        lo = std::min(lo, poses[i].field), hi = std::max(hi, poses[i].field);
    }
    // Between the slack and the tight span's tension (with its ripple) times the plates across.
    EXPECT_NEAR(lo, p.slackTension * p.platesAcross, 1e-3 * lo);
    EXPECT_GT(hi, 0.85 * p.tightTension * p.platesAcross);
    EXPECT_LT(hi, 1.15 * p.tightTension * p.platesAcross);
    EXPECT_FALSE(DemoChain(stripview::test::smallDemo(2, true)).info().bodiesHaveField) << "off by default";
}

TEST(BodyField, TheFrameColoursTheBodiesOverTheRunsRangeWithASecondBar) {
    DemoChain demo(forces());
    ChainView v;
    ChainFrame f = frameOf(demo, v);
    EXPECT_FALSE(f.scene.bodies.fieldColors) << "off unless asked";
    EXPECT_TRUE(f.legend.bodies.title.empty());
    v.bodyField = true;
    f = frameOf(demo, v);
    ASSERT_TRUE(f.scene.bodies.fieldColors);
    EXPECT_EQ(f.legend.bodies.title, "contact force [N]");
    // Auto on a sequential map: over every frame's bodies, widened to round ticks.
    FieldRange run;
    std::vector<BodyPose> poses;
    for (size_t k = 0; k < demo.info().frameCount(); ++k) {
        demo.readBodyPoses(k, poses);
        const FieldRange r = bodyFieldRange(poses);
        run.add(r.min), run.add(r.max);
    }
    const AxisTicks t = widenedTicks(run.min, run.max, v.ticks);
    EXPECT_EQ(f.scene.bodies.field.min, t.lo);
    EXPECT_EQ(f.scene.bodies.field.max, t.hi);
    EXPECT_EQ(f.legend.bodies.min, t.lo);
    EXPECT_EQ(f.legend.bodies.max, t.hi);
    EXPECT_EQ(f.legend.title, "stress [MPa]") << "the plates' bar stays";
    // Symmetric: centred at zero; frame: this frame's bodies alone.
    v.range = RangeMode::Symmetric;
    f = frameOf(demo, v);
    EXPECT_EQ(f.scene.bodies.field.min, -f.scene.bodies.field.max);
    v.range = RangeMode::Frame;
    f = frameOf(demo, v, demo.info().frameTimes[3]);
    demo.readBodyPoses(3, poses);
    const FieldRange frame = bodyFieldRange(poses);
    EXPECT_EQ(f.scene.bodies.field.max, widenedTicks(frame.min, frame.max, v.ticks).hi);
    // A run whose bodies have no field: plain, no second bar.
    DemoChain plain(stripview::test::smallDemo(3, true));
    f = frameOf(plain, v);
    EXPECT_FALSE(f.scene.bodies.fieldColors);
    EXPECT_TRUE(f.legend.bodies.title.empty());
}

TEST(BodyField, TheSecondBarLiesBesideTheFirstAndShrinksAwayWithIt) {
    Legend l;
    l.lines = {"zoom 100x", "t = 0.0000 s"};
    l.title = "stress [MPa]";
    l.min = 0, l.max = 400;
    const std::vector<LegendBox> one = legendBoxes(l, 1280, 720);
    ASSERT_EQ(one.size(), 2u);
    l.bodies = {"contact force [N]", ColorMap::Viridis, 0, 20000};
    const std::vector<LegendBox> both = legendBoxes(l, 1280, 720);
    ASSERT_EQ(both.size(), 3u);
    EXPECT_EQ(both[1].x0, one[1].x0) << "the plates' bar stays where it was";
    EXPECT_LT(both[2].x1, both[1].x0) << "the bodies' bar left of it";
    EXPECT_EQ(both[2].y0, both[1].y0);
    for (size_t i = 0; i < both.size(); ++i)
        for (size_t j = i + 1; j < both.size(); ++j) EXPECT_FALSE(overlap(both[i], both[j])) << i << " " << j;
    // Its labels are its own ticks: 0 .. 20000 N.
    const AxisTicks t = legendTicks(bodyBarLegend(l));
    EXPECT_EQ(t.values.front(), 0);
    EXPECT_EQ(t.values.back(), 20000);
    // Pieces: one per box, the bar's colours in the second one.
    EXPECT_EQ(legendPieces(l, 1280, 720).size(), 3u);
    // Alone (plate colours off): at the top right, where the plates' bar would be.
    Legend alone = l;
    alone.title.clear();
    const std::vector<LegendBox> a = legendBoxes(alone, 1280, 720);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[1].x1, one[1].x1);
    // Without the bars (the layout's last resort) neither is drawn.
    EXPECT_EQ(legendBoxes(shrunkLegend(l, {0.5f, true, false}), 1280, 720).size(), 1u);
}

TEST(BodyField, TheSettingReachesTheModelsFrameAndState) {
    ViewerModel m;
    EXPECT_THROW(m.set("bodyfield", "2"), InputError);
    m.open(std::make_unique<DemoChain>(forces()), "demo");
    m.finishScan();
    ASSERT_TRUE(m.prepare(640, 360));
    EXPECT_TRUE(m.frame().legend.bodies.title.empty());
    m.set("bodyfield", "1");
    EXPECT_NE(m.state().find("bodyfield=1"), std::string::npos);
    m.finishScan();  // the bodies' range is scanned again with them
    ASSERT_TRUE(m.prepare(640, 360));
    EXPECT_EQ(m.frame().legend.bodies.title, "contact force [N]");
    EXPECT_TRUE(m.frame().scene.bodies.fieldColors);
    EXPECT_GT(m.frame().scene.bodies.field.max, 1000);
    EXPECT_EQ(m.drawnLegend(m.frame().legend).bodies.title, "contact force [N]") << "room for it at 640x360";
}
