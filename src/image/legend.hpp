// A picture's legend: the colour bar of the field with its range and unit, and text lines
// such as the zoom factor and the time, so a picture says what it shows. Laid out and drawn
// here once, as pieces (premultiplied RGBA images placed in the picture) that the viewer
// draws over the 3D view with GL (viewer/legend_overlay.hpp: the window, `render`, video
// frames) and drawLegend blends into an image on the CPU. Its text is image/font.hpp's, sized
// by the picture (textSize) times Legend::fontScale.
// The colour bar's labels are legendTicks (io/ticks.hpp: round 1-2-5 ticks inside the range,
// the power of ten in the title, legendTitle); the page's HTML legend shows the same.
#pragma once

#include <string>
#include <vector>

#include "image/colormap.hpp"
#include "image/font.hpp"
#include "image/image.hpp"
#include "io/ticks.hpp"

namespace stripview {

// A second colour bar's field: the rigid bodies' (settings `bodyfield`), e.g. the pins'
// contact force. Drawn left of the first bar (at the top right without one), with its own
// ticks (legendTicks of bodyBarLegend), in the same tick count and notation.
struct LegendBar {
    std::string title;  // e.g. "contact force [N]"; empty: none
    ColorMap map = ColorMap::Viridis;
    double min = 0, max = 1;
    bool operator==(const LegendBar& o) const { return title == o.title && map == o.map && min == o.min && max == o.max; }
};

struct Legend {
    std::string title;               // e.g. "stress [MPa]"; empty: no colour bar
    ColorMap map = ColorMap::Viridis;
    double min = 0, max = 1;
    std::vector<std::string> lines;  // drawn top-left, e.g. "zoom 100x", "t = 0.250 s"
    float fontScale = 1;             // times the picture's text size (image/font.hpp textSize)
    TickOptions ticks;               // the colour bar's tick count and number format
    LegendBar bodies;                // the bodies' colour bar (none without a title)
    bool operator==(const Legend& o) const {
        return title == o.title && map == o.map && min == o.min && max == o.max && lines == o.lines &&
               fontScale == o.fontScale && ticks == o.ticks && bodies == o.bodies;
    }
    bool operator!=(const Legend& o) const { return !(*this == o); }
};

// One piece of a legend laid out in a picture of some size: its top-left corner there and its
// pixels, premultiplied by alpha over transparent black (drawn over a picture with
// out = piece + picture * (1 - alpha): glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)).
struct LegendPiece {
    int x = 0, y = 0;
    Image image;
};
// The text lines' box (top left), the colour bar's box (top right, when the legend has a
// title and the picture room for it) and the bodies' bar's box (left of it), for a picture
// of width x height.
std::vector<LegendPiece> legendPieces(const Legend& legend, int width, int height);
// The boxes legendPieces fills, [x0, x1) x [y0, y1) in the picture, without drawing them:
// what a camera fit leaves free (viewer/picture_layout.hpp).
struct LegendBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};
std::vector<LegendBox> legendBoxes(const Legend& legend, int width, int height);

// How a legend is shown in a picture too small for all of it beside the model: its text
// smaller, its lines or its colour bar left out (viewer/picture_layout.hpp chooses).
struct LegendFit {
    float scale = 1;          // times Legend::fontScale
    bool lines = true, bar = true;
    bool operator==(const LegendFit& o) const { return scale == o.scale && lines == o.lines && bar == o.bar; }
};
Legend shrunkLegend(Legend legend, const LegendFit& fit);

// The pieces blended into `image` at (x0, y0) (its left edge and top by default).
void blendPieces(Image& image, const std::vector<LegendPiece>& pieces, int x0 = 0, int y0 = 0);
// legendPieces for the image's size, blended into it.
void drawLegend(Image& image, const Legend& legend);

// The colour bar's ticks: round ones inside min..max (ticksInside: the ends themselves where
// the range was widened to ticks, as chain views do), ascending, labels in one notation.
AxisTicks legendTicks(const Legend& legend);
// The title with the ticks' power of ten: "curvature [×10⁻⁸ 1/m]".
std::string legendTitle(const Legend& legend);
// The bodies' bar as a legend of its own (its title, map and range; no lines, no second
// bar): legendTicks and legendTitle of it label that bar.
Legend bodyBarLegend(const Legend& legend);
// Where tick value v lies along the bar, 0 at min to 1 at max.
inline double legendFraction(const Legend& legend, double v) { return (v - legend.min) / (legend.max - legend.min); }

// The drawing the legend is made of, for other burnt-in pictures (analysis/plot.hpp): a
// rectangle [x0, x1) x [y0, y1) blended over the image at `alpha`, clipped to it (the text:
// image/font.hpp's drawText and textWidth).
void fillRect(Image& img, int x0, int y0, int x1, int y1, const uint8_t rgb[3], uint8_t alpha = 255);

}  // namespace stripview
