// Internal to platform/: the EGL that the headless, X11, Wayland and DRM backends share, so
// that each of them only opens its native display and makes its native window.
//
// How a backend uses it:
//   Egl egl;                                                       // a member of its struct
//   egl.initialize(platformDisplay(EGL_PLATFORM_X11_KHR, xDisplay), "x11", kOthers);
//   egl.createContext({EGL_WINDOW_BIT}, "x11");                    // config + ES 2 context
//   egl.createWindowSurface(EGLNativeWindowType(window), "x11");
//   egl.makeCurrent();
//   description = egl.describe("x11 " + displayName);
//   ...
//   egl.reset();   // first thing in the backend's destructor: EGL goes before the native window
//
// Facts measured on Mesa 22.3 (Debian 12) that decide something are named where they do.
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "platform/surface.hpp"

namespace stripview::platform {

// "EGL_BAD_MATCH", ...; "unknown EGL error" otherwise.
const char* eglErrorName(EGLint error);
// "<what> failed: EGL_BAD_MATCH (0x3009)", from eglGetError().
std::string eglFailure(const std::string& what);
// Whether the space-separated `list` (eglQueryString(..., EGL_EXTENSIONS)) holds `name`.
bool hasEglExtension(const char* list, const char* name);
// eglGetPlatformDisplayEXT(platform, native) where the client has EGL_EXT_platform_base,
// else eglGetDisplay(native); EGL_NO_DISPLAY when neither gives one.
EGLDisplay platformDisplay(EGLenum platform, void* native);
// eglGetProcAddress, as the type Surface::procAddress returns.
void* eglProc(const char* name);

struct ConfigRequest {
    EGLint surfaceType = EGL_WINDOW_BIT;  // EGL_PBUFFER_BIT, or EGL_DONT_CARE for surfaceless
    EGLint alpha = 8;                     // exactly this many alpha bits: 8, or 0 (XRGB scanout)
    EGLint nativeVisual = 0;              // non-zero: EGL_NATIVE_VISUAL_ID must equal it (GBM)
};

// The first of eglChooseConfig's configs (ES 2 renderable, request.surfaceType) that is exactly
// R8 G8 B8 A<alpha> with a depth of at least 24, or nullptr. Exact, because Mesa 22.3 answers
// a request without sizes with RGB565 first, and one with ">= 8" with 10-10-10-2 first.
EGLConfig chooseConfig(EGLDisplay display, const ConfigRequest& request);

// A backend's display, config, ES 2 context and surface (window, 1x1 pbuffer, or none when
// surfaceless). Non-copyable; every failure throws PlatformError "<who>: <call> failed:
// <EGL error>" followed by `hint` where one is given.
struct Egl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLConfig config = nullptr;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;

    Egl() = default;
    Egl(const Egl&) = delete;
    Egl& operator=(const Egl&) = delete;
    ~Egl() { reset(); }

    // eglInitialize; returns false and says why in *whyNot when it fails (or d is
    // EGL_NO_DISPLAY). The display is shared by count: eglInitialize/eglTerminate are not
    // reference counted (EGL 1.5 without EGL_KHR_display_reference), and Mesa returns the same
    // EGLDisplay for the same platform and native display, so the last Egl out terminates it.
    bool tryInitialize(EGLDisplay d, std::string* whyNot);
    void initialize(EGLDisplay d, const std::string& who, const std::string& hint = "");
    // chooseConfig (throws when none matches), eglBindAPI(ES), an ES 2 context.
    void createContext(const ConfigRequest& request, const std::string& who);
    void createWindowSurface(EGLNativeWindowType window, const std::string& who);
    void createPbuffer(const std::string& who);  // 1 x 1
    void makeCurrent(const std::string& who = "") const;
    void swapBuffers() const;
    // "EGL 1.5 (Mesa Project), platform <platform>, config R8G8B8A8 D24; GL_VERSION ...;
    // GL_RENDERER ...; GL_SHADING_LANGUAGE_VERSION ..." (the GL part needs the context current).
    std::string describe(const std::string& platform) const;
    // Unbinds the context if current, destroys surface and context, releases the display.
    void reset();
};

}  // namespace stripview::platform
