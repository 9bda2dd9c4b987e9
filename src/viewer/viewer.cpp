#include "viewer/viewer.hpp"

#include "chain/body_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"
#include "render/colormap.hpp"
#include "render/legend.hpp"
#include "viewer/compare.hpp"
#include "viewer/draw_scene.hpp"
#include "viewer/legend_overlay.hpp"
#include "viewer/map_overlay.hpp"
#include "core/strip.hpp"
#include "viewer/playback.hpp"

namespace stripview {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// The field-range scan of a streamed file gives back control after this long per tick.
constexpr double kScanSliceMs = 8;

}  // namespace

struct Viewer::Source {
    std::unique_ptr<FrameSource> frames;
    std::string name;
    std::vector<SceneMesh> meshes;
    std::vector<Mesh> bodyMeshes;  // per body type
    FrameCache cache;
    BodyCache bodyCache;
    RunScan run;  // the colour range and the deformation over the frames scanned so far
    bool scanDone() const { return run.frames >= frames->info().frameCount(); }
    const std::vector<double>& times() const { return frames->info().frameTimes; }
};

Command parseCommand(const std::string& name) {
    static const std::pair<const char*, Command> names[] = {
        {"play", Command::Play}, {"pause", Command::Pause}, {"toggle", Command::Toggle}, {"first", Command::First},
        {"prev", Command::Previous}, {"next", Command::Next}, {"last", Command::Last}, {"fit", Command::Fit}};
    for (const auto& [n, c] : names)
        if (name == n) return c;
    throw InputError(name + ": unknown command (play, pause, toggle, first, prev, next, last, fit)");
}

Viewer::Viewer(GetProc getProc, const ViewerOptions& options) : options_(options) {
    caps_ = detectCaps(getProc, options_.caps);
}

Viewer::~Viewer() = default;

const ChainInfo& Viewer::info() const { return source_->frames->info(); }

FrameSource& Viewer::frameSource() { return *source_->frames; }

FrameSource* Viewer::compareSource() { return compare_ ? compare_->frames.get() : nullptr; }

// --- the source ------------------------------------------------------------------------

void Viewer::open(std::unique_ptr<FrameSource> frames, const std::string& name) {
    auto s = std::make_unique<Source>();
    const ChainInfo& info = frames->info();
    validateChainInfo(info, name);
    s->meshes = plateMeshes(info, settings_.view.tessellation);  // std::invalid_argument for a bad plate
    s->bodyMeshes = bodyMeshes(info);
    checkChainVertices(info, s->meshes, s->bodyMeshes, settings_.view);  // as render's bound, when it opens
    const double wanted = std::isnan(settings_.time) ? info.frameTimes.front() : settings_.time;
    const double t = std::clamp(wanted, info.frameTimes.front(), info.frameTimes.back());
    std::vector<StripState> first;
    const bool ready = framesReadyAt(*frames, t);
    if (ready) statesAtTime(*frames, t, first, s->cache);  // FormatError: nothing changed yet
    else requestFramesAt(*frames, t);                     // streamed: waiting until they came
    s->frames = std::move(frames);
    s->name = name;

    std::unique_ptr<StripRenderer> renderer = lost_ ? nullptr : makeRenderer(s->meshes);
    std::unique_ptr<BodyRenderer> bodies = lost_ ? nullptr : makeBodyRenderer(s->bodyMeshes);
    const bool firstSource = !source_;
    if (compare_) {  // B was compared with the chain now replaced
        settings_.view = shownView(settings_.view);
        compare_.reset();
        compareFrame_ = ChainFrame{};
    }
    source_ = std::move(s);
    ++opens_;
    renderer_ = std::move(renderer);
    bodyRenderer_ = std::move(bodies);
    pickedBody_ = -1;
    settings_.time = t;
    haveFrame_ = false;
    waiting_ = !ready;
    error_.clear();
    if (!firstSource) {  // a new chain: frame it (the first keeps a camera and pick set before it)
        fitRequested_ = true;
        orbiting_ = false;
        settings_.picked = -1;
    }
    if (settings_.picked >= int(info.plateCount())) settings_.picked = -1;
    if (settings_.track >= int(info.plateCount())) settings_.track = -1;
    anchorPending_ = true;
    radiusPending_ = true;
    dirty_ = true;
}

void Viewer::openCompare(std::unique_ptr<FrameSource> b, const std::string& name) {
    if (!source_) throw InputError("compare: open a run first");
    compare_ = openCompareRun(info(), source_->name, std::move(b), name);
    ++compares_;
    fitRequested_ = true;  // two views (or the fit to both runs, as render --compare frames them)
    orbiting_ = false;
    haveFrame_ = false;
    dirty_ = true;
}

void Viewer::closeCompare() {
    settings_.view = shownView(settings_.view);  // while compare_ is there to say diff:Q is Q
    compare_.reset();
    ++compares_;
    compareFrame_ = ChainFrame{};
    haveFrame_ = false;
    dirty_ = true;
}

CompareLayout Viewer::layout() const {
    if (!compare_) return CompareLayout::Single;
    if (settings_.view.colorBy.rfind("diff:", 0) == 0) return CompareLayout::Single;  // one view, A - B
    return settings_.layout == CompareLayout::Auto ? CompareLayout::Side : settings_.layout;
}
bool Viewer::sideBySide() const { return layout() == CompareLayout::Side; }
int Viewer::viewWidth(int width) const { return sideBySide() ? std::max(1, width / 2) : width; }
ChainView Viewer::shownView(ChainView v) const {
    if (compare_ && v.colorBy.rfind("diff:", 0) == 0) v.colorBy = v.colorBy.substr(5);
    return v;
}

std::unique_ptr<StripRenderer> Viewer::makeRenderer(const std::vector<SceneMesh>& meshes) const {
    RendererOptions ro;
    ro.forceReplicated = replicated();
    ro.frustumCulling = options_.frustumCulling;
    ro.flushEveryStrips = options_.flushEveryStrips;
    ro.ownsContext = options_.ownsContext;
    auto r = std::make_unique<StripRenderer>(caps_, ro);
    addSceneMeshes(*r, meshes);
    return r;
}

std::unique_ptr<BodyRenderer> Viewer::makeBodyRenderer(const std::vector<Mesh>& meshes) const {
    RendererOptions ro;
    ro.forceReplicated = replicated();
    ro.frustumCulling = options_.frustumCulling;
    ro.ownsContext = options_.ownsContext;
    auto r = std::make_unique<BodyRenderer>(caps_, ro);
    for (const Mesh& m : meshes)
        if (m.vertexCount() > 0) r->addMesh(m);  // a type no body uses (bodyMeshes): not in the scene
    return r;
}

// --- settings and commands ---------------------------------------------------------------

// "track: plate N is past the last plate M", or "" when the plate is there (or none is).
std::string Viewer::trackProblem(const ViewSettings& s) const {
    if (!source_ || s.track < int(info().plateCount())) return "";
    return "track: plate " + std::to_string(s.track) + " is past the last plate " + std::to_string(info().plateCount() - 1);
}

void Viewer::set(const std::string& key, const std::string& value) {
    ViewSettings next = settings_;
    applySetting(next, key, value);
    checkSettings(next);
    const std::string problem = trackProblem(next);
    if (!problem.empty()) throw InputError(problem);
    adopt(std::move(next), {key});
}

std::string Viewer::setState(const std::string& state) {
    ViewSettings next = settings_;
    std::vector<std::string> keys;
    std::string errors = applySettings(next, state, &keys);
    const std::string problem = trackProblem(next);
    if (!problem.empty()) {  // the other keys apply
        errors += (errors.empty() ? "" : "; ") + problem;
        next.track = settings_.track;
    }
    try {
        adopt(std::move(next), keys);
    } catch (const std::exception& e) {
        return errors + (errors.empty() ? "" : "; ") + e.what();
    }
    return errors;
}

// Takes settings that passed the vocabulary's checks, with what the keys set imply here.
void Viewer::adopt(ViewSettings next, const std::vector<std::string>& keys) {
    if (renderer_) renderer_->forgetLevels();  // a new state: its picture, whatever came before
    // Another plate tracked, or none: the view goes on from where it is drawn now.
    if ((next.track != settings_.track || next.trackPosition != settings_.trackPosition) && trackAnchor_ &&
        trackNow_ && haveCamera_) {
        camera_ = tracked(orbiting_ ? cameraFrom(orbit_) : camera_);
        orbiting_ = false;
        trackAnchor_ = trackNow_;
    }
    unsigned effects = kRedraw;  // of every key given (settings.hpp's table)
    for (const std::string& key : keys) effects |= settingEffects(key);
    if ((effects & kRemesh) && next.view.tessellation != settings_.view.tessellation && source_) {
        std::vector<SceneMesh> meshes = plateMeshes(info(), next.view.tessellation);
        std::unique_ptr<StripRenderer> renderer = lost_ ? nullptr : makeRenderer(meshes);
        source_->meshes = std::move(meshes);
        renderer_ = std::move(renderer);
    }
    if (effects & kExtent) radiusPending_ = true;  // the near and far planes move with the chain's extent
    if ((effects & kRescan) && source_ && next.view.colorBy != settings_.view.colorBy) {
        colorQuantity(info(), shownView(next.view));  // InputError for a name the chain lacks: nothing changes
        source_->run = RunScan{};                     // the global range of the other quantity
    }
    for (const std::string& key : keys) {  // in order: the last of a refit and a camera wins
        const unsigned e = settingEffects(key);
        if (e & kRefit) {  // a preset view or a close-up: fitted
            fitRequested_ = true;
            orbiting_ = false;
        } else if ((e & kCamera) && next.camera) {
            camera_ = *next.camera;
            haveCamera_ = true;
            orbiting_ = fitRequested_ = false;
            clipPending_ = true;  // near and far follow from the scene at the next draw
        }
    }
    if (effects & kAnchor) anchorPending_ = true;
    if (source_ && !std::isnan(next.time))
        next.time = std::clamp(next.time, source_->times().front(), source_->times().back());
    if (source_ && next.picked >= int(info().plateCount())) next.picked = -1;
    if (keys.size() == 1 && keys[0] == "time") moving_ = true;  // scrubbing: the time alone, again and again
    settings_ = std::move(next);
    dirty_ = true;
}

std::string Viewer::state() const {
    ViewSettings s = settings_;
    s.camera.reset();
    if (haveCamera_ && !fitRequested_) s.camera = camera();
    return formatSettings(s);
}

void Viewer::command(Command c) {
    if (!source_) return;
    const std::vector<double>& times = source_->times();
    double& time = settings_.time;
    switch (c) {
        case Command::Play:
            if (!settings_.loop && time >= times.back()) time = times.front();
            playing_ = true;
            moving_ = true;  // its first frame too: no frame at rest before the playback's
            break;
        case Command::Pause: playing_ = false; break;
        case Command::Toggle: command(playing_ ? Command::Pause : Command::Play); return;
        case Command::First: playing_ = false; time = times.front(); break;
        case Command::Last: playing_ = false; time = times.back(); break;
        case Command::Next: playing_ = false; time = nextFrameTime(times, time); break;
        case Command::Previous: playing_ = false; time = previousFrameTime(times, time); break;
        case Command::Fit: fitRequested_ = true; orbiting_ = false; break;
    }
    lastNow_ = -1;  // playback restarts from now, not from the last tick
    dirty_ = true;
}

// --- the camera --------------------------------------------------------------------------

Camera Viewer::camera() const {
    return clippedCamera(tracked(orbiting_ ? cameraFrom(orbit_) : camera_), sceneRadius_);
}

bool Viewer::platePose(PlatePose& out) const {
    const int p = settings_.track;
    const Scene& scene = frame_.scene;
    if (p < 0 || size_t(p) >= scene.strips.states.size()) return false;
    if (!scene.strips.visible.empty() && !scene.strips.visible[size_t(p)]) return false;  // NaN in this frame
    const StripState& state = scene.strips.states[size_t(p)];
    const double l = scene.meshes[scene.strips.meshOfStrip[size_t(p)]].l;
    // The plate as drawn: zoomed, so the tracked plate stays put at any zoom.
    const StripFrame<double> f = prepareStrip(state, l, frame_.zoom);
    out.origin = f.M;
    out.axes = settings_.trackPosition ? glm::dmat3(1.0) : glm::dmat3(f.chord.tau, f.chord.nu, f.chord.n);
    return true;
}

// After a fresh frame: the plate's pose now, and the anchor where the camera was just set.
void Viewer::updateTrack() {
    if (settings_.track < 0) {
        trackAnchor_.reset();
        trackNow_.reset();
        return;
    }
    PlatePose pose;
    if (!platePose(pose)) return;  // an invalid state: the camera stays where it was
    trackNow_ = pose;
    if (anchorPending_ || !trackAnchor_) {
        trackAnchor_ = pose;
        anchorPending_ = false;
    }
}

Camera Viewer::tracked(Camera c) const {
    if (settings_.track < 0 || !trackAnchor_ || !trackNow_) return c;
    const glm::dmat3 r = trackNow_->axes * glm::transpose(trackAnchor_->axes);
    c.eye = r * (c.eye - trackAnchor_->origin) + trackNow_->origin;
    c.target = r * (c.target - trackAnchor_->origin) + trackNow_->origin;
    c.up = r * c.up;
    return c;
}

Orbit& Viewer::beginOrbit() {
    // Tracking: a drag starts from the camera as drawn now, which becomes the set one.
    if (trackAnchor_ && trackNow_ && !(*trackAnchor_ == *trackNow_)) {
        camera_ = tracked(orbiting_ ? cameraFrom(orbit_) : camera_);
        trackAnchor_ = trackNow_;
        orbiting_ = false;
    }
    if (!orbiting_) {
        orbit_ = orbitFrom(camera_, sceneRadius_);
        orbiting_ = true;
    }
    dirty_ = true;
    moving_ = true;
    return orbit_;
}

void Viewer::orbit(double dx, double dy) {
    if (cameraReady()) orbitRotate(beginOrbit(), dx, dy);
}

void Viewer::pan(double dx, double dy) {
    if (cameraReady()) orbitPan(beginOrbit(), dx, dy);
}

void Viewer::dolly(double steps) {
    if (cameraReady()) orbitDolly(beginOrbit(), steps);
}

// The radius of what is drawn: near and far planes around both runs when comparing, so that
// A beside B and B beside A are drawn with the same depth values.
double Viewer::shownRadius() const {
    Bounds b = sceneBounds(frame_.scene);
    if (compare_) b.add(sceneBounds(compareFrame_.scene));
    return b.radius();
}

void Viewer::fit() {
    sceneRadius_ = shownRadius();
    camera_ = sceneCamera(frame_.scene);  // the fit `stripview render` makes
    if (compare_) camera_ = cameraOfBoth(frame_.scene, compareFrame_.scene);  // as render --compare
    haveCamera_ = true;
    anchorPending_ = true;
    orbiting_ = fitRequested_ = radiusPending_ = false;
}

// --- frames ------------------------------------------------------------------------------

namespace {

// Adds frames of `source` to `run` for about kScanSliceMs from t0; true when the picture
// depends on what was added (and so is drawn again).
bool scanSlice(FrameSource& source, const QuantitySpec& q, RunScan& run, const ChainView& view, Clock::time_point t0) {
    const ChainInfo& info = source.info();
    const bool uses = view.range == RangeMode::Global || view.autoZoom || q.envelope != Envelope::None;
    bool changed = false;
    std::vector<StripState> states;
    while (run.frames < info.frameCount() && msSince(t0) < kScanSliceMs) {
        if (!source.readyOrRequest(run.frames)) break;  // dataArrived() brings the next step
        source.readFrame(run.frames, states, q.field);
        showQuantity(info, q, states);
        run.add(info, states, q);
        if (uses && (run.frames == info.frameCount() || run.frames % 64 == 0)) changed = true;
    }
    return changed;
}

}  // namespace

void Viewer::scanStep() {
    if (!source_) return;
    const Clock::time_point t0 = Clock::now();
    const ChainView shown = shownView(settings_.view);
    // A first, then B (compared runs share one zoom and one colour range: runOfBoth).
    RunScan& run = !source_->scanDone() ? source_->run : compare_ ? compare_->run : source_->run;
    if (source_->scanDone() && (!compare_ || compare_->scanDone())) return;
    try {
        if (&run == &source_->run) {
            if (scanSlice(*source_->frames, colorQuantity(info(), shown), run, shown, t0)) dirty_ = true;
        } else {
            ChainView b = shown;
            if (b.colorBy.empty()) b.colorBy = compare_->defaultColour;
            if (scanSlice(*compare_->frames, colorQuantity(compare_->frames->info(), b), run, shown, t0)) dirty_ = true;
        }
    } catch (const std::exception& e) {
        error_ = e.what();
        run.frames = &run == &source_->run ? info().frameCount() : compare_->frames->info().frameCount();
        dirty_ = true;
    }
}

// A slice of the chain map overlay's pass; true when its picture changed.
bool Viewer::mapOverlayStep() {
    if (!source_ || width_ <= 0 || height_ <= 0) return false;
    if (!mapOverlay_) mapOverlay_ = std::make_unique<MapOverlay>(options_.ownsContext);
    try {
        return mapOverlay_->update(*source_->frames, opens_, mapQuantity(), width_, height_, kScanSliceMs);
    } catch (const std::exception& e) {
        error_ = e.what();
        return false;
    }
}

std::string Viewer::mapQuantity() const {
    QuantitySpec q = colorQuantity(info(), shownView(settings_.view));
    q.envelope = Envelope::None;  // max:strain maps strain over time
    q.difference = false;
    return quantitySpecName(info(), q);
}

void Viewer::finishScan() {
    const auto scanned = [this] { return source_->run.frames + (compare_ ? compare_->run.frames : 0); };
    while (source_ && (!source_->scanDone() || (compare_ && !compare_->scanDone()))) {
        const size_t before = scanned();
        scanStep();
        if (scanned() == before) return;  // a streamed source waiting for bytes
    }
}

// Both runs at the same time with one zoom and one colour range (runOfBoth, shareRange), each
// labelled in its legend; by the layout: B beside A, B as A's ghost, or A coloured by A - B.
void Viewer::compareFrames(const ChainView& view) {
    Source& s = *source_;
    const RunScan runA = runOfBoth(s.run, compare_->run), runB = runOfBoth(compare_->run, s.run);
    ChainFrame a = chainFrame(*s.frames, s.name, settings_.time, view, s.cache, s.meshes, &runA, &s.bodyMeshes,
                              &s.bodyCache);
    ChainFrame b = compareFrame(*compare_, settings_.time, view, &runB, s.meshes, a);
    const CompareLayout shown = layout();
    const bool difference = settings_.view.colorBy.rfind("diff:", 0) == 0;
    largestDifference_ = difference ? colourByDifference(a, b, info(), colorQuantity(info(), view)) : 0;
    if (!difference) shareRange(a, b);
    const std::string nameA = printable(s.name, 60), nameB = printable(compare_->name, 60);
    a.legend.lines.insert(a.legend.lines.begin(), "A: " + nameA);
    b.legend.lines.insert(b.legend.lines.begin(), "B: " + nameB);
    if (shown != CompareLayout::Side)
        a.legend.lines.insert(a.legend.lines.begin() + 1, (shown == CompareLayout::Overlay ? "B (orange): " : "B: ") + nameB);
    a.warnings.insert(a.warnings.end(), b.warnings.begin(), b.warnings.end());
    if (shown == CompareLayout::Overlay) b.scene = overlayScene(a.scene, std::move(b.scene));
    compareFrame_ = std::move(b);
    frame_ = std::move(a);
}

bool Viewer::readyAt(double time) {
    if (!source_) return false;
    bool ready = true;
    for (FrameSource* f : {source_->frames.get(), compareSource()})
        if (f && !framesReadyAt(*f, time)) {
            requestFramesAt(*f, time);
            ready = false;
        }
    return ready;
}

bool Viewer::rebuildFrame(int width, int height) {
    Source& s = *source_;
    if (!readyAt(settings_.time)) {  // the last picture stays; dataArrived() draws this one
        waiting_ = true;
        return false;
    }
    ChainView view = settings_.view;
    view.width = width;
    view.height = height;
    try {
        view = shownView(view);
        if (!compare_) {
            frame_ = chainFrame(*s.frames, s.name, settings_.time, view, s.cache, s.meshes, &s.run, &s.bodyMeshes,
                                &s.bodyCache);
        } else {
            compareFrames(view);
        }
        haveFrame_ = true;
        waiting_ = false;
    } catch (const std::exception& e) {  // a frame that cannot be read: keep the last picture
        error_ = e.what();
        return false;
    }
    if (playing_) prefetchAhead();
    return true;
}

void Viewer::prefetchAhead() {
    FrameSource& f = *source_->frames;
    const std::vector<double>& t = source_->times();
    const size_t k = size_t(std::upper_bound(t.begin(), t.end(), settings_.time) - t.begin());
    for (size_t i = k; i < std::min(t.size(), k + 3); ++i) f.readyOrRequest(i);
    if (settings_.loop && k + 3 > t.size()) f.readyOrRequest(0);
}

bool Viewer::prepare(int width, int height) {
    const bool fresh = rebuildFrame(width, height);
    if (!haveFrame_) return false;
    Scene& scene = frame_.scene;
    scene.width = width;  // a frame kept while the next one loads may be of the old size
    scene.height = height;
    scene.highlight = settings_.picked;
    if (fresh && (fitRequested_ || !haveCamera_)) fit();
    if (!haveCamera_) return false;
    if (fresh) updateTrack();
    // Near and far come from the scene's radius as the settings now make it, whatever came
    // before (a camera given as eye/target/up, or a change since the fit), so the same state
    // gives the same depth values and so the same picture in any viewer.
    if (clipPending_ || (fresh && radiusPending_)) {
        sceneRadius_ = shownRadius();
        clipPending_ = radiusPending_ = false;
    }
    if (fresh) error_.clear();
    return true;
}

// --- drawing -----------------------------------------------------------------------------

bool Viewer::tick(double now, const DrawTarget& target) {
    if (!source_) return false;
    if (lastNow_ >= 0 && playing_ && !waiting_) {
        const PlaybackStep step =
            advancePlayback(source_->times(), settings_.time, now - lastNow_, settings_.speed, settings_.loop);
        // A new time chooses the levels of detail afresh, as set("time") does: the plates'
        // own motion changes their errors more than the hysteresis margin, which held on
        // played frames ratchets them finer (20 % more vertices after two seconds).
        if (step.time != settings_.time && renderer_) renderer_->forgetLevels();
        settings_.time = step.time;
        if (step.stopped) playing_ = false;
        dirty_ = true;
        moving_ = true;
    }
    lastNow_ = now;
    if (target.width != width_ || target.height != height_ || target.framebuffer != framebuffer_) dirty_ = true;
    scanStep();
    if (settings_.chainMap && mapOverlayStep()) dirty_ = true;
    if (lost_ || target.width <= 0 || target.height <= 0) return false;
    const bool rest = !dirty_ && restPending_ && now - lastMotion_ >= kRestSeconds;
    if (!dirty_ && !rest) return false;
    const bool moving = dirty_ && moving_;
    if (moving) lastMotion_ = now;
    draw(target, moving);
    countFrame(now);
    return true;
}

void Viewer::countFrame(double now) {
    if (!drawTimes_.empty() && now < drawTimes_.back()) drawTimes_.clear();  // another clock
    drawTimes_.push_back(now);
    // Keep about a second (and never fewer than the last two).
    size_t drop = 0;
    while (drawTimes_.size() - drop > 2 && now - drawTimes_[drop] > 1.0) ++drop;
    drawTimes_.erase(drawTimes_.begin(), drawTimes_.begin() + long(drop));
}

void Viewer::redraw(const DrawTarget& target, double now) {
    if (!source_ || lost_ || target.width <= 0 || target.height <= 0) return;
    draw(target, restPending_ || moving_);  // what is on screen: the moving frame, or the one at rest
    if (now >= 0) countFrame(now);
}

void Viewer::drawAtRest(const DrawTarget& target) {
    if (!source_ || lost_ || target.width <= 0 || target.height <= 0) return;
    draw(target, false);
}

bool Viewer::ownAntialias(bool moving) const {
    if (surfaceSamples_ > 1) return false;  // the surface antialiases (a canvas's own MSAA)
    switch (settings_.antialias) {
        case Antialias::Off: return false;
        case Antialias::On: return true;
        case Antialias::Auto: return softwareGl() && !moving;
    }
    return false;
}

std::string Viewer::antialiasMode() const {
    if (surfaceSamples_ > 1) return "by the surface (" + std::to_string(surfaceSamples_) + " samples)";
    const std::string how = caps_.msaa ? "4x MSAA" : "2x2 supersampled";
    switch (settings_.antialias) {
        case Antialias::Off: return "off";
        case Antialias::On: return "every frame (" + how + ")";
        case Antialias::Auto: return softwareGl() ? "at rest (software GL, " + how + ")" : "off (GPU, aa=auto)";
    }
    return "off";
}

bool Viewer::coarseLod(bool moving) const {
    return moving && settings_.view.lod == LodMode::Auto && softwareGl();
}

std::string Viewer::lodMode() const {
    if (settings_.view.lod == LodMode::Off) return "off";
    if (settings_.view.lod == LodMode::Fine) return "fine";
    if (!softwareGl()) return "auto";
    std::ostringstream s;
    s << "auto (" << kMovingLodPixels << " px while moving: software GL)";
    return s.str();
}

namespace {

// The level-of-detail floor of every layer of both scenes (the run and the one compared) for
// one draw (LayerStyle::lodFloorPixels), back to none afterwards: a screenshot or a pick of the
// same scenes is a still picture.
class LodFloor {
public:
    LodFloor(Scene& a, Scene& b, double pixels) : scenes_{&a, &b} { set(pixels); }
    ~LodFloor() { set(0); }
    LodFloor(const LodFloor&) = delete;
    LodFloor& operator=(const LodFloor&) = delete;

private:
    void set(double pixels) {
        for (Scene* s : scenes_)
            for (SceneLayer& layer : s->layers) layer.style.lodFloorPixels = pixels;
    }
    Scene* scenes_[2];
};

}  // namespace

void Viewer::draw(const DrawTarget& target, bool moving) {
    const Clock::time_point t0 = Clock::now();
    dirty_ = false;
    if (target.samples >= 0) {
        surfaceSamples_ = target.samples;
    } else if (surfaceSamples_ < 0 || target.framebuffer != framebuffer_ || target.width != width_ ||
               target.height != height_) {
        // Client state: no wait for the GPU (asked again only when the target changes).
        glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
        surfaceSamples_ = glInt(GL_SAMPLES);
    }
    width_ = target.width;
    height_ = target.height;
    framebuffer_ = target.framebuffer;
    moving_ = false;
    if (!prepare(viewWidth(target.width), target.height)) return;
    const bool own = ownAntialias(moving);
    const bool coarse = coarseLod(moving);
    restPending_ = moving && (ownAntialias(false) != own || coarse);
    lastAntialiased_ = own || surfaceSamples_ > 1;
    // Another floor (a frame while moving after one at rest, or back) chooses afresh: the
    // moving frames as coarse as their floor allows, the frame at rest the still picture, and
    // neither held at the other's levels by the hysteresis.
    if (coarse != lastCoarse_ && renderer_) renderer_->forgetLevels();
    lastCoarse_ = coarse;
    const LodFloor floor(frame_.scene, compareFrame_.scene, coarse ? kMovingLodPixels : 0);
    try {
        RenderTarget* aa = nullptr;
        if (own) {
            if (!aaTarget_ || aaTarget_->width() != target.width || aaTarget_->height() != target.height)
                aaTarget_ = std::make_unique<RenderTarget>(caps_, target.width, target.height, 4);  // as render
            aa = aaTarget_.get();
        }
        stats_ = drawPicture(target.framebuffer, target.width, target.height, aa, mapOverlay_.get(), options_.frameLegend);
        ++framesDrawn_;
    } catch (const std::exception& e) {
        error_ = e.what();
        throw;  // the front end reports it
    }
    drawMs_ = msSince(t0);
}

DrawStats Viewer::drawScenes(const Camera& cam) {
    const DeformPath path = options_.deformPath;
    switch (layout()) {
        case CompareLayout::Side:
            return drawSideBySide(*renderer_, bodyRenderer_.get(), frame_.scene, compareFrame_.scene, cam, path);
        case CompareLayout::Overlay:  // B's ghost (compareFrames made it) over A, depth tested against A
            return drawOverlay(*renderer_, bodyRenderer_.get(), frame_.scene, compareFrame_.scene, cam, path);
        default:
            return drawScene(*renderer_, frame_.scene, cam, path, SceneClear::Background, bodyRenderer_.get());
    }
}

void Viewer::drawOverlays(int width, int height, int k, MapOverlay* map, bool legend) {
    if (legend && settings_.legend) {
        // Laid out at the picture's size, drawn k times larger: a supersampled target's box
        // filter gives back each legend pixel exactly.
        const int half = sideBySide() ? std::max(1, width / 2) : width;
        const auto draw = [&](std::unique_ptr<LegendOverlay>& o, const Legend& legend, int x, int w) {
            if (!o) o = std::make_unique<LegendOverlay>(options_.ownsContext);
            o->draw(caps_, legend, {x, 0, w, height}, width, height, k);
        };
        draw(legendOverlay_, frame_.legend, 0, half);
        if (sideBySide()) draw(compareLegendOverlay_, compareFrame_.legend, half, width - half);
    }
    if (settings_.chainMap && map) map->draw(caps_, width, height, settings_.time, k);
}

DrawStats Viewer::drawPicture(unsigned framebuffer, int width, int height, RenderTarget* aa, MapOverlay* map,
                              bool legend) {
    if (aa) {
        aa->bind();
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glViewport(0, 0, width, height);
    }
    const DrawStats stats = drawScenes(camera());
    // Into the antialiased frame before it is presented: the window at rest and a screenshot
    // then differ only in the last downsampling.
    drawOverlays(width, height, aa ? aa->supersample() : 1, map, legend);
    if (aa) {
        if (!presenter_) presenter_ = std::make_unique<ImageOverlay>(caps_, options_.ownsContext);
        presentTarget(*aa, *presenter_, framebuffer);
    }
    return stats;
}

int Viewer::pick(int x, int y) {
    if (!source_ || lost_ || width_ <= 0 || height_ <= 0 || x < 0 || y < 0 || x >= width_ || y >= height_) return -1;
    const int w = viewWidth(width_);  // side by side: B's half picks the same place in A
    if (sideBySide() && x >= w) x -= w;
    if ((dirty_ || !haveFrame_) && !prepare(w, height_)) return -1;  // what the next frame shows
    if (!pickTarget_ || pickTarget_->width() != w || pickTarget_->height() != height_)
        pickTarget_ = std::make_unique<RenderTarget>(caps_, w, height_, 1);  // exact ids: no antialiasing
    Scene& scene = frame_.scene;
    scene.width = w;
    scene.height = height_;
    pickTarget_->bind();
    drawScenePickIds(*renderer_, bodyRenderer_.get(), scene, camera());
    unsigned char px[4] = {0, 0, 0, 0};
    glReadPixels(x, height_ - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    checkGl("pick: read the id");
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    const long id = long(px[0]) + 256L * px[1] + 65536L * px[2];
    const size_t plates = scene.strips.states.size();
    settings_.picked = id > 0 && size_t(id) <= plates ? int(id - 1) : -1;
    pickedBody_ = size_t(id) > plates && size_t(id) <= plates + scene.bodies.draw.poses.size() ? int(id - 1 - long(plates)) : -1;
    scene.highlight = settings_.picked;
    dirty_ = true;
    return settings_.picked;
}

void Viewer::setSceneSizes(int width, int height) {
    frame_.scene.width = compareFrame_.scene.width = viewWidth(width);
    frame_.scene.height = compareFrame_.scene.height = height;
}

Image Viewer::screenshot(int width, int height, bool transparent, bool overlays) {
    if (lost_) throw std::runtime_error("screenshot: the GL context is lost; try again once it is restored");
    if (!source_ || ((dirty_ || !haveFrame_) && !prepare(viewWidth(width), height)))  // the state as set
        throw std::runtime_error("screenshot: nothing to show yet (the file is still being read?)");
    setSceneSizes(width, height);
    if (!shotTarget_ || shotTarget_->width() != width || shotTarget_->height() != height) {
        shotTarget_ = std::make_unique<RenderTarget>(caps_, width, height, 1);
        shotAa_.reset();
        if (options_.stillSamples > 1) shotAa_ = std::make_unique<RenderTarget>(caps_, width, height, options_.stillSamples);
    }
    if (overlays && settings_.chainMap) {  // the whole map, at the picture's size
        if (!shotMap_) shotMap_ = std::make_unique<MapOverlay>(options_.ownsContext);
        for (size_t before = size_t(-1); !shotMap_->done() && shotMap_->framesDone() != before;) {
            before = shotMap_->framesDone();
            shotMap_->update(*source_->frames, opens_, mapQuantity(), width, height, 50);
        }
    }
    const glm::vec4 background = frame_.scene.background, backgroundB = compareFrame_.scene.background;
    if (transparent) frame_.scene.background = compareFrame_.scene.background = {1, 1, 1, 0};
    renderer_->forgetLevels();  // another size: the screenshot and the next frame choose afresh
    stats_ = drawPicture(shotTarget_->framebuffer(), width, height, shotAa_.get(), overlays ? shotMap_.get() : nullptr,
                         overlays);
    renderer_->forgetLevels();
    frame_.scene.background = background;
    compareFrame_.scene.background = backgroundB;
    Image image = shotTarget_->readPixels();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    dirty_ = true;
    return image;
}

std::vector<uint8_t> Viewer::screenshotPng(int width, int height, bool transparent, bool legend) {
    return encodePng(screenshot(width, height, transparent, legend));
}

void Viewer::contextLost() {
    lost_ = true;
    renderer_.reset();  // glDelete* of a lost context do nothing
    bodyRenderer_.reset();
    pickTarget_.reset();
    aaTarget_.reset();
    presenter_.reset();
    shotAa_.reset();
    shotTarget_.reset();
    legendOverlay_.reset();
    compareLegendOverlay_.reset();
    if (mapOverlay_) mapOverlay_->contextLost();
    if (shotMap_) shotMap_->contextLost();
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }
}

void Viewer::contextRestored(GetProc getProc) {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
    }
    caps_ = detectCaps(getProc, options_.caps);
    if (source_) {
        renderer_ = makeRenderer(source_->meshes);
        bodyRenderer_ = makeBodyRenderer(source_->bodyMeshes);
    }
    lost_ = false;
    ++restores_;
    dirty_ = true;
}

// --- status ------------------------------------------------------------------------------

namespace {

// `s` as drawn: its field numbers are those of the quantity shown (showQuantity).
PickedPlate pickedPlate(const ChainInfo& ci, const StripState& s, int plate, const QuantitySpec& shown) {
    PickedPlate p;
    const PlateType& type = ci.types.at(ci.plateType.at(size_t(plate)));
    p.plate = plate;
    p.type = type.name;
    p.pitch = type.pitch;
    p.strain = glm::length(s.B - s.A) / type.pitch - 1;
    p.twist = s.phi1 - s.phi0;
    p.phi0 = s.phi0;
    p.phi1 = s.phi1;
    p.du0 = s.du0;
    p.du1 = s.du1;
    p.f0 = s.f0;
    p.f1 = s.f1;
    p.field = shown.quantity == Quantity::Field ? ci.fields.at(shown.field).name : quantityInfo(shown.quantity).name;
    p.unit = quantityUnit(ci, shown);
    p.midpoint = (s.A + s.B) * 0.5;
    p.valid = isFinite(s);
    return p;
}

}  // namespace

ViewerStatus Viewer::status() const {
    ViewerStatus st;
    st.dirty = dirty_ || restPending_;
    st.antialias = antialiasMode();
    st.antialiased = lastAntialiased_;
    st.levelOfDetail = lodMode();
    st.coarseFrame = lastCoarse_;
    st.surfaceSamples = std::max(0, surfaceSamples_);
    st.lost = lost_;
    st.restores = restores_;
    st.error = error_;
    st.width = width_;
    st.height = height_;
    st.stats = stats_;
    st.drawMs = drawMs_;
    st.framesDrawn = framesDrawn_;
    if (drawTimes_.size() >= 2 && drawTimes_.back() > drawTimes_.front())
        st.framesPerSecond = double(drawTimes_.size() - 1) / (drawTimes_.back() - drawTimes_.front());
    st.playing = playing_;
    st.loop = settings_.loop;
    st.speed = settings_.speed;
    st.autoZoom = settings_.view.autoZoom;
    st.range = settings_.view.range;
    st.context = caps_.version + " / " + caps_.renderer;
    st.maxVertexUniformVectors = caps_.maxVertexUniformVectors;
    if (renderer_) {
        st.batching = renderer_->describe();
        st.batchSize = renderer_->batchSize();
        st.instanced = renderer_->instanced();
    }
    if (!source_) return st;
    const ChainInfo& ci = info();
    const std::vector<double>& t = ci.frameTimes;
    st.source = source_->name;
    st.plates = ci.plateCount();
    st.types = ci.types.size();
    st.frames = ci.frameCount();
    st.t0 = t.front();
    st.t1 = t.back();
    st.time = settings_.time;
    st.frame = frameAtOrAfter(t, settings_.time);
    st.zoom = haveFrame_ ? frame_.zoom : settings_.view.zoom;
    st.scanned = source_->run.frames;
    st.scanDone = source_->scanDone();
    st.waiting = waiting_;
    if (compare_) {
        st.compare = compare_->name;
        st.compareLayout = compareLayoutName(layout());
        st.largestDifference = largestDifference_;
    }
    if (!haveFrame_) return st;
    st.warnings = frame_.warnings;
    st.fieldRange = frame_.fieldRange;
    if (settings_.view.fieldColors) st.legend = frame_.legend;
    const int p = settings_.picked;
    st.selection = selection();
    if (p >= 0 && size_t(p) < frame_.scene.strips.states.size())
        st.picked = pickedPlate(ci, frame_.scene.strips.states[size_t(p)], p, colorQuantity(ci, shownView(settings_.view)));
    st.bodies = ci.bodyCount();
    if (pickedBody_ >= 0 && size_t(pickedBody_) < ci.bodyCount()) {
        const BodyType& t = ci.bodyTypes.at(ci.bodyType[size_t(pickedBody_)]);
        st.pickedBody = pickedBody_;
        st.pickedBodyType = t.name;
        st.pickedBodyKind = bodyKindName(t.kind);
    }
    const QuantitySpec shown = colorQuantity(ci, shownView(settings_.view));
    const bool difference = compare_ && settings_.view.colorBy.rfind("diff:", 0) == 0;
    st.colorBy = (difference ? "diff:" : "") + quantitySpecName(ci, shown);
    st.fields.push_back(ci.fields.at(shown.field).name);
    for (size_t i = 0; i < ci.fieldCount(); ++i)
        if (i != shown.field) st.fields.push_back(ci.fields[i].name);
    st.colorOptions = quantityChoices(ci, true);  // envelopes too: colour by max:strain
    return st;
}

std::string describePick(const PickedPlate& p) {
    const std::string plate = "plate " + std::to_string(p.plate);
    if (!p.valid) return plate + ": no valid state in this frame";
    const auto v3 = [](double v) { return formatValue(v, 3); };
    std::string s = plate + " (" + p.type + "): strain " + v3(p.strain) + ", twist " + v3(p.twist) + " rad, slopes " +
                    v3(p.du0) + " " + v3(p.du1) + ", " + p.field + " " + formatValue(p.f0) + ".." + formatValue(p.f1) +
                    " " + p.unit;
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

namespace {

// The legend's colour map as a CSS gradient, for the page's HTML legend.
std::string cssGradient(ColorMap map) {
    std::string gradient = "linear-gradient(to right";
    for (int i = 0; i <= 10; ++i) {
        const glm::vec3 c = sampleColorMap(map, float(i) / 10.0f);
        char stop[64];
        std::snprintf(stop, sizeof stop, ", rgb(%d, %d, %d) %d%%", int(std::lround(c.r * 255)),
                      int(std::lround(c.g * 255)), int(std::lround(c.b * 255)), i * 10);
        gradient += stop;
    }
    return gradient + ")";
}

nlohmann::json pickJson(const PickedPlate& p, double time) {
    return {{"plate", p.plate}, {"type", p.type}, {"pitch", p.pitch}, {"time", time}, {"strain", p.strain},
            {"twist", p.twist}, {"phi0", p.phi0}, {"phi1", p.phi1}, {"du0", p.du0}, {"du1", p.du1},
            {"f0", p.f0}, {"f1", p.f1}, {"field", p.field}, {"unit", p.unit},
            {"midpoint", {p.midpoint.x, p.midpoint.y, p.midpoint.z}}, {"valid", p.valid}};
}

}  // namespace

std::string statusJson(const ViewerStatus& s) {
    using nlohmann::json;
    json j;
    j["source"] = s.source;
    j["plates"] = s.plates;
    j["types"] = s.types;
    j["frames"] = s.frames;
    j["t0"] = s.t0;
    j["t1"] = s.t1;
    j["time"] = s.time;
    j["frame"] = s.frame;
    j["playing"] = s.playing;
    j["loop"] = s.loop;
    j["speed"] = s.speed;
    j["zoom"] = s.zoom;
    j["autoZoom"] = s.autoZoom;
    j["scan"] = {{"done", s.scanDone}, {"frames", s.scanned}};
    j["waiting"] = s.waiting;
    j["dirty"] = s.dirty;  // a change not drawn yet, or the frame at rest still owed
    j["antialias"] = {{"mode", s.antialias}, {"last", s.antialiased}, {"surfaceSamples", s.surfaceSamples}};
    j["lod"] = {{"mode", s.levelOfDetail}, {"coarse", s.coarseFrame}};
    j["lost"] = s.lost;
    j["restores"] = s.restores;
    j["error"] = s.error;
    j["warnings"] = s.warnings;
    j["width"] = s.width;
    j["height"] = s.height;
    j["stats"] = {{"drawCalls", s.stats.drawCalls}, {"strips", s.stats.strips}, {"bodies", s.stats.bodies},
                  {"culled", s.stats.culled}, {"coarser", s.stats.coarser}, {"oneSided", s.stats.oneSided},
                  {"vertices", s.stats.vertices},
                  {"ms", s.drawMs}, {"frames", s.framesDrawn}, {"fps", s.framesPerSecond}};
    j["batching"] = s.batching;
    j["batchSize"] = s.batchSize;
    j["instanced"] = s.instanced;
    j["context"] = s.context;
    j["maxVertexUniformVectors"] = s.maxVertexUniformVectors;
    if (s.legend) {
        const Legend& l = *s.legend;
        j["legend"] = {{"title", l.title},
                       {"map", colorMapName(l.map)},
                       {"min", l.min},
                       {"max", l.max},
                       {"ticks", legendTicks(l)},
                       {"gradient", cssGradient(l.map)},
                       {"range", s.range == RangeMode::Global ? "global" : s.range == RangeMode::Frame ? "frame" : "fixed"}};
    } else {
        j["legend"] = nullptr;
    }
    j["picked"] = s.picked ? pickJson(*s.picked, s.time) : json(nullptr);
    j["selection"] = s.selection;
    j["bodies"] = s.bodies;
    j["fields"] = s.fields;
    j["colorBy"] = s.colorBy;
    j["compare"] = s.compare;
    j["compareLayout"] = s.compareLayout;
    j["colorOptions"] = json::array();
    for (const auto& [name, title] : s.colorOptions) j["colorOptions"].push_back({{"value", name}, {"label", title}});
    j["pickedBody"] = s.pickedBody < 0 ? json(nullptr)
                                       : json{{"body", s.pickedBody}, {"type", s.pickedBodyType}, {"kind", s.pickedBodyKind}};
    return j.dump();
}

// --- pointer gestures and the selection (viewer/gestures.hpp) ------------------------------

bool Viewer::pointer(const PointerEvent& e, double viewWidth, double viewHeight) {
    bool clicked = false;
    for (const GestureAction& a : gestures_.feed(e, viewHeight)) {
        switch (a.kind) {
            case GestureAction::Orbit: orbit(a.dx, a.dy); break;
            case GestureAction::Pan: pan(a.dx, a.dy); break;
            case GestureAction::Dolly: dolly(a.steps); break;
            case GestureAction::Pick: {
                if (viewWidth <= 0 || viewHeight <= 0) break;
                followPick(selection_, settings_.picked);
                // The view's pixels to the last draw's (a canvas drawn at devicePixelRatio).
                const int plate = pick(int(a.x * width_ / viewWidth), int(a.y * height_ / viewHeight));
                clickSelection(selection_, plate, a.add);
                settings_.picked = frame_.scene.highlight = selectionPick(selection_);
                dirty_ = true;
                clicked = true;
                break;
            }
        }
    }
    return clicked;
}

const std::vector<int>& Viewer::selection() const {
    followPick(selection_, settings_.picked);
    return selection_;
}

void Viewer::select(const std::vector<int>& plates) {
    const size_t n = source_ ? info().plateCount() : 0;
    selection_.clear();
    for (int p : plates)
        if (p >= 0 && size_t(p) < n && std::find(selection_.begin(), selection_.end(), p) == selection_.end())
            selection_.push_back(p);
    settings_.picked = frame_.scene.highlight = selectionPick(selection_);
    dirty_ = true;
}

}  // namespace stripview
