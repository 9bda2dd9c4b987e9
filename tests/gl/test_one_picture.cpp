// One picture per state (issue 30): `render --state S` and `view --backend headless --state S
// --screenshot` are the same headless viewer drawn at rest (Viewer::screenshot), so they must
// give identical pixels for every settings key and for random valid states, legend, text,
// chain map corner and compare layouts included; and the window's frame at rest holds what
// the screenshot holds (the legend is the drawer's, not burnt in by a front end).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "chain/demo_chain.hpp"
#include "io/number_format.hpp"
#include "platform/surface.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"
#include "support/gl_context.hpp"
#include "support/run_process.hpp"
#include "support/small_demo.hpp"
#include "viewer/recording.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer.hpp"

using namespace stripview;

namespace one_picture {

using stripview::test::exists;
using stripview::test::runStripview;
using stripview::test::scratch;
using stripview::test::shellQuote;

constexpr int kW = 240, kH = 160;

// A small demo run with its pins and pulleys, written once per name.
std::string demoRun(const std::string& name, const std::string& options) {
    const std::string file = scratch("one-picture-" + name + ".svr");
    if (!exists(file)) {
        const auto r = runStripview("demo -o " + file + " --links 50 --across 2 --frames 12 " + options);
        EXPECT_EQ(r.status, 0) << r.err;
    }
    return file;
}

// The picture `render` makes of a state, and the one the viewer's headless front end writes.
Image rendered(const std::string& run, const std::string& state, const std::string& extra) {
    const std::string out = scratch("one-picture-render.png");
    const auto r = runStripview("render " + run + " --state " + shellQuote(state) + extra + " --width " +
                                std::to_string(kW) + " --height " + std::to_string(kH) + " -o " + out);
    EXPECT_EQ(r.status, 0) << state << "\n" << r.err;
    return r.status == 0 ? readPng(out) : Image{};
}
Image viewed(const std::string& run, const std::string& state, const std::string& extra) {
    const std::string out = scratch("one-picture-view.png");
    const auto r = runStripview("view " + run + " --backend headless --frames 1 --paused --state " + shellQuote(state) +
                                extra + " --width " + std::to_string(kW) + " --height " + std::to_string(kH) +
                                " --screenshot " + out);
    EXPECT_EQ(r.status, 0) << state << "\n" << r.err;
    return r.status == 0 ? readPng(out) : Image{};
}

void expectOnePicture(const std::string& run, const std::string& state, const std::string& extra = "") {
    const Image a = rendered(run, state, extra), b = viewed(run, state, extra);
    if (a.width == 0 || b.width == 0) return;
    const ImageDiff d = compareImages(a, b, 0);
    EXPECT_EQ(d.differingPixels, 0) << state << extra << ": render and view --screenshot differ (max "
                                    << d.maxChannelDiff << ")";
}

// Every key at a value other than its default, a few keys per state (each run of the two
// commands costs about a second): speed and loop only play, aa is the window's.
const std::vector<std::string> kEveryKeyStates = {
    "zoom=40&mode=simplified&rigid=0&overlay=1&normal=rotated&pick=12",
    "time=0.05&fraction=0.5&map=coolwarm&range=frame&view=top&tess=coarse&chainmap=1",
    "range=fixed&min=0&max=200&focus=10:30&lod=off&speed=2&loop=0&pins=0&aa=off",
    "cam=0.3,-0.4,0.3,0,0,0,0,0,1,25&colorby=tension&pulleys=opaque&legend=0",
    "field=0&track=5&follow=position&time=0.08&layout=overlay",
};

// A random valid state over the keys that change the picture.
std::string randomState(std::mt19937_64& rng) {
    auto pick = [&](std::initializer_list<const char*> o) { return std::string(*(o.begin() + rng() % o.size())); };
    std::string s = "time=" + std::to_string(0.01 * double(rng() % 20));
    s += "&zoom=" + pick({"auto", "0", "25", "150"});
    s += "&mode=" + pick({"exact", "simplified"}) + "&rigid=" + pick({"0", "1"}) + "&overlay=" + pick({"0", "1"});
    s += "&normal=" + pick({"exact", "rotated"}) + "&field=" + pick({"0", "1"}) + "&map=" + pick({"viridis", "coolwarm"});
    s += "&range=" + pick({"global", "frame"}) + "&view=" + pick({"iso", "top", "front", "side"});
    s += "&tess=" + pick({"coarse", "default"}) + "&colorby=" + pick({"stress", "tension", "strain", "max:strain"});
    s += "&pins=" + pick({"0", "1"}) + "&pulleys=" + pick({"off", "translucent", "opaque", "cut"});
    s += "&legend=" + pick({"0", "1"}) + "&chainmap=" + pick({"0", "1"});
    if (rng() % 2) s += "&pick=" + std::to_string(rng() % 100);
    if (rng() % 3 == 0) s += "&focus=" + std::to_string(rng() % 40) + ":" + std::to_string(50 + rng() % 40);
    return s;
}

}  // namespace one_picture

using namespace one_picture;

TEST(OnePicture, RenderAndViewAreOnePictureForEveryKey) {
    const std::string run = demoRun("a", "");
    for (const std::string& state : kEveryKeyStates) expectOnePicture(run, state);
}

TEST(OnePicture, RenderAndViewAreOnePictureForRandomStates) {
    const std::string run = demoRun("a", "");
    std::mt19937_64 rng(30);
    for (int i = 0; i < 4; ++i) expectOnePicture(run, randomState(rng));
}

// `view --compare` and `render --compare`: one code path (the viewer's layouts), one picture.
TEST(OnePicture, CompareLayoutsAreOnePicture) {
    const std::string a = demoRun("a", ""), b = demoRun("mis", "--misalignment 0.003");
    for (const std::string state :
         {"time=0.05", "time=0.05&layout=overlay", "time=0.05&colorby=diff:stress&chainmap=1",
          "time=0.05&layout=single&range=frame&legend=0"})
        expectOnePicture(a, state, " --compare " + b);
}

// B saturated in the viewer when its colours took A's range alone: both runs now share one
// range and one zoom, so B compared with itself is drawn as A is (right half = left half).
TEST(OnePicture, ComparedRunsShareOneRangeAndZoom) {
    const std::string a = demoRun("a", ""), b = demoRun("tension", "--tension 3000");
    const Image both = viewed(a, "time=0.05&legend=0&pins=0&pulleys=off", " --compare " + b);
    const Image swapped = viewed(b, "time=0.05&legend=0&pins=0&pulleys=off", " --compare " + a);
    ASSERT_EQ(both.width, kW);
    ASSERT_EQ(swapped.width, kW);
    // A|B drawn with one range and one zoom is B|A mirrored by halves: the same two pictures.
    const int half = kW / 2;
    int differing = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < half; ++x)
            for (int c = 0; c < 3; ++c) {
                differing += pixelAt(both, x, y)[c] != pixelAt(swapped, x + half, y)[c];
                differing += pixelAt(both, x + half, y)[c] != pixelAt(swapped, x, y)[c];
            }
    EXPECT_EQ(differing, 0);
}

namespace one_picture {

// In-process: the frame at rest a front end draws into its own framebuffer, against the
// screenshot of the same state.
class OnePictureViewer : public ::testing::Test {
protected:
    platform::Surface context = stripview::test::headlessContext(kW, kH);
    GlCaps caps = detectCaps(context.procAddress());
    RenderTarget target{caps, kW, kH, 1};
    Viewer viewer{context.procAddress(), {}};

    void SetUp() override {
        viewer.open(std::make_unique<DemoChain>(stripview::test::smallDemo(8, true)), "small demo");
        viewer.finishScan();
    }
    Image atRest() {
        viewer.drawAtRest({target.framebuffer(), kW, kH});
        return target.readPixels();
    }
    // Pixels of the top-left text box: light paper where the legend's lines are drawn.
    static int legendInk(const Image& img) {
        int ink = 0;
        for (int y = 10; y < 40; ++y)
            for (int x = 10; x < 60; ++x) {
                const uint8_t* p = pixelAt(img, x, y);
                ink += p[0] < 160 && p[1] < 160 && p[2] < 160;  // the text's ink (antialiased: grey at 8 px)
            }
        return ink;
    }
};

}  // namespace one_picture

TEST_F(OnePictureViewer, TheWindowAtRestShowsTheScreenshotsPictureLegendIncluded) {
    viewer.set("aa", "on");  // the window's frame at rest antialiased, as a still picture is
    const Image frame = atRest(), shot = viewer.screenshot(kW, kH, false, true);
    EXPECT_GT(legendInk(frame), 20) << "the window's frame has the legend's text";
    const ImageDiff d = compareImages(frame, shot, 0);
    EXPECT_EQ(d.differingPixels, 0) << "max " << d.maxChannelDiff;
    viewer.set("legend", "0");
    const Image bare = atRest();
    EXPECT_LT(legendInk(bare), 3);
    EXPECT_GT(compareImages(frame, bare, 8).differingPixels, 100);
}

TEST_F(OnePictureViewer, TheChainMapCornerIsInTheScreenshot) {
    viewer.set("legend", "0");
    const Image without = viewer.screenshot(kW, kH, false, true);
    viewer.set("chainmap", "1");
    const Image with = viewer.screenshot(kW, kH, false, true);
    // The map fills the bottom-left corner (MapOverlay::placement): many pixels change there.
    int changed = 0;
    for (int y = kH / 2; y < kH; ++y)
        for (int x = 0; x < kW / 2; ++x)
            changed += pixelAt(with, x, y)[0] != pixelAt(without, x, y)[0];
    EXPECT_GT(changed, 1000);
    const Image noOverlays = viewer.screenshot(kW, kH, false, false);  // the 3D view alone
    EXPECT_EQ(compareImages(noOverlays, without, 0).differingPixels, 0);
}

// A video frame (viewer/recording.hpp) is the still picture of its time: what a viewer opened
// at that time with the same settings screenshots, legend and chain map corner included.
TEST_F(OnePictureViewer, AVideoFrameIsTheStillPictureOfItsTime) {
    viewer.setState("chainmap=1&zoom=80");
    VideoPlan plan;
    plan.from = 0;
    plan.to = viewer.info().frameTimes.back();
    plan.fps = 20;
    Image frame;
    {
        VideoRecorder rec(viewer, plan, kW, kH, true);
        ASSERT_GT(rec.frameCount(), 3);
        ASSERT_TRUE(rec.ready(3));
        frame = rec.frame(3);
    }
    Viewer other{context.procAddress(), {}};
    other.open(std::make_unique<DemoChain>(stripview::test::smallDemo(8, true)), "small demo");
    other.finishScan();
    EXPECT_EQ(other.setState("chainmap=1&zoom=80&time=" + exactNumber(videoFrameAt(plan, 3).time)), "");
    const Image shot = other.screenshot(kW, kH, false, true);
    const ImageDiff d = compareImages(frame, shot, 0);
    EXPECT_EQ(d.differingPixels, 0) << "max " << d.maxChannelDiff;
}

// The drawing keys (samples, deform, instancing, batch) are settings like any other: a state
// changes them in a running viewer (its renderers made again for instancing and the uniform
// cap), and the picture stays the same up to the CPU core's float rounding.
TEST_F(OnePictureViewer, TheDrawingKeysChangeTheRenderersNotThePicture) {
    viewer.setState("legend=0&lod=off");  // the CPU path draws every plate at its finest level
    const Image before = viewer.screenshot(kW, kH, false, true);
    EXPECT_EQ(viewer.setState("instancing=off&batch=128&deform=cpu"), "");
    const ViewerStatus st = viewer.status();
    EXPECT_EQ(st.maxVertexUniformVectors, 128);
    EXPECT_FALSE(st.instanced);
    const Image after = viewer.screenshot(kW, kH, false, true);
    EXPECT_LE(compareImages(before, after, 8).differingPixels, kW * kH / 200);
    viewer.set("samples", "1");  // a still picture at one sample: its edges change
    EXPECT_GT(compareImages(after, viewer.screenshot(kW, kH, false, true), 8).differingPixels, 50);
}
