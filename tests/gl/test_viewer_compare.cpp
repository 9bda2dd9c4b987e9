// The viewer comparing two runs (Viewer::openCompare, `view A --compare B`): two viewports on
// one clock and one camera, A's the picture a viewer of A alone draws at half the width; the
// difference colouring in one view; runs that cannot be compared change nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "chain/demo_chain.hpp"
#include "io/json_input.hpp"
#include "platform/surface.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"
#include "viewer/viewer.hpp"
#include "support/pixel_counts.hpp"
#include "support/gl_context.hpp"

using namespace stripview;
using stripview::test::huedPixels;
using stripview::test::headlessContext;

namespace {

constexpr int kPairW = 320, kPairH = 200;

DemoParams demo(double misalignment = 0) {
    DemoParams p;
    p.links = 50;
    p.platesAcross = 2;
    p.frames = 12;
    p.duration = 0.2;
    p.misalignment = misalignment;
    return p;
}

// Columns [x0, x0 + w) of an image.
Image columns(const Image& img, int x0, int w) {
    Image out = makeImage(w, img.height);
    for (int y = 0; y < img.height; ++y)
        std::copy_n(&img.rgba[(size_t(y) * size_t(img.width) + size_t(x0)) * 4], size_t(w) * 4, pixelAt(out, 0, y));
    return out;
}

int drawnPixels(const Image& img) {
    return compareImages(img, makeImage(img.width, img.height, 255, 255, 255), 24).differingPixels;
}

class ViewerCompare : public ::testing::Test {
protected:
    platform::Surface context = headlessContext(kPairW, kPairH);
    GlCaps caps = detectCaps(context.procAddress());
    RenderTarget target{caps, kPairW, kPairH, 1};
    Viewer viewer{context.procAddress(), {}};

    void SetUp() override {
        viewer.open(std::make_unique<DemoChain>(demo()), "a");
        // No legend: A's and B's name their runs, so the halves would differ by design.
        viewer.setState("pulleys=off&pins=0&legend=0");
    }
    Image drawn() {
        viewer.redraw({target.framebuffer(), kPairW, kPairH});
        return target.readPixels();
    }
};

}  // namespace

TEST_F(ViewerCompare, BothViewsDrawOnOneClockAndOneCamera) {
    viewer.openCompare(std::make_unique<DemoChain>(demo()), "a again");
    ASSERT_TRUE(viewer.comparing());
    EXPECT_EQ(viewer.status().compareLayout, "side");
    const int half = kPairW / 2;
    const Image first = drawn();
    ASSERT_EQ(viewer.status().error, "");
    const Image left = columns(first, 0, half), right = columns(first, half, kPairW - half);
    EXPECT_GT(drawnPixels(left), 500);
    EXPECT_EQ(compareImages(left, right, 0).differingPixels, 0);  // the same run, one camera, one time

    // A's view is what a viewer of A alone draws at half the width.
    Viewer alone(context.procAddress(), {});
    alone.open(std::make_unique<DemoChain>(demo()), "a");
    alone.setState("pulleys=off&pins=0&legend=0");
    RenderTarget halfTarget(caps, half, kPairH, 1);
    alone.redraw({halfTarget.framebuffer(), half, kPairH});
    EXPECT_EQ(compareImages(halfTarget.readPixels(), left, 0).differingPixels, 0);

    // A screenshot (antialiased: supersampled in an ES 2 context) splits its own picture alike.
    const Image shot = viewer.screenshot(kPairW, kPairH, false, false);
    EXPECT_GT(drawnPixels(columns(shot, 0, half)), 500);
    EXPECT_LE(compareImages(columns(shot, 0, half), columns(shot, half, kPairW - half), 2).differingPixels, 4);  // measured: 1 at 0

    // Time and camera move both views.
    for (const auto& change : {std::function<void()>([&] { viewer.set("time", "0.1"); }),
                               std::function<void()>([&] { viewer.orbit(0.15, 0.05); })}) {
        const Image before = drawn();
        change();
        const Image after = drawn();
        EXPECT_GT(compareImages(columns(before, 0, half), columns(after, 0, half), 8).differingPixels, 50);
        // A frame while moving (the coarser level of detail of software GL), then the frame at
        // rest, antialiased like the screenshot above (measured: 2 at 0).
        EXPECT_TRUE(viewer.status().coarseFrame);
        EXPECT_EQ(compareImages(columns(after, 0, half), columns(after, half, kPairW - half), 0).differingPixels, 0);
        viewer.drawAtRest({target.framebuffer(), kPairW, kPairH});
        const Image still = target.readPixels();
        EXPECT_LE(compareImages(columns(still, 0, half), columns(still, half, kPairW - half), 2).differingPixels, 4);
    }
}

TEST_F(ViewerCompare, AnotherRunShowsOnTheRightAndInTheDifference) {
    viewer.openCompare(std::make_unique<DemoChain>(demo(0.003)), "misaligned");
    const int half = kPairW / 2;
    const Image side = drawn();
    EXPECT_GT(drawnPixels(columns(side, half, kPairW - half)), 500);
    EXPECT_GT(compareImages(columns(side, 0, half), columns(side, half, kPairW - half), 24).differingPixels, 20);

    viewer.set("colorby", "diff:stress");
    EXPECT_GT(huedPixels(drawn()), 200);  // one full-width view, red and blue where they differ
    const ViewerStatus st = viewer.status();
    EXPECT_EQ(st.compareLayout, "single");  // one view: A coloured by A - B
    EXPECT_EQ(st.colorBy, "diff:field:stress");
    ASSERT_TRUE(st.legend);
    EXPECT_NE(st.legend->title.find("A - B"), std::string::npos) << st.legend->title;
}

TEST_F(ViewerCompare, ARunAgainstItselfDiffersNowhere) {
    viewer.openCompare(std::make_unique<DemoChain>(demo()), "a again");
    viewer.set("colorby", "diff:stress");
    const Image img = drawn();
    EXPECT_GT(drawnPixels(img), 1000);
    EXPECT_EQ(huedPixels(img), 0);
    viewer.closeCompare();
    EXPECT_FALSE(viewer.comparing());
    EXPECT_GT(drawnPixels(drawn()), 1000);  // A alone, full width, coloured by stress again
    EXPECT_EQ(viewer.status().error, "");
    EXPECT_EQ(viewer.status().colorBy, "field:stress");
}

TEST_F(ViewerCompare, RunsThatCannotBeComparedChangeNothing) {
    EXPECT_THROW(viewer.set("colorby", "diff:stress"), InputError);  // no second run
    DemoParams other = demo();
    other.links = 60;
    try {
        viewer.openCompare(std::make_unique<DemoChain>(other), "other");
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not the same chain: plates: 100 in a, 120 in other"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(viewer.comparing());
    // A time outside B's run: B shows its nearest end, and the status says so.
    DemoParams shorter = demo();
    shorter.duration = 0.05;
    viewer.openCompare(std::make_unique<DemoChain>(shorter), "short");
    viewer.set("time", "0.15");
    drawn();
    const ViewerStatus st = viewer.status();
    ASSERT_FALSE(st.warnings.empty());
    EXPECT_NE(st.warnings.back().find("outside short's run"), std::string::npos) << st.warnings.back();
}
