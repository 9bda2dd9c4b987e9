// The X11 window backend of platform::Surface: an Xlib window, EGL on its X11 display
// (platform/egl_common.hpp), GLES 2 context.
#include "platform/egl_common.hpp"
#include "platform/surface_backends.hpp"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include <cstdlib>

#include "io/text.hpp"

namespace stripview::platform {

namespace {
constexpr const char* kTryHeadless = "; try --backend headless (offscreen, with --screenshot)";
}  // namespace

struct X11Window {
    ::Display* x = nullptr;
    ::Window window = 0;
    Atom wmDelete = 0;
    Egl egl;
    int width = 0, height = 0;
    std::string description;

    ~X11Window() {
        egl.reset();  // before the window and the connection it draws on
        if (x) {
            if (window) XDestroyWindow(x, window);
            XCloseDisplay(x);
        }
    }
};

BackendPtr<X11Window> createX11Window(const SurfaceOptions& o) {
    BackendPtr<X11Window> impl(new X11Window);
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name) throw PlatformError(std::string("x11: DISPLAY is not set (no X server)") + kTryHeadless);
    impl->x = XOpenDisplay(name);
    if (!impl->x) throw PlatformError("x11: cannot open display '" + printable(name, 100) + "'" + kTryHeadless);

    const int screen = DefaultScreen(impl->x);
    XSetWindowAttributes attributes{};
    attributes.event_mask = KeyPressMask | ButtonPressMask | ButtonReleaseMask | PointerMotionMask |
                            StructureNotifyMask | ExposureMask;
    impl->window = XCreateWindow(impl->x, RootWindow(impl->x, screen), 0, 0, unsigned(o.width), unsigned(o.height), 0,
                                 CopyFromParent, InputOutput, CopyFromParent, CWEventMask, &attributes);
    impl->wmDelete = XInternAtom(impl->x, "WM_DELETE_WINDOW", False);
    XSetWMProtocols(impl->x, impl->window, &impl->wmDelete, 1);
    XStoreName(impl->x, impl->window, o.title.c_str());
    XMapWindow(impl->x, impl->window);
    XFlush(impl->x);

    impl->egl.initialize(platformDisplay(EGL_PLATFORM_X11_KHR, impl->x), "x11", kTryHeadless);
    impl->egl.createContext({EGL_WINDOW_BIT}, "x11");
    impl->egl.createWindowSurface(static_cast<EGLNativeWindowType>(impl->window), "x11");
    impl->egl.makeCurrent("x11");
    impl->width = o.width;
    impl->height = o.height;
    impl->description = impl->egl.describe("x11 " + printable(name, 100));
    return impl;
}

void destroy(X11Window* w) { delete w; }
void makeCurrent(X11Window& w) { w.egl.makeCurrent("x11"); }
int width(const X11Window& w) { return w.width; }
int height(const X11Window& w) { return w.height; }
void present(X11Window& w) { w.egl.swapBuffers(); }
void setTitle(X11Window& w, const std::string& title) {
    XStoreName(w.x, w.window, title.c_str());
    XFlush(w.x);
}
std::string describe(const X11Window& w) { return w.description; }

std::vector<InputEvent> pollEvents(X11Window& w) {
    std::vector<InputEvent> events;
    while (XPending(w.x)) {
        XEvent xe;
        XNextEvent(w.x, &xe);
        InputEvent e;
        switch (xe.type) {
            case KeyPress: {
                char text[8] = {};
                KeySym sym = 0;
                const int n = XLookupString(&xe.xkey, text, sizeof text, &sym, nullptr);
                e.type = InputEvent::KeyDown;
                switch (sym) {
                    case XK_Left: e.key = KeyLeft; break;
                    case XK_Right: e.key = KeyRight; break;
                    case XK_Up: e.key = KeyUp; break;
                    case XK_Down: e.key = KeyDown; break;
                    case XK_Home: e.key = KeyHome; break;
                    case XK_End: e.key = KeyEnd; break;
                    case XK_Page_Up: e.key = KeyPageUp; break;
                    case XK_Page_Down: e.key = KeyPageDown; break;
                    case XK_Escape: e.key = KeyEscape; break;
                    default: e.key = n > 0 ? static_cast<unsigned char>(text[0]) : 0;
                }
                e.shift = xe.xkey.state & ShiftMask;
                e.ctrl = xe.xkey.state & ControlMask;
                if (e.key) events.push_back(e);
                break;
            }
            case ButtonPress:
            case ButtonRelease:
                e.x = xe.xbutton.x;
                e.y = xe.xbutton.y;
                e.shift = xe.xbutton.state & ShiftMask;
                e.ctrl = xe.xbutton.state & ControlMask;
                if (xe.xbutton.button == 4 || xe.xbutton.button == 5) {  // X11 reports the wheel as buttons
                    if (xe.type == ButtonPress) {
                        e.type = InputEvent::Wheel;
                        e.wheel = xe.xbutton.button == 4 ? 1 : -1;
                        events.push_back(e);
                    }
                    break;
                }
                e.type = xe.type == ButtonPress ? InputEvent::ButtonDown : InputEvent::ButtonUp;
                e.button = int(xe.xbutton.button);
                events.push_back(e);
                break;
            case MotionNotify:
                e.type = InputEvent::Motion;
                e.x = xe.xmotion.x;
                e.y = xe.xmotion.y;
                e.shift = xe.xmotion.state & ShiftMask;
                events.push_back(e);
                break;
            case ConfigureNotify:
                if (xe.xconfigure.width != w.width || xe.xconfigure.height != w.height) {
                    w.width = xe.xconfigure.width;
                    w.height = xe.xconfigure.height;
                    e.type = InputEvent::Resize;
                    e.x = w.width;
                    e.y = w.height;
                    events.push_back(e);
                }
                break;
            case ClientMessage:
                if (Atom(xe.xclient.data.l[0]) == w.wmDelete) {
                    e.type = InputEvent::Close;
                    events.push_back(e);
                }
                break;
            default: break;
        }
    }
    return events;
}

}  // namespace stripview::platform
