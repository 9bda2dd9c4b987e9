// Colouring by an envelope (`--color-by max:strain`): a chain frame's plates each carry their
// envelope value over the run as a constant field, the global range is that of those values,
// the legend names it; a scan still on its way colours with what it has seen.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/envelope.hpp"
#include "chain/demo_chain.hpp"
#include "viewer/chain_view.hpp"
#include "support/small_demo.hpp"

using namespace stripview;

namespace {

DemoParams colourDemo() { return test::smallDemo(16, false); }

}  // namespace

TEST(EnvelopeColour, EachPlateShowsItsEnvelopeOverTheRun) {
    DemoChain demo(colourDemo());
    const ChainInfo& info = demo.info();
    FrameCache cache;
    const std::vector<SceneMesh> meshes = plateMeshes(info, "coarse");
    for (const char* name : {"max:strain", "min:field:stress", "range:curvature"}) {
        SCOPED_TRACE(name);
        ChainView v;
        v.colorBy = name;
        const QuantitySpec q = parseQuantitySpec(info, name);
        const EnvelopeResult e = computeEnvelope(demo, q);
        const ChainFrame f = chainFrame(demo, "demo", info.frameTimes[5], v, cache, meshes);
        const std::vector<StripState>& s = f.scene.strips.states;
        ASSERT_EQ(s.size(), info.plateCount());
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < s.size(); ++i) {
            const double want = e.value(i, q.envelope);
            EXPECT_EQ(s[i].f0, want) << "plate " << i;
            EXPECT_EQ(s[i].f1, want);
            EXPECT_EQ(s[i].g0, 0);
            EXPECT_EQ(s[i].g1, 0);
            lo = std::min(lo, want), hi = std::max(hi, want);
        }
        // The envelope's range, widened to round ticks (a viridis map: no centring).
        const AxisTicks t = widenedTicks(lo, hi, v.ticks);
        EXPECT_EQ(f.fieldRange.min, t.lo);
        EXPECT_EQ(f.fieldRange.max, t.hi);
        EXPECT_LE(f.fieldRange.min, lo);
        EXPECT_GE(f.fieldRange.max, hi);
        EXPECT_EQ(f.legend.title, quantityTitle(info, q));
        // The picture is the same at any time: only the kinematics move.
        const ChainFrame g = chainFrame(demo, "demo", info.frameTimes[11], v, cache, meshes);
        for (size_t i = 0; i < s.size(); ++i) EXPECT_EQ(g.scene.strips.states[i].f0, s[i].f0);
    }
}

TEST(EnvelopeColour, APartialScanColoursWithTheFramesSeen) {
    DemoChain demo(colourDemo());
    const ChainInfo& info = demo.info();
    FrameCache cache;
    const std::vector<SceneMesh> meshes = plateMeshes(info, "coarse");
    ChainView v;
    v.colorBy = "max:strain";
    const QuantitySpec q = colorQuantity(info, v);
    RunScan run;
    ChainFrame f = chainFrame(demo, "demo", 0, v, cache, meshes, &run);  // nothing scanned yet
    for (uint8_t visible : f.scene.strips.visible) EXPECT_EQ(visible, 0);
    std::vector<StripState> states;
    for (size_t k = 0; k < 4; ++k) {
        demo.readFrame(k, states, q.field);
        showQuantity(info, q, states);
        run.add(info, states, q);
    }
    const EnvelopeResult first4 = computeEnvelope(demo, q, {info.frameTimes[0], info.frameTimes[3]});
    f = chainFrame(demo, "demo", 0, v, cache, meshes, &run);
    for (size_t i = 0; i < info.plateCount(); ++i) {
        EXPECT_EQ(f.scene.strips.visible[i], 1);
        EXPECT_EQ(f.scene.strips.states[i].f0, first4.max[i]);
    }
}
