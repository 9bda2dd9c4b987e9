// The plots' layout as data (analysis/plot.hpp): the legend beside the axes rather than over
// the curves, curves split at gaps, a heatmap's cells over heatmapArea, and the drawn picture
// and documents of one layout (analysis/plot_file.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <string>

#include "analysis/plot.hpp"
#include "analysis/plot_file.hpp"

using namespace stripview;

namespace plot_layout_test {

// Two curves rising into the top right corner, where a legend inside the axes would sit.
LinePlot risingPlot() {
    LinePlot p;
    p.title = "rising";
    p.xLabel = "time [s]";
    PlotPanel panel{"strain", {}};
    for (int k = 0; k < 2; ++k) {
        PlotSeries s{"plate " + std::to_string(560 + k), {}, {}};
        for (int i = 0; i <= 50; ++i) s.x.push_back(i * 0.02), s.y.push_back(std::exp(i * 0.1) * (1 + 0.1 * k));
        panel.series.push_back(s);
    }
    p.panels.push_back(panel);
    return p;
}

bool sameColor(PlotRgba a, PlotRgba b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(PlotLayout, TheLegendSitsRightOfTheAxesNotOverTheCurves) {
    const PlotLayout L = linePlotLayout(risingPlot(), 900, 600);
    double curvesRight = 0, frameRight = 0, legendLeft = INFINITY;
    int labels = 0, swatches = 0;
    uint8_t c0[3];
    seriesColor(0, c0);
    for (const PlotItem& item : L.items) {
        if (const auto* s = std::get_if<PlotStroke>(&item))
            for (size_t i = 0; i < s->xy.size(); i += 2) curvesRight = std::max(curvesRight, s->xy[i] + s->width / 2);
        if (const auto* f = std::get_if<PlotFill>(&item)) {
            if (sameColor(f->color, {110, 110, 116, 255}) && f->y1 - f->y0 > 100) frameRight = std::max(frameRight, f->x1);
            if (sameColor(f->color, {c0[0], c0[1], c0[2], 255})) legendLeft = std::min(legendLeft, f->x0), ++swatches;
        }
        if (const auto* t = std::get_if<PlotText>(&item); t && t->text.rfind("plate 56", 0) == 0) {
            legendLeft = std::min(legendLeft, double(t->x));
            ++labels;
        }
    }
    EXPECT_EQ(labels, 2);
    EXPECT_EQ(swatches, 1);
    EXPECT_GT(curvesRight, 600) << "the curves reach the right of the axes";
    EXPECT_LE(curvesRight, frameRight + 1);
    EXPECT_GT(legendLeft, frameRight) << "the legend is outside the data area";
    EXPECT_LT(legendLeft, 900);
}

TEST(PlotLayout, ACurveBreaksAtGapsAndALonePointIsADot) {
    LinePlot p;
    p.panels.push_back({"y", {{"a", {0, 1, 2, 3, 4, 5}, {1, 2, NAN, 3, 4, NAN}}, {"b", {0}, {2}}}});
    const PlotLayout L = linePlotLayout(p, 640, 400);
    std::vector<size_t> points;
    for (const PlotItem& item : L.items)
        if (const auto* s = std::get_if<PlotStroke>(&item)) points.push_back(s->xy.size() / 2);
    EXPECT_EQ(points, (std::vector<size_t>{2, 2, 1}));
}

// A run of many more points than pixel columns keeps per column its first, lowest, highest and
// last point: at most 4 per column, the same extremes.
TEST(PlotLayout, ALongCurveKeepsFourPointsPerPixelColumn) {
    PlotSeries s{"a", {}, {}};
    for (int i = 0; i < 200000; ++i) s.x.push_back(i), s.y.push_back(std::sin(i * 0.001) + (i == 123457 ? 5 : 0));
    LinePlot p;
    p.panels.push_back({"y", {s}});
    const PlotLayout L = linePlotLayout(p, 800, 400);
    const PlotStroke* stroke = nullptr;
    for (const PlotItem& item : L.items)
        if (std::holds_alternative<PlotStroke>(item)) stroke = &std::get<PlotStroke>(item);
    ASSERT_NE(stroke, nullptr);
    const size_t n = stroke->xy.size() / 2;
    EXPECT_LE(n, 4u * 800);
    EXPECT_GT(n, 2u * 600);
    double top = INFINITY, bottom = -INFINITY, lastX = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
        top = std::min(top, stroke->xy[2 * i + 1]), bottom = std::max(bottom, stroke->xy[2 * i + 1]);
        EXPECT_GE(stroke->xy[2 * i], lastX) << "in order";
        lastX = stroke->xy[2 * i];
    }
    // The one-point spike (5 over a sine of amplitude 1) is kept: the curve spans most of the
    // axes' height (without it, about 2 / 6 of it).
    EXPECT_GT(bottom - top, 200);
}

TEST(PlotLayout, TheHeatmapCellsCoverItsArea) {
    HeatmapPlot m;
    m.rows = 3, m.columns = 4;
    m.values = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, NAN};
    m.min = 0, m.max = 10;
    const PlotLayout L = heatmapLayout(m, 480, 300);
    const PlotArea a = heatmapArea(m, 480, 300);
    const auto* cells = std::get_if<PlotCells>(&L.items.at(0));
    ASSERT_NE(cells, nullptr);
    EXPECT_EQ(cells->cells.width, 4);
    EXPECT_EQ(cells->cells.height, 3);
    EXPECT_EQ(cells->x0, a.x0);
    EXPECT_EQ(cells->y1, a.y1);
    // The drawn picture shows the cell under each pixel's centre: the empty (NaN) one grey.
    const Image img = drawPlot(L);
    const uint8_t* p = pixelAt(img, a.x1 - 2, a.y1 - 2);
    EXPECT_EQ(int(p[0]), 215);
    EXPECT_EQ(int(p[1]), 215);
    const uint8_t* q = pixelAt(img, a.x0 + 1, a.y0 + 1);  // value 0: viridis' dark purple
    EXPECT_LT(int(q[1]), 30);
}

// The share of pixels of a and b whose largest channel difference is above `tolerance`.
double differingShare(const Image& a, const Image& b, int tolerance) {
    size_t n = 0;
    for (size_t p = 0; p < a.rgba.size(); p += 4) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[p + c]) - int(b.rgba[p + c])));
        n += d > tolerance;
    }
    return double(n) / double(a.rgba.size() / 4);
}

HeatmapPlot gradientMap() {
    HeatmapPlot m;
    m.title = "stress [MPa], by plate";
    m.xLabel = "plate", m.yLabel = "time [s]", m.barLabel = "stress [MPa]";
    m.rows = 40, m.columns = 120;
    for (size_t r = 0; r < m.rows; ++r)
        for (size_t c = 0; c < m.columns; ++c) m.values.push_back(std::sin(0.05 * double(c) + 0.2 * double(r)) * 250 + 250);
    m.xMin = 0, m.xMax = 120, m.yMin = 0, m.yMax = 2, m.min = 0, m.max = 500;
    return m;
}

// The browser's drawer (rasterPlot, the page's chain map corner) and Cairo's put one layout
// at the same pixels: they differ only at the glyphs' antialiased edges (stb_truetype's
// coverage against FreeType's) and the curves' (stepped squares against Cairo's strokes).
TEST(PlotLayout, TheBrowsersDrawerDrawsALayoutAsCairoDoes) {
    if (!drawsPlotDocuments()) GTEST_SKIP() << "built without Cairo: rasterPlot is drawPlot";
    for (const auto& [w, h] : {std::pair{216, 120}, std::pair{640, 400}}) {
        const PlotLayout m = heatmapLayout(gradientMap(), w, h);
        const double share = differingShare(drawPlot(m), rasterPlot(m), 24);
        std::printf("map %dx%d: %.4f\n", w, h, share);
        EXPECT_LT(share, 0.02) << w << "x" << h;
    }
    const PlotLayout l = linePlotLayout(risingPlot(), 640, 400);
    const double share = differingShare(drawPlot(l), rasterPlot(l), 24);
    std::printf("lines: %.4f\n", share);
    EXPECT_LT(share, 0.03);
}

TEST(PlotLayout, OneLayoutIsAPdfAndAnSvg) {
    if (!drawsPlotDocuments()) GTEST_SKIP() << "built without Cairo: no SVG or PDF";
    const PlotLayout L = linePlotLayout(risingPlot(), 900, 600);
    const std::string pdf = plotDocument(L, PlotDocument::Pdf), svg = plotDocument(L, PlotDocument::Svg);
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
    EXPECT_NE(pdf.find("%%EOF", pdf.size() - 8), std::string::npos);
    EXPECT_NE(pdf.find("/FontFile2"), std::string::npos) << "the font's subset is embedded (TrueType)";
    EXPECT_NE(svg.find("viewBox=\"0 0 900 600\""), std::string::npos);
    EXPECT_NE(svg.find("<title>rising</title>"), std::string::npos);
    EXPECT_EQ(plotFileKinds(), (std::vector<std::string>{"png", "jpg", "jpeg", "svg", "pdf"}));
}

}  // namespace plot_layout_test
