// The one number formatter (io/number_format.hpp): exact numbers read back bit for bit, tick
// sets share one style, -0 is never shown, NaN and Inf have one text; the legend, the status
// JSON and the plots label their ticks with it (the page's side: test_web_numbers.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>

#include <nlohmann/json.hpp>

#include "analysis/plot.hpp"
#include "analysis/plot_file.hpp"
#include "io/number_format.hpp"
#include "image/legend.hpp"
#include "viewer/viewer.hpp"

using namespace stripview;

namespace number_format_test {

using Labels = std::vector<std::string>;

uint64_t bitsOf(double v) {
    uint64_t u;
    std::memcpy(&u, &v, 8);
    return u;
}

// Every finite double is equally likely by its bits: all magnitudes, subnormals, both signs.
double randomDouble(std::mt19937_64& rng) {
    for (;;) {
        const uint64_t u = rng();
        double v;
        std::memcpy(&v, &u, 8);
        if (std::isfinite(v)) return v;
    }
}

}  // namespace number_format_test

using namespace number_format_test;

TEST(NumberFormat, ExactNumberReadsBackBitForBitAtAllMagnitudes) {
    std::mt19937_64 rng(30);
    for (int i = 0; i < 200000; ++i) {
        const double v = randomDouble(rng);
        const std::string s = exactNumber(v);
        ASSERT_EQ(bitsOf(std::strtod(s.c_str(), nullptr)), bitsOf(v)) << s;
        ASSERT_LE(s.size(), 24u) << s;  // shortest: at most 17 digits, sign, point, exponent
    }
    for (double v : {0.1, 0.25, 1e-5, 1e300, 5e-324, 123456789.0}) EXPECT_EQ(std::strtod(exactNumber(v).c_str(), nullptr), v);
    EXPECT_EQ(exactNumber(0.1), "0.1");
    EXPECT_EQ(exactNumber(0.25), "0.25");
    EXPECT_EQ(exactNumber(3.0), "3");
    EXPECT_EQ(exactNumber(-0.0), "-0");  // exact: the sign reads back too
}

TEST(NumberFormat, ExactFloatIsTheFloatsShortestText) {
    std::mt19937 rng(30);
    for (int i = 0; i < 100000; ++i) {
        uint32_t u = rng();
        float f;
        std::memcpy(&f, &u, 4);
        if (!std::isfinite(f)) continue;
        const std::string s = exactFloat(f);
        ASSERT_EQ(std::strtof(s.c_str(), nullptr), f) << s;
    }
    EXPECT_EQ(exactFloat(0.1f), "0.1");  // not 0.10000000149011612, the double's
    std::string out = "x=";
    appendExact(out, 0.5f);
    appendExact(out, 2.0);
    EXPECT_EQ(out, "x=0.52");
}

TEST(NumberFormat, ValueHasFourSignificantDigitsAndAnExponentWhenTheMagnitudeAsks) {
    EXPECT_EQ(formatValue(0.123456), "0.1235");
    EXPECT_EQ(formatValue(86.1818), "86.18");
    EXPECT_EQ(formatValue(1.5), "1.5");
    EXPECT_EQ(formatValue(100), "100");
    EXPECT_EQ(formatValue(9.99996), "10");
    EXPECT_EQ(formatValue(0.001), "0.001");
    EXPECT_EQ(formatValue(1.5e-4), "1.5e-04");
    EXPECT_EQ(formatValue(-2.31e-4, 3), "-2.31e-04");
    EXPECT_EQ(formatValue(123456), "1.235e+05");
    EXPECT_EQ(formatValue(99999), "99999");
    EXPECT_EQ(formatValue(0.0123, 3), "0.0123");
    EXPECT_EQ(formatValue(0), "0");
    for (double v : {0.123456, 1.5e-4, 123456.0, 42.0, -7.25}) EXPECT_EQ(formatValue(v), tickLabels({v}).front());
}

TEST(NumberFormat, TickSetsShareOneStyle) {
    EXPECT_EQ(tickLabels({0, 0.5, 1, 1.5}), (Labels{"0.0", "0.5", "1.0", "1.5"}));
    EXPECT_EQ(tickLabels({0, 1, 2, 3}), (Labels{"0", "1", "2", "3"}));
    EXPECT_EQ(tickLabels({0, 0.0005, 0.001, 0.0015}), (Labels{"0.0000", "0.0005", "0.0010", "0.0015"}));
    EXPECT_EQ(tickLabels({0, 2e5, 4e5, 6e5}), (Labels{"0", "2e+05", "4e+05", "6e+05"}));
    EXPECT_EQ(tickLabels({1.5e5, 2e5, 2.5e5}), (Labels{"1.5e+05", "2.0e+05", "2.5e+05"}));
    EXPECT_EQ(tickLabels({2e-4, 4e-4, 6e-4}), (Labels{"2e-04", "4e-04", "6e-04"}));
    // The gap decides where the magnitude alone would round neighbours together.
    EXPECT_EQ(tickLabels({1000.1, 1000.2, 1000.3}), (Labels{"1000.1", "1000.2", "1000.3"}));
    EXPECT_EQ(tickLabels({-20, -10, 0, 10, 20}), (Labels{"-20", "-10", "0", "10", "20"}));
    EXPECT_EQ(tickLabels({}), Labels{});
}

TEST(NumberFormat, NegativeZeroIsShownAsZero) {
    EXPECT_EQ(formatValue(-0.0), "0");
    EXPECT_EQ(tickLabels({-0.0, 1, 2}), (Labels{"0", "1", "2"}));
    // A sum of steps lands at -1e-17 where the ticks cross zero.
    EXPECT_EQ(tickLabels({-0.2, -0.1, -1e-17, 0.1}), (Labels{"-0.2", "-0.1", "0.0", "0.1"}));
    EXPECT_EQ(formatFixed(-0.00001, 4), "0.0000");
    EXPECT_EQ(formatFixed(-0.0, 1), "0.0");
    EXPECT_EQ(formatFixed(0.25, 4), "0.2500");
    EXPECT_EQ(formatFixed(-1.26, 1), "-1.3");
}

TEST(NumberFormat, NotFiniteHasOneText) {
    for (const auto& f : {+[](double v) { return formatValue(v); }, +[](double v) { return exactNumber(v); },
                          +[](double v) { return formatFixed(v, 2); }}) {
        EXPECT_EQ(f(NAN), "nan");
        EXPECT_EQ(f(INFINITY), "inf");
        EXPECT_EQ(f(-INFINITY), "-inf");
    }
    EXPECT_EQ(tickLabels({0, NAN, 1, INFINITY}), (Labels{"0", "nan", "1", "inf"}));
}

// The legend's ticks are round ones inside its range, the power of ten in the title, and the
// status JSON (the page's HTML legend) has the same labels, title and places along the bar.
TEST(NumberFormat, LegendAndStatusJsonTicksAreTheRoundTicksOfTheRange) {
    Legend l;
    l.title = "strain";
    l.min = -2.5e-4, l.max = 7.5e-4;
    const AxisTicks t = legendTicks(l);
    EXPECT_EQ(t.labels, (Labels{"-2", "0", "2", "4", "6"}));
    EXPECT_EQ(t.exponent, -4);
    EXPECT_EQ(legendTitle(l), "strain [×10⁻⁴]");
    ViewerStatus st;
    st.legend = l;
    const nlohmann::json j = nlohmann::json::parse(statusJson(st));
    EXPECT_EQ(j["legend"]["ticks"].get<Labels>(), t.labels);
    EXPECT_EQ(j["legend"]["title"], "strain [×10⁻⁴]");
    ASSERT_EQ(j["legend"]["at"].size(), 5u);
    EXPECT_DOUBLE_EQ(j["legend"]["at"][0].get<double>(), 0.05);  // -2e-4 in -2.5e-4 .. 7.5e-4
    EXPECT_DOUBLE_EQ(j["legend"]["at"][1].get<double>(), 0.25);
}

TEST(NumberFormat, PickReadoutUsesTheFormatter) {
    PickedPlate p;
    p.plate = 561, p.type = "8.7 mm", p.strain = 2.3141e-4, p.twist = 0.001, p.du0 = -0.0, p.du1 = 0.5;
    p.field = "stress", p.unit = "MPa", p.f0 = 12.3456, p.f1 = 123456;
    EXPECT_EQ(describePick(p),
              "plate 561 (8.7 mm): strain 2.31e-04, twist 0.001 rad, slopes 0 0.5, stress 12.35..1.235e+05 MPa");
    p.valid = false;
    EXPECT_EQ(describePick(p), "plate 561: no valid state in this frame");
}

TEST(NumberFormat, SvgPlotTicksAreTheTickLabelsOfTheirAxis) {
    LinePlot plot;
    plot.xLabel = "time [s]";
    plot.panels.push_back({"strain", {{"plate 1", {0, 0.5, 1, 1.5, 2}, {0, 2e-4, 5e-4, 3e-4, 1e-4}}}});
    if (!drawsPlotDocuments()) GTEST_SKIP() << "built without Cairo: no SVG";
    const std::string svg = plotDocument(linePlotLayout(plot, 900, 600), PlotDocument::Svg);
    for (const std::string& t : ticksInside(0, 2, {8}).labels) EXPECT_NE(svg.find(">" + t + "</text>"), std::string::npos) << t;
    EXPECT_NE(svg.find(">1.0</text>"), std::string::npos);  // x ticks 0.0 .. 2.0 in steps of 0.5 look alike
    // The y axis (0, 1e-4, .., 5e-4 reads 0, 1, .., 5): its power of ten once, in its label, not on every tick.
    EXPECT_NE(svg.find(">strain [×10⁻⁴]</text>"), std::string::npos);
    EXPECT_EQ(svg.find("e-0"), std::string::npos);
}
