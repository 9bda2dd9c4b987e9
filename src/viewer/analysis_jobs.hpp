// The analysis beside a viewer's 3D view: the time histories of chosen plates and the chain
// map of a quantity (with its worst plate), computed by the code of `stripview history` and
// `stripview map` (analysis/history.hpp, analysis/chain_map.hpp), a slice of time per call so
// that a front end keeps drawing, and a streamed source (the browser's File read by slices,
// whose reads throw PendingRead) just waits for its bytes.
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
// A job reads from the source it was made with: make a new one when the viewer opens another.
#pragma once

#include <string>
#include <vector>

#include "analysis/chain_map.hpp"
#include "analysis/envelope.hpp"
#include "analysis/history.hpp"
#include "analysis/plot.hpp"
#include "render/colormap.hpp"
#include "render/image.hpp"

namespace stripview {

class HistoryJob {
public:
    HistoryJob(FrameSource& source, std::vector<size_t> plates, const std::vector<std::string>& quantities);
    // Reads frames for about `ms` milliseconds (at least one frame when its bytes are there);
    // true when the history is complete. A read still waiting for bytes ends the slice.
    bool step(double ms);
    bool done() const { return reader_.done(); }
    size_t framesDone() const { return reader_.framesDone(); }
    size_t framesTotal() const { return reader_.framesTotal(); }
    const History& history() const { return reader_.history(); }
    std::string csv() const { return historyCsv(reader_.history()); }
    std::string json(const std::string& sourceName) const { return historyJson(reader_.history(), sourceName); }

private:
    FrameSource& source_;
    HistoryReader reader_;
};

class ChainMapJob {
public:
    // quantity: a name of chain/quantity_spec.hpp (instantaneous); maxRows > 0 caps the rows
    // (frames taken together, as `map` does for a picture's height).
    ChainMapJob(FrameSource& source, const std::string& quantity, MapAxis by, size_t bins, size_t maxRows);
    bool step(double ms);  // as HistoryJob::step
    bool done() const { return reader_.done(); }
    size_t framesDone() const { return reader_.framesDone(); }
    size_t framesTotal() const { return reader_.framesTotal(); }
    const ChainMap& map() const { return reader_.map(); }
    // Over the frames read so far (complete once done()).
    WorstPlate worst() const;
    HeatmapPlot plot(ColorMap colors) const;  // the global range, as `map --range global`
    Image image(int width, int height, ColorMap colors) const { return heatmapImage(plot(colors), width, height); }
    PlotArea area(int width, int height) const { return heatmapArea(plot(ColorMap::Viridis), width, height); }

private:
    FrameSource& source_;
    QuantitySpec quantity_;
    ChainMapReader reader_;
    EnvelopePass envelope_;
    std::vector<StripState> states_;
};

}  // namespace stripview
