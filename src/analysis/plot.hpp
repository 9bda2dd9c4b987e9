// Plots: line plots (time histories) and heatmaps (chain maps) with axes, round ticks
// (io/ticks.hpp), labels, a legend per curve beside the axes and a colour bar. Each plot is
// laid out once, here, as data (PlotLayout: rectangles, strokes, text, cell images in
// pixels, GL-free and library-free); one drawer paints a layout: Cairo natively (PNG, SVG,
// PDF: analysis/plot_file.hpp), image/'s rectangles and text where there is no Cairo (the
// browser build, whose plots panel draws its curves with uPlot from the C++ ticks instead;
// -DSTRIPVIEW_WITH_CAIRO=OFF, the board builds).
//
// How to use:
//   LinePlot p;
//   p.xLabel = "time [s]";
//   p.panels.push_back({"strain", {{"plate 560", times, strains}, {"plate 561", times, other}}});
//   const PlotLayout layout = linePlotLayout(p, 900, 600);   // where everything goes
//   Image img = drawPlot(layout);                             // the picture (RGBA)
//   writePlot(layout, "h.pdf");                               // plot_file.hpp: .png .jpg .svg .pdf
//
//   HeatmapPlot m;                       // rows (time, top to bottom) x columns, row-major
//   m.rows = frames; m.columns = plates; m.values = ...; m.min = lo; m.max = hi;
//   Image img = heatmapImage(m, 800, 600);                    // drawPlot(heatmapLayout(m, 800, 600))
//
// One panel per quantity, stacked: quantities of different units never share an axis. NaN
// values are gaps in a curve and empty (light grey) cells in a heatmap.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "image/colormap.hpp"
#include "image/image.hpp"

namespace stripview {

struct PlotSeries {
    std::string label;
    std::vector<double> x, y;  // same length; NaN y: a gap
};

struct PlotPanel {
    std::string yLabel;
    std::vector<PlotSeries> series;
};

struct LinePlot {
    std::string title, xLabel;
    std::vector<PlotPanel> panels;
};

// The colour of curve i: Okabe-Ito's 8 colour-blind safe colours (image/colormap.hpp's
// categoricalColor) from orange on, black (the text's colour) the eighth, round again from the
// ninth; sRGB bytes. The page's plots take the same
// (web/format.cpp's sv_series_colors).
void seriesColor(size_t i, uint8_t rgb[3]);

// --- The layout: what a drawer paints, in order, in pixels ((0, 0) the top left corner) ---
struct PlotRgba {
    uint8_t r = 0, g = 0, b = 0, a = 255;
};
// A filled axis-aligned rectangle [x0, x1) x [y0, y1): frames, grid lines, ticks, swatches.
struct PlotFill {
    double x0, y0, x1, y1;
    PlotRgba color;
};
// A polyline through xy (x0, y0, x1, y1, ...) of `width` pixels, round joins and caps; a
// single point is a dot. A curve's layout keeps at most 4 points per pixel column.
struct PlotStroke {
    std::vector<double> xy;
    PlotRgba color;
    double width = 1;
};
// One line of UTF-8 text of `px` pixels per em, its line box's top left corner at (x, y)
// (whole pixels, as image/font.hpp's drawText takes them; a label centred or ended at a place
// is placed by textWidth here, so every drawer puts it at the same pixel).
struct PlotText {
    int x, y;
    std::string text;
    float px;
    PlotRgba color;
};
// An image (a heatmap's cells, a colour bar's gradient) stretched over [x0, x1) x [y0, y1),
// each pixel showing the cell under its centre (nearest neighbour, never smoothed).
struct PlotCells {
    double x0, y0, x1, y1;
    Image cells;
};
using PlotItem = std::variant<PlotFill, PlotStroke, PlotText, PlotCells>;

struct PlotLayout {
    int width = 0, height = 0;   // pixels; PDF points, SVG user units, one to a pixel
    std::string title;           // the document's title (PDF metadata, SVG <title>)
    std::vector<PlotItem> items;  // on white, first drawn first
};

// Throws std::invalid_argument when the size is below 160 x 120 or above 8192 x 8192, or
// too small for the panels. The legend of each panel sits right of its axes, never over a curve.
PlotLayout linePlotLayout(const LinePlot& plot, int width, int height);
// The layout drawn into an RGBA picture (opaque): Cairo natively (analysis/plot_cairo.cpp),
// rasterPlot where there is no Cairo.
Image drawPlot(const PlotLayout& layout);
inline Image plotImage(const LinePlot& plot, int width, int height) { return drawPlot(linePlotLayout(plot, width, height)); }
// The drawer of builds without Cairo (the browser's): image/'s rectangles and text, strokes
// as stepped squares; drawPlot there. In every build it draws the chain map corner of the 3D
// picture (viewer/analysis_jobs.hpp), so that the window, render and the page agree.
Image rasterPlot(const PlotLayout& layout);

struct HeatmapPlot {
    std::string title, xLabel, yLabel;
    size_t rows = 0, columns = 0;
    std::vector<double> values;      // rows * columns, row-major, row 0 at the top
    double xMin = 0, xMax = 1;       // what the left edge of column 0 and the right edge of the last are
    double yMin = 0, yMax = 1;       // the top edge of row 0 and the bottom edge of the last
    ColorMap map = ColorMap::Viridis;
    double min = 0, max = 1;         // the colour range (when rowRanges is empty)
    std::string barLabel;            // over the colour bar: what it shows, "strain", "stress [MPa]"
    // Per row its own colour range (a "frame" range): rowMin/rowMax, the colour bar then
    // runs from "row min" to "row max".
    std::vector<double> rowMin, rowMax;
};

// The plot area takes what the axes, labels and colour bar leave of width x height; each of
// its pixels shows the cell under its centre. Throws std::invalid_argument as linePlotLayout
// (and for values that do not fill rows x columns).
PlotLayout heatmapLayout(const HeatmapPlot& map, int width, int height);
inline Image heatmapImage(const HeatmapPlot& map, int width, int height) { return drawPlot(heatmapLayout(map, width, height)); }
// Where the cells are drawn in heatmapLayout's picture (for tests and hover readouts).
struct PlotArea {
    int x0, y0, x1, y1;  // [x0, x1) x [y0, y1) in pixels
};
PlotArea heatmapArea(const HeatmapPlot& map, int width, int height);

}  // namespace stripview
