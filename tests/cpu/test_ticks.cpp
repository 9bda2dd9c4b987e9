// Round ticks (io/ticks.hpp) over ranges from 1e-9 to 1e9, signed and unsigned: 5 to 7 of them
// by default, on a 1-2-5 step, round, sorted, no "-0", one notation with the power of ten in
// the title; automatic ranges widened to ticks, given ranges kept.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/ticks.hpp"

using namespace stripview;

namespace ticks_test {

// step = m * 10^k with m in {1, 2, 5}.
bool oneTwoFive(double step) {
    const double k = std::floor(std::log10(step) + 1e-9), m = step / std::pow(10.0, k);
    return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

// Every property that holds for any range; `widened`: the ends are ticks and hold [lo, hi].
void checkTicks(const AxisTicks& t, double lo, double hi, bool widened, int fewest, int most) {
    SCOPED_TRACE(::testing::Message() << "range " << lo << " .. " << hi << " step " << t.step);
    ASSERT_GE(int(t.values.size()), fewest);
    ASSERT_LE(int(t.values.size()), most);
    ASSERT_EQ(t.labels.size(), t.values.size());
    EXPECT_TRUE(oneTwoFive(t.step));
    for (size_t i = 0; i < t.values.size(); ++i) {
        const double q = t.values[i] / t.step;
        EXPECT_NEAR(q, std::round(q), 1e-9 * std::max(1.0, std::abs(q))) << "not a multiple of the step";
        if (i) EXPECT_NEAR(t.values[i] - t.values[i - 1], t.step, t.step * 1e-9);
        EXPECT_FALSE(t.labels[i][0] == '-' && t.labels[i].find_first_of("123456789") == std::string::npos)
            << "a negative zero: " << t.labels[i];
        EXPECT_EQ(t.labels[i].find('e'), std::string::npos) << "an exponent on a tick: " << t.labels[i];
        // The label reads back to the value in the title's power of ten.
        EXPECT_NEAR(std::stod(t.labels[i]) * std::pow(10.0, t.exponent), t.values[i], t.step * 1e-6) << t.labels[i];
        if (t.values[i] == 0) EXPECT_FALSE(std::signbit(t.values[i]));
    }
    if (widened) {
        EXPECT_LE(t.lo, lo);
        EXPECT_GE(t.hi, hi);
        EXPECT_EQ(t.values.front(), t.lo);
        EXPECT_EQ(t.values.back(), t.hi);
        // Never wider than needed: a step short of the data at either end's tick more.
        EXPECT_LT(t.hi - t.lo, (hi - lo) + 3 * t.step);
    } else {
        EXPECT_EQ(t.lo, lo);
        EXPECT_EQ(t.hi, hi);
        EXPECT_GE(t.values.front(), lo);
        EXPECT_LE(t.values.back(), hi);
    }
    // The labels' magnitudes stay readable: no label longer than 12 characters.
    for (const std::string& l : t.labels) EXPECT_LE(l.size(), 12u) << l;
}

// Random ranges of every magnitude 1e-9 .. 1e9: unsigned (0..x, x..y), signed (-x..y),
// negative (-y..-x) and symmetric (-x..x).
TEST(Ticks, WidenedRangesHaveFiveToSevenRoundTicks) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> decade(-9, 9), unit(0, 1);
    for (int i = 0; i < 20000; ++i) {
        const double x = std::pow(10.0, decade(rng));
        double lo = 0, hi = x;
        switch (i % 5) {
            case 0: break;
            case 1: lo = x * unit(rng); break;
            case 2: lo = -x * unit(rng); break;
            case 3: lo = -x, hi = -x * unit(rng); break;
            case 4: lo = -x; break;
        }
        if (!(hi > lo)) continue;
        const AxisTicks t = widenedTicks(lo, hi);
        checkTicks(t, lo, hi, true, 5, 7);
        if (lo == -hi) {  // a symmetric range stays symmetric: zero is the middle tick
            EXPECT_EQ(t.lo, -t.hi);
            ASSERT_EQ(t.values.size() % 2, 1u);
            EXPECT_EQ(t.values[t.values.size() / 2], 0.0);
        }
        if (lo >= 0) EXPECT_GE(t.lo, 0) << "an unsigned range widened below zero";
        if (hi <= 0) EXPECT_LE(t.hi, 0) << "a negative range widened above zero";
        if (HasFailure()) break;
    }
}

// A given range is kept; where a 1-2-5 step gives 5..7 ticks inside it, that is what it has,
// and never fewer than 3 or more than 10.
TEST(Ticks, GivenRangesAreKeptWithTheTicksInside) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> decade(-9, 9), unit(0, 1);
    int inBand = 0, total = 0;
    for (int i = 0; i < 20000; ++i) {
        const double x = std::pow(10.0, decade(rng));
        const double lo = i % 2 ? -x * unit(rng) : x * unit(rng) * 0.5, hi = x;
        const AxisTicks t = ticksInside(lo, hi);
        checkTicks(t, lo, hi, false, 3, 10);
        inBand += t.values.size() >= 5 && t.values.size() <= 7;
        ++total;
        if (HasFailure()) break;
    }
    EXPECT_GT(inBand, total * 6 / 10);  // most ranges; the rest are 4 or 8..10 (the header says why)
}

TEST(Ticks, TheCountIsAnOption) {
    for (int count : {3, 4, 8, 10}) {
        const AxisTicks t = widenedTicks(0, 237, {count});
        EXPECT_GE(int(t.values.size()), count - 1) << count;
        EXPECT_LE(int(t.values.size()), count + 1) << count;
    }
}

TEST(Ticks, TheIssuesLegend) {
    // The cool-to-warm legend of a signed curvature read "-6.40e-09", "-0", ...
    const AxisTicks t = widenedTicks(-6.4e-9, 6.4e-9);  // by 2e-9 it would be 9 ticks
    EXPECT_EQ(t.exponent, -8);
    EXPECT_EQ(t.labels, (std::vector<std::string>{"-1.0", "-0.5", "0.0", "0.5", "1.0"}));
    EXPECT_EQ(scaledTitle("curvature [1/m]", t.exponent), "curvature [×10⁻⁸ 1/m]");
    EXPECT_EQ(widenedTicks(-5.5e-9, 5.5e-9).labels, (std::vector<std::string>{"-6", "-4", "-2", "0", "2", "4", "6"}));
    EXPECT_EQ(widenedTicks(0, 237).labels, (std::vector<std::string>{"0", "50", "100", "150", "200", "250"}));
    EXPECT_EQ(widenedTicks(0, 1).labels, (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
    EXPECT_EQ(widenedTicks(0, 14.5).values.back(), 20);  // 0..16 by 2 would be 9 ticks, 0..15 by 5 four
    const AxisTicks big = widenedTicks(0, 3.2e9);
    EXPECT_EQ(big.exponent, 9);
    EXPECT_EQ(big.labels.back(), "4");  // 0..3.5 by 0.5 would be 8 ticks
}

TEST(Ticks, NumberFormats) {
    const AxisTicks fixed = widenedTicks(0, 4e-9, {6, NumberFormat::Fixed});
    EXPECT_EQ(fixed.exponent, 0);
    EXPECT_EQ(fixed.labels.back(), "0.000000004");
    const AxisTicks sci = widenedTicks(0, 1.5, {6, NumberFormat::Scientific});
    EXPECT_EQ(sci.exponent, 0);  // the largest tick, 1.5, is of decade 0
    const AxisTicks sci2 = widenedTicks(0, 0.5, {6, NumberFormat::Scientific});
    EXPECT_EQ(sci2.exponent, -1);
    EXPECT_EQ(sci2.labels.back(), "5");
    EXPECT_EQ(widenedTicks(0, 1e6, {6, NumberFormat::Auto}).exponent, 6);
    EXPECT_EQ(widenedTicks(0, 5e4, {6, NumberFormat::Auto}).exponent, 0);
}

TEST(Ticks, TitlesCarryThePowerOfTen) {
    EXPECT_EQ(powerOfTen(0), "");
    EXPECT_EQ(powerOfTen(-12), "×10⁻¹²");
    EXPECT_EQ(powerOfTen(9), "×10⁹");
    EXPECT_EQ(scaledTitle("stress [MPa]", 3), "stress [×10³ MPa]");
    EXPECT_EQ(scaledTitle("strain", -3), "strain [×10⁻³]");
    EXPECT_EQ(scaledTitle("strain", 0), "strain");
}

TEST(Ticks, DegenerateRanges) {
    const AxisTicks c = widenedTicks(5, 5);  // a constant field
    EXPECT_LT(c.lo, 5);
    EXPECT_GT(c.hi, 5);
    const AxisTicks n = widenedTicks(NAN, 1);
    EXPECT_EQ(n.lo, 0);
    EXPECT_EQ(n.hi, 1);
}

}  // namespace ticks_test
