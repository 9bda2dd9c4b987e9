// Level of detail per plate (render/lod.hpp) on Mesa llvmpipe: the pictures `stripview render`
// makes with --lod auto and --lod off (the demo chain whole and the tight-span close-up), every
// level through the GLES2 budgets and against the CPU deform, and the level choice itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

#include "app/render_scene.hpp"
#include "chain/demo_chain.hpp"
#include "chain/plate_mesh.hpp"
#include "image/image.hpp"
#include "support/run_process.hpp"
#include "support/temp_dir.hpp"
#include "viewer/chain_view.hpp"
#include "support/pixel_counts.hpp"

using namespace stripview;
using namespace stripview::app;
using stripview::test::runStripview;
using stripview::test::scratch;
using stripview::test::nonBackgroundPixels;

namespace {

ImageDiff renderBoth(const std::string& options, const std::string& name, int* width, int* height) {
    const std::string off = scratch(name + "-off.png"), on = scratch(name + "-auto.png");
    const auto a = runStripview("render -o " + off + " --lod off " + options);
    const auto b = runStripview("render -o " + on + " --lod auto --verbose " + options);
    EXPECT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(b.status, 0) << b.err;
    std::printf("%s", b.err.c_str());
    const Image x = readPng(off), y = readPng(on);
    *width = x.width;
    *height = x.height;
    return compareImages(x, y, 24);
}

DemoChain& demoOf(int links) {
    static std::map<int, std::unique_ptr<DemoChain>> demos;
    std::unique_ptr<DemoChain>& d = demos[links];
    if (!d) {
        DemoParams p;
        p.links = links;
        p.platesAcross = 2;
        p.frames = 2;
        d = std::make_unique<DemoChain>(p);
    }
    return *d;
}

// A small demo chain's frame (`links` links, 2 plates across) with the meshes of one level
// only (or all levels).
ChainFrame smallFrame(int level, bool lod, int width = 320, int height = 240, int links = 50) {
    DemoChain& demo = demoOf(links);
    FrameCache cache;
    ChainView view;
    view.width = width;
    view.height = height;
    view.lod = lod ? LodMode::Auto : LodMode::Off;
    std::vector<SceneMesh> meshes = plateMeshes(demo.info(), "default");
    if (level >= 0)
        for (SceneMesh& m : meshes)
            if (!m.coarser.empty()) {
                if (level > 0) m.mesh = m.coarser.at(size_t(level - 1)).mesh;
                m.coarser.clear();
            }
    return chainFrame(demo, "demo", 0, view, cache, meshes);
}

}  // namespace

// The goal, as a golden test: the whole demo chain at 1280x720 differs on at most
// 0.5 % of its pixels (channel difference > 24), the tight-span close-up not at all.
TEST(Lod, AutoLooksLikeOffOnTheWholeChainAndTheSameInTheCloseUp) {
    int w = 0, h = 0;
    const ImageDiff whole = renderBoth("--width 1280 --height 720", "lod-whole", &w, &h);
    const double fraction = double(whole.differingPixels) / (w * h);
    std::printf("whole chain: %d of %d pixels over 24 (%.3f%%), max %d\n", whole.differingPixels, w * h,
                100 * fraction, whole.maxChannelDiff);
    EXPECT_LE(fraction, 0.005);
    const ImageDiff close = renderBoth("--focus 790:829 --width 960 --height 540", "lod-close", &w, &h);
    std::printf("close-up: %d pixels over 24, max %d\n", close.differingPixels, close.maxChannelDiff);
    EXPECT_EQ(close.differingPixels, 0);
}

// --verbose names the vertices drawn: a third or fewer with --lod auto in the whole view.
TEST(Lod, TheWholeChainIsDrawnWithFarFewerVertices) {
    auto vertices = [](const std::string& lod) {
        const auto r = runStripview("render -o " + scratch("lod-count.png") + " --verbose --lod " + lod +
                                    " --width 1280 --height 720 --samples 1");  // ES 2 supersamples otherwise: more pixels
        EXPECT_EQ(r.status, 0) << r.err;
        const size_t at = r.err.find("vertices: ");
        return at == std::string::npos ? 0.0 : std::stod(r.err.substr(at + 10));
    };
    const double off = vertices("off"), on = vertices("auto");
    std::printf("vertices: off %.0f, auto %.0f\n", off, on);
    EXPECT_GT(off, 1e6);
    EXPECT_LT(on * 3, off);
}

// Every level through the batching variants (the GLES2 minimum of 128 vertex uniform vectors,
// the replicated mesh without instancing): the same picture; and the GPU path against the CPU
// deform of the same level.
TEST(Lod, EveryLevelAtTheGles2LimitsAndAgainstTheCpuDeform) {
    const int levels = int(plateLevels(PlateType{}, tessellation("default")).size());
    for (int level = 0; level < levels; ++level) {
        SCOPED_TRACE("level " + std::to_string(level));
        const ChainFrame f = smallFrame(level, false);
        RenderSettings s;
        s.samples = 1;
        RenderReport full, small;
        const Image a = renderSceneOffscreen(f.scene, s, &full);
        s.caps.maxVertexUniformVectors = 128;
        s.forceReplicated = true;
        const Image b = renderSceneOffscreen(f.scene, s, &small);
        EXPECT_GT(nonBackgroundPixels(a), 3000);
        EXPECT_GE(small.stats.drawCalls, std::max(full.stats.drawCalls, 4));  // 100 plates, 29 a batch
        EXPECT_EQ(compareImages(a, b, 0).differingPixels, 0) << small.batching;
        RenderSettings cpu;
        cpu.samples = 1;
        cpu.path = DeformPath::Cpu;
        const Image c = renderSceneOffscreen(f.scene, cpu);
        const ImageDiff d = compareImages(a, c, 8);
        EXPECT_LE(d.differingPixels, a.width * a.height / 500) << "GPU vs CPU, max " << d.maxChannelDiff;
    }
}

// With the level of detail on, the choice is the same under every batching: the same picture.
TEST(Lod, TheChoiceIsTheSameUnderEveryBatching) {
    const ChainFrame f = smallFrame(-1, true, 240, 160);
    RenderSettings s;
    s.samples = 1;
    RenderReport full, small;
    const Image a = renderSceneOffscreen(f.scene, s, &full);
    s.caps.maxVertexUniformVectors = 128;
    s.forceReplicated = true;
    const Image b = renderSceneOffscreen(f.scene, s, &small);
    EXPECT_GT(full.stats.coarser, 0u) << "a small picture draws coarser levels";
    EXPECT_EQ(full.stats.coarser, small.stats.coarser);
    EXPECT_EQ(full.stats.vertices, small.stats.vertices);
    EXPECT_EQ(compareImages(a, b, 0).differingPixels, 0) << small.batching;
}

// The farthest level (the outer contour alone, its window under a pixel, plate_mesh.hpp) is
// chosen where plates are a few pixels high (1000 links, 2000 plates at 1280x720), and the
// picture differs from the finest level's on at most 0.5 % of its pixels (channel difference
// > 24), the goal for the whole chain.
TEST(Lod, TheLevelWithoutTheWindowIsChosenSmallAndLooksTheSame) {
    const std::vector<PlateLevel> levels = plateLevels(PlateType{}, tessellation("default"));
    ASSERT_EQ(levels.back().options.outline, PlateOutlineKind::NoWindowPolygon);
    const size_t finest = levels.front().mesh.vertexCount(), farthest = levels.back().mesh.vertexCount();
    const size_t floorOfExact = levels[levels.size() - 2].mesh.vertexCount();
    RenderSettings s;
    s.samples = 1;
    s.faceCulling = false;  // the levels told apart by their vertices: every face sent
    RenderReport on, off;
    const int w = 1280, h = 720;  // 2000 plates, about 4 pixels high: windows under a pixel
    const Image a = renderSceneOffscreen(smallFrame(-1, true, w, h, 1000).scene, s, &on);
    const Image b = renderSceneOffscreen(smallFrame(-1, false, w, h, 1000).scene, s, &off);
    const size_t strips = off.stats.strips, bodyVertices = off.stats.vertices - strips * finest;
    const size_t stripVertices = on.stats.vertices - bodyVertices;
    std::printf("%zu strips, %zu strip vertices with lod (%zu each at the farthest level)\n", strips,
                stripVertices, farthest);
    EXPECT_LT(stripVertices, strips * floorOfExact) << "some plates at the level without the window";
    const int drawn = nonBackgroundPixels(b);
    EXPECT_GT(drawn, 2000);  // a thin ring seen from afar
    const ImageDiff d = compareImages(a, b, 24);
    // Of the chain's own pixels far more differ (the windows; docs/benchmark-history.md, "Where a
    // viewer frame goes, and the window-free far level"): the goal counts the picture's.
    std::printf("%d of %d pixels over 24 (%d drawn), max %d\n", d.differingPixels, w * h, drawn, d.maxChannelDiff);
    EXPECT_LE(d.differingPixels, w * h * 5 / 1000);
}

// A frame while moving (LayerStyle::lodFloorPixels, the viewers' frames on software GL) takes
// coarser levels, but not the level without the window where the still picture keeps the
// window: no window closes while moving. The control: marked as the same shape
// (LevelShape::Same), the far level is what the floor would take.
TEST(Lod, AFrameWhileMovingIsCoarserButKeepsTheWindows) {
    const std::vector<PlateLevel> levels = plateLevels(PlateType{}, tessellation("default"));
    const size_t floorOfExact = levels[levels.size() - 2].mesh.vertexCount();
    RenderSettings s;
    s.samples = 1;
    s.faceCulling = false;  // the levels told apart by their vertices: every face sent
    auto stripVertices = [&](double floorPixels, bool markedSimpler) {
        ChainFrame f = smallFrame(-1, true, 640, 360, 100);
        for (SceneLayer& layer : f.scene.layers) layer.style.lodFloorPixels = floorPixels;
        if (!markedSimpler) {
            std::vector<SceneMesh> meshes = f.scene.meshes;  // the run's are shared: a list of its own
            for (SceneMesh& m : meshes)
                for (PlateLevel& lv : m.coarser) lv.options.outline = PlateOutlineKind::Exact;
            f.scene.meshes = std::move(meshes);
        }
        RenderReport r;
        renderSceneOffscreen(f.scene, s, &r);
        RenderReport bodies;  // the same without strips: what the pins add
        f.scene.strips.states.clear();
        f.scene.strips.meshOfStrip.clear();
        f.scene.strips.visible.clear();
        renderSceneOffscreen(f.scene, s, &bodies);
        return std::make_pair(r.stats.vertices - bodies.stats.vertices, r.stats.strips);
    };
    const auto [still, strips] = stripVertices(0, true);
    const auto moving = stripVertices(1.0, true).first;
    const auto unmarked = stripVertices(1.0, false).first;
    std::printf("%zu strips: %zu vertices still, %zu while moving, %zu with the far level allowed\n", strips, still,
                moving, unmarked);
    EXPECT_GE(still, strips * floorOfExact);  // the windows are kept in the still picture
    EXPECT_LT(moving, still);
    EXPECT_GE(moving, strips * floorOfExact);
    EXPECT_LT(unmarked, strips * floorOfExact);
}
