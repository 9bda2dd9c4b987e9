// Every number stripview shows, written one way: the legend's and the plots' tick labels (PNG,
// SVG, the web page's uPlot axes through web/format.cpp), readouts (a picked plate, the chain
// map's cell, the status line) and the exact numbers of states, CSV and mesh files. Through
// {fmt} (Debian libfmt-dev, header-only), natively and in the browser build alike.
//
//   formatValue(0.123456)          // "0.1235": 4 significant digits, trailing zeros dropped
//   formatValue(1.5e-4)            // "1.5e-04": exponent form below 1e-3 and from 1e5 on
//   tickLabels({0, 0.5, 1, 1.5})   // {"0.0", "0.5", "1.0", "1.5"}: one style for the set
//   tickLabels({0, 2e5, 4e5})      // {"0", "2e+05", "4e+05"}
//   formatFixed(0.25, 4)           // "0.2500": a time, "t = 0.2500 s"
//   exactNumber(0.1)               // "0.1": the shortest text that reads back exactly
//
// The style: a value of magnitude in [1e-3, 1e5) (or zero) in fixed notation, others as
// mantissa and a signed two-digit exponent ("1.5e-04", as printf's %e); never "-0" (a
// negative zero, or a negative value rounded to zero, is "0"); "nan", "inf", "-inf" for
// values that are not finite.
#pragma once

#include <string>
#include <vector>

namespace stripview {

// A readout: up to `significant` (1..17) significant digits, trailing zeros dropped.
// The same text as tickLabels({v}, significant)[0].
std::string formatValue(double v, int significant = 4);

// Labels for a set of axis or legend ticks, in their order: one notation and one number of
// decimals for all (so 0.5, 1.0, 1.5 look alike), as many as the largest magnitude needs for
// `significant` digits and the smallest gap between neighbours needs to tell them apart, then
// the trailing zeros every label has dropped. A tick within 1e-9 of that gap from zero is 0.
std::vector<std::string> tickLabels(const std::vector<double>& ticks, int significant = 4);

// Fixed notation with `decimals` (0..17) digits after the point: times and sizes.
std::string formatFixed(double v, int decimals);

// The shortest text that reads back (strtod, std::from_chars) to the same double, e.g. in a
// state ("time=0.25"), a CSV cell or a mesh file; "nan", "inf", "-inf" otherwise. exactFloat:
// the same for a float (0.1f is "0.1", not its double's "0.10000000149011612").
std::string exactNumber(double v);
std::string exactFloat(float v);
// The same, appended to `out` (the mesh writers: no string per number).
void appendExact(std::string& out, double v);
void appendExact(std::string& out, float v);

}  // namespace stripview
