// embed_chain OUT.png [TIME [ZOOM]]: the demo chain drawn by the stripview viewer into a
// framebuffer this program owns, in a headless EGL context this program made: what an
// embedded display program does with its own GL frame. The viewer is a guest there: it draws
// into the framebuffer it is given and restores the GL state it changes.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES2/gl2.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "chain/demo_chain.hpp"
#include "image/image.hpp"
#include "image/legend.hpp"
#include "viewer/viewer.hpp"

namespace {

constexpr int kWidth = 960, kHeight = 540;

// A GL ES 2 context with nothing to show on: Mesa's surfaceless platform where there is one,
// else the default display and a 1x1 pbuffer.
bool makeContext() {
    EGLDisplay display = EGL_NO_DISPLAY;
    const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (extensions && std::string(extensions).find("EGL_MESA_platform_surfaceless") != std::string::npos && getPlatformDisplay)
        display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (!eglInitialize(display, nullptr, nullptr)) return false;
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT,
                                    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) return false;
    eglBindAPI(EGL_OPENGL_ES_API);
    const EGLint contextAttribs[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) return false;
    const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    EGLSurface surface = eglCreatePbufferSurface(display, config, pbufferAttribs);
    return eglMakeCurrent(display, surface, surface, context) == EGL_TRUE;
}

// The program's own framebuffer: an RGBA texture (renderable on every ES 2) + 16-bit depth.
GLuint makeFramebuffer() {
    GLuint texture = 0, depth = 0, fbo = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kWidth, kHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT16, kWidth, kHeight);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE ? fbo : 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: embed_chain OUT.png [TIME [ZOOM]]\n");
        return 2;
    }
    const std::string time = argc > 2 ? argv[2] : "0.5", zoom = argc > 3 ? argv[3] : "100";
    if (!makeContext()) {
        std::fprintf(stderr, "embed_chain: no EGL context (EGL error 0x%x)\n", unsigned(eglGetError()));
        return 1;
    }
    const GLuint fbo = makeFramebuffer();
    if (!fbo) {
        std::fprintf(stderr, "embed_chain: the framebuffer is incomplete\n");
        return 1;
    }
    try {
        stripview::Viewer viewer(reinterpret_cast<stripview::Viewer::GetProc>(&eglGetProcAddress), {});
        viewer.open(std::make_unique<stripview::DemoChain>(stripview::DemoParams{}), "demo chain");
        viewer.set("time", time);  // the settings vocabulary, as in a web viewer link
        viewer.set("zoom", zoom);
        viewer.set("aa", "off");  // one sample, as `render --samples 1`
        viewer.finishScan();      // the colour range over every frame
        // The still picture: redraw would draw what a front end shows after a time change,
        // which on software GL is a frame while moving (coarser, viewer/viewer.hpp).
        const stripview::DrawTarget target{fbo, kWidth, kHeight};
        viewer.drawAtRest(target);
        stripview::Image image = stripview::readTarget(target);  // legend drawn in
        stripview::writePng(image, argv[1]);
        const stripview::ViewerStatus st = viewer.status();
        std::printf("embed_chain: %zu plates at t = %g s, zoom %g, %d draw calls -> %s\n", st.plates, st.time, st.zoom,
                    st.stats.drawCalls, argv[1]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "embed_chain: %s\n", e.what());
        return 1;
    }
    return 0;
}
