#include "viewer/drawer.hpp"

#include "chain/body_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "image/legend.hpp"
#include "viewer/compare.hpp"
#include "viewer/draw_scene.hpp"
#include "viewer/legend_overlay.hpp"
#include "viewer/map_overlay.hpp"
#include "viewer/stopwatch.hpp"
#include "core/strip.hpp"
#include "io/number_format.hpp"

namespace stripview {

namespace {

using Clock = SteadyClock;

}  // namespace

Drawer::Drawer(ViewerModel& model, GetProc getProc, const ViewerOptions& options)
    : model_(model), options_(options), getProc_(getProc) {
    model_.setLegendDrawn(options.frameLegend);  // the fit leaves room for what the frames draw
    capsFor_ = capsOverrides();
    caps_ = detectCaps(getProc, capsFor_);
    capsDetected_ = true;
}

CapsOverrides Drawer::capsOverrides() const {
    CapsOverrides o = options_.caps;
    const ViewSettings& s = model_.settings();
    if (s.batch > 0) o.maxVertexUniformVectors = o.maxVertexUniformVectors > 0 ? std::min(o.maxVertexUniformVectors, s.batch) : s.batch;
    if (s.instancing == Instancing::Off) o.disableInstancing = true;
    return o;
}

bool Drawer::replicated() const {
    switch (model_.settings().instancing) {
        case Instancing::On: return false;
        case Instancing::Off: return true;
        case Instancing::Auto: break;
    }
    return options_.instancing == 0 || (options_.instancing < 0 && softwareGl());
}

Drawer::~Drawer() = default;

// --- the model's changes -----------------------------------------------------------------

void Drawer::makeRenderers() {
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

void Drawer::takeChanges() {
    const unsigned c = model_.takeChanges();
    if (c & ViewerModel::kRenderers) makeRenderers();
    else if ((c & ViewerModel::kLevels) && renderer_) renderer_->forgetLevels();
}

std::unique_ptr<StripRenderer> Drawer::makeRenderer(const std::vector<SceneMesh>& meshes) const {
    RendererOptions ro;
    ro.forceReplicated = replicated();
    ro.frustumCulling = options_.frustumCulling;
    ro.flushEveryStrips = options_.flushEveryStrips;
    ro.ownsContext = options_.ownsContext;
    auto r = std::make_unique<StripRenderer>(caps_, ro);
    addSceneMeshes(*r, meshes);
    return r;
}

std::unique_ptr<BodyRenderer> Drawer::makeBodyRenderer(const std::vector<Mesh>& meshes) const {
    RendererOptions ro;
    ro.forceReplicated = replicated();
    ro.frustumCulling = options_.frustumCulling;
    ro.ownsContext = options_.ownsContext;
    auto r = std::make_unique<BodyRenderer>(caps_, ro);
    for (const Mesh& m : meshes)
        if (m.vertexCount() > 0) r->addMesh(m);  // a type no body uses (bodyMeshes): not in the scene
    return r;
}

bool Drawer::mapOverlayStep() {
    if (!model_.hasSource() || width_ <= 0 || height_ <= 0) return false;
    if (!mapOverlay_) mapOverlay_ = std::make_unique<MapOverlay>(options_.ownsContext);
    try {
        return mapOverlay_->update(model_.frameSource(), model_.opens(), model_.mapQuantity(), model_.settings().view.map, width_,
                                   height_, kScanSliceMs);
    } catch (const std::exception& e) {
        model_.setError(e.what());
        return false;
    }
}

// --- drawing -----------------------------------------------------------------------------

bool Drawer::tick(double now, const DrawTarget& target) {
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

void Drawer::countFrame(double now) {
    if (!drawTimes_.empty() && now < drawTimes_.back()) drawTimes_.clear();  // another clock
    drawTimes_.push_back(now);
    // Keep about a second (and never fewer than the last two).
    size_t drop = 0;
    while (drawTimes_.size() - drop > 2 && now - drawTimes_[drop] > 1.0) ++drop;
    drawTimes_.erase(drawTimes_.begin(), drawTimes_.begin() + long(drop));
}

void Drawer::redraw(const DrawTarget& target, double now) {
    if (!model_.hasSource() || lost_ || target.width <= 0 || target.height <= 0) return;
    draw(target, restPending_ || model_.moving());  // what is on screen: the moving frame, or the one at rest
    if (now >= 0) countFrame(now);
}

void Drawer::drawAtRest(const DrawTarget& target) {
    if (!model_.hasSource() || lost_ || target.width <= 0 || target.height <= 0) return;
    draw(target, false);
}

bool Drawer::ownAntialias(bool moving) const {
    if (surfaceSamples_ > 1) return false;  // the surface antialiases (a canvas's own MSAA)
    switch (model_.settings().antialias) {
        case Antialias::Off: return false;
        case Antialias::On: return true;
        case Antialias::Auto: return softwareGl() && !moving;
    }
    return false;
}

std::string Drawer::antialiasMode() const {
    if (surfaceSamples_ > 1) return "by the surface (" + std::to_string(surfaceSamples_) + " samples)";
    const std::string how = caps_.msaa ? "4x MSAA" : "2x2 supersampled";
    switch (model_.settings().antialias) {
        case Antialias::Off: return "off";
        case Antialias::On: return "every frame (" + how + ")";
        case Antialias::Auto: return softwareGl() ? "at rest (software GL, " + how + ")" : "off (GPU, aa=auto)";
    }
    return "off";
}

bool Drawer::coarseLod(bool moving) const {
    return moving && model_.settings().view.lod == LodMode::Auto && softwareGl();
}

std::string Drawer::lodMode() const {
    if (model_.settings().view.lod == LodMode::Off) return "off";
    if (model_.settings().view.lod == LodMode::Fine) return "fine";
    if (!softwareGl()) return "auto";
    return "auto (" + formatValue(kMovingLodPixels) + " px while moving: software GL)";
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

void Drawer::draw(const DrawTarget& target, bool moving) {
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
    const Clock::time_point p0 = Clock::now();
    const bool prepared = model_.prepare(model_.viewWidth(target.width), target.height);
    prepareMs_ = msSince(p0);
    if (!prepared) return;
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

DrawStats Drawer::drawScenes(const Camera& cam) {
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

void Drawer::drawOverlays(int width, int height, int k, MapOverlay* map, bool legend) {
    if (legend && model_.settings().legend) {
        // Laid out at the picture's size, drawn k times larger: a supersampled target's box
        // filter gives back each legend pixel exactly.
        const int half = model_.sideBySide() ? std::max(1, width / 2) : width;
        const auto draw = [&](std::unique_ptr<LegendOverlay>& o, const Legend& legend, int x, int w) {
            if (!o) o = std::make_unique<LegendOverlay>(options_.ownsContext);
            o->draw(caps_, legend, {x, 0, w, height}, width, height, k);
        };
        draw(legendOverlay_, model_.drawnLegend(model_.frame().legend), 0, half);
        if (model_.sideBySide())
            draw(compareLegendOverlay_, model_.drawnLegend(model_.compareFrame().legend), half, width - half);
    }
    if (model_.settings().chainMap && map) map->draw(caps_, width, height, model_.settings().time, k);
}

DrawStats Drawer::drawPicture(unsigned framebuffer, int width, int height, RenderTarget* aa, MapOverlay* map,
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

int Drawer::plateAt(int x, int y) {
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

void Drawer::setSceneSizes(int width, int height) {
    model_.frame().scene.width = model_.compareFrame().scene.width = model_.viewWidth(width);
    model_.frame().scene.height = model_.compareFrame().scene.height = height;
}

Image Drawer::screenshot(int width, int height, bool transparent, bool overlays, ShotFit fit) {
    if (lost_) throw std::runtime_error("screenshot: the GL context is lost; try again once it is restored");
    if (!model_.hasSource() ||
        ((model_.pictureOwed() || !model_.haveFrame()) && !model_.prepare(model_.viewWidth(width), height)))  // the state as set
        throw std::runtime_error("screenshot: nothing to show yet (the file is still being read?)");
    setSceneSizes(width, height);
    // The camera render fits at this size for what is drawn; the front end's back after.
    struct Shot {
        ViewerModel& m;
        Shot(ViewerModel& model, bool legend) : m(model) { m.beginShot(legend); }
        ~Shot() { m.endShot(); }
    } shot(model_, overlays || fit == ShotFit::ForLegend);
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
            shotMap_->update(model_.frameSource(), model_.opens(), model_.mapQuantity(), model_.settings().view.map, width,
                             height, 50);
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

void Drawer::contextLost() {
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

void Drawer::contextRestored(GetProc getProc) {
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

void Drawer::status(ViewerStatus& st) const {
    st.dirty = model_.pictureOwed() || restPending_;
    st.antialias = antialiasMode();
    st.antialiased = lastAntialiased_;
    st.levelOfDetail = lodMode();
    st.coarseFrame = lastCoarse_;
    st.surfaceSamples = std::max(0, surfaceSamples_);
    st.lost = lost_;
    st.restores = restores_;
    st.width = width_;
    st.height = height_;
    st.stats = stats_;
    st.drawMs = drawMs_;
    st.prepareMs = prepareMs_;
    st.framesDrawn = framesDrawn_;
    if (drawTimes_.size() >= 2 && drawTimes_.back() > drawTimes_.front())
        st.framesPerSecond = double(drawTimes_.size() - 1) / (drawTimes_.back() - drawTimes_.front());
    st.context = caps_.version + " / " + caps_.renderer;
    st.maxVertexUniformVectors = caps_.maxVertexUniformVectors;
    if (renderer_) {
        st.batching = renderer_->describe();
        st.batchSize = renderer_->batchSize();
        st.instanced = renderer_->instanced();
    }
}

}  // namespace stripview
