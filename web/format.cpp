// The page's numbers as text (web/plots.js's uPlot axes, web/chain-map.js's readout,
// web/controls.js's status line): io/number_format.hpp, the formatter of the legend, the PNG and
// SVG plots and every native readout, so the page formats no number in JavaScript. Numbers
// come in as doubles (arguments, or a Float64Array in the module's memory), never as text.
//
// Strings returned live until the next call of this file that returns one.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <emscripten.h>
#include <nlohmann/json.hpp>

#include "analysis/plot.hpp"
#include "io/number_format.hpp"

namespace {

const char* keep(std::string s) {
    static std::string text;
    text = std::move(s);
    return text.c_str();
}

}  // namespace

extern "C" {

// The labels of `count` ticks at `values` (a Float64Array's bytes) as a JSON array of strings,
// one style for the set (tickLabels); a tick that is not finite (uPlot's null) is "".
EMSCRIPTEN_KEEPALIVE const char* sv_tick_labels(const double* values, int count) {
    std::vector<double> finite;
    for (int i = 0; i < count; ++i)
        if (std::isfinite(values[i])) finite.push_back(values[i]);
    const std::vector<std::string> labels = stripview::tickLabels(finite);
    nlohmann::json out = nlohmann::json::array();
    size_t next = 0;
    for (int i = 0; i < count; ++i) out.push_back(std::isfinite(values[i]) ? labels[next++] : std::string());
    return keep(out.dump());
}

// A readout of `v`: formatValue(v, significant); "–" for a value that is not finite (no data).
EMSCRIPTEN_KEEPALIVE const char* sv_format_value(double v, int significant) {
    return keep(std::isfinite(v) ? stripview::formatValue(v, significant) : "–");
}

// `v` with `decimals` digits after the point (times, sizes, rates): formatFixed.
EMSCRIPTEN_KEEPALIVE const char* sv_format_fixed(double v, int decimals) {
    return keep(stripview::formatFixed(v, decimals));
}

// The curves' colours (analysis/plot.hpp's seriesColor: Okabe-Ito) as a JSON array of "#rrggbb".
EMSCRIPTEN_KEEPALIVE const char* sv_series_colors() {
    nlohmann::json out = nlohmann::json::array();
    for (size_t i = 0; i < size_t(stripview::kCategoricalColors); ++i) {
        uint8_t c[3];
        stripview::seriesColor(i, c);
        char hex[8];
        std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c[0], c[1], c[2]);
        out.push_back(hex);
    }
    return keep(out.dump());
}

// The shortest text that reads back to `v` exactly (exactNumber): a number the page sets
// (the time from a chart or the map) goes to sv_set as this.
EMSCRIPTEN_KEEPALIVE const char* sv_exact_number(double v) { return keep(stripview::exactNumber(v)); }

}  // extern "C"
