// Round ticks for an axis or a colour bar, and their labels in one notation.
//
// The ticks are the multiples of a step of 1, 2 or 5 times a power of ten; by default 5 to 7
// of them (TickOptions::count, the wanted number, give or take one). Two kinds of range:
//
//   widenedTicks   an automatic range (a run's range, a plot's data): widened to the smallest
//                  range whose ends are ticks of a step that gives count +- 1 ticks. It always
//                  exists; a range symmetric about zero stays symmetric (an odd count). When
//                  the enclosing ticks are too few, a step more is added at the end away from
//                  zero (0..14.5 becomes 0..20 by 5: 0..16 by 2 is 9 ticks, 0..15 by 5 only 4).
//   ticksInside    a range the user gave (range=fixed): kept as it is, the ticks inside it or
//                  at its ends; count +- 1 of them where a 1-2-5 step gives that, else the
//                  count nearest to it (a range 3.9 steps wide has 4 or 9, never 5..7), the
//                  coarser step of two as near.
//
// Labels: one notation and one number of decimals for all ticks, never "-0". With
// NumberFormat::Auto, when the largest tick is below 1e-3 or from 1e5 on, the labels are
// mantissas and the power of ten goes once into the title: ticks 0, 2e-9, 4e-9 are labelled
// 0, 2, 4 with exponent -9, and scaledTitle("curvature [1/m]", -9) is
// "curvature [×10⁻⁹ 1/m]". Fixed: never an exponent ("0.000000002"); Scientific: always the
// largest tick's decade (0.5 and 1.5 read 5 and 15 with ×10⁻¹).
//
// How to use:
//   AxisTicks t = widenedTicks(-6.4e-9, 6.1e-9);     // lo -8e-9, hi 8e-9, step 4e-9, 5 ticks
//   t.labels;                                         // {"-8", "-4", "0", "4", "8"}, t.exponent -9
//   std::string title = scaledTitle("curvature [1/m]", t.exponent);
//   AxisTicks u = ticksInside(0, 237, {6, NumberFormat::Fixed});   // 0, 50, .., 200 in 0..237
#pragma once

#include <string>
#include <vector>

namespace stripview {

enum class NumberFormat { Auto, Fixed, Scientific };
const char* numberFormatName(NumberFormat f);  // "auto", "fixed", "scientific"

struct TickOptions {
    int count = 6;  // the ticks wanted, give or take one (clamped to 3..15)
    NumberFormat format = NumberFormat::Auto;
    bool operator==(const TickOptions& o) const { return count == o.count && format == o.format; }
};

struct AxisTicks {
    double lo = 0, hi = 1;            // the axis's range (widened, or as given)
    double step = 0;                  // 1, 2 or 5 times 10^k; 0 when there are no ticks
    std::vector<double> values;       // ascending multiples of step; zero is +0
    std::vector<std::string> labels;  // values / 10^exponent, one notation
    int exponent = 0;                 // 0: the labels are the values themselves
};

// lo < hi, both finite (else the range 0..1 is used; lo == hi: one unit either side).
AxisTicks widenedTicks(double lo, double hi, const TickOptions& options = {});
AxisTicks ticksInside(double lo, double hi, const TickOptions& options = {});

// "×10⁻⁹" ("" for 0): the power of ten a title carries.
std::string powerOfTen(int exponent);
// The title with the power of ten put in its unit's brackets: "curvature [1/m]" ->
// "curvature [×10⁻⁹ 1/m]", "strain" -> "strain [×10⁻³]"; unchanged for exponent 0.
std::string scaledTitle(const std::string& title, int exponent);

}  // namespace stripview
