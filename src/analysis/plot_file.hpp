// A plot's layout (analysis/plot.hpp) as a file, drawn by Cairo: PNG or JPEG (a raster of
// width x height pixels), SVG or PDF (vector, one unit to a pixel: a PDF page of width x
// height points). A build without Cairo (the browser's; STRIPVIEW_WITH_CAIRO=OFF, the boards')
// draws PNG and JPEG with image/'s primitives (plot_raster.cpp) and no SVG or PDF.
//
// How to use:
//   const PlotLayout layout = linePlotLayout(plot, 1000, 640);
//   writePlot(layout, "h.pdf");                        // by the name's extension, atomically
//   std::string pdf = plotDocument(layout, PlotDocument::Pdf);   // the same bytes, in memory
//   outputKind(path, plotFileKinds());                 // the extensions this build writes
//
// The text is DejaVu Sans, the font the rest of the pictures use (image/font.hpp's embedded
// bytes, through FreeType): a PDF embeds the subset it uses (text that can be searched and
// copied), an SVG draws the glyphs' outlines and holds the words once more as invisible
// <text> over them (searchable, read by tools), so no reader needs the font installed.
#pragma once

#include <string>
#include <vector>

#include "analysis/plot.hpp"

namespace stripview {

enum class PlotDocument { Svg, Pdf };

// The SVG or PDF file's bytes. Throws std::invalid_argument in a build without Cairo.
std::string plotDocument(const PlotLayout& layout, PlotDocument kind);
// Whether this build draws SVG and PDF (Cairo).
bool drawsPlotDocuments();
// "png", "jpg", "jpeg" and, with Cairo, "svg", "pdf".
std::vector<std::string> plotFileKinds();

// By the extension of `path` (one of plotFileKinds(), any case; jpegQuality for JPEG).
// Throws std::invalid_argument for another extension, OutputError/ImageError when writing fails.
void writePlot(const PlotLayout& layout, const std::string& path, int jpegQuality = kDefaultJpegQuality);

}  // namespace stripview
