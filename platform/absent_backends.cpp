// The window backends a build leaves out (cmake -DSTRIPVIEW_WITH_X11=OFF, ...; a board needs
// only DRM): asking for one says so and names the backends this build has. Nothing else of
// them can ever be called, since none is created, but platform/surface.cpp links to them.
#include <string>

#include "platform/surface_backends.hpp"

namespace stripview::platform {

namespace {

[[maybe_unused]] std::string builtBackends() {
    std::string list = "headless";
    if (STRIPVIEW_WITH_X11) list += ", x11";
    if (STRIPVIEW_WITH_WAYLAND) list += ", wayland";
    if (STRIPVIEW_WITH_DRM) list += ", drm";
    return list;
}

}  // namespace

#define STRIPVIEW_ABSENT_BACKEND(B, create, name, option)                                                  \
    struct B {};                                                                                          \
    void destroy(B* b) { delete b; }                                                                      \
    BackendPtr<B> create(const SurfaceOptions&) {                                                         \
        throw PlatformError(std::string(name) + ": this stripview was built without it (" option "=OFF); " \
                            "it has " + builtBackends());                                                  \
    }                                                                                                     \
    void makeCurrent(B&) {}                                                                               \
    void present(B&) {}                                                                                   \
    void setTitle(B&, const std::string&) {}                                                              \
    std::vector<InputEvent> pollEvents(B&) { return {}; }                                                 \
    int width(const B&) { return 0; }                                                                     \
    int height(const B&) { return 0; }                                                                    \
    std::string describe(const B&) { return name; }

#if !STRIPVIEW_WITH_X11
STRIPVIEW_ABSENT_BACKEND(X11Window, createX11Window, "x11", "STRIPVIEW_WITH_X11")
#endif
#if !STRIPVIEW_WITH_WAYLAND
STRIPVIEW_ABSENT_BACKEND(WaylandWindow, createWaylandWindow, "wayland", "STRIPVIEW_WITH_WAYLAND")
#endif
#if !STRIPVIEW_WITH_DRM
STRIPVIEW_ABSENT_BACKEND(DrmWindow, createDrmWindow, "drm", "STRIPVIEW_WITH_DRM")
#endif

#undef STRIPVIEW_ABSENT_BACKEND

}  // namespace stripview::platform
