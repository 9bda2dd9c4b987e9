// The DRM/KMS backend of platform::Surface for boards without a window system: full screen
// on the first connected output through GBM + EGL (EGL_PLATFORM_GBM_KHR, egl_common.hpp), page
// flipping, keys from evdev.
// Needs read/write access to /dev/dri/card* (group video) and /dev/input/event* (group input).
// A display unplugged while it shows (its connector reads disconnected, or a page flip never
// completes) ends present() with a PlatformError, so the viewer exits 1 and says why instead of
// drawing into nothing or blocking: a service manager starts it again on the display there is
// then (examples/kiosk/).
#include "platform/egl_common.hpp"
#include "platform/evdev_keys.hpp"
#include "platform/surface_backends.hpp"

#include <fcntl.h>
#include <gbm.h>
#include <linux/input.h>
#include <poll.h>
#include <unistd.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace stripview::platform {

namespace {

constexpr const char* kOthers = "; try --backend x11 (a desktop) or headless (offscreen, with --screenshot)";

}  // namespace

struct DrmWindow {
    int fd = -1;
    uint32_t connector = 0, crtc = 0;
    drmModeModeInfo mode{};
    drmModeCrtc* savedCrtc = nullptr;
    gbm_device* gbm = nullptr;
    gbm_surface* surface = nullptr;
    gbm_bo* shown = nullptr;
    uint32_t shownFb = 0;
    Egl egl;
    std::vector<int> inputs;  // evdev keyboards
    std::string description;
    std::string output;  // "/dev/dri/card0, 1920x1080": for messages
    std::chrono::steady_clock::time_point connectorChecked{};

    ~DrmWindow() {
        for (int in : inputs) close(in);
        egl.reset();  // before the GBM surface and device it draws on
        if (savedCrtc) {  // give the console its mode back
            drmModeSetCrtc(fd, savedCrtc->crtc_id, savedCrtc->buffer_id, savedCrtc->x, savedCrtc->y, &connector, 1,
                           &savedCrtc->mode);
            drmModeFreeCrtc(savedCrtc);
        }
        if (shownFb) drmModeRmFB(fd, shownFb);
        if (shown) gbm_surface_release_buffer(surface, shown);
        if (surface) gbm_surface_destroy(surface);
        if (gbm) gbm_device_destroy(gbm);
        if (fd >= 0) close(fd);
    }
};

namespace {

// The first card with a connected output: its connector, preferred mode and a CRTC.
void openOutput(DrmWindow& w) {
    std::string tried;
    for (int i = 0; i < 8 && w.fd < 0; ++i) {
        const std::string path = "/dev/dri/card" + std::to_string(i);
        const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC);
        if (fd < 0) {
            if (errno != ENOENT) tried += (tried.empty() ? "" : ", ") + path + ": " + std::strerror(errno);
            continue;
        }
        drmModeRes* res = drmModeGetResources(fd);
        if (!res) {
            tried += (tried.empty() ? "" : ", ") + path + ": no KMS resources";
            close(fd);
            continue;
        }
        for (int c = 0; c < res->count_connectors && w.fd < 0; ++c) {
            drmModeConnector* conn = drmModeGetConnector(fd, res->connectors[c]);
            if (conn && conn->connection == DRM_MODE_CONNECTED && conn->count_modes > 0) {
                w.mode = conn->modes[0];
                for (int m = 0; m < conn->count_modes; ++m)
                    if (conn->modes[m].type & DRM_MODE_TYPE_PREFERRED) w.mode = conn->modes[m];
                drmModeEncoder* enc = conn->encoder_id ? drmModeGetEncoder(fd, conn->encoder_id) : nullptr;
                if (enc && enc->crtc_id) w.crtc = enc->crtc_id;
                else if (res->count_crtcs > 0) w.crtc = res->crtcs[0];
                if (enc) drmModeFreeEncoder(enc);
                w.connector = conn->connector_id;
                w.fd = fd;
                w.output = path + ", " + w.mode.name;
                w.description = w.output;
            }
            if (conn) drmModeFreeConnector(conn);
        }
        drmModeFreeResources(res);
        if (w.fd < 0) {
            tried += (tried.empty() ? "" : ", ") + path + ": no connected output";
            close(fd);
        }
    }
    if (w.fd < 0)
        throw PlatformError("drm: no usable DRM device (" + (tried.empty() ? std::string("no /dev/dri/card*") : tried) +
                            ")" + kOthers);
}

void openKeyboards(DrmWindow& w) {
    for (int i = 0; i < 32; ++i) {
        const std::string path = "/dev/input/event" + std::to_string(i);
        const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) continue;
        unsigned long keys[KEY_MAX / (8 * sizeof(unsigned long)) + 1] = {};
        ioctl(fd, EVIOCGBIT(EV_KEY, sizeof keys), keys);
        const bool hasQ = keys[KEY_Q / (8 * sizeof(unsigned long))] & (1UL << (KEY_Q % (8 * sizeof(unsigned long))));
        if (hasQ) w.inputs.push_back(fd);
        else close(fd);
    }
}

uint32_t framebufferFor(DrmWindow& w, gbm_bo* bo) {
    uint32_t fb = 0;
    const uint32_t handle = gbm_bo_get_handle(bo).u32, stride = gbm_bo_get_stride(bo);
    if (drmModeAddFB(w.fd, gbm_bo_get_width(bo), gbm_bo_get_height(bo), 24, 32, stride, handle, &fb) != 0)
        throw PlatformError(std::string("drm: drmModeAddFB failed: ") + std::strerror(errno));
    return fb;
}

void onFlip(int, unsigned, unsigned, unsigned, void* data) { *static_cast<bool*>(data) = false; }

// Once a second: the connector's state as the kernel last probed it (hotplug interrupts update
// it; drmModeGetConnectorCurrent does not probe, so it costs no EDID read).
void checkConnected(DrmWindow& w) {
    const auto now = std::chrono::steady_clock::now();
    if (now - w.connectorChecked < std::chrono::seconds(1)) return;
    w.connectorChecked = now;
    drmModeConnector* conn = drmModeGetConnectorCurrent(w.fd, w.connector);
    const bool gone = conn && conn->connection == DRM_MODE_DISCONNECTED;
    if (conn) drmModeFreeConnector(conn);
    if (gone) throw PlatformError("drm: the display was unplugged (" + w.output + ")");
}

}  // namespace

BackendPtr<DrmWindow> createDrmWindow(const SurfaceOptions&) {
    BackendPtr<DrmWindow> w(new DrmWindow);
    openOutput(*w);
    w->gbm = gbm_create_device(w->fd);
    if (!w->gbm) throw PlatformError("drm: gbm_create_device failed");
    w->surface = gbm_surface_create(w->gbm, w->mode.hdisplay, w->mode.vdisplay, GBM_FORMAT_XRGB8888,
                                    GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING);
    if (!w->surface) throw PlatformError("drm: gbm_surface_create failed");

    w->egl.initialize(platformDisplay(EGL_PLATFORM_GBM_KHR, w->gbm), "drm (GBM platform)", kOthers);
    // The config whose native visual is the GBM surface's format: XRGB8888, so no alpha.
    w->egl.createContext({EGL_WINDOW_BIT, 0, EGLint(GBM_FORMAT_XRGB8888)}, "drm");
    w->egl.createWindowSurface(reinterpret_cast<EGLNativeWindowType>(w->surface), "drm");
    w->egl.makeCurrent("drm");
    w->savedCrtc = drmModeGetCrtc(w->fd, w->crtc);
    openKeyboards(*w);
    w->description = w->egl.describe("drm " + w->description + ", " + std::to_string(w->inputs.size()) +
                                      " keyboard(s)");
    return w;
}

void destroy(DrmWindow* w) { delete w; }
void makeCurrent(DrmWindow& w) { w.egl.makeCurrent("drm"); }
int width(const DrmWindow& w) { return w.mode.hdisplay; }
int height(const DrmWindow& w) { return w.mode.vdisplay; }
void setTitle(DrmWindow&, const std::string&) {}  // a KMS screen has no title bar
std::string describe(const DrmWindow& w) { return w.description; }

void present(DrmWindow& w) {
    w.egl.swapBuffers();
    gbm_bo* next = gbm_surface_lock_front_buffer(w.surface);
    if (!next) throw PlatformError("drm: gbm_surface_lock_front_buffer failed");
    const uint32_t fb = framebufferFor(w, next);
    if (!w.shown) {  // the first frame sets the mode; later ones flip on vblank
        if (drmModeSetCrtc(w.fd, w.crtc, fb, 0, 0, &w.connector, 1, &w.mode) != 0)
            throw PlatformError(std::string("drm: drmModeSetCrtc failed: ") + std::strerror(errno));
    } else {
        bool pending = true;
        if (drmModePageFlip(w.fd, w.crtc, fb, DRM_MODE_PAGE_FLIP_EVENT, &pending) != 0)
            throw PlatformError(std::string("drm: drmModePageFlip failed: ") + std::strerror(errno));
        drmEventContext events{};
        events.version = 2;
        events.page_flip_handler = onFlip;
        // drmHandleEvent blocks in read(2) until an event: a flip that never completes (an
        // unplugged display whose CRTC the driver stopped) would hang the viewer, keys included.
        while (pending) {
            pollfd p{w.fd, POLLIN, 0};
            const int ready = poll(&p, 1, 1000);
            if (ready < 0 && errno == EINTR) continue;
            if (ready <= 0)
                throw PlatformError("drm: no page flip within 1 s on " + w.output + " (display unplugged?)");
            drmHandleEvent(w.fd, &events);
        }
        drmModeRmFB(w.fd, w.shownFb);
        gbm_surface_release_buffer(w.surface, w.shown);
    }
    w.shown = next;
    w.shownFb = fb;
    checkConnected(w);
}

std::vector<InputEvent> pollEvents(DrmWindow& w) {
    std::vector<InputEvent> events;
    for (int fd : w.inputs) {
        input_event ev;
        while (read(fd, &ev, sizeof ev) == ssize_t(sizeof ev)) {
            if (ev.type != EV_KEY || ev.value == 0) continue;  // presses and repeats
            InputEvent e;
            e.type = InputEvent::KeyDown;
            e.key = keyFromEvdev(ev.code);
            if (e.key) events.push_back(e);
        }
    }
    return events;
}

}  // namespace stripview::platform
