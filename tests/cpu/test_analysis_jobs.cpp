// The viewers' analysis jobs (viewer/analysis_jobs.hpp) on a streamed source whose reads throw
// PendingRead until their bytes have "arrived": stepped to the end they give what `stripview
// history` and `stripview map` compute in one go (readHistory, computeChainMap), and the
// chain map's worst plate is the envelope's.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "analysis/chain_map.hpp"
#include "analysis/envelope.hpp"
#include "analysis/history.hpp"
#include "chain/demo_chain.hpp"
#include "viewer/analysis_jobs.hpp"
#include "viewer/viewer.hpp"

using namespace stripview;

namespace {

DemoParams smallDemo() {
    DemoParams p;
    p.links = 50;
    p.platesAcross = 1;
    p.frames = 9;
    p.duration = 0.15;
    return p;
}

// Each (frame, field) read throws PendingRead the first time, as a browser's File does
// before its slice has been read.
class Streamed : public FrameSource {
public:
    explicit Streamed(DemoParams p) : demo_(p) {}
    const ChainInfo& info() const override { return demo_.info(); }
    int pending = 0;

protected:
    void arrive(size_t frame, size_t field) {
        if (arrived_.insert({frame, field}).second) {
            ++pending;
            throw PendingRead{};
        }
    }
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override {
        arrive(frame, field);
        demo_.readFrame(frame, out, field);
    }
    void readSelected(size_t frame, size_t field, const std::vector<size_t>& plates,
                      std::vector<StripState>& out) override {
        arrive(frame, field);
        demo_.readPlateStates(frame, plates, out, field);
    }

private:
    DemoChain demo_;
    std::set<std::pair<size_t, size_t>> arrived_;
};

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

TEST(AnalysisJobs, AHistoryOfAStreamedSourceIsTheOneReadInOneGo) {
    Streamed streamed(smallDemo());
    HistoryJob job(streamed, {3, 17}, {"strain", "field:tension"});
    int steps = 0;
    while (!job.step(50)) ASSERT_LT(++steps, 1000);
    EXPECT_GT(streamed.pending, 0);
    DemoChain demo(smallDemo());
    HistoryRequest q;
    q.plates = {3, 17};
    q.quantities = {parseQuantitySpec(demo.info(), "strain"), parseQuantitySpec(demo.info(), "field:tension")};
    const History want = readHistory(demo, q);
    EXPECT_EQ(job.history().time, want.time);
    EXPECT_EQ(job.history().frame, want.frame);
    ASSERT_EQ(job.history().values.size(), want.values.size());
    for (size_t c = 0; c < want.values.size(); ++c) {
        ASSERT_EQ(job.history().values[c].size(), want.values[c].size());
        for (size_t r = 0; r < want.values[c].size(); ++r) EXPECT_TRUE(same(job.history().values[c][r], want.values[c][r]));
    }
    EXPECT_EQ(job.csv(), historyCsv(want));
}

TEST(AnalysisJobs, AChainMapOfAStreamedSourceIsTheOneReadInOneGoWithItsWorstPlate) {
    for (MapAxis by : {MapAxis::Plate, MapAxis::Position}) {
        SCOPED_TRACE(by == MapAxis::Plate ? "by plate" : "by position");
        Streamed streamed(smallDemo());
        ChainMapJob job(streamed, "strain", by, 30, 4);  // 9 frames in rows of 3
        int steps = 0;
        while (!job.step(50)) ASSERT_LT(++steps, 1000);
        DemoChain demo(smallDemo());
        const QuantitySpec strain = parseQuantitySpec(demo.info(), "strain");
        const ChainMap want = computeChainMap(demo, strain, by, 30, {}, {}, 4);
        EXPECT_EQ(job.map().rows, want.rows);
        EXPECT_EQ(job.map().columns, want.columns);
        EXPECT_EQ(job.map().time, want.time);
        ASSERT_EQ(job.map().values.size(), want.values.size());
        for (size_t i = 0; i < want.values.size(); ++i) EXPECT_TRUE(same(job.map().values[i], want.values[i])) << i;
        const WorstPlate w = job.worst(), e = worstPlate(computeEnvelope(demo, strain), demo.info());
        ASSERT_TRUE(w.found);
        EXPECT_EQ(w.plate, e.plate);
        EXPECT_EQ(w.frame, e.frame);
        EXPECT_EQ(w.value, e.value);
    }
}

TEST(AnalysisJobs, BadRequestsNameWhatIsWrong) {
    DemoChain demo(smallDemo());
    EXPECT_THROW(HistoryJob(demo, {5000}, {"strain"}), InputError);
    EXPECT_THROW(HistoryJob(demo, {1}, {"nonsense"}), InputError);
    EXPECT_THROW(HistoryJob(demo, {1}, {"max:strain"}), InputError);
    EXPECT_THROW(ChainMapJob(demo, "range:strain", MapAxis::Plate, 10, 0), InputError);
}
