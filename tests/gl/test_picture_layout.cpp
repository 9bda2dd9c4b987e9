// Nothing over the model (issue 31): the camera fit leaves room for the legend and the text
// (viewer/picture_layout.hpp), in every picture of the one path (Viewer::screenshot: render,
// video frames, the headless viewer). The demo at 5 sizes x 4 views x 3 focus ranges: the
// overlay's pixels (where the picture differs from the same state with legend=0, the same
// camera) never lie on the model's (the picture without the legend not background; for a
// close-up, the focused plates: where highlighting them changes it).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/chain_input.hpp"
#include "chain/demo_chain.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"
#include "support/gl_context.hpp"
#include "support/run_process.hpp"
#include "support/small_demo.hpp"
#include "viewer/viewer.hpp"
#include "viewer/viewer_model.hpp"

using namespace stripview;

namespace picture_layout {

using stripview::test::runStripview;
using stripview::test::scratch;
using stripview::test::shellQuote;

bool differs(const Image& a, const Image& b, size_t i) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > 2) return true;
    return false;
}
bool background(const Image& a, size_t i) { return a.rgba[i] > 252 && a.rgba[i + 1] > 252 && a.rgba[i + 2] > 252; }

// The layout is GL-free: the ES 2 run of the GL tests (MESA_GLES_VERSION_OVERRIDE=2.0) would
// add nothing to these but their time (24 s).
bool es2Run() {
    const char* v = std::getenv("MESA_GLES_VERSION_OVERRIDE");
    return v && std::string(v) == "2.0";
}

struct Count {
    int overlay = 0, model = 0, onModel = 0;
};

// The picture of the viewer's state at w x h with its legend, and the counts against the same
// camera without it. `focus`: the close-up's plates, whose pixels are the model.
Count check(Viewer& v, int w, int h, const std::vector<int>& focus, Image* withLegend = nullptr) {
    v.set("legend", "1");
    const Image a = v.screenshot(w, h, false, true);
    v.set("legend", "0");  // the camera stays: the mask of the same picture
    const Image b = v.screenshot(w, h, false, true);
    Image c;
    if (!focus.empty()) {
        v.select(focus);
        c = v.screenshot(w, h, false, true);
        v.select({});
    }
    v.set("legend", "1");
    Count n;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        const bool model = focus.empty() ? !background(b, i) : differs(b, c, i);
        const bool overlay = differs(a, b, i);
        n.model += model;
        n.overlay += overlay;
        n.onModel += model && overlay;
    }
    if (withLegend) *withLegend = a;
    return n;
}

std::vector<int> plates(int first, int count) {
    std::vector<int> p;
    for (int i = first; i < first + count; ++i) p.push_back(i);
    return p;
}

struct Focus {
    std::string setting;
    std::vector<int> plates;
};
const std::vector<Focus> kFocus = {{"", {}}, {"30:39", plates(30, 10)}, {"50:51", plates(50, 2)}};
const char* const kViews[] = {"iso", "top", "front", "side"};

}  // namespace picture_layout

using namespace picture_layout;

TEST(PictureLayout, NoLegendOrTextPixelLiesOnTheModel) {
    if (es2Run()) GTEST_SKIP() << "the layout checked in the ES 3 run";
    const auto t0 = std::chrono::steady_clock::now();
    platform::Surface context = stripview::test::headlessContext(64, 64);
    Viewer viewer(context.procAddress(), {});
    viewer.setState("samples=1");
    viewer.open(std::make_unique<DemoChain>(stripview::test::smallDemo(3, true)), "demo");
    viewer.finishScan();
    const int sizes[][2] = {{320, 180}, {640, 360}, {1280, 720}, {1920, 1080}, {3840, 2160}};
    for (const auto& size : sizes) {
        const auto ts = std::chrono::steady_clock::now();
        for (const char* view : kViews)
            for (const Focus& f : kFocus) {
                // 4K: the whole chain alone (the layout scales with the picture above 208 px:
                // its close-ups are 1080p's; 3 s more each on llvmpipe).
                if (size[0] > 1920 && !f.plates.empty()) continue;
                ASSERT_EQ(viewer.setState(std::string("view=") + view + "&focus=" + f.setting), "");
                const Count n = check(viewer, size[0], size[1], f.plates);
                const std::string what = std::to_string(size[0]) + "x" + std::to_string(size[1]) + " " + view +
                                         (f.setting.empty() ? "" : " focus " + f.setting);
                const LegendFit fit = viewer.model().legendFit();
                std::printf("%-28s model %5.1f%% of the fit without legend; text x%.2f%s%s\n", what.c_str(),
                            100 * viewer.model().modelScale(), fit.scale, fit.lines ? "" : ", no lines",
                            fit.bar ? "" : ", no bar");
                EXPECT_GT(n.model, 0) << what;
                EXPECT_GT(n.overlay, 0) << what << ": the legend is drawn";
                EXPECT_EQ(n.onModel, 0) << what << ": " << n.onModel << " legend pixels on the model";
                if (size[1] >= 360) EXPECT_TRUE(fit.lines && fit.bar) << what << ": all of the legend shown";
            }
        std::printf("%dx%d: %.1f s\n", size[0], size[1],
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count());
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("checked in %.1f s\n", s);
}

// The CLI's pictures: `render` of the demo from the top at 640x360 (where the fit moves the
// model clear of the bar), the headless viewer's screenshot and the first video frame of the
// same options are that picture, and its legend lies on none of the model (the mask: `render`
// of the same camera, given as the state the model fitted, with --no-legend).
TEST(PictureLayout, RenderTheHeadlessViewerAndVideoShareTheLayout) {
    if (es2Run()) GTEST_SKIP() << "checked in the ES 3 run";
    const std::string size = " --width 640 --height 360";
    const std::string a = scratch("layout-render.png"), b = scratch("layout-bare.png"), v = scratch("layout-view.png");
    auto r = runStripview("render --view top" + size + " -o " + a);
    ASSERT_EQ(r.status, 0) << r.err;
    // The state the model fits for the same run and size: its camera, with the legend off.
    platform::Surface context = stripview::test::headlessContext(64, 64);
    Viewer viewer(context.procAddress(), {});
    viewer.setState("view=top");
    viewer.open(std::make_unique<DemoChain>(DemoParams{}), "demo");
    viewer.finishScan();
    viewer.screenshot(640, 360, false, true);
    EXPECT_LT(viewer.model().modelScale(), 1) << "the fit left room: this picture tests the layout";
    r = runStripview("render --state " + shellQuote(viewer.state()) + " --no-legend" + size + " -o " + b);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image withLegend = readPng(a), bare = readPng(b);
    Count n;
    for (size_t i = 0; i < withLegend.rgba.size(); i += 4) {
        const bool model = !background(bare, i), overlay = differs(withLegend, bare, i);
        n.model += model, n.overlay += overlay, n.onModel += model && overlay;
    }
    EXPECT_GT(n.model, 640 * 360 / 10);
    EXPECT_GT(n.overlay, 0);
    EXPECT_LT(n.overlay, 640 * 360 / 5) << "the same camera: the legend alone differs";
    EXPECT_EQ(n.onModel, 0);
    r = runStripview("view --backend headless --frames 1 --paused --view top" + size + " --screenshot " + v);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readPng(v).rgba, withLegend.rgba) << "the headless viewer's picture is render's";
    const std::string mp4 = scratch("layout.mp4"), frame = scratch("layout-frame.png");
    r = runStripview("video --view top --to 0.02" + size + " -o " + mp4);
    if (r.status == 2 && r.err.find("video") != std::string::npos && r.err.find("built") != std::string::npos)
        GTEST_SKIP() << "built without video: " << r.err;
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string cmd = "ffmpeg -v error -y -i " + shellQuote(mp4) + " -frames:v 1 " + shellQuote(frame);
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    // H.264 at crf 18 against the render (tests/gl/test_video.cpp's tolerance); another
    // camera (the fit without room for the legend) is far out of it.
    const ImageDiff d = compareImages(withLegend, readPng(frame), 24);
    EXPECT_LE(d.meanChannelDiff, 1.0);
    EXPECT_LE(double(d.differingPixels) / (640 * 360), 0.02);
}

// The page's Save PNG (web/main.cpp: a viewer whose frames leave the legend to the page,
// frameLegend off, with the HTML legend's box reserved) is render's picture: the camera fitted
// at the picture's size for the burnt-in legend, not the canvas's beside the HTML box; left
// without the overlays (ShotFit::ForLegend) it is the same camera, the model's mask, which no
// legend pixel touches; without them (AsDrawn) it is render --no-legend's. The canvas's camera
// is back after each.
TEST(PictureLayout, ThePagesSaveIsRendersPicture) {
    if (es2Run()) GTEST_SKIP() << "checked in the ES 3 run";
    platform::Surface context = stripview::test::headlessContext(900, 560);
    ViewerOptions pageOptions;
    pageOptions.frameLegend = false;
    Viewer still(context.procAddress(), {}), bare(context.procAddress(), {}), page(context.procAddress(), pageOptions);
    const std::string state = "samples=1&view=top";
    for (Viewer* v : {&still, &bare, &page}) {
        v->setState(v == &bare ? state + "&legend=0" : state);
        v->open(std::make_unique<DemoChain>(stripview::test::smallDemo(3, true)), "demo");
        v->finishScan();
    }
    page.reserve({{620, 0, 900, 180}});  // the HTML legend over the canvas's top right
    RenderTarget canvasTarget(detectCaps(context.procAddress()), 900, 560, 1);
    page.drawAtRest({canvasTarget.framebuffer(), 900, 560});  // the canvas's frame: fitted beside the box
    const std::string canvas = page.state();
    const int w = 320, h = 180;
    const Image rendered = still.screenshot(w, h, false, true);
    EXPECT_LT(still.model().modelScale(), 1) << "the fit left room for the legend: this picture tests the layout";
    const Image saved = page.screenshot(w, h, false, true);
    EXPECT_EQ(page.state(), canvas) << "the canvas's camera back after the save";
    EXPECT_EQ(saved.rgba, rendered.rgba) << "the page's save is render's picture";
    const Image mask = page.screenshot(w, h, false, false, ShotFit::ForLegend);
    Count n;
    for (size_t i = 0; i < saved.rgba.size(); i += 4) {
        const bool model = !background(mask, i), overlay = differs(saved, mask, i);
        n.model += model, n.overlay += overlay, n.onModel += model && overlay;
    }
    EXPECT_GT(n.model, w * h / 20);
    EXPECT_GT(n.overlay, w * h / 50) << "the legend is burnt in";
    EXPECT_EQ(n.onModel, 0) << n.onModel << " legend pixels on the model";
    EXPECT_EQ(page.screenshot(w, h, false, false).rgba, bare.screenshot(w, h, false, true).rgba)
        << "without the legend: render --no-legend's picture";
    EXPECT_EQ(page.state(), canvas);
}
