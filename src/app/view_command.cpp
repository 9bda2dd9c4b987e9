// `stripview view [FILE]`: the interactive native viewer (the demo chain with no FILE), a thin
// front end over the viewer core (src/viewer/viewer.hpp) that the web page drives too: its
// keys (the viewer's in src/viewer/keys.hpp, the window's own below), the mouse, the loop.
//   space play/pause   left/right the next/previous stored frame   home/end first/last
//   l loop   + / - zoom x2 / /2   e exact/simplified   r rigid ends   o undeformed overlay
//   n exact/rotated normals   c field colours   m colour map   d level of detail auto/off
//   f fit   1-4 iso/top/front/side   h the chain map overlay
//   s screenshot (stripview-N.png)   w save the view (stripview-N.view, its state printed)
//   t track the picked plate: its chord frame, then its midpoint only, then off
//   v record a video of the whole chain from this view (stripview-N.mp4, as `stripview video`)
//   q / Esc quit
//   mouse: the core's gestures (viewer/gestures.hpp): left drag orbit, right (or shift / ctrl
//   + left) drag pan, middle drag or wheel dolly; a left click picks a plate (title line,
//   --verbose), shift-click adds it to the selection
// --follow: a run being written, its frames taken as they come (docs/native-viewer.md).
// Scripted runs: --frames N (quit after N frames), --screenshot out.png (after the last frame),
// --fps (draw every frame and print its time), --paused, --state, every chain option of render,
// --aa auto|on|off (the viewer's antialiasing, viewer/viewer.hpp: a window has no samples of
// its own, and headless draws into a one-sample target like it, so that --fps measures what a
// window shows; at rest, and in --screenshot, the picture is render's 4-sample one).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <thread>

#include "app/chain_input.hpp"
#include "app/commands.hpp"
#include "app/video_output.hpp"
#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "platform/surface.hpp"
#include "image/legend.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"  // kLowMemoryFlushStrips
#include "viewer/chain_view.hpp"
#include "viewer/keys.hpp"
#include "viewer/viewer.hpp"

namespace stripview::app {

namespace {

struct ViewArgs {
    ChainInputArgs chain;  // input, time, every view setting (shared with render and export)
    std::string backend = "auto", screenshot;
    std::string compare;  // --compare B: a second run, side by side or (diff:Q) as A - B
    int frames = 0, width = 1280, height = 720;
    bool fps = false, paused = false, verbose = false, noCulling = false, lowMemory = false;
    bool follow = false;  // --follow: a run being written, its frames taken as they come
};

// --- keys --------------------------------------------------------------------------------

// The platform's key code as the viewer's key name (viewer/keys.hpp), "" for none of them.
std::string keyName(int key) {
    switch (key) {
        case platform::KeyLeft: return "ArrowLeft";
        case platform::KeyRight: return "ArrowRight";
        case platform::KeyHome: return "Home";
        case platform::KeyEnd: return "End";
        default: return key > 0 && key < 128 ? std::string(1, char(key)) : "";
    }
}

// --- the loop ----------------------------------------------------------------------------

// Where the frames go: a window's back buffer, or (headless) an offscreen target of our own,
// one sample like a window's (the viewer antialiases per --aa).
struct Output {
    std::optional<platform::Surface> surface;
    std::optional<RenderTarget> offscreen;
    int width = 0, height = 0;
    bool window() const { return !offscreen; }
    DrawTarget target() const {
        if (offscreen) return {offscreen->framebuffer(), offscreen->width(), offscreen->height()};
        return {surface->framebuffer(), width, height};
    }
};

struct Session {
    Viewer& viewer;
    Output& out;
    const ViewArgs& args;
    std::string name;
    bool quit = false;
    int saved = 0;  // screenshots and views written
};

std::string savedName(Session& s, const char* ext) { return "stripview-" + std::to_string(++s.saved) + ext; }

void say(const Session& s, const std::string& line) {
    if (s.args.verbose && !line.empty()) std::cout << line << std::endl;
}

// The whole chain from the current view and settings at the window's size (even, for H.264),
// 30 fps at the playback speed: what `stripview video --state <this view>` writes.
void recordVideo(Session& s) {
    const ChainInfo& info = s.viewer.info();
    VideoPlan plan;
    plan.from = info.frameTimes.front();
    plan.to = info.frameTimes.back();
    plan.speed = s.viewer.settings().speed;
    VideoOutput out;
    out.path = savedName(s, ".mp4");
    out.params.width = std::max(16, s.out.width & ~1);
    out.params.height = std::max(16, s.out.height & ~1);
    FrameProgress progress("view");
    out.progress = [&progress](int done, int total) { progress(done, total); };
    say(s, "recording " + out.path);
    try {
        writeVideo(s.viewer, plan, out);
    } catch (...) {
        progress.clear();
        throw;
    }
    progress.clear();
    std::cout << "wrote " << out.path << std::endl;
}

void onKey(Session& s, int key) {
    if (key == 'q' || key == platform::KeyEscape) {
        s.quit = true;
        say(s, "quit");
    } else if (key == 's') {
        const std::string path = savedName(s, ".png");
        writePng(s.viewer.screenshot(s.out.width, s.out.height, false, true), path);
        std::cout << "wrote " << path << std::endl;
    } else if (key == 'v') {
        recordVideo(s);
    } else if (key == 'w') {
        const std::string path = savedName(s, ".view"), state = s.viewer.state();
        const std::string text = "# stripview view: stripview render " + (s.args.chain.input.empty() ? "" : s.name + " ") +
                                 "--state @" + path + "\n" + state + "\n";
        writeFileAtomically(path, text.data(), text.size());
        std::cout << "wrote " << path << ": " << state << std::endl;
    } else {
        if (const std::optional<std::string> said = pressKey(s.viewer, keyName(key))) say(s, *said);
    }
}

// The window's pointer events as the core's (viewer/gestures.hpp decides what they do); X11's
// buttons 1 2 3 are DOM's 0 1 2.
void onPointer(Session& s, const platform::InputEvent& e) {
    using E = platform::InputEvent;
    PointerEvent p;
    p.kind = e.type == E::ButtonDown ? PointerEvent::Down
             : e.type == E::ButtonUp ? PointerEvent::Up
             : e.type == E::Wheel    ? PointerEvent::Wheel
                                     : PointerEvent::Move;
    p.x = e.x;
    p.y = e.y;
    p.button = e.button - 1;
    p.shift = e.shift;
    p.ctrl = e.ctrl;
    p.wheel = e.wheel;
    if (!s.viewer.pointer(p, s.out.width, s.out.height)) return;
    const ViewerStatus st = s.viewer.status();
    say(s, st.picked ? describePick(*st.picked) : "no plate");
}

void pollWindow(Session& s) {
    for (const platform::InputEvent& e : s.out.surface->pollEvents()) {
        if (e.type == platform::InputEvent::Close) {
            s.quit = true;
        } else if (e.type == platform::InputEvent::KeyDown) {
            try {
                onKey(s, e.key);
            } catch (const std::exception& ex) {  // a screenshot that cannot be written
                std::cerr << "stripview view: " << ex.what() << "\n";
            }
        } else if (e.type == platform::InputEvent::Resize) {
            s.out.width = e.x;
            s.out.height = e.y;
        } else {
            onPointer(s, e);
        }
    }
}

std::string titleOf(const Session& s, double ms) {
    const ViewerStatus st = s.viewer.status();
    return "stripview - " + s.name + " - t " + formatFixed(st.time, 3) + " s - zoom " + formatValue(st.zoom) + "x - " +
           formatFixed(st.framesPerSecond, 1) + " fps, " + formatFixed(ms, 1) + " ms, " +
           std::to_string(st.stats.drawCalls) + " draws" + (st.picked ? " - " + describePick(*st.picked) : "");
}

// The view as it is once at rest, as the still picture every front end makes of a state
// (Viewer::screenshot: what `render` draws for the same settings), legend and chain map
// corner included.
void writeScreenshot(Session& s) {
    writeImage(s.viewer.screenshot(s.out.width, s.out.height, false, true), s.args.screenshot);
    if (s.args.verbose) std::cerr << "wrote " << s.args.screenshot << "\n";
}

// --follow: every kFollowSeconds, the frames the writer published since; a line for each
// arrival with -v, and one when the writer finishes.
constexpr double kFollowSeconds = 0.2;
void follow(Session& s, double now, double& lastPoll, bool& wasGrowing) {
    if (!s.args.follow || now - lastPoll < kFollowSeconds) return;
    lastPoll = now;
    const size_t added = s.viewer.follow();
    const FrameSource& source = s.viewer.frameSource();
    const bool growing = source.growing();
    if ((added && s.args.verbose) || (wasGrowing && !growing))
        std::cerr << "stripview view: " << printable(s.name) << ": " << source.info().frameCount() << " frames"
                  << (growing ? " (being written)" : " (complete)") << "\n";
    wasGrowing = growing;
}

void run(Session& s) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    std::vector<double> frameMs;
    double lastPoll = -1;
    bool wasGrowing = s.viewer.frameSource().growing();
    for (int n = 0; !s.quit && (s.args.frames == 0 || n < s.args.frames); ++n) {
        pollWindow(s);
        follow(s, std::chrono::duration<double>(Clock::now() - start).count(), lastPoll, wasGrowing);
        const Clock::time_point t0 = Clock::now();
        const double now = std::chrono::duration<double>(t0 - start).count();
        bool drew = s.viewer.tick(now, s.out.target());
        if (!drew && s.args.fps) {
            s.viewer.redraw(s.out.target(), now);
            drew = true;
        }
        if (drew) glFinish();  // the frame time includes the GL work
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (drew && s.out.window()) {
            s.out.surface->setTitle(titleOf(s, ms));
            s.out.surface->present();
            if (n == 0) say(s, "showing " + s.name);
        } else if (!drew && (s.out.window() || s.args.follow)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(15));  // nothing changed: wait for input or frames
        }
        if (drew && s.args.fps) {
            frameMs.push_back(ms);
            std::cout << "frame " << n << ": " << formatFixed(ms, 2) << " ms" << std::endl;
        }
    }
    if (!s.args.screenshot.empty()) writeScreenshot(s);
    if (!frameMs.empty()) {
        std::sort(frameMs.begin(), frameMs.end());
        std::cout << "median frame time: " << formatFixed(frameMs[frameMs.size() / 2], 2) << " ms over " << frameMs.size()
                  << " frames (antialias: " << s.viewer.status().antialias
                  << "; level of detail: " << s.viewer.status().levelOfDetail << ")" << std::endl;
    }
}

// --- setting up --------------------------------------------------------------------------

// The backend --backend names (auto: X11 where DISPLAY is set); throws PlatformError.
Output openOutput(const ViewArgs& a, GlCaps& caps) {
    std::string backend = a.backend;
    if (backend == "auto") {
        const char* display = std::getenv("DISPLAY");
        if (!display || !*display)
            throw platform::PlatformError("no display (DISPLAY is not set); try --backend headless with --screenshot, "
                                          "or run under X11 (e.g. xvfb-run)");
        backend = "x11";
    }
    Output out;
    out.width = a.width;
    out.height = a.height;
    platform::SurfaceOptions o;
    o.backend = backend == "headless" ? platform::Backend::Headless
                : backend == "x11"    ? platform::Backend::X11
                : backend == "wayland" ? platform::Backend::Wayland
                                       : platform::Backend::Drm;
    o.width = a.width;
    o.height = a.height;
    out.surface.emplace(platform::Surface::create(o));
    caps = detectCaps(out.surface->procAddress());
    if (out.surface->offscreen()) out.offscreen.emplace(caps, a.width, a.height, 1);
    if (a.verbose) std::cerr << out.surface->describe() << "\n";
    return out;
}

// The chain, the settings and the start time, as render takes them. Throws InputError,
// FormatError, std::invalid_argument.
void openChain(Viewer& viewer, const ViewArgs& a, const std::string& name) {
    const ViewSettings settings = chainSettings(a.chain);
    std::unique_ptr<FrameSource> source = openChainInput(a.chain);
    const double time = chainTime(source->info(), a.chain, settings);
    checkPlatesOfView(source->info(), settings);
    if (a.compare.empty()) colorQuantity(source->info(), settings.view);  // diff:Q needs --compare B
    viewer.setState(formatSettings(settings));  // checked already: nothing is skipped
    viewer.open(std::move(source), name);
    if (!a.compare.empty()) {  // the same chain, opened as A is (viewer/compare.hpp)
        ChainInputArgs b = a.chain;
        b.input = a.compare;
        viewer.openCompare(openChainInput(b), a.compare);
    }
    viewer.set("time", exactNumber(time));
    viewer.finishScan();  // local files: the global field range at once
    if (a.follow) viewer.command(Command::Last);  // the newest frame, and on with each new one
    else if (!a.paused) viewer.command(Command::Play);
}

int runView(const ViewArgs& a) {
    const std::string name = chainInputName(a.chain);
    if (a.frames == 0 && a.backend == "headless") {
        std::cerr << "stripview view: --backend headless needs --frames N (nothing could close it)\n";
        return kExitBadInput;
    }
    return reportFailures("view", printable(name), [&] {
        chainSettings(a.chain);  // bad options are bad input before any window opens
        checkOutputIsNotInput(a.screenshot, chainInputFiles(a.chain, a.compare));
        if (!a.screenshot.empty()) imageFormatOf(a.screenshot, "--screenshot");  // before any window opens
        GlCaps caps;
        Output out = openOutput(a, caps);
        ViewerOptions options;
        options.ownsContext = true;  // its window or headless surface: nobody else draws there
        options.frustumCulling = !a.noCulling;
        if (a.lowMemory) options.flushEveryStrips = kLowMemoryFlushStrips;
        Viewer viewer(out.surface->procAddress(), options);
        openChain(viewer, a, name);
        if (a.lowMemory) viewer.setState("aa=off&samples=1");  // no 4-sample target, at rest or in a screenshot
        Session session{viewer, out, a, name};
        run(session);
        for (const std::string& w : viewer.status().warnings) std::cerr << "stripview view: warning: " << w << "\n";
        return kExitOk;
    });
}

}  // namespace

CommandRun addViewCommand(CLI::App& app) {
    auto a = std::make_shared<ViewArgs>();
    CLI::App* cmd = app.add_subcommand("view", "Interactive viewer (X11, Wayland, DRM/KMS; headless for scripted runs)");
    addChainInputOptions(cmd, a->chain);
    addChainDisplayOptions(cmd, a->chain);
    cmd->add_option("--compare", a->compare,
                    "A second run of the same chain (.svr, .csv) on one clock and one camera: side by side, or "
                    "with --color-by diff:Q A's plates coloured by A - B");
    cmd->add_option("--backend", a->backend, "auto | x11 | wayland | drm | headless")
        ->check(CLI::IsMember({"auto", "x11", "wayland", "drm", "headless"}));
    cmd->add_option("--frames", a->frames, "Quit after N frames (0: run until closed)")
        ->check(CLI::Range(0, std::numeric_limits<int>::max()));
    cmd->add_option("--screenshot", a->screenshot, "Write a picture of the last frame (.png, .jpg or .jpeg)");
    cmd->add_flag("--fps", a->fps, "Draw every frame and print its time");
    cmd->add_flag("--paused", a->paused, "Start paused");
    cmd->add_flag("--follow", a->follow,
                  "A run being written (.svr appended by a solver): take its frames as they come, staying on the "
                  "newest while the time is at the last frame");
    cmd->add_flag("--no-culling", a->noCulling, kNoCullingHelp);
    addKeyOption(cmd, a->chain, "speed");
    CLI::Option* aa = addKeyOption(cmd, a->chain, "aa");
    cmd->add_flag("--low-memory", a->lowMemory,
                  "For small boards: no antialiasing by the viewer (--aa off) and the draws flushed every "
                  "100 plates (a software rasterizer then holds that many plates' triangles, not the frame's)")
        ->excludes(aa);
    cmd->add_option("--width", a->width, "Window width")->check(CLI::Range(16, 16384));
    cmd->add_option("--height", a->height, "Window height")->check(CLI::Range(16, 16384));
    cmd->add_flag("-v,--verbose", a->verbose, "Print each key's action and the picked plate");
    return [a] { return runView(*a); };
}

}  // namespace stripview::app
