// Chain maps: a quantity over time (rows, one per frame) and across the chain (columns),
// either per plate (--by plate: column i follows plate i as it runs round) or per position
// along the chain's path (--by position: fixed in space, so the spans and the wraps are
// stationary bands while the plates move through them); or the bodies' field over time, a
// column per body (MapAxis::Body, `map --body-field`).
//
// How to use:
//   ChainMap m = computeChainMap(source, parseQuantitySpec(info, "strain"), MapAxis::Position, 400);
//   double v = m.at(row, column);              // NaN: no plate there in that frame
//   HeatmapPlot p = chainMapPlot(m, info, MapRange::Global, ColorMap::Viridis);
//   writePng(heatmapImage(p, 800, 600), "map.png");
//
// The path, per frame: the plates' chord midpoints, in plate index order, closed (the last
// plate joins the first), projected onto the chain's plane (the plane through frame 0's
// midpoints' centroid whose normal is their direction of least spread, so the plates side by
// side across the chain's width, which differ only along that normal, fall on one point).
// Arc length runs along that polyline in the direction of increasing plate index, from the
// point of it nearest a fixed reference R: frame 0's midpoint of largest x (projected). R is
// the same at every frame, and the point of the loop nearest it moves continuously as the
// plates move, so a bin is the same place at every frame. Bins are frame 0's loop length /
// bins wide; a position past the last bin (a longer loop) falls in the last one. A bin's
// value is the signed peak (largest |value|) of the plates in it; a bin no plate falls in
// takes the nearer non-empty bin of its row (so the picture has no holes when bins are finer
// than the plates).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "analysis/envelope.hpp"
#include "analysis/plot.hpp"
#include "chain/chain.hpp"
#include "chain/quantity_spec.hpp"

namespace stripview {

// Body: a column per rigid body (pins, sheaves), the bodies' own field (ChainInfo::bodyField;
// the quantity is not used); InputError for a run whose bodies carry none.
enum class MapAxis { Plate, Position, Body };
// The colour range, as render's --range: over every value of the map, per row (frame), given,
// centred at zero over every value (-m..m, m the largest magnitude), or Auto: Symmetric for a
// signed quantity on a diverging map, else Global (effectiveMapRange).
enum class MapRange { Global, Frame, Fixed, Symmetric, Auto };
MapRange effectiveMapRange(MapRange range, const QuantitySpec& q, ColorMap map);

struct ChainMap {
    MapAxis by = MapAxis::Plate;
    QuantitySpec quantity;
    size_t rows = 0, columns = 0;
    std::vector<double> values;   // rows * columns, row-major
    std::vector<double> time;     // per row
    std::vector<size_t> frame;    // per row
    double binWidth = 1;          // Position: metres per column (Plate: 1)
    double loopLength = 0;        // Position: frame 0's loop length, m
    glm::dvec3 reference{0.0};    // Position: R
    double at(size_t row, size_t column) const { return values[row * columns + column]; }
};

// Per frame and plate: the arc length position (m, in [0, loop length)) of the plates' midpoints
// along the path defined above, with `reference` and `normal` fixed (what computeChainMap uses).
struct PathFrame {
    glm::dvec3 centroid{0.0}, normal{0, 0, 1};
    glm::dvec3 reference{0.0};
    double loopLength = 0;  // > 0: the bins' loop length (computeChainMap's `path`); 0: frame 0's
};
PathFrame pathFrame(const std::vector<StripState>& frame0);
std::vector<double> pathPositions(const std::vector<StripState>& states, const PathFrame& path, double& loopLength);

// maxRows > 0: consecutive frames are taken together so that there are at most that many
// rows (a picture shows no more rows than its height), each cell the peak (largest |value|)
// of its frames, the row's time and frame those of its first. Throws InputError for an
// envelope quantity, bins out of 1 .. 100000, or more than kMaxMapCells cells. `path`
// (Position): another run's path frame, so that two runs' bins are the same places (compare);
// by default the source's frame 0's.
constexpr size_t kMaxMapCells = 50000000;  // 400 MB of doubles
ChainMap computeChainMap(FrameSource& source, const QuantitySpec& quantity, MapAxis by, size_t bins = 400,
                         const TimeWindow& window = {}, const PassProgress& progress = {}, size_t maxRows = 0,
                         const PathFrame* path = nullptr);
// The path frame computeChainMap(source, ..., Position) measures from: frame 0's, with its loop length.
PathFrame sourcePathFrame(FrameSource& source);

// computeChainMap frame by frame, for a streamed source (frames that arrive later:
// FrameSource::frameReady) and for a pass that reads the frames for more than the map:
//   ChainMapReader r(info, q, MapAxis::Plate, 400, {}, 300);  // InputError as computeChainMap
//   while (!r.done()) r.step(source, 8);        // stops at a frame not ready (asked for); call again
//   // or, once source.frameReady(r.nextFrame()):
//   //     source.readFrame(r.nextFrame(), states, q.field); r.add(states);
//   const ChainMap& m = r.map();
class ChainMapReader {
public:
    ChainMapReader(const ChainInfo& info, const QuantitySpec& quantity, MapAxis by, size_t bins = 400,
                   const TimeWindow& window = {}, size_t maxRows = 0);
    // --by position first needs frame 0 (its path); step reads it, or give it here, with
    // another run's path frame when two runs' bins must be the same places (compare).
    bool needsPath() const { return by_ == MapAxis::Position && !havePath_; }
    void setPath(const std::vector<StripState>& frame0, const PathFrame* fixed = nullptr);
    size_t nextFrame() const { return frames_[next_]; }
    // The states of nextFrame(), read with quantity.field.
    void add(const std::vector<StripState>& states);
    void step(FrameSource& source, size_t frames);
    bool done() const { return next_ >= frames_.size(); }
    size_t framesDone() const { return next_; }
    size_t framesTotal() const { return frames_.size(); }
    const ChainMap& map() const { return m_; }
    ChainMap take() { return std::move(m_); }  // when done: the cells without a copy

private:
    const ChainInfo& info_;
    MapAxis by_;
    size_t bins_;
    std::vector<size_t> frames_;
    size_t group_ = 1, next_ = 0;
    bool havePath_ = false;
    PathFrame path_;
    ChainMap m_;
    std::vector<double> row_;
    std::vector<StripState> states_;
    std::vector<BodyPose> poses_;
    void addBodies(const std::vector<BodyPose>& poses);
};

// The map as a heatmap with its axes named ("plate", "position along the chain [m]", "time
// [s]"), the title the quantity's, and the colour range: Global over the map's values,
// Frame per row, Fixed [fixedMin, fixedMax].
HeatmapPlot chainMapPlot(const ChainMap& m, const ChainInfo& info, MapRange range, ColorMap map,
                         double fixedMin = 0, double fixedMax = 1);

// "time [s]" then one column per plate or bin ("strain @ plate 12" / "strain @ s 0.0123 m", the
// bin's centre), one row per frame; numbers exactly (exactNumber: they read back to the same double), empty where no plate was drawable.
std::string chainMapCsv(const ChainMap& m, const ChainInfo& info);

}  // namespace stripview
