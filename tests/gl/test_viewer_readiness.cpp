// The viewer on a streamed source (FrameSource::frameReady and requestFrame) in a headless
// context: a chain whose first frame has not arrived opens and waits, drawing nothing (the
// last picture stays), asks for that frame and draws it after dataArrived(), the picture a
// source always ready gives; a time set to a frame not there yet waits the same way; the
// range scan and the video recorder read no frame before it is ready.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <stdexcept>
#include <vector>

#include "chain/demo_chain.hpp"
#include "platform/surface.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"
#include "viewer/recording.hpp"
#include "viewer/viewer.hpp"
#include "support/gated_source.hpp"
#include "support/gl_context.hpp"

using namespace stripview;

namespace viewer_readiness_test {

constexpr int kW = 320, kH = 200;

DemoParams firstDemo() { return test::shortDemo(1, 12, 0.2); }
DemoParams streamedDemo() { return test::shortDemo(2, 12, 0.2); }  // another picture than firstDemo's

// The demo chain, each frame ready only once the test lets the frames asked for in.
using Gated = test::GatedDemo;

class ReadinessTest : public ::testing::Test {
protected:
    platform::Surface context = test::headlessContext(kW, kH);
    GlCaps caps = detectCaps(context.procAddress());
    RenderTarget target{caps, kW, kH, 1};
    Viewer viewer{context.procAddress(), {}};

    DrawTarget drawTarget() { return {target.framebuffer(), kW, kH}; }
    // What a viewer of the same chain always ready draws at `time` (seconds).
    Image readyPicture(double time) {
        Viewer ready(context.procAddress(), {});
        ready.open(std::make_unique<DemoChain>(streamedDemo()), "streamed");
        ready.set("time", std::to_string(time));
        ready.finishScan();
        ready.drawAtRest(drawTarget());
        return target.readPixels();
    }
    // Opens a gated streamed demo; its frames are then owned by the viewer.
    Gated& openGated() {
        auto g = std::make_unique<Gated>(streamedDemo());
        Gated& ref = *g;
        viewer.open(std::move(g), "streamed");
        return ref;
    }
};

int differing(const Image& a, const Image& b) { return compareImages(a, b, 2).differingPixels; }

}  // namespace viewer_readiness_test

using viewer_readiness_test::ReadinessTest;

TEST_F(ReadinessTest, AChainWhoseFirstFrameIsNotThereOpensWaitsAndKeepsTheLastPicture) {
    viewer.open(std::make_unique<DemoChain>(viewer_readiness_test::firstDemo()), "first");
    viewer.finishScan();
    ASSERT_TRUE(viewer.tick(0.0, drawTarget()));
    const Image before = target.readPixels();

    viewer_readiness_test::Gated& g = openGated();
    EXPECT_EQ(viewer.status().source, "streamed") << "open succeeds: the new chain is the one open";
    EXPECT_TRUE(viewer.status().waiting);
    EXPECT_EQ(g.requested(), std::set<size_t>{0}) << "its first frame asked for";
    viewer.tick(0.1, drawTarget());  // nothing to draw yet
    viewer.tick(0.2, drawTarget());
    viewer.dataArrived();  // bytes of something else: still not this frame
    viewer.tick(0.3, drawTarget());
    viewer.drawAtRest(drawTarget());
    EXPECT_TRUE(viewer.status().waiting);
    EXPECT_TRUE(viewer.legend().lines.empty()) << "no frame of the new chain yet";
    EXPECT_EQ(viewer.status().scanned, 0u) << "the scan reads no frame that is not ready";
    EXPECT_EQ(viewer_readiness_test::differing(target.readPixels(), before), 0) << "the last picture stays";

    g.releaseRequested();
    viewer.dataArrived();
    viewer.finishScan();  // frames 1.. are asked for by the scan and let in below
    g.releaseRequested();
    viewer.finishScan();
    for (int i = 0; i < 20 && viewer.status().scanned < g.info().frameCount(); ++i) {
        g.releaseRequested();
        viewer.finishScan();
    }
    EXPECT_EQ(viewer.status().scanned, g.info().frameCount());
    viewer.tick(0.4, drawTarget());
    EXPECT_FALSE(viewer.status().waiting);
    EXPECT_FALSE(viewer.legend().lines.empty());
    EXPECT_TRUE(viewer.status().error.empty()) << viewer.status().error;
    const Image drawn = target.readPixels();
    EXPECT_GT(viewer_readiness_test::differing(drawn, before), 1000) << "the new chain is drawn";
    viewer.drawAtRest(drawTarget());
    const Image still = target.readPixels();
    EXPECT_EQ(viewer_readiness_test::differing(still, readyPicture(g.info().frameTimes.front())), 0);
}

TEST_F(ReadinessTest, ATimeWhoseFramesAreNotThereWaitsForThemAndPlaybackHolds) {
    viewer_readiness_test::Gated& g = openGated();
    g.released = {0};
    viewer.dataArrived();
    viewer.tick(0.0, drawTarget());
    EXPECT_FALSE(viewer.status().waiting);
    viewer.drawAtRest(drawTarget());
    const Image atZero = target.readPixels();
    const std::vector<double>& t = g.info().frameTimes;
    viewer.set("time", std::to_string(0.5 * (t[5] + t[6])));
    const double between = viewer.status().time;
    g.requests.clear();
    viewer.tick(0.1, drawTarget());  // draws the frame it has again, if at all: the last picture
    EXPECT_TRUE(viewer.status().waiting);
    EXPECT_TRUE(g.requested().count(5) && g.requested().count(6)) << "the two frames around the time";
    viewer.drawAtRest(drawTarget());
    EXPECT_EQ(viewer_readiness_test::differing(target.readPixels(), atZero), 0) << "the last picture";
    viewer.command(Command::Play);
    viewer.tick(0.2, drawTarget());
    viewer.tick(0.3, drawTarget());
    EXPECT_EQ(viewer.status().time, between) << "playback holds while waiting";
    viewer.command(Command::Pause);

    g.releaseRequested();
    viewer.dataArrived();
    viewer.tick(0.4, drawTarget());
    EXPECT_FALSE(viewer.status().waiting);
    EXPECT_EQ(viewer.status().time, between);
    viewer.drawAtRest(drawTarget());
    EXPECT_GT(viewer_readiness_test::differing(target.readPixels(), atZero), 100) << "the frame at that time";
}

TEST_F(ReadinessTest, AVideoFrameIsDrawnOnlyOnceItsFramesAreReady) {
    viewer_readiness_test::Gated& g = openGated();
    VideoPlan plan;
    plan.from = 0;
    plan.to = 0.1;
    plan.fps = 20;
    VideoRecorder rec(viewer, plan, viewer_readiness_test::kW, viewer_readiness_test::kH, false);
    ASSERT_GE(rec.frameCount(), 2);
    EXPECT_FALSE(rec.ready(1));
    EXPECT_FALSE(g.requests.empty()) << "ready asks for what frame 1 needs";
    EXPECT_THROW(rec.frame(1), std::logic_error);
    g.releaseRequested();
    ASSERT_TRUE(rec.ready(1));
    EXPECT_EQ(rec.frame(1).width, viewer_readiness_test::kW);
    EXPECT_FALSE(viewer.status().waiting);
    // The frame a source always ready gives (the colour range of the whole run in both).
    for (size_t k = 0; k < g.info().frameCount(); ++k) g.released.insert(k);
    viewer.finishScan();
    const Image frame = rec.frame(1);
    Viewer ready(context.procAddress(), {});
    ready.open(std::make_unique<DemoChain>(viewer_readiness_test::streamedDemo()), "streamed");
    ready.finishScan();
    VideoRecorder readyRec(ready, plan, viewer_readiness_test::kW, viewer_readiness_test::kH, false);
    ASSERT_TRUE(readyRec.ready(1));
    EXPECT_EQ(viewer_readiness_test::differing(frame, readyRec.frame(1)), 0);
}
