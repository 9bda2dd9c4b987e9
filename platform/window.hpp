// A window with a GL ES context for the interactive viewer, and its input as plain events.
// Knows nothing of strips: the viewer (src/app/view_command.cpp) maps events to actions.
//
// How to use:
//   platform::Window w = platform::Window::create({WindowBackend::X11, 1280, 720, "stripview"});
//   GlCaps caps = detectCaps(w.procAddress());
//   while (running) {
//       for (const InputEvent& e : w.pollEvents()) ...;   // keys, mouse, resize, close
//       glViewport(0, 0, w.width(), w.height()); ...draw into framebuffer 0...
//       w.present();                                    // eglSwapBuffers
//   }
//
// Backends, chosen at run time: X11 (Xlib + EGL, platform/x11_window.cpp), Wayland
// (xdg-shell + wayland-egl, wayland_window.cpp), DRM/KMS for boards without a window system
// (GBM + EGL, page flips, evdev keys, drm_window.cpp). A backend that cannot start says why.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "platform/context.hpp"

namespace stripview::platform {

enum class WindowBackend { X11, Wayland, Drm };

struct WindowOptions {
    WindowBackend backend = WindowBackend::X11;
    int width = 1280, height = 720;
    std::string title = "stripview";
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

class Window {
public:
    // Throws PlatformError saying why (no display, DISPLAY unset, EGL failure) and which
    // backends to try instead.
    static Window create(const WindowOptions& options);

    void makeCurrent();
    int width() const;
    int height() const;
    void present();
    void setTitle(const std::string& title);
    std::vector<InputEvent> pollEvents();
    void* (*procAddress() const)(const char*);
    std::string describe() const;

    ~Window();
    Window(Window&&) noexcept;
    Window& operator=(Window&&) noexcept;
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    struct Impl;

private:
    explicit Window(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

const char* windowBackendName(WindowBackend b);

}  // namespace stripview::platform
