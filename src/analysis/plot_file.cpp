#include "analysis/plot_file.hpp"

#include <stdexcept>

#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview {

std::vector<std::string> plotFileKinds() {
    std::vector<std::string> kinds = {"png", "jpg", "jpeg"};
    if (drawsPlotDocuments()) kinds.insert(kinds.end(), {"svg", "pdf"});
    return kinds;
}

void writePlot(const PlotLayout& layout, const std::string& path, int jpegQuality) {
    if (hasExtension(path, "pdf") || hasExtension(path, "svg")) {
        const std::string bytes = plotDocument(layout, hasExtension(path, "pdf") ? PlotDocument::Pdf : PlotDocument::Svg);
        writeFileAtomically(path, bytes.data(), bytes.size());
    } else if (hasExtension(path, "png") || hasExtension(path, "jpg") || hasExtension(path, "jpeg")) {
        writeImage(drawPlot(layout), path, jpegQuality);
    } else {
        throw std::invalid_argument(printable(path) + ": a plot is .png, .jpg, .jpeg, .svg or .pdf");
    }
}

}  // namespace stripview
