// The analysis beside a viewer's 3D view: the time histories of chosen plates and the chain
// map of a quantity (with its worst plate), computed by the code of `stripview history` and
// `stripview map` (analysis/history.hpp, analysis/chain_map.hpp), a slice of time per call so
// that a front end keeps drawing, and a streamed source (the browser's File read by slices:
// FrameSource::frameReady) just waits for its bytes: a step reads no frame that is not ready,
// asks for it (FrameSource::requestFrame) and ends; once its bytes arrived the next step reads it.
//
// How to use (source: the viewer's, Viewer::frameSource()):
//   HistoryJob h(source, {560, 561}, {"strain", "field:stress"});   // InputError for bad names
//   while (!h.step(8)) waitForBytesOrNextFrame();   // true when every frame is read
//   std::string csv = h.csv();                      // what `stripview history -o h.csv` writes
//
//   ChainMapJob m(source, "strain", MapAxis::Plate, 400, 300);      // at most 300 rows
//   while (!m.step(8)) ...;
//   Image picture = m.image(480, 300, ColorMap::Viridis);           // `stripview map`'s picture
//   PlotArea cells = m.area(480, 300);              // where its cells are, for a hover readout
//   WorstPlate w = m.worst();                       // the plate of largest |value| over the run
//
// Comparing two runs (Viewer::compareSource()): give B as `compareWith` and the job reads A,
// then B at A's frame times (analysis/compare_runs.hpp, as `history A --compare B` and
// `map A --compare B` do): the history's columns are A, B and A - B, the map is A - B (a
// diverging map centred at zero), its worst plate the one of largest |A - B| (by plate).
//
// A job reads from the sources it was made with: make a new one when the viewer opens another.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "analysis/chain_map.hpp"
#include "analysis/compare_runs.hpp"
#include "analysis/envelope.hpp"
#include "analysis/history.hpp"
#include "analysis/plot.hpp"
#include "image/colormap.hpp"
#include "image/image.hpp"

namespace stripview {

class HistoryJob {
public:
    // compareWith: B (InputError when no frame of A is inside B's run). bodies: columns of
    // the bodies' field too (HistoryRequest::bodies; InputError as readHistory's).
    HistoryJob(FrameSource& source, std::vector<size_t> plates, const std::vector<std::string>& quantities,
               FrameSource* compareWith = nullptr, const std::vector<size_t>& bodies = {});
    // Reads frames for about `ms` milliseconds (at least one frame when its bytes are there);
    // true when the history is complete. A frame not ready yet ends the slice (it is asked for).
    bool step(double ms);
    bool done() const;
    size_t framesDone() const;
    size_t framesTotal() const;
    // A's so far; once done, when comparing, compareHistories' A, B and A - B.
    const History& history() const { return compared_ ? *compared_ : reader_.history(); }
    std::string csv() const { return historyCsv(history()); }
    std::string json(const std::string& sourceName) const { return historyJson(history(), sourceName); }

private:
    FrameSource& source_;
    std::unique_ptr<ResampledSource> bAtA_;  // B at A's frame times (comparing)
    HistoryReader reader_;
    std::unique_ptr<HistoryReader> readerB_;
    std::unique_ptr<History> compared_;
};

class ChainMapJob {
public:
    // quantity: a name of chain/quantity_spec.hpp (instantaneous); maxRows > 0 caps the rows
    // (frames taken together, as `map` does for a picture's height).
    // compareWith: B, the map then A - B (InputError when no frame of A is inside B's run).
    ChainMapJob(FrameSource& source, const std::string& quantity, MapAxis by, size_t bins, size_t maxRows,
                FrameSource* compareWith = nullptr);
    bool step(double ms);  // as HistoryJob::step
    bool done() const;
    size_t framesDone() const;
    size_t framesTotal() const;
    // A's so far; once done, when comparing, differenceMap's A - B.
    const ChainMap& map() const { return difference_ ? *difference_ : reader_.map(); }
    // Over the frames read so far (complete once done()).
    WorstPlate worst() const;
    // The global range, as `map --range global`; comparing, differenceMapPlot's (colors unused).
    HeatmapPlot plot(ColorMap colors) const;
    // Drawn by image/'s raster (rasterPlot) in every build, as the legend's text is: the
    // corner is part of the 3D picture, which the window, render and the page draw alike
    // (Cairo, natively only, would differ from the page's on every text edge).
    Image image(int width, int height, ColorMap colors) const {
        return rasterPlot(heatmapLayout(plot(colors), width, height));
    }
    PlotArea area(int width, int height) const { return heatmapArea(plot(ColorMap::Viridis), width, height); }

private:
    bool stepB(double ms);
    FrameSource& source_;
    QuantitySpec quantity_;
    TimeWindow window_;
    std::unique_ptr<ResampledSource> bAtA_;
    ChainMapReader reader_;
    std::unique_ptr<ChainMapReader> readerB_;
    std::unique_ptr<ChainMap> difference_;
    EnvelopePass envelope_;
    std::vector<StripState> states_;
};

}  // namespace stripview
