// The chain map overlay of the viewers (viewer/map_overlay.hpp): the key h of the shared key
// table turns it on and off, it is drawn in the view's bottom left corner (and nowhere else),
// its picture is the `stripview map` picture of the shown quantity, and its time line moves
// with the viewer's time.
#include <gtest/gtest.h>

#include <memory>

#include "chain/demo_chain.hpp"
#include "platform/surface.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"
#include "viewer/keys.hpp"
#include "viewer/map_overlay.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer.hpp"
#include "support/small_demo.hpp"
#include "support/gl_context.hpp"

using namespace stripview;
using stripview::test::headlessContext;

namespace {

constexpr int kMapW = 400, kMapH = 300;

DemoParams overlayDemo() { return test::shortDemo(1, 12, 0.2); }

// Pixels of `a` and `b` that differ (any channel by more than 2) inside / outside rect r.
struct Split {
    int inside = 0, outside = 0;
};
Split differingPixels(const Image& a, const Image& b, const OverlayRect& r) {
    Split s;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const size_t i = 4 * (size_t(y) * size_t(a.width) + size_t(x));
            bool d = false;
            for (int c = 0; c < 3; ++c) d = d || std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > 2;
            if (!d) continue;
            const bool in = x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height;
            (in ? s.inside : s.outside) += 1;
        }
    return s;
}

class MapOverlayTest : public ::testing::Test {
protected:
    platform::Surface context = headlessContext(kMapW, kMapH);
    GlCaps caps = detectCaps(context.procAddress());
    RenderTarget target{caps, kMapW, kMapH, 1};
    Viewer viewer{context.procAddress(), {}};

    void SetUp() override {
        viewer.open(std::make_unique<DemoChain>(overlayDemo()), "small demo");
        viewer.setState("colorby=strain&pulleys=off&pins=0");
        viewer.finishScan();
    }
    DrawTarget drawTarget() { return {target.framebuffer(), kMapW, kMapH}; }
    // Ticks until the overlay's map is read (12 frames: a few ticks), then the picture.
    Image settled() {
        for (int i = 0; i < 200; ++i) viewer.tick(i * 0.01, drawTarget());
        viewer.redraw(drawTarget());
        return target.readPixels();
    }
};

}  // namespace

TEST_F(MapOverlayTest, TheKeyTogglesTheOverlayInItsCornerOnly) {
    const Image before = settled();
    ASSERT_EQ(pressKey(viewer, "h").value_or(""), "chain map");
    EXPECT_TRUE(viewer.settings().chainMap);
    EXPECT_NE(viewer.state().find("chainmap=1"), std::string::npos);
    const Image on = settled();
    const OverlayRect r = MapOverlay::placement(kMapW, kMapH);
    ASSERT_GT(r.width, 0);
    const Split d = differingPixels(before, on, r);
    // The picture's margins are white like the view's background: its cells, a good part, differ.
    EXPECT_GT(d.inside, r.width * r.height / 5) << "the map covers its corner";
    EXPECT_EQ(d.outside, 0) << "nothing else changes";
    ASSERT_EQ(pressKey(viewer, "h").value_or(""), "no chain map");
    const Image off = settled();
    EXPECT_EQ(differingPixels(before, off, r).inside, 0) << "off again: the view as before";
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(MapOverlayTest, ThePictureIsTheMapOfTheShownQuantityWithTheTimeLine) {
    viewer.set("chainmap", "1");
    viewer.set("time", "0");
    const Image early = settled();
    const OverlayRect r = MapOverlay::placement(kMapW, kMapH);
    // The same picture `stripview map --quantity strain --by plate` makes at the overlay's size.
    DemoChain demo(overlayDemo());
    ChainMapJob job(demo, "strain", MapAxis::Plate, 400, size_t(r.height));
    while (!job.step(100)) {
    }
    const Image map = job.image(r.width, r.height, ColorMap::Viridis);
    const PlotArea a = job.area(r.width, r.height);
    int same = 0, magenta = 0;
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const uint8_t* p = &early.rgba[4 * (size_t(r.y + y) * kMapW + size_t(r.x + x))];
            const uint8_t* q = &map.rgba[4 * (size_t(y) * size_t(r.width) + size_t(x))];
            if (std::abs(p[0] - q[0]) <= 2 && std::abs(p[1] - q[1]) <= 2 && std::abs(p[2] - q[2]) <= 2) ++same;
            if (p[0] == 255 && p[1] == 0 && p[2] == 255) ++magenta;
        }
    EXPECT_GT(same, r.width * r.height * 95 / 100) << "the map's own picture";
    EXPECT_GE(magenta, a.x1 - a.x0) << "the time line across the cells";
    // A later time moves the line down: the pixels of the cells' area change.
    viewer.set("time", "0.15");
    const Image later = settled();
    EXPECT_GT(differingPixels(early, later, r).inside, 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
