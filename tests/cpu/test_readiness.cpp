// Streaming as readiness (chain/chain.hpp, FrameSource::frameReady and requestFrame): a
// source whose frames become ready only when the test says so, with every request recorded.
// Reading a frame that is not ready is a logic error; framesReadyAt names the one or two
// frames a time needs; the analysis jobs read nothing until their frames are there, ask for
// each, and end with what a source always ready gives; a results file streamed from bytes
// that arrive later opens once its header has arrived and reads what the whole file reads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <vector>

#include "analysis/chain_map.hpp"
#include "analysis/compare_runs.hpp"
#include "analysis/history.hpp"
#include "chain/demo_chain.hpp"
#include "chain/interpolate.hpp"
#include "chain/results_file.hpp"
#include "support/gated_source.hpp"
#include "support/temp_dir.hpp"
#include "viewer/analysis_jobs.hpp"

using namespace stripview;

namespace readiness_test {

// The demo's short run; its frames ready only once released; requests recorded in order.
DemoParams smallDemo() { return test::shortDemo(); }
using Gated = test::GatedDemo;

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Steps `job` to its end, releasing between steps only what it asked for; the steps taken.
// Each step that is not the last must have asked for something new or read on.
template <class Job>
int stepReleasing(Job& job, std::initializer_list<Gated*> sources) {
    int steps = 0;
    while (!job.step(50)) {
        size_t released = 0;
        for (Gated* g : sources) released += g->releaseRequested();
        EXPECT_GT(released + job.framesDone(), 0u) << "a step that neither read nor asked";
        if (++steps > 1000) {
            ADD_FAILURE() << "never done";
            break;
        }
    }
    return steps;
}

}  // namespace readiness_test


TEST(Readiness, ReadingAFrameThatIsNotReadyIsALogicError) {
    readiness_test::Gated g(readiness_test::smallDemo());
    std::vector<StripState> states;
    std::vector<BodyPose> poses;
    EXPECT_THROW(g.readFrame(2, states), std::logic_error);
    EXPECT_THROW(g.readPlateStates(2, {0, 1}, states), std::logic_error);
    EXPECT_THROW(g.readPlate(2, 0), std::logic_error);
    EXPECT_THROW(g.readBodyPoses(2, poses), std::logic_error);
    EXPECT_TRUE(g.requests.empty()) << "a read does not ask: the consumer does";
    EXPECT_FALSE(g.readyOrRequest(2));
    EXPECT_EQ(g.requests, std::vector<size_t>{2});
    g.releaseRequested();
    EXPECT_TRUE(g.readyOrRequest(2));
    EXPECT_EQ(g.requests.size(), 1u) << "a ready frame is not asked for again";
    EXPECT_NO_THROW(g.readFrame(2, states));
    EXPECT_EQ(states.size(), g.info().plateCount());
    // Out of range stays out_of_range, not a readiness error.
    EXPECT_THROW(g.readFrame(99, states), std::out_of_range);
    // A source in memory or on disk is always ready.
    DemoChain demo(readiness_test::smallDemo());
    EXPECT_TRUE(demo.frameReady(0) && demo.frameReady(8));
}

TEST(Readiness, FramesReadyAtNamesTheOneOrTwoFramesATimeReads) {
    readiness_test::Gated g(readiness_test::smallDemo());
    const std::vector<double>& t = g.info().frameTimes;
    const double between = 0.5 * (t[3] + t[4]);
    EXPECT_FALSE(framesReadyAt(g, between));
    requestFramesAt(g, between);
    EXPECT_EQ(g.requests, (std::vector<size_t>{3, 4}));
    g.released = {3};
    EXPECT_FALSE(framesReadyAt(g, between)) << "both brackets are needed";
    g.requests.clear();
    requestFramesAt(g, between);
    EXPECT_EQ(g.requests, std::vector<size_t>{4}) << "only the one missing is asked for";
    EXPECT_TRUE(framesReadyAt(g, t[3])) << "at a frame's time only that frame";
    g.released = {3, 4};
    ASSERT_TRUE(framesReadyAt(g, between));
    std::vector<StripState> got, want;
    FrameCache cache;
    statesAtTime(g, between, got, cache);
    DemoChain demo(readiness_test::smallDemo());
    statesAtTime(demo, between, want);
    ASSERT_EQ(got.size(), want.size());
    EXPECT_EQ(std::memcmp(got.data(), want.data(), got.size() * sizeof got[0]), 0);
    // Before and after the run: the first or last frame alone (statesAtTime clamps).
    g.requests.clear();
    requestFramesAt(g, -1.0);
    requestFramesAt(g, 1e3);
    EXPECT_EQ(g.requests, (std::vector<size_t>{0, 8}));
    EXPECT_THROW(framesReadyAt(g, std::nan("")), std::invalid_argument);
}

TEST(Readiness, AHistoryJobWaitsForItsFramesAndEndsAsOnAReadySource) {
    readiness_test::Gated g(readiness_test::smallDemo());
    HistoryJob job(g, {3, 17}, {"strain", "field:tension"});
    EXPECT_FALSE(job.step(50));
    EXPECT_FALSE(job.step(50));
    EXPECT_EQ(job.framesDone(), 0u) << "nothing is read before it is ready";
    EXPECT_EQ(g.requests, (std::vector<size_t>{0, 0})) << "the frame it needs, asked for again";
    readiness_test::stepReleasing(job, {&g});
    EXPECT_EQ(g.released.size(), size_t(readiness_test::smallDemo().frames)) << "every frame asked for";
    DemoChain demo(readiness_test::smallDemo());
    HistoryJob ready(demo, {3, 17}, {"strain", "field:tension"});
    EXPECT_TRUE(ready.step(1e9));
    EXPECT_EQ(job.csv(), ready.csv());
    ASSERT_EQ(job.history().values.size(), ready.history().values.size());
    for (size_t c = 0; c < ready.history().values.size(); ++c)
        for (size_t r = 0; r < ready.history().values[c].size(); ++r)
            EXPECT_TRUE(readiness_test::same(job.history().values[c][r], ready.history().values[c][r]));
}

TEST(Readiness, AChainMapJobWaitsForItsFramesAndEndsAsOnAReadySource) {
    for (MapAxis by : {MapAxis::Plate, MapAxis::Position}) {
        SCOPED_TRACE(by == MapAxis::Plate ? "by plate" : "by position");
        readiness_test::Gated g(readiness_test::smallDemo());
        ChainMapJob job(g, "strain", by, 30, 4);
        EXPECT_FALSE(job.step(50));
        EXPECT_EQ(job.framesDone(), 0u);
        ASSERT_EQ(g.requests.size(), 1u);
        EXPECT_EQ(g.requests[0], 0u);
        readiness_test::stepReleasing(job, {&g});
        DemoChain demo(readiness_test::smallDemo());
        ChainMapJob ready(demo, "strain", by, 30, 4);
        EXPECT_TRUE(ready.step(1e9));
        ASSERT_EQ(job.map().values.size(), ready.map().values.size());
        for (size_t i = 0; i < ready.map().values.size(); ++i)
            EXPECT_TRUE(readiness_test::same(job.map().values[i], ready.map().values[i])) << i;
        EXPECT_EQ(job.map().time, ready.map().time);
        EXPECT_EQ(job.worst().plate, ready.worst().plate);
        EXPECT_EQ(job.worst().value, ready.worst().value);
    }
}

// B at A's times (ResampledSource) is ready when B's frames around each time are: comparing,
// the jobs ask B for its own frames.
TEST(Readiness, ComparingAsksTheSecondRunForItsOwnFrames) {
    DemoParams pb = readiness_test::smallDemo();
    pb.misalignment = 3e-3, pb.frames = 7, pb.duration = 0.12;
    readiness_test::Gated a(readiness_test::smallDemo()), b(pb);
    const TimeWindow w = commonWindow(a.info(), b.info(), {}, "A", "B");
    ResampledSource bAtA(b, frameTimesIn(a.info(), w));
    EXPECT_FALSE(bAtA.frameReady(1));
    bAtA.requestFrame(1);
    const double t = bAtA.info().frameTimes[1];
    readiness_test::Gated probe(pb);
    requestFramesAt(probe, t);
    EXPECT_EQ(b.requests, probe.requests) << "B's brackets of A's frame 1";
    b.releaseRequested();
    EXPECT_TRUE(bAtA.frameReady(1));

    readiness_test::Gated sa(readiness_test::smallDemo()), sb(pb);
    ChainMapJob m(sa, "strain", MapAxis::Position, 30, 4, &sb);
    readiness_test::stepReleasing(m, {&sa, &sb});
    EXPECT_FALSE(sb.requests.empty());
    DemoChain da(readiness_test::smallDemo()), db(pb);
    ChainMapJob ready(da, "strain", MapAxis::Position, 30, 4, &db);
    while (!ready.step(1e9)) {
    }
    ASSERT_EQ(m.map().values.size(), ready.map().values.size());
    for (size_t i = 0; i < ready.map().values.size(); ++i)
        EXPECT_TRUE(readiness_test::same(m.map().values[i], ready.map().values[i])) << i;
}

// A results file read through ReadAt from bytes that arrive only when asked for and let in.
TEST(Readiness, AStreamedResultsFileOpensOnceItsHeaderArrivedAndReadsAsTheWholeFile) {
    const test::TempDir tmp;
    const std::string path = tmp.path + "/chain.svr";
    DemoParams p = readiness_test::smallDemo();
    DemoChain demo(p);
    writeResults(path, demo);
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto whole = ResultsFile::open(path);

    std::vector<std::pair<uint64_t, uint64_t>> requests;
    uint64_t arrivedUpTo = 0;  // bytes [0, arrivedUpTo) are there
    bool readBeyond = false;
    ReadAt readAt = [&](uint64_t offset, void* dst, size_t n) -> size_t {
        if (offset + n > arrivedUpTo) readBeyond = true;
        const size_t got = size_t(std::min<uint64_t>(n, bytes.size() - offset));
        std::memcpy(dst, bytes.data() + offset, got);
        return got;
    };
    ByteArrival arrival{[&](uint64_t offset, uint64_t n) { return offset + n <= arrivedUpTo; },
                        [&](uint64_t offset, uint64_t n) { requests.push_back({offset, n}); },
                        {}};  // no size: a file that does not grow
    EXPECT_EQ(ResultsFile::open(readAt, arrival, bytes.size(), "chain.svr"), nullptr);
    ASSERT_EQ(requests.size(), 1u);
    EXPECT_EQ(requests[0].first, 0u) << "the magic first";
    // The header arrives in pieces: each open gets further and asks for the next bytes.
    std::unique_ptr<ResultsFile> file;
    int opens = 1;
    while (!file) {
        arrivedUpTo = std::min<uint64_t>(bytes.size(), requests.back().first + requests.back().second + 7);
        file = ResultsFile::open(readAt, arrival, bytes.size(), "chain.svr");
        ASSERT_LT(++opens, 10000);
    }
    EXPECT_GT(opens, 3);
    EXPECT_FALSE(readBeyond) << "readAt is called for bytes that arrived only";
    EXPECT_EQ(file->headerBytes(), whole->headerBytes());
    EXPECT_EQ(file->info().frameTimes, whole->info().frameTimes);
    EXPECT_EQ(file->info().bodyCount(), whole->info().bodyCount());

    ASSERT_LT(arrivedUpTo, file->frameOffset(1) + file->frameBytes());
    EXPECT_FALSE(file->frameReady(1));
    requests.clear();
    file->requestFrame(1);
    ASSERT_EQ(requests.size(), 1u);
    EXPECT_EQ(requests[0], std::make_pair(file->frameOffset(1), file->frameBytes()));
    std::vector<StripState> states, want;
    EXPECT_THROW(file->readFrame(1, states), std::logic_error);
    arrivedUpTo = bytes.size();
    ASSERT_TRUE(file->frameReady(1));
    for (size_t field = 0; field < whole->info().fieldCount(); ++field) {
        file->readFrame(1, states, field);
        whole->readFrame(1, want, field);
        ASSERT_EQ(states.size(), want.size());
        EXPECT_EQ(std::memcmp(states.data(), want.data(), states.size() * sizeof states[0]), 0) << field;
    }
    std::vector<BodyPose> poses, wantPoses;
    file->readBodyPoses(1, poses);
    whole->readBodyPoses(1, wantPoses);
    ASSERT_EQ(poses.size(), wantPoses.size());
    EXPECT_EQ(std::memcmp(poses.data(), wantPoses.data(), poses.size() * sizeof poses[0]), 0);
    // A bad file is still refused as bad once its bytes are there, not taken for "not yet".
    std::vector<char> bad = bytes;
    bad[0] = 'X';
    ReadAt badAt = [&](uint64_t offset, void* dst, size_t n) -> size_t {
        std::memcpy(dst, bad.data() + offset, n);
        return n;
    };
    EXPECT_THROW(ResultsFile::open(badAt, arrival, bad.size(), "bad.svr"), FormatError);
}
