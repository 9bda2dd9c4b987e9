// The Wayland window backend of platform::Surface: wl_compositor + xdg-shell toplevel,
// wayland-egl surface, EGL on the Wayland platform (platform/egl_common.hpp), GLES 2; keys and
// pointer from wl_seat (evdev key codes).
#include "platform/egl_common.hpp"
#include "platform/evdev_keys.hpp"
#include "platform/surface_backends.hpp"

#include <poll.h>
#include <unistd.h>
#include <wayland-client.h>
#include <wayland-egl.h>

#include <cstdlib>
#include <cstring>

#include "io/text.hpp"
#include "xdg-shell-client-protocol.h"

namespace stripview::platform {

namespace {
constexpr const char* kTryX11OrHeadless = "; try --backend x11 (XWayland) or headless";
}

struct WaylandWindow {
    wl_display* display = nullptr;
    wl_registry* registry = nullptr;
    wl_compositor* compositor = nullptr;
    xdg_wm_base* wmBase = nullptr;
    wl_seat* seat = nullptr;
    wl_keyboard* keyboard = nullptr;
    wl_pointer* pointer = nullptr;
    wl_surface* surface = nullptr;
    xdg_surface* xdgSurface = nullptr;
    xdg_toplevel* toplevel = nullptr;
    wl_egl_window* eglWindow = nullptr;
    Egl egl;
    int width = 0, height = 0;
    bool configured = false;
    int pointerX = 0, pointerY = 0;
    std::vector<InputEvent> pending;
    std::string description;

    ~WaylandWindow() {
        egl.reset();  // before the wl_egl_window and the connection it draws on
        if (eglWindow) wl_egl_window_destroy(eglWindow);
        if (toplevel) xdg_toplevel_destroy(toplevel);
        if (xdgSurface) xdg_surface_destroy(xdgSurface);
        if (surface) wl_surface_destroy(surface);
        if (keyboard) wl_keyboard_destroy(keyboard);
        if (pointer) wl_pointer_destroy(pointer);
        if (seat) wl_seat_destroy(seat);
        if (wmBase) xdg_wm_base_destroy(wmBase);
        if (compositor) wl_compositor_destroy(compositor);
        if (registry) wl_registry_destroy(registry);
        if (display) wl_display_disconnect(display);
    }
};

namespace {

WaylandWindow& self(void* data) { return *static_cast<WaylandWindow*>(data); }

// --- input ------------------------------------------------------------------------------
void keyboardKeymap(void*, wl_keyboard*, uint32_t, int32_t fd, uint32_t) { close(fd); }
void keyboardEnter(void*, wl_keyboard*, uint32_t, wl_surface*, wl_array*) {}
void keyboardLeave(void*, wl_keyboard*, uint32_t, wl_surface*) {}
void keyboardKey(void* data, wl_keyboard*, uint32_t, uint32_t, uint32_t key, uint32_t state) {
    if (state != WL_KEYBOARD_KEY_STATE_PRESSED) return;
    InputEvent e;
    e.type = InputEvent::KeyDown;
    e.key = keyFromEvdev(int(key));
    if (e.key) self(data).pending.push_back(e);
}
void keyboardModifiers(void*, wl_keyboard*, uint32_t, uint32_t, uint32_t, uint32_t, uint32_t) {}
void keyboardRepeat(void*, wl_keyboard*, int32_t, int32_t) {}
const wl_keyboard_listener kKeyboard = {keyboardKeymap, keyboardEnter, keyboardLeave,
                                        keyboardKey,    keyboardModifiers, keyboardRepeat};

void pointerEnter(void*, wl_pointer*, uint32_t, wl_surface*, wl_fixed_t, wl_fixed_t) {}
void pointerLeave(void*, wl_pointer*, uint32_t, wl_surface*) {}
void pointerMotion(void* data, wl_pointer*, uint32_t, wl_fixed_t x, wl_fixed_t y) {
    WaylandWindow& w = self(data);
    w.pointerX = wl_fixed_to_int(x);
    w.pointerY = wl_fixed_to_int(y);
    InputEvent e;
    e.type = InputEvent::Motion;
    e.x = w.pointerX;
    e.y = w.pointerY;
    w.pending.push_back(e);
}
void pointerButton(void* data, wl_pointer*, uint32_t, uint32_t, uint32_t button, uint32_t state) {
    WaylandWindow& w = self(data);
    InputEvent e;
    e.type = state == WL_POINTER_BUTTON_STATE_PRESSED ? InputEvent::ButtonDown : InputEvent::ButtonUp;
    e.button = button == BTN_LEFT ? 1 : button == BTN_MIDDLE ? 2 : button == BTN_RIGHT ? 3 : 0;
    e.x = w.pointerX;
    e.y = w.pointerY;
    if (e.button) w.pending.push_back(e);
}
void pointerAxis(void* data, wl_pointer*, uint32_t, uint32_t axis, wl_fixed_t value) {
    if (axis != WL_POINTER_AXIS_VERTICAL_SCROLL) return;
    InputEvent e;
    e.type = InputEvent::Wheel;
    e.wheel = wl_fixed_to_double(value) < 0 ? 1 : -1;  // scrolling up (negative) moves closer
    self(data).pending.push_back(e);
}
void pointerFrame(void*, wl_pointer*) {}
void pointerAxisSource(void*, wl_pointer*, uint32_t) {}
void pointerAxisStop(void*, wl_pointer*, uint32_t, uint32_t) {}
void pointerAxisDiscrete(void*, wl_pointer*, uint32_t, int32_t) {}
const wl_pointer_listener kPointer = {pointerEnter, pointerLeave, pointerMotion, pointerButton, pointerAxis,
                                      pointerFrame, pointerAxisSource, pointerAxisStop, pointerAxisDiscrete,
                                      nullptr /* axis_value120: wl_seat v8, we bind v5 at most */};

void seatCapabilities(void* data, wl_seat* seat, uint32_t caps) {
    WaylandWindow& w = self(data);
    if ((caps & WL_SEAT_CAPABILITY_KEYBOARD) && !w.keyboard) {
        w.keyboard = wl_seat_get_keyboard(seat);
        wl_keyboard_add_listener(w.keyboard, &kKeyboard, data);
    }
    if ((caps & WL_SEAT_CAPABILITY_POINTER) && !w.pointer) {
        w.pointer = wl_seat_get_pointer(seat);
        wl_pointer_add_listener(w.pointer, &kPointer, data);
    }
}
void seatName(void*, wl_seat*, const char*) {}
const wl_seat_listener kSeat = {seatCapabilities, seatName};

// --- shell ------------------------------------------------------------------------------
void wmPing(void*, xdg_wm_base* base, uint32_t serial) { xdg_wm_base_pong(base, serial); }
const xdg_wm_base_listener kWmBase = {wmPing};

void surfaceConfigure(void* data, xdg_surface* s, uint32_t serial) {
    xdg_surface_ack_configure(s, serial);
    self(data).configured = true;
}
const xdg_surface_listener kXdgSurface = {surfaceConfigure};

void toplevelConfigure(void* data, xdg_toplevel*, int32_t width, int32_t height, wl_array*) {
    WaylandWindow& w = self(data);
    if (width <= 0 || height <= 0 || (width == w.width && height == w.height)) return;  // 0: our choice
    w.width = width;
    w.height = height;
    if (w.eglWindow) wl_egl_window_resize(w.eglWindow, width, height, 0, 0);
    InputEvent e;
    e.type = InputEvent::Resize;
    e.x = width;
    e.y = height;
    w.pending.push_back(e);
}
void toplevelClose(void* data, xdg_toplevel*) {
    InputEvent e;
    e.type = InputEvent::Close;
    self(data).pending.push_back(e);
}
// configure_bounds (v4) and wm_capabilities (v5) are never sent: xdg_wm_base is bound at v1.
const xdg_toplevel_listener kToplevel = {toplevelConfigure, toplevelClose, nullptr, nullptr};

void registryGlobal(void* data, wl_registry* registry, uint32_t name, const char* interface, uint32_t version) {
    WaylandWindow& w = self(data);
    if (std::strcmp(interface, wl_compositor_interface.name) == 0)
        w.compositor = static_cast<wl_compositor*>(wl_registry_bind(registry, name, &wl_compositor_interface, 1));
    else if (std::strcmp(interface, xdg_wm_base_interface.name) == 0) {
        w.wmBase = static_cast<xdg_wm_base*>(wl_registry_bind(registry, name, &xdg_wm_base_interface, 1));
        xdg_wm_base_add_listener(w.wmBase, &kWmBase, data);
    } else if (std::strcmp(interface, wl_seat_interface.name) == 0 && !w.seat) {
        w.seat = static_cast<wl_seat*>(wl_registry_bind(registry, name, &wl_seat_interface, std::min(version, 5u)));
        wl_seat_add_listener(w.seat, &kSeat, data);
    }
}
void registryRemove(void*, wl_registry*, uint32_t) {}
const wl_registry_listener kRegistry = {registryGlobal, registryRemove};

}  // namespace

BackendPtr<WaylandWindow> createWaylandWindow(const SurfaceOptions& o) {
    BackendPtr<WaylandWindow> w(new WaylandWindow);
    const char* name = std::getenv("WAYLAND_DISPLAY");
    // libwayland prints its own line when it has no XDG_RUNTIME_DIR to find the socket in
    // (an absolute WAYLAND_DISPLAY needs none): say it once, ourselves.
    const char* runtimeDir = std::getenv("XDG_RUNTIME_DIR");
    if ((!runtimeDir || !*runtimeDir) && !(name && name[0] == '/'))
        throw PlatformError(std::string("wayland: XDG_RUNTIME_DIR is not set, so the compositor's socket cannot be "
                                        "found") + kTryX11OrHeadless);
    w->display = wl_display_connect(nullptr);
    if (!w->display)
        throw PlatformError("wayland: cannot connect to '" + printable(name ? name : "wayland-0", 100) +
                            "' (WAYLAND_DISPLAY, XDG_RUNTIME_DIR)" + kTryX11OrHeadless);
    w->registry = wl_display_get_registry(w->display);
    wl_registry_add_listener(w->registry, &kRegistry, w.get());
    wl_display_roundtrip(w->display);
    if (!w->compositor || !w->wmBase) throw PlatformError(std::string("wayland: the compositor has no xdg-shell") + kTryX11OrHeadless);

    w->width = o.width;
    w->height = o.height;
    w->surface = wl_compositor_create_surface(w->compositor);
    w->xdgSurface = xdg_wm_base_get_xdg_surface(w->wmBase, w->surface);
    xdg_surface_add_listener(w->xdgSurface, &kXdgSurface, w.get());
    w->toplevel = xdg_surface_get_toplevel(w->xdgSurface);
    xdg_toplevel_add_listener(w->toplevel, &kToplevel, w.get());
    xdg_toplevel_set_title(w->toplevel, o.title.c_str());
    xdg_toplevel_set_app_id(w->toplevel, "stripview");
    wl_surface_commit(w->surface);
    while (!w->configured && wl_display_dispatch(w->display) != -1) {
    }
    w->pending.clear();  // the first configure is the initial size, not a resize

    w->eglWindow = wl_egl_window_create(w->surface, w->width, w->height);
    w->egl.initialize(platformDisplay(EGL_PLATFORM_WAYLAND_KHR, w->display), "wayland", kTryX11OrHeadless);
    w->egl.createContext({EGL_WINDOW_BIT}, "wayland");
    w->egl.createWindowSurface(reinterpret_cast<EGLNativeWindowType>(w->eglWindow), "wayland");
    w->egl.makeCurrent("wayland");
    w->description = w->egl.describe("wayland " + printable(name ? name : "wayland-0", 100));
    return w;
}

void destroy(WaylandWindow* w) { delete w; }
void makeCurrent(WaylandWindow& w) { w.egl.makeCurrent("wayland"); }
int width(const WaylandWindow& w) { return w.width; }
int height(const WaylandWindow& w) { return w.height; }
void present(WaylandWindow& w) { w.egl.swapBuffers(); }
void setTitle(WaylandWindow& w, const std::string& title) { xdg_toplevel_set_title(w.toplevel, title.c_str()); }
std::string describe(const WaylandWindow& w) { return w.description; }

std::vector<InputEvent> pollEvents(WaylandWindow& w) {
    // Read what has arrived without blocking, then run the listeners.
    while (wl_display_prepare_read(w.display) != 0) wl_display_dispatch_pending(w.display);
    wl_display_flush(w.display);
    pollfd p{wl_display_get_fd(w.display), POLLIN, 0};
    if (poll(&p, 1, 0) > 0) wl_display_read_events(w.display);
    else wl_display_cancel_read(w.display);
    wl_display_dispatch_pending(w.display);
    std::vector<InputEvent> events;
    events.swap(w.pending);
    return events;
}

}  // namespace stripview::platform
