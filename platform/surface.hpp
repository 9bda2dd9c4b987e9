// Where GL ES draws: a context and, for windows, what it shows on, created by one platform
// backend. Knows nothing of strips. One type for every backend: the viewer, the CLI and the
// tests create it from options and never ask which kind they hold, but through offscreen().
//
// How to use:
//   platform::SurfaceOptions o;                       // Backend::Headless, 1 x 1
//   o.backend = platform::Backend::X11; o.width = 1280; o.height = 720;
//   platform::Surface s = platform::Surface::create(o);   // its context current on this thread
//   GlCaps caps = detectCaps(s.procAddress());          // src/render takes it from here
//   while (running) {
//       for (const InputEvent& e : s.pollEvents()) ...; // keys, mouse, resize, close
//       glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer());
//       glViewport(0, 0, s.width(), s.height()); ...draw...
//       s.present();                                    // eglSwapBuffers / page flip
//   }
//
// Headless (offscreen() is true) has no framebuffer worth drawing into: framebuffer() is 0 with
// nothing (surfaceless) or a 1 x 1 pbuffer behind it, and the caller binds its own target of
// width() x height() (src/render/render_target.hpp), as every offscreen picture wants its own
// antialiasing anyway. present() is a no-op, pollEvents() is always empty, setTitle() does
// nothing. Every other backend draws into framebuffer() 0, the window's back buffer.
//
// Every failure throws PlatformError naming the call and its error (EGL_BAD_MATCH...) and, for
// a window system that is not there, which backends to try instead. The renderer gets only
// the numbers it needs (framebuffer id, size, procAddress), never an EGL type: this header
// includes no EGL header.
//
// Backends, one file each; the EGL ones share platform/egl_common.hpp (display, an exact RGBA
// 8/8/8/8 + depth 24 config, an ES 2 context, error names):
//   Headless   (headless_egl.cpp) display from EGL_PLATFORM_SURFACELESS_MESA, else
//              EGL_PLATFORM_DEVICE_EXT, else the default display; ES 2 context (Mesa hands
//              out ES 3.2 unless MESA_GLES_VERSION_OVERRIDE=2.0); current without a surface
//              (EGL_KHR_surfaceless_context) or with a 1x1 pbuffer.
//   X11        (x11_window.cpp) an Xlib window, EGL on its display.
//   Wayland    (wayland_window.cpp) an xdg-shell toplevel, wayland-egl.
//   Drm        (drm_window.cpp) full screen on the first connected output, GBM + page flips,
//              evdev keys, for boards without a window system; width x height is the mode's.
//   Emscripten (emscripten_webgl.cpp, built only by em++) a WebGL context on the canvas
//              options.canvas, every extension enabled, again after a restore; width() x
//              height() is its drawing buffer now; present() is a no-op (the browser shows the
//              frame when the callback returns); input comes from the page, not pollEvents().
// The native build has all but Emscripten; the browser build has only Emscripten. Asking for
// one that is not built throws PlatformError.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace stripview::platform {

struct PlatformError : std::runtime_error {
    using runtime_error::runtime_error;
};

// The system refused the graphics context itself (a browser with WebGL turned off or blocked
// for its driver): nothing the caller asked for was wrong, and a front end says what to try.
struct NoGraphicsError : PlatformError {
    using PlatformError::PlatformError;
};

enum class Backend { Headless, X11, Wayland, Drm, Emscripten };

// "headless", "x11", "wayland", "drm", "emscripten" (inline: both builds' Surface share it).
inline const char* backendName(Backend b) {
    switch (b) {
        case Backend::Headless: return "headless";
        case Backend::X11: return "x11";
        case Backend::Wayland: return "wayland";
        case Backend::Drm: return "drm";
        case Backend::Emscripten: return "emscripten";
    }
    return "?";
}

// The browser may take a WebGL context away (GPU reset, too many contexts) and give it back.
// After Restored every GL object made before the loss is gone: rebuild them all, caps too.
enum class ContextEvent { Lost, Restored };

// Headless only: which EGL display to use. Auto tries them in this order; the others force
// one (tests use them to exercise every path) and fail with PlatformError when it does not
// initialise.
enum class HeadlessDisplay { Auto, Surfaceless, Device, Default };

struct SurfaceOptions {
    Backend backend = Backend::Headless;
    int width = 1, height = 1;      // > 0; a window's first size (Drm: the mode decides)
    std::string title = "stripview";  // windows
    HeadlessDisplay headlessDisplay = HeadlessDisplay::Auto;
    bool forcePbuffer = false;      // headless: a 1x1 pbuffer even where surfaceless works
    // Emscripten: the canvas as a CSS selector, its drawing buffer set to width x height;
    // WebGL 2 first when asked, else (and as fallback) WebGL 1.
    std::string canvas = "#canvas";
    bool preferWebGl2 = false;
    // Emscripten: the canvas's own multisampling (WebGL's antialias attribute); the page turns
    // it off on a software rasterizer, where the viewer antialiases at rest instead.
    bool antialias = true;
    std::function<void(ContextEvent)> onEvent;  // loss and restore; Emscripten only
};

// Keys are their ASCII character when printable, else one of these.
enum Key : int {
    KeyEscape = 27, KeyLeft = 1000, KeyRight, KeyUp, KeyDown, KeyHome, KeyEnd, KeyPageUp, KeyPageDown,
};

struct InputEvent {
    enum Type { KeyDown, ButtonDown, ButtonUp, Motion, Wheel, Resize, Close } type = Motion;
    int key = 0;          // KeyDown
    int button = 0;       // 1 left, 2 middle, 3 right
    int x = 0, y = 0;     // pointer, window pixels from the top left; Resize: the new size
    double wheel = 0;     // Wheel: > 0 away from the user
    bool shift = false, ctrl = false;
};

// RAII, move-only. A moved-from Surface owns nothing; calling it throws PlatformError.
class Surface {
public:
    static Surface create(const SurfaceOptions& options);

    Backend backend() const;
    bool offscreen() const;        // Headless: draw into an own FBO, not framebuffer()
    void makeCurrent();
    int width() const;             // now: windows follow their Resize events
    int height() const;
    unsigned framebuffer() const;  // 0 on every backend (headless: see above)
    void present();                // swap / page flip; no-op headless and in the browser
    void setTitle(const std::string& title);  // X11, Wayland; no-op elsewhere
    std::vector<InputEvent> pollEvents();     // without blocking; empty headless, DRM: keys only
    void* (*procAddress() const)(const char*);  // eglGetProcAddress, for optional entry points
    // One line: EGL version and vendor, platform, config, GL_VERSION, GL_RENDERER (browser:
    // WebGL version, canvas, extensions).
    std::string describe() const;

    ~Surface();
    Surface(Surface&&) noexcept;
    Surface& operator=(Surface&&) noexcept;
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;

    struct Impl;  // defined by platform/surface.cpp (native) or emscripten_webgl.cpp

private:
    explicit Surface(std::unique_ptr<Impl> impl);
    Impl& impl() const;
    std::unique_ptr<Impl> impl_;
};

}  // namespace stripview::platform
