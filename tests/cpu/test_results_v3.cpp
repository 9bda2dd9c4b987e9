// Results format version 3: run parameters (in the .svr and the CSV), and a file appended
// frame by frame that readers follow while it grows (docs/results-format.md, "Appending"):
// the published count, a reader in another process that never sees half a frame, a writer
// that stops, a second writer, a full time table.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "chain/csv_results.hpp"
#include "chain/memory_source.hpp"
#include "chain/results_appender.hpp"
#include "chain/results_file.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"
#include "support/v2_chain.hpp"

using namespace stripview;
using stripview::test::readFile;

namespace results_v3_test {

ChainInfo withFrames(size_t frames, std::vector<RunParameter> parameters = {}) {
    ChainInfo info = test::v2ChainInfo();
    info.frameTimes.clear();
    for (size_t k = 0; k < frames; ++k) info.frameTimes.push_back(0.25 + 1e-3 * double(k));
    info.parameters = std::move(parameters);
    return info;
}

const std::vector<RunParameter> kParameters = {
    {"tension", 1500, "N"}, {"misalignment", 1.5e-3, "m"}, {"ratio", 1.6, ""}, {"Prüfstand", -2.5, "°C"}};

// Frame k of test::v2Chain (any k) as a source of one frame at its time.
MemorySource oneFrame(size_t k) {
    ChainInfo info = withFrames(k + 1);
    info.frameTimes = {info.frameTimes[k]};
    std::vector<StripState> states;
    std::vector<glm::dvec4> fields;
    std::vector<BodyPose> poses;
    for (size_t i = 0; i < info.plateCount(); ++i) {
        states.push_back(test::v2State(k, i, info.types[info.plateType[i]].pitch));
        for (size_t c = 1; c < info.fieldCount(); ++c) fields.push_back(test::v2Field(c, k, i));
    }
    for (size_t j = 0; j < info.bodyCount(); ++j) poses.push_back(test::v2Pose(k, j));
    return MemorySource(std::move(info), std::move(states), std::move(fields), std::move(poses));
}

void appendFrames(ResultsAppender& out, size_t from, size_t to) {
    for (size_t k = from; k < to; ++k) {
        MemorySource f = oneFrame(k);
        out.append(f, 0);
    }
}

// Frame k as read holds what frame k was written with: every plate's field 0 and 2 and every
// body's field name k (test::v2State, v2Field, v2Pose), so a frame of mixed bytes fails.
::testing::AssertionResult frameIsWhole(ResultsFile& f, size_t k) {
    std::vector<StripState> states;
    std::vector<BodyPose> poses;
    f.readFrame(k, states, 0);
    for (size_t i = 0; i < states.size(); ++i)
        if (states[i].f0 != 100 + 10 * double(k) + double(i) || states[i].f1 != 200 + 10 * double(k) + double(i))
            return ::testing::AssertionFailure() << "frame " << k << ", plate " << i << ": f0 " << states[i].f0;
    f.readFrame(k, states, 2);
    for (size_t i = 0; i < states.size(); ++i)
        if (states[i].f0 != test::v2Field(2, k, i)[0])
            return ::testing::AssertionFailure() << "frame " << k << ", plate " << i << ": field 2 " << states[i].f0;
    f.readBodyPoses(k, poses);
    for (size_t j = 0; j < poses.size(); ++j)
        if (poses[j].field != test::v2Pose(k, j).field)
            return ::testing::AssertionFailure() << "frame " << k << ", body " << j << ": " << poses[j].field;
    if (f.info().frameTimes[k] != 0.25 + 1e-3 * double(k))
        return ::testing::AssertionFailure() << "frame " << k << ": time " << f.info().frameTimes[k];
    return ::testing::AssertionSuccess();
}

template <class F>
std::string formatErrorOf(F&& what) {
    try {
        what();
    } catch (const FormatError& e) {
        return e.what();
    }
    return "(no FormatError)";
}

}  // namespace results_v3_test

using namespace results_v3_test;

TEST(ResultsV3, ParametersRoundTripThroughSvrAndCsv) {
    const test::TempDir d;
    MemorySource src = test::v2Chain(withFrames(3, kParameters));
    writeResults(d / "a.svr", src);
    const auto a = ResultsFile::open(d / "a.svr");
    ASSERT_EQ(a->info().parameters.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(a->info().parameters[i].name, kParameters[i].name);
        EXPECT_EQ(a->info().parameters[i].value, kParameters[i].value);  // f64: exact
        EXPECT_EQ(a->info().parameters[i].unit, kParameters[i].unit);
    }
    ASSERT_NE(a->info().parameter("ratio"), nullptr);
    EXPECT_EQ(a->info().parameter("ratio")->value, 1.6);
    EXPECT_EQ(a->info().parameter("stiffness"), nullptr);
    // CSV: one "# param" line each, in the order given; and back to the same bytes.
    writeCsvResults(d / "a.csv", *a);
    const std::string csv = readFile(d / "a.csv");
    EXPECT_NE(csv.find("# param,tension,1500,N\n# param,misalignment,0.0015,m\n# param,ratio,1.6,\n"
                       "# param,Prüfstand,-2.5,°C\n"),
              std::string::npos)
        << csv.substr(0, 600);
    writeResults(d / "b.svr", *readCsvResults(d / "a.csv"));
    EXPECT_TRUE(readFile(d / "a.svr") == readFile(d / "b.svr"));
}

TEST(ResultsV3, BadParametersAreOneLineNamingTheParameter) {
    const test::TempDir d;
    auto refused = [&](std::vector<RunParameter> p) {
        MemorySource src = test::v2Chain(withFrames(2, std::move(p)));
        return formatErrorOf([&] { writeResults(d / "bad.svr", src); });
    };
    EXPECT_NE(refused({{"", 1, ""}}).find("parameter 0: the name is empty"), std::string::npos);
    EXPECT_NE(refused({{"a", 1, ""}, {"a", 2, ""}}).find("parameter 1: name 'a' is parameter 0's too"),
              std::string::npos);
    EXPECT_NE(refused({{"t", NAN, "N"}}).find("parameter 0 (t): value is nan"), std::string::npos);
    EXPECT_NE(refused({{"a,b", 1, ""}}).find("may not contain ','"), std::string::npos);
    EXPECT_NE(refused({{"u", 1, "\x01"}}).find("unit contains a control character"), std::string::npos);
    EXPECT_FALSE(test::exists(d / "bad.svr"));
    // The CSV reader names the line.
    const std::string head = "# plate_type,p,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n";
    const std::string rows = "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1\n0,0,0,0,0,0,0.0087,0,0,0,0,0,0\n";
    const std::string twice = d.file("twice.csv", head + "# param,t,1,N\n# param,t,2,N\n" + rows);
    const std::string m = formatErrorOf([&] { readCsvResults(twice); });
    EXPECT_NE(m.find("line 3"), std::string::npos) << m;
    EXPECT_NE(m.find("name 't' is parameter 0's too"), std::string::npos) << m;
    const std::string three = d.file("three.csv", head + "# param,t,1\n" + rows);
    EXPECT_NE(formatErrorOf([&] { readCsvResults(three); }).find("param: expected 4 fields"), std::string::npos);
    const std::string word = d.file("word.csv", head + "# param,t,high,N\n" + rows);
    EXPECT_NE(formatErrorOf([&] { readCsvResults(word); }).find("'high'"), std::string::npos);
}

TEST(ResultsV3, AnAppendedFileFinishedFullIsTheWrittenFileByteForByte) {
    const test::TempDir d;
    {
        ResultsAppender out(d / "appended.svr", withFrames(1, kParameters), 5);
        EXPECT_FALSE(test::exists(d / "appended.svr")) << "nothing at the name before a frame";
        appendFrames(out, 0, 5);
        out.finish();
    }
    MemorySource whole = test::v2Chain(withFrames(5, kParameters));
    writeResults(d / "written.svr", whole);
    EXPECT_TRUE(readFile(d / "appended.svr") == readFile(d / "written.svr"));
}

TEST(ResultsV3, AGrowingFileOpensWithWhatIsPublishedAndRefreshFindsTheRest) {
    const test::TempDir d;
    const std::string path = d / "run.svr";
    ResultsAppender out(path, withFrames(1), 100);
    appendFrames(out, 0, 3);
    const auto f = ResultsFile::open(path);
    EXPECT_TRUE(f->growing());
    EXPECT_EQ(f->frameCapacity(), 100u);
    ASSERT_EQ(f->info().frameCount(), 3u);
    for (size_t k = 0; k < 3; ++k) EXPECT_TRUE(frameIsWhole(*f, k));
    EXPECT_EQ(f->refresh(), 0u);
    appendFrames(out, 3, 7);
    EXPECT_EQ(f->refresh(), 4u);
    ASSERT_EQ(f->info().frameCount(), 7u);
    for (size_t k = 0; k < 7; ++k) EXPECT_TRUE(frameIsWhole(*f, k));
    EXPECT_TRUE(f->growing());
    out.finish();
    EXPECT_EQ(f->refresh(), 0u);
    EXPECT_FALSE(f->growing()) << "refresh notices the writer finishing";
    const auto again = ResultsFile::open(path);
    EXPECT_FALSE(again->growing());
    EXPECT_EQ(again->info().frameCount(), 7u);
    // A file with room for 100 frames and 7 written: the rest of the time table is not read.
    EXPECT_EQ(again->fileBytes(), again->headerBytes() + 7 * again->frameBytes());
}

// The page's follower (web/files.js): a streamed file whose bytes are what was fetched last and
// whose size is what the last response told (ByteArrival::size). refresh() takes new frames
// only once fetched bytes say so, and waits while the size told trails the count.
TEST(ResultsV3, AStreamedFileRefreshesFromTheBytesAndSizeItIsTold) {
    const test::TempDir d;
    const std::string path = d / "run.svr";
    ResultsAppender out(path, withFrames(1), 100);
    appendFrames(out, 0, 3);
    std::string fetched = readFile(path);
    uint64_t told = fetched.size();
    const ReadAt readAt = [&fetched](uint64_t offset, void* dst, size_t n) -> size_t {
        if (offset >= fetched.size()) return 0;
        const size_t got = std::min<size_t>(n, size_t(fetched.size() - offset));
        std::memcpy(dst, fetched.data() + offset, got);
        return got;
    };
    const ByteArrival arrival{[&fetched](uint64_t offset, uint64_t n) { return offset + n <= fetched.size(); },
                              [](uint64_t, uint64_t) {}, [&told] { return told; }};
    const auto f = ResultsFile::open(readAt, arrival, told, "run.svr");
    ASSERT_TRUE(f);
    ASSERT_EQ(f->info().frameCount(), 3u);
    appendFrames(out, 3, 7);
    EXPECT_EQ(f->refresh(), 0u) << "nothing new fetched";
    fetched = readFile(path);
    told = fetched.size();
    EXPECT_EQ(f->refresh(), 4u);
    EXPECT_EQ(f->info().frameCount(), 7u);
    for (size_t k = 0; k < 7; ++k) EXPECT_TRUE(frameIsWhole(*f, k));
    appendFrames(out, 7, 9);
    fetched = readFile(path);  // the new count, but a size told before the frames
    EXPECT_EQ(f->refresh(), 0u) << "waits while the size told trails the count";
    told = fetched.size();
    EXPECT_EQ(f->refresh(), 2u);
    // Without a size to be told, a streamed file being written cannot refresh.
    const auto blind = ResultsFile::open(readAt, ByteArrival{arrival.arrived, arrival.request, {}}, told, "run.svr");
    ASSERT_TRUE(blind && blind->growing());
    EXPECT_THROW(blind->refresh(), std::logic_error);
    out.finish();
    fetched = readFile(path);
    EXPECT_EQ(f->refresh(), 0u);
    EXPECT_FALSE(f->growing()) << "the writer's finish is seen";
}

// A writer and a reader in two processes (fork): not in the WebAssembly build, which has none.
#ifndef __EMSCRIPTEN__
TEST(ResultsV3, AFollowerInAnotherProcessNeverReadsHalfAFrameOver1000Appends) {
    const test::TempDir d;
    const std::string path = d / "run.svr";
    constexpr size_t kFrames = 1000;
    const pid_t writer = ::fork();
    ASSERT_GE(writer, 0);
    if (writer == 0) {  // the solver: appends as fast as it can
        try {
            ResultsAppender out(path, withFrames(1), kFrames);
            appendFrames(out, 0, kFrames);
            out.finish();
        } catch (...) {
            ::_exit(3);
        }
        ::_exit(0);
    }
    // The follower polls as fast as it can and reads, each time, the newest frame whole.
    std::unique_ptr<ResultsFile> f;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!f && std::chrono::steady_clock::now() < deadline)
        if (test::exists(path)) f = ResultsFile::open(path);
    ASSERT_TRUE(f) << "the file never appeared";
    size_t polls = 0, seen = 0, checked = 0;
    while (std::chrono::steady_clock::now() < deadline) {
        ++polls;
        const bool wasGrowing = f->growing();
        if (f->refresh() || seen == 0) {
            const size_t newest = f->info().frameCount() - 1;
            ASSERT_TRUE(frameIsWhole(*f, newest));
            ++checked;
            seen = newest + 1;
        }
        if (!wasGrowing) break;
    }
    int status = 0;
    ASSERT_EQ(::waitpid(writer, &status, 0), writer);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    EXPECT_EQ(f->info().frameCount(), kFrames);
    EXPECT_FALSE(f->growing());
    for (size_t k = 0; k < kFrames; ++k) ASSERT_TRUE(frameIsWhole(*f, k));
    EXPECT_GT(checked, 1u) << "the follower saw the file grow (" << polls << " polls)";
    std::printf("follower: %zu polls, %zu frames checked as they arrived\n", polls, checked);
}

TEST(ResultsV3, AWriterKilledMidRunLeavesTheFramesItPublished) {
    const test::TempDir d;
    const std::string path = d / "run.svr";
    const pid_t writer = ::fork();
    ASSERT_GE(writer, 0);
    if (writer == 0) {
        try {
            ResultsAppender out(path, withFrames(1), 1u << 20);
            for (size_t k = 0;; ++k) appendFrames(out, k, k + 1);  // until it is killed
        } catch (...) {
            ::_exit(3);
        }
    }
    std::unique_ptr<ResultsFile> f;
    while (!f || f->info().frameCount() < 50) {
        if (!f && test::exists(path)) f = ResultsFile::open(path);
        if (f) f->refresh();
    }
    ::kill(writer, SIGKILL);
    int status = 0;
    ::waitpid(writer, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    const auto after = ResultsFile::open(path);
    EXPECT_TRUE(after->growing()) << "its writer never finished";
    ASSERT_GE(after->info().frameCount(), 50u);
    for (size_t k = 0; k < after->info().frameCount(); ++k) ASSERT_TRUE(frameIsWhole(*after, k));
}

#endif  // __EMSCRIPTEN__

TEST(ResultsV3, RefusalsLeaveTheFramesBefore) {
    const test::TempDir d;
    const std::string path = d / "run.svr";
    ResultsAppender out(path, withFrames(1), 3);
    appendFrames(out, 0, 2);
#ifndef __EMSCRIPTEN__  // flock: a second writer on the same name, while the first holds it
    ResultsAppender second(path, withFrames(1), 3);
    try {
        appendFrames(second, 0, 1);
        ADD_FAILURE() << "a second writer appended";
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find("another writer is appending to it"), std::string::npos) << e.what();
    }
#endif
    // Time not after the last frame's; the wrong chain; the time table full.
    MemorySource early = oneFrame(1);
    EXPECT_NE(formatErrorOf([&] { out.append(early, 0); }).find("frame 2: time 0.251 is not after frame 1's 0.251"),
              std::string::npos);
    ChainInfo other = withFrames(1);
    other.plateType.push_back(0);
    MemorySource morePlates(other, std::vector<StripState>(4, test::v2State(0, 0, 0.0087)),
                            std::vector<glm::dvec4>(8), std::vector<BodyPose>(4, test::v2Pose(0, 0)));
    EXPECT_NE(formatErrorOf([&] { out.append(morePlates, 0); }).find("the source has 4 plates"), std::string::npos);
    appendFrames(out, 2, 3);
    EXPECT_NE(formatErrorOf([&] { appendFrames(out, 3, 4); }).find("the file has room for 3 frames"),
              std::string::npos);
    const auto f = ResultsFile::open(path);
    ASSERT_EQ(f->info().frameCount(), 3u);
    for (size_t k = 0; k < 3; ++k) EXPECT_TRUE(frameIsWhole(*f, k));
    out.finish();
    EXPECT_NE(formatErrorOf([&] { appendFrames(out, 3, 4); }).find("finished"), std::string::npos);
    EXPECT_THROW(ResultsAppender(d / "none.svr", withFrames(1), 0), FormatError);
    ResultsAppender empty(d / "empty.svr", withFrames(1), 3);
    EXPECT_THROW(empty.finish(), FormatError);
    EXPECT_FALSE(test::exists(d / "empty.svr"));
}

TEST(ResultsV3, ACountReadDuringItsStoreIsReadAgain) {
    const test::TempDir d;
    const std::string path = d / "run.svr";
    ResultsAppender out(path, withFrames(1), 10);
    appendFrames(out, 0, 2);
    const auto f = ResultsFile::open(path);
    appendFrames(out, 2, 3);
    // The count stored, its complement not yet: what a read in the middle of the store sees.
    std::string bytes = readFile(path);
    const uint64_t stale = ~uint64_t(2);
    std::memcpy(&bytes[24], &stale, 8);
    const std::string torn = d.file("torn.svr", bytes);
    EXPECT_NE(formatErrorOf([&] { ResultsFile::open(torn); }).find("the frame count and its check disagree"),
              std::string::npos);
    // A follower that reads such a pair keeps what it has and finds the frame next time.
    const std::string right = readFile(path);
    {
        std::FILE* w = std::fopen(path.c_str(), "r+b");
        ASSERT_TRUE(w);
        std::fseek(w, 24, SEEK_SET);
        std::fwrite(&stale, 8, 1, w);
        std::fclose(w);
    }
    EXPECT_EQ(f->refresh(), 0u);
    EXPECT_EQ(f->info().frameCount(), 2u);
    {
        std::FILE* w = std::fopen(path.c_str(), "r+b");
        ASSERT_TRUE(w);
        std::fseek(w, 24, SEEK_SET);
        std::fwrite(&right[24], 8, 1, w);
        std::fclose(w);
    }
    EXPECT_EQ(f->refresh(), 1u);
    EXPECT_TRUE(frameIsWhole(*f, 2));
}

TEST(ResultsV3, InfoSaysAFileIsBeingWrittenAndListsItsParameters) {
    // (the CLI test of this is in tests/cli/test_info_v3_cli.cpp)
    const test::TempDir d;
    ResultsAppender out(d / "run.svr", withFrames(1, kParameters), 10);
    appendFrames(out, 0, 1);
    const auto f = ResultsFile::open(d / "run.svr");
    EXPECT_TRUE(f->growing());
    EXPECT_EQ(f->info().parameters.size(), 4u);
    EXPECT_EQ(f->info().version, 3u);
}
