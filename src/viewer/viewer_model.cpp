#include "viewer/viewer_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"
#include "viewer/compare.hpp"
#include "viewer/scene.hpp"
#include "viewer/gestures.hpp"
#include "viewer/picture_layout.hpp"
#include "viewer/playback.hpp"
#include "viewer/stopwatch.hpp"

namespace stripview {

namespace {

using Clock = SteadyClock;

}  // namespace

struct ViewerModel::Source {
    std::unique_ptr<FrameSource> frames;
    std::string name;
    std::vector<SceneMesh> meshes;
    std::vector<Mesh> bodyMeshes;  // per body type
    RunMeshes used;                // the used ones, which every frame refers to (runMeshes)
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

ViewerModel::ViewerModel() = default;
ViewerModel::~ViewerModel() = default;

const ChainInfo& ViewerModel::info() const { return source_->frames->info(); }

FrameSource& ViewerModel::frameSource() { return *source_->frames; }

FrameSource* ViewerModel::compareSource() { return compare_ ? compare_->frames.get() : nullptr; }

// --- the source ------------------------------------------------------------------------

void ViewerModel::open(std::unique_ptr<FrameSource> frames, const std::string& name) {
    auto s = std::make_unique<Source>();
    const ChainInfo& info = frames->info();
    validateChainInfo(info, name);
    s->meshes = plateMeshes(info, settings_.view.tessellation);  // std::invalid_argument for a bad plate
    s->bodyMeshes = stripview::bodyMeshes(info);
    checkChainVertices(info, s->meshes, s->bodyMeshes, settings_.view);  // as render's bound, when it opens
    s->used = runMeshes(info, s->meshes, &s->bodyMeshes);
    s->run.withBodies = settings_.view.bodyField;  // the bodies' field range scanned with the plates'
    const double wanted = std::isnan(settings_.time) ? info.frameTimes.front() : settings_.time;
    const double t = std::clamp(wanted, info.frameTimes.front(), info.frameTimes.back());
    std::vector<StripState> first;
    const bool ready = framesReadyAt(*frames, t);
    if (ready) statesAtTime(*frames, t, first, s->cache);  // FormatError: nothing changed yet
    else requestFramesAt(*frames, t);                     // streamed: waiting until they came
    s->frames = std::move(frames);
    s->name = name;

    const bool firstSource = !source_;
    if (compare_) {  // B was compared with the chain now replaced
        settings_.view = shownView(settings_.view);
        compare_.reset();
        compareFrame_ = ChainFrame{};
    }
    source_ = std::move(s);
    ++opens_;
    pending_ |= kRenderers;  // the drawer's renderers take the new meshes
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

void ViewerModel::openCompare(std::unique_ptr<FrameSource> b, const std::string& name) {
    if (!source_) throw InputError("compare: open a run first");
    compare_ = openCompareRun(info(), source_->name, std::move(b), name);
    ++compares_;
    fitRequested_ = true;  // two views (or the fit to both runs, as render --compare frames them)
    orbiting_ = false;
    haveFrame_ = false;
    dirty_ = true;
}

void ViewerModel::closeCompare() {
    settings_.view = shownView(settings_.view);  // while compare_ is there to say diff:Q is Q
    compare_.reset();
    ++compares_;
    compareFrame_ = ChainFrame{};
    haveFrame_ = false;
    dirty_ = true;
}

CompareLayout ViewerModel::layout() const {
    if (!compare_) return CompareLayout::Single;
    if (settings_.view.colorBy.rfind("diff:", 0) == 0) return CompareLayout::Single;  // one view, A - B
    return settings_.layout == CompareLayout::Auto ? CompareLayout::Side : settings_.layout;
}
bool ViewerModel::sideBySide() const { return layout() == CompareLayout::Side; }
int ViewerModel::viewWidth(int width) const { return sideBySide() ? std::max(1, width / 2) : width; }
ChainView ViewerModel::shownView(ChainView v) const {
    if (compare_ && v.colorBy.rfind("diff:", 0) == 0) v.colorBy = v.colorBy.substr(5);
    return v;
}

// --- settings and commands ---------------------------------------------------------------

// "track: plate N is past the last plate M", or "" when the plate is there (or none is).
std::string ViewerModel::trackProblem(const ViewSettings& s) const {
    if (!source_ || s.track < int(info().plateCount())) return "";
    return "track: plate " + std::to_string(s.track) + " is past the last plate " + std::to_string(info().plateCount() - 1);
}

void ViewerModel::set(const std::string& key, const std::string& value) {
    ViewSettings next = settings_;
    applySetting(next, key, value);
    checkSettings(next);
    const std::string problem = trackProblem(next);
    if (!problem.empty()) throw InputError(problem);
    adopt(std::move(next), {key});
}

std::string ViewerModel::setState(const std::string& state) {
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
void ViewerModel::adopt(ViewSettings next, const std::vector<std::string>& keys) {
    pending_ |= kLevels;  // a new state: its picture, whatever came before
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
        source_->meshes = plateMeshes(info(), next.view.tessellation);
        source_->used = runMeshes(info(), source_->meshes, &source_->bodyMeshes);
        pending_ |= kRenderers;
    }
    if (effects & stripview::kRenderers) pending_ |= kRenderers;  // their capabilities change
    if (effects & kExtent) radiusPending_ = true;  // the near and far planes move with the chain's extent
    if ((effects & kRescan) && source_ && next.view.colorBy != settings_.view.colorBy) {
        colorQuantity(info(), shownView(next.view));  // InputError for a name the chain lacks: nothing changes
        source_->run = RunScan{};                     // the global range of the other quantity
        if (compare_) compare_->run = RunScan{};
    }
    // The bodies' field asked for by a scan made without it: scanned again with it.
    if (source_ && next.view.bodyField && !source_->run.withBodies) {
        source_->run = RunScan{};
        if (compare_) compare_->run = RunScan{};
    }
    if (source_) source_->run.withBodies = source_->run.withBodies || next.view.bodyField;
    if (compare_) compare_->run.withBodies = compare_->run.withBodies || next.view.bodyField;
    for (const std::string& key : keys) {  // in order: the last of a refit and a camera wins
        const unsigned e = settingEffects(key);
        if (e & kRefit) {  // a preset view or a close-up: fitted
            fitRequested_ = true;
            orbiting_ = false;
        } else if ((e & kCamera) && next.camera) {
            camera_ = *next.camera;
            haveCamera_ = true;
            orbiting_ = fitRequested_ = fitted_ = false;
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

std::string ViewerModel::state() const {
    ViewSettings s = settings_;
    s.camera.reset();
    if (haveCamera_ && !fitRequested_) s.camera = camera();
    return formatSettings(s);
}

void ViewerModel::command(Command c) {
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

Camera ViewerModel::camera() const {
    return clippedCamera(tracked(orbiting_ ? cameraFrom(orbit_) : camera_), sceneRadius_);
}

bool ViewerModel::platePose(PlatePose& out) const {
    const int p = settings_.track;
    const Scene& scene = frame_.scene;
    if (p < 0 || size_t(p) >= scene.strips.states.size()) return false;
    if (!scene.strips.visible.empty() && !scene.strips.visible[size_t(p)]) return false;  // NaN in this frame
    if (!scenePrepared(scene) || scene.layers.empty() || scene.layers.front().rest) return false;
    // The plate as drawn (the deformed layer's frame): zoomed, so the tracked plate stays put
    // at any zoom.
    const StripFrame<double>& f = scene.prepared.front().frames[size_t(p)];
    out.origin = f.M;
    out.axes = settings_.trackPosition ? glm::dmat3(1.0) : glm::dmat3(f.chord.tau, f.chord.nu, f.chord.n);
    return true;
}

// After a fresh frame: the plate's pose now, and the anchor where the camera was just set.
void ViewerModel::updateTrack() {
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

Camera ViewerModel::tracked(Camera c) const {
    if (settings_.track < 0 || !trackAnchor_ || !trackNow_) return c;
    const glm::dmat3 r = trackNow_->axes * glm::transpose(trackAnchor_->axes);
    c.eye = r * (c.eye - trackAnchor_->origin) + trackNow_->origin;
    c.target = r * (c.target - trackAnchor_->origin) + trackNow_->origin;
    c.up = r * c.up;
    return c;
}

Orbit& ViewerModel::beginOrbit() {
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

void ViewerModel::orbit(double dx, double dy) {
    if (cameraReady()) orbitRotate(beginOrbit(), dx, dy);
}

void ViewerModel::pan(double dx, double dy) {
    if (cameraReady()) orbitPan(beginOrbit(), dx, dy);
}

void ViewerModel::dolly(double steps) {
    if (cameraReady()) orbitDolly(beginOrbit(), steps);
}

// The radius of what is drawn: near and far planes around both runs when comparing, so that
// A beside B and B beside A are drawn with the same depth values.
double ViewerModel::shownRadius() const {
    Bounds b = sceneBounds(frame_.scene);
    if (compare_) b.add(sceneBounds(compareFrame_.scene));
    return b.radius();
}

void ViewerModel::fit() {
    sceneRadius_ = shownRadius();
    camera_ = sceneCamera(frame_.scene);  // the fit `stripview render` makes
    if (compare_) camera_ = cameraOfBoth(frame_.scene, compareFrame_.scene);  // as render --compare
    // Room for the legend and the text (viewer/picture_layout.hpp): the model fitted beside them.
    legendFit_ = LegendFit{};
    const Scene& scene = frame_.scene;
    const bool legends = settings_.legend && legendDrawn_;
    // Boxes of the whole picture; side by side, each half's part in that half (one camera).
    std::vector<LegendBox> reserved;
    for (const LegendBox& b : reserved_) {
        if (!sideBySide()) {
            reserved.push_back(b);
            continue;
        }
        const int w = scene.width;
        const LegendBox left{b.x0, b.y0, std::min(b.x1, w), b.y1}, right{std::max(b.x0, w) - w, b.y0, b.x1 - w, b.y1};
        for (const LegendBox& part : {left, right})
            if (!part.empty()) reserved.push_back(part);
    }
    if (settings_.chainMap) {  // the corner is drawn over the whole picture (both halves side by side)
        const int whole = sideBySide() ? 2 * scene.width : scene.width;
        LegendBox b = chainMapBox(whole, scene.height);
        b.x1 = std::min(b.x1, scene.width);
        if (!b.empty()) reserved.push_back(b);
    }
    if (scene.camera.fit && (legends || !reserved.empty())) {
        LayoutInput in;
        in.points = sceneFitPoints(scene);
        if (compare_) {
            const std::vector<glm::dvec3> b = sceneFitPoints(compareFrame_.scene);
            in.points.insert(in.points.end(), b.begin(), b.end());
        }
        in.direction = scene.camera.direction;
        in.up = scene.camera.up;
        in.fovY = scene.camera.camera.fovY;
        in.radius = sceneRadius_;
        in.width = scene.width;
        in.height = scene.height;
        if (legends) in.legends.push_back(&frame_.legend);
        if (legends && sideBySide()) in.legends.push_back(&compareFrame_.legend);
        in.reserved = reserved;
        in.plain = camera_;
        const PictureLayout l = layoutPicture(in);
        camera_ = l.camera;
        legendFit_ = l.legend;
        modelScale_ = l.modelScale;
    }
    haveCamera_ = true;
    fitted_ = true;
    anchorPending_ = true;
    orbiting_ = fitRequested_ = radiusPending_ = false;
}

void ViewerModel::beginShot(bool legend) {
    shot_.reset();
    if (legendDrawn_ && reserved_.empty()) return;                        // render, video, view
    if (!haveCamera_ || !fitted_ || orbiting_ || fitRequested_) return;  // a camera of the user's
    shot_ = ShotSaved{camera_, legendFit_, modelScale_, sceneRadius_, legendDrawn_, anchorPending_, radiusPending_, reserved_};
    legendDrawn_ = legend;
    reserved_.clear();
    fit();  // at the scene's size, which the shot set
    anchorPending_ = shot_->anchorPending;  // the tracking anchor is the front end's camera's
}

void ViewerModel::endShot() {
    if (!shot_) return;
    camera_ = shot_->camera;
    legendFit_ = shot_->legendFit;
    modelScale_ = shot_->modelScale;
    sceneRadius_ = shot_->sceneRadius;
    legendDrawn_ = shot_->legendDrawn;
    anchorPending_ = shot_->anchorPending;
    radiusPending_ = shot_->radiusPending;
    reserved_ = std::move(shot_->reserved);
    shot_.reset();
}

void ViewerModel::setReserved(const std::vector<LegendBox>& boxes) {
    const auto same = [](const LegendBox& a, const LegendBox& b) {
        return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1;
    };
    if (std::equal(boxes.begin(), boxes.end(), reserved_.begin(), reserved_.end(), same)) return;
    reserved_ = boxes;
    // A camera still as fitted is fitted again beside the new room; an orbited or given one stays.
    if (fitted_ && !orbiting_) {
        fitRequested_ = true;
        dirty_ = true;
    }
}

// --- frames ------------------------------------------------------------------------------

namespace {

// Whether a picture of `view` depends on the run-wide scan: a range over the run, the run's
// auto zoom, an envelope.
bool usesScan(const ChainView& view, const QuantitySpec& q) {
    return rangeOfRun(effectiveRange(view, q)) || view.autoZoom || q.envelope != Envelope::None ||
           (view.bodyField && view.range != RangeMode::Frame);
}

// Adds frames of `source` to `run` for about kScanSliceMs from t0; true when the picture
// depends on what was added (and so is drawn again).
bool scanSlice(FrameSource& source, const QuantitySpec& q, RunScan& run, const ChainView& view, Clock::time_point t0) {
    const ChainInfo& info = source.info();
    const bool uses = usesScan(view, q);
    bool changed = false;
    std::vector<StripState> states;
    std::vector<BodyPose> poses;
    while (run.frames < info.frameCount() && msSince(t0) < kScanSliceMs) {
        if (!source.readyOrRequest(run.frames)) break;  // dataArrived() brings the next step
        scanNextFrame(source, q, run, states, poses);
        if (uses && (run.frames == info.frameCount() || run.frames % 64 == 0)) changed = true;
    }
    return changed;
}

}  // namespace

bool ViewerModel::pictureUsesScan() const {
    if (!source_) return false;
    const ChainView shown = shownView(settings_.view);
    return usesScan(shown, colorQuantity(info(), shown));
}

void ViewerModel::scanStep() {
    if (!source_ || (scanOnlyWhenUsed_ && !pictureUsesScan())) return;
    const Clock::time_point t0 = Clock::now();
    const ChainView shown = shownView(settings_.view);
    // A first, then B (compared runs share one zoom and one colour range: runOfBoth).
    const bool a = !source_->scanDone();
    if (!a && (!compare_ || compare_->scanDone())) return;
    FrameSource& frames = a ? *source_->frames : *compare_->frames;
    RunScan& run = a ? source_->run : compare_->run;
    ChainView view = shown;
    if (!a && view.colorBy.empty()) view.colorBy = compare_->defaultColour;  // B's field by A's name
    try {
        if (scanSlice(frames, colorQuantity(frames.info(), view), run, shown, t0)) dirty_ = true;
    } catch (const std::exception& e) {
        error_ = e.what();
        run.frames = frames.info().frameCount();
        dirty_ = true;
    }
}

size_t ViewerModel::follow() {
    if (!source_) return 0;
    const bool atEnd = settings_.time >= source_->times().back();
    size_t added = 0;
    try {
        added = source_->frames->refresh();
    } catch (const std::exception& e) {  // the file was replaced or cut: keep what was read
        error_ = e.what();
        dirty_ = true;
        return 0;
    }
    if (added == 0) return 0;
    if (atEnd) command(Command::Last);  // stays on the newest frame
    dirty_ = true;
    return added;
}

// A slice of the chain map overlay's pass; true when its picture changed.
std::string ViewerModel::mapQuantity() const {
    QuantitySpec q = colorQuantity(info(), shownView(settings_.view));
    q.envelope = Envelope::None;  // max:strain maps strain over time
    q.difference = false;
    return quantitySpecName(info(), q);
}

void ViewerModel::finishScan() {
    const auto scanned = [this] { return source_->run.frames + (compare_ ? compare_->run.frames : 0); };
    while (source_ && (!source_->scanDone() || (compare_ && !compare_->scanDone()))) {
        const size_t before = scanned();
        scanStep();
        if (scanned() == before) return;  // a streamed source waiting for bytes
    }
}

// Both runs at the same time with one zoom and one colour range (runOfBoth, shareRange), each
// labelled in its legend; by the layout: B beside A, B as A's ghost, or A coloured by A - B.
void ViewerModel::compareFrames(const ChainView& view) {
    Source& s = *source_;
    const RunScan runA = runOfBoth(s.run, compare_->run), runB = runOfBoth(compare_->run, s.run);
    ChainFrame a = chainFrame(*s.frames, s.name, settings_.time, view, s.cache, s.used, &runA, &s.bodyCache);
    ChainFrame b = stripview::compareFrame(*compare_, settings_.time, view, &runB, s.used);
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

bool ViewerModel::readyAt(double time) {
    if (!source_) return false;
    bool ready = true;
    for (FrameSource* f : {source_->frames.get(), compareSource()})
        if (f && !framesReadyAt(*f, time)) {
            requestFramesAt(*f, time);
            ready = false;
        }
    return ready;
}

bool ViewerModel::rebuildFrame(int width, int height) {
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
            frame_ = chainFrame(*s.frames, s.name, settings_.time, view, s.cache, s.used, &s.run, &s.bodyCache);
        } else {
            compareFrames(view);
            prepareScene(compareFrame_.scene);
        }
        prepareScene(frame_.scene);  // once per frame: the fit, tracking, the draws and picks read it
        haveFrame_ = true;
        waiting_ = false;
    } catch (const std::exception& e) {  // a frame that cannot be read: keep the last picture
        error_ = e.what();
        return false;
    }
    if (playing_) prefetchAhead();
    return true;
}

void ViewerModel::prefetchAhead() {
    FrameSource& f = *source_->frames;
    const std::vector<double>& t = source_->times();
    const size_t k = size_t(std::upper_bound(t.begin(), t.end(), settings_.time) - t.begin());
    for (size_t i = k; i < std::min(t.size(), k + 3); ++i) f.readyOrRequest(i);
    if (settings_.loop && k + 3 > t.size()) f.readyOrRequest(0);
}

bool ViewerModel::prepare(int width, int height) {
    const bool fresh = rebuildFrame(width, height);
    if (!haveFrame_) return false;
    Scene& scene = frame_.scene;
    scene.width = width;  // a frame kept while the next one loads may be of the old size
    scene.height = height;
    scene.highlights = selection();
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

const std::string& ViewerModel::sourceName() const { return source_->name; }
const std::string& ViewerModel::compareName() const { return compare_->name; }
const std::vector<SceneMesh>& ViewerModel::meshes() const { return source_->meshes; }
const std::vector<Mesh>& ViewerModel::bodyMeshes() const { return source_->bodyMeshes; }
bool ViewerModel::scanDone() const { return source_ && source_->scanDone(); }
size_t ViewerModel::scannedFrames() const { return source_ ? source_->run.frames : 0; }
FieldRange ViewerModel::scannedRange() const { return source_ ? source_->run.range : FieldRange{}; }

// --- playback ---------------------------------------------------------------------------

bool ViewerModel::advance(double now) {
    bool moved = false;
    if (source_ && lastNow_ >= 0 && playing_ && !waiting_) {
        const PlaybackStep step =
            advancePlayback(source_->times(), settings_.time, now - lastNow_, settings_.speed, settings_.loop);
        // A new time chooses the levels of detail afresh, as set("time") does: the plates'
        // own motion changes their errors more than the hysteresis margin, which held on
        // played frames ratchets them finer (20 % more vertices after two seconds).
        if (step.time != settings_.time) pending_ |= kLevels;
        settings_.time = step.time;
        if (step.stopped) playing_ = false;
        dirty_ = true;
        moving_ = true;
        moved = true;
    }
    lastNow_ = now;
    return moved;
}

unsigned ViewerModel::takeChanges() {
    const unsigned c = pending_ | (dirty_ ? kPicture : 0u);
    pending_ = 0;
    return c;
}

void ViewerModel::select(int plate) {
    settings_.picked = source_ && plate >= 0 && size_t(plate) < info().plateCount() ? plate : -1;
    frame_.scene.highlights = selection();
    dirty_ = true;
}

const std::vector<int>& ViewerModel::selection() const {
    followPick(selection_, settings_.picked);
    return selection_;
}

void ViewerModel::selectPlates(const std::vector<int>& plates) {
    const size_t n = source_ ? info().plateCount() : 0;
    selection_.clear();
    for (int p : plates)
        if (p >= 0 && size_t(p) < n && std::find(selection_.begin(), selection_.end(), p) == selection_.end())
            selection_.push_back(p);
    settings_.picked = selectionPick(selection_);
    frame_.scene.highlights = selection_;
    dirty_ = true;
}

void ViewerModel::clickSelect(int plate, bool add) {
    followPick(selection_, settings_.picked);
    clickSelection(selection_, plate, add);
    settings_.picked = selectionPick(selection_);
    frame_.scene.highlights = selection_;
    dirty_ = true;
}

}  // namespace stripview
