// Plots burnt into images and written as SVG: line plots (time histories) and heatmaps (chain
// maps), with axes, tick labels, a legend per curve and a colour bar. CPU only: the PNG side
// draws with image/font.hpp's text and legend.hpp's rectangles, the SVG side writes UTF-8 text.
//
// How to use:
//   LinePlot p;
//   p.xLabel = "time [s]";
//   p.panels.push_back({"strain", {{"plate 560", times, strains}, {"plate 561", times, other}}});
//   writePng(plotImage(p, 900, 600), "h.png");
//   std::string svg = plotSvg(p, 900, 600);
//
//   HeatmapPlot m;                       // rows (time, top to bottom) x columns, row-major
//   m.rows = frames; m.columns = plates; m.values = ...; m.min = lo; m.max = hi;
//   Image img = heatmapImage(m, 800, 600);
//
// One panel per quantity, stacked: quantities of different units never share an axis. NaN
// values are gaps in a curve and empty (light grey) cells in a heatmap.
#pragma once

#include <string>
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

// Throws std::invalid_argument when the size is below 160 x 120 or above 8192 x 8192.
Image plotImage(const LinePlot& plot, int width, int height);
std::string plotSvg(const LinePlot& plot, int width, int height);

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
// its pixels shows the cell under its centre. Throws std::invalid_argument as plotImage.
Image heatmapImage(const HeatmapPlot& map, int width, int height);
// Where the cells are drawn in heatmapImage's picture (for tests and hover readouts).
struct PlotArea {
    int x0, y0, x1, y1;  // [x0, x1) x [y0, y1) in pixels
};
PlotArea heatmapArea(const HeatmapPlot& map, int width, int height);

}  // namespace stripview
