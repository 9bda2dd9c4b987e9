// The headless EGL backend of platform::Surface (see surface.hpp): no window, an ES 2 context
// made current without a surface or with a 1x1 pbuffer; the caller renders into its own FBO.
// Facts measured on Mesa 22.3 llvmpipe (Debian 12) are named where they decide something.
#include <cstring>
#include <string>
#include <vector>

#include "platform/egl_common.hpp"
#include "platform/surface_backends.hpp"

namespace stripview::platform {

struct HeadlessEgl {
    Egl egl;
    int width = 1, height = 1;
    std::string description;
};

namespace {

// Opens the display `which` asks for (Auto: the first that initialises, in the order of
// surface.hpp), or throws listing why each one failed.
std::string openDisplay(Egl& egl, HeadlessDisplay which) {
    const bool any = which == HeadlessDisplay::Auto;
    std::vector<std::string> failures;
    auto attempt = [&](EGLDisplay d, const std::string& name) {
        std::string why;
        if (egl.tryInitialize(d, &why)) return true;
        failures.push_back(name + ": " + why);
        return false;
    };
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    const bool platformBase = getPlatformDisplay && hasEglExtension(client, "EGL_EXT_platform_base");
    if (!platformBase && which != HeadlessDisplay::Default) {
        failures.push_back("EGL_EXT_platform_base missing: no surfaceless or device display");
    }

    if (platformBase && (any || which == HeadlessDisplay::Surfaceless)) {
        if (hasEglExtension(client, "EGL_MESA_platform_surfaceless")) {
            if (attempt(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                        "surfaceless"))
                return "surfaceless";
        } else {
            failures.push_back("surfaceless: EGL_MESA_platform_surfaceless missing");
        }
    }

    if (platformBase && (any || which == HeadlessDisplay::Device)) {
        auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(
            eglGetProcAddress("eglQueryDevicesEXT"));
        if (queryDevices && hasEglExtension(client, "EGL_EXT_platform_device")) {
            EGLDeviceEXT devices[16];
            EGLint count = 0;
            if (!queryDevices(16, devices, &count)) {
                failures.push_back("device: " + eglFailure("eglQueryDevicesEXT"));
                count = 0;
            }
            for (EGLint i = 0; i < count; ++i) {
                const std::string name = "device " + std::to_string(i);
                if (attempt(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), name)) return name;
            }
            if (count == 0) failures.push_back("device: no EGL device");
        } else {
            failures.push_back("device: EGL_EXT_platform_device missing");
        }
    }

    if ((any || which == HeadlessDisplay::Default) && attempt(eglGetDisplay(EGL_DEFAULT_DISPLAY), "default"))
        return "default";

    std::string message = "no EGL display could be initialised:";
    for (const auto& f : failures) message += "\n  " + f;
    throw PlatformError(message);
}

}  // namespace

BackendPtr<HeadlessEgl> createHeadless(const SurfaceOptions& options) {
    BackendPtr<HeadlessEgl> h(new HeadlessEgl);
    h->width = options.width;
    h->height = options.height;
    const std::string platform = openDisplay(h->egl, options.headlessDisplay);  // from here on ~Egl cleans up

    const char* displayExtensions = eglQueryString(h->egl.display, EGL_EXTENSIONS);
    const bool surfaceless =
        !options.forcePbuffer && hasEglExtension(displayExtensions, "EGL_KHR_surfaceless_context");
    // A pbuffer-capable config where there is one, so the same config serves both ways.
    const std::string on = "the " + platform + " display";
    if (!surfaceless || chooseConfig(h->egl.display, {EGL_PBUFFER_BIT}))
        h->egl.createContext({EGL_PBUFFER_BIT}, on);
    else
        h->egl.createContext({EGL_DONT_CARE}, on);
    if (!surfaceless) h->egl.createPbuffer(on);
    h->egl.makeCurrent();
    h->description = h->egl.describe(platform + (surfaceless ? ", surfaceless context" : ", 1x1 pbuffer"));
    return h;
}

void destroy(HeadlessEgl* h) { delete h; }
void makeCurrent(HeadlessEgl& h) { h.egl.makeCurrent(); }
void present(HeadlessEgl&) {}                          // nothing to show
void setTitle(HeadlessEgl&, const std::string&) {}     // no title bar
std::vector<InputEvent> pollEvents(HeadlessEgl&) { return {}; }
int width(const HeadlessEgl& h) { return h.width; }
int height(const HeadlessEgl& h) { return h.height; }
std::string describe(const HeadlessEgl& h) { return h.description; }

}  // namespace stripview::platform
