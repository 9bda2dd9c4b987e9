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
#include "image/colormap.hpp"
#include "image/legend.hpp"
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

}  // namespace

Viewer::Viewer(GetProc getProc, const ViewerOptions& options) : options_(options), getProc_(getProc) {
    capsFor_ = capsOverrides();
    caps_ = detectCaps(getProc, capsFor_);
    capsDetected_ = true;
}

CapsOverrides Viewer::capsOverrides() const {
    CapsOverrides o = options_.caps;
    const ViewSettings& s = model_.settings();
    if (s.batch > 0) o.maxVertexUniformVectors = o.maxVertexUniformVectors > 0 ? std::min(o.maxVertexUniformVectors, s.batch) : s.batch;
    if (s.instancing == Instancing::Off) o.disableInstancing = true;
    return o;
}

bool Viewer::replicated() const {
    switch (model_.settings().instancing) {
        case Instancing::On: return false;
        case Instancing::Off: return true;
        case Instancing::Auto: break;
    }
    return options_.instancing == 0 || (options_.instancing < 0 && softwareGl());
}

Viewer::~Viewer() = default;

// --- the model's changes -----------------------------------------------------------------

void Viewer::makeRenderers() {
    renderer_.reset();
    bodyRenderer_.reset();
    if (lost_) return;
    const CapsOverrides o = capsOverrides();  // the settings' batch and instancing
    if (!capsDetected_ || o.disableInstancing != capsFor_.disableInstancing || o.disableMsaa != capsFor_.disableMsaa ||
        o.maxVertexUniformVectors != capsFor_.maxVertexUniformVectors) {
        caps_ = detectCaps(getProc_, o);
        capsFor_ = o;
        capsDetected_ = true;
    }
    if (!model_.hasSource()) return;
    renderer_ = makeRenderer(model_.meshes());
    bodyRenderer_ = makeBodyRenderer(model_.bodyMeshes());
}

void Viewer::takeChanges() {
    const unsigned c = model_.takeChanges();
    if (c & ViewerModel::kRenderers) makeRenderers();
    else if ((c & ViewerModel::kLevels) && renderer_) renderer_->forgetLevels();
}

void Viewer::open(std::unique_ptr<FrameSource> source, const std::string& name) {
    model_.open(std::move(source), name);
    pickedBody_ = -1;
    takeChanges();
}

void Viewer::openCompare(std::unique_ptr<FrameSource> b, const std::string& name) {
    model_.openCompare(std::move(b), name);
    takeChanges();
}

void Viewer::closeCompare() {
    model_.closeCompare();
    takeChanges();
}

void Viewer::set(const std::string& key, const std::string& value) {
    model_.set(key, value);
    takeChanges();
}

std::string Viewer::setState(const std::string& state) {
    const std::string problems = model_.setState(state);
    takeChanges();
    return problems;
}

void Viewer::command(Command c) {
    model_.command(c);
    takeChanges();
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

bool Viewer::mapOverlayStep() {
    if (!model_.hasSource() || width_ <= 0 || height_ <= 0) return false;
    if (!mapOverlay_) mapOverlay_ = std::make_unique<MapOverlay>(options_.ownsContext);
    try {
        return mapOverlay_->update(model_.frameSource(), model_.opens(), model_.mapQuantity(), width_, height_, kScanSliceMs);
    } catch (const std::exception& e) {
        model_.setError(e.what());
        return false;
    }
}

// --- drawing -----------------------------------------------------------------------------

bool Viewer::tick(double now, const DrawTarget& target) {
    if (!model_.hasSource()) return false;
    model_.advance(now);
    if (target.width != width_ || target.height != height_ || target.framebuffer != framebuffer_) model_.redrawOwed();
    model_.scanStep();
    if (model_.settings().chainMap && mapOverlayStep()) model_.redrawOwed();
    takeChanges();
    if (lost_ || target.width <= 0 || target.height <= 0) return false;
    const bool dirty = model_.pictureOwed();
    const bool rest = !dirty && restPending_ && now - lastMotion_ >= kRestSeconds;
    if (!dirty && !rest) return false;
    const bool moving = dirty && model_.moving();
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
    if (!model_.hasSource() || lost_ || target.width <= 0 || target.height <= 0) return;
    draw(target, restPending_ || model_.moving());  // what is on screen: the moving frame, or the one at rest
    if (now >= 0) countFrame(now);
}

void Viewer::drawAtRest(const DrawTarget& target) {
    if (!model_.hasSource() || lost_ || target.width <= 0 || target.height <= 0) return;
    draw(target, false);
}

bool Viewer::ownAntialias(bool moving) const {
    if (surfaceSamples_ > 1) return false;  // the surface antialiases (a canvas's own MSAA)
    switch (model_.settings().antialias) {
        case Antialias::Off: return false;
        case Antialias::On: return true;
        case Antialias::Auto: return softwareGl() && !moving;
    }
    return false;
}

std::string Viewer::antialiasMode() const {
    if (surfaceSamples_ > 1) return "by the surface (" + std::to_string(surfaceSamples_) + " samples)";
    const std::string how = caps_.msaa ? "4x MSAA" : "2x2 supersampled";
    switch (model_.settings().antialias) {
        case Antialias::Off: return "off";
        case Antialias::On: return "every frame (" + how + ")";
        case Antialias::Auto: return softwareGl() ? "at rest (software GL, " + how + ")" : "off (GPU, aa=auto)";
    }
    return "off";
}

bool Viewer::coarseLod(bool moving) const {
    return moving && model_.settings().view.lod == LodMode::Auto && softwareGl();
}

std::string Viewer::lodMode() const {
    if (model_.settings().view.lod == LodMode::Off) return "off";
    if (model_.settings().view.lod == LodMode::Fine) return "fine";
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
    takeChanges();
    model_.drawn();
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
    if (!model_.prepare(model_.viewWidth(target.width), target.height)) return;
    const bool own = ownAntialias(moving);
    const bool coarse = coarseLod(moving);
    restPending_ = moving && (ownAntialias(false) != own || coarse);
    lastAntialiased_ = own || surfaceSamples_ > 1;
    // Another floor (a frame while moving after one at rest, or back) chooses afresh: the
    // moving frames as coarse as their floor allows, the frame at rest the still picture, and
    // neither held at the other's levels by the hysteresis.
    if (coarse != lastCoarse_ && renderer_) renderer_->forgetLevels();
    lastCoarse_ = coarse;
    const LodFloor floor(model_.frame().scene, model_.compareFrame().scene, coarse ? kMovingLodPixels : 0);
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
        model_.setError(e.what());
        throw;  // the front end reports it
    }
    drawMs_ = msSince(t0);
}

DrawStats Viewer::drawScenes(const Camera& cam) {
    const DeformPath path = model_.settings().deform;
    switch (model_.layout()) {
        case CompareLayout::Side:
            return drawSideBySide(*renderer_, bodyRenderer_.get(), model_.frame().scene, model_.compareFrame().scene, cam, path);
        case CompareLayout::Overlay:  // B's ghost (compareFrames made it) over A, depth tested against A
            return drawOverlay(*renderer_, bodyRenderer_.get(), model_.frame().scene, model_.compareFrame().scene, cam, path);
        default:
            return drawScene(*renderer_, model_.frame().scene, cam, path, SceneClear::Background, bodyRenderer_.get());
    }
}

void Viewer::drawOverlays(int width, int height, int k, MapOverlay* map, bool legend) {
    if (legend && model_.settings().legend) {
        // Laid out at the picture's size, drawn k times larger: a supersampled target's box
        // filter gives back each legend pixel exactly.
        const int half = model_.sideBySide() ? std::max(1, width / 2) : width;
        const auto draw = [&](std::unique_ptr<LegendOverlay>& o, const Legend& legend, int x, int w) {
            if (!o) o = std::make_unique<LegendOverlay>(options_.ownsContext);
            o->draw(caps_, legend, {x, 0, w, height}, width, height, k);
        };
        draw(legendOverlay_, model_.frame().legend, 0, half);
        if (model_.sideBySide()) draw(compareLegendOverlay_, model_.compareFrame().legend, half, width - half);
    }
    if (model_.settings().chainMap && map) map->draw(caps_, width, height, model_.settings().time, k);
}

DrawStats Viewer::drawPicture(unsigned framebuffer, int width, int height, RenderTarget* aa, MapOverlay* map,
                              bool legend) {
    if (aa) {
        aa->bind();
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glViewport(0, 0, width, height);
    }
    const DrawStats stats = drawScenes(model_.camera());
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
    const int plate = plateAt(x, y);
    if (plate == kNoPick) return -1;  // nothing drawn there: the selection stays
    model_.select(plate);
    return model_.settings().picked;
}

int Viewer::plateAt(int x, int y) {
    if (!model_.hasSource() || lost_ || width_ <= 0 || height_ <= 0 || x < 0 || y < 0 || x >= width_ || y >= height_)
        return kNoPick;
    const int w = model_.viewWidth(width_);  // side by side: B's half picks the same place in A
    if (model_.sideBySide() && x >= w) x -= w;
    if ((model_.pictureOwed() || !model_.haveFrame()) && !model_.prepare(w, height_)) return kNoPick;  // what the next frame shows
    if (!pickTarget_ || pickTarget_->width() != w || pickTarget_->height() != height_)
        pickTarget_ = std::make_unique<RenderTarget>(caps_, w, height_, 1);  // exact ids: no antialiasing
    Scene& scene = model_.frame().scene;
    scene.width = w;
    scene.height = height_;
    pickTarget_->bind();
    drawScenePickIds(*renderer_, bodyRenderer_.get(), scene, model_.camera());
    unsigned char px[4] = {0, 0, 0, 0};
    glReadPixels(x, height_ - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    checkGl("pick: read the id");
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    const long id = long(px[0]) + 256L * px[1] + 65536L * px[2];
    const size_t plates = scene.strips.states.size();
    pickedBody_ = size_t(id) > plates && size_t(id) <= plates + scene.bodies.draw.poses.size() ? int(id - 1 - long(plates)) : -1;
    return id > 0 && size_t(id) <= plates ? int(id - 1) : -1;
}

void Viewer::setSceneSizes(int width, int height) {
    model_.frame().scene.width = model_.compareFrame().scene.width = model_.viewWidth(width);
    model_.frame().scene.height = model_.compareFrame().scene.height = height;
}

Image Viewer::screenshot(int width, int height, bool transparent, bool overlays) {
    if (lost_) throw std::runtime_error("screenshot: the GL context is lost; try again once it is restored");
    if (!model_.hasSource() ||
        ((model_.pictureOwed() || !model_.haveFrame()) && !model_.prepare(model_.viewWidth(width), height)))  // the state as set
        throw std::runtime_error("screenshot: nothing to show yet (the file is still being read?)");
    setSceneSizes(width, height);
    const int samples = model_.settings().samples;
    if (!shotTarget_ || shotTarget_->width() != width || shotTarget_->height() != height || shotSamples_ != samples) {
        shotTarget_ = std::make_unique<RenderTarget>(caps_, width, height, 1);
        shotAa_.reset();
        if (samples > 1) shotAa_ = std::make_unique<RenderTarget>(caps_, width, height, samples);
        shotSamples_ = samples;
    }
    if (overlays && model_.settings().chainMap) {  // the whole map, at the picture's size
        if (!shotMap_) shotMap_ = std::make_unique<MapOverlay>(options_.ownsContext);
        for (size_t before = size_t(-1); !shotMap_->done() && shotMap_->framesDone() != before;) {
            before = shotMap_->framesDone();
            shotMap_->update(model_.frameSource(), model_.opens(), model_.mapQuantity(), width, height, 50);
        }
    }
    const glm::vec4 background = model_.frame().scene.background, backgroundB = model_.compareFrame().scene.background;
    if (transparent) model_.frame().scene.background = model_.compareFrame().scene.background = {1, 1, 1, 0};
    renderer_->forgetLevels();  // another size: the screenshot and the next frame choose afresh
    stats_ = drawPicture(shotTarget_->framebuffer(), width, height, shotAa_.get(), overlays ? shotMap_.get() : nullptr,
                         overlays);
    renderer_->forgetLevels();
    model_.frame().scene.background = background;
    model_.compareFrame().scene.background = backgroundB;
    Image image = shotTarget_->readPixels();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    model_.redrawOwed();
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
    getProc_ = getProc;
    capsDetected_ = false;  // another context: detected anew
    lost_ = false;
    makeRenderers();
    ++restores_;
    model_.redrawOwed();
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
    st.dirty = model_.pictureOwed() || restPending_;
    st.antialias = antialiasMode();
    st.antialiased = lastAntialiased_;
    st.levelOfDetail = lodMode();
    st.coarseFrame = lastCoarse_;
    st.surfaceSamples = std::max(0, surfaceSamples_);
    st.lost = lost_;
    st.restores = restores_;
    st.error = model_.error();
    st.width = width_;
    st.height = height_;
    st.stats = stats_;
    st.drawMs = drawMs_;
    st.framesDrawn = framesDrawn_;
    if (drawTimes_.size() >= 2 && drawTimes_.back() > drawTimes_.front())
        st.framesPerSecond = double(drawTimes_.size() - 1) / (drawTimes_.back() - drawTimes_.front());
    st.playing = model_.playing();
    st.loop = model_.settings().loop;
    st.speed = model_.settings().speed;
    st.autoZoom = model_.settings().view.autoZoom;
    st.range = model_.settings().view.range;
    st.context = caps_.version + " / " + caps_.renderer;
    st.maxVertexUniformVectors = caps_.maxVertexUniformVectors;
    if (renderer_) {
        st.batching = renderer_->describe();
        st.batchSize = renderer_->batchSize();
        st.instanced = renderer_->instanced();
    }
    if (!model_.hasSource()) return st;
    const ChainInfo& ci = model_.info();
    const std::vector<double>& t = ci.frameTimes;
    st.source = model_.sourceName();
    st.plates = ci.plateCount();
    st.types = ci.types.size();
    st.frames = ci.frameCount();
    st.t0 = t.front();
    st.t1 = t.back();
    st.time = model_.settings().time;
    st.frame = frameAtOrAfter(t, model_.settings().time);
    st.zoom = model_.haveFrame() ? model_.frame().zoom : model_.settings().view.zoom;
    st.scanned = model_.scannedFrames();
    st.scanDone = model_.scanDone();
    st.waiting = model_.waiting();
    if (model_.comparing()) {
        st.compare = model_.compareName();
        st.compareLayout = compareLayoutName(model_.layout());
        st.largestDifference = model_.largestDifference();
    }
    if (!model_.haveFrame()) return st;
    st.warnings = model_.frame().warnings;
    st.fieldRange = model_.frame().fieldRange;
    if (model_.settings().view.fieldColors) st.legend = model_.frame().legend;
    const int p = model_.settings().picked;
    st.selection = selection();
    if (p >= 0 && size_t(p) < model_.frame().scene.strips.states.size())
        st.picked = pickedPlate(ci, model_.frame().scene.strips.states[size_t(p)], p, colorQuantity(ci, model_.shownView(model_.settings().view)));
    st.bodies = ci.bodyCount();
    if (pickedBody_ >= 0 && size_t(pickedBody_) < ci.bodyCount()) {
        const BodyType& t = ci.bodyTypes.at(ci.bodyType[size_t(pickedBody_)]);
        st.pickedBody = pickedBody_;
        st.pickedBodyType = t.name;
        st.pickedBodyKind = bodyKindName(t.kind);
    }
    const QuantitySpec shown = colorQuantity(ci, model_.shownView(model_.settings().view));
    const bool difference = model_.comparing() && model_.settings().view.colorBy.rfind("diff:", 0) == 0;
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
                // The view's pixels to the last draw's (a canvas drawn at devicePixelRatio).
                const int plate = plateAt(int(a.x * width_ / viewWidth), int(a.y * height_ / viewHeight));
                if (plate != kNoPick) model_.clickSelect(plate, a.add);
                clicked = true;
                break;
            }
        }
    }
    return clicked;
}

}  // namespace stripview
