// The renderer as a guest in a GL frame it does not own (an embedding program's context):
// it checks GL errors only when asked (gl_caps.hpp: glChecks), puts back every piece of state
// it changes (strip_renderer.hpp lists them) and clears nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <optional>
#include <vector>

#include "viewer/compare.hpp"
#include "viewer/draw_scene.hpp"
#include "viewer/scene.hpp"
#include "platform/surface.hpp"
#include "render/gl_caps.hpp"
#include "render/image_overlay.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"
#include "shaders/embedded_shaders.hpp"

using namespace stripview;

namespace {

// Every GL test in this binary draws with the per-draw checks on, and so do the stripview
// processes the CLI tests start (they inherit the environment).
const bool kChecksOn = [] {
    setGlChecks(true);
    setenv("STRIPVIEW_GL_CHECKS", "1", 1);
    return true;
}();

// Two bent strips side by side in a 64 x 48 picture, opaque, field colours.
Scene smallScene() {
    Json doc = Json::parse(R"({"mesh": {"kind": "box", "l": 1, "end": 0.2, "width": 0.25, "thickness": 0.04,
                               "segments": 16},
                               "strips": [{"A": [-0.5, 0, 0], "B": [0.5, 0, 0], "phi0": 0, "phi1": 0.3,
                                           "du0": 0.1, "du1": 0},
                                          {"A": [-0.5, 0.6, 0], "B": [0.5, 0.6, 0.1], "phi0": -0.2, "phi1": 0,
                                           "du0": 0, "du1": 0}],
                               "field": {"colormap": "coolwarm", "range": [0, 1]},
                               "camera": {"direction": [0.3, -1, 1.2]}, "width": 64, "height": 48})");
    return parseScene(doc, "guest");
}

class Guest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(kChecksOn && glChecks());
        platform::SurfaceOptions o;
        context.emplace(platform::Surface::create(o));
        caps = detectCaps(context->procAddress());
        scene = smallScene();
        renderer.emplace(caps);
        for (const SceneMesh& m : scene.meshes) renderer->addMesh(m.mesh, m.l);
        target.emplace(caps, scene.width, scene.height, 1);
        target->bind();
    }
    void TearDown() override { setGlChecks(true); }

    std::optional<platform::Surface> context;
    GlCaps caps;
    Scene scene;
    std::optional<StripRenderer> renderer;
    std::optional<RenderTarget> target;
};

}  // namespace

// With the checks off a draw never calls glGetError: an error flag the host left pending is
// still there for the host afterwards. With them on, the draw reports it.
TEST_F(Guest, DrawsLeaveTheHostsErrorFlagsUnlessChecking) {
    const ViewParams view = sceneView(scene, sceneCamera(scene));
    setGlChecks(false);
    glBindBuffer(0x1234, 0);  // GL_INVALID_ENUM, the host's
    renderer->draw(scene.strips, scene.layers.front().style, scene.field, view);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    setGlChecks(true);
    glBindBuffer(0x1234, 0);
    try {
        renderer->draw(scene.strips, scene.layers.front().style, scene.field, view);
        ADD_FAILURE() << "no GlError";
    } catch (const GlError& e) {
        EXPECT_EQ(std::string(e.what()), "draw strips: GL_INVALID_ENUM");
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

namespace {

// A host's GL state, as unlike the renderer's own and GL's defaults as ES 2 allows.
struct HostState {
    Program program;
    Buffer vertices, indices;
    Texture unit0, unit3;
    bool divisors = false;
};

constexpr GLenum kBlend[4] = {GL_CONSTANT_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_DST_COLOR};

void setHostState(HostState& h, const GlCaps& caps) {
    h.program = Program::link(shaders::test_solid_vert, shaders::test_solid_frag, {{"a_position", 0}});
    const std::vector<uint8_t> zeros(1 << 16, 0);
    h.indices = Buffer::create();
    h.indices.upload(GL_ELEMENT_ARRAY_BUFFER, zeros.data(), zeros.size(), GL_STATIC_DRAW);
    h.vertices = Buffer::create();
    h.vertices.upload(GL_ARRAY_BUFFER, zeros.data(), zeros.size(), GL_STATIC_DRAW);
    h.unit0 = Texture::create();
    h.unit3 = Texture::create();
    glActiveTexture(GL_TEXTURE0);
    h.unit0.bind();
    glActiveTexture(GL_TEXTURE3);
    h.unit3.bind();

    glEnable(GL_BLEND);
    glBlendFuncSeparate(kBlend[0], kBlend[1], kBlend[2], kBlend[3]);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT_AND_BACK);
    glFrontFace(GL_CW);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.5f, 3.0f);
    h.program.use();
    // Attributes 0-4 are the renderer's locations, 5 is beyond them: enabled, disabled, odd
    // formats, offsets into the host's buffer.
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, reinterpret_cast<const void*>(4));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(2, 2, GL_UNSIGNED_BYTE, GL_TRUE, 0, reinterpret_cast<const void*>(8));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(3, 1, GL_SHORT, GL_FALSE, 6, reinterpret_cast<const void*>(16));
    glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(4);
    glVertexAttribPointer(5, 2, GL_FLOAT, GL_FALSE, 8, nullptr);
    glEnableVertexAttribArray(5);
    h.divisors = caps.vertexAttribDivisor != nullptr;
    if (h.divisors) {
        caps.vertexAttribDivisor(3, 2);  // the renderer's slot: 1 while it draws instanced
        caps.vertexAttribDivisor(1, 3);
    }
    checkGl("host state");
}

GLint integer(GLenum name) {
    GLint v = -1;
    glGetIntegerv(name, &v);
    return v;
}

GLint attrib(GLuint index, GLenum name) {
    GLint v = -1;
    glGetVertexAttribiv(index, name, &v);
    return v;
}

// Reads every piece back with glGet* (not with GlStateBackup) and compares with setHostState.
void expectHostState(const HostState& h) {
    EXPECT_TRUE(glIsEnabled(GL_BLEND));
    EXPECT_EQ(integer(GL_BLEND_SRC_RGB), GLint(kBlend[0]));
    EXPECT_EQ(integer(GL_BLEND_DST_RGB), GLint(kBlend[1]));
    EXPECT_EQ(integer(GL_BLEND_SRC_ALPHA), GLint(kBlend[2]));
    EXPECT_EQ(integer(GL_BLEND_DST_ALPHA), GLint(kBlend[3]));
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_EQ(integer(GL_DEPTH_FUNC), GL_GEQUAL);
    GLboolean mask = GL_TRUE;
    glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    EXPECT_EQ(mask, GL_FALSE);
    EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
    EXPECT_EQ(integer(GL_CULL_FACE_MODE), GL_FRONT_AND_BACK);
    EXPECT_EQ(integer(GL_FRONT_FACE), GL_CW);
    EXPECT_TRUE(glIsEnabled(GL_POLYGON_OFFSET_FILL));
    GLfloat factor = 0, units = 0;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    EXPECT_EQ(factor, 2.5f);
    EXPECT_EQ(units, 3.0f);
    EXPECT_EQ(integer(GL_CURRENT_PROGRAM), GLint(h.program.id()));
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), GLint(h.vertices.id()));
    EXPECT_EQ(integer(GL_ELEMENT_ARRAY_BUFFER_BINDING), GLint(h.indices.id()));
    EXPECT_EQ(integer(GL_ACTIVE_TEXTURE), GL_TEXTURE3);
    EXPECT_EQ(integer(GL_TEXTURE_BINDING_2D), GLint(h.unit3.id()));
    glActiveTexture(GL_TEXTURE0);
    EXPECT_EQ(integer(GL_TEXTURE_BINDING_2D), GLint(h.unit0.id()));
    glActiveTexture(GL_TEXTURE3);

    const GLint buffer = GLint(h.vertices.id());
    struct Expected {
        GLint enabled, size, type, normalized, stride, buffer;
        uintptr_t offset;
    };
    const Expected expected[6] = {
        {1, 3, GL_FLOAT, 0, 12, buffer, 4},        {0, 4, GL_FLOAT, 0, 0, 0, 0},
        {1, 2, GL_UNSIGNED_BYTE, 1, 0, buffer, 8}, {0, 1, GL_SHORT, 0, 6, buffer, 16},
        {1, 4, GL_FLOAT, 0, 0, buffer, 0},         {1, 2, GL_FLOAT, 0, 8, buffer, 0},
    };
    for (GLuint i = 0; i < 6; ++i) {
        SCOPED_TRACE("attribute " + std::to_string(i));
        const Expected& e = expected[i];
        EXPECT_EQ(attrib(i, GL_VERTEX_ATTRIB_ARRAY_ENABLED), e.enabled);
        EXPECT_EQ(attrib(i, GL_VERTEX_ATTRIB_ARRAY_SIZE), e.size);
        EXPECT_EQ(attrib(i, GL_VERTEX_ATTRIB_ARRAY_TYPE), e.type);
        EXPECT_EQ(attrib(i, GL_VERTEX_ATTRIB_ARRAY_NORMALIZED), e.normalized);
        EXPECT_EQ(attrib(i, GL_VERTEX_ATTRIB_ARRAY_STRIDE), e.stride);
        EXPECT_EQ(attrib(i, GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING), e.buffer);
        void* pointer = nullptr;
        glGetVertexAttribPointerv(i, GL_VERTEX_ATTRIB_ARRAY_POINTER, &pointer);
        EXPECT_EQ(reinterpret_cast<uintptr_t>(pointer), e.offset);
        if (h.divisors) {
            EXPECT_EQ(attrib(i, GL_VERTEX_ATTRIB_ARRAY_DIVISOR), i == 3 ? 2 : i == 1 ? 3 : 0);
        }
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace

// Every entry point that touches GL, on the instanced path where the context has it and on the
// replicated one, GPU and CPU deform, opaque and translucent with field colours: each leaves
// the host's state exactly as the host set it.
TEST_F(Guest, EveryCallPutsTheHostsStateBack) {
    const ViewParams view = sceneView(scene, sceneCamera(scene));
    LayerStyle opaque = scene.layers.front().style;
    ASSERT_TRUE(opaque.fieldColors);
    LayerStyle overlay = opaque;
    overlay.color.a = 0.35f;
    overlay.fieldColors = false;
    RendererOptions replicated;
    replicated.forceReplicated = true;
    StripRenderer other(caps, replicated);
    other.addMesh(scene.meshes.front().mesh, scene.meshes.front().l);
    std::cout << "[guest] " << renderer->describe() << "; " << other.describe() << "\n";

    HostState host;
    setHostState(host, caps);
    expectHostState(host);
    for (StripRenderer* r : {&*renderer, &other}) {
        SCOPED_TRACE(r->instanced() ? "instanced" : "replicated");
        const struct {
            const char* name;
            std::function<void()> call;
        } calls[] = {
            {"draw opaque (gpu, field colours)", [&] { r->draw(scene.strips, opaque, scene.field, view); }},
            {"draw translucent (gpu)", [&] { r->draw(scene.strips, overlay, scene.field, view); }},
            {"draw opaque (cpu, field colours)",
             [&] { r->draw(scene.strips, opaque, scene.field, view, DeformPath::Cpu); }},
            {"draw translucent (cpu)", [&] { r->draw(scene.strips, overlay, scene.field, view, DeformPath::Cpu); }},
            {"drawPickIds", [&] { r->drawPickIds(scene.strips, opaque, view); }},
            {"bakeStatic + drawStatic",
             [&] {
                 const StaticStrips snap = r->bakeStatic(scene.strips, opaque, view);
                 expectHostState(host);
                 r->drawStatic(snap, opaque, scene.field, view);
             }},
            {"addMesh", [&] { r->addMesh(scene.meshes.front().mesh, 2.0); }},
        };
        for (const auto& c : calls) {
            SCOPED_TRACE(c.name);
            c.call();
            expectHostState(host);
        }
    }
}

// Without clearing, what the host drew stays wherever no plate covers it, and the host's depth
// buffer hides the strips behind what it holds; with a Background clear the picture is the
// scene's own, and the host's clear colour is left as it was.
TEST_F(Guest, ClearingIsTheCallersChoice) {
    const Camera camera = sceneCamera(scene);
    glClearColor(1, 0, 1, 1);
    drawScene(*renderer, scene, camera, DeformPath::Gpu);  // SceneClear::Background
    GLfloat clearColor[4] = {0, 0, 0, 0};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clearColor);
    EXPECT_EQ(clearColor[0], 1.0f);
    EXPECT_EQ(clearColor[1], 0.0f);
    const Image own = target->readPixels();

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);  // the host's magenta
    drawScene(*renderer, scene, camera, DeformPath::Gpu, SceneClear::None);
    const Image guest = target->readPixels();
    int background = 0, covered = 0, wrong = 0;
    for (size_t i = 0; i < own.rgba.size(); i += 4) {
        const uint8_t* o = &own.rgba[i];
        const uint8_t* g = &guest.rgba[i];
        const bool isBackground = o[0] == 255 && o[1] == 255 && o[2] == 255 && o[3] == 255;
        (isBackground ? background : covered) += 1;
        const bool ok = isBackground ? (g[0] == 255 && g[1] == 0 && g[2] == 255)
                                     : std::equal(o, o + 4, g);
        wrong += ok ? 0 : 1;
    }
    std::cout << "[guest] " << covered << " pixels covered, " << background << " background\n";
    EXPECT_GT(covered, 100);
    EXPECT_GT(background, 100);
    EXPECT_EQ(wrong, 0);

    glClearDepthf(0);  // the host's nearest depth everywhere: nothing of ours may show
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearDepthf(1);
    drawScene(*renderer, scene, camera, DeformPath::Gpu, SceneClear::None);
    const Image hidden = target->readPixels();
    int notMagenta = 0;
    for (size_t i = 0; i < hidden.rgba.size(); i += 4)
        notMagenta += hidden.rgba[i] == 255 && hidden.rgba[i + 1] == 0 && hidden.rgba[i + 2] == 255 ? 0 : 1;
    EXPECT_EQ(notMagenta, 0);
}

// The chain map overlay's picture over someone else's frame (render/image_overlay.hpp): its
// upload and its draw leave the host's state as the host set it.
TEST_F(Guest, TheImageOverlayPutsTheHostsStateBack) {
    HostState host;
    setHostState(host, caps);
    ImageOverlay overlay(caps);
    expectHostState(host);
    overlay.setImage(makeImage(32, 24, 200, 40, 40));
    expectHostState(host);
    overlay.draw({4, 4, 32, 24}, scene.width, scene.height, {{{4, 10, 32, 2}, {1, 0, 1, 1}}});
    expectHostState(host);
}

// render --compare-layout overlay: B's ghost (viewer/compare.hpp) blends over A with A's
// camera. Where B is A, the picture is the ghost drawn alone over the background plus
// (1 - alpha) of what A adds to it: the blend equation, per pixel. Moved aside, B shows where A
// is not and A where B is not. The host's state is put back.
TEST_F(Guest, AnOverlayBlendsTheGhostOverTheRunAndPutsTheStateBack) {
    const Camera camera = sceneCamera(scene);
    auto picture = [&](const Scene& s) {
        drawScene(*renderer, s, camera, DeformPath::Gpu);
        return target->readPixels();
    };
    auto overlaid = [&](const Scene& ghost) {
        drawOverlay(*renderer, nullptr, scene, ghost, camera, DeformPath::Gpu);
        return target->readPixels();
    };
    const float keep = 1.0f - kGhostColour.a;
    const Scene same = overlayScene(scene, scene);
    const Image a = picture(scene), ghost = picture(same), both = overlaid(same);
    int covered = 0, offBlend = 0, notA = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        const bool background = a.rgba[i] == 255 && a.rgba[i + 1] == 255 && a.rgba[i + 2] == 255;
        if (background) continue;
        ++covered;
        for (int c = 0; c < 3; ++c) {
            const float want = ghost.rgba[i + c] + keep * (float(a.rgba[i + c]) - 255.0f);
            offBlend += std::abs(float(both.rgba[i + c]) - want) > 3.0f ? 1 : 0;
            notA += std::abs(int(both.rgba[i + c]) - int(a.rgba[i + c])) > 12 ? 1 : 0;
        }
    }
    std::cout << "[guest] overlay: " << covered << " pixels covered\n";
    EXPECT_GT(covered, 100);
    EXPECT_EQ(offBlend, 0);
    EXPECT_GT(notA, covered);  // the ghost tints A visibly

    Scene aside = scene;
    for (StripState& s : aside.strips.states) s.A.x += 0.4, s.B.x += 0.4;
    const Scene moved = overlayScene(scene, aside);
    const Image ghostAlone = picture(moved), shifted = overlaid(moved);
    int onlyA = 0, onlyB = 0, wrong = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        const auto isBackground = [&](const Image& im) {
            return im.rgba[i] == 255 && im.rgba[i + 1] == 255 && im.rgba[i + 2] == 255;
        };
        const bool inA = !isBackground(a), inB = !isBackground(ghostAlone);
        if (inA == inB) continue;
        const Image& want = inA ? a : ghostAlone;
        (inA ? onlyA : onlyB) += 1;
        wrong += std::equal(&want.rgba[i], &want.rgba[i] + 3, &shifted.rgba[i]) ? 0 : 1;
    }
    EXPECT_GT(onlyA, 50);
    EXPECT_GT(onlyB, 50);
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(compareImages(shifted, a, 12).differingPixels, 50);
    EXPECT_GT(compareImages(shifted, ghostAlone, 12).differingPixels, 50);

    HostState host;
    setHostState(host, caps);
    drawOverlay(*renderer, nullptr, scene, moved, sceneCamera(scene), DeformPath::Gpu, SceneClear::None);
    expectHostState(host);
}

// The viewer's own antialiasing puts an offscreen frame on the host's framebuffer (MSAA:
// two blits; supersampled: a downsampling quad): the host's state but the framebuffer and
// viewport, which are the target's, is as it was, the scissor test included.
TEST_F(Guest, PresentingAnAntialiasedTargetPutsTheHostsStateBack) {
    GlCaps supersampled = caps;
    supersampled.msaa = false;  // RenderTarget's ES 2 path in any context
    for (const GlCaps* c : {&caps, &supersampled}) {
        RenderTarget offscreen(*c, scene.width, scene.height, 4);
        ImageOverlay overlay(caps);
        offscreen.bind();
        glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        HostState host;
        setHostState(host, caps);
        glEnable(GL_SCISSOR_TEST);
        presentTarget(offscreen, overlay, target->framebuffer());
        EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
        glDisable(GL_SCISSOR_TEST);
        expectHostState(host);
        GLint bound = -1;
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
        EXPECT_EQ(GLuint(bound), target->framebuffer());
        const Image shown = target->readPixels();
        const uint8_t* p = pixelAt(shown, scene.width / 2, scene.height / 2);
        EXPECT_NEAR(p[0], 51, 1) << (c->msaa ? "MSAA" : "supersampled");
        EXPECT_NEAR(p[2], 153, 1) << (c->msaa ? "MSAA" : "supersampled");
        checkGl("presentTarget");
    }
}

// In a context its front end owns (RendererOptions::ownsContext) the renderer reads the state
// at its first draw only and puts that back after every one: a change behind its back is
// overwritten, which a guest would keep (so the test tells reading once from reading always).
// The picture is the guest's; drawScene leaves the background as the clear colour.
TEST_F(Guest, AnOwnedContextIsReadOnceAndPutBackAsAtTheFirstDraw) {
    const Camera camera = sceneCamera(scene);
    drawScene(*renderer, scene, camera, DeformPath::Gpu);
    const Image guestPicture = target->readPixels();
    {
        RendererOptions o;
        o.ownsContext = true;
        StripRenderer own(caps, o);
        for (const SceneMesh& m : scene.meshes) own.addMesh(m.mesh, m.l);
        glClearColor(1, 0, 1, 1);
        drawScene(own, scene, camera, DeformPath::Gpu);
        drawScene(own, scene, camera, DeformPath::Gpu);  // from the state it put back
        EXPECT_EQ(target->readPixels().rgba, guestPicture.rgba);
        GLfloat clear[4] = {0, 0, 0, 0};
        glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
        EXPECT_EQ(clear[1], scene.background.g);  // not put back: not read
    }

    HostState host;
    setHostState(host, caps);
    RendererOptions owned;
    owned.ownsContext = true;
    StripRenderer r(caps, owned);
    for (const SceneMesh& m : scene.meshes) r.addMesh(m.mesh, m.l);
    ImageOverlay overlay(caps, true);
    overlay.setImage(makeImage(8, 6, 200, 40, 40));  // its first backup: reads the host's state
    const ViewParams view = sceneView(scene, camera);
    const LayerStyle opaque = scene.layers.front().style;
    const struct {
        const char* name;
        std::function<void()> call;
    } calls[] = {
        {"draw", [&] { r.draw(scene.strips, opaque, scene.field, view); }},
        {"drawPickIds", [&] { r.drawPickIds(scene.strips, opaque, view); }},
        {"overlay", [&] { overlay.draw({4, 4, 8, 6}, scene.width, scene.height); }},
    };
    for (const auto& c : calls) {
        SCOPED_TRACE(c.name);
        c.call();  // the first reads the host's state
        expectHostState(host);
        glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);  // behind the renderer's back
        glPolygonOffset(7.0f, 7.0f);
        glDisableVertexAttribArray(0);
        c.call();  // puts back what it read first
        expectHostState(host);
    }

    StripRenderer guest(caps);
    for (const SceneMesh& m : scene.meshes) guest.addMesh(m.mesh, m.l);
    guest.draw(scene.strips, opaque, scene.field, view);
    glPolygonOffset(7.0f, 7.0f);
    guest.draw(scene.strips, opaque, scene.field, view);
    GLfloat units = 0;
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    EXPECT_EQ(units, 7.0f);  // a guest keeps the host's latest state
}
