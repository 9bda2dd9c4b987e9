// The drawer of plot layouts in the builds without Cairo (the browser's, the boards':
// STRIPVIEW_WITH_CAIRO=OFF, where it is drawPlot; plot_cairo.cpp draws them natively, and a
// native test holds the two alike): image/'s rectangles and text, strokes as squares stepped along each
// segment, cells by nearest neighbour. PNG and JPEG only. In the browser only the page's chain
// map picture uses it (the page's plots panel draws its curves with uPlot from the C++
// ticks); CMakeLists.txt builds one of the two drawers.
#include <algorithm>
#include <cmath>

#include <stdexcept>

#include "analysis/plot.hpp"
#include "analysis/plot_file.hpp"
#include "image/font.hpp"
#include "image/legend.hpp"

namespace stripview {

namespace {

void drawItem(Image& img, const PlotFill& f) {
    const uint8_t rgb[3] = {f.color.r, f.color.g, f.color.b};
    fillRect(img, int(std::lround(f.x0)), int(std::lround(f.y0)), int(std::lround(f.x1)), int(std::lround(f.y1)), rgb,
             f.color.a);
}

void drawItem(Image& img, const PlotStroke& s) {
    const uint8_t rgb[3] = {s.color.r, s.color.g, s.color.b};
    const int w = std::max(1, int(std::lround(s.width))), h = w / 2;
    const auto dot = [&](double x, double y) {
        const int px = int(std::lround(x)), py = int(std::lround(y));
        fillRect(img, px - h, py - h, px - h + w, py - h + w, rgb, s.color.a);
    };
    if (s.xy.size() == 2) dot(s.xy[0], s.xy[1]);
    for (size_t i = 0; i + 3 < s.xy.size(); i += 2) {
        const double x0 = s.xy[i], y0 = s.xy[i + 1], x1 = s.xy[i + 2], y1 = s.xy[i + 3];
        const double n = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1.0});
        for (int k = 0; k <= int(n); ++k) dot(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n);
    }
}

void drawItem(Image& img, const PlotText& t) {
    const uint8_t rgb[3] = {t.color.r, t.color.g, t.color.b};
    drawText(img, t.x, t.y, t.text, t.px, rgb);
}

void drawItem(Image& img, const PlotCells& c) {
    const int x0 = std::max(0, int(std::lround(c.x0))), x1 = std::min(img.width, int(std::lround(c.x1)));
    const int y0 = std::max(0, int(std::lround(c.y0))), y1 = std::min(img.height, int(std::lround(c.y1)));
    for (int y = y0; y < y1; ++y) {
        const int r = std::min(c.cells.height - 1, int((y + 0.5 - c.y0) / (c.y1 - c.y0) * c.cells.height));
        for (int x = x0; x < x1; ++x) {
            const int col = std::min(c.cells.width - 1, int((x + 0.5 - c.x0) / (c.x1 - c.x0) * c.cells.width));
            std::copy_n(pixelAt(c.cells, col, r), 4, pixelAt(img, x, y));
        }
    }
}

}  // namespace

Image rasterPlot(const PlotLayout& layout) {
    Image img = makeImage(layout.width, layout.height, 255, 255, 255, 255);
    for (const PlotItem& item : layout.items) std::visit([&img](const auto& i) { drawItem(img, i); }, item);
    return img;
}

#if !STRIPVIEW_WITH_CAIRO
Image drawPlot(const PlotLayout& layout) { return rasterPlot(layout); }

std::string plotDocument(const PlotLayout&, PlotDocument) {
    throw std::invalid_argument("this build of stripview draws no SVG or PDF (built without Cairo)");
}

bool drawsPlotDocuments() { return false; }
#endif

}  // namespace stripview
