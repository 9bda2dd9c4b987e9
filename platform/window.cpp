// platform::Window: picks the backend by WindowOptions::backend and forwards to it.
#include "platform/window_backends.hpp"

#include <EGL/egl.h>

namespace stripview::platform {

struct Window::Impl {
    WindowBackend backend = WindowBackend::X11;
    std::unique_ptr<X11Window, BackendDeleter> x11;
    std::unique_ptr<DrmWindow, BackendDeleter> drm;
    std::unique_ptr<WaylandWindow, BackendDeleter> wayland;
};

const char* windowBackendName(WindowBackend b) {
    switch (b) {
        case WindowBackend::X11: return "x11";
        case WindowBackend::Wayland: return "wayland";
        case WindowBackend::Drm: return "drm";
    }
    return "?";
}

Window::Window(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Window::~Window() = default;
Window::Window(Window&&) noexcept = default;
Window& Window::operator=(Window&&) noexcept = default;

Window Window::create(const WindowOptions& o) {
    if (o.width <= 0 || o.height <= 0) throw PlatformError("window size must be > 0");
    auto impl = std::make_unique<Impl>();
    impl->backend = o.backend;
    switch (o.backend) {
        case WindowBackend::X11: impl->x11 = createX11Window(o); break;
        case WindowBackend::Drm: impl->drm = createDrmWindow(o); break;
        case WindowBackend::Wayland: impl->wayland = createWaylandWindow(o); break;
    }
    return Window(std::move(impl));
}

#define STRIPVIEW_FORWARD(call) \
    (impl_->x11 ? call(*impl_->x11) : impl_->wayland ? call(*impl_->wayland) : call(*impl_->drm))

void Window::makeCurrent() { STRIPVIEW_FORWARD(platform::makeCurrent); }
int Window::width() const { return STRIPVIEW_FORWARD(platform::width); }
int Window::height() const { return STRIPVIEW_FORWARD(platform::height); }
void Window::present() { STRIPVIEW_FORWARD(platform::present); }
std::vector<InputEvent> Window::pollEvents() { return STRIPVIEW_FORWARD(platform::pollEvents); }
std::string Window::describe() const { return STRIPVIEW_FORWARD(platform::describe); }
void Window::setTitle(const std::string& title) {
    if (impl_->x11) platform::setTitle(*impl_->x11, title);  // a KMS screen has no title bar
    if (impl_->wayland) platform::setTitle(*impl_->wayland, title);
}
void* (*Window::procAddress() const)(const char*) {
    return reinterpret_cast<void* (*)(const char*)>(&eglGetProcAddress);
}

#undef STRIPVIEW_FORWARD

}  // namespace stripview::platform
