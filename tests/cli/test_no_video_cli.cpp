// A build without the video layer (cmake -DSTRIPVIEW_WITH_VIDEO=OFF, the board builds of
// scripts/test-cross.sh): `stripview video` says so in one line, exits 2 and writes nothing,
// whatever its other options. A build with video runs tests/gl/test_video.cpp instead.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/run_process.hpp"

using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;

TEST(NoVideoCli, VideoSaysThisBuildHasNoneAndWritesNothing) {
    if (STRIPVIEW_WITH_VIDEO) GTEST_SKIP() << "this build has the video layer (tests/gl/test_video.cpp)";
    TempDir d;
    const std::string line =
        "stripview video: this stripview was built without video (cmake -DSTRIPVIEW_WITH_VIDEO=OFF: no FFmpeg)\n";
    for (const std::string& args : {"-o " + shellQuote(d.path + "/run.mp4"),
                                   "--width 64 --height 48 --fps 5 -o " + shellQuote(d.path + "/run.gif"),
                                   "--frame 3 -o " + shellQuote(d.path + "/run.webm")}) {
        const auto r = runStripview("video " + args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(r.out, "") << args;
        EXPECT_EQ(r.err, line) << args;
    }
    EXPECT_TRUE(std::filesystem::is_empty(d.path));
}
