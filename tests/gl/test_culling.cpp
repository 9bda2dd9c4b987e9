// Frustum culling and the front-to-back order in the renderer: close-ups from many random
// cameras give the same pixels with culling on and off, while most strips are left out (the
// whole fitted chain loses none); the order changes at most which of two surfaces that touch
// (laced plates at the pins) wins the depth test on a few pixels. The pulleys cut in half look
// the same with the parts wholly beyond the cut left out.
#include <gtest/gtest.h>

#include <random>

#include "chain/demo_chain.hpp"
#include "platform/surface.hpp"
#include "render/body_renderer.hpp"
#include "render/render_target.hpp"
#include "viewer/chain_view.hpp"
#include "viewer/draw_scene.hpp"

using namespace stripview;

namespace {

constexpr int kCullW = 240, kCullH = 160;

platform::Surface makeSurface() {
    platform::SurfaceOptions o;
    o.width = kCullW;
    o.height = kCullH;
    return platform::Surface::create(o);
}

DemoParams cullingDemo() {
    DemoParams p;
    p.links = 50;
    p.platesAcross = 2;
    p.frames = 2;
    return p;
}

ChainView smallView() {
    ChainView view;
    view.width = kCullW;
    view.height = kCullH;
    return view;
}

}  // namespace

TEST(Culling, CloseUpsLookTheSameWithCullingOnAndOff) {
    platform::Surface surface = makeSurface();
    const GlCaps caps = detectCaps(surface.procAddress());
    DemoChain demo(cullingDemo());
    FrameCache cache;
    ChainView view = smallView();
    view.zoom = 300;
    view.autoZoom = false;
    view.undeformedOverlay = true;  // a translucent layer too
    ChainFrame frame = chainFrame(demo, "demo", 0, view, cache, plateMeshes(demo.info(), "coarse"));
    RendererOptions on, noCull, neither;
    noCull.frustumCulling = neither.frustumCulling = false;
    neither.frontToBack = false;
    StripRenderer culling(caps, on), plain(caps, noCull), unordered(caps, neither);
    for (const SceneMesh& m : frame.scene.meshes) {
        culling.addMesh(m.mesh, m.l);
        plain.addMesh(m.mesh, m.l);
        unordered.addMesh(m.mesh, m.l);
    }
    RenderTarget target(caps, kCullW, kCullH, 1);
    const Camera fitted = sceneCamera(frame.scene);
    const double radius = sceneBounds(frame.scene).radius();
    auto draw = [&](StripRenderer& r, const Camera& c, DrawStats* stats) {
        target.bind();
        const DrawStats s = drawScene(r, frame.scene, c, DeformPath::Gpu);
        if (stats) *stats = s;
        return target.readPixels();
    };

    DrawStats whole;
    draw(culling, fitted, &whole);
    EXPECT_EQ(whole.culled, 0u) << "the fitted whole chain is all in view";

    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    size_t culled = 0, strips = 0;
    for (int i = 0; i < 16; ++i) {
        Orbit o = orbitFrom(fitted, radius);
        o.yaw += 6.3 * u(rng);
        o.pitch = -0.3 + 1.4 * u(rng);
        o.distance *= 0.05 + 0.3 * u(rng);  // close: much of the chain is off screen
        o.target += glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, 0) * radius;
        const Camera c = cameraFrom(o);
        DrawStats s;
        const Image a = draw(culling, c, &s), b = draw(plain, c, nullptr), u = draw(unordered, c, nullptr);
        EXPECT_EQ(compareImages(a, b, 0).differingPixels, 0) << "camera " << i << ": " << s.culled << " culled";
        EXPECT_LE(compareImages(a, u, 0).differingPixels, kCullW * kCullH / 2000) << "camera " << i << ": the order";
        culled += s.culled;
        strips += s.culled + s.strips;
    }
    std::printf("close-ups: %zu of %zu strips culled\n", culled, strips);
    EXPECT_GT(culled, strips / 3);
}

// The sides of plates and pins wholly turned away from the eye (a face, the walls of the long
// edges on one side; a pin's end) are not sent (RendererOptions::faceCulling): the same pixels
// as with every face sent and culled by GL, from cameras all round, above and below, close and
// far, at every level of detail, with the cut pulleys and the translucent undeformed overlay
// beside (drawn whole: a cut shows the inside, blending keeps the order); most plates of the
// deformed layer and most pins are drawn one-sided.
TEST(Culling, PlatesAndPinsDrawnWithoutTheSidesTurnedAwayLookTheSame) {
    platform::Surface surface = makeSurface();
    const GlCaps caps = detectCaps(surface.procAddress());
    DemoChain demo(cullingDemo());
    FrameCache cache;
    ChainView view = smallView();
    view.undeformedOverlay = true;
    const std::vector<Mesh> bodyMeshList = bodyMeshes(demo.info());
    ChainFrame frame =
        chainFrame(demo, "demo", 0, view, cache, plateMeshes(demo.info(), "default"), nullptr, &bodyMeshList);
    ASSERT_TRUE(frame.scene.layers.at(0).style.levelOfDetail);
    RendererOptions off;
    off.faceCulling = false;
    StripRenderer oneSided(caps), everyFace(caps, off);
    BodyRenderer oneSidedBodies(caps), everyFaceBodies(caps, off);
    addSceneMeshes(oneSided, frame.scene.meshes);
    addSceneMeshes(everyFace, frame.scene.meshes);
    for (const Mesh& m : bodyMeshList) {
        oneSidedBodies.addMesh(m);
        everyFaceBodies.addMesh(m);
    }
    RenderTarget target(caps, kCullW, kCullH, 1);
    const Camera fitted = sceneCamera(frame.scene);
    const double radius = sceneBounds(frame.scene).radius();
    auto draw = [&](StripRenderer& r, BodyRenderer& b, const Camera& c, DrawStats& stats) {
        target.bind();
        stats = drawScene(r, frame.scene, c, DeformPath::Gpu, SceneClear::Background, &b);
        return target.readPixels();
    };
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0, 1);
    size_t drawn = 0, leftOut = 0, coarser = 0, bodies = 0;
    for (int i = 0; i < 12; ++i) {
        Orbit o = orbitFrom(fitted, radius);
        o.yaw += 6.3 * u(rng);
        o.pitch = -1.4 + 2.8 * u(rng);
        o.distance *= i < 4 ? 1.0 : 0.1 + 0.5 * u(rng);
        const Camera c = cameraFrom(o);
        DrawStats a, b;
        const Image withOut = draw(oneSided, oneSidedBodies, c, a), with = draw(everyFace, everyFaceBodies, c, b);
        EXPECT_EQ(compareImages(withOut, with, 0).differingPixels, 0) << "camera " << i << ": " << a.oneSided
                                                                        << " one-sided";
        EXPECT_EQ(b.oneSided, 0u);
        EXPECT_LT(a.vertices, b.vertices);
        drawn += a.strips;
        bodies += a.bodies;
        leftOut += a.oneSided;
        coarser += a.coarser;
    }
    std::printf("one-sided: %zu of %zu strips and %zu bodies drawn (%zu strips at a coarser level)\n", leftOut,
                drawn, bodies, coarser);
    EXPECT_GT(leftOut, drawn / 4 + bodies / 4);  // half the strips drawn are the overlay's; the pulleys
    EXPECT_GT(coarser, 0u);
}

// Back faces of the closed, opaque plates are culled (chainFrame's deformed layer): the picture
// loses only what antialiasing at silhouettes took from the hidden inside.
TEST(Culling, BackFaceCullingOfTheOpaquePlatesKeepsThePicture) {
    platform::Surface surface = makeSurface();
    const GlCaps caps = detectCaps(surface.procAddress());
    DemoChain demo(cullingDemo());
    FrameCache cache;
    ChainView view = smallView();
    for (size_t focus : {size_t(0), size_t(8)}) {
        view.focusFirst = 40;
        view.focusCount = focus;
        ChainFrame frame = chainFrame(demo, "demo", 0, view, cache, plateMeshes(demo.info(), "coarse"));
        ASSERT_TRUE(frame.scene.layers.at(0).style.cullBackFaces);
        StripRenderer r(caps);
        for (const SceneMesh& m : frame.scene.meshes) r.addMesh(m.mesh, m.l);
        RenderTarget target(caps, kCullW, kCullH, 4);
        const Camera c = sceneCamera(frame.scene);
        target.bind();
        const DrawStats culled = drawScene(r, frame.scene, c, DeformPath::Gpu);
        const Image a = target.readPixels();
        frame.scene.layers[0].style.cullBackFaces = false;
        target.bind();
        drawScene(r, frame.scene, c, DeformPath::Gpu);
        const Image b = target.readPixels();
        const ImageDiff d = compareImages(a, b, 24);
        EXPECT_LE(d.differingPixels, kCullW * kCullH / 1000) << (focus ? "close-up" : "whole chain");
        EXPECT_GT(culled.strips, 0u);
    }
}

// The cut pulleys (the default) from cameras all round, above and below the chain: leaving out
// what lies wholly beyond the cut changes no pixel, and leaves out some of the sheaves.
TEST(Culling, CutPulleysLookTheSameWithTheirCutAwayPartsLeftOut) {
    platform::Surface surface = makeSurface();
    const GlCaps caps = detectCaps(surface.procAddress());
    DemoChain demo(cullingDemo());
    FrameCache cache;
    ChainView view = smallView();
    ASSERT_EQ(view.pulleys, PulleyDisplay::Cut);
    const std::vector<Mesh> bodyMeshList = bodyMeshes(demo.info());
    ChainFrame frame =
        chainFrame(demo, "demo", 0, view, cache, plateMeshes(demo.info(), "coarse"), nullptr, &bodyMeshList);
    RendererOptions noCull;
    noCull.frustumCulling = false;
    StripRenderer strips(caps);
    BodyRenderer culling(caps), plain(caps, noCull);
    for (const SceneMesh& m : frame.scene.meshes) strips.addMesh(m.mesh, m.l);
    for (const Mesh& m : bodyMeshList) {
        culling.addMesh(m);
        plain.addMesh(m);
    }
    RenderTarget target(caps, kCullW, kCullH, 1);
    const Camera fitted = sceneCamera(frame.scene);
    const double radius = sceneBounds(frame.scene).radius();
    auto draw = [&](BodyRenderer& b, const Camera& c, DrawStats& stats) {
        target.bind();
        stats = drawScene(strips, frame.scene, c, DeformPath::Gpu, SceneClear::Background, &b);
        return target.readPixels();
    };
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0, 1);
    size_t fewer = 0;
    for (int i = 0; i < 12; ++i) {
        Orbit o = orbitFrom(fitted, radius);
        o.yaw += 6.3 * u(rng);
        o.pitch = -1.4 + 2.8 * u(rng);  // from below the chain too: the other sheaves are kept
        o.distance *= 0.4 + 0.8 * u(rng);
        const Camera c = cameraFrom(o);
        DrawStats cut, whole;
        const Image a = draw(culling, c, cut), b = draw(plain, c, whole);
        EXPECT_EQ(compareImages(a, b, 0).differingPixels, 0) << "camera " << i;
        target.bind();
        drawScene(strips, frame.scene, c, DeformPath::Gpu, SceneClear::Background, nullptr);
        EXPECT_GT(compareImages(a, target.readPixels(), 0).differingPixels, kCullW * kCullH / 50)
            << "camera " << i << ": the pulleys are in the picture";
        EXPECT_EQ(cut.strips, whole.strips);
        EXPECT_LE(cut.vertices, whole.vertices);
        fewer += cut.vertices < whole.vertices;
    }
    EXPECT_EQ(fewer, 12u) << "every camera sees a cut, and the sheaves beyond it lose their discs";
}

// The frame prepared once (core/prepared_strips.hpp, viewer/scene.hpp prepareScene): drawScene
// reads it for culling, the level of detail, packing and the CPU deform, so a draw of a
// prepared scene calls prepareStrip for no plate and gives the same pixels as a draw that
// prepares its own; frames that are not the states' are what gets drawn.
TEST(Culling, APreparedFrameDrawsTheSamePictureAndPreparesNothing) {
    platform::Surface surface = makeSurface();
    const GlCaps caps = detectCaps(surface.procAddress());
    DemoChain demo(cullingDemo());
    FrameCache cache;
    ChainView view = smallView();
    view.undeformedOverlay = true;  // a second layer, translucent
    for (DeformPath path : {DeformPath::Gpu, DeformPath::Cpu}) {
        const char* name = path == DeformPath::Gpu ? "GPU path" : "CPU path";
        ChainFrame frame = chainFrame(demo, "demo", 0, view, cache, plateMeshes(demo.info(), "coarse"));
        frame.scene.highlights = {7};
        ASSERT_EQ(frame.scene.layers.size(), 2u);
        StripRenderer r(caps);
        addSceneMeshes(r, frame.scene.meshes);
        RenderTarget target(caps, kCullW, kCullH, 1);
        const Camera c = sceneCamera(frame.scene);
        target.bind();
        ASSERT_FALSE(scenePrepared(frame.scene));
        const unsigned long long own = prepareStripCalls();
        drawScene(r, frame.scene, c, path);
        EXPECT_GT(prepareStripCalls() - own, 0u) << name << ": a scene not prepared prepares its own";
        const Image a = target.readPixels();

        prepareScene(frame.scene);
        ASSERT_TRUE(scenePrepared(frame.scene));
        r.forgetLevels();
        target.bind();
        const unsigned long long before = prepareStripCalls();
        const DrawStats s = drawScene(r, frame.scene, c, path);
        EXPECT_EQ(prepareStripCalls(), before) << name << ": the draws read the prepared frame";
        const Image b = target.readPixels();
        EXPECT_GT(s.strips, 0u);
        EXPECT_EQ(compareImages(a, b, 0).differingPixels, 0) << name;

        // Prepared frames moved aside are drawn where they say, not where the states are.
        for (PreparedStrips& p : frame.scene.prepared)
            for (StripFrame<double>& f : p.frames) f.M += glm::dvec3(0.02, 0, 0);
        r.forgetLevels();
        target.bind();
        drawScene(r, frame.scene, c, path);
        EXPECT_GT(compareImages(a, target.readPixels(), 0).differingPixels, 100) << name;

        // A prepared frame of another zoom is refused, not drawn.
        LayerStyle other = frame.scene.layers[0].style;
        other.zoom *= 2;
        EXPECT_THROW(r.draw(frame.scene.strips, frame.scene.prepared[0], other, frame.scene.field,
                            sceneView(frame.scene, c), path),
                     std::invalid_argument);
    }
}
