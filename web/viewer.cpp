#include "web/viewer.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "app/render_scene.hpp"
#include "chain/demo_chain.hpp"
#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "render/colormap.hpp"
#include "render/legend.hpp"

namespace stripview::web {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double number(const std::string& key, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(key + ": expected a number, got '" + text + "'");
    return v;
}

bool flag(const std::string& key, const std::string& text) {
    if (text == "1" || text == "true" || text == "on") return true;
    if (text == "0" || text == "false" || text == "off") return false;
    throw InputError(key + ": expected 1 or 0, got '" + text + "'");
}

// The shortest text that reads back to the same double: a shared link reproduces the view
// exactly.
std::string exact(double v) {
    char b[64];
    const auto r = std::to_chars(b, b + sizeof b, v);
    return std::string(b, r.ptr);
}

// The picked plate's highlight: drawn over it, translucent (StripRenderer offsets translucent
// layers towards the eye, so it wins the depth test on the plate itself).
constexpr glm::vec4 kHighlight{1.0f, 0.42f, 0.05f, 0.6f};

const char* kStatePath = "/tmp/stripview-screenshot.png";  // Emscripten's in-memory FS

}  // namespace

Viewer::Viewer(void* (*getProc)(const char*), const ViewerOptions& options) : options_(options) {
    caps_ = detectCaps(getProc, options_.caps);
    open(std::make_unique<DemoChain>(options_.demo), "demo chain");
}

Viewer::~Viewer() = default;

void Viewer::open(std::unique_ptr<FrameSource> frames, const std::string& name,
                  std::function<void(size_t)> prefetch) {
    auto s = std::make_unique<Source>();
    const ChainInfo& info = frames->info();
    validateChainInfo(info, name);
    s->meshes = app::plateMeshes(info, view_.tessellation);  // std::invalid_argument for a bad plate
    const double t = std::clamp(time_, info.frameTimes.front(), info.frameTimes.back());
    std::vector<StripState> first;
    statesAtTime(*frames, t, first, s->cache);  // PendingRead, FormatError: nothing changed yet
    s->frames = std::move(frames);
    s->name = name;
    s->prefetch = std::move(prefetch);

    std::unique_ptr<StripRenderer> renderer = lost_ ? nullptr : makeRenderer(s->meshes);
    const bool firstSource = !source_;
    source_ = std::move(s);
    renderer_ = std::move(renderer);
    time_ = t;
    picked_ = -1;
    haveFrame_ = false;
    error_.clear();
    if (!firstSource) fitRequested_ = true;  // a new chain: frame it (the first keeps a URL camera)
    dirty_ = true;
}

std::unique_ptr<StripRenderer> Viewer::makeRenderer(const std::vector<app::SceneMesh>& meshes) const {
    RendererOptions ro;
    ro.forceReplicated = options_.forceReplicated;
    auto r = std::make_unique<StripRenderer>(caps_, ro);
    for (const app::SceneMesh& m : meshes) r->addMesh(m.mesh, m.l);
    return r;
}

void Viewer::set(const std::string& key, const std::string& value) {
    app::ChainView& v = view_;
    if (key == "zoom") {
        if (value == "auto") {
            v.autoZoom = true;
        } else {
            const double z = number(key, value);
            if (z < 0 || z > 1e6) throw InputError("zoom: expected 0..1e6 or 'auto', got '" + value + "'");
            v.zoom = z;
            v.autoZoom = false;
        }
    } else if (key == "time") {
        const std::vector<double>& times = source_->frames->info().frameTimes;
        time_ = std::clamp(number(key, value), times.front(), times.back());
    } else if (key == "mode") {
        if (value != "exact" && value != "simplified") throw InputError("mode: expected exact or simplified");
        v.kinematics.mode = value == "exact" ? KinematicsMode::Exact : KinematicsMode::Simplified;
    } else if (key == "rigid") {
        v.kinematics.rigidEnds = flag(key, value);
    } else if (key == "overlay") {
        v.undeformedOverlay = flag(key, value);
    } else if (key == "normal") {
        if (value != "exact" && value != "rotated") throw InputError("normal: expected exact or rotated");
        v.kinematics.normal = value == "exact" ? NormalMode::Exact : NormalMode::Rotated;
    } else if (key == "field") {
        v.fieldColors = flag(key, value);
    } else if (key == "map") {
        try {
            v.map = parseColorMap(value);
        } catch (const std::invalid_argument& e) {
            throw InputError(std::string("map: ") + e.what());
        }
    } else if (key == "range") {
        if (value != "global" && value != "frame") throw InputError("range: expected global or frame");
        v.range = value == "global" ? app::RangeMode::Global : app::RangeMode::Frame;
    } else if (key == "view") {
        glm::dvec3 d, u;
        app::viewDirection(value, d, u);  // throws InputError for an unknown view
        v.view = value;
        fitRequested_ = true;
    } else if (key == "cam") {
        double c[9];
        std::istringstream in(value);
        std::string part;
        int n = 0;
        while (std::getline(in, part, ',')) {
            if (n == 9) throw InputError("cam: expected 9 numbers (eye, target, up)");
            c[n++] = number("cam", part);
        }
        if (n != 9) throw InputError("cam: expected 9 numbers (eye, target, up)");
        Camera cam;
        cam.eye = {c[0], c[1], c[2]};
        cam.target = {c[3], c[4], c[5]};
        cam.up = {c[6], c[7], c[8]};
        if (glm::length(cam.eye - cam.target) <= 0 || glm::length(glm::cross(cam.eye - cam.target, cam.up)) <= 0)
            throw InputError("cam: the eye must differ from the target and the up vector from the view direction");
        camera_ = cam;
        haveCamera_ = true;
        fitRequested_ = false;
        clipPending_ = true;  // near and far follow from the scene at the next draw
    } else if (key == "speed") {
        const double s = number(key, value);
        if (!(s > 0 && s <= 100)) throw InputError("speed: expected 0 < speed <= 100");
        speed_ = s;
    } else if (key == "loop") {
        loop_ = flag(key, value);
    } else {
        throw InputError(key + ": unknown key (zoom, time, mode, rigid, overlay, normal, field, map, range, view, "
                               "cam, speed, loop)");
    }
    dirty_ = true;
}

std::string Viewer::setState(const std::string& state) {
    std::string errors;
    std::istringstream in(state);
    std::string pair;
    while (std::getline(in, pair, '&')) {
        if (pair.empty()) continue;
        const size_t eq = pair.find('=');
        try {
            set(pair.substr(0, eq), eq == std::string::npos ? "" : pair.substr(eq + 1));
        } catch (const InputError& e) {
            errors += (errors.empty() ? "" : "; ") + std::string(e.what());
        }
    }
    return errors;
}

std::string Viewer::state() const {
    const app::ChainView& v = view_;
    std::string s = "zoom=" + (v.autoZoom ? std::string("auto") : exact(v.zoom));
    s += "&time=" + exact(time_);
    s += std::string("&mode=") + (v.kinematics.mode == KinematicsMode::Exact ? "exact" : "simplified");
    s += std::string("&rigid=") + (v.kinematics.rigidEnds ? "1" : "0");
    s += std::string("&overlay=") + (v.undeformedOverlay ? "1" : "0");
    s += std::string("&normal=") + (v.kinematics.normal == NormalMode::Exact ? "exact" : "rotated");
    s += std::string("&field=") + (v.fieldColors ? "1" : "0");
    s += std::string("&map=") + colorMapName(v.map);
    s += std::string("&range=") + (v.range == app::RangeMode::Global ? "global" : "frame");
    s += "&view=" + v.view;
    s += "&speed=" + exact(speed_);
    s += std::string("&loop=") + (loop_ ? "1" : "0");
    if (haveCamera_ && !fitRequested_) {
        const Camera& c = camera_;
        s += "&cam=";
        const double n[9] = {c.eye.x, c.eye.y, c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z};
        for (int i = 0; i < 9; ++i) s += (i ? "," : "") + exact(n[i]);
    }
    return s;
}

void Viewer::command(const std::string& name) {
    const std::vector<double>& times = source_->frames->info().frameTimes;
    if (name == "play") {
        if (!loop_ && time_ >= times.back()) time_ = times.front();
        playing_ = true;
    } else if (name == "pause") {
        playing_ = false;
    } else if (name == "toggle") {
        command(playing_ ? "pause" : "play");
    } else if (name == "first") {
        playing_ = false;
        time_ = times.front();
    } else if (name == "last") {
        playing_ = false;
        time_ = times.back();
    } else if (name == "next") {
        stepFrame(+1);
    } else if (name == "prev") {
        stepFrame(-1);
    } else if (name == "fit") {
        fitRequested_ = true;
    } else {
        throw InputError(name + ": unknown command (play, pause, toggle, first, prev, next, last, fit)");
    }
    lastNow_ = -1;  // playback restarts from now, not from the last tick
    dirty_ = true;
}

void Viewer::stepFrame(int direction) {
    playing_ = false;
    const std::vector<double>& t = source_->frames->info().frameTimes;
    const double eps = 1e-9 * std::max(1.0, std::abs(t.back() - t.front()));
    if (direction > 0) {
        const auto it = std::upper_bound(t.begin(), t.end(), time_ + eps);
        time_ = it == t.end() ? t.back() : *it;
    } else {
        const auto it = std::lower_bound(t.begin(), t.end(), time_ - eps);
        time_ = it == t.begin() ? t.front() : *(it - 1);
    }
}

void Viewer::orbit(double dx, double dy) {
    if (!haveCamera_ || fitRequested_ || clipPending_) return;
    Orbit o = orbitFrom(camera_, sceneRadius_);
    orbitRotate(o, dx, dy);
    camera_ = cameraFrom(o);
    dirty_ = true;
}

void Viewer::pan(double dx, double dy) {
    if (!haveCamera_ || fitRequested_ || clipPending_) return;
    Orbit o = orbitFrom(camera_, sceneRadius_);
    orbitPan(o, dx, dy);
    camera_ = cameraFrom(o);
    dirty_ = true;
}

void Viewer::dolly(double steps) {
    if (!haveCamera_ || fitRequested_ || clipPending_) return;
    Orbit o = orbitFrom(camera_, sceneRadius_);
    orbitDolly(o, steps);
    camera_ = cameraFrom(o);
    dirty_ = true;
}

void Viewer::scanStep() {
    if (!source_ || source_->scanDone()) return;
    Source& s = *source_;
    const Clock::time_point t0 = Clock::now();
    std::vector<StripState> states;
    try {
        while (!s.scanDone() && msSince(t0) < 8) {
            s.frames->readFrame(s.scanned, states);
            const app::FieldRange f = app::frameFieldRange(states);
            if (!f.empty()) {
                s.range.add(f.min);
                s.range.add(f.max);
            }
            ++s.scanned;
            if (view_.range == app::RangeMode::Global && (s.scanDone() || s.scanned % 64 == 0)) dirty_ = true;
        }
    } catch (const PendingRead&) {
        // the bytes are on their way; dataArrived() brings the next step
    } catch (const std::exception& e) {
        error_ = e.what();
        s.scanned = s.frames->info().frameCount();
        dirty_ = true;
    }
}

bool Viewer::rebuildFrame(int width, int height) {
    Source& s = *source_;
    view_.width = width;
    view_.height = height;
    try {
        frame_ = app::chainFrame(*s.frames, s.name, time_, view_, s.cache, s.meshes,
                                 view_.range == app::RangeMode::Global ? &s.range : nullptr);
        haveFrame_ = true;
        waiting_ = false;
    } catch (const PendingRead&) {
        waiting_ = true;
        return false;
    } catch (const std::exception& e) {  // a frame that cannot be read: keep the last picture
        error_ = e.what();
        return false;
    }
    if (playing_ && s.prefetch) {
        const std::vector<double>& t = s.frames->info().frameTimes;
        const size_t k = size_t(std::upper_bound(t.begin(), t.end(), time_) - t.begin());
        for (size_t i = k; i < std::min(t.size(), k + 3); ++i) s.prefetch(i);
        if (loop_ && k + 3 > t.size()) s.prefetch(0);
    }
    return true;
}

void Viewer::fit() {
    sceneRadius_ = app::sceneBounds(frame_.scene).radius();
    camera_ = app::sceneCamera(frame_.scene);  // the fit `stripview render` makes
    haveCamera_ = true;
    fitRequested_ = false;
}

Camera Viewer::clipped(Camera c) const {
    // Near and far around the scene as cameraFrom sets them.
    const double d = glm::length(c.eye - c.target), r = std::max(sceneRadius_, 1e-12);
    c.nearPlane = std::max(d - 2 * r, d * 1e-3);
    c.farPlane = d + 2 * r;
    return c;
}

bool Viewer::tick(double now, int width, int height) {
    if (!source_) return false;
    if (lastNow_ >= 0 && playing_ && !waiting_) {
        const std::vector<double>& t = source_->frames->info().frameTimes;
        const double span = t.back() - t.front();
        time_ += std::min(now - lastNow_, 0.25) * speed_;  // a background tab does not jump ahead
        if (time_ > t.back()) {
            if (loop_ && span > 0) {
                time_ = t.front() + std::fmod(time_ - t.front(), span);
            } else {
                time_ = t.back();
                playing_ = false;
            }
        }
        dirty_ = true;
    }
    lastNow_ = now;
    if (width != width_ || height != height_) dirty_ = true;
    scanStep();
    if (lost_ || !dirty_ || width <= 0 || height <= 0) return false;
    dirty_ = false;
    width_ = width;
    height_ = height;
    draw(width, height);
    return true;
}

bool Viewer::prepare(int width, int height) {
    const bool fresh = rebuildFrame(width, height);
    if (!haveFrame_) return false;
    app::Scene& scene = frame_.scene;
    scene.width = width;  // a frame kept while the next one loads may be of the old size
    scene.height = height;
    if (fresh && (fitRequested_ || !haveCamera_)) fit();
    if (!haveCamera_) return false;
    if (clipPending_) {  // a camera from the URL
        sceneRadius_ = app::sceneBounds(scene).radius();
        camera_ = clipped(camera_);
        clipPending_ = false;
    }
    if (fresh) error_.clear();
    return true;
}

void Viewer::draw(int width, int height) {
    const Clock::time_point t0 = Clock::now();
    if (!prepare(width, height)) return;
    const app::Scene& scene = frame_.scene;
    try {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, width, height);
        stats_ = app::drawScene(*renderer_, scene, camera_, DeformPath::Gpu);
        drawHighlight(scene, camera_);
        ++frames_;
    } catch (const std::exception& e) {
        error_ = e.what();
        throw;  // web/main.cpp reports it on the console
    }
    drawMs_ = msSince(t0);
}

void Viewer::drawHighlight(const app::Scene& scene, const Camera& camera) {
    if (picked_ < 0 || size_t(picked_) >= scene.strips.states.size()) return;
    if (!scene.strips.visible.empty() && !scene.strips.visible[size_t(picked_)]) return;
    StripDraw one;
    one.states = {scene.strips.states[size_t(picked_)]};
    one.meshOfStrip = {scene.strips.meshOfStrip[size_t(picked_)]};
    LayerStyle style = scene.layers.front().style;
    style.fieldColors = false;
    style.color = kHighlight;
    stats_.add(renderer_->draw(one, style, scene.field, app::sceneView(scene, camera)));
}

int Viewer::pick(int x, int y) {
    if (lost_ || width_ <= 0 || height_ <= 0 || x < 0 || y < 0 || x >= width_ || y >= height_) return -1;
    if ((dirty_ || !haveFrame_) && !prepare(width_, height_)) return -1;  // what the next frame shows
    if (!pickTarget_ || pickTarget_->width() != width_ || pickTarget_->height() != height_)
        pickTarget_ = std::make_unique<RenderTarget>(caps_, width_, height_, 1);  // exact ids: no antialiasing
    app::Scene& scene = frame_.scene;
    scene.width = width_;
    scene.height = height_;
    pickTarget_->bind();
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    renderer_->drawPickIds(scene.strips, scene.layers.front().style, app::sceneView(scene, camera_));
    unsigned char px[4] = {0, 0, 0, 0};
    glReadPixels(x, height_ - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    checkGl("pick: read the id");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    const long id = long(px[0]) + 256L * px[1] + 65536L * px[2];
    picked_ = id > 0 && size_t(id) <= scene.strips.states.size() ? int(id - 1) : -1;
    dirty_ = true;
    return picked_;
}

nlohmann::json Viewer::info() const {
    using nlohmann::json;
    json j;
    if (!source_) return j;
    const ChainInfo& ci = source_->frames->info();
    const std::vector<double>& t = ci.frameTimes;
    j["source"] = source_->name;
    j["plates"] = ci.plateCount();
    j["types"] = ci.types.size();
    j["frames"] = ci.frameCount();
    j["t0"] = t.front();
    j["t1"] = t.back();
    j["time"] = time_;
    j["frame"] = size_t(std::min<std::ptrdiff_t>(std::lower_bound(t.begin(), t.end(), time_ - 1e-12) - t.begin(),
                                                 std::ptrdiff_t(t.size() - 1)));
    j["playing"] = playing_;
    j["loop"] = loop_;
    j["speed"] = speed_;
    j["zoom"] = haveFrame_ ? frame_.zoom : view_.zoom;
    j["autoZoom"] = view_.autoZoom;
    j["scan"] = {{"done", source_->scanDone()}, {"frames", source_->scanned}};
    j["waiting"] = waiting_;
    j["dirty"] = dirty_;  // a change not drawn yet
    j["lost"] = lost_;
    j["restores"] = restores_;
    j["error"] = error_;
    j["warnings"] = haveFrame_ ? json(frame_.warnings) : json::array();
    j["width"] = width_;
    j["height"] = height_;
    j["stats"] = {{"drawCalls", stats_.drawCalls}, {"strips", stats_.strips}, {"vertices", stats_.vertices},
                  {"ms", drawMs_}, {"frames", frames_}};
    j["batching"] = renderer_ ? renderer_->describe() : "";
    j["batchSize"] = renderer_ ? renderer_->batchSize() : 0;
    j["instanced"] = renderer_ ? renderer_->instanced() : false;
    j["context"] = caps_.version + " / " + caps_.renderer;
    j["maxVertexUniformVectors"] = caps_.maxVertexUniformVectors;

    if (haveFrame_ && view_.fieldColors) {
        const Legend& l = frame_.legend;
        std::string gradient = "linear-gradient(to right";
        for (int i = 0; i <= 10; ++i) {
            const glm::vec3 c = sampleColorMap(l.map, float(i) / 10.0f);
            char stop[64];
            std::snprintf(stop, sizeof stop, ", rgb(%d, %d, %d) %d%%", int(std::lround(c.r * 255)),
                          int(std::lround(c.g * 255)), int(std::lround(c.b * 255)), i * 10);
            gradient += stop;
        }
        gradient += ")";
        j["legend"] = {{"title", l.title},
                       {"map", colorMapName(l.map)},
                       {"min", l.min},
                       {"max", l.max},
                       {"ticks", {formatTick(l.min), formatTick((l.min + l.max) / 2), formatTick(l.max)}},
                       {"gradient", gradient},
                       {"range", view_.range == app::RangeMode::Global ? "global" : "frame"}};
    } else {
        j["legend"] = nullptr;
    }

    if (haveFrame_ && picked_ >= 0 && size_t(picked_) < frame_.scene.strips.states.size()) {
        const StripState& s = frame_.scene.strips.states[size_t(picked_)];
        const PlateType& type = ci.types.at(ci.plateType.at(size_t(picked_)));
        const double L = glm::length(s.B - s.A);
        const glm::dvec3 M = (s.A + s.B) * 0.5;
        j["picked"] = {{"plate", picked_},
                       {"type", type.name},
                       {"pitch", type.pitch},
                       {"time", time_},
                       {"strain", L / type.pitch - 1},
                       {"twist", s.phi1 - s.phi0},
                       {"phi0", s.phi0},
                       {"phi1", s.phi1},
                       {"du0", s.du0},
                       {"du1", s.du1},
                       {"f0", s.f0},
                       {"f1", s.f1},
                       {"field", ci.fieldName},
                       {"unit", ci.fieldUnit},
                       {"midpoint", {M.x, M.y, M.z}},
                       {"valid", isFinite(s)}};
    } else {
        j["picked"] = nullptr;
    }
    return j;
}

std::vector<uint8_t> Viewer::screenshotPng(int width, int height, bool transparent, bool legend) {
    if (lost_) throw std::runtime_error("screenshot: the WebGL context is lost; try again once it is restored");
    if (width_ <= 0 || ((dirty_ || !haveFrame_) && !prepare(width_, height_)))  // the state as set
        throw std::runtime_error("screenshot: nothing to show yet (the file is still being read?)");
    RenderTarget target(caps_, width, height, 4);
    target.bind();
    app::Scene scene = frame_.scene;
    scene.width = width;
    scene.height = height;
    if (transparent) scene.background = {1, 1, 1, 0};
    app::drawScene(*renderer_, scene, camera_, DeformPath::Gpu);
    drawHighlight(scene, camera_);
    Image image = target.readPixels();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (legend) drawLegend(image, frame_.legend);
    writePng(image, kStatePath);  // the PNG writer the CLI uses, into memory
    std::ifstream in(kStatePath, std::ios::binary);
    std::vector<uint8_t> png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::remove(kStatePath);
    dirty_ = true;
    return png;
}

void Viewer::contextLost() {
    lost_ = true;
    renderer_.reset();  // glDelete* of a lost context do nothing
    pickTarget_.reset();
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }
}

void Viewer::contextRestored(void* (*getProc)(const char*)) {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }
    caps_ = detectCaps(getProc, options_.caps);
    renderer_ = makeRenderer(source_->meshes);
    lost_ = false;
    ++restores_;
    dirty_ = true;
}

}  // namespace stripview::web
