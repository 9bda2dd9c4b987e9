// Headless EGL backend of platform::Context (see context.hpp). Facts measured on Mesa 22.3
// llvmpipe (Debian 12) are named where they decide something.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <GLES2/gl2.h>

#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include "platform/context.hpp"

namespace stripview::platform {

namespace {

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

std::string eglFailure(const char* what) {
    const EGLint e = eglGetError();
    std::ostringstream s;
    s << what << " failed: " << eglErrorName(e) << " (0x" << std::hex << e << ")";
    return s.str();
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
        const bool startOk = p == list || p[-1] == ' ';
        const bool endOk = p[n] == ' ' || p[n] == '\0';
        if (startOk && endOk) return true;
    }
    return false;
}

// eglInitialize/eglTerminate are not reference counted (EGL 1.5 without
// EGL_KHR_display_reference), and Mesa returns the same EGLDisplay for the same platform and
// native display: two Contexts share it, so the last one out terminates it.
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

void* getProc(const char* name) {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
}

struct OpenedDisplay {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string platform;
};

// Initialises a display and keeps it, or records why not.
bool tryInitialize(EGLDisplay d, const char* platform, OpenedDisplay& out,
                   std::vector<std::string>& failures) {
    if (d == EGL_NO_DISPLAY) {
        const bool isDefault = std::strcmp(platform, "default") == 0;
        failures.push_back(std::string(platform) + ": " +
                           eglFailure(isDefault ? "eglGetDisplay" : "eglGetPlatformDisplayEXT"));
        return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) {
        failures.push_back(std::string(platform) + ": " + eglFailure("eglInitialize"));
        return false;
    }
    out.display = d;
    out.platform = platform;
    return true;
}

OpenedDisplay openDisplay(HeadlessDisplay which) {
    const bool any = which == HeadlessDisplay::Auto;
    std::vector<std::string> failures;
    OpenedDisplay out;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    const bool platformBase = getPlatformDisplay && hasExtension(client, "EGL_EXT_platform_base");
    if (!platformBase && which != HeadlessDisplay::Default) {
        failures.push_back("EGL_EXT_platform_base missing: no surfaceless or device display");
    }

    if (platformBase && (any || which == HeadlessDisplay::Surfaceless)) {
        if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
            EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                              nullptr);
            if (tryInitialize(d, "surfaceless", out, failures)) return out;
        } else {
            failures.push_back("surfaceless: EGL_MESA_platform_surfaceless missing");
        }
    }

    if (platformBase && (any || which == HeadlessDisplay::Device)) {
        auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(
            eglGetProcAddress("eglQueryDevicesEXT"));
        if (queryDevices && hasExtension(client, "EGL_EXT_platform_device")) {
            EGLDeviceEXT devices[16];
            EGLint count = 0;
            if (!queryDevices(16, devices, &count)) {
                failures.push_back("device: " + eglFailure("eglQueryDevicesEXT"));
                count = 0;
            }
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                const std::string name = "device " + std::to_string(i);
                if (tryInitialize(d, name.c_str(), out, failures)) return out;
            }
            if (count == 0) failures.push_back("device: no EGL device");
        } else {
            failures.push_back("device: EGL_EXT_platform_device missing");
        }
    }

    if (any || which == HeadlessDisplay::Default) {
        EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        if (tryInitialize(d, "default", out, failures)) return out;
    }

    std::string message = "no EGL display could be initialised:";
    for (const auto& f : failures) message += "\n  " + f;
    throw PlatformError(message);
}

EGLint configAttrib(EGLDisplay d, EGLConfig c, EGLint name) {
    EGLint v = 0;
    eglGetConfigAttrib(d, c, name, &v);
    return v;
}

// Mesa 22.3 llvmpipe: without explicit sizes eglChooseConfig returned RGB565, and with
// ">= 8" the list starts with 10-10-10-2 configs; so sizes are requested and then matched
// exactly (8/8/8/8, depth >= 24).
EGLConfig chooseConfig(EGLDisplay d, EGLint surfaceType) {
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT,
                              EGL_SURFACE_TYPE,    surfaceType,
                              EGL_RED_SIZE,        8,
                              EGL_GREEN_SIZE,      8,
                              EGL_BLUE_SIZE,       8,
                              EGL_ALPHA_SIZE,      8,
                              EGL_DEPTH_SIZE,      24,
                              EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(d, attribs, nullptr, 0, &count)) {
        throw PlatformError(eglFailure("eglChooseConfig"));
    }
    std::vector<EGLConfig> configs(static_cast<size_t>(count));
    if (count > 0 && !eglChooseConfig(d, attribs, configs.data(), count, &count)) {
        throw PlatformError(eglFailure("eglChooseConfig"));
    }
    for (EGLConfig c : configs) {
        if (configAttrib(d, c, EGL_RED_SIZE) == 8 && configAttrib(d, c, EGL_GREEN_SIZE) == 8 &&
            configAttrib(d, c, EGL_BLUE_SIZE) == 8 && configAttrib(d, c, EGL_ALPHA_SIZE) == 8) {
            return c;
        }
    }
    return nullptr;
}

std::string glString(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "(null)";
}

}  // namespace

struct Context::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;  // EGL_NO_SURFACE when surfaceless
    int width = 1, height = 1;
    std::string description;

    ~Impl() {
        if (display == EGL_NO_DISPLAY) return;
        if (eglGetCurrentContext() == context) {
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        releaseDisplay(display);
    }
};

Context Context::create(const ContextOptions& options) {
    if (options.backend != Backend::Headless) {
        throw PlatformError("Context::create: only Backend::Headless is built");
    }
    if (options.width <= 0 || options.height <= 0) {
        throw PlatformError("Context::create: width and height must be > 0, got " +
                            std::to_string(options.width) + "x" + std::to_string(options.height));
    }
    auto impl = std::make_unique<Impl>();
    impl->width = options.width;
    impl->height = options.height;

    const OpenedDisplay opened = openDisplay(options.headlessDisplay);
    impl->display = opened.display;
    retainDisplay(impl->display);  // from here on ~Impl cleans up

    if (!eglBindAPI(EGL_OPENGL_ES_API)) throw PlatformError(eglFailure("eglBindAPI(ES)"));

    const char* displayExtensions = eglQueryString(impl->display, EGL_EXTENSIONS);
    const bool surfaceless = !options.forcePbuffer &&
                             hasExtension(displayExtensions, "EGL_KHR_surfaceless_context");
    EGLConfig config = chooseConfig(impl->display, EGL_PBUFFER_BIT);
    if (!config && surfaceless) config = chooseConfig(impl->display, EGL_DONT_CARE);
    if (!config) {
        throw PlatformError("eglChooseConfig: no RGBA 8/8/8/8 + depth 24 ES2 config on the " +
                            opened.platform + " display");
    }

    const EGLint contextAttribs[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
    impl->context = eglCreateContext(impl->display, config, EGL_NO_CONTEXT, contextAttribs);
    if (impl->context == EGL_NO_CONTEXT) {
        throw PlatformError(eglFailure("eglCreateContext(ES 2)"));
    }
    if (!surfaceless) {
        const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        impl->surface = eglCreatePbufferSurface(impl->display, config, pbufferAttribs);
        if (impl->surface == EGL_NO_SURFACE) {
            throw PlatformError(eglFailure("eglCreatePbufferSurface(1x1)"));
        }
    }
    if (!eglMakeCurrent(impl->display, impl->surface, impl->surface, impl->context)) {
        throw PlatformError(eglFailure(surfaceless ? "eglMakeCurrent(surfaceless)"
                                                   : "eglMakeCurrent(pbuffer)"));
    }

    std::ostringstream d;
    d << "EGL " << eglQueryString(impl->display, EGL_VERSION) << " ("
      << eglQueryString(impl->display, EGL_VENDOR) << "), platform " << opened.platform
      << (surfaceless ? ", surfaceless context" : ", 1x1 pbuffer") << ", config R"
      << configAttrib(impl->display, config, EGL_RED_SIZE) << "G"
      << configAttrib(impl->display, config, EGL_GREEN_SIZE) << "B"
      << configAttrib(impl->display, config, EGL_BLUE_SIZE) << "A"
      << configAttrib(impl->display, config, EGL_ALPHA_SIZE) << " D"
      << configAttrib(impl->display, config, EGL_DEPTH_SIZE) << "; GL_VERSION "
      << glString(GL_VERSION) << "; GL_RENDERER " << glString(GL_RENDERER)
      << "; GL_SHADING_LANGUAGE_VERSION " << glString(GL_SHADING_LANGUAGE_VERSION);
    impl->description = d.str();
    return Context(std::move(impl));
}

Context::Context(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Context::~Context() = default;
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;

const Context::Impl& Context::impl() const {
    if (!impl_) throw PlatformError("use of a moved-from platform::Context");
    return *impl_;
}

void Context::makeCurrent() {
    const Impl& i = impl();
    if (!eglMakeCurrent(i.display, i.surface, i.surface, i.context)) {
        throw PlatformError(eglFailure("eglMakeCurrent"));
    }
}

int Context::width() const { return impl().width; }
int Context::height() const { return impl().height; }
unsigned Context::defaultFramebuffer() const {
    impl();
    return 0;
}
void Context::present() { impl(); }  // headless: nothing to show

void* (*Context::procAddress() const)(const char*) {
    impl();
    return &getProc;
}

std::string Context::describe() const { return impl().description; }

}  // namespace stripview::platform
