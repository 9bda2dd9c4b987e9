#include "viewer/analysis_jobs.hpp"

#include <chrono>

#include "viewer/viewer.hpp"

namespace stripview {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

HistoryRequest historyRequest(const ChainInfo& info, std::vector<size_t> plates, const std::vector<std::string>& names) {
    HistoryRequest q;
    q.plates = std::move(plates);
    for (const std::string& n : names) q.quantities.push_back(parseQuantitySpec(info, n));
    return q;
}

}  // namespace

HistoryJob::HistoryJob(FrameSource& source, std::vector<size_t> plates, const std::vector<std::string>& quantities)
    : source_(source), reader_(source.info(), historyRequest(source.info(), std::move(plates), quantities)) {}

bool HistoryJob::step(double ms) {
    const Clock::time_point t0 = Clock::now();
    try {
        while (!reader_.done() && msSince(t0) < ms) reader_.step(source_, 1);
    } catch (const PendingRead&) {
        // the bytes are on their way: the next step reads this frame again
    }
    return reader_.done();
}

ChainMapJob::ChainMapJob(FrameSource& source, const std::string& quantity, MapAxis by, size_t bins, size_t maxRows)
    : source_(source),
      quantity_(parseQuantitySpec(source.info(), quantity)),
      reader_(source.info(), quantity_, by, bins, {}, maxRows),
      envelope_(source.info(), {quantity_}) {}

bool ChainMapJob::step(double ms) {
    const Clock::time_point t0 = Clock::now();
    try {
        if (reader_.needsPath()) {
            source_.readFrame(0, states_, 0);
            reader_.setPath(states_);
        }
        while (!reader_.done() && msSince(t0) < ms) {
            const size_t k = reader_.nextFrame();
            source_.readFrame(k, states_, quantity_.field);
            envelope_.add(k, quantity_.field, states_);  // one read for the map and the worst plate
            reader_.add(states_);
        }
    } catch (const PendingRead&) {
    }
    return reader_.done();
}

WorstPlate ChainMapJob::worst() const {
    return worstPlate(envelope_.results(reader_.done()).front(), source_.info());
}

HeatmapPlot ChainMapJob::plot(ColorMap colors) const {
    return chainMapPlot(reader_.map(), source_.info(), MapRange::Global, colors);
}

}  // namespace stripview
