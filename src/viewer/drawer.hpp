// The viewer's GL part (internal: not installed): the renderers of the model's meshes, the
// render targets (antialiasing, picking, still pictures), the legend and chain map overlays,
// and the policy of which frame to draw when (antialiasing and level of detail at rest or
// moving, viewer/viewer.hpp). It draws every picture from the GL-free model
// (viewer/viewer_model.hpp) it is given: the frames, picks, screenshots. The Viewer facade
// (viewer/viewer.hpp) holds one beside its model and forwards to it; a GL test that needs the
// renderer types reaches it there.
//
// How to use (a GL ES 2 / WebGL context current):
//   ViewerModel model;
//   Drawer drawer(model, getProcAddress, ViewerOptions{});
//   model.open(std::move(source), "demo"); drawer.takeChanges();   // after each model change
//   if (drawer.tick(now, {fbo, width, height})) present();
//   Image shot = drawer.screenshot(1920, 1080, false, true);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "render/body_renderer.hpp"
#include "render/camera.hpp"
#include "render/gl_caps.hpp"
#include "render/image_overlay.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"
#include "viewer/viewer_model.hpp"
#include "viewer/viewer_types.hpp"

namespace stripview {

class LegendOverlay;
class MapOverlay;

class Drawer {
public:
    using GetProc = void* (*)(const char*);
    Drawer(ViewerModel& model, GetProc getProc, const ViewerOptions& options);
    ~Drawer();
    Drawer(const Drawer&) = delete;
    Drawer& operator=(const Drawer&) = delete;

    // The model's change set: renderers remade, levels chosen afresh. After every change to
    // the model (open, set, command, ...).
    void takeChanges();
    // A new chain: no body picked.
    void opened() { pickedBody_ = -1; }

    // Viewer::tick, redraw, drawAtRest (viewer/viewer.hpp).
    bool tick(double now, const DrawTarget& target);
    void redraw(const DrawTarget& target, double now);
    void drawAtRest(const DrawTarget& target);

    // The colour-ID pass at a pixel of the last draw: a plate, -1 the background, kNoPick when
    // nothing is drawn there (no frame, outside the view, a lost context).
    static constexpr int kNoPick = -2;
    int plateAt(int x, int y);
    int pickedBody() const { return pickedBody_; }  // the body under the last pick, or -1

    Image screenshot(int width, int height, bool transparent, bool overlays, ShotFit fit = ShotFit::AsDrawn);

    void contextLost();
    void contextRestored(GetProc getProc);

    // The drawing's part of the status: antialiasing, level of detail, the last draw's size,
    // stats and frame rate, the context and batching.
    void status(ViewerStatus& st) const;
    const GlCaps& caps() const { return caps_; }
    int width() const { return width_; }   // of the last draw
    int height() const { return height_; }

private:
    std::unique_ptr<StripRenderer> makeRenderer(const std::vector<SceneMesh>& meshes) const;
    std::unique_ptr<BodyRenderer> makeBodyRenderer(const std::vector<Mesh>& meshes) const;
    void makeRenderers();  // of the model's meshes (none while the context is lost)
    void draw(const DrawTarget& target, bool moving);
    // The picture of the prepared frames into `framebuffer` (width x height): the scenes as the
    // compare layout places them, through `aa` when given (then presented), and the overlays.
    DrawStats drawPicture(unsigned framebuffer, int width, int height, RenderTarget* aa, MapOverlay* map, bool legend);
    DrawStats drawScenes(const Camera& camera);
    // The legend(s) and the chain map into the bound framebuffer, whose viewport is a picture
    // of width x height drawn `k` times larger (a supersampled target).
    void drawOverlays(int width, int height, int k, MapOverlay* map, bool legend);
    void setSceneSizes(int width, int height);
    bool softwareGl() const { return options_.softwareGl >= 0 ? options_.softwareGl == 1 : caps_.software; }
    bool replicated() const;  // the settings' instancing, auto as options.instancing says
    CapsOverrides capsOverrides() const;  // the front end's and the settings' (batch, instancing)
    bool ownAntialias(bool moving) const;  // this frame drawn antialiased by the viewer
    std::string antialiasMode() const;
    bool coarseLod(bool moving) const;     // this frame drawn at kMovingLodPixels
    std::string lodMode() const;
    void countFrame(double now);
    bool mapOverlayStep();

    ViewerModel& model_;
    ViewerOptions options_;
    GetProc getProc_;  // the caps are detected again when batch or instancing changes
    CapsOverrides capsFor_;      // what caps_ was detected with
    bool capsDetected_ = false;  // false: caps_ is to be detected again (a restored context)
    GlCaps caps_;
    std::unique_ptr<StripRenderer> renderer_;
    std::unique_ptr<BodyRenderer> bodyRenderer_;
    int pickedBody_ = -1;  // the body under the last pick, or -1
    std::unique_ptr<RenderTarget> pickTarget_;
    // The viewer's own antialiasing: the offscreen frame and the quad that downsamples it.
    std::unique_ptr<RenderTarget> aaTarget_;
    std::unique_ptr<ImageOverlay> presenter_;
    int surfaceSamples_ = -1;      // GL_SAMPLES of framebuffer_, -1 before the first draw
    bool restPending_ = false;     // the frame at rest differs from the last one drawn
    bool lastAntialiased_ = false;
    bool lastCoarse_ = false;      // the last frame was drawn at kMovingLodPixels
    double lastMotion_ = 0;        // `now` of the last frame drawn while moving
    bool lost_ = false;
    int restores_ = 0;
    DrawStats stats_;
    double drawMs_ = 0, prepareMs_ = 0;
    int width_ = 0, height_ = 0;
    unsigned framebuffer_ = 0;
    int framesDrawn_ = 0;
    std::vector<double> drawTimes_;  // `now` of the recent draws, for framesPerSecond
    // The chain map overlay (settings chainmap=1, viewer/map_overlay.hpp).
    std::unique_ptr<MapOverlay> mapOverlay_;
    // What the pictures hold besides the scenes: A's legend (and B's beside it), drawn by GL.
    std::unique_ptr<LegendOverlay> legendOverlay_, compareLegendOverlay_;
    // The still picture's targets (screenshot): its antialiased frame, the picture it is
    // presented into and read back from, and its chain map (read to the end, at its size).
    std::unique_ptr<RenderTarget> shotAa_, shotTarget_;
    int shotSamples_ = 0;
    std::unique_ptr<MapOverlay> shotMap_;
};

}  // namespace stripview
