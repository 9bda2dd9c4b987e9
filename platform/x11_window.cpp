// The X11 window backend: Xlib window + EGL on the X11 platform, GLES 2 context.
#include "platform/window_backends.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include <cstdlib>

namespace stripview::platform {

namespace {

std::string eglErrorString() {
    const EGLint e = eglGetError();
    switch (e) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        default: return "EGL error " + std::to_string(e);
    }
}

constexpr const char* kOthers = "; try --backend headless (offscreen, with --screenshot)";

}  // namespace

struct X11Window {
    ::Display* x = nullptr;
    ::Window window = 0;
    Atom wmDelete = 0;
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    int width = 0, height = 0;
    std::string description;

    ~X11Window() {
        if (display != EGL_NO_DISPLAY) {
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
            if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
            eglTerminate(display);
        }
        if (x) {
            if (window) XDestroyWindow(x, window);
            XCloseDisplay(x);
        }
    }
};

std::unique_ptr<X11Window, BackendDeleter> createX11Window(const WindowOptions& o) {
    std::unique_ptr<X11Window, BackendDeleter> impl(new X11Window);
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name) throw PlatformError(std::string("x11: DISPLAY is not set (no X server)") + kOthers);
    impl->x = XOpenDisplay(name);
    if (!impl->x) throw PlatformError(std::string("x11: cannot open display '") + name + "'" + kOthers);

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

    impl->display = eglGetDisplay(reinterpret_cast<EGLNativeDisplayType>(impl->x));
    EGLint major = 0, minor = 0;
    if (impl->display == EGL_NO_DISPLAY || !eglInitialize(impl->display, &major, &minor))
        throw PlatformError("x11: eglInitialize failed: " + eglErrorString() + kOthers);
    // 8/8/8/8 explicitly: Mesa hands out RGB565 otherwise.
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT,
                                       EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                       EGL_DEPTH_SIZE, 24, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(impl->display, configAttributes, &config, 1, &count) || count == 0)
        throw PlatformError("x11: no 8/8/8/8 + depth 24 window config: " + eglErrorString());
    eglBindAPI(EGL_OPENGL_ES_API);
    const EGLint contextAttributes[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
    impl->context = eglCreateContext(impl->display, config, EGL_NO_CONTEXT, contextAttributes);
    if (impl->context == EGL_NO_CONTEXT) throw PlatformError("x11: eglCreateContext failed: " + eglErrorString());
    impl->surface = eglCreateWindowSurface(impl->display, config, static_cast<EGLNativeWindowType>(impl->window), nullptr);
    if (impl->surface == EGL_NO_SURFACE) throw PlatformError("x11: eglCreateWindowSurface failed: " + eglErrorString());
    if (!eglMakeCurrent(impl->display, impl->surface, impl->surface, impl->context))
        throw PlatformError("x11: eglMakeCurrent failed: " + eglErrorString());
    impl->width = o.width;
    impl->height = o.height;
    impl->description = std::string("X11 ") + name + ", EGL " + std::to_string(major) + "." + std::to_string(minor) +
                        " (" + eglQueryString(impl->display, EGL_VENDOR) + ")";
    return impl;
}

void destroy(X11Window* w) { delete w; }
void makeCurrent(X11Window& w) { eglMakeCurrent(w.display, w.surface, w.surface, w.context); }
int width(const X11Window& w) { return w.width; }
int height(const X11Window& w) { return w.height; }
void present(X11Window& w) { eglSwapBuffers(w.display, w.surface); }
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
