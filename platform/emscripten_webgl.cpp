// The browser backend of platform::Surface (the only one built by em++): a WebGL context on a
// canvas through html5.h (Emscripten). Input comes from the page (web/main.cpp), so
// pollEvents() is empty and setTitle() does nothing.
//
// WebGL 1 is the baseline (the shaders are GLSL ES 1.00); WebGL 2 is tried first only when
// SurfaceOptions::preferWebGl2. Extensions in WebGL exist only once enabled (getExtension),
// so every supported one is enabled at creation, and again after a restore: the extension
// objects of a lost context are dead (the instanced entry points Emscripten installs for
// ANGLE_instanced_arrays included). Loss is announced with preventDefault, without which the
// browser never restores (KhronosGroup/WebGL#3018).
#include "platform/surface.hpp"

#include <cstdlib>
#include <cstring>
#include <sstream>

#include <GLES2/gl2.h>
#include <emscripten/html5.h>

namespace stripview::platform {

namespace {

const char* resultName(EMSCRIPTEN_RESULT r) {
    switch (r) {
        case EMSCRIPTEN_RESULT_SUCCESS: return "EMSCRIPTEN_RESULT_SUCCESS";
        case EMSCRIPTEN_RESULT_DEFERRED: return "EMSCRIPTEN_RESULT_DEFERRED";
        case EMSCRIPTEN_RESULT_NOT_SUPPORTED: return "EMSCRIPTEN_RESULT_NOT_SUPPORTED";
        case EMSCRIPTEN_RESULT_FAILED_NOT_DEFERRED: return "EMSCRIPTEN_RESULT_FAILED_NOT_DEFERRED";
        case EMSCRIPTEN_RESULT_INVALID_TARGET: return "EMSCRIPTEN_RESULT_INVALID_TARGET";
        case EMSCRIPTEN_RESULT_UNKNOWN_TARGET: return "EMSCRIPTEN_RESULT_UNKNOWN_TARGET";
        case EMSCRIPTEN_RESULT_INVALID_PARAM: return "EMSCRIPTEN_RESULT_INVALID_PARAM";
        case EMSCRIPTEN_RESULT_FAILED: return "EMSCRIPTEN_RESULT_FAILED";
        case EMSCRIPTEN_RESULT_NO_DATA: return "EMSCRIPTEN_RESULT_NO_DATA";
        case EMSCRIPTEN_RESULT_TIMED_OUT: return "EMSCRIPTEN_RESULT_TIMED_OUT";
        default: return "unknown EMSCRIPTEN_RESULT";
    }
}

void check(EMSCRIPTEN_RESULT r, const std::string& what) {
    if (r != EMSCRIPTEN_RESULT_SUCCESS) throw PlatformError(what + ": " + resultName(r));
}

void* getProc(const char* name) { return emscripten_webgl_get_proc_address(name); }

// Every supported extension but the ones meant for tools: WEBGL_lose_context (tests take it
// themselves) and WEBGL_debug_* (debug_renderer_info, debug_shaders).
int enableExtensions(EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle) {
    char* list = emscripten_webgl_get_supported_extensions();
    if (!list) return 0;
    int enabled = 0;
    std::istringstream names(list);
    for (std::string name; names >> name;) {
        if (name == "WEBGL_lose_context" || name.rfind("WEBGL_debug", 0) == 0) continue;
        enabled += emscripten_webgl_enable_extension(handle, name.c_str()) ? 1 : 0;
    }
    std::free(list);
    return enabled;
}

std::string glString(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "(null)";
}

}  // namespace

struct Surface::Impl {
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle = 0;
    std::string canvas;
    int webglVersion = 1;
    int extensions = 0;
    std::function<void(ContextEvent)> onEvent;
    std::string description;

    static EM_BOOL lost(int, const void*, void* user) {
        auto* self = static_cast<Impl*>(user);
        if (self->onEvent) self->onEvent(ContextEvent::Lost);
        return EM_TRUE;  // preventDefault: ask the browser for a restore
    }
    static EM_BOOL restored(int, const void*, void* user) {
        auto* self = static_cast<Impl*>(user);
        emscripten_webgl_make_context_current(self->handle);
        self->extensions = enableExtensions(self->handle);
        if (self->onEvent) self->onEvent(ContextEvent::Restored);
        return EM_TRUE;
    }

    ~Impl() {
        if (handle <= 0) return;
        emscripten_set_webglcontextlost_callback(canvas.c_str(), nullptr, EM_FALSE, nullptr);
        emscripten_set_webglcontextrestored_callback(canvas.c_str(), nullptr, EM_FALSE, nullptr);
        if (emscripten_webgl_get_current_context() == handle) emscripten_webgl_make_context_current(0);
        emscripten_webgl_destroy_context(handle);
    }
};

Surface Surface::create(const SurfaceOptions& options) {
    if (options.backend != Backend::Emscripten) {
        throw PlatformError(std::string("Surface::create: only Backend::Emscripten is built for the browser, not ") +
                            backendName(options.backend));
    }
    if (options.width <= 0 || options.height <= 0) {
        throw PlatformError("Surface::create: width and height must be > 0, got " +
                            std::to_string(options.width) + "x" + std::to_string(options.height));
    }
    auto impl = std::make_unique<Impl>();
    impl->canvas = options.canvas;
    impl->onEvent = options.onEvent;
    const char* canvas = impl->canvas.c_str();
    check(emscripten_set_canvas_element_size(canvas, options.width, options.height),
          "emscripten_set_canvas_element_size(" + impl->canvas + ")");

    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.alpha = EM_FALSE;  // an opaque canvas; transparent screenshots come from an FBO
    a.depth = EM_TRUE;
    a.stencil = EM_FALSE;
    a.antialias = options.antialias ? EM_TRUE : EM_FALSE;
    a.premultipliedAlpha = EM_TRUE;
    a.preserveDrawingBuffer = EM_FALSE;
    a.enableExtensionsByDefault = EM_TRUE;
    a.failIfMajorPerformanceCaveat = EM_FALSE;  // SwiftShader (headless CI) is a caveat
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE handle = 0;
    if (options.preferWebGl2) {
        a.majorVersion = 2;
        handle = emscripten_webgl_create_context(canvas, &a);
        if (handle > 0) impl->webglVersion = 2;
    }
    if (handle <= 0) {
        a.majorVersion = 1;
        handle = emscripten_webgl_create_context(canvas, &a);
    }
    // 0 is getContext() returning null (WebGL off, blocked for the driver, or none at all);
    // a negative handle is an EMSCRIPTEN_RESULT (an unknown canvas, ...).
    const std::string asked = impl->canvas + ", WebGL " + (options.preferWebGl2 ? "2 or 1" : "1");
    if (handle == 0) {
        throw NoGraphicsError("emscripten_webgl_create_context(" + asked +
                              "): the browser gave no WebGL context (WebGL turned off, blocked for "
                              "this graphics driver, or not supported)");
    }
    if (handle < 0) {
        throw PlatformError("emscripten_webgl_create_context(" + asked +
                            "): " + resultName(static_cast<EMSCRIPTEN_RESULT>(handle)));
    }
    impl->handle = handle;  // from here on ~Impl cleans up
    check(emscripten_webgl_make_context_current(handle), "emscripten_webgl_make_context_current");
    impl->extensions = enableExtensions(handle);
    check(emscripten_set_webglcontextlost_callback(canvas, impl.get(), EM_FALSE, &Impl::lost),
          "emscripten_set_webglcontextlost_callback");
    check(emscripten_set_webglcontextrestored_callback(canvas, impl.get(), EM_FALSE, &Impl::restored),
          "emscripten_set_webglcontextrestored_callback");

    std::ostringstream d;
    d << "WebGL " << impl->webglVersion << " on " << impl->canvas << ", " << impl->extensions
      << " extensions enabled, antialias " << (options.antialias ? "on" : "off") << "; GL_VERSION " << glString(GL_VERSION) << "; GL_RENDERER "
      << glString(GL_RENDERER) << "; GL_SHADING_LANGUAGE_VERSION "
      << glString(GL_SHADING_LANGUAGE_VERSION);
    impl->description = d.str();
    return Surface(std::move(impl));
}

Surface::Surface(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Surface::~Surface() = default;
Surface::Surface(Surface&&) noexcept = default;
Surface& Surface::operator=(Surface&&) noexcept = default;

Surface::Impl& Surface::impl() const {
    if (!impl_) throw PlatformError("use of a moved-from platform::Surface");
    return *impl_;
}

Backend Surface::backend() const {
    impl();
    return Backend::Emscripten;
}

bool Surface::offscreen() const {
    impl();
    return false;
}

void Surface::makeCurrent() {
    check(emscripten_webgl_make_context_current(impl().handle), "emscripten_webgl_make_context_current");
}

int Surface::width() const {
    int w = 0, h = 0;
    check(emscripten_get_canvas_element_size(impl().canvas.c_str(), &w, &h),
          "emscripten_get_canvas_element_size");
    return w;
}

int Surface::height() const {
    int w = 0, h = 0;
    check(emscripten_get_canvas_element_size(impl().canvas.c_str(), &w, &h),
          "emscripten_get_canvas_element_size");
    return h;
}

unsigned Surface::framebuffer() const {
    impl();
    return 0;
}

void Surface::present() { impl(); }  // the browser composites when the frame callback returns

void Surface::setTitle(const std::string&) { impl(); }  // the page owns its title

std::vector<InputEvent> Surface::pollEvents() {
    impl();
    return {};  // the page forwards its events to the viewer (web/main.cpp)
}

void* (*Surface::procAddress() const)(const char*) {
    impl();
    return &getProc;
}

std::string Surface::describe() const { return impl().description; }

}  // namespace stripview::platform
