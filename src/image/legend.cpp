#include "image/legend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/number_format.hpp"

namespace stripview {

void fillRect(Image& img, int x0, int y0, int x1, int y1, const uint8_t rgb[3], uint8_t alpha) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, img.width);
    y1 = std::min(y1, img.height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            uint8_t* p = &img.rgba[(size_t(y) * img.width + x) * 4];
            for (int c = 0; c < 3; ++c) p[c] = uint8_t((rgb[c] * alpha + p[c] * (255 - alpha)) / 255);
            p[3] = std::max(p[3], alpha);
        }
}

AxisTicks legendTicks(const Legend& legend) { return ticksInside(legend.min, legend.max, legend.ticks); }

std::string legendTitle(const Legend& legend) { return scaledTitle(legend.title, legendTicks(legend).exponent); }

namespace {

// A transparent piece covering [x0, x1) x [y0, y1) of the picture.
LegendPiece piece(int x0, int y0, int x1, int y1) {
    LegendPiece p;
    p.x = x0;
    p.y = y0;
    p.image = makeImage(std::max(1, x1 - x0), std::max(1, y1 - y0), 0, 0, 0, 0);
    return p;
}

const uint8_t kInk[3] = {20, 20, 24}, kPaper[3] = {255, 255, 255};

// The legend's text size for a picture and the spacings that go with it.
struct TextBox {
    float px;        // text size (image/font.hpp)
    int lineHeight;  // one line of text
    int pad;         // a third of a line: margins
    int middle;      // from a line's top to the middle of its digits (labels centred on ticks)
};
TextBox textBox(const Legend& legend, int width, int height) {
    TextBox t;
    t.px = textSize(width, height, legend.fontScale);
    const FontMetrics m = fontMetrics(t.px);
    t.lineHeight = int(std::ceil(m.lineHeight));
    t.pad = std::max(1, int(std::lround(t.lineHeight / 3.0)));
    t.middle = int(std::lround(m.ascent - m.capHeight / 2));
    return t;
}

// The text lines' box, top-left; empty without lines.
LegendBox linesBox(const Legend& legend, const TextBox& t) {
    if (legend.lines.empty()) return {};
    int w = 0;
    for (const std::string& l : legend.lines) w = std::max(w, textWidth(l, t.px));
    return {t.pad, t.pad, t.pad + w + 2 * t.pad, t.pad + int(legend.lines.size()) * t.lineHeight + t.pad};
}

// The colour bar's box, top-right, and its bar's height; empty without a title or room.
struct BarBox {
    LegendBox box;
    int barW = 0, barH = 0, yBar = 0;
};
// `right`: the box's right edge (the picture's, less a margin, by default).
BarBox barBox(const Legend& legend, const TextBox& t, int width, int height, int right = -1) {
    if (legend.title.empty()) return {};
    const int lineHeight = t.lineHeight, pad = t.pad;
    BarBox b;
    b.barW = int(std::lround(t.px));
    b.barH = std::min(height - 8 * lineHeight, 10 * lineHeight);
    const AxisTicks ticks = legendTicks(legend);
    int labelW = textWidth(scaledTitle(legend.title, ticks.exponent), t.px) - b.barW - pad;
    for (const std::string& l : ticks.labels) labelW = std::max(labelW, textWidth(l, t.px));
    const int x1 = right < 0 ? width - pad : right, x0 = x1 - b.barW - pad - labelW - 2 * pad;
    b.yBar = pad + lineHeight + pad + pad;
    if (b.barH < 4 * lineHeight || x0 < 0) return {};  // too small a picture for a legend
    b.box = {x0, pad, x1, b.yBar + b.barH + pad + lineHeight / 2};
    return b;
}

// The text lines, top-left, on a paper box of their own (opaque: what lies behind the legend
// never shows through its text).
void linesPiece(const Legend& legend, int width, int height, std::vector<LegendPiece>& out) {
    const TextBox t = textBox(legend, width, height);
    const LegendBox box = linesBox(legend, t);
    if (box.empty()) return;
    LegendPiece p = piece(box.x0, box.y0, box.x1, box.y1);
    fillRect(p.image, 0, 0, p.image.width, p.image.height, kPaper, 255);
    for (size_t i = 0; i < legend.lines.size(); ++i)
        drawText(p.image, t.pad, t.pad + int(i) * t.lineHeight, legend.lines[i], t.px, kInk);
    out.push_back(std::move(p));
}

// The bodies' bar's box: left of the first bar, a margin between (the top right without one);
// `bar` is bodyBarLegend(legend).
BarBox bodyBarBox(const Legend& legend, const Legend& bar, const TextBox& t, int width, int height) {
    const BarBox first = barBox(legend, t, width, height);
    if (!legend.title.empty() && first.box.empty()) return {};  // no room for the first: none for both
    return barBox(bar, t, width, height, first.box.empty() ? -1 : first.box.x0 - t.pad);
}

// A colour bar in box `b`: max at the top, its round ticks labelled.
void barPiece(const Legend& legend, const TextBox& t, const BarBox& b, std::vector<LegendPiece>& out) {
    if (b.box.empty()) return;
    const int pad = t.pad, barW = b.barW, barH = b.barH, yBar = b.yBar, x0 = b.box.x0;
    const AxisTicks ticks = legendTicks(legend);
    const std::string title = scaledTitle(legend.title, ticks.exponent);
    LegendPiece p = piece(b.box.x0, b.box.y0, b.box.x1, b.box.y1);
    Image& img = p.image;
    const int ox = x0, oy = pad;  // the piece's origin in the picture
    fillRect(img, 0, 0, img.width, img.height, kPaper, 255);
    drawText(img, x0 + pad - ox, pad + pad / 2 - oy, title, t.px, kInk);
    for (int y = 0; y < barH; ++y) {
        const glm::vec3 c = sampleColorMap(legend.map, 1.0f - float(y) / float(barH - 1));
        const uint8_t rgb[3] = {uint8_t(c.r * 255 + 0.5f), uint8_t(c.g * 255 + 0.5f), uint8_t(c.b * 255 + 0.5f)};
        fillRect(img, x0 + pad - ox, yBar + y - oy, x0 + pad + barW - ox, yBar + y + 1 - oy, rgb);
    }
    for (size_t i = 0; i < ticks.values.size(); ++i) {
        const std::string& label = ticks.labels[i];
        const int ty = yBar + int(std::lround((1 - legendFraction(legend, ticks.values[i])) * (barH - 1))) - oy;
        fillRect(img, x0 + pad + barW - ox, ty, x0 + pad + barW + pad - ox, ty + std::max(1, pad / 6), kInk);
        drawText(img, x0 + 2 * pad + barW + pad / 2 - ox, ty - t.middle, label, t.px, kInk);
    }
    out.push_back(std::move(p));
}

}  // namespace

Legend bodyBarLegend(const Legend& legend) {
    Legend l;
    l.title = legend.bodies.title;
    l.map = legend.bodies.map;
    l.min = legend.bodies.min;
    l.max = legend.bodies.max;
    l.fontScale = legend.fontScale;
    l.ticks = legend.ticks;
    return l;
}

std::vector<LegendBox> legendBoxes(const Legend& legend, int width, int height) {
    const TextBox t = textBox(legend, width, height);
    std::vector<LegendBox> boxes;
    for (const LegendBox& b : {linesBox(legend, t), barBox(legend, t, width, height).box,
                               bodyBarBox(legend, bodyBarLegend(legend), t, width, height).box})
        if (!b.empty()) boxes.push_back(b);
    return boxes;
}

Legend shrunkLegend(Legend legend, const LegendFit& fit) {
    legend.fontScale *= fit.scale;
    if (!fit.lines) legend.lines.clear();
    if (!fit.bar) legend.title.clear(), legend.bodies.title.clear();
    return legend;
}

std::vector<LegendPiece> legendPieces(const Legend& legend, int width, int height) {
    std::vector<LegendPiece> pieces;
    linesPiece(legend, width, height, pieces);
    const TextBox t = textBox(legend, width, height);
    barPiece(legend, t, barBox(legend, t, width, height), pieces);
    const Legend bodies = bodyBarLegend(legend);
    barPiece(bodies, t, bodyBarBox(legend, bodies, t, width, height), pieces);
    return pieces;
}

void blendPieces(Image& img, const std::vector<LegendPiece>& pieces, int x0, int y0) {
    for (const LegendPiece& p : pieces)
        for (int y = 0; y < p.image.height; ++y) {
            const int iy = y0 + p.y + y;
            if (iy < 0 || iy >= img.height) continue;
            for (int x = 0; x < p.image.width; ++x) {
                const int ix = x0 + p.x + x;
                if (ix < 0 || ix >= img.width) continue;
                const uint8_t* src = pixelAt(p.image, x, y);
                uint8_t* dst = pixelAt(img, ix, iy);
                for (int c = 0; c < 4; ++c) dst[c] = uint8_t(src[c] + (dst[c] * (255 - src[3]) + 127) / 255);
            }
        }
}

void drawLegend(Image& img, const Legend& legend) { blendPieces(img, legendPieces(legend, img.width, img.height)); }

}  // namespace stripview
