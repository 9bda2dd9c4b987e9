// Internal to platform/: the native backends behind platform::Surface. Surface::Impl holds
// one of them and each Surface method switches on the backend (platform/surface.cpp; no class
// hierarchy). Every backend has the same free functions, no-ops where it has nothing to do.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/surface.hpp"

namespace stripview::platform {

struct HeadlessEgl;    // platform/headless_egl.cpp
struct X11Window;      // platform/x11_window.cpp
struct WaylandWindow;  // platform/wayland_window.cpp
struct DrmWindow;      // platform/drm_window.cpp

void destroy(HeadlessEgl* b);
void destroy(X11Window* b);
void destroy(WaylandWindow* b);
void destroy(DrmWindow* b);

// unique_ptr deleters for the incomplete types.
struct BackendDeleter {
    template <typename B>
    void operator()(B* b) const { destroy(b); }
};
template <typename B>
using BackendPtr = std::unique_ptr<B, BackendDeleter>;

BackendPtr<HeadlessEgl> createHeadless(const SurfaceOptions& o);
BackendPtr<X11Window> createX11Window(const SurfaceOptions& o);
BackendPtr<WaylandWindow> createWaylandWindow(const SurfaceOptions& o);
BackendPtr<DrmWindow> createDrmWindow(const SurfaceOptions& o);

#define STRIPVIEW_BACKEND_FUNCTIONS(B)                  \
    void makeCurrent(B& b);                             \
    void present(B& b);                                 \
    void setTitle(B& b, const std::string& title);      \
    std::vector<InputEvent> pollEvents(B& b);           \
    int width(const B& b);                              \
    int height(const B& b);                             \
    std::string describe(const B& b);
STRIPVIEW_BACKEND_FUNCTIONS(HeadlessEgl)
STRIPVIEW_BACKEND_FUNCTIONS(X11Window)
STRIPVIEW_BACKEND_FUNCTIONS(WaylandWindow)
STRIPVIEW_BACKEND_FUNCTIONS(DrmWindow)
#undef STRIPVIEW_BACKEND_FUNCTIONS

}  // namespace stripview::platform
