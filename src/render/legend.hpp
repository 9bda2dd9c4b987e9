// A legend burnt into a rendered image (CPU side, after readback): the colour bar of the
// field with its range and unit, and text lines such as the zoom factor and the time, so a
// PNG says what it shows. Text uses stb_easy_font (Debian libstb-dev); the colour bar's labels
// are legendTicks (io/number_format.hpp's tickLabels), the page's HTML legend shows the same.
#pragma once

#include <string>
#include <vector>

#include "render/colormap.hpp"
#include "render/image.hpp"

namespace stripview {

struct Legend {
    std::string title;               // e.g. "stress [MPa]"; empty: no colour bar
    ColorMap map = ColorMap::Viridis;
    double min = 0, max = 1;
    std::vector<std::string> lines;  // drawn top-left, e.g. "zoom 100x", "t = 0.250 s"
    int scale = 2;                   // text pixel size
};

void drawLegend(Image& image, const Legend& legend);

// The colour bar's labels of min, middle and max, in that order: one tick set.
std::vector<std::string> legendTicks(const Legend& legend);

// Width in pixels of `text` at `scale` (for layout and tests).
int textWidth(const std::string& text, int scale);

// The drawing the legend is made of, for other burnt-in pictures (analysis/plot.hpp): a
// rectangle [x0, x1) x [y0, y1) blended over the image at `alpha`, clipped to it; `text` with
// its top-left corner at (x, y), stb_easy_font's glyphs (about 7 x 12 pixels) times `scale`.
void fillRect(Image& img, int x0, int y0, int x1, int y1, const uint8_t rgb[3], uint8_t alpha = 255);
void drawText(Image& img, int x, int y, const std::string& text, int scale, const uint8_t rgb[3]);

}  // namespace stripview
