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
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace stripview::platform {

struct PlatformError : std::runtime_error {
    using runtime_error::runtime_error;
};

enum class Backend { Headless };  // more later (X11, Wayland, DRM, Emscripten)

struct ContextOptions {
    Backend backend = Backend::Headless;
    int width = 1, height = 1;  // > 0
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
