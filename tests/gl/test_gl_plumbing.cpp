// The GL plumbing on Mesa llvmpipe through headless EGL: context, caps, GL objects, render
// targets. ctest runs this twice: the default context (ES 3.2 on Mesa) and
// MESA_GLES_VERSION_OVERRIDE=2.0 (a true ES 2.0 context); the tests that differ between the
// two ask es2Override().
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>

#include "platform/egl_common.hpp"
#include "platform/surface.hpp"
#include "render/gl.hpp"
#include "render/gl_caps.hpp"
#include "render/gl_objects.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"
#include "shaders/embedded_shaders.hpp"
#include "support/gl_context.hpp"

using namespace stripview;
using stripview::test::headlessContext;

namespace {

bool es2Override() {
    const char* v = std::getenv("MESA_GLES_VERSION_OVERRIDE");
    return v && std::strcmp(v, "2.0") == 0;
}

class Gl : public ::testing::Test {
protected:
    void SetUp() override {
        context.emplace(headlessContext());
        caps = detectCaps(context->procAddress());
    }
    std::optional<platform::Surface> context;
    GlCaps caps;
};

Program solidProgram() {
    return Program::link(shaders::test_solid_vert, shaders::test_solid_frag, {{"a_position", 0}});
}

// One triangle in clip space, u_color = rgba.
void drawTriangle(const Program& p, const float (&xy)[6], float r, float g, float b, float a) {
    Buffer vbo = Buffer::create();
    vbo.upload(GL_ARRAY_BUFFER, xy, sizeof xy, GL_STATIC_DRAW);
    p.use();
    glUniform4f(p.requireUniform("u_color"), r, g, b, a);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    checkGl("draw triangle");
}

const float kFullScreen[6] = {-1, -1, 3, -1, -1, 3};
const float kSlanted[6] = {-0.9f, -0.8f, 0.85f, -0.55f, -0.3f, 0.9f};

std::string glErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const GlError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}

}  // namespace

// --- context -----------------------------------------------------------------------------

TEST(Context, CreatesAndDescribes) {
    platform::Surface ctx = headlessContext(32, 16);
    EXPECT_EQ(ctx.width(), 32);
    EXPECT_EQ(ctx.height(), 16);
    EXPECT_EQ(ctx.framebuffer(), 0u);
    EXPECT_EQ(ctx.backend(), platform::Backend::Headless);
    EXPECT_TRUE(ctx.offscreen());
    ctx.present();  // headless: no-ops that must not throw
    ctx.setTitle("ignored");
    EXPECT_TRUE(ctx.pollEvents().empty());
    const std::string d = ctx.describe();
    std::cout << "[context] " << d << "\n";
    EXPECT_TRUE(contains(d, "EGL ")) << d;
    EXPECT_TRUE(contains(d, "config R8G8B8A8 D24")) << d;
    EXPECT_TRUE(contains(d, "GL_VERSION OpenGL ES ")) << d;
    EXPECT_TRUE(contains(d, "GL_RENDERER ")) << d;
    if (es2Override()) {
        EXPECT_TRUE(contains(d, "GL_VERSION OpenGL ES 2.0")) << d;
    }
    EXPECT_NE(ctx.procAddress()("glVertexAttribPointer"), nullptr);
}

TEST(Context, RejectsABadSize) {
    platform::SurfaceOptions o;
    o.width = 0;
    EXPECT_THROW(platform::Surface::create(o), platform::PlatformError);
}

TEST(Context, MovedFromThrowsAndMovedToWorks) {
    platform::Surface a = headlessContext();
    platform::Surface b = std::move(a);
    EXPECT_THROW(a.makeCurrent(), platform::PlatformError);  // NOLINT(bugprone-use-after-move)
    b.makeCurrent();
    EXPECT_EQ(b.width(), 64);
}

// Mesa returns one EGLDisplay per platform: destroying one Context must not terminate the
// display under the other.
TEST(Context, TwoContextsCoexist) {
    std::optional<platform::Surface> first(headlessContext());
    platform::Surface second = headlessContext();
    first.reset();
    second.makeCurrent();
    const GlCaps caps = detectCaps(second.procAddress());
    RenderTarget rt(caps, 4, 4, 1);
    rt.bind();
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const Image img = rt.readPixels();
    EXPECT_EQ(pixelAt(img, 2, 2)[0], 255);
}

TEST(Context, BackendsNotBuiltSayWhich) {
    platform::SurfaceOptions o;
    o.backend = platform::Backend::Emscripten;
    try {
        platform::Surface::create(o);
        ADD_FAILURE() << "no PlatformError";
    } catch (const platform::PlatformError& e) {
        EXPECT_TRUE(contains(e.what(), "browser")) << e.what();
    }
    EXPECT_STREQ(platform::backendName(platform::Backend::Wayland), "wayland");
    EXPECT_STREQ(platform::backendName(platform::Backend::Headless), "headless");
}

// The one EGL layer every native backend uses (platform/egl_common.hpp).
TEST(Egl, ChoosesExactlyRgba8888WithDepth24) {
    platform::Egl egl;
    std::string why;
    ASSERT_TRUE(egl.tryInitialize(platform::platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY), &why))
        << why;
    auto attrib = [&](EGLConfig c, EGLint name) {
        EGLint v = -1;
        eglGetConfigAttrib(egl.display, c, name, &v);
        return v;
    };
    // Mesa lists 10/10/10/2 (and, without sizes asked, RGB565) before 8/8/8/8: the first
    // answer of a plain eglChooseConfig is not what the backends want.
    const EGLint loose[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig first = nullptr;
    EGLint count = 0;
    ASSERT_TRUE(eglChooseConfig(egl.display, loose, &first, 1, &count));
    ASSERT_EQ(count, 1);
    std::cout << "[egl] eglChooseConfig's first: R" << attrib(first, EGL_RED_SIZE) << "G" << attrib(first, EGL_GREEN_SIZE)
              << "B" << attrib(first, EGL_BLUE_SIZE) << "A" << attrib(first, EGL_ALPHA_SIZE) << " D"
              << attrib(first, EGL_DEPTH_SIZE) << "\n";

    const EGLConfig c = platform::chooseConfig(egl.display, {EGL_PBUFFER_BIT});
    ASSERT_NE(c, nullptr);
    for (EGLint name : {EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE}) EXPECT_EQ(attrib(c, name), 8);
    EXPECT_GE(attrib(c, EGL_DEPTH_SIZE), 24);
    const EGLConfig opaque = platform::chooseConfig(egl.display, {EGL_PBUFFER_BIT, 0});
    if (opaque) {
        EXPECT_EQ(attrib(opaque, EGL_ALPHA_SIZE), 0);
    }
    EXPECT_EQ(platform::chooseConfig(egl.display, {EGL_PBUFFER_BIT, 8, 0x7fffffff}), nullptr);  // no such visual

    egl.createContext({EGL_PBUFFER_BIT}, "test");
    egl.createPbuffer("test");
    egl.makeCurrent("test");
    const std::string d = egl.describe("surfaceless");
    EXPECT_TRUE(contains(d, "platform surfaceless, config R8G8B8A8 D")) << d;
    EXPECT_TRUE(contains(d, "GL_VERSION OpenGL ES ")) << d;
    egl.reset();
    EXPECT_EQ(egl.display, EGL_NO_DISPLAY);
    EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
}

TEST(Egl, ErrorsAreNamed) {
    EXPECT_STREQ(platform::eglErrorName(EGL_BAD_MATCH), "EGL_BAD_MATCH");
    EXPECT_STREQ(platform::eglErrorName(EGL_BAD_NATIVE_WINDOW), "EGL_BAD_NATIVE_WINDOW");
    EXPECT_STREQ(platform::eglErrorName(0x1234), "unknown EGL error");
    eglMakeCurrent(EGL_NO_DISPLAY, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);  // sets EGL_BAD_DISPLAY
    eglInitialize(EGL_NO_DISPLAY, nullptr, nullptr);
    EXPECT_EQ(platform::eglFailure("eglInitialize"), "eglInitialize failed: EGL_BAD_DISPLAY (0x3008)");
    platform::Egl egl;
    try {
        egl.initialize(EGL_NO_DISPLAY, "x11", "; try headless");
        ADD_FAILURE() << "no PlatformError";
    } catch (const platform::PlatformError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("x11: ", 0), 0u) << e.what();
        EXPECT_TRUE(contains(e.what(), "; try headless")) << e.what();
    }
    EXPECT_TRUE(platform::hasEglExtension("EGL_A EGL_B_c", "EGL_B_c"));
    EXPECT_FALSE(platform::hasEglExtension("EGL_A EGL_B_c", "EGL_B"));
    EXPECT_FALSE(platform::hasEglExtension(nullptr, "EGL_B"));
}

// --- caps --------------------------------------------------------------------------------

TEST_F(Gl, CapsAreSane) {
    std::cout << describeCaps(caps);
    EXPECT_EQ(caps.es3, caps.version.rfind("OpenGL ES 3", 0) == 0);
    EXPECT_GE(caps.maxVertexUniformVectors, 128);
    EXPECT_EQ(caps.maxVertexUniformVectors, caps.driverMaxVertexUniformVectors);
    EXPECT_GE(caps.maxVertexAttribs, 8);
    EXPECT_GE(caps.maxVaryingVectors, 8);
    EXPECT_GE(caps.maxTextureSize, 64);
    EXPECT_FALSE(caps.extensions.empty());

    const bool instancingExtension = caps.hasExtension("GL_EXT_instanced_arrays") ||
                                     caps.hasExtension("GL_ANGLE_instanced_arrays");
    EXPECT_EQ(caps.instancing, caps.es3 || instancingExtension) << caps.instancingSource;
    EXPECT_EQ(caps.instancing, caps.vertexAttribDivisor != nullptr);
    EXPECT_EQ(caps.instancing, caps.drawArraysInstanced != nullptr);
    EXPECT_EQ(caps.instancing, caps.drawElementsInstanced != nullptr);
    EXPECT_EQ(caps.msaa, caps.blitFramebuffer != nullptr);
    EXPECT_EQ(caps.msaa, caps.maxSamples > 1);
    EXPECT_EQ(caps.floatRenderTarget, caps.floatInternalFormat != 0) << caps.floatRenderTargetSource;
    if (caps.es3) {
        EXPECT_EQ(caps.instancingSource, "ES 3 core");
        EXPECT_TRUE(caps.msaa);
        EXPECT_GE(caps.maxSamples, 4);
        EXPECT_TRUE(caps.elementIndexUint);
    } else {
        EXPECT_FALSE(caps.msaa);  // MSAA is an ES 3 path only
        EXPECT_EQ(caps.elementIndexUint, caps.hasExtension("GL_OES_element_index_uint"));
    }
    if (es2Override()) {
        EXPECT_FALSE(caps.es3);
        EXPECT_EQ(caps.version.rfind("OpenGL ES 2.0", 0), 0u) << caps.version;
        // Measured on Mesa 22.3 llvmpipe: its ES 2.0 context offers no instancing extension.
        // If a newer Mesa adds one, this says which source was picked.
        if (!instancingExtension) {
            EXPECT_EQ(caps.instancingSource, "none");
        }
    }
}

TEST_F(Gl, CapsOverridesForceTheGles2MinimumPath) {
    const GlCaps forced = detectCaps(context->procAddress(), {true, true, 128});
    std::cout << describeCaps(forced);
    EXPECT_FALSE(forced.instancing);
    EXPECT_EQ(forced.instancingSource, "disabled by CapsOverrides");
    EXPECT_EQ(forced.vertexAttribDivisor, nullptr);
    EXPECT_EQ(forced.drawArraysInstanced, nullptr);
    EXPECT_EQ(forced.drawElementsInstanced, nullptr);
    EXPECT_FALSE(forced.msaa);
    EXPECT_EQ(forced.maxSamples, 0);
    EXPECT_EQ(forced.blitFramebuffer, nullptr);
    EXPECT_EQ(forced.maxVertexUniformVectors, 128);
    EXPECT_EQ(forced.driverMaxVertexUniformVectors, caps.driverMaxVertexUniformVectors);
    EXPECT_TRUE(forced.overrides.disableInstancing);
    EXPECT_TRUE(forced.overrides.disableMsaa);
    EXPECT_EQ(forced.overrides.maxVertexUniformVectors, 128);
    EXPECT_TRUE(contains(describeCaps(forced), "maxVertexUniformVectors 128"));
    // Overrides only take away: asking for more than the driver has keeps the driver value.
    const GlCaps more = detectCaps(context->procAddress(), {false, false, 1 << 30});
    EXPECT_EQ(more.maxVertexUniformVectors, caps.driverMaxVertexUniformVectors);
    EXPECT_EQ(more.instancing, caps.instancing);
}

// --- errors ------------------------------------------------------------------------------

TEST_F(Gl, CheckGlNamesTheError) {
    glBindBuffer(0x1234, 0);  // not a buffer target
    const std::string e = glErrorOf([] { checkGl("bind a bogus target"); });
    EXPECT_EQ(e, "bind a bogus target: GL_INVALID_ENUM");
    EXPECT_NO_THROW(checkGl("after the error was drained"));
    EXPECT_STREQ(glErrorName(GL_OUT_OF_MEMORY), "GL_OUT_OF_MEMORY");
}

TEST_F(Gl, IncompleteFramebufferNamesTheStatus) {
    Framebuffer fbo = Framebuffer::create();
    fbo.bind();
    const std::string e = glErrorOf([] { checkFramebufferComplete("empty fbo"); });
    EXPECT_EQ(e, "empty fbo: framebuffer incomplete: GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

TEST_F(Gl, RenderTargetRejectsBadSizes) {
    EXPECT_THROW(RenderTarget(caps, 0, 4, 1), GlError);
    EXPECT_THROW(RenderTarget(caps, 4, caps.maxTextureSize + 1, 1), GlError);
}

// --- shaders and programs ----------------------------------------------------------------

TEST(EmbeddedShaders, MatchTheFilesByteForByte) {
    for (const char* name : {"test_solid.vert", "test_solid.frag"}) {
        std::ifstream in(std::string(STRIPVIEW_SOURCE_DIR) + "/shaders/" + name,
                         std::ios::binary);
        ASSERT_TRUE(in) << name;
        std::ostringstream file;
        file << in.rdbuf();
        const char* embedded = shaders::shaderSource(name);
        ASSERT_NE(embedded, nullptr) << name;
        EXPECT_EQ(std::string(embedded), file.str()) << name;
    }
    EXPECT_EQ(shaders::shaderSource("test_solid.vert"), shaders::test_solid_vert);
    EXPECT_EQ(shaders::shaderSource("test_solid.frag"), shaders::test_solid_frag);
    EXPECT_EQ(shaders::shaderSource("no_such.vert"), nullptr);
    EXPECT_EQ(shaders::shaderSource("test_solid"), nullptr);
    EXPECT_GE(shaders::kEmbeddedShaderCount, 2u);
}

TEST_F(Gl, CompileErrorCarriesTheFullInfoLog) {
    const char* bad = "void main() { gl_FragColor = vec4(1.0) }\n";  // missing ';'
    // The driver's own log, fetched without the wrapper.
    const GLuint raw = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(raw, 1, &bad, nullptr);
    glCompileShader(raw);
    const std::string log = shaderInfoLog(raw);
    glDeleteShader(raw);
    ASSERT_FALSE(log.empty());

    const std::string e = glErrorOf([&] { Program::link(shaders::test_solid_vert, bad); });
    std::cout << "[compile error] " << e << "\n";
    EXPECT_EQ(e.rfind("fragment shader compile failed:", 0), 0u) << e;
    EXPECT_TRUE(contains(e, log)) << e;
    EXPECT_NO_THROW(checkGl("after a failed compile"));

    const std::string ve = glErrorOf([] { Shader::compile(GL_VERTEX_SHADER, "void main() { x; }"); });
    EXPECT_EQ(ve.rfind("vertex shader compile failed:", 0), 0u) << ve;
}

TEST_F(Gl, LinkErrorCarriesTheInfoLog) {
    // The fragment shader reads a varying the vertex shader never declares: compiles, fails
    // to link (GLSL ES 1.00 section 4.3.5).
    const char* frag =
        "precision mediump float;\nvarying vec4 v_missing;\n"
        "void main() { gl_FragColor = v_missing; }\n";
    const std::string e = glErrorOf([&] { Program::link(shaders::test_solid_vert, frag); });
    std::cout << "[link error] " << e << "\n";
    EXPECT_EQ(e.rfind("program link failed:\n", 0), 0u) << e;
    EXPECT_GT(e.size(), std::strlen("program link failed:\n")) << "no info log";
}

TEST_F(Gl, ProgramLocations) {
    const Program p = solidProgram();
    EXPECT_EQ(p.attribLocation("a_position"), 0);
    EXPECT_GE(p.uniformLocation("u_color"), 0);
    EXPECT_EQ(p.uniformLocation("u_nothing"), -1);
    EXPECT_TRUE(contains(glErrorOf([&] { p.requireUniform("u_nothing"); }), "u_nothing"));
    Program moved = Program::link(shaders::test_solid_vert, shaders::test_solid_frag);
    const GLuint id = moved.id();
    Program other = std::move(moved);
    EXPECT_EQ(other.id(), id);
    EXPECT_EQ(moved.id(), 0u);  // NOLINT(bugprone-use-after-move)
}

// --- render targets ----------------------------------------------------------------------

TEST_F(Gl, ClearReadsBackTheExactColour) {
    const GlCaps noMsaa = detectCaps(context->procAddress(), {false, true, 0});
    struct Case {
        const GlCaps* caps;
        int samples;
    };
    for (const Case c : {Case{&caps, 1}, Case{&caps, 4}, Case{&noMsaa, 4}}) {
        RenderTarget rt(*c.caps, 17, 9, c.samples);
        SCOPED_TRACE("samples " + std::to_string(c.samples) + ", msaa " +
                     std::to_string(rt.msaaSamples()) + ", supersample " +
                     std::to_string(rt.supersample()));
        rt.bind();
        glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        const Image img = rt.readPixels();
        ASSERT_EQ(img.width, 17);
        ASSERT_EQ(img.height, 9);
        int wrong = 0;
        for (size_t i = 0; i < img.rgba.size(); i += 4) {
            // 8 bits per channel: RGB565 would give 49/101/156.
            if (img.rgba[i] != 51 || img.rgba[i + 1] != 102 || img.rgba[i + 2] != 153 ||
                img.rgba[i + 3] != 255) {
                ++wrong;
            }
        }
        EXPECT_EQ(wrong, 0) << "first pixel " << int(img.rgba[0]) << "," << int(img.rgba[1])
                            << "," << int(img.rgba[2]) << "," << int(img.rgba[3]);
    }
}

TEST_F(Gl, ReadPixelsRowsAreTopDown) {
    const GlCaps noMsaa = detectCaps(context->procAddress(), {false, true, 0});
    const GlCaps* const both[] = {&caps, &noMsaa};
    for (const GlCaps* c : both) {
        RenderTarget rt(*c, 8, 6, 4);
        rt.bind();
        glClearColor(0, 0, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        // GL's y runs upwards: the scissor's upper half is the image's top rows.
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, rt.drawHeight() / 2, rt.drawWidth(), rt.drawHeight() / 2);
        glClearColor(1, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        const Image img = rt.readPixels();
        EXPECT_EQ(pixelAt(img, 3, 0)[0], 255);
        EXPECT_EQ(pixelAt(img, 3, 0)[2], 0);
        EXPECT_EQ(pixelAt(img, 3, 2)[0], 255);
        EXPECT_EQ(pixelAt(img, 3, 3)[0], 0);
        EXPECT_EQ(pixelAt(img, 3, 5)[2], 255);
    }
}

TEST_F(Gl, SupersampleFactorFollowsTheSampleCount) {
    const GlCaps noMsaa = detectCaps(context->procAddress(), {false, true, 0});
    const std::pair<int, int> expected[] = {{0, 1}, {1, 1}, {2, 2}, {4, 2}, {5, 3}, {9, 3}, {16, 4}};
    for (const auto& [samples, k] : expected) {
        RenderTarget rt(noMsaa, 10, 7, samples);
        EXPECT_EQ(rt.supersample(), k) << samples;
        EXPECT_EQ(rt.msaaSamples(), 0);
        EXPECT_EQ(rt.drawWidth(), 10 * k);
        EXPECT_EQ(rt.drawHeight(), 7 * k);
    }
    // k is lowered until the draw size fits the driver's limit.
    const int big = noMsaa.maxTextureSize / 2 + 1;
    RenderTarget wide(noMsaa, big, 1, 16);
    EXPECT_EQ(wide.supersample(), 1);
}

// Antialiasing works when an edge pixel lands strictly between background and foreground;
// with samples = 1 none may (so the check can fail).
TEST_F(Gl, TriangleEdgesAreAntialiased) {
    const Program p = solidProgram();
    const GlCaps noMsaa = detectCaps(context->procAddress(), {false, true, 0});
    struct Case {
        const GlCaps* caps;
        int samples;
        bool antialiased;
    };
    for (const Case c : {Case{&caps, 1, false}, Case{&caps, 4, true}, Case{&noMsaa, 4, true}}) {
        RenderTarget rt(*c.caps, 32, 32, c.samples);
        const std::string mode = rt.msaaSamples() > 0
                                     ? "MSAA x" + std::to_string(rt.msaaSamples())
                                     : "supersample " + std::to_string(rt.supersample()) + "x" +
                                           std::to_string(rt.supersample());
        SCOPED_TRACE("samples " + std::to_string(c.samples) + ": " + mode);
        std::cout << "[aa] samples " << c.samples << (c.caps == &noMsaa ? " (msaa disabled)" : "")
                  << ": " << mode << "\n";
        if (c.samples == 4 && c.caps == &caps) {
            // ES 3 context: real MSAA; ES 2: supersampling.
            EXPECT_EQ(rt.msaaSamples() >= 4, caps.es3);
            EXPECT_EQ(rt.supersample(), caps.es3 ? 1 : 2);
        }
        rt.bind();
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        drawTriangle(p, kSlanted, 1, 1, 1, 1);
        const Image img = rt.readPixels();
        int partial = 0, full = 0, empty = 0;
        for (size_t i = 0; i < img.rgba.size(); i += 4) {
            const int v = img.rgba[i];
            EXPECT_EQ(img.rgba[i + 1], v);
            EXPECT_EQ(img.rgba[i + 3], 255);
            if (v == 0) ++empty;
            else if (v == 255) ++full;
            else ++partial;
        }
        std::cout << "[aa]   " << full << " full, " << partial << " partial, " << empty
                  << " empty pixels\n";
        EXPECT_GT(full, 100);
        EXPECT_GT(empty, 100);
        if (c.antialiased) {
            EXPECT_GT(partial, 20);
        } else {
            EXPECT_EQ(partial, 0);
        }
        EXPECT_EQ(pixelAt(img, 0, 0)[0], 0);      // top-left corner: outside
        EXPECT_EQ(pixelAt(img, 12, 20)[0], 255);  // well inside
    }
}

TEST_F(Gl, FloatTargetRoundTripsExactValues) {
    if (!caps.floatRenderTarget) {
        GTEST_SKIP() << "float render targets unsupported by " << caps.version << ": "
                     << caps.floatRenderTargetSource;
    }
    const Program p = solidProgram();
    FloatTarget ft(caps, 5, 3);
    ft.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    // Not representable in 8 or 16 bits, negative, above 1, tiny: only fp32 keeps all four.
    const float v[4] = {0.1f, -2.5f, 1234.5678f, 3.0e-5f};
    drawTriangle(p, kFullScreen, v[0], v[1], v[2], v[3]);
    const std::vector<float> out = ft.readFloats();
    ASSERT_EQ(out.size(), 5u * 3u * 4u);
    for (size_t i = 0; i < out.size(); ++i) {
        EXPECT_EQ(out[i], v[i % 4]) << "pixel " << i / 4 << " channel " << i % 4;
    }
}

TEST_F(Gl, FloatTargetRefusesWhenUnsupported) {
    GlCaps without = caps;
    without.floatRenderTarget = false;
    const std::string e = glErrorOf([&] { FloatTarget(without, 2, 2); });
    EXPECT_EQ(e.rfind("float render targets unsupported", 0), 0u) << e;
}

// Every headless path the Auto order can fall back to, forced one at a time: each either gives
// a working 8/8/8/8 context or a PlatformError naming the EGL failure.
TEST(Context, EveryHeadlessPathWorksOrSaysWhy) {
    using platform::HeadlessDisplay;
    struct Case {
        HeadlessDisplay display;
        const char* name;
        bool mustWork;  // surfaceless and device are measured to work on Mesa here
    };
    for (const Case c : {Case{HeadlessDisplay::Surfaceless, "surfaceless", true},
                         Case{HeadlessDisplay::Device, "device", true},
                         Case{HeadlessDisplay::Default, "default", false}}) {
        for (const bool pbuffer : {false, true}) {
            SCOPED_TRACE(std::string(c.name) + (pbuffer ? " + pbuffer" : ""));
            platform::SurfaceOptions o;
            o.headlessDisplay = c.display;
            o.forcePbuffer = pbuffer;
            std::optional<platform::Surface> ctx;
            try {
                ctx.emplace(platform::Surface::create(o));
            } catch (const platform::PlatformError& e) {
                std::cout << "[context] " << c.name << (pbuffer ? " + pbuffer" : "")
                          << ": " << e.what() << "\n";
                EXPECT_FALSE(c.mustWork) << e.what();
                EXPECT_TRUE(contains(e.what(), "EGL_")) << e.what();  // names the EGL error
                continue;
            }
            const std::string d = ctx->describe();
            std::cout << "[context] " << d << "\n";
            EXPECT_TRUE(contains(d, pbuffer ? "1x1 pbuffer" : "surfaceless context")) << d;
            const GlCaps caps = detectCaps(ctx->procAddress());
            RenderTarget rt(caps, 4, 4, 1);
            rt.bind();
            glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            const Image img = rt.readPixels();
            EXPECT_EQ(pixelAt(img, 1, 1)[0], 51);
            EXPECT_EQ(pixelAt(img, 1, 1)[1], 102);
            EXPECT_EQ(pixelAt(img, 1, 1)[2], 153);
        }
    }
}
