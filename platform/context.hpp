// A GL ES context to draw into, created by one platform backend. Knows nothing of strips.
//
// How to use:
//   platform::ContextOptions o;                    // Backend::Headless, width x height
//   o.width = 256; o.height = 256;
//   platform::Context ctx = platform::Context::create(o);   // current on this thread
//   GlCaps caps = detectCaps(ctx.procAddress());   // src/render: the renderer takes it from here
//   ... draw into ctx.defaultFramebuffer() (windows) or an own FBO (headless) ...
//   ctx.present();                                 // swap for windows, no-op headless
//
// Every failure throws PlatformError naming the EGL call and the EGL error (EGL_BAD_MATCH...).
// The renderer gets only the numbers it needs (framebuffer id, size, procAddress), never an
// EGL type: this header includes no EGL header either.
//
// Headless (platform/headless_egl.cpp): display from EGL_PLATFORM_SURFACELESS_MESA, else
// EGL_PLATFORM_DEVICE_EXT, else the default display; an 8/8/8/8 + depth 24 config; an ES 2
// context (Mesa hands out ES 3.2 unless MESA_GLES_VERSION_OVERRIDE=2.0); made current
// without a surface (EGL_KHR_surfaceless_context) or with a 1x1 pbuffer. There is no
// default framebuffer worth drawing into: width() x height() is the size the caller asked
// for, to be used for its own FBO.
//
// Emscripten (platform/emscripten_webgl.cpp): a WebGL context on the canvas options.canvas
// (html5.h), every extension enabled, again after a restore; defaultFramebuffer() 0 is the
// canvas, width() x height() its drawing buffer now; present() is a no-op (the browser shows
// the frame when the callback returns). Failures name the html5.h call and its result.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace stripview::platform {

struct PlatformError : std::runtime_error {
    using runtime_error::runtime_error;
};

enum class Backend { Headless, Emscripten };  // more later (X11, Wayland, DRM)

// The browser may take a WebGL context away (GPU reset, too many contexts) and give it back.
// After Restored every GL object made before the loss is gone: rebuild them all, caps too.
enum class ContextEvent { Lost, Restored };

// Headless only: which EGL display to use. Auto tries them in this order; the others force
// one (tests use them to exercise every path) and fail with PlatformError when it does not
// initialise.
enum class HeadlessDisplay { Auto, Surfaceless, Device, Default };

struct ContextOptions {
    Backend backend = Backend::Headless;
    int width = 1, height = 1;  // > 0
    HeadlessDisplay headlessDisplay = HeadlessDisplay::Auto;
    bool forcePbuffer = false;  // headless: a 1x1 pbuffer even where surfaceless works
    // Emscripten (platform/emscripten_webgl.cpp): the canvas as a CSS selector, its drawing
    // buffer set to width x height; WebGL 2 first when asked, else (and as fallback) WebGL 1.
    std::string canvas = "#canvas";
    bool preferWebGl2 = false;
    std::function<void(ContextEvent)> onEvent;  // loss and restore; never called headless
};

// RAII, move-only. A moved-from Context owns nothing; calling it throws PlatformError.
class Context {
public:
    static Context create(const ContextOptions& options);

    void makeCurrent();
    int width() const;
    int height() const;
    unsigned defaultFramebuffer() const;  // 0 for windows; headless: 0 too (render into an FBO)
    void present();                       // swap for windows; no-op headless
    void* (*procAddress() const)(const char*);  // eglGetProcAddress, for optional entry points
    std::string describe() const;  // EGL platform/vendor/version, config, GL_VERSION, GL_RENDERER

    ~Context();
    Context(Context&&) noexcept;
    Context& operator=(Context&&) noexcept;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    struct Impl;  // defined by the backend's .cpp

private:
    explicit Context(std::unique_ptr<Impl> impl);
    const Impl& impl() const;
    std::unique_ptr<Impl> impl_;
};

}  // namespace stripview::platform
