// `stripview view --follow`: a headless viewer follows a run that a solver (a child process
// appending with ResultsAppender) is still writing, and ends on its last frame.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "chain/demo_chain.hpp"
#include "chain/results_appender.hpp"
#include "image/image.hpp"
#include "support/run_process.hpp"
#include "support/temp_dir.hpp"

using namespace stripview;

namespace follow_test {

constexpr int kFrames = 40;

// The solver: the small demo's frames appended one by one, 50 ms apart, then finished.
[[noreturn]] void appendSlowly(const std::string& path) {
    try {
        DemoParams p;
        p.links = 50;
        p.platesAcross = 2;
        p.frames = kFrames;
        p.duration = 0.4;
        p.pins = p.pulleys = false;
        DemoChain demo(p);
        ResultsAppender out(path, demo.info(), kFrames);
        for (size_t k = 0; k < size_t(kFrames); ++k) {
            out.append(demo, k);
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        out.finish();
    } catch (...) {
        ::_exit(3);
    }
    ::_exit(0);
}

}  // namespace follow_test

TEST(Follow, TheHeadlessViewerTakesFramesAsTheyArriveAndEndsOnTheLast) {
    const test::TempDir d;
    const std::string path = d / "growing.svr", shot = d / "last.png";
    const pid_t writer = ::fork();
    ASSERT_GE(writer, 0);
    if (writer == 0) follow_test::appendSlowly(path);
    while (!test::exists(path)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    // 300 loop steps of at least 15 ms: longer than the 2 s the writer takes.
    const auto r = test::runStripview("view " + test::shellQuote(path) +
                                      " --follow --backend headless --frames 300 -v --width 320 --height 180"
                                      " --screenshot " + test::shellQuote(shot));
    int status = 0;
    ASSERT_EQ(::waitpid(writer, &status, 0), writer);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    ASSERT_EQ(r.status, 0) << r.err;
    // One line per arrival: growing counts while being written, then the whole run, complete.
    std::istringstream lines(r.err);
    std::vector<int> counts;  // of the "(being written)" lines
    std::string line, last;
    for (; std::getline(lines, line);) {
        const size_t at = line.find("growing.svr: ");
        if (at == std::string::npos || line.find(" frames (") == std::string::npos) continue;
        if (line.find("(being written)") != std::string::npos) counts.push_back(std::stoi(line.substr(at + 13)));
        last = line;
    }
    ASSERT_GE(counts.size(), 3u) << r.err;
    for (size_t i = 1; i < counts.size(); ++i) EXPECT_GT(counts[i], counts[i - 1]) << r.err;
    EXPECT_NE(last.find("40 frames (complete)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(being written)"), std::string::npos) << r.err;
    const Image img = readPng(shot);
    EXPECT_EQ(img.width, 320);
}
