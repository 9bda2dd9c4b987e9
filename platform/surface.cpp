// platform::Surface on Linux: picks the backend by SurfaceOptions::backend and forwards every
// call to it with one switch (visit). The browser's Surface is emscripten_webgl.cpp.
#include "platform/egl_common.hpp"
#include "platform/surface_backends.hpp"

namespace stripview::platform {

struct Surface::Impl {
    Backend backend = Backend::Headless;
    BackendPtr<HeadlessEgl> headless;
    BackendPtr<X11Window> x11;
    BackendPtr<WaylandWindow> wayland;
    BackendPtr<DrmWindow> drm;
};

namespace {

template <typename F>
decltype(auto) visit(const Surface::Impl& i, F&& f) {
    switch (i.backend) {
        case Backend::Headless: return f(*i.headless);
        case Backend::X11: return f(*i.x11);
        case Backend::Wayland: return f(*i.wayland);
        case Backend::Drm: return f(*i.drm);
        case Backend::Emscripten: break;
    }
    throw PlatformError("platform::Surface: no such native backend");
}

}  // namespace

Surface::Surface(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Surface::~Surface() = default;
Surface::Surface(Surface&&) noexcept = default;
Surface& Surface::operator=(Surface&&) noexcept = default;

Surface Surface::create(const SurfaceOptions& o) {
    if (o.width <= 0 || o.height <= 0)
        throw PlatformError("Surface::create: width and height must be > 0, got " + std::to_string(o.width) + "x" +
                            std::to_string(o.height));
    auto impl = std::make_unique<Impl>();
    impl->backend = o.backend;
    switch (o.backend) {
        case Backend::Headless: impl->headless = createHeadless(o); break;
        case Backend::X11: impl->x11 = createX11Window(o); break;
        case Backend::Wayland: impl->wayland = createWaylandWindow(o); break;
        case Backend::Drm: impl->drm = createDrmWindow(o); break;
        case Backend::Emscripten:
            throw PlatformError("Surface::create: Backend::Emscripten is built for the browser only");
    }
    return Surface(std::move(impl));
}

Surface::Impl& Surface::impl() const {
    if (!impl_) throw PlatformError("use of a moved-from platform::Surface");
    return *impl_;
}

Backend Surface::backend() const { return impl().backend; }
bool Surface::offscreen() const { return impl().backend == Backend::Headless; }
void Surface::makeCurrent() { visit(impl(), [](auto& b) { platform::makeCurrent(b); }); }
int Surface::width() const { return visit(impl(), [](auto& b) { return platform::width(b); }); }
int Surface::height() const { return visit(impl(), [](auto& b) { return platform::height(b); }); }
unsigned Surface::framebuffer() const {
    impl();
    return 0;
}
void Surface::present() { visit(impl(), [](auto& b) { platform::present(b); }); }
void Surface::setTitle(const std::string& title) {
    visit(impl(), [&](auto& b) { platform::setTitle(b, title); });
}
std::vector<InputEvent> Surface::pollEvents() {
    return visit(impl(), [](auto& b) { return platform::pollEvents(b); });
}
std::string Surface::describe() const { return visit(impl(), [](auto& b) { return platform::describe(b); }); }
void* (*Surface::procAddress() const)(const char*) {
    impl();
    return &eglProc;
}

}  // namespace stripview::platform
