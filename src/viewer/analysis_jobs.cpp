#include "viewer/analysis_jobs.hpp"

#include <cmath>

#include "viewer/stopwatch.hpp"

namespace stripview {

namespace {

using Clock = SteadyClock;

// All of A's run, or, comparing, its part inside B's run (as `history/map --compare`).
TimeWindow windowOf(FrameSource& a, FrameSource* b) {
    return b ? commonWindow(a.info(), b->info(), TimeWindow{}, "A", "B") : TimeWindow{};
}

std::unique_ptr<ResampledSource> resampled(FrameSource& a, FrameSource* b) {
    return b ? std::make_unique<ResampledSource>(*b, frameTimesIn(a.info(), windowOf(a, b))) : nullptr;
}

HistoryRequest historyRequest(const ChainInfo& info, std::vector<size_t> plates, const std::vector<std::string>& names,
                              const TimeWindow& window, const std::vector<size_t>& bodies) {
    HistoryRequest q;
    q.plates = std::move(plates);
    q.bodies = bodies;
    q.window = window;
    for (const std::string& n : names) q.quantities.push_back(parseQuantitySpec(info, n));
    return q;
}

// Steps `r` for what is left of the slice; false when it stopped at a frame not ready (asked
// for: a later step goes on once its bytes have arrived).
bool readFor(HistoryReader& r, FrameSource& source, Clock::time_point t0, double ms) {
    while (!r.done() && msSince(t0) < ms) {
        const size_t before = r.framesDone();
        r.step(source, 1);
        if (r.framesDone() == before) return false;
    }
    return true;
}

}  // namespace

HistoryJob::HistoryJob(FrameSource& source, std::vector<size_t> plates, const std::vector<std::string>& quantities,
                       FrameSource* compareWith, const std::vector<size_t>& bodies)
    : source_(source),
      bAtA_(resampled(source, compareWith)),
      reader_(source.info(), historyRequest(source.info(), plates, quantities, windowOf(source, compareWith), bodies)) {
    if (bAtA_)
        readerB_ = std::make_unique<HistoryReader>(bAtA_->info(), historyRequest(source.info(), plates, quantities, {}, bodies));
}

bool HistoryJob::step(double ms) {
    const Clock::time_point t0 = Clock::now();
    if (readFor(reader_, source_, t0, ms) && readerB_ && reader_.done()) readFor(*readerB_, *bAtA_, t0, ms);
    if (readerB_ && readerB_->done() && reader_.done() && !compared_)
        compared_ = std::make_unique<History>(compareHistories(reader_.history(), readerB_->history()));
    return done();
}

bool HistoryJob::done() const { return reader_.done() && (!readerB_ || compared_); }
size_t HistoryJob::framesDone() const { return reader_.framesDone() + (readerB_ ? readerB_->framesDone() : 0); }
size_t HistoryJob::framesTotal() const { return reader_.framesTotal() + (readerB_ ? readerB_->framesTotal() : 0); }

ChainMapJob::ChainMapJob(FrameSource& source, const std::string& quantity, MapAxis by, size_t bins, size_t maxRows,
                         FrameSource* compareWith)
    : source_(source),
      quantity_(parseQuantitySpec(source.info(), quantity)),
      window_(windowOf(source, compareWith)),
      bAtA_(resampled(source, compareWith)),
      reader_(source.info(), quantity_, by, bins, window_, maxRows),
      envelope_(source.info(), {quantity_}) {
    if (bAtA_) readerB_ = std::make_unique<ChainMapReader>(bAtA_->info(), quantity_, by, bins, window_, maxRows);
}

bool ChainMapJob::done() const { return reader_.done() && (!readerB_ || difference_); }
size_t ChainMapJob::framesDone() const { return reader_.framesDone() + (readerB_ ? readerB_->framesDone() : 0); }
size_t ChainMapJob::framesTotal() const { return reader_.framesTotal() + (readerB_ ? readerB_->framesTotal() : 0); }

// B's map after A's: its bins at A's places (A's path frame, as `map --compare` measures).
bool ChainMapJob::stepB(double ms) {
    const Clock::time_point t0 = Clock::now();
    if (readerB_->needsPath()) {
        if (!source_.readyOrRequest(0) || !bAtA_->readyOrRequest(0)) return false;
        const PathFrame pathOfA = sourcePathFrame(source_);
        bAtA_->readFrame(0, states_, 0);
        readerB_->setPath(states_, &pathOfA);
    }
    while (!readerB_->done() && msSince(t0) < ms) {
        if (!bAtA_->readyOrRequest(readerB_->nextFrame())) return false;
        bAtA_->readFrame(readerB_->nextFrame(), states_, quantity_.field);
        readerB_->add(states_);
    }
    if (readerB_->done()) difference_ = std::make_unique<ChainMap>(differenceMap(reader_.map(), readerB_->map()));
    return done();
}

bool ChainMapJob::step(double ms) {
    const Clock::time_point t0 = Clock::now();
    if (reader_.needsPath()) {
        if (!source_.readyOrRequest(0)) return false;
        source_.readFrame(0, states_, 0);
        reader_.setPath(states_);
    }
    while (!reader_.done() && msSince(t0) < ms) {
        const size_t k = reader_.nextFrame();
        if (!source_.readyOrRequest(k)) return false;
        source_.readFrame(k, states_, quantity_.field);
        envelope_.add(k, quantity_.field, states_);  // one read for the map and the worst plate
        reader_.add(states_);
    }
    if (readerB_ && reader_.done() && !difference_) return stepB(ms - msSince(t0));
    return done();
}

WorstPlate ChainMapJob::worst() const {
    if (!readerB_) return worstPlate(envelope_.results(reader_.done()).front(), source_.info());
    WorstPlate w;  // comparing: the cell of largest |A - B| (a plate only when by plate)
    const ChainMap& d = map();
    if (!difference_ || d.by != MapAxis::Plate) return w;
    for (size_t r = 0; r < d.rows; ++r)
        for (size_t c = 0; c < d.columns; ++c)
            if (const double v = d.at(r, c); std::isfinite(v) && (!w.found || std::abs(v) > std::abs(w.value)))
                w = {true, c, d.frame[r], v, d.time[r]};
    return w;
}

HeatmapPlot ChainMapJob::plot(ColorMap colors) const {
    if (readerB_) return differenceMapPlot(map(), source_.info(), MapRange::Global);
    return chainMapPlot(reader_.map(), source_.info(), MapRange::Global, colors);
}

}  // namespace stripview
