// Time histories and chain maps of two runs of the same chain (`history A --compare B`,
// `map A --compare B`): B is read at A's frame times, interpolated between its own frames
// (chain/interpolate.hpp, as render --compare draws it), so that runs written at different
// frame rates are matched by simulation time, not by frame index.
//
// How to use:
//   checkComparable(a.info(), b.info(), "a.svr", "b.svr");           // viewer/compare.hpp
//   TimeWindow w = commonWindow(a.info(), b.info(), window, "b.svr"); // A's frames inside B's run
//   ResampledSource bAtA(b, framesTimes(a.info(), w));               // B at A's frame times
//   History h = compareHistories(readHistory(a, q), readHistory(bAtA, q));  // A, B, A - B
//   ChainMap d = differenceMap(computeChainMap(a, ..., w), computeChainMap(bAtA, ..., w, ..., &path));
//   writePng(heatmapImage(differenceMapPlot(d, info, MapRange::Global), 800, 600), "d.png");
//
// The rows are A's frames inside the window and inside B's run: A's frames before B's first
// or after B's last time are left out (clipped to the common window, never extrapolated);
// no A frame in the common window is an InputError.
#pragma once

#include <string>
#include <vector>

#include "analysis/chain_map.hpp"
#include "analysis/envelope.hpp"
#include "analysis/history.hpp"
#include "chain/chain.hpp"

namespace stripview {

// B's states at the given times (each between B's two frames that bracket it, linear as
// statesAtTime; a time at one of B's frames is that frame exactly). Its info is B's with
// frameTimes = times; `b` must outlive it. Times must be increasing and inside B's run.
class ResampledSource : public FrameSource {
public:
    ResampledSource(FrameSource& b, std::vector<double> times);
    const ChainInfo& info() const override { return info_; }
    // B's one or two frames around the time (its frame `frame`'s) are ready; asks for them.
    bool frameReady(size_t frame) const override;
    void requestFrame(size_t frame) override;

protected:
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override;
    void readSelected(size_t frame, size_t field, const std::vector<size_t>& plates,
                      std::vector<StripState>& out) override;
    void readBodies(size_t frame, std::vector<BodyPose>& out) override;

private:
    struct Bracket {
        size_t k = 0;
        double w = 0;  // weight of frame k + 1 (0: frame k alone)
    };
    Bracket bracket(size_t frame) const;
    FrameSource& b_;
    ChainInfo info_;
    std::vector<StripState> s0_, s1_;
};

// `window` clipped to B's run [first, last frame time]; throws InputError ("compare: no frame
// of a.svr in b.svr's run (0 .. 1.5 s) and --from/--to") when no frame of A falls in it.
TimeWindow commonWindow(const ChainInfo& a, const ChainInfo& b, const TimeWindow& window, const std::string& nameA,
                        const std::string& nameB);
// The times of info's frames inside the window, in order.
std::vector<double> frameTimesIn(const ChainInfo& info, const TimeWindow& window);

// Per column of `a` (same rows as `b`, the same request): "A <name>", "B <name>" and, but for
// a probe's plate index, "A - B <name>" (quantity "diff:<q>").
History compareHistories(const History& a, const History& b);
// One panel per quantity with A's and B's curves ("A plate 560", "B plate 560"), then one
// panel per quantity of A - B.
LinePlot compareHistoryPlot(const History& compared, const std::string& title);
// historyJson with "a" and "b": the two files' names.
std::string compareHistoryJson(const History& compared, const std::string& nameA, const std::string& nameB);

// Cell by cell A - B (NaN where either is); the quantity marked as a difference, so that its
// title reads "strain, A - B". Throws std::invalid_argument when the shapes differ.
ChainMap differenceMap(const ChainMap& a, const ChainMap& b);
// chainMapCsv of a difference map, its columns named "A - B strain @ plate 12".
std::string differenceMapCsv(const ChainMap& d, const ChainInfo& info);
// A diverging map (cool to warm) centred at zero: Global over the largest |A - B| of the map,
// Frame per row's, Fixed [fixedMin, fixedMax] as given.
HeatmapPlot differenceMapPlot(const ChainMap& d, const ChainInfo& info, MapRange range, double fixedMin = 0,
                              double fixedMax = 1);

}  // namespace stripview
