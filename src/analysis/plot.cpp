#include "analysis/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/number_format.hpp"
#include "image/font.hpp"
#include "image/legend.hpp"

namespace stripview {

namespace {

const uint8_t kInk[3] = {30, 30, 34}, kGrid[3] = {225, 225, 228}, kFrame[3] = {110, 110, 116},
              kPaper[3] = {255, 255, 255}, kEmpty[3] = {215, 215, 215};

void checkSize(int width, int height) {
    if (width < 160 || height < 120 || width > 8192 || height > 8192)
        throw std::invalid_argument("plot size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " out of range (160x120 .. 8192x8192)");
}

// A plot's text size and the spacings and strokes that go with it: proportional to the
// picture's smaller side (640 px: 13 px text), s the unit of strokes (1 per 10 px of text).
struct PlotText {
    float px;
    int s, lineH, pad, middle;  // middle: a line's top to the middle of its digits
};
PlotText plotText(int width, int height) {
    PlotText t;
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

// The colour bar's round ticks inside its range, as the legend's (io/ticks.hpp).
AxisTicks barTicks(const HeatmapPlot& map) { return ticksInside(map.min, map.max); }

// A line of about `thickness` pixels: squares stepped along the longer axis.
void drawLine(Image& img, double x0, double y0, double x1, double y1, const uint8_t rgb[3], int thickness) {
    const double n = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1.0});
    const int h = thickness / 2;
    for (int i = 0; i <= int(n); ++i) {
        const double t = i / n;
        const int x = int(std::lround(x0 + (x1 - x0) * t)), y = int(std::lround(y0 + (y1 - y0) * t));
        fillRect(img, x - h, y - h, x - h + thickness, y - h + thickness, rgb);
    }
}

// Where things go, in pixels; the PNG and the SVG share it.
struct PanelBox {
    int x0, y0, x1, y1;  // the axes' box
    Range x, y;
};

struct LineLayout {
    int scale, lineH, pad, middle;
    float px;  // text size
    std::vector<PanelBox> panels;
};

LineLayout layoutLines(const LinePlot& plot, int width, int height) {
    LineLayout L;
    const PlotText t = plotText(width, height);
    L.scale = t.s;
    L.lineH = t.lineH;
    L.pad = t.pad;
    L.middle = t.middle;
    L.px = t.px;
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
            tickW = std::max(tickW, textWidth(l, L.px));
    }
    const int left = tickW + 3 * L.pad, right = width - 2 * L.pad;
    const int top = L.pad + (plot.title.empty() ? 0 : L.lineH + L.pad);
    const int bottom = height - (2 * L.lineH + 2 * L.pad);
    const int n = std::max<int>(1, int(plot.panels.size()));
    const int each = (bottom - top) / n;
    for (int i = 0; i < int(plot.panels.size()); ++i) {
        PanelBox b;
        b.x0 = left;
        b.x1 = right;
        b.y0 = top + i * each + L.lineH + L.pad / 2;  // the y label above the box
        b.y1 = top + (i + 1) * each - (i + 1 < n ? L.pad : 0);
        b.x = x;
        b.y = ys[size_t(i)];
        if (b.y1 - b.y0 < 3 * L.lineH || b.x1 - b.x0 < 10 * L.lineH)
            throw std::invalid_argument("plot size " + std::to_string(width) + "x" + std::to_string(height) +
                                        " too small for " + std::to_string(n) + " panels");
        L.panels.push_back(b);
    }
    return L;
}

double toX(const PanelBox& b, double v) { return b.x0 + (v - b.x.lo) / (b.x.hi - b.x.lo) * (b.x1 - 1 - b.x0); }
double toY(const PanelBox& b, double v) { return b.y1 - 1 - (v - b.y.lo) / (b.y.hi - b.y.lo) * (b.y1 - 1 - b.y0); }

// The text as valid UTF-8 (invalid bytes: U+FFFD), XML's five special characters escaped.
std::string svgEscape(const std::string& text) {
    std::string out;
    for (char c : validUtf8(text)) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else if (c == '"') out += "&quot;";
        else if (c == '\'') out += "&apos;";
        else out += c;
    }
    return out;
}

std::string hexColor(const uint8_t rgb[3]) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    return buf;
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

}  // namespace

void seriesColor(size_t i, uint8_t rgb[3]) {
    const glm::vec3 c = categoricalColor(int((i + 1) % kCategoricalColors));  // black, the ink's colour, last
    for (int k = 0; k < 3; ++k) rgb[k] = uint8_t(std::lround(c[k] * 255));
}

Image plotImage(const LinePlot& plot, int width, int height) {
    checkSize(width, height);
    const LineLayout L = layoutLines(plot, width, height);
    Image img = makeImage(width, height, 255, 255, 255, 255);
    const int s = L.scale;
    if (!plot.title.empty()) drawText(img, L.pad, L.pad, plot.title, L.px, kInk);
    for (size_t i = 0; i < plot.panels.size(); ++i) {
        const PanelBox& b = L.panels[i];
        const PlotPanel& panel = plot.panels[i];
        const AxisTicks yt = axisTicks(b.y.lo, b.y.hi, 6), xt = axisTicks(b.x.lo, b.x.hi, 8);
        drawText(img, b.x0, b.y0 - L.lineH, axisLabel(panel.yLabel, yt), L.px, kInk);
        for (size_t k = 0; k < yt.values.size(); ++k) {
            const int y = int(std::lround(toY(b, yt.values[k])));
            fillRect(img, b.x0, y, b.x1, y + 1, kGrid);
            fillRect(img, b.x0 - L.pad / 2, y, b.x0, y + 1, kFrame);
            const std::string& t = yt.labels[k];
            drawText(img, b.x0 - L.pad - textWidth(t, L.px), y - L.middle, t, L.px, kInk);
        }
        for (size_t k = 0; k < xt.values.size(); ++k) {
            const int x = int(std::lround(toX(b, xt.values[k])));
            fillRect(img, x, b.y0, x + 1, b.y1, kGrid);
            fillRect(img, x, b.y1, x + 1, b.y1 + L.pad / 2, kFrame);
            if (i + 1 == plot.panels.size()) {
                const std::string& t = xt.labels[k];
                drawText(img, x - textWidth(t, L.px) / 2, b.y1 + L.pad, t, L.px, kInk);
            }
        }
        // The frame of the axes.
        fillRect(img, b.x0, b.y0, b.x1, b.y0 + 1, kFrame);
        fillRect(img, b.x0, b.y1 - 1, b.x1, b.y1, kFrame);
        fillRect(img, b.x0, b.y0, b.x0 + 1, b.y1, kFrame);
        fillRect(img, b.x1 - 1, b.y0, b.x1, b.y1, kFrame);
        for (size_t k = 0; k < panel.series.size(); ++k) {
            uint8_t c[3];
            seriesColor(k, c);
            const PlotSeries& ser = panel.series[k];
            for (size_t j = 0; j < ser.x.size(); ++j) {
                if (!std::isfinite(ser.y[j]) || !std::isfinite(ser.x[j])) continue;
                const double x = toX(b, ser.x[j]), y = toY(b, ser.y[j]);
                const bool next = j + 1 < ser.x.size() && std::isfinite(ser.y[j + 1]) && std::isfinite(ser.x[j + 1]);
                if (next) drawLine(img, x, y, toX(b, ser.x[j + 1]), toY(b, ser.y[j + 1]), c, 1 + s);
                else drawLine(img, x, y, x, y, c, 2 + s);  // a lone point still shows
            }
        }
        // The legend: top right inside the axes, a swatch and the label per curve.
        int w = 0;
        for (const PlotSeries& ser : panel.series) w = std::max(w, textWidth(ser.label, L.px));
        const int lx1 = b.x1 - L.pad, lx0 = lx1 - w - 5 * L.pad, ly0 = b.y0 + L.pad;
        fillRect(img, lx0, ly0, lx1, ly0 + int(panel.series.size()) * L.lineH + L.pad, kPaper, 220);
        for (size_t k = 0; k < panel.series.size(); ++k) {
            uint8_t c[3];
            seriesColor(k, c);
            const int y = ly0 + L.pad / 2 + int(k) * L.lineH;
            fillRect(img, lx0 + L.pad, y + 4 * s, lx0 + 3 * L.pad, y + 6 * s, c);
            drawText(img, lx0 + 4 * L.pad, y, panel.series[k].label, L.px, kInk);
        }
    }
    if (!L.panels.empty()) {
        const PanelBox& b = L.panels.back();
        const std::string xLabel = axisLabel(plot.xLabel, axisTicks(b.x.lo, b.x.hi, 8));
        drawText(img, (b.x0 + b.x1 - textWidth(xLabel, L.px)) / 2, b.y1 + L.pad + L.lineH, xLabel, L.px, kInk);
    }
    return img;
}

std::string plotSvg(const LinePlot& plot, int width, int height) {
    checkSize(width, height);
    const LineLayout L = layoutLines(plot, width, height);
    const double fs = L.px;
    std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    std::to_string(width) + "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
                    std::to_string(width) + " " + std::to_string(height) + "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"" +
                    num(fs) + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    auto text = [&](double x, double y, const std::string& t, const char* anchor) {
        o += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\" fill=\"" +
             hexColor(kInk) + "\">" + svgEscape(t) + "</text>\n";
    };
    if (!plot.title.empty()) text(L.pad, L.pad + fs, plot.title, "start");
    for (size_t i = 0; i < plot.panels.size(); ++i) {
        const PanelBox& b = L.panels[i];
        const PlotPanel& panel = plot.panels[i];
        o += "<g class=\"panel\">\n";
        const AxisTicks yt = axisTicks(b.y.lo, b.y.hi, 6), xt = axisTicks(b.x.lo, b.x.hi, 8);
        text(b.x0, b.y0 - L.pad / 2, axisLabel(panel.yLabel, yt), "start");
        for (size_t k = 0; k < yt.values.size(); ++k) {
            const double y = toY(b, yt.values[k]);
            o += "<line x1=\"" + num(b.x0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(b.x1) + "\" y2=\"" + num(y) +
                 "\" stroke=\"" + hexColor(kGrid) + "\"/>\n";
            text(b.x0 - L.pad, y + fs / 3.0, yt.labels[k], "end");
        }
        for (size_t k = 0; k < xt.values.size(); ++k) {
            const double x = toX(b, xt.values[k]);
            o += "<line x1=\"" + num(x) + "\" y1=\"" + num(b.y0) + "\" x2=\"" + num(x) + "\" y2=\"" + num(b.y1) +
                 "\" stroke=\"" + hexColor(kGrid) + "\"/>\n";
            if (i + 1 == plot.panels.size()) text(x, b.y1 + L.pad + fs, xt.labels[k], "middle");
        }
        o += "<rect x=\"" + num(b.x0) + "\" y=\"" + num(b.y0) + "\" width=\"" + num(b.x1 - b.x0) + "\" height=\"" +
             num(b.y1 - b.y0) + "\" fill=\"none\" stroke=\"" + hexColor(kFrame) + "\"/>\n";
        for (size_t k = 0; k < panel.series.size(); ++k) {
            uint8_t c[3];
            seriesColor(k, c);
            const PlotSeries& ser = panel.series[k];
            std::string points;
            auto flush = [&] {
                if (!points.empty())
                    o += "<polyline fill=\"none\" stroke=\"" + hexColor(c) + "\" stroke-width=\"" +
                         std::to_string(1 + L.scale) + "\" points=\"" + points + "\"/>\n";
                points.clear();
            };
            for (size_t j = 0; j < ser.x.size(); ++j) {
                if (!std::isfinite(ser.y[j]) || !std::isfinite(ser.x[j])) {
                    flush();
                    continue;
                }
                points += (points.empty() ? "" : " ") + num(toX(b, ser.x[j])) + "," + num(toY(b, ser.y[j]));
            }
            if (ser.x.size() == 1 && !points.empty()) points += " " + points;  // one point: a dot
            flush();
        }
        int w = 0;
        for (const PlotSeries& ser : panel.series) w = std::max(w, textWidth(ser.label, L.px));
        const int lx1 = b.x1 - L.pad, lx0 = lx1 - w - 5 * L.pad, ly0 = b.y0 + L.pad;
        o += "<rect x=\"" + num(lx0) + "\" y=\"" + num(ly0) + "\" width=\"" + num(lx1 - lx0) + "\" height=\"" +
             num(int(panel.series.size()) * L.lineH + L.pad) + "\" fill=\"#ffffff\" fill-opacity=\"0.86\"/>\n";
        for (size_t k = 0; k < panel.series.size(); ++k) {
            uint8_t c[3];
            seriesColor(k, c);
            const int y = ly0 + L.pad / 2 + int(k) * L.lineH;
            o += "<line class=\"swatch\" x1=\"" + num(lx0 + L.pad) + "\" y1=\"" + num(y + 5 * L.scale) + "\" x2=\"" +
                 num(lx0 + 3 * L.pad) + "\" y2=\"" + num(y + 5 * L.scale) + "\" stroke=\"" + hexColor(c) +
                 "\" stroke-width=\"" + std::to_string(2 * L.scale) + "\"/>\n";
            text(lx0 + 4 * L.pad, y + fs, panel.series[k].label, "start");
        }
        o += "</g>\n";
    }
    if (!L.panels.empty()) {
        const PanelBox& b = L.panels.back();
        text((b.x0 + b.x1) / 2.0, b.y1 + L.pad + L.lineH + fs, axisLabel(plot.xLabel, axisTicks(b.x.lo, b.x.hi, 8)),
             "middle");
    }
    return o + "</svg>\n";
}

PlotArea heatmapArea(const HeatmapPlot& map, int width, int height) {
    const PlotText pt = plotText(width, height);
    const int s = pt.s, lineH = pt.lineH, pad = pt.pad;
    const float px = pt.px;
    int tickW = textWidth("0", px);
    for (const std::string& l : axisTicks(std::min(map.yMin, map.yMax), std::max(map.yMin, map.yMax), 8).labels)
        tickW = std::max(tickW, textWidth(l, px));
    int barLabelW = textWidth("row max", px);
    const AxisTicks ticks = barTicks(map);
    for (const std::string& t : ticks.labels) barLabelW = std::max(barLabelW, textWidth(t, px));
    // The bar's label over it and its ticks' labels (right of the bar) fit in the picture.
    const std::string label = scaledTitle(map.barLabel, map.rowMin.empty() ? ticks.exponent : 0);
    barLabelW = std::max(barLabelW, textWidth(label, px) - 10 * s - 3 * pad);
    PlotArea a;
    a.x0 = tickW + 3 * pad;
    a.y0 = pad + (map.title.empty() ? 0 : lineH + pad) + lineH + pad / 2;
    a.x1 = width - (pad + 10 * s + pad + barLabelW + 3 * pad);
    a.y1 = height - (2 * lineH + 2 * pad);
    if (a.x1 - a.x0 < 40 || a.y1 - a.y0 < 40)
        throw std::invalid_argument("map size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " too small for its axes and colour bar");
    return a;
}

Image heatmapImage(const HeatmapPlot& map, int width, int height) {
    checkSize(width, height);
    if (map.values.size() != map.rows * map.columns || map.rows == 0 || map.columns == 0)
        throw std::invalid_argument("heatmap: " + std::to_string(map.values.size()) + " values for " +
                                    std::to_string(map.rows) + " x " + std::to_string(map.columns) + " cells");
    const PlotArea a = heatmapArea(map, width, height);
    const PlotText pt = plotText(width, height);
    const int s = pt.s, lineH = pt.lineH, pad = pt.pad;
    const float px = pt.px;
    Image img = makeImage(width, height, 255, 255, 255, 255);
    const bool perRow = !map.rowMin.empty();
    for (int py = a.y0; py < a.y1; ++py) {
        const size_t r = std::min(map.rows - 1, size_t((py - a.y0 + 0.5) / (a.y1 - a.y0) * map.rows));
        const double lo = perRow ? map.rowMin[r] : map.min, hi = perRow ? map.rowMax[r] : map.max;
        const double span = hi > lo ? hi - lo : 1;
        for (int px = a.x0; px < a.x1; ++px) {
            const size_t c = std::min(map.columns - 1, size_t((px - a.x0 + 0.5) / (a.x1 - a.x0) * map.columns));
            const double v = map.values[r * map.columns + c];
            uint8_t* p = pixelAt(img, px, py);
            if (!std::isfinite(v)) {
                p[0] = kEmpty[0], p[1] = kEmpty[1], p[2] = kEmpty[2];
                continue;
            }
            const glm::vec3 col = sampleColorMap(map.map, float((v - lo) / span));
            p[0] = uint8_t(col.r * 255 + 0.5f), p[1] = uint8_t(col.g * 255 + 0.5f), p[2] = uint8_t(col.b * 255 + 0.5f);
        }
    }
    if (!map.title.empty()) drawText(img, pad, pad, map.title, px, kInk);
    // Axes: y (time) on the left, x (plate or position) below.
    const double ylo = map.yMin, yhi = map.yMax;
    const AxisTicks yt = axisTicks(std::min(ylo, yhi), std::max(ylo, yhi), 8);
    drawText(img, a.x0, a.y0 - lineH, axisLabel(map.yLabel, yt), px, kInk);
    for (size_t k = 0; k < yt.values.size(); ++k) {
        const int y = a.y0 + int(std::lround((yt.values[k] - ylo) / (yhi - ylo) * (a.y1 - 1 - a.y0)));
        fillRect(img, a.x0 - pad / 2, y, a.x0, y + 1, kFrame);
        const std::string& t = yt.labels[k];
        drawText(img, a.x0 - pad - textWidth(t, px), y - pt.middle, t, px, kInk);
    }
    const AxisTicks xt = axisTicks(map.xMin, map.xMax, 8);
    for (size_t k = 0; k < xt.values.size(); ++k) {
        const int x = a.x0 + int(std::lround((xt.values[k] - map.xMin) / (map.xMax - map.xMin) * (a.x1 - 1 - a.x0)));
        fillRect(img, x, a.y1, x + 1, a.y1 + pad / 2, kFrame);
        const std::string& t = xt.labels[k];
        drawText(img, x - textWidth(t, px) / 2, a.y1 + pad, t, px, kInk);
    }
    const std::string xLabel = axisLabel(map.xLabel, xt);
    drawText(img, (a.x0 + a.x1 - textWidth(xLabel, px)) / 2, a.y1 + pad + lineH, xLabel, px, kInk);
    fillRect(img, a.x0 - 1, a.y0 - 1, a.x1 + 1, a.y0, kFrame);
    fillRect(img, a.x0 - 1, a.y1, a.x1 + 1, a.y1 + 1, kFrame);
    fillRect(img, a.x0 - 1, a.y0, a.x0, a.y1, kFrame);
    fillRect(img, a.x1, a.y0, a.x1 + 1, a.y1, kFrame);
    // The colour bar, right of the cells, max at the top.
    const int bx0 = a.x1 + 2 * pad, bx1 = bx0 + 10 * s, by0 = a.y0, by1 = std::min(a.y1, a.y0 + 200 * s);
    for (int y = by0; y < by1; ++y) {
        const glm::vec3 c = sampleColorMap(map.map, 1.0f - float(y - by0) / float(std::max(1, by1 - by0 - 1)));
        const uint8_t rgb[3] = {uint8_t(c.r * 255 + 0.5f), uint8_t(c.g * 255 + 0.5f), uint8_t(c.b * 255 + 0.5f)};
        fillRect(img, bx0, y, bx1, y + 1, rgb);
    }
    // Its label above it, right-aligned to the picture (the power of ten of the ticks in it).
    const AxisTicks ticks = barTicks(map);
    const std::string label = scaledTitle(map.barLabel, perRow ? 0 : ticks.exponent);
    if (!label.empty()) drawText(img, std::max(a.x1 + pad, width - pad - textWidth(label, px)), a.y0 - lineH, label, px, kInk);
    const auto tick = [&](double at, const std::string& text) {  // at: 0 bottom .. 1 top
        const int ty = by0 + int(std::lround((1 - at) * (by1 - 1 - by0)));
        fillRect(img, bx1, ty, bx1 + pad / 2, ty + 1, kInk);
        drawText(img, bx1 + pad, ty - pt.middle, text, px, kInk);
    };
    if (perRow) {
        tick(1, "row max");
        tick(0, "row min");
    } else {
        for (size_t i = 0; i < ticks.values.size(); ++i)
            tick((ticks.values[i] - map.min) / (map.max - map.min), ticks.labels[i]);
    }
    return img;
}

}  // namespace stripview
