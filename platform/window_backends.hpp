// Internal to platform/: the window backends behind platform::Window. Window::Impl holds
// one of them and each Window method switches on the backend (no class hierarchy).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/window.hpp"

namespace stripview::platform {

struct X11Window;   // platform/x11_window.cpp
struct DrmWindow;   // platform/drm_window.cpp
struct WaylandWindow;  // platform/wayland_window.cpp

void destroy(X11Window* w);
void destroy(DrmWindow* w);
void destroy(WaylandWindow* w);

// unique_ptr deleters for the incomplete types.
struct BackendDeleter {
    void operator()(X11Window* w) const { destroy(w); }
    void operator()(DrmWindow* w) const { destroy(w); }
    void operator()(WaylandWindow* w) const { destroy(w); }
};

std::unique_ptr<X11Window, BackendDeleter> createX11Window(const WindowOptions& o);
void makeCurrent(X11Window& w);
void present(X11Window& w);
void setTitle(X11Window& w, const std::string& title);
std::vector<InputEvent> pollEvents(X11Window& w);
int width(const X11Window& w);
int height(const X11Window& w);
std::string describe(const X11Window& w);

std::unique_ptr<DrmWindow, BackendDeleter> createDrmWindow(const WindowOptions& o);
void makeCurrent(DrmWindow& w);
void present(DrmWindow& w);
std::vector<InputEvent> pollEvents(DrmWindow& w);
int width(const DrmWindow& w);
int height(const DrmWindow& w);
std::string describe(const DrmWindow& w);

std::unique_ptr<WaylandWindow, BackendDeleter> createWaylandWindow(const WindowOptions& o);
void makeCurrent(WaylandWindow& w);
void present(WaylandWindow& w);
void setTitle(WaylandWindow& w, const std::string& title);
std::vector<InputEvent> pollEvents(WaylandWindow& w);
int width(const WaylandWindow& w);
int height(const WaylandWindow& w);
std::string describe(const WaylandWindow& w);

}  // namespace stripview::platform
