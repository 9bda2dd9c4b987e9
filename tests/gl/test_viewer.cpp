// The viewer core (viewer/viewer.hpp) in a headless context, driven the way the front ends
// drive it: draws only when something changed, steps over non-uniform frame times, loop on
// and off at the end, speed, a camera given as a state string, picking, screenshots, and
// changes that fail leaving everything as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "chain/demo_chain.hpp"
#include "chain/memory_source.hpp"
#include "viewer/chain_view.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "platform/surface.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"
#include "viewer/chain_view.hpp"  // plateMeshes
#include "viewer/keys.hpp"
#include "viewer/recording.hpp"
#include "viewer/playback.hpp"
#include "render/camera.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer.hpp"
#include "support/small_demo.hpp"
#include "support/gl_context.hpp"

using namespace stripview;
using stripview::test::headlessContext;

namespace {

constexpr int kViewW = 320, kViewH = 200;

DemoParams viewerDemo() { return test::shortDemo(1, 12, 0.2); }

// The small demo's first frames again, at non-uniform times.
std::unique_ptr<FrameSource> unevenSource(const std::vector<double>& times) {
    DemoChain demo(viewerDemo());
    ChainInfo info = platesOnly(demo.info());
    info.frameTimes = times;
    std::vector<StripState> all, frame;
    for (size_t k = 0; k < times.size(); ++k) {
        demo.readFrame(k, frame);
        all.insert(all.end(), frame.begin(), frame.end());
    }
    return std::make_unique<MemorySource>(info, all);
}

class ViewerTest : public ::testing::Test {
protected:
    platform::Surface context = headlessContext(kViewW, kViewH);
    GlCaps caps = detectCaps(context.procAddress());
    RenderTarget target{caps, kViewW, kViewH, 1};
    Viewer viewer{context.procAddress(), {}};

    void SetUp() override { viewer.open(std::make_unique<DemoChain>(viewerDemo()), "small demo"); }
    DrawTarget drawTarget() { return {target.framebuffer(), kViewW, kViewH}; }
    Image drawn() {
        viewer.redraw(drawTarget());
        return target.readPixels();
    }
    Image atRest() {
        viewer.drawAtRest(drawTarget());
        return target.readPixels();
    }
    // The first frame of a fresh viewer of the small demo in `state`: a still picture, its
    // levels of detail chosen afresh.
    Image freshPicture(const std::string& state) {
        Viewer fresh(context.procAddress(), {});
        fresh.open(std::make_unique<DemoChain>(viewerDemo()), "small demo");
        EXPECT_EQ(fresh.setState(state), "");
        fresh.finishScan();
        fresh.redraw(drawTarget());
        return target.readPixels();
    }
};

int differing(const Image& a, const Image& b) { return compareImages(a, b, 2).differingPixels; }

}  // namespace

TEST_F(ViewerTest, DrawsOnlyWhenSomethingChanged) {
    viewer.finishScan();  // a scan slice that ends on a loaded machine would redraw a tick later
    EXPECT_TRUE(viewer.tick(0.0, drawTarget()));
    EXPECT_FALSE(viewer.tick(0.1, drawTarget()));  // paused, nothing changed
    viewer.set("zoom", "400");
    EXPECT_TRUE(viewer.tick(0.2, drawTarget()));
    EXPECT_FALSE(viewer.tick(0.3, drawTarget()));
    EXPECT_TRUE(viewer.tick(0.4, {target.framebuffer(), kViewW - 20, kViewH}));  // a resize
    viewer.command(Command::Play);
    EXPECT_TRUE(viewer.tick(0.5, drawTarget()));
    EXPECT_TRUE(viewer.tick(0.6, drawTarget()));  // playing: every tick is a new time
    EXPECT_EQ(viewer.status().framesDrawn, 5);
}

TEST_F(ViewerTest, StepsOverNonUniformFrameTimes) {
    const std::vector<double> times = {0.0, 0.01, 0.05, 0.055, 0.2};
    viewer.open(unevenSource(times), "uneven");
    viewer.set("time", "0.03");
    viewer.command(Command::Next);
    EXPECT_EQ(viewer.status().time, 0.05);
    viewer.command(Command::Next);
    EXPECT_EQ(viewer.status().time, 0.055);
    viewer.command(Command::Next);
    EXPECT_EQ(viewer.status().time, 0.2);
    viewer.command(Command::Next);
    EXPECT_EQ(viewer.status().time, 0.2);
    viewer.command(Command::Previous);
    EXPECT_EQ(viewer.status().time, 0.055);
    viewer.command(Command::First);
    EXPECT_EQ(viewer.status().time, 0.0);
    viewer.command(Command::Last);
    EXPECT_EQ(viewer.status().time, 0.2);
    EXPECT_EQ(viewer.status().frame, 4u);
    // After playing for a while, a step still lands on a stored frame.
    viewer.command(Command::First);
    viewer.command(Command::Play);
    viewer.tick(0.0, drawTarget());
    viewer.tick(0.023, drawTarget());
    viewer.command(Command::Next);
    EXPECT_FALSE(viewer.status().playing);
    EXPECT_EQ(viewer.status().time, 0.05);
}

TEST_F(ViewerTest, LoopOnWrapsRoundLoopOffStopsAtTheEnd) {
    const double last = viewer.info().frameTimes.back();
    viewer.set("time", exactNumber(last - 0.01));
    viewer.command(Command::Play);
    viewer.tick(10.0, drawTarget());
    viewer.tick(10.05, drawTarget());  // 0.04 past the end: round to 0.04 after the first
    EXPECT_TRUE(viewer.status().playing);
    EXPECT_NEAR(viewer.status().time, 0.04, 1e-9);

    viewer.set("loop", "0");
    viewer.set("time", exactNumber(last - 0.01));
    viewer.command(Command::Play);
    viewer.tick(20.0, drawTarget());
    viewer.tick(20.05, drawTarget());
    EXPECT_FALSE(viewer.status().playing);
    EXPECT_EQ(viewer.status().time, last);
    EXPECT_FALSE(viewer.tick(20.1, drawTarget()));  // stopped: nothing more to draw
    viewer.command(Command::Play);  // play at the end starts again from the first frame
    EXPECT_EQ(viewer.status().time, viewer.info().frameTimes.front());
    EXPECT_TRUE(viewer.status().playing);
}

TEST_F(ViewerTest, SpeedScalesPlaybackAndALongGapIsBounded) {
    viewer.set("speed", "0.5");
    viewer.command(Command::Play);
    viewer.tick(1.0, drawTarget());
    viewer.tick(1.1, drawTarget());
    EXPECT_NEAR(viewer.status().time, 0.05, 1e-12);
    viewer.tick(100.0, drawTarget());  // a background tab, a debugger
    EXPECT_NEAR(viewer.status().time, 0.05 + 0.5 * kMaxTickSeconds, 1e-12);
}

TEST_F(ViewerTest, ACameraFromAStateStringGivesTheSamePictureInAnotherViewer) {
    const Image fitted = drawn();
    viewer.orbit(0.2, -0.1);
    viewer.dolly(3);
    const Image moved = atRest();  // as the other viewer draws it: at rest, not while moving
    EXPECT_GT(differing(fitted, moved), 1000);
    const std::string state = viewer.state();
    ASSERT_NE(state.find("&cam="), std::string::npos) << state;

    Viewer other(context.procAddress(), {});
    other.open(std::make_unique<DemoChain>(viewerDemo()), "small demo");
    EXPECT_EQ(other.setState(state), "");
    EXPECT_EQ(other.state(), state);
    other.redraw(drawTarget());
    EXPECT_EQ(differing(moved, target.readPixels()), 0);

    // A preset view fits the camera again: the first picture.
    viewer.set("view", "iso");
    EXPECT_EQ(viewer.state().find("&cam="), std::string::npos);
    EXPECT_EQ(differing(fitted, drawn()), 0);
}

TEST_F(ViewerTest, PicksThePlateUnderAPixelAndHighlightsIt) {
    viewer.set("pulleys", "off");  // the first thing on the row is then a plate
    const Image before = drawn();
    // The first pixel of the chain on the middle row.
    int x = -1;
    for (int i = 0; i < kViewW && x < 0; ++i) {
        const uint8_t* p = pixelAt(before, i, kViewH / 2);
        if (p[0] < 200 || p[1] < 200 || p[2] < 200) x = i + 2;
    }
    ASSERT_GE(x, 0) << "no chain on the middle row";
    const int plate = viewer.pick(x, kViewH / 2);
    ASSERT_GE(plate, 0);
    const ViewerStatus st = viewer.status();
    ASSERT_TRUE(st.picked);
    EXPECT_EQ(st.picked->plate, plate);
    EXPECT_TRUE(st.picked->valid);
    std::vector<StripState> states;
    DemoChain(viewerDemo()).readFrame(0, states);
    const StripState& s = states[size_t(plate)];
    EXPECT_NEAR(st.picked->strain, glm::length(s.B - s.A) / st.picked->pitch - 1, 1e-12);
    EXPECT_EQ(st.picked->twist, s.phi1 - s.phi0);
    EXPECT_NE(viewer.state().find("&pick=" + std::to_string(plate)), std::string::npos);
    EXPECT_GT(differing(before, drawn()), 20);  // the highlight

    EXPECT_EQ(viewer.pick(0, 0), -1);  // the background clears it
    EXPECT_FALSE(viewer.status().picked);
    EXPECT_EQ(differing(before, drawn()), 0);
    EXPECT_EQ(viewer.pick(kViewW + 5, 0), -1);  // outside the last draw
}

// Raw pointer events (Viewer::pointer, viewer/gestures.hpp) in a view half the size of the
// draw, as a canvas drawn at devicePixelRatio 2: a click picks, a shift-click adds a plate or
// takes it away, a drag orbits; the selection follows a pick set otherwise.
TEST_F(ViewerTest, PointerClicksPickAndShiftClicksBuildTheSelection) {
    viewer.set("pulleys", "off");
    const Image before = drawn();
    int xa = -1;
    for (int i = 0; i < kViewW && xa < 0; ++i) {
        const uint8_t* p = pixelAt(before, i, kViewH / 2);
        if (p[0] < 200 || p[1] < 200 || p[2] < 200) xa = i + 2;
    }
    ASSERT_GE(xa, 0) << "no chain on the middle row";
    const int a = viewer.pick(xa, kViewH / 2);
    ASSERT_GE(a, 0);
    int xb = -1, b = -1;
    for (int i = xa + 1; i < kViewW && xb < 0; ++i) {
        const int p = viewer.pick(i, kViewH / 2);
        if (p >= 0 && p != a) xb = i, b = p;
    }
    ASSERT_GE(b, 0) << "one plate only on the middle row";
    viewer.pick(0, 0);
    ASSERT_TRUE(viewer.selection().empty());
    const auto event = [](PointerEvent::Kind kind, double x, double y, bool shift) {
        PointerEvent e;
        e.kind = kind;
        e.x = x;
        e.y = y;
        e.shift = shift;
        return e;
    };
    const auto click = [&](int x, bool shift) {  // at draw pixel (x, the middle row)
        const bool pressed = viewer.pointer(event(PointerEvent::Down, x / 2.0, kViewH / 4.0, shift), kViewW / 2, kViewH / 2);
        return !pressed && viewer.pointer(event(PointerEvent::Up, x / 2.0, kViewH / 4.0, shift), kViewW / 2, kViewH / 2);
    };
    using Plates = std::vector<int>;
    EXPECT_TRUE(click(xa, false));
    EXPECT_EQ(viewer.selection(), Plates{a});
    ASSERT_TRUE(viewer.status().picked);
    EXPECT_EQ(viewer.status().picked->plate, a);
    EXPECT_TRUE(click(xb, true));
    EXPECT_EQ(viewer.selection(), (Plates{a, b}));
    // Every selected plate is highlighted, not the pick alone: b's highlight joins a's.
    viewer.select({a});
    const Image withA = drawn();
    viewer.select({b});
    const Image withB = drawn();
    viewer.select({a, b});
    const Image withBoth = drawn();
    EXPECT_GT(differing(withA, withBoth), 20);  // b's highlight added
    EXPECT_GT(differing(withB, withBoth), 20);  // a's kept
    EXPECT_EQ(viewer.status().picked->plate, b);  // the last added is the pick
    EXPECT_NE(statusJson(viewer.status()).find("\"selection\":[" + std::to_string(a) + "," + std::to_string(b) + "]"),
              std::string::npos);
    EXPECT_TRUE(click(xb, true));  // in already: taken away, the pick back to a
    EXPECT_EQ(viewer.selection(), Plates{a});
    EXPECT_NE(viewer.state().find("&pick=" + std::to_string(a)), std::string::npos);
    EXPECT_TRUE(click(0, true));  // the background, adding: nothing changes
    EXPECT_EQ(viewer.selection(), Plates{a});

    // A drag orbits and picks nothing.
    const std::string still = viewer.state();
    EXPECT_FALSE(viewer.pointer(event(PointerEvent::Down, 80, 50, false), kViewW / 2, kViewH / 2));
    EXPECT_FALSE(viewer.pointer(event(PointerEvent::Move, 110, 50, false), kViewW / 2, kViewH / 2));
    EXPECT_FALSE(viewer.pointer(event(PointerEvent::Up, 110, 50, false), kViewW / 2, kViewH / 2));
    EXPECT_NE(viewer.state(), still);  // the camera (the pick is the same)
    EXPECT_NE(viewer.state().find("&pick=" + std::to_string(a)), std::string::npos);
    EXPECT_EQ(viewer.selection(), Plates{a});

    viewer.set("pick", std::to_string(b));  // the chain map's pick: that plate alone
    EXPECT_EQ(viewer.selection(), Plates{b});
    viewer.select({b, a, a, 100000});  // the plots panel's: each once, in range
    EXPECT_EQ(viewer.selection(), (Plates{b, a}));
    EXPECT_EQ(viewer.status().picked->plate, a);
    viewer.select({});
    EXPECT_FALSE(viewer.status().picked);
}

// A pick on a pulley sheave names the body; the plates' pick is cleared.
TEST_F(ViewerTest, PicksARigidBodyAndNamesIt) {
    viewer.set("pulleys", "opaque");
    const Image before = drawn();
    int x = -1;
    for (int i = 0; i < kViewW && x < 0; ++i) {
        const uint8_t* p = pixelAt(before, i, kViewH / 2);
        if (p[0] < 200 || p[1] < 200 || p[2] < 200) x = i + 2;
    }
    ASSERT_GE(x, 0);
    EXPECT_EQ(viewer.pick(x, kViewH / 2), -1);
    const ViewerStatus st = viewer.status();
    EXPECT_FALSE(st.picked);
    ASSERT_GE(st.pickedBody, 0);
    EXPECT_LT(size_t(st.pickedBody), 4u);  // the demo's bodies start with its four sheaves
    EXPECT_EQ(st.pickedBodyKind, "sheave");
    EXPECT_EQ(st.bodies, 4u + 2u * 50u);  // and a pin pair per joint
    EXPECT_NE(statusJson(st).find("\"kind\":\"sheave\""), std::string::npos);
    viewer.set("pulleys", "off");  // the same pixel without them is background or a plate
    viewer.pick(x, kViewH / 2);
    EXPECT_LT(viewer.status().pickedBody, 4);
    EXPECT_TRUE(viewer.status().pickedBody < 0 || viewer.status().pickedBodyKind == "pin");
}

TEST_F(ViewerTest, AScreenshotIsAPngOfTheSizeAskedFor) {
    viewer.tick(0, drawTarget());
    const std::vector<uint8_t> png = viewer.screenshotPng(640, 360, false, true);
    ASSERT_GT(png.size(), 33u);
    const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    EXPECT_TRUE(std::equal(signature, signature + 8, png.begin()));
    auto be32 = [&](size_t at) { return (png[at] << 24) | (png[at + 1] << 16) | (png[at + 2] << 8) | png[at + 3]; };
    EXPECT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR");
    EXPECT_EQ(be32(16), 640);
    EXPECT_EQ(be32(20), 360);
    // The view itself is left as it was.
    EXPECT_FALSE(viewer.status().error.size());
}

TEST_F(ViewerTest, ChangesThatFailLeaveEverythingAsItWas) {
    viewer.set("zoom", "250");
    const std::string state = viewer.state();
    EXPECT_THROW(viewer.set("zoom", "big"), InputError);
    EXPECT_THROW(viewer.set("range", "fixed&min=3"), InputError);
    EXPECT_THROW(viewer.set("nonsense", "1"), InputError);
    EXPECT_EQ(viewer.state(), state);

    // A chain whose plate geometry the mesh generator refuses: the old chain stays.
    DemoChain demo(viewerDemo());
    ChainInfo info = demo.info();
    info.types[0].height = -1;
    std::vector<StripState> frame;
    demo.readFrame(0, frame);
    info.frameTimes = {0};
    EXPECT_ANY_THROW(viewer.open(std::make_unique<MemorySource>(info, frame), "bad"));
    EXPECT_EQ(viewer.status().source, "small demo");
    EXPECT_TRUE(viewer.tick(0, drawTarget()));
}

TEST_F(ViewerTest, ATessellationChangeRebuildsTheMeshes) {
    viewer.set("lod", "off");  // every plate at the finest level: the tessellation's own count
    viewer.tick(0, drawTarget());
    const size_t vertices = viewer.status().stats.vertices;
    viewer.set("tess", "coarse");
    viewer.tick(0.1, drawTarget());
    EXPECT_LT(viewer.status().stats.vertices, vertices / 2);
}

TEST_F(ViewerTest, TheFrameRateIsOfTheFramesDrawn) {
    EXPECT_EQ(viewer.status().framesPerSecond, 0);
    viewer.command(Command::Play);
    for (int k = 0; k <= 30; ++k) viewer.tick(0.05 * k, drawTarget());  // 20 frames a second
    EXPECT_NEAR(viewer.status().framesPerSecond, 20, 1e-6);
    viewer.command(Command::Pause);
    for (int k = 31; k <= 40; ++k) viewer.tick(0.05 * k, drawTarget());  // nothing drawn
    EXPECT_NEAR(viewer.status().framesPerSecond, 20, 1e-6) << "the last frames drawn, not ticks";
    viewer.redraw(drawTarget(), 2.5);  // a forced draw with a time counts
    EXPECT_LT(viewer.status().framesPerSecond, 20);
}

// The same state gives the same near and far planes, so the same depth values, however the
// first viewer got there (here: the fit, then a setting that changes the chain's extent).
TEST_F(ViewerTest, AStateDrawsTheSameDepthsWhateverCameBefore) {
    viewer.set("view", "top");
    viewer.set("zoom", "250");
    drawn();                     // fitted at zoom 250 ...
    viewer.set("overlay", "1");  // ... then the rest shape joins: the extent changes
    viewer.set("zoom", "1000");
    const Image a = drawn();
    Viewer other(context.procAddress(), {});
    other.open(std::make_unique<DemoChain>(viewerDemo()), "small demo");
    ASSERT_EQ(other.setState(viewer.state()), "");
    other.redraw(drawTarget());
    const Image b = target.readPixels();
    EXPECT_EQ(compareImages(a, b, 0).differingPixels, 0);
}

namespace {

// Plate p's chord midpoint (the CPU core, zoomed as drawn) in the camera's frame.
glm::dvec3 inCameraFrame(const Viewer& v, double time, size_t p, const Camera& c) {
    DemoChain demo(viewerDemo());
    std::vector<StripState> states;
    demo.statesAt(time, states);
    const double l = plateMeshes(demo.info(), "default")[demo.info().plateType[p]].l;
    const glm::dvec3 m = prepareStrip(states[p], l, v.status().zoom).M;
    const glm::dvec3 f = glm::normalize(c.target - c.eye), r = glm::normalize(glm::cross(f, c.up)),
                     u = glm::cross(r, f);
    return {glm::dot(m - c.eye, r), glm::dot(m - c.eye, u), glm::dot(m - c.eye, f)};
}

}  // namespace

TEST_F(ViewerTest, TheTrackingCameraMovesWithThePlateAndLetsGoWhereItIs) {
    const double t0 = viewer.info().frameTimes.front(), t1 = viewer.info().frameTimes.back();
    ASSERT_EQ(viewer.setState("track=10"), "");
    drawn();  // the camera as fitted is the view at t0
    const Camera c0 = viewer.viewCamera();
    const glm::dvec3 seen0 = inCameraFrame(viewer, t0, 10, c0);
    viewer.set("time", exactNumber(t1));
    drawn();
    const Camera c1 = viewer.viewCamera();
    EXPECT_GT(glm::length(c1.eye - c0.eye), 1e-3);  // the plate moved, the camera with it
    EXPECT_LT(glm::length(inCameraFrame(viewer, t1, 10, c1) - seen0), 1e-9);
    EXPECT_NE(viewer.state().find("track=10"), std::string::npos);
    // Tracking off: the view stays where it was drawn, and stays there.
    viewer.set("track", "-1");
    drawn();
    EXPECT_LT(glm::length(viewer.viewCamera().eye - c1.eye), 1e-12);
    viewer.set("time", exactNumber(t0));
    drawn();
    EXPECT_LT(glm::length(viewer.viewCamera().eye - c1.eye), 1e-12);
    // A plate the chain does not have: refused, the other keys apply.
    EXPECT_THROW(viewer.set("track", "100000"), InputError);
    EXPECT_NE(viewer.setState("track=100000&zoom=7").find("track: plate 100000 is past the last plate"),
              std::string::npos);
    EXPECT_EQ(viewer.settings().view.zoom, 7);
    EXPECT_EQ(viewer.settings().track, -1);
}

// Settings aa (viewer/viewer.hpp): on llvmpipe (a software rasterizer) into a one-sample
// target, aa=auto draws a frame while the view moves at one sample (the picture of aa=off)
// and, once nothing moved for kRestSeconds of ticks, one frame at rest that is the 4-sample
// picture `render` makes (Viewer::screenshot, the same RenderTarget path); then nothing.
// In an ES 2 context the frame at rest is 2x2 supersampled and downsampled by the GPU's
// bilinear filter, which differs from render's CPU box filter by rounding only.
TEST_F(ViewerTest, AutoAntialiasingOnSoftwareGlDrawsTheFrameAtRestAsRenderDoes) {
    ASSERT_TRUE(caps.software) << caps.renderer;
    viewer.set("lod", "fine");  // the antialiasing alone (lod=auto coarsens moving frames: below)
    viewer.finishScan();
    EXPECT_TRUE(viewer.tick(0.0, drawTarget()));  // a first frame: nothing moved, at rest
    ViewerStatus st = viewer.status();
    EXPECT_TRUE(st.antialiased);
    EXPECT_EQ(st.antialias.rfind("at rest (software GL", 0), 0u) << st.antialias;
    EXPECT_EQ(st.surfaceSamples, 0);
    EXPECT_FALSE(st.dirty);

    viewer.orbit(0.15, -0.05);
    EXPECT_TRUE(viewer.tick(1.0, drawTarget()));
    const Image moving = target.readPixels();
    st = viewer.status();
    EXPECT_FALSE(st.antialiased);
    EXPECT_TRUE(st.dirty);  // the frame at rest is owed
    // (Levels of detail: the other viewer chooses afresh, this one with hysteresis; hence the
    // tolerance of tests/x11/view_headless_test.sh, 8 and 0.2 %, here and below.)
    const int tolerated = int(0.002 * kViewW * kViewH);
    const Image oneSample = freshPicture(viewer.state() + "&aa=off");  // the same view, never antialiased
    EXPECT_LE(compareImages(moving, oneSample, 8).differingPixels, tolerated);

    EXPECT_FALSE(viewer.tick(1.0 + kRestSeconds / 2, drawTarget()));  // not at rest yet
    EXPECT_TRUE(viewer.tick(1.0 + kRestSeconds, drawTarget()));
    const Image rest = target.readPixels();
    st = viewer.status();
    EXPECT_TRUE(st.antialiased);
    EXPECT_FALSE(st.dirty);
    EXPECT_FALSE(viewer.tick(2.0, drawTarget()));  // and then nothing until a change
    const Image shot = viewer.screenshot(kViewW, kViewH, false, true);  // render's picture, legend included
    EXPECT_LE(compareImages(rest, shot, 8).differingPixels, tolerated);
    EXPECT_GT(compareImages(rest, moving, 8).differingPixels, 100);  // antialiasing changed the edges

    // Playing: every frame at one sample; paused, the frame at rest.
    viewer.command(Command::Play);
    EXPECT_TRUE(viewer.tick(3.0, drawTarget()));
    EXPECT_FALSE(viewer.status().antialiased);  // the first frame of playback too
    EXPECT_TRUE(viewer.tick(3.05, drawTarget()));
    EXPECT_FALSE(viewer.status().antialiased);
    viewer.command(Command::Pause);
    EXPECT_TRUE(viewer.tick(3.1, drawTarget()));
    EXPECT_TRUE(viewer.status().antialiased);

    // Scrubbing the time moves the view too.
    viewer.set("time", "0.05");
    EXPECT_TRUE(viewer.tick(4.0, drawTarget()));
    EXPECT_FALSE(viewer.status().antialiased);
    EXPECT_TRUE(viewer.tick(5.0, drawTarget()));
    EXPECT_TRUE(viewer.status().antialiased);
    checkGl("antialiased frames");
}

TEST_F(ViewerTest, AntialiasingOnIsEveryFrameOffIsNeverAndAGpuIsLeftAlone) {
    viewer.set("lod", "fine");  // no still frame owed for the level of detail
    viewer.finishScan();
    viewer.set("aa", "on");
    EXPECT_EQ(viewer.status().antialias.rfind("every frame", 0), 0u) << viewer.status().antialias;
    viewer.orbit(0.1, 0);
    EXPECT_TRUE(viewer.tick(0.0, drawTarget()));
    EXPECT_TRUE(viewer.status().antialiased);  // moving, antialiased all the same
    EXPECT_FALSE(viewer.tick(1.0, drawTarget()));  // nothing owed

    viewer.set("aa", "off");
    EXPECT_EQ(viewer.status().antialias, "off");
    EXPECT_TRUE(viewer.tick(2.0, drawTarget()));
    EXPECT_FALSE(viewer.status().antialiased);
    viewer.orbit(0.1, 0);
    EXPECT_TRUE(viewer.tick(3.0, drawTarget()));
    EXPECT_FALSE(viewer.tick(4.0, drawTarget()));  // no frame at rest

    // A GPU (the front end says so: a browser's unmasked renderer): auto changes nothing.
    ViewerOptions gpu;
    gpu.softwareGl = 0;
    Viewer other(context.procAddress(), gpu);
    other.open(std::make_unique<DemoChain>(viewerDemo()), "small demo");
    other.finishScan();
    EXPECT_TRUE(other.tick(0.0, drawTarget()));
    EXPECT_FALSE(other.status().antialiased);
    EXPECT_EQ(other.status().antialias, "off (GPU, aa=auto)");
    // A target that antialiases itself (GL_SAMPLES, or said) gets no antialiasing on top.
    RenderTarget msaa(caps, kViewW, kViewH, 4);
    viewer.set("aa", "on");
    viewer.redraw({msaa.framebuffer(), msaa.drawWidth(), msaa.drawHeight(), 4});
    EXPECT_EQ(viewer.status().antialias, "by the surface (4 samples)");
    EXPECT_TRUE(viewer.status().antialiased);
    // The setting is in the vocabulary: written when not auto, refused when unknown.
    EXPECT_NE(viewer.state().find("&aa=on"), std::string::npos) << viewer.state();
    EXPECT_THROW(viewer.set("aa", "4"), InputError);
}

// Settings lod (viewer/viewer.hpp): on llvmpipe, lod=auto draws the frames while the view
// moves at kMovingLodPixels, fewer vertices than the still picture's tolerance, and owes the
// frame at rest even where nothing is antialiased (aa=off): the still picture again, the one
// a screenshot (render's path) makes. lod=fine and a GPU never coarsen.
// Played frames choose their levels of detail afresh, as a frame after set("time") does: two
// seconds of the whole demo chain played end where a fresh viewer at that time starts, the
// same vertices and the same picture (the hysteresis held on played frames made them finer
// and finer: 335 456 vertices against 279 344, 2015 pixels apart).
TEST(ViewerLevels, PlayedFramesChooseTheirLevelsAsAFreshViewerAtTheirTime) {
    constexpr int W = 1280, H = 720;
    platform::Surface context = headlessContext(W, H);
    const GlCaps caps = detectCaps(context.procAddress());
    RenderTarget target(caps, W, H, 1);
    const DrawTarget to{target.framebuffer(), W, H};
    auto openDemo = [&](Viewer& v) {
        v.open(std::make_unique<DemoChain>(DemoParams{}), "demo");
        v.set("aa", "off");
        v.set("loop", "off");
        v.finishScan();
    };
    Viewer played(context.procAddress(), {});
    openDemo(played);
    played.command(Command::Play);
    size_t first = 0;
    for (int k = 0; k <= 55; ++k) {
        played.tick(k * 0.035, to);
        if (k == 1) first = played.status().stats.vertices;
    }
    const ViewerStatus end = played.status();
    ASSERT_TRUE(end.coarseFrame);
    ASSERT_GT(end.time, 1.5);
    const Image a = target.readPixels();

    Viewer fresh(context.procAddress(), {});
    openDemo(fresh);
    ASSERT_EQ(fresh.setState(played.state()), "");
    fresh.set("time", exactNumber(end.time));
    fresh.redraw(to);  // after a change: the frame while moving
    ASSERT_TRUE(fresh.status().coarseFrame);
    EXPECT_EQ(end.stats.vertices, fresh.status().stats.vertices) << "the first played frame had " << first;
    EXPECT_EQ(compareImages(a, target.readPixels(), 0).differingPixels, 0);
}

TEST_F(ViewerTest, AutoLevelOfDetailOnSoftwareGlCoarsensOnlyTheFramesWhileMoving) {
    ASSERT_TRUE(caps.software) << caps.renderer;
    viewer.set("aa", "off");  // the level of detail alone
    viewer.finishScan();
    EXPECT_TRUE(viewer.tick(0.0, drawTarget()));  // a first frame: at rest
    ViewerStatus st = viewer.status();
    EXPECT_EQ(st.levelOfDetail.rfind("auto (1 px while moving", 0), 0u) << st.levelOfDetail;
    EXPECT_FALSE(st.coarseFrame);
    const size_t stillVertices = st.stats.vertices;

    viewer.orbit(0.02, 0);
    EXPECT_TRUE(viewer.tick(1.0, drawTarget()));
    const Image moving = target.readPixels();
    st = viewer.status();
    EXPECT_TRUE(st.coarseFrame);
    EXPECT_TRUE(st.dirty);  // the still frame is owed, antialiasing or not
    // Fewer vertices; by less than before the plate's polygon outline levels, which the still
    // picture takes too (chain/plate_mesh.hpp).
    EXPECT_LT(double(st.stats.vertices), 0.97 * double(stillVertices));
    EXPECT_FALSE(viewer.tick(1.0 + kRestSeconds / 2, drawTarget()));
    EXPECT_TRUE(viewer.tick(1.0 + kRestSeconds, drawTarget()));
    const Image rest = target.readPixels();
    st = viewer.status();
    EXPECT_FALSE(st.coarseFrame);
    EXPECT_FALSE(st.dirty);
    EXPECT_GT(double(st.stats.vertices), double(stillVertices) * 0.95);
    EXPECT_LT(double(st.stats.vertices), double(stillVertices) * 1.05);
    EXPECT_FALSE(viewer.tick(2.0, drawTarget()));
    // The frame at rest is the still picture (a fresh viewer of the same state, which chooses
    // its levels afresh); the moving one differs from it, along outlines, on few pixels.
    const Image fresh = freshPicture(viewer.state());
    EXPECT_LE(compareImages(rest, fresh, 8).differingPixels, int(0.002 * kViewW * kViewH));
    const int movedPixels = compareImages(moving, fresh, 24).differingPixels;
    EXPECT_GT(movedPixels, 0);
    EXPECT_LE(movedPixels, int(0.02 * kViewW * kViewH));

    // lod=fine: the moving frame is at the still tolerance, nothing owed after it.
    viewer.set("lod", "fine");
    EXPECT_EQ(viewer.status().levelOfDetail, "fine");
    EXPECT_NE(viewer.state().find("&lod=fine"), std::string::npos) << viewer.state();
    viewer.orbit(0.02, 0);
    EXPECT_TRUE(viewer.tick(3.0, drawTarget()));
    EXPECT_FALSE(viewer.status().coarseFrame);
    EXPECT_FALSE(viewer.tick(4.0, drawTarget()));
    viewer.set("lod", "off");
    EXPECT_EQ(viewer.status().levelOfDetail, "off");
    EXPECT_THROW(viewer.set("lod", "coarse"), InputError);

    // A GPU: auto is the still tolerance in every frame.
    ViewerOptions gpu;
    gpu.softwareGl = 0;
    Viewer other(context.procAddress(), gpu);
    other.open(std::make_unique<DemoChain>(viewerDemo()), "small demo");
    other.finishScan();
    EXPECT_EQ(other.status().levelOfDetail, "auto");
    other.command(Command::Play);
    EXPECT_TRUE(other.tick(0.0, drawTarget()));
    EXPECT_TRUE(other.tick(0.05, drawTarget()));
    EXPECT_FALSE(other.status().coarseFrame);
    checkGl("coarse frames while moving");
}

// The key `a` (viewer/keys.hpp) cycles aa: auto -> on -> off -> auto, and says what it chose.
TEST_F(ViewerTest, TheAKeyCyclesTheAntialiasing) {
    EXPECT_EQ(pressKey(viewer, "a").value_or("").rfind("antialias on: every frame (", 0), 0u);
    EXPECT_EQ(viewer.settings().antialias, Antialias::On);
    EXPECT_EQ(pressKey(viewer, "a").value_or(""), "antialias off: off");
    EXPECT_EQ(pressKey(viewer, "a").value_or("").rfind("antialias auto: at rest (software GL", 0), 0u);
    EXPECT_EQ(viewer.settings().antialias, Antialias::Auto);
}

// A video frame is the still picture (viewer/recording.hpp): not the coarser level of detail
// of a frame while moving, though each frame sets a new time.
TEST_F(ViewerTest, AVideoFrameIsTheStillPictureEvenOnSoftwareGl) {
    ASSERT_TRUE(caps.software) << caps.renderer;
    viewer.finishScan();
    VideoPlan plan;
    plan.from = 0;
    plan.to = 0.1;
    plan.fps = 20;
    VideoRecorder rec(viewer, plan, kViewW, kViewH, false);
    const Image frame = rec.frame(1);
    EXPECT_FALSE(viewer.status().coarseFrame);
    viewer.set("time", "0.05");
    const Image shot = viewer.screenshot(kViewW, kViewH, false, false);
    EXPECT_LE(compareImages(frame, shot, 8).differingPixels, int(0.002 * kViewW * kViewH));
}

// A picture prepares each plate once per layer (core/prepared_strips.hpp): the fit, the
// tracking camera, both layers' draws, the highlight, a pick and a screenshot all read the
// model's prepared frame (before it, each computed its own: three to four times a plate).
TEST_F(ViewerTest, APicturePreparesEachPlateOncePerLayer) {
    ASSERT_EQ(viewer.setState("overlay=1&pick=3&track=4"), "");
    drawn();
    const unsigned long long plates = viewer.info().plateCount();
    unsigned long long before = prepareStripCalls();
    viewer.set("time", "0.1");
    const Image moved = drawn();
    EXPECT_EQ(prepareStripCalls() - before, 2 * plates) << "a new frame: the deformed layer and the rest shape";
    before = prepareStripCalls();
    const Image shot = viewer.screenshot(kViewW, kViewH, false, false);
    EXPECT_EQ(prepareStripCalls(), before) << "the frame drawn again: nothing prepared";
    drawn();  // (a screenshot owes the window a picture)
    before = prepareStripCalls();
    viewer.pick(kViewW / 2, kViewH / 2);
    EXPECT_EQ(prepareStripCalls(), before) << "a pick of the frame drawn: nothing prepared";
    EXPECT_EQ(shot.width, kViewW);
    EXPECT_GT(moved.width, 0);
}
