// `stripview render A --compare B`: two runs of one chain at one simulation time, side by side
// or coloured by A - B (viewer/compare.hpp), and the demo's parameters that make two runs.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <string>

#include "image/image.hpp"
#include "support/run_process.hpp"
#include "support/pixel_counts.hpp"

using namespace stripview;
using stripview::test::runStripview;
using stripview::test::scratch;
using stripview::test::exists;
using stripview::test::huedPixels;

namespace {

// A small demo run written once per name: 50 links of `across` plates.
std::string demoRun(const std::string& name, const std::string& options, int across = 4) {
    const std::string file = scratch("compare-" + name + ".svr");
    if (!exists(file)) {
        const auto r = runStripview("demo -o " + file + " --links 50 --across " + std::to_string(across) + " " + options);
        EXPECT_EQ(r.status, 0) << r.err;
    }
    return file;
}

// The number after "largest |A - B|: " in a verbose render's report.
double largestDifference(const std::string& err) {
    const std::string key = "largest |A - B|: ";
    const size_t at = err.find(key);
    EXPECT_NE(at, std::string::npos) << err;
    return at == std::string::npos ? -1 : std::strtod(err.c_str() + at + key.size(), nullptr);
}

const std::string kPlatesOnly = " --no-pins --pulleys off --no-legend --width 320 --height 180";

}  // namespace

TEST(Compare, ARunAgainstItselfDiffersNowhere) {
    const std::string a = demoRun("a", "--frames 20");
    const auto r = runStripview("render " + a + " --compare " + a + " --color-by diff:stress --time 0.05 --verbose -o " +
                                scratch("self.png") + kPlatesOnly);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(largestDifference(r.err), 0.0);
    // Every plate in the map's middle (neutral grey under the light): no red, no blue.
    EXPECT_EQ(huedPixels(readPng(scratch("self.png"))), 0);
}

TEST(Compare, OtherFrameTimesGiveTheSameUpToInterpolation) {
    // The same motion, recorded at 60 and at 120 frames per second.
    const std::string a = demoRun("a60", "--frames 60 --duration 1"), b = demoRun("a120", "--frames 120 --duration 1");
    for (const char* t : {"0.25", "0.2542"}) {  // on a frame of both; between frames of both
        const auto r = runStripview("render " + a + " --compare " + b + " --color-by diff:stress --verbose --time " + t +
                                    " -o " + scratch("times.png") + kPlatesOnly);
        ASSERT_EQ(r.status, 0) << r.err;
        const double d = largestDifference(r.err);
        if (std::string(t) == "0.25") {
            EXPECT_LT(d, 1e-3) << r.err;  // MPa: float rounding only
        }
        // Between frames each run is interpolated linearly over its own frames (3.3 mm of chain
        // travel a frame at 60 fps): measured 7.1 MPa of the demo's ~430 MPa peak.
        EXPECT_LT(d, 10.0) << r.err;
    }
}

TEST(Compare, MoreMisalignmentShowsInTheDifference) {
    const std::string a = demoRun("a", "--frames 20"), b = demoRun("mis3", "--frames 20 --misalignment 0.003");
    const auto r = runStripview("render " + a + " --compare " + b + " --color-by diff:stress --time 0.05 --verbose -o " +
                                scratch("mis.png") + kPlatesOnly);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GT(largestDifference(r.err), 5.0) << r.err;
    EXPECT_GT(huedPixels(readPng(scratch("mis.png"))), 200);
}

TEST(Compare, SideBySideDrawsBothRunsWithOneCamera) {
    const std::string a = demoRun("a", "--frames 20");
    const auto r = runStripview("render " + a + " --compare " + a + " -o " + scratch("side.png") + kPlatesOnly);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image img = readPng(scratch("side.png"));
    ASSERT_EQ(img.width, 320);
    ASSERT_EQ(img.height, 180);
    // The same run twice with one camera: the right half is the left half (up to the
    // antialiasing at the split of one multisampled picture: measured 2 pixels, off by 1).
    Image left = makeImage(160, 180), right = makeImage(160, 180);
    for (int y = 0; y < 180; ++y)
        for (int x = 0; x < 160; ++x)
            for (int c = 0; c < 4; ++c) {
                pixelAt(left, x, y)[c] = pixelAt(const_cast<Image&>(img), x, y)[c];
                pixelAt(right, x, y)[c] = pixelAt(const_cast<Image&>(img), x + 160, y)[c];
            }
    EXPECT_LE(compareImages(left, right, 2).differingPixels, 4);
    const Image blank = makeImage(160, 180, 255, 255, 255);
    EXPECT_GT(compareImages(left, blank, 24).differingPixels, 500);
}

TEST(Compare, OverlayDrawsBOverAWithOneCamera) {
    // The blending itself is tested pixel by pixel in test_renderer_guest (Guest.AnOverlay...).
    const std::string a = demoRun("a", "--frames 20"), b = demoRun("mis3", "--frames 20 --misalignment 0.003");
    const std::string alone = scratch("alone.png"), over = scratch("over.png");
    ASSERT_EQ(runStripview("render " + a + " --time 0.05 -o " + alone + kPlatesOnly).status, 0);
    const auto r = runStripview("render " + a + " --compare " + b + " --compare-layout overlay --time 0.05 -o " + over +
                                kPlatesOnly);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image imgA = readPng(alone), imgOver = readPng(over);
    ASSERT_EQ(imgOver.width, 320);  // one view, not two
    EXPECT_GT(compareImages(imgA, imgOver, 24).differingPixels, 500);  // the ghost over A
}

TEST(Compare, ViewTakesASecondRun) {
    // The viewer's side of it is test_viewer_compare.cpp; here the command line that opens it.
    const std::string a = demoRun("a", "--frames 20"), b = demoRun("mis3", "--frames 20 --misalignment 0.003");
    const std::string out = scratch("view-side.png");
    const auto r = runStripview("view " + a + " --compare " + b + " --backend headless --frames 2 --paused --time 0.05"
                                " --no-pins --pulleys off --width 320 --height 180 --screenshot " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image img = readPng(out);
    ASSERT_EQ(img.width, 320);
    Image left = makeImage(160, 180), right = makeImage(160, 180);
    for (int y = 0; y < 180; ++y)
        for (int x = 0; x < 160; ++x)
            for (int c = 0; c < 4; ++c) {
                pixelAt(left, x, y)[c] = pixelAt(const_cast<Image&>(img), x, y)[c];
                pixelAt(right, x, y)[c] = pixelAt(const_cast<Image&>(img), x + 160, y)[c];
            }
    const Image blank = makeImage(160, 180, 255, 255, 255);
    EXPECT_GT(compareImages(right, blank, 24).differingPixels, 500);  // B drawn on the right
    EXPECT_GT(compareImages(left, right, 24).differingPixels, 20);    // and it is B, not A
    const auto bad = runStripview("view " + a + " --color-by diff:stress --backend headless --frames 1");
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_NE(bad.err.find("a difference needs a second run (--compare B)"), std::string::npos) << bad.err;
}

TEST(Compare, RunsThatCannotBeComparedExitWith2AndWriteNothing) {
    const std::string a = demoRun("a", "--frames 20"), narrow = demoRun("narrow", "--frames 20", 2),
                      shortRun = demoRun("short", "--frames 5 --duration 0.05");
    struct Case { std::string args, expect; };
    const Case cases[] = {
        {a + " --compare " + narrow, "are not the same chain: plates: 200 in " + a + ", 100 in " + narrow},
        {a + " --compare " + shortRun + " --time 0.5", "outside " + shortRun + "'s run"},
        {a + " --compare " + a + " --color-by diff:stres", "no field or quantity 'diff:stres'"},
        {a + " --color-by diff:stress", "a difference needs a second run (--compare B)"},
        {a + " --compare " + a + " --color-by diff:stress --compare-layout side", "--compare-layout side"},
        {a + " --compare " + a + " --color-by diff:stress --compare-layout overlay", "--compare-layout overlay"},
        {a + " --compare no-such.svr", "no-such.svr"},
    };
    for (const Case& c : cases) {
        const std::string out = scratch("never.png");
        const auto r = runStripview("render " + c.args + " -o " + out);
        EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(exists(out)) << c.args;
    }
}
