// `stripview render` of chains: the demo as the embedded default, results files with a bad
// plate, zoom and range options, and the legend.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <fstream>

#include "viewer/chain_view.hpp"
#include "chain/demo_chain.hpp"
#include "chain/memory_source.hpp"
#include "chain/results_file.hpp"
#include "image/image.hpp"
#include "image/legend.hpp"
#include "support/run_process.hpp"

using namespace stripview;
using stripview::test::runStripview;
using stripview::test::scratch;
using stripview::test::exists;

namespace {

// Pixels that are neither background white nor legend ink: the chain.
int colouredPixels(const Image& img) {
    int n = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        const int r = img.rgba[i], g = img.rgba[i + 1], b = img.rgba[i + 2];
        if (std::max({r, g, b}) - std::min({r, g, b}) > 30) ++n;
    }
    return n;
}

// A small results file whose plate 3 has a NaN twist in every frame.
std::string fileWithABadPlate() {
    DemoParams p;
    p.links = 50;
    p.platesAcross = 2;
    p.frames = 3;
    DemoChain demo(p);
    std::vector<StripState> all, frame;
    for (size_t k = 0; k < demo.info().frameCount(); ++k) {
        demo.readFrame(k, frame);
        frame[3].phi1 = NAN;
        all.insert(all.end(), frame.begin(), frame.end());
    }
    MemorySource source(platesOnly(demo.info()), all);
    const std::string path = scratch("bad-plate.svr");
    writeResults(path, source);
    return path;
}

}  // namespace

TEST(ChainRender, NoInputRendersTheDemoChainWithALegend) {
    const std::string out = scratch("demo.png");
    const auto r = runStripview("render -o " + out + " --width 480 --height 270 --verbose");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("strips drawn: 1000"), std::string::npos) << r.err;
    const Image img = readPng(out);
    EXPECT_EQ(img.width, 480);
    EXPECT_GT(colouredPixels(img), 5000);  // field colours on the plates and the colour bar
}

// scripts/demo.sh's tight-span close-up: the default zoom shows what zoom 1 hides, on at least
// a tenth of the picture (issue 11; measured 13.0 % with the demo's working-chain loads).
// The close-up of scripts/demo.sh: the default zoom (auto) against zoom 1.
TEST(ChainRender, TheDefaultZoomMakesTheDeformationVisible) {
    for (const std::string z : {"1", "default"}) {
        const auto r = runStripview("render -o " + scratch("tight-" + z + ".png") + (z == "1" ? " --zoom 1" : "") +
                                    " --focus 790:829 --width 960 --height 540 --verbose");
        ASSERT_EQ(r.status, 0) << r.err;
        if (z != "1") {
            EXPECT_NE(r.err.find("zoom: 10"), std::string::npos) << r.err;  // 106.9 for the demo
        }
    }
    const ImageDiff d = compareImages(readPng(scratch("tight-1.png")), readPng(scratch("tight-default.png")), 24);
    EXPECT_GE(d.differingPixels, 960 * 540 / 10);
}

// The factor itself is tested in the CPU suite (test_chain_view.cpp).
TEST(ChainRender, AutoZoomIsWrittenInTheLegend) {
    const auto r = runStripview("render -o " + scratch("auto.png") + " --zoom auto --width 320 --height 180 --verbose");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("zoom: 100\n"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("zoom: "), std::string::npos) << r.err;
}

TEST(ChainRender, APlateWithNaNIsSkippedWithAWarning) {
    const std::string file = fileWithABadPlate();
    const auto r = runStripview("render " + file + " -o " + scratch("skipped.png") + " --width 320 --height 180 --frame 1");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("warning: " + file + ": frame 1, plate 3: phi1 is NaN (skipped)"), std::string::npos) << r.err;
    EXPECT_TRUE(exists(scratch("skipped.png")));
}

TEST(ChainRender, BadOptionsAndInputsExitWith2AndWriteNothing) {
    const std::string file = fileWithABadPlate();
    struct Case { std::string args, expect; };
    const Case cases[] = {
        {"--frame 999", "--frame: 999 is past the last frame 119"},
        {"--zoom lots", "--zoom: expected a factor 0..1e6 or 'auto', got 'lots'"},
        {"--zoom -2", "--zoom: expected a factor 0..1e6"},
        {"--time nan", "--time: expected a number, got 'nan'"},
        {"--state zooom=1", "--state: zooom: unknown key"},
        {"--state 'zoom=2&mode=odd'", "--state: mode: expected exact | simplified, got 'odd'"},
        {"--state @no-such-view", "--state: no-such-view: cannot open"},
        {"--range fixed", "--range fixed: needs --range-min < --range-max"},
        {"--range fixed --range-min 2 --range-max 1", "--range fixed"},
        {"--auto-fraction 3 --zoom auto", "--auto-fraction"},
        {"--focus 10:5", "--focus: expected FIRST:LAST"},
        {"--focus 0:100000", "focus: plates"},
        {"--frame 1 --time 0.5", "excludes"},
        {"--view sideways", "--view"},
        {"no-such-file.svr", "no-such-file.svr"},
        {file + " --frame 5", "--frame: 5 is past the last frame 2"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const std::string never = scratch("never.png");
        std::remove(never.c_str());
        const auto r = runStripview("render " + c.args + " -o " + never + " --width 64 --height 64");
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
        EXPECT_FALSE(exists(never));
    }
}

TEST(Legend, DrawsTheColourBarAndText) {
    Image img;
    img.width = 400;
    img.height = 300;
    img.rgba.assign(size_t(img.width) * img.height * 4, 255);
    Legend l;
    l.title = "stress [MPa]";
    l.min = -27;
    l.max = 86;
    l.lines = {"zoom 100x", "t = 0.5000 s"};
    drawLegend(img, l);
    EXPECT_GT(colouredPixels(img), 1000);  // the viridis bar
    int dark = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) dark += img.rgba[i] < 60 && img.rgba[i + 1] < 60;
    EXPECT_GT(dark, 200);  // text
    Legend ticks;
    ticks.min = 1.5e-4, ticks.max = 86.1818;  // the bar's labels: round ticks inside (io/ticks.hpp)
    // By 10: 8 ticks, by 20: 4; neither 5..7, the coarser step of the two (io/ticks.hpp).
    EXPECT_EQ(legendTicks(ticks).labels, (std::vector<std::string>{"20", "40", "60", "80"}));
    EXPECT_NEAR(textWidth("zoom", 40), 2 * textWidth("zoom", 20), 1);  // sizes in pixels (image/font.hpp)
}

namespace chain_render_font {

// Two plates, one frame, one field `temperatur` in `unit`.
std::string temperatureRun(const std::string& unit) {
    return "# field,temperatur," + unit + "\n"
           "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
           "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,temperatur.f0,temperatur.g0,temperatur.f1,temperatur.g1\n"
           "0,0,0,-0.00435,0,0,0.00435,0,0,0,0,0,0,20,1,22,2\n"
           "0,1,0,0.00435,0,0,0.01305,0,0,0,0,0,0,30,1,32,2\n";
}

}  // namespace chain_render_font

// A user's unit in °C, from a file whose name has a ü: the legend's title has the degree
// sign's own glyph (not U+FFFD's box, not a missing character), and is the same text as
// image/font.hpp draws it.
TEST(ChainRender, AUnitInDegreesCelsiusIsDrawnWithItsOwnGlyph) {
    const auto render = [](const std::string& unit, const std::string& name) {
        const std::string csv = scratch(name), out = scratch(name + ".png");
        std::ofstream(csv) << chain_render_font::temperatureRun(unit);
        // One camera for both (the fit leaves the legend room, and the titles differ in width):
        // the plates small in the middle, clear of the legend.
        const auto r = runStripview("render " + stripview::test::shellQuote(csv) +
                                    " --state 'cam=0.0043,-0.06,0.03,0.0043,0,0,0,0,1,30' --width 640 --height 360 -o " +
                                    stripview::test::shellQuote(out));
        EXPECT_EQ(r.status, 0) << r.err;
        return readPng(out);
    };
    const Image degrees = render("\xC2\xB0" "C", "Pr\xC3\xBC" "fstand.csv");
    const Image replaced = render("\xEF\xBF\xBD" "C", "replaced.csv");
    ASSERT_EQ(degrees.width, 640);
    // The legend's colour bar piece (top right) is where they differ, and only there.
    int differ = 0, left = 0;
    for (int y = 0; y < 360; ++y)
        for (int x = 0; x < 640; ++x) {
            const bool d = std::abs(pixelAt(degrees, x, y)[0] - pixelAt(replaced, x, y)[0]) > 60;
            differ += d;
            left += d && x < 320;
        }
    EXPECT_GT(differ, 20) << "the degree sign is not U+FFFD's glyph";
    EXPECT_EQ(left, 0) << "only the colour bar's title differs";
    // The title in the picture is the font's own text: the legend drawn on the CPU for the
    // same title at the same size has the same pieces.
    Legend l;
    l.title = "temperatur [\xC2\xB0" "C]";
    const LegendPiece bar = legendPieces(l, 640, 360).back();
    int ink = 0;
    for (int y = 0; y < bar.image.height; ++y)
        for (int x = 0; x < bar.image.width; ++x) ink += pixelAt(degrees, bar.x + x, bar.y + y)[0] < 100;
    EXPECT_GT(ink, 50) << "the title and tick labels lie where the legend's layout puts them";
}

// --font-scale 2: the top-left text lines reach twice as far down (and the picture's own size
// sets the rest: tests/cpu/test_font.cpp).
TEST(ChainRender, FontScaleSizesTheLegendText) {
    const auto lowestInk = [](const std::string& extra) {
        const std::string out = scratch("font-scale" + extra.substr(extra.size() - 1) + ".png");
        // From the front: the chain a band below the text, which the fit then need not shrink
        // (viewer/picture_layout.hpp); no pins or pulleys, whose dark pixels are not text.
        const auto r = runStripview("render --width 640 --height 360 --view front --no-field --no-pins --pulleys off" +
                                    extra + " -o " + out);
        EXPECT_EQ(r.status, 0) << r.err;
        const Image img = readPng(out);
        int lowest = 0;
        for (int y = 0; y < 180; ++y)
            for (int x = 0; x < 100; ++x) {
                const uint8_t* p = pixelAt(img, x, y);
                if (p[0] < 60 && p[1] < 60 && p[2] < 60) lowest = y;
            }
        return lowest;
    };
    const int one = lowestInk(" --font-scale 1"), two = lowestInk(" --font-scale 2");
    EXPECT_GT(one, 20);
    EXPECT_NEAR(double(two) / one, 2.0, 0.25) << one << " " << two;
}
