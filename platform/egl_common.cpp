// The EGL every native backend shares (egl_common.hpp).
#include "platform/egl_common.hpp"

#include <GLES2/gl2.h>

#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

namespace stripview::platform {

const char* eglErrorName(EGLint e) {
    switch (e) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
        case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
        case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
        case EGL_BAD_DEVICE_EXT: return "EGL_BAD_DEVICE_EXT";
        default: return "unknown EGL error";
    }
}

std::string eglFailure(const std::string& what) {
    const EGLint e = eglGetError();
    std::ostringstream s;
    s << what << " failed: " << eglErrorName(e) << " (0x" << std::hex << e << ")";
    return s.str();
}

bool hasEglExtension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        const bool startOk = p == list || p[-1] == ' ';
        const bool endOk = p[n] == ' ' || p[n] == '\0';
        if (startOk && endOk) return true;
    }
    return false;
}

EGLDisplay platformDisplay(EGLenum platform, void* native) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get && hasEglExtension(client, "EGL_EXT_platform_base")) {
        const EGLDisplay d = get(platform, native, nullptr);
        if (d != EGL_NO_DISPLAY) return d;  // else the platform's own extension is missing
    }
    return eglGetDisplay(reinterpret_cast<EGLNativeDisplayType>(native));
}

void* eglProc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

namespace {

EGLint configAttrib(EGLDisplay d, EGLConfig c, EGLint name) {
    EGLint v = 0;
    eglGetConfigAttrib(d, c, name, &v);
    return v;
}

bool matches(EGLDisplay d, EGLConfig c, const ConfigRequest& r) {
    return configAttrib(d, c, EGL_RED_SIZE) == 8 && configAttrib(d, c, EGL_GREEN_SIZE) == 8 &&
           configAttrib(d, c, EGL_BLUE_SIZE) == 8 && configAttrib(d, c, EGL_ALPHA_SIZE) == r.alpha &&
           configAttrib(d, c, EGL_DEPTH_SIZE) >= 24 &&
           (r.nativeVisual == 0 || configAttrib(d, c, EGL_NATIVE_VISUAL_ID) == r.nativeVisual);
}

std::mutex displayMutex;
std::map<EGLDisplay, int> displayUsers;

void retainDisplay(EGLDisplay d) {
    std::lock_guard<std::mutex> lock(displayMutex);
    ++displayUsers[d];
}

void releaseDisplay(EGLDisplay d) {
    std::lock_guard<std::mutex> lock(displayMutex);
    auto it = displayUsers.find(d);
    if (it == displayUsers.end()) return;
    if (--it->second == 0) {
        displayUsers.erase(it);
        eglTerminate(d);
        eglReleaseThread();  // and this thread's EGL state with it
    }
}

std::string glString(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "(null)";
}

std::string prefixed(const std::string& who, const std::string& message) {
    return who.empty() ? message : who + ": " + message;
}

}  // namespace

EGLConfig chooseConfig(EGLDisplay d, const ConfigRequest& r) {
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT, EGL_SURFACE_TYPE, r.surfaceType,
                              EGL_RED_SIZE,        8,                  EGL_GREEN_SIZE,   8,
                              EGL_BLUE_SIZE,       8,                  EGL_ALPHA_SIZE,   r.alpha,
                              EGL_DEPTH_SIZE,      24,                 EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(d, attribs, nullptr, 0, &count)) throw PlatformError(eglFailure("eglChooseConfig"));
    std::vector<EGLConfig> configs(static_cast<size_t>(count));
    if (count > 0 && !eglChooseConfig(d, attribs, configs.data(), count, &count))
        throw PlatformError(eglFailure("eglChooseConfig"));
    configs.resize(static_cast<size_t>(count));
    for (EGLConfig c : configs)
        if (matches(d, c, r)) return c;
    return nullptr;
}

bool Egl::tryInitialize(EGLDisplay d, std::string* whyNot) {
    if (d == EGL_NO_DISPLAY) {
        if (whyNot) *whyNot = eglFailure("eglGetPlatformDisplay");
        return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) {
        if (whyNot) *whyNot = eglFailure("eglInitialize");
        return false;
    }
    display = d;
    retainDisplay(d);
    return true;
}

void Egl::initialize(EGLDisplay d, const std::string& who, const std::string& hint) {
    std::string why;
    if (!tryInitialize(d, &why)) throw PlatformError(prefixed(who, why) + hint);
}

void Egl::createContext(const ConfigRequest& request, const std::string& who) {
    config = chooseConfig(display, request);
    if (!config) {
        std::ostringstream s;
        s << "eglChooseConfig: no RGBA 8/8/8/" << request.alpha << " + depth 24 ES 2 config";
        if (request.nativeVisual) s << " with native visual 0x" << std::hex << request.nativeVisual;
        throw PlatformError(prefixed(who, s.str()));
    }
    if (!eglBindAPI(EGL_OPENGL_ES_API)) throw PlatformError(prefixed(who, eglFailure("eglBindAPI(ES)")));
    const EGLint attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
    if (context == EGL_NO_CONTEXT) throw PlatformError(prefixed(who, eglFailure("eglCreateContext(ES 2)")));
}

void Egl::createWindowSurface(EGLNativeWindowType window, const std::string& who) {
    surface = eglCreateWindowSurface(display, config, window, nullptr);
    if (surface == EGL_NO_SURFACE) throw PlatformError(prefixed(who, eglFailure("eglCreateWindowSurface")));
}

void Egl::createPbuffer(const std::string& who) {
    const EGLint attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, attribs);
    if (surface == EGL_NO_SURFACE) throw PlatformError(prefixed(who, eglFailure("eglCreatePbufferSurface(1x1)")));
}

void Egl::makeCurrent(const std::string& who) const {
    if (!eglMakeCurrent(display, surface, surface, context)) {
        const char* what = surface == EGL_NO_SURFACE ? "eglMakeCurrent(surfaceless)" : "eglMakeCurrent";
        throw PlatformError(prefixed(who, eglFailure(what)));
    }
}

void Egl::swapBuffers() const { eglSwapBuffers(display, surface); }

std::string Egl::describe(const std::string& platform) const {
    std::ostringstream d;
    d << "EGL " << eglQueryString(display, EGL_VERSION) << " (" << eglQueryString(display, EGL_VENDOR)
      << "), platform " << platform << ", config R" << configAttrib(display, config, EGL_RED_SIZE) << "G"
      << configAttrib(display, config, EGL_GREEN_SIZE) << "B" << configAttrib(display, config, EGL_BLUE_SIZE)
      << "A" << configAttrib(display, config, EGL_ALPHA_SIZE) << " D"
      << configAttrib(display, config, EGL_DEPTH_SIZE) << "; GL_VERSION " << glString(GL_VERSION)
      << "; GL_RENDERER " << glString(GL_RENDERER) << "; GL_SHADING_LANGUAGE_VERSION "
      << glString(GL_SHADING_LANGUAGE_VERSION);
    return d.str();
}

void Egl::reset() {
    if (display == EGL_NO_DISPLAY) return;
    if (context != EGL_NO_CONTEXT && eglGetCurrentContext() == context)
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    releaseDisplay(display);
    display = EGL_NO_DISPLAY;
    config = nullptr;
    context = EGL_NO_CONTEXT;
    surface = EGL_NO_SURFACE;
}

}  // namespace stripview::platform
