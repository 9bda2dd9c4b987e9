#include "analysis/plot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/number_format.hpp"
#include "io/ticks.hpp"
#include "image/font.hpp"

namespace stripview {

namespace {

constexpr PlotRgba kInk{30, 30, 34}, kGrid{225, 225, 228}, kFrame{110, 110, 116}, kEmpty{215, 215, 215};

void checkSize(int width, int height) {
    if (width < 160 || height < 120 || width > 8192 || height > 8192)
        throw std::invalid_argument("plot size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " out of range (160x120 .. 8192x8192)");
}

// A plot's text size and the spacings and strokes that go with it: proportional to the
// picture's smaller side (640 px: 13 px text), s the unit of strokes (1 per 10 px of text).
struct TextSizes {
    float px;
    int s, lineH, pad, middle;  // middle: a line's top to the middle of its digits
};
TextSizes plotText(int width, int height) {
    TextSizes t;
    t.px = std::max(10.0f, float(std::min(width, height)) / 48.0f);
    const FontMetrics m = fontMetrics(t.px);
    t.s = std::max(1, int(std::lround(t.px / 10)));
    t.lineH = int(std::ceil(m.lineHeight + t.px * 0.15f));
    t.pad = std::max(2, int(std::lround(t.px / 2)));
    t.middle = int(std::lround(m.ascent - m.capHeight / 2));
    return t;
}

struct Range {
    double lo = 0, hi = 1;
};

// The finite extent of values, never empty and never zero wide.
Range extent(const std::vector<const std::vector<double>*>& lists, bool pad) {
    double lo = INFINITY, hi = -INFINITY;
    for (const std::vector<double>* l : lists)
        for (double v : *l)
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(lo <= hi)) return {0, 1};
    if (hi == lo) {
        const double d = lo == 0 ? 1 : std::abs(lo) * 0.01;
        return {lo - d, hi + d};
    }
    const double m = pad ? (hi - lo) * 0.05 : 0;
    return {lo - m, hi + m};
}

// An axis's round ticks inside its range and their labels (io/ticks.hpp: one notation for the
// set, a power of ten in the axis's label rather than on every tick: axisLabel).
AxisTicks axisTicks(double lo, double hi, int count) { return ticksInside(lo, hi, {count}); }

std::string axisLabel(const std::string& label, const AxisTicks& t) { return scaledTitle(label, t.exponent); }

// A heatmap axis's ticks: 8 wanted, fewer where their labels would touch on an axis `length`
// pixels long (a small map); `along`: a label's extent along the axis.
template <class Along>
AxisTicks fittedTicks(double lo, double hi, int length, Along along) {
    AxisTicks t;
    for (int count = 8; count >= 3; --count) {
        t = axisTicks(lo, hi, count);
        int need = 0;
        for (const std::string& l : t.labels) need = std::max(need, along(l));
        if (need * int(t.values.size()) <= length) break;
    }
    return t;
}

// The colour bar's round ticks inside its range, as the legend's (io/ticks.hpp).
AxisTicks barTicks(const HeatmapPlot& map) { return ticksInside(map.min, map.max); }

// Where things go, in pixels.
struct PanelBox {
    int x0, y0, x1, y1;  // the axes' box
    Range x, y;
};

struct LineLayout {
    TextSizes t;
    int legendX = 0;  // the legends' left edge, right of the axes
    std::vector<PanelBox> panels;
};

// The legend's column: a swatch (2 pads) and a pad each side of it, then the longest label.
int legendWidth(const LinePlot& plot, const TextSizes& t) {
    int w = 0;
    for (const PlotPanel& p : plot.panels)
        for (const PlotSeries& s : p.series) w = std::max(w, textWidth(s.label, t.px));
    return w == 0 ? 0 : 4 * t.pad + w;
}

LineLayout layoutLines(const LinePlot& plot, int width, int height) {
    LineLayout L;
    L.t = plotText(width, height);
    const TextSizes& t = L.t;
    std::vector<const std::vector<double>*> xs;
    for (const PlotPanel& p : plot.panels)
        for (const PlotSeries& s : p.series) xs.push_back(&s.x);
    const Range x = extent(xs, false);
    int tickW = 0;
    std::vector<Range> ys;
    for (const PlotPanel& p : plot.panels) {
        std::vector<const std::vector<double>*> y;
        for (const PlotSeries& s : p.series) y.push_back(&s.y);
        ys.push_back(extent(y, true));
        for (const std::string& l : axisTicks(ys.back().lo, ys.back().hi, 6).labels)
            tickW = std::max(tickW, textWidth(l, t.px));
    }
    // The legend right of the axes (outside the data area); the last x tick label's half
    // fits in the gap before it.
    const int legendW = legendWidth(plot, t);
    const int left = tickW + 3 * t.pad, right = width - 2 * t.pad - (legendW ? legendW + t.pad : 0);
    L.legendX = right + 2 * t.pad;
    const int top = t.pad + (plot.title.empty() ? 0 : t.lineH + t.pad);
    const int bottom = height - (2 * t.lineH + 2 * t.pad);
    const int n = std::max<int>(1, int(plot.panels.size()));
    const int each = (bottom - top) / n;
    for (int i = 0; i < int(plot.panels.size()); ++i) {
        PanelBox b;
        b.x0 = left;
        b.x1 = right;
        b.y0 = top + i * each + t.lineH + t.pad / 2;  // the y label above the box
        b.y1 = top + (i + 1) * each - (i + 1 < n ? t.pad : 0);
        b.x = x;
        b.y = ys[size_t(i)];
        if (b.y1 - b.y0 < 3 * t.lineH || b.x1 - b.x0 < 10 * t.lineH)
            throw std::invalid_argument("plot size " + std::to_string(width) + "x" + std::to_string(height) +
                                        " too small for " + std::to_string(n) + " panels and their legends");
        L.panels.push_back(b);
    }
    return L;
}

double toX(const PanelBox& b, double v) { return b.x0 + (v - b.x.lo) / (b.x.hi - b.x.lo) * (b.x1 - 1 - b.x0); }
double toY(const PanelBox& b, double v) { return b.y1 - 1 - (v - b.y.lo) / (b.y.hi - b.y.lo) * (b.y1 - 1 - b.y0); }

PlotRgba seriesRgba(size_t i) {
    uint8_t c[3];
    seriesColor(i, c);
    return {c[0], c[1], c[2], 255};
}

enum class TextAnchor { Start, Middle, End };

// What the layouts are made of.
struct Items {
    std::vector<PlotItem>& out;
    float px;
    void fill(double x0, double y0, double x1, double y1, PlotRgba c) { out.push_back(PlotFill{x0, y0, x1, y1, c}); }
    // x: where the text starts, is centred or ends (a).
    void text(int x, int y, const std::string& s, TextAnchor a = TextAnchor::Start) {
        if (s.empty()) return;
        const int w = a == TextAnchor::Start ? 0 : textWidth(s, px);
        out.push_back(PlotText{a == TextAnchor::End ? x - w : a == TextAnchor::Middle ? x - w / 2 : x, y, s, px, kInk});
    }
    // A one-pixel frame just inside [x0, x1) x [y0, y1).
    void frame(int x0, int y0, int x1, int y1, PlotRgba c) {
        fill(x0, y0, x1, y0 + 1, c);
        fill(x0, y1 - 1, x1, y1, c);
        fill(x0, y0, x0 + 1, y1, c);
        fill(x1 - 1, y0, x1, y1, c);
    }
};

// A curve's strokes: one per run of finite points (NaN: a gap), a lone point a dot. Of the
// points that fall into one pixel column only the first, the lowest, the highest and the last
// are kept (in their order): the same line drawn, at most 4 points per pixel column however
// long the run (2^18 frames in 1000 px: 4000 points, not 262144).
void addCurve(std::vector<PlotItem>& out, const PanelBox& b, const PlotSeries& s, PlotRgba c, double width) {
    PlotStroke stroke{{}, c, width};
    struct Point {
        size_t i;  // its index in the series: the kept points' order
        double x, y;
    };
    Point keep[4];  // the open column's first, lowest, highest (y grows downwards) and last
    bool open = false;
    long column = 0;
    const auto closeColumn = [&] {
        if (!open) return;
        std::sort(keep, keep + 4, [](const Point& p, const Point& q) { return p.i < q.i; });
        for (int k = 0; k < 4; ++k)
            if (k == 0 || keep[k].i != keep[k - 1].i) stroke.xy.push_back(keep[k].x), stroke.xy.push_back(keep[k].y);
        open = false;
    };
    const auto flush = [&] {
        closeColumn();
        if (!stroke.xy.empty()) out.push_back(stroke);
        stroke.xy.clear();
    };
    for (size_t j = 0; j < s.x.size() && j < s.y.size(); ++j) {
        if (!std::isfinite(s.x[j]) || !std::isfinite(s.y[j])) {
            flush();
            continue;
        }
        const Point p{j, toX(b, s.x[j]), toY(b, s.y[j])};
        if (!open || long(std::floor(p.x)) != column) {
            closeColumn();
            column = long(std::floor(p.x));
            keep[0] = keep[1] = keep[2] = keep[3] = p;
            open = true;
            continue;
        }
        keep[3] = p;
        if (p.y > keep[1].y) keep[1] = p;
        if (p.y < keep[2].y) keep[2] = p;
    }
    flush();
}

}  // namespace

void seriesColor(size_t i, uint8_t rgb[3]) {
    const glm::vec3 c = categoricalColor(int((i + 1) % kCategoricalColors));  // black, the ink's colour, last
    for (int k = 0; k < 3; ++k) rgb[k] = uint8_t(std::lround(c[k] * 255));
}

PlotLayout linePlotLayout(const LinePlot& plot, int width, int height) {
    checkSize(width, height);
    const LineLayout L = layoutLines(plot, width, height);
    const TextSizes& t = L.t;
    PlotLayout out{width, height, validUtf8(plot.title), {}};
    Items d{out.items, t.px};
    d.text(t.pad, t.pad, plot.title);
    for (size_t i = 0; i < plot.panels.size(); ++i) {
        const PanelBox& b = L.panels[i];
        const PlotPanel& panel = plot.panels[i];
        const AxisTicks yt = axisTicks(b.y.lo, b.y.hi, 6), xt = axisTicks(b.x.lo, b.x.hi, 8);
        d.text(b.x0, b.y0 - t.lineH, axisLabel(panel.yLabel, yt));
        for (size_t k = 0; k < yt.values.size(); ++k) {
            const int y = int(std::lround(toY(b, yt.values[k])));
            d.fill(b.x0, y, b.x1, y + 1, kGrid);
            d.fill(b.x0 - t.pad / 2, y, b.x0, y + 1, kFrame);
            d.text(b.x0 - t.pad, y - t.middle, yt.labels[k], TextAnchor::End);
        }
        for (size_t k = 0; k < xt.values.size(); ++k) {
            const int x = int(std::lround(toX(b, xt.values[k])));
            d.fill(x, b.y0, x + 1, b.y1, kGrid);
            d.fill(x, b.y1, x + 1, b.y1 + t.pad / 2, kFrame);
            if (i + 1 == plot.panels.size()) d.text(x, b.y1 + t.pad, xt.labels[k], TextAnchor::Middle);
        }
        d.frame(b.x0, b.y0, b.x1, b.y1, kFrame);
        for (size_t k = 0; k < panel.series.size(); ++k) addCurve(out.items, b, panel.series[k], seriesRgba(k), 1 + t.s);
        // The legend: right of the axes from their top, a swatch and the label per curve.
        for (size_t k = 0; k < panel.series.size(); ++k) {
            const int y = b.y0 + int(k) * t.lineH;
            d.fill(L.legendX, y + t.middle - t.s, L.legendX + 2 * t.pad, y + t.middle + t.s, seriesRgba(k));
            d.text(L.legendX + 3 * t.pad, y, panel.series[k].label);
        }
    }
    if (!L.panels.empty()) {
        const PanelBox& b = L.panels.back();
        d.text((b.x0 + b.x1) / 2, b.y1 + t.pad + t.lineH, axisLabel(plot.xLabel, axisTicks(b.x.lo, b.x.hi, 8)),
               TextAnchor::Middle);
    }
    return out;
}

namespace {

// The time axis's ticks, a line of text apart at least.
AxisTicks heatmapYTicks(const HeatmapPlot& map, int length, int lineH) {
    return fittedTicks(std::min(map.yMin, map.yMax), std::max(map.yMin, map.yMax), length,
                       [&](const std::string&) { return lineH; });
}

}  // namespace

PlotArea heatmapArea(const HeatmapPlot& map, int width, int height) {
    const TextSizes pt = plotText(width, height);
    const int s = pt.s, lineH = pt.lineH, pad = pt.pad;
    const float px = pt.px;
    PlotArea a;
    a.y0 = pad + (map.title.empty() ? 0 : lineH + pad) + lineH + pad / 2;
    a.y1 = height - (2 * lineH + 2 * pad);
    int tickW = textWidth("0", px);
    for (const std::string& l : heatmapYTicks(map, a.y1 - a.y0, lineH).labels) tickW = std::max(tickW, textWidth(l, px));
    int barLabelW = textWidth("row max", px);
    const AxisTicks ticks = barTicks(map);
    for (const std::string& t : ticks.labels) barLabelW = std::max(barLabelW, textWidth(t, px));
    // The bar's label over it and its ticks' labels (right of the bar) fit in the picture.
    const std::string label = scaledTitle(map.barLabel, map.rowMin.empty() ? ticks.exponent : 0);
    barLabelW = std::max(barLabelW, textWidth(label, px) - 10 * s - 3 * pad);
    a.x0 = tickW + 3 * pad;
    a.x1 = width - (pad + 10 * s + pad + barLabelW + 3 * pad);
    if (a.x1 - a.x0 < 40 || a.y1 - a.y0 < 40)
        throw std::invalid_argument("map size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " too small for its axes and colour bar");
    return a;
}

PlotLayout heatmapLayout(const HeatmapPlot& map, int width, int height) {
    checkSize(width, height);
    if (map.values.size() != map.rows * map.columns || map.rows == 0 || map.columns == 0)
        throw std::invalid_argument("heatmap: " + std::to_string(map.values.size()) + " values for " +
                                    std::to_string(map.rows) + " x " + std::to_string(map.columns) + " cells");
    const PlotArea a = heatmapArea(map, width, height);
    const TextSizes t = plotText(width, height);
    PlotLayout out{width, height, validUtf8(map.title), {}};
    Items d{out.items, t.px};
    // The cells, a pixel each, stretched over the area.
    const bool perRow = !map.rowMin.empty();
    Image cells = makeImage(int(map.columns), int(map.rows), 255, 255, 255, 255);
    for (size_t r = 0; r < map.rows; ++r) {
        const double lo = perRow ? map.rowMin[r] : map.min, hi = perRow ? map.rowMax[r] : map.max;
        const double span = hi > lo ? hi - lo : 1;
        for (size_t c = 0; c < map.columns; ++c) {
            const double v = map.values[r * map.columns + c];
            uint8_t* p = pixelAt(cells, int(c), int(r));
            if (!std::isfinite(v)) {
                p[0] = kEmpty.r, p[1] = kEmpty.g, p[2] = kEmpty.b;
                continue;
            }
            const glm::vec3 col = sampleColorMap(map.map, float((v - lo) / span));
            p[0] = uint8_t(col.r * 255 + 0.5f), p[1] = uint8_t(col.g * 255 + 0.5f), p[2] = uint8_t(col.b * 255 + 0.5f);
        }
    }
    out.items.push_back(PlotCells{double(a.x0), double(a.y0), double(a.x1), double(a.y1), std::move(cells)});
    d.text(t.pad, t.pad, map.title);
    // Axes: y (time) on the left, x (plate or position) below.
    const double ylo = map.yMin, yhi = map.yMax;
    const AxisTicks yt = heatmapYTicks(map, a.y1 - a.y0, t.lineH);
    d.text(a.x0, a.y0 - t.lineH, axisLabel(map.yLabel, yt));
    for (size_t k = 0; k < yt.values.size(); ++k) {
        const int y = a.y0 + int(std::lround((yt.values[k] - ylo) / (yhi - ylo) * (a.y1 - 1 - a.y0)));
        d.fill(a.x0 - t.pad / 2, y, a.x0, y + 1, kFrame);
        d.text(a.x0 - t.pad, y - t.middle, yt.labels[k], TextAnchor::End);
    }
    const AxisTicks xt = fittedTicks(map.xMin, map.xMax, a.x1 - a.x0,
                                     [&](const std::string& l) { return textWidth(l, t.px) + 2 * t.pad; });
    for (size_t k = 0; k < xt.values.size(); ++k) {
        const int x = a.x0 + int(std::lround((xt.values[k] - map.xMin) / (map.xMax - map.xMin) * (a.x1 - 1 - a.x0)));
        d.fill(x, a.y1, x + 1, a.y1 + t.pad / 2, kFrame);
        d.text(x, a.y1 + t.pad, xt.labels[k], TextAnchor::Middle);
    }
    d.text((a.x0 + a.x1) / 2, a.y1 + t.pad + t.lineH, axisLabel(map.xLabel, xt), TextAnchor::Middle);
    d.frame(a.x0 - 1, a.y0 - 1, a.x1 + 1, a.y1 + 1, kFrame);
    // The colour bar, right of the cells, max at the top: a pixel row per colour.
    const int bx0 = a.x1 + 2 * t.pad, bx1 = bx0 + 10 * t.s, by0 = a.y0, by1 = std::min(a.y1, a.y0 + 200 * t.s);
    Image bar = makeImage(1, by1 - by0, 255, 255, 255, 255);
    for (int y = by0; y < by1; ++y) {
        const glm::vec3 c = sampleColorMap(map.map, 1.0f - float(y - by0) / float(std::max(1, by1 - by0 - 1)));
        uint8_t* p = pixelAt(bar, 0, y - by0);
        p[0] = uint8_t(c.r * 255 + 0.5f), p[1] = uint8_t(c.g * 255 + 0.5f), p[2] = uint8_t(c.b * 255 + 0.5f);
    }
    out.items.push_back(PlotCells{double(bx0), double(by0), double(bx1), double(by1), std::move(bar)});
    // Its label above it, right-aligned to the picture (the power of ten of the ticks in it).
    const AxisTicks ticks = barTicks(map);
    const std::string label = scaledTitle(map.barLabel, perRow ? 0 : ticks.exponent);
    if (!label.empty()) d.text(std::max(a.x1 + t.pad, width - t.pad - textWidth(label, t.px)), a.y0 - t.lineH, label);
    const auto tick = [&](double at, const std::string& text) {  // at: 0 bottom .. 1 top
        const int ty = by0 + int(std::lround((1 - at) * (by1 - 1 - by0)));
        d.fill(bx1, ty, bx1 + t.pad / 2, ty + 1, kInk);
        d.text(bx1 + t.pad, ty - t.middle, text);
    };
    if (perRow) {
        tick(1, "row max");
        tick(0, "row min");
    } else {
        for (size_t i = 0; i < ticks.values.size(); ++i)
            tick((ticks.values[i] - map.min) / (map.max - map.min), ticks.labels[i]);
    }
    return out;
}

}  // namespace stripview
