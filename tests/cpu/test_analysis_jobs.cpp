// The viewers' analysis jobs (viewer/analysis_jobs.hpp) on a streamed source whose frames are
// not ready until they have been asked for once: stepped to the end they give what `stripview
// history` and `stripview map` compute in one go (readHistory, computeChainMap), and the
// chain map's worst plate is the envelope's; comparing with a second streamed run, what
// `history/map A --compare B` compute (analysis/compare_runs.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "analysis/chain_map.hpp"
#include "analysis/compare_runs.hpp"
#include "analysis/envelope.hpp"
#include "analysis/history.hpp"
#include "chain/demo_chain.hpp"
#include "io/json_input.hpp"
#include "support/gated_source.hpp"
#include "viewer/analysis_jobs.hpp"

using namespace stripview;

namespace {

DemoParams jobsDemo() { return test::shortDemo(); }

// A frame is ready once it has been asked for, as a browser's File slice is by the next
// step after its request (the reads check readiness: FrameSource::readFrame).
struct Streamed : test::GatedDemo {
    explicit Streamed(DemoParams p) : GatedDemo(p, Release::WhenAsked) {}
};

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

TEST(AnalysisJobs, AHistoryOfAStreamedSourceIsTheOneReadInOneGo) {
    Streamed streamed(jobsDemo());
    HistoryJob job(streamed, {3, 17}, {"strain", "field:tension"});
    int steps = 0;
    while (!job.step(50)) ASSERT_LT(++steps, 1000);
    EXPECT_FALSE(streamed.requests.empty());
    DemoChain demo(jobsDemo());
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
        Streamed streamed(jobsDemo());
        ChainMapJob job(streamed, "strain", by, 30, 4);  // 9 frames in rows of 3
        int steps = 0;
        while (!job.step(50)) ASSERT_LT(++steps, 1000);
        DemoChain demo(jobsDemo());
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

// B misaligned, with other frame times and a shorter run: A's frames after B's end are left
// out, B is interpolated at A's times, as the CLI's --compare reads them.
TEST(AnalysisJobs, ComparingAStreamedRunGivesWhatCompareComputesInOneGo) {
    DemoParams pb = jobsDemo();
    pb.misalignment = 3e-3, pb.frames = 7, pb.duration = 0.12;
    Streamed a(jobsDemo()), b(pb);
    HistoryJob h(a, {3, 17}, {"strain"}, &b);
    int steps = 0;
    while (!h.step(50)) ASSERT_LT(++steps, 1000);
    DemoChain demoA(jobsDemo()), demoB(pb);
    const TimeWindow w = commonWindow(demoA.info(), demoB.info(), {}, "A", "B");
    ResampledSource bAtA(demoB, frameTimesIn(demoA.info(), w));
    HistoryRequest q;
    q.plates = {3, 17};
    q.quantities = {parseQuantitySpec(demoA.info(), "strain")};
    q.window = w;
    const History want = compareHistories(readHistory(demoA, q), readHistory(bAtA, q));
    EXPECT_LT(want.time.size(), jobsDemo().frames);  // some of A's frames are past B's end
    EXPECT_EQ(h.csv(), historyCsv(want));
    EXPECT_EQ(h.history().columns[2].name, "A - B plate 3 strain");
    for (MapAxis by : {MapAxis::Plate, MapAxis::Position}) {
        SCOPED_TRACE(by == MapAxis::Plate ? "by plate" : "by position");
        Streamed sa(jobsDemo()), sb(pb);
        ChainMapJob m(sa, "strain", by, 30, 4, &sb);
        steps = 0;
        while (!m.step(50)) ASSERT_LT(++steps, 1000);
        const PathFrame path = sourcePathFrame(demoA);
        const ChainMap d = differenceMap(computeChainMap(demoA, q.quantities[0], by, 30, w, {}, 4),
                                         computeChainMap(bAtA, q.quantities[0], by, 30, w, {}, 4, &path));
        EXPECT_EQ(m.map().time, d.time);
        ASSERT_EQ(m.map().values.size(), d.values.size());
        for (size_t i = 0; i < d.values.size(); ++i) EXPECT_TRUE(same(m.map().values[i], d.values[i])) << i;
        EXPECT_TRUE(m.map().quantity.difference);
        EXPECT_EQ(m.plot(ColorMap::Viridis).min, -m.plot(ColorMap::Viridis).max);  // centred at zero
        EXPECT_EQ(m.worst().found, by == MapAxis::Plate);
    }
}

TEST(AnalysisJobs, BadRequestsNameWhatIsWrong) {
    DemoChain demo(jobsDemo());
    EXPECT_THROW(HistoryJob(demo, {5000}, {"strain"}), InputError);
    EXPECT_THROW(HistoryJob(demo, {1}, {"nonsense"}), InputError);
    EXPECT_THROW(HistoryJob(demo, {1}, {"max:strain"}), InputError);
    EXPECT_THROW(ChainMapJob(demo, "range:strain", MapAxis::Plate, 10, 0), InputError);
}
