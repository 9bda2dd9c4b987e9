// The browser viewer's entry point: the WebGL context (platform::Surface, Backend::Emscripten),
// pointer input (html5.h) turned into Viewer calls, the animation-frame loop, results files
// read from the browser's File by slices, and the C functions web/viewer.js calls (ccall).
//
// Pointer input: the platform's mouse, wheel and touch events as the core's PointerEvent;
// what they do (orbit, pan, dolly, pinch, click to pick, shift-click to add to the selection)
// is the core's (viewer/gestures.hpp), the same as the native window's.
//
// Strings returned to JS live until the next call that returns one.
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <emscripten.h>
#include <nlohmann/json.hpp>
#include <emscripten/html5.h>

#include "chain/csv_results.hpp"
#include "chain/demo_chain.hpp"
#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "platform/surface.hpp"
#include "viewer/keys.hpp"
#include "viewer/recording.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer.hpp"

using stripview::Viewer;

// The page side of streaming (web/files.js, Module.svFiles): whether a range has arrived,
// copy bytes that have into the heap (-1 when they have not: never asked for), and ask for a
// range to be read from the File (sv_data_arrived() once it is).
EM_JS(int, js_arrived, (int file, double offset, double n), { return Module.svFiles.arrived(file, offset, n) ? 1 : 0; });
EM_JS(int, js_read_at, (int file, double offset, void* dst, int n), {
    return Module.svFiles.readAt(file, offset, dst, n);
});
EM_JS(void, js_request, (int file, double offset, double n), { Module.svFiles.request(file, offset, n); });
EM_JS(double, js_size, (int file), { return Module.svFiles.size(file); });  // a followed file's size now
EM_JS(void, js_changed, (), {
    if (Module.svChanged) Module.svChanged();
});
EM_JS(void, js_console_error, (const char* text), { console.error(UTF8ToString(text)); });

namespace {

struct App {
    std::string canvas;
    int fixedWidth = 0, fixedHeight = 0;  // canvas=WxH: a drawing buffer of exactly this size
    std::string startProblems;            // the URL query's keys that were not applied
    std::optional<stripview::platform::Surface> context;
    std::unique_ptr<Viewer> viewer;
    std::unique_ptr<stripview::VideoRecorder> recorder;  // Record video, while it runs
    stripview::Image frame;                              // its last frame
    std::string text, message, lastConsoleError;
    std::vector<uint8_t> png;
    double mouseOffsetX = 0, mouseOffsetY = 0;  // the canvas's top left in client pixels, at the press
    stripview::ResultsFile* shown = nullptr;    // the .svr shown (the viewer owns it), for following
};

App* app = nullptr;

void reportError(const std::string& what) {
    if (what == app->lastConsoleError) return;  // once per distinct failure, not every frame
    app->lastConsoleError = what;
    js_console_error(("stripview: " + what).c_str());
}

void cssSize(double& w, double& h) {
    if (emscripten_get_element_css_size(app->canvas.c_str(), &w, &h) != EMSCRIPTEN_RESULT_SUCCESS) w = h = 0;
}

// Drawing-buffer size: fixed, or the CSS size times the device pixel ratio.
void bufferSize(int& w, int& h) {
    if (app->fixedWidth > 0) {
        w = app->fixedWidth;
        h = app->fixedHeight;
        return;
    }
    double cw = 0, ch = 0;
    cssSize(cw, ch);
    const double dpr = emscripten_get_device_pixel_ratio();
    w = std::max(1, int(std::lround(cw * dpr)));
    h = std::max(1, int(std::lround(ch * dpr)));
}

void pickAtCss(double x, double y) {
    double cw = 0, ch = 0;
    cssSize(cw, ch);
    if (cw <= 0 || ch <= 0) return;
    const int w = app->context->width(), h = app->context->height();
    try {
        app->viewer->pick(int(x * w / cw), int(y * h / ch));
        js_changed();
    } catch (const std::exception& e) {
        reportError(e.what());
    }
}

// An event in CSS pixels of the canvas to the core (Viewer::pointer: viewer/gestures.hpp
// decides what it does); the page changes the selection, and so the plots, when it clicked.
void pointer(stripview::PointerEvent e) {
    double cw = 0, ch = 0;
    cssSize(cw, ch);
    try {
        if (app->viewer->pointer(e, cw, ch)) js_changed();
    } catch (const std::exception& ex) {
        reportError(ex.what());
    }
}

stripview::PointerEvent mouseEvent(stripview::PointerEvent::Kind kind, const EmscriptenMouseEvent* m) {
    stripview::PointerEvent e;
    e.kind = kind;
    e.button = m->button;
    e.shift = m->shiftKey;
    e.ctrl = m->ctrlKey;
    e.alt = m->altKey;
    e.meta = m->metaKey;
    if (kind == stripview::PointerEvent::Down) {  // on the canvas; moves and releases on the window
        app->mouseOffsetX = double(m->clientX) - double(m->targetX);
        app->mouseOffsetY = double(m->clientY) - double(m->targetY);
    }
    e.x = double(m->clientX) - app->mouseOffsetX;
    e.y = double(m->clientY) - app->mouseOffsetY;
    return e;
}

EM_BOOL onMouseDown(int, const EmscriptenMouseEvent* m, void*) {
    pointer(mouseEvent(stripview::PointerEvent::Down, m));
    return EM_TRUE;
}

EM_BOOL onMouseMove(int, const EmscriptenMouseEvent* m, void*) {
    pointer(mouseEvent(stripview::PointerEvent::Move, m));
    return EM_FALSE;  // the page's own use of the mouse elsewhere goes on
}

EM_BOOL onMouseUp(int, const EmscriptenMouseEvent* m, void*) {
    pointer(mouseEvent(stripview::PointerEvent::Up, m));
    return EM_FALSE;
}

EM_BOOL onWheel(int, const EmscriptenWheelEvent* w, void*) {
    const double perStep = w->deltaMode == DOM_DELTA_PIXEL ? 100 : w->deltaMode == DOM_DELTA_LINE ? 3 : 1;
    stripview::PointerEvent e;
    e.kind = stripview::PointerEvent::Wheel;
    e.wheel = -w->deltaY / perStep;
    pointer(e);
    return EM_TRUE;  // the page does not scroll under the canvas
}

// Each changed touch point is one event of its own contact.
EM_BOOL onTouch(int type, const EmscriptenTouchEvent* t, void*) {
    using K = stripview::PointerEvent;
    const K::Kind kind = type == EMSCRIPTEN_EVENT_TOUCHSTART ? K::Down
                         : type == EMSCRIPTEN_EVENT_TOUCHMOVE ? K::Move
                         : type == EMSCRIPTEN_EVENT_TOUCHEND  ? K::Up
                                                              : K::Cancel;
    for (int i = 0; i < t->numTouches; ++i) {
        const EmscriptenTouchPoint& p = t->touches[i];
        if (!p.isChanged) continue;
        stripview::PointerEvent e;
        e.kind = kind;
        e.id = int(p.identifier);
        e.touch = true;
        e.x = double(p.targetX);
        e.y = double(p.targetY);
        pointer(e);
    }
    return EM_TRUE;
}

// GPU time of the frames drawn, where the context has EXT_disjoint_timer_query (WebGL 1) or
// EXT_disjoint_timer_query_webgl2: a TIME_ELAPSED query around each tick, read back frames
// later when its result is available (never waited for). Module.svGpu.ms is the last one, for
// the status line; Module.svGpu.supported says whether there is any.
EM_JS(void, js_gpu_timer, (int phase, int drew), {
    const gl = GL.currentContext && GL.currentContext.GLctx;
    if (!gl) return;
    let t = Module.svGpu;
    if (!t || t.gl !== gl) {
        const webgl2 = typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext;
        const ext = gl.getExtension(webgl2 ? 'EXT_disjoint_timer_query_webgl2' : 'EXT_disjoint_timer_query');
        t = Module.svGpu = { gl, ext, webgl2, supported: !!ext, ms: null, pending: [], open: null };
    }
    const ext = t.ext;
    if (!ext) return;
    const api = t.webgl2
        ? { create: () => gl.createQuery(), begin: (q) => gl.beginQuery(ext.TIME_ELAPSED_EXT, q),
            end: () => gl.endQuery(ext.TIME_ELAPSED_EXT), ready: (q) => gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE),
            value: (q) => gl.getQueryParameter(q, gl.QUERY_RESULT), del: (q) => gl.deleteQuery(q) }
        : { create: () => ext.createQueryEXT(), begin: (q) => ext.beginQueryEXT(ext.TIME_ELAPSED_EXT, q),
            end: () => ext.endQueryEXT(ext.TIME_ELAPSED_EXT),
            ready: (q) => ext.getQueryObjectEXT(q, ext.QUERY_RESULT_AVAILABLE_EXT),
            value: (q) => ext.getQueryObjectEXT(q, ext.QUERY_RESULT_EXT), del: (q) => ext.deleteQueryEXT(q) };
    if (phase === 0) {
        if (t.pending.length < 8) { t.open = api.create(); api.begin(t.open); }
        return;
    }
    if (t.open) {
        api.end();
        if (drew) t.pending.push(t.open); else api.del(t.open);
        t.open = null;
    }
    const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT);
    while (t.pending.length && api.ready(t.pending[0])) {
        const q = t.pending.shift();
        if (!disjoint) t.ms = Number(api.value(q)) / 1e6;
        api.del(q);
    }
});

EM_BOOL onFrame(double timeMs, void*) {
    int w = 0, h = 0;
    bufferSize(w, h);
    if (w != app->context->width() || h != app->context->height())
        emscripten_set_canvas_element_size(app->canvas.c_str(), w, h);
    try {
        js_gpu_timer(0, 0);
        const bool drew = app->viewer->tick(timeMs / 1000, {0, w, h});
        js_gpu_timer(1, drew);
        if (drew) js_changed();
    } catch (const std::exception& e) {
        reportError(e.what());
        js_changed();
    }
    return EM_TRUE;
}

// instancing=0|1, as older links wrote it: the key's off|on.
std::string legacyInstancing(const std::string& text) {
    std::string out;
    for (size_t at = 0; at <= text.size();) {
        const size_t end = std::min(text.find('&', at), text.size());
        std::string pair = text.substr(at, end - at);
        if (pair == "instancing=0" || pair == "instancing=1") pair = pair.back() == '1' ? "instancing=on" : "instancing=off";
        out += (at ? "&" : "") + pair;
        at = end + 1;
    }
    return out;
}

const char* keep(std::string s) {
    app->text = std::move(s);
    return app->text.c_str();
}

int fail(const std::string& what) {
    app->message = what;
    return 1;
}

// sv_open_svr and sv_compare_svr: the file read by slices through web/files.js, a streamed
// ResultsFile (its frames ready as their slices arrive: FrameSource::frameReady).
int openSvr(int file, const char* name, double size, bool compare) {
    stripview::ReadAt readAt = [file](uint64_t offset, void* dst, size_t n) -> size_t {
        const int got = js_read_at(file, double(offset), dst, int(n));
        if (got < 0) throw std::logic_error("bytes at " + std::to_string(offset) + " read before they arrived");
        return size_t(got);
    };
    stripview::ByteArrival arrival{
        [file](uint64_t offset, uint64_t n) { return js_arrived(file, double(offset), double(n)) != 0; },
        [file](uint64_t offset, uint64_t n) { js_request(file, double(offset), double(n)); },
        [file] { return uint64_t(js_size(file)); }};
    try {
        auto results = stripview::ResultsFile::open(readAt, arrival, uint64_t(size), name);
        if (!results) return 2;  // the header's bytes are asked for
        stripview::ResultsFile* opened = results.get();
        if (compare) {
            app->viewer->openCompare(std::move(results), name);
        } else {
            app->viewer->open(std::move(results), name);  // waiting (status) until frame 0 came
            app->shown = opened;
        }
        return 0;
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}

}  // namespace

// The viewer, for the analysis panel's calls (web/analysis.cpp); nullptr before sv_start.
stripview::Viewer* webViewer() { return app ? app->viewer.get() : nullptr; }

extern "C" {

// Creates the context on `canvas` (a CSS selector) and the viewer on the demo chain, and
// starts drawing. `query` and `hash` are the page's URL's (percent-decoded), in the settings
// vocabulary (viewer/settings.hpp): its start options (PageStart: canvas, webgl, links,
// across, from the query, then the hash) are read here, before the context is made; the
// query's keys are the viewer's first state (batch, instancing: 0|1 as older links wrote it,
// aa, any view key), the hash's come after (sv_set_state). softgl: the page's finding that
// WebGL runs on a software rasterizer (there the canvas is made without multisampling).
// Returns 0 (the query's problems, if any, in sv_info's start.problems); 2 when the browser
// gives no WebGL context (the page says what to try); 1 for any other failure; sv_message()
// says why.
EMSCRIPTEN_KEEPALIVE int sv_start(const char* canvas, const char* query, const char* hash, int softgl) {
    if (app && app->viewer) return fail("sv_start: already started");
    if (!app) app = new App;
    app->canvas = canvas;
    try {
        const std::string first = legacyInstancing(query ? query : "");
        stripview::ViewSettings start;  // the start options: the query's, then the hash's
        stripview::applySettings(start, first);
        stripview::applySettings(start, hash ? hash : "");  // its problems: sv_set_state's, later
        const stripview::PageStart& page = start.page;
        app->fixedWidth = page.canvasWidth;
        app->fixedHeight = page.canvasHeight;
        stripview::ViewerOptions vo;
        vo.ownsContext = true;  // the page's canvas: no state read back in a frame (a wait for the GPU process)
        vo.frameLegend = false;  // the page shows the legend as HTML beside the canvas (web/index.html)
        vo.softwareGl = softgl ? 1 : 0;
        stripview::platform::SurfaceOptions co;
        co.backend = stripview::platform::Backend::Emscripten;
        co.canvas = app->canvas;
        co.preferWebGl2 = page.webgl == 2;
        // The canvas's own multisampling is fixed when it is made: none on software GL (it
        // costs 2.3x a frame; the viewer antialiases the picture at rest) or with aa=off.
        co.antialias = !softgl && start.antialias != stripview::Antialias::Off;
        bufferSize(co.width, co.height);
        co.onEvent = [](stripview::platform::ContextEvent ev) {
            if (!app || !app->viewer) return;
            try {
                if (ev == stripview::platform::ContextEvent::Lost) app->viewer->contextLost();
                else app->viewer->contextRestored(app->context->procAddress());
            } catch (const std::exception& e) {
                reportError(e.what());
            }
            js_changed();
        };
        app->context = stripview::platform::Surface::create(co);
        app->viewer = std::make_unique<Viewer>(app->context->procAddress(), vo);
        app->startProblems = app->viewer->setState(first);
        app->viewer->open(std::make_unique<stripview::DemoChain>(page.demo), "demo chain");
    } catch (const std::exception& e) {
        app->viewer.reset();
        app->context.reset();
        reportError(e.what());
        fail(e.what());
        return dynamic_cast<const stripview::platform::NoGraphicsError*>(&e) ? 2 : 1;
    }
    const char* c = app->canvas.c_str();
    emscripten_set_mousedown_callback(c, nullptr, EM_TRUE, onMouseDown);
    emscripten_set_mousemove_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_TRUE, onMouseMove);
    emscripten_set_mouseup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_TRUE, onMouseUp);
    emscripten_set_wheel_callback(c, nullptr, EM_TRUE, onWheel);
    emscripten_set_touchstart_callback(c, nullptr, EM_TRUE, onTouch);
    emscripten_set_touchmove_callback(c, nullptr, EM_TRUE, onTouch);
    emscripten_set_touchend_callback(c, nullptr, EM_TRUE, onTouch);
    emscripten_set_touchcancel_callback(c, nullptr, EM_TRUE, onTouch);
    emscripten_request_animation_frame_loop(onFrame, nullptr);
    return 0;
}

EMSCRIPTEN_KEEPALIVE const char* sv_message() { return app ? app->message.c_str() : "not started"; }

EMSCRIPTEN_KEEPALIVE const char* sv_state() { return keep(app->viewer->state()); }

// Applies a URL hash; returns the problems of the keys it skipped ("" when none).
EMSCRIPTEN_KEEPALIVE const char* sv_set_state(const char* state) { return keep(app->viewer->setState(state)); }

// The settings vocabulary as JSON (Viewer::settingsTable): the page's menus and the
// defaults of its controls are made from it. Callable before sv_start.
EMSCRIPTEN_KEEPALIVE const char* sv_settings_table() {
    static const std::string table = Viewer::settingsTable();
    return table.c_str();
}

EMSCRIPTEN_KEEPALIVE int sv_set(const char* key, const char* value) {
    try {
        app->viewer->set(key, value);
        return 0;
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}

EMSCRIPTEN_KEEPALIVE int sv_command(const char* name) {
    try {
        app->viewer->command(stripview::parseCommand(name));
        return 0;
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}

// A key pressed on the canvas (KeyboardEvent.key): the native viewer's keys (viewer/keys.hpp).
// 1 when it was one of them (the page then stops its default action), 0 when not, 2 when it
// failed (sv_message()).
EMSCRIPTEN_KEEPALIVE int sv_key(const char* key) {
    try {
        return stripview::pressKey(*app->viewer, key) ? 1 : 0;
    } catch (const std::exception& e) {
        fail(e.what());
        return 2;
    }
}

EMSCRIPTEN_KEEPALIVE const char* sv_info() {
    nlohmann::json j = nlohmann::json::parse(stripview::statusJson(app->viewer->status()));
    const stripview::FieldRange scanned = app->viewer->scannedRange();  // the scan's, unwidened
    if (!scanned.empty()) j["scan"]["range"] = {scanned.min, scanned.max};
    j["platform"] = app->context->describe();
    j["consoleError"] = app->lastConsoleError;
    j["start"] = {{"canvas", app->fixedWidth > 0 ? nlohmann::json{app->fixedWidth, app->fixedHeight} : nlohmann::json()},
                  {"problems", app->startProblems}};
    return keep(j.dump());
}

// Picks at CSS pixels from the canvas's top left; returns the plate or -1.
EMSCRIPTEN_KEEPALIVE int sv_pick(double x, double y) {
    pickAtCss(x, y);
    const auto picked = app->viewer->status().picked;
    return picked ? picked->plate : -1;
}

// Sets the selection of plates ("3,5,9"; Viewer::select), the last one picked.
EMSCRIPTEN_KEEPALIVE void sv_select(const char* plates) {
    std::vector<int> list;
    for (const char* p = plates; *p;) {
        char* end = nullptr;
        const long v = std::strtol(p, &end, 10);
        if (end == p) break;
        list.push_back(int(v));
        p = *end == ',' ? end + 1 : end;
    }
    app->viewer->select(list);
}

// The box of the canvas (its pixels from the top left, x1 <= x0: none) the page's HTML legend
// covers: the camera fit leaves it free (Viewer::reserve, viewer/picture_layout.hpp).
EMSCRIPTEN_KEEPALIVE void sv_reserve(int x0, int y0, int x1, int y1) {
    if (x1 > x0 && y1 > y0) app->viewer->reserve({{x0, y0, x1, y1}});
    else app->viewer->reserve({});
}

// How a file is read, by its name (as `stripview` decides): "csv" whole, "svr" by slices.
EMSCRIPTEN_KEEPALIVE const char* sv_file_kind(const char* name) {
    return stripview::hasExtension(name, "csv") ? "csv" : "svr";
}

// A CSV results file, all of it (bytes at data, owned by the caller). 0, or 1 with sv_message().
EMSCRIPTEN_KEEPALIVE int sv_open_csv(const char* name, const char* data, int size) {
    try {
        auto source = stripview::parseCsvResults(std::string(data, size_t(size)), name);
        app->viewer->open(std::move(source), name);
        app->shown = nullptr;
        return 0;
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}

// A .svr results file of `size` bytes that web/files.js holds as file number `file` and reads by
// slices. 0: open (its first frame may still be on its way: sv_info's `waiting`); 1: bad
// file (sv_message()), the previous chain stays; 2: the header's bytes requested, call again
// once they arrived.
EMSCRIPTEN_KEEPALIVE int sv_open_svr(int file, const char* name, double size) { return openSvr(file, name, size, false); }

// The same as the second run to compare with (Viewer::openCompare; web/compare.js): 1 also
// when it is not the same chain as the one shown.
EMSCRIPTEN_KEEPALIVE int sv_compare_svr(int file, const char* name, double size) { return openSvr(file, name, size, true); }
EMSCRIPTEN_KEEPALIVE int sv_compare_csv(const char* name, const char* data, int size) {
    try {
        app->viewer->openCompare(stripview::parseCsvResults(std::string(data, size_t(size)), name), name);
        return 0;
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}
EMSCRIPTEN_KEEPALIVE void sv_compare_close() { app->viewer->closeCompare(); }

EMSCRIPTEN_KEEPALIVE void sv_data_arrived() { app->viewer->dataArrived(); }
// 1 for a run at a URL: the run-wide scan fetches frames only while the view uses it (a range
// over the run, auto zoom, an envelope), so scrubbing a fixed view fetches only its frames.
EMSCRIPTEN_KEEPALIVE void sv_scan_when_used(int on) { app->viewer->scanOnlyWhenUsed(on != 0); }

// Following a run being written (?follow=1, web/viewer.js): what the page fetches before each
// sv_follow(), as JSON {"growing", "frames", "timesOffset"}: while growing, the header's bytes
// 12..31 (state, count, complement) and the time table's entries from `frames` on, at
// timesOffset + 8 frames (docs/results-format.md, "Appending"). growing is false for a
// complete file, a CSV, or none.
EMSCRIPTEN_KEEPALIVE const char* sv_follow_layout() {
    const stripview::ResultsFile* f = app->shown;
    nlohmann::json j = {{"growing", f && f->growing()},
                        {"frames", f ? f->info().frameCount() : 0},
                        {"timesOffset", f ? f->timesOffset() : 0}};
    return keep(j.dump());
}
// Takes the frames published since (Viewer::follow: a time on the last frame moves on to the
// new last; the scan goes on with the new frames only). The frames added; -1 when the file no
// longer agrees with what was read (sv_info's error says why).
EMSCRIPTEN_KEEPALIVE int sv_follow() {
    const std::string before = app->viewer->status().error;
    const size_t added = app->viewer->follow();
    if (!added && app->viewer->status().error != before) return -1;
    return int(added);
}

// PNG bytes of the current view at width x height (antialiased offscreen render); their
// address, 0 on failure (sv_message()). sv_screenshot_size() is their count. The picture and
// its camera are native render's at that size, not the canvas's beside the HTML legend:
// `legend` 1, the legend and text burnt in; 0, neither, fitted as render --no-legend; 2,
// neither, the model where 1 has it (stripview::ShotFit::ForLegend).
EMSCRIPTEN_KEEPALIVE const uint8_t* sv_screenshot(int width, int height, int transparent, int legend) {
    try {
        app->png = app->viewer->screenshotPng(width, height, transparent != 0, legend == 1,
                                              legend == 2 ? stripview::ShotFit::ForLegend : stripview::ShotFit::AsDrawn);
        return app->png.data();
    } catch (const std::exception& e) {
        fail(e.what());
        return nullptr;
    }
}

EMSCRIPTEN_KEEPALIVE int sv_screenshot_size() { return int(app->png.size()); }

// Record video: the frames of a plan (viewer/recording.hpp) drawn offscreen one by one at
// width x height; the page encodes them (WebCodecs) and muxes them. sv_record_begin returns the
// frame count (-1: sv_message() says why); sv_record_ready(i) 1 when frame i can be drawn, 0
// while a streamed file's bytes for it are on their way (asked for: ask again later);
// sv_record_frame(i) the address of frame i's top-down RGBA (0: sv_message()); sv_record_end
// puts the view back as it was.
EMSCRIPTEN_KEEPALIVE int sv_record_begin(double from, double to, double speed, int fps, int sweep, double sweepZoom,
                                         double sweepSeconds, int width, int height, int legend) {
    try {
        stripview::VideoPlan plan;
        plan.from = from;
        plan.to = to;
        plan.speed = speed;
        plan.fps = fps;
        plan.sweep = sweep != 0;
        plan.sweepZoom = sweepZoom;
        plan.sweepSeconds = sweepSeconds;
        if (!(width >= 16 && width <= 8192 && height >= 16 && height <= 8192))
            throw stripview::InputError("video size: 16..8192 pixels each way");
        app->recorder.reset();
        app->recorder = std::make_unique<stripview::VideoRecorder>(*app->viewer, plan, width, height, legend != 0);
        return app->recorder->frameCount();
    } catch (const std::exception& e) {
        fail(e.what());
        return -1;
    }
}

EMSCRIPTEN_KEEPALIVE int sv_record_ready(int i) {
    return !app->recorder || app->recorder->ready(i) ? 1 : 0;  // no recording: sv_record_frame says so
}

EMSCRIPTEN_KEEPALIVE const uint8_t* sv_record_frame(int i) {
    try {
        if (!app->recorder) throw std::runtime_error("no recording");
        app->frame = app->recorder->frame(i);
        return app->frame.rgba.data();
    } catch (const std::exception& e) {
        fail(e.what());
        return nullptr;
    }
}

EMSCRIPTEN_KEEPALIVE void sv_record_end() {
    app->recorder.reset();
    app->frame = {};
}

}  // extern "C"
