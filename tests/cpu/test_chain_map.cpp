// Chain maps: by plate against the plates' values frame by frame, rows taken together as the
// peak of their frames, and the path positions of plates on a known loop (a circle) against
// their arc length from the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "analysis/chain_map.hpp"
#include "chain/demo_chain.hpp"
#include "chain/memory_source.hpp"
#include "io/ticks.hpp"
#include "support/small_demo.hpp"

using namespace stripview;

namespace {

DemoParams mapDemo() { return test::smallDemo(24, false); }

double peakOf(double a, double b) { return std::abs(b) > std::abs(a) ? b : a; }

}  // namespace

TEST(ChainMap, ByPlateIsEachPlatesValueAndGroupsTakeThePeak) {
    DemoChain demo(mapDemo());
    const ChainInfo& info = demo.info();
    const QuantitySpec q = parseQuantitySpec(info, "field:stress");
    const ChainMap m = computeChainMap(demo, q, MapAxis::Plate);
    ASSERT_EQ(m.rows, info.frameCount());
    ASSERT_EQ(m.columns, info.plateCount());
    std::vector<StripState> s;
    std::vector<std::vector<double>> v(info.frameCount());
    for (size_t k = 0; k < info.frameCount(); ++k) {
        demo.readFrame(k, s, q.field);
        for (size_t i = 0; i < s.size(); ++i) {
            v[k].push_back(plateQuantity(info, i, s[i], q));
            EXPECT_EQ(m.at(k, i), v[k][i]);
        }
    }
    const ChainMap g = computeChainMap(demo, q, MapAxis::Plate, 400, {}, {}, 5);  // 24 frames -> 5 rows of 5
    ASSERT_EQ(g.rows, 5u);
    EXPECT_EQ(g.frame, (std::vector<size_t>{0, 5, 10, 15, 20}));
    for (size_t r = 0; r < g.rows; ++r)
        for (size_t i = 0; i < info.plateCount(); ++i) {
            double p = v[5 * r][i];
            for (size_t k = 5 * r + 1; k < std::min<size_t>(5 * r + 5, info.frameCount()); ++k) p = peakOf(p, v[k][i]);
            EXPECT_EQ(g.at(r, i), p) << "row " << r << " plate " << i;
        }
}

TEST(ChainMap, PathPositionsOnACircleAreArcLengthsFromTheReference) {
    // 40 plates on a circle of radius 0.1 in the x-z plane (not the x-y one), counter-clockwise
    // seen from +y, plate 0's midpoint a little past the point of largest x (angle 0.01 rad).
    const size_t n = 40;
    const double R = 0.1, a0 = 0.01 - M_PI / double(n);
    std::vector<StripState> states(n);
    for (size_t i = 0; i < n; ++i) {
        const double a = a0 + 2 * M_PI * double(i) / double(n), b = a + 2 * M_PI / double(n);
        states[i].A = {R * std::cos(a), 0.0, R * std::sin(a)};
        states[i].B = {R * std::cos(b), 0.0, R * std::sin(b)};
    }
    const PathFrame f = pathFrame(states);
    EXPECT_NEAR(std::abs(f.normal.y), 1.0, 1e-12);
    double loop = 0;
    const std::vector<double> pos = pathPositions(states, f, loop);
    // The midpoints form a regular 40-gon: side 2 r sin(pi / n), r the midpoints' radius.
    const double r = R * std::cos(M_PI / double(n)), side = 2 * r * std::sin(M_PI / double(n));
    EXPECT_NEAR(loop, double(n) * side, 1e-12);
    // Plate 0's midpoint has the largest x (angle a0 + pi/n): the reference, position 0.
    EXPECT_NEAR(pos[0], 0.0, 1e-12);
    for (size_t i = 1; i < n; ++i) EXPECT_NEAR(pos[i], double(i) * side, 1e-12) << "plate " << i;
    // A frame later the plates moved on by a third of a side: the positions are fixed in space,
    // so each plate's position grows by that much (the origin is the loop point nearest R).
    std::vector<StripState> moved = states;
    const double da = 2 * M_PI / double(n) / 3;
    for (StripState& s : moved) {
        const auto turn = [&](glm::dvec3 p) {
            return glm::dvec3(p.x * std::cos(da) - p.z * std::sin(da), 0.0, p.x * std::sin(da) + p.z * std::cos(da));
        };
        s.A = turn(s.A);
        s.B = turn(s.B);
    }
    const std::vector<double> later = pathPositions(moved, f, loop);
    for (size_t i = 0; i + 1 < n; ++i) EXPECT_NEAR(later[i], pos[i] + side / 3, 0.01 * side) << "plate " << i;
}

// The map's colour bar says what it shows and has the legend's round ticks: a global range is
// widened to them (as a chain view's), and the label is drawn over the bar.
TEST(ChainMap, TheColourBarHasItsLabelAndRoundTicks) {
    DemoChain demo(mapDemo());
    const ChainInfo& info = demo.info();
    const QuantitySpec q = parseQuantitySpec(info, "field:stress");
    const ChainMap m = computeChainMap(demo, q, MapAxis::Plate);
    HeatmapPlot p = chainMapPlot(m, info, MapRange::Global, ColorMap::Batlow);
    EXPECT_EQ(p.barLabel, "stress [MPa]");
    double lo = INFINITY, hi = -INFINITY;
    for (double v : m.values) lo = std::min(lo, v), hi = std::max(hi, v);
    const AxisTicks t = widenedTicks(lo, hi);
    EXPECT_EQ(p.min, t.lo);
    EXPECT_EQ(p.max, t.hi);
    // The label's pixels: the picture with it against the same without, above the bar only.
    const Image with = heatmapImage(p, 480, 300);
    p.barLabel.clear();
    const Image without = heatmapImage(p, 480, 300);
    const PlotArea a = heatmapArea(p, 480, 300);
    int changed = 0, elsewhere = 0;
    for (int y = 0; y < 300; ++y)
        for (int x = 0; x < 480; ++x) {
            const bool differs = std::memcmp(pixelAt(with, x, y), pixelAt(without, x, y), 4) != 0;
            (y < a.y0 && x > a.x1 ? changed : elsewhere) += differs;
        }
    EXPECT_GT(changed, 20);
    EXPECT_EQ(elsewhere, 0);
}

// --range symmetric and auto, as render's: a signed quantity (twist) on a diverging map is
// centred at zero by default (auto); on a sequential one auto is the global range.
TEST(ChainMap, AutoCentresASignedQuantityOnADivergingMap) {
    DemoChain demo(mapDemo());
    const ChainInfo& info = demo.info();
    ChainMap m;  // a twist map from -1 to 3
    m.quantity = parseQuantitySpec(info, "twist");
    m.rows = m.columns = 2;
    m.values = {-1, 3, 0.5, 2};
    m.time = {0, 1};
    m.frame = {0, 1};
    const HeatmapPlot global = chainMapPlot(m, info, MapRange::Global, ColorMap::Viridis);
    ASSERT_NE(global.min, -global.max);
    const HeatmapPlot centred = chainMapPlot(m, info, MapRange::Auto, ColorMap::CoolWarm);
    EXPECT_EQ(centred.min, -centred.max);
    EXPECT_GE(centred.max, 3);
    EXPECT_NE(centred.title.find("centred at 0"), std::string::npos) << centred.title;
    const HeatmapPlot sym = chainMapPlot(m, info, MapRange::Symmetric, ColorMap::Viridis);
    EXPECT_EQ(sym.min, centred.min);
    EXPECT_EQ(sym.max, centred.max);
    const HeatmapPlot autoSeq = chainMapPlot(m, info, MapRange::Auto, ColorMap::Viridis);
    EXPECT_EQ(autoSeq.min, global.min);
    EXPECT_EQ(autoSeq.max, global.max);
    m.quantity = parseQuantitySpec(info, "field:stress");  // unsigned: global on any map
    const HeatmapPlot unsignedAuto = chainMapPlot(m, info, MapRange::Auto, ColorMap::CoolWarm);
    EXPECT_EQ(unsignedAuto.min, global.min);
}
