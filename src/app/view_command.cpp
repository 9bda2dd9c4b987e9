// `stripview view [FILE]`: the interactive native viewer (the demo chain with no FILE).
// Same scene, defaults and controls as the web viewer where they make sense:
//   space play/pause   left/right step a frame   home/end first/last   l loop
//   + / - zoom x2 / /2   e exact/simplified   r rigid ends   o undeformed overlay
//   n exact/rotated normals   c field colours   m colour map   f fit   1-4 iso/top/front/side
//   s screenshot (stripview-N.png)   q / Esc quit
//   mouse: left drag orbit, right (or shift + left) drag pan, wheel dolly (three.js convention)
// Scripted runs: --frames N (quit after N frames), --screenshot out.png (after the last frame),
// --fps (print frame times), --paused, --time T.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "app/chain_input.hpp"
#include "app/chain_view.hpp"
#include "app/commands.hpp"
#include "app/render_scene.hpp"
#include "chain/results_file.hpp"
#include "platform/surface.hpp"
#include "render/render_target.hpp"

namespace stripview::app {

namespace {

struct ViewArgs {
    std::string input, backend = "auto", screenshot;
    int frames = 0, width = 1280, height = 720;
    double zoom = 100, time = NAN, speed = 1;
    bool fps = false, paused = false, verbose = false;
};

const char* kViews[] = {"iso", "top", "front", "side"};

struct Viewer {
    ChainView view;
    double time = 0, speed = 1;
    bool playing = true, loop = true;
    Orbit orbit;
    bool dragging = false, panning = false;
    int lastX = 0, lastY = 0;
    int screenshots = 0;
    bool quit = false, fitRequested = false;
};

// One key -> one change of the viewer state; returns a line for --verbose.
std::string applyKey(Viewer& v, const ChainInfo& info, int key) {
    const double first = info.frameTimes.front(), last = info.frameTimes.back();
    const double step = info.frameCount() > 1 ? (last - first) / double(info.frameCount() - 1) : 0;
    switch (key) {
        case ' ': v.playing = !v.playing; return v.playing ? "play" : "pause";
        case platform::KeyRight: v.playing = false; v.time = std::min(last, v.time + step); return "next frame";
        case platform::KeyLeft: v.playing = false; v.time = std::max(first, v.time - step); return "previous frame";
        case platform::KeyHome: v.time = first; return "first frame";
        case platform::KeyEnd: v.time = last; return "last frame";
        case 'l': v.loop = !v.loop; return v.loop ? "loop on" : "loop off";
        case '+': case '=': v.view.zoom = std::min(v.view.zoom * 2, 1e6); v.view.autoZoom = false;
            return "zoom " + formatTick(v.view.zoom);
        case '-': v.view.zoom = v.view.zoom / 2; v.view.autoZoom = false; return "zoom " + formatTick(v.view.zoom);
        case 'e': v.view.kinematics.mode = v.view.kinematics.mode == KinematicsMode::Exact ? KinematicsMode::Simplified
                                                                                          : KinematicsMode::Exact;
            return v.view.kinematics.mode == KinematicsMode::Exact ? "exact" : "simplified";
        case 'r': v.view.kinematics.rigidEnds = !v.view.kinematics.rigidEnds;
            return v.view.kinematics.rigidEnds ? "rigid ends" : "no rigid ends";
        case 'o': v.view.undeformedOverlay = !v.view.undeformedOverlay; return "overlay";
        case 'n': v.view.kinematics.normal = v.view.kinematics.normal == NormalMode::Exact ? NormalMode::Rotated
                                                                                         : NormalMode::Exact;
            return v.view.kinematics.normal == NormalMode::Exact ? "exact normals" : "rotated normals";
        case 'c': v.view.fieldColors = !v.view.fieldColors; return "field colours";
        case 'm': v.view.map = v.view.map == ColorMap::Viridis ? ColorMap::CoolWarm : ColorMap::Viridis;
            return colorMapName(v.view.map);
        case 'f': v.fitRequested = true; return "fit";
        case '1': case '2': case '3': case '4': v.view.view = kViews[key - '1']; v.fitRequested = true;
            return "view " + v.view.view;
        case 'q': case platform::KeyEscape: v.quit = true; return "quit";
        default: return "";
    }
}

void applyPointer(Viewer& v, const platform::InputEvent& e, int height) {
    using E = platform::InputEvent;
    if (e.type == E::ButtonDown && (e.button == 1 || e.button == 3)) {
        v.dragging = true;
        v.panning = e.button == 3 || e.shift;
        v.lastX = e.x;
        v.lastY = e.y;
    } else if (e.type == E::ButtonUp) {
        v.dragging = false;
    } else if (e.type == E::Motion && v.dragging) {
        const double dx = double(e.x - v.lastX) / height, dy = double(e.y - v.lastY) / height;
        if (v.panning) orbitPan(v.orbit, dx, dy);
        else orbitRotate(v.orbit, dx, dy);
        v.lastX = e.x;
        v.lastY = e.y;
    } else if (e.type == E::Wheel) {
        orbitDolly(v.orbit, e.wheel);
    }
}

// Where the frames go: a window, or an offscreen target (headless backend).
struct Output {
    std::optional<platform::Surface> surface;
    std::optional<RenderTarget> offscreen;  // the headless surface has nothing to draw into
    int width = 0, height = 0;
};

int runView(const ViewArgs& a) {
    std::unique_ptr<FrameSource> source;
    ChainInputArgs input;
    input.input = a.input;
    const std::string name = chainInputName(input);
    try {
        source = openChainInput(input);
    } catch (const std::exception& e) {
        std::cerr << "stripview view: " << e.what() << "\n";
        return kExitBadInput;
    }
    const ChainInfo& info = source->info();

    std::string backend = a.backend;
    if (backend == "auto") {
        const char* display = std::getenv("DISPLAY");
        if (display && *display) backend = "x11";
        else {
            std::cerr << "stripview view: no display (DISPLAY is not set); try --backend headless with "
                         "--screenshot, or run under X11 (e.g. xvfb-run)\n";
            return kExitFailure;
        }
    }

    Output out;
    out.width = a.width;
    out.height = a.height;
    GlCaps caps;
    try {
        platform::SurfaceOptions o;
        o.backend = backend == "headless" ? platform::Backend::Headless
                    : backend == "x11"    ? platform::Backend::X11
                    : backend == "wayland" ? platform::Backend::Wayland
                                           : platform::Backend::Drm;
        o.width = a.width;
        o.height = a.height;
        out.surface.emplace(platform::Surface::create(o));
        caps = detectCaps(out.surface->procAddress());
        if (out.surface->offscreen()) out.offscreen.emplace(caps, a.width, a.height, 4);
    } catch (const std::exception& e) {
        std::cerr << "stripview view: " << e.what() << "\n";
        return kExitFailure;
    }

    Viewer v;
    v.view.zoom = a.zoom;
    v.view.width = a.width;
    v.view.height = a.height;
    v.speed = a.speed;
    v.playing = !a.paused;
    v.time = std::isnan(a.time) ? info.frameTimes.front() : a.time;

    try {
        StripRenderer renderer(caps);
        const std::vector<SceneMesh> meshes = plateMeshes(info, v.view.tessellation);
        for (const SceneMesh& m : meshes) renderer.addMesh(m.mesh, m.l);
        const FieldRange range = sourceFieldRange(*source);
        FrameCache cache;
        ChainFrame frame = chainFrame(*source, name, v.time, v.view, cache, meshes, &range);
        for (const std::string& w : frame.warnings) std::cerr << "warning: " << w << "\n";
        // The camera is fitted once (and on 'f'): it never jumps between frames.
        v.orbit = orbitFrom(sceneCamera(frame.scene), sceneBounds(frame.scene).radius());
        if (a.verbose) std::cerr << out.surface->describe() << "\n" << renderer.describe() << "\n";

        std::vector<double> frameMs;
        auto previous = std::chrono::steady_clock::now();
        for (int n = 0; !v.quit && (a.frames == 0 || n < a.frames); ++n) {
            if (out.surface) {
                for (const platform::InputEvent& e : out.surface->pollEvents()) {
                    if (e.type == platform::InputEvent::Close) v.quit = true;
                    else if (e.type == platform::InputEvent::KeyDown) {
                        const std::string what = applyKey(v, info, e.key);
                        if (a.verbose && !what.empty()) std::cout << what << std::endl;
                        if (e.key == 's') {
                            const std::string path = "stripview-" + std::to_string(++v.screenshots) + ".png";
                            RenderTarget shot(caps, out.surface->width(), out.surface->height(), 4);
                            shot.bind();
                            frame.scene.width = out.surface->width();
                            frame.scene.height = out.surface->height();
                            drawScene(renderer, frame.scene, cameraFrom(v.orbit), DeformPath::Gpu);
                            Image img = shot.readPixels();
                            drawLegend(img, frame.legend);
                            writePng(img, path);
                            std::cout << "wrote " << path << std::endl;
                        }
                    } else if (e.type == platform::InputEvent::Resize) {
                        out.width = e.x;
                        out.height = e.y;
                    } else {
                        applyPointer(v, e, out.height);
                    }
                }
            }
            const auto now = std::chrono::steady_clock::now();
            const double dt = std::chrono::duration<double>(now - previous).count();
            previous = now;
            if (v.playing && n > 0) {
                v.time += dt * v.speed;
                if (v.time > info.frameTimes.back())
                    v.time = v.loop ? info.frameTimes.front() : info.frameTimes.back();
            }
            v.view.width = out.width;
            v.view.height = out.height;
            frame = chainFrame(*source, name, v.time, v.view, cache, meshes, &range);
            if (v.fitRequested) {
                v.orbit = orbitFrom(sceneCamera(frame.scene), sceneBounds(frame.scene).radius());
                v.fitRequested = false;
            }
            const auto start = std::chrono::steady_clock::now();
            if (out.offscreen) out.offscreen->bind();
            else {
                glBindFramebuffer(GL_FRAMEBUFFER, out.surface->framebuffer());
                glViewport(0, 0, out.width, out.height);
            }
            const DrawStats stats = drawScene(renderer, frame.scene, cameraFrom(v.orbit), DeformPath::Gpu);
            glFinish();
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            frameMs.push_back(ms);
            if (out.surface) {
                char title[160];
                std::snprintf(title, sizeof title, "stripview - %s - t %.3f s - zoom %gx - %.1f ms, %d draws",
                              name.c_str(), v.time, frame.zoom, ms, stats.drawCalls);
                out.surface->setTitle(title);
                out.surface->present();
            }
            if (a.fps) std::cout << "frame " << n << ": " << ms << " ms" << std::endl;
        }
        if (!a.screenshot.empty()) {
            // What the last frame put on the screen (the window's back buffer, drawn again
            // since a swap may leave it undefined), or the offscreen target.
            Image img;
            if (!out.offscreen) {
                glBindFramebuffer(GL_FRAMEBUFFER, out.surface->framebuffer());
                glViewport(0, 0, out.width, out.height);
                drawScene(renderer, frame.scene, cameraFrom(v.orbit), DeformPath::Gpu);
                img = readFramebuffer(out.surface->framebuffer(), out.width, out.height);
            } else {
                img = out.offscreen->readPixels();
            }
            drawLegend(img, frame.legend);
            writePng(img, a.screenshot);
            if (a.verbose) std::cerr << "wrote " << a.screenshot << "\n";
        }
        if (a.fps && !frameMs.empty()) {
            std::sort(frameMs.begin(), frameMs.end());
            std::cout << "median frame time: " << frameMs[frameMs.size() / 2] << " ms over " << frameMs.size()
                      << " frames" << std::endl;
        }
    } catch (const std::exception& e) {
        std::cerr << "stripview view: " << e.what() << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace

CommandRun addViewCommand(CLI::App& app) {
    auto a = std::make_shared<ViewArgs>();
    CLI::App* cmd = app.add_subcommand("view", "Interactive viewer (X11 window; headless for scripted runs)");
    cmd->add_option("input", a->input, "Results file (.svr, .csv); none: the built-in demo chain");
    cmd->add_option("--backend", a->backend, "auto | x11 | wayland | drm | headless")
        ->check(CLI::IsMember({"auto", "x11", "wayland", "drm", "headless"}));
    cmd->add_option("--frames", a->frames, "Quit after N frames (0: run until closed)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--screenshot", a->screenshot, "Write a PNG of the last frame");
    cmd->add_flag("--fps", a->fps, "Print each frame's time");
    cmd->add_flag("--paused", a->paused, "Start paused");
    cmd->add_option("--time", a->time, "Start time in s");
    cmd->add_option("--speed", a->speed, "Playback speed (1: real time)")->check(CLI::PositiveNumber);
    cmd->add_option("--zoom", a->zoom, "Deformation zoom (+/- keys change it)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--width", a->width, "Window width")->check(CLI::Range(16, 16384));
    cmd->add_option("--height", a->height, "Window height")->check(CLI::Range(16, 16384));
    cmd->add_flag("-v,--verbose", a->verbose, "Print each key's action");
    return [a] { return runView(*a); };
}

}  // namespace stripview::app
