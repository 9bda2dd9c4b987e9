// The one viewer controller that every front end drives: the native window (`stripview
// view`), the browser page (web/main.cpp), scripted headless runs and programs that embed
// stripview. It owns the chain source, time and playback, the camera, every display option,
// the field-range scan, picking and screenshots; a front end only turns its events into these
// calls and says where to draw. Knows no window system: it draws into the framebuffer given.
// It is two parts: the GL-free model of what is shown (viewer/viewer_model.hpp: runs, time,
// settings, camera, selection, the frames, the change set; tested without GL) and the drawer
// here (renderers, targets, the legend and chain map overlays), which draws every picture
// from the model: its frames, screenshots, `render`, video frames.
//
// How to use (a GL ES 2 / WebGL context current):
//   Viewer v(getProcAddress, {});
//   v.open(std::make_unique<DemoChain>(DemoParams{}), "demo");   // or any FrameSource
//   v.setState("zoom=250&mode=simplified");      // the settings vocabulary (viewer/settings.hpp)
//   v.command(Command::Play);                    // play, pause, step over the real frame times
//   while (running) {
//       v.orbit(dx, dy);                          // pointer input, as fractions of the height
//       if (v.tick(nowSeconds, {fbo, width, height})) present();   // draws only when changed
//   }
//   int plate = v.pick(x, y);                    // colour-ID pass at a pixel of the last draw
//   std::vector<uint8_t> png = v.screenshotPng(3840, 2160, false, true);
//   std::string link = v.state();                // the same view in another front end
//
// Antialiasing (settings `aa`, viewer/settings.hpp): where the target framebuffer has no
// samples of its own (GL_SAMPLES 0: a canvas made without antialias, an EGL window, a plain
// FBO), the viewer can draw the frame into an offscreen 4-sample RenderTarget (MSAA on ES 3 /
// WebGL 2, 2x2 supersampling otherwise) and put it on the target (presentTarget), which is
// the picture `stripview render` makes. aa=on does so every frame, aa=off never; aa=auto
// (the default) on a software rasterizer only at rest: frames while playing, orbiting or
// scrubbing the time are drawn straight at one sample, and once nothing has moved for
// kRestSeconds of ticks one antialiased frame is drawn (then nothing until a change); on a
// GPU auto changes nothing. status().antialias says which, status().antialiased whether the
// last frame was; status().dirty stays true while the frame at rest is still owed.
//
// Level of detail while moving (settings `lod`): lod=auto on a software rasterizer also draws
// the frames while moving at a coarser tolerance, kMovingLodPixels (fewer vertices: the
// software vertex pipeline is most of such a frame; no window closes for it: see
// StripRenderer::LevelShape), and the frame at rest at the still picture's, the one `render`
// draws; lod=fine draws every frame at the still picture's, and on
// a GPU auto does too. status().levelOfDetail says which.
//
// GL state: a draw binds the target framebuffer, sets its viewport and clears it to the
// background; everything else the renderer changes it restores (render/strip_renderer.hpp).
// Errors: open() and set() throw (FormatError, InputError, std::invalid_argument) and leave the
// viewer as it was; a frame that cannot be read keeps the last picture and is reported in
// status().error.
//
// Streaming sources (a results file read from the browser's File by slices): the viewer reads
// no frame that is not ready (FrameSource::frameReady) but asks for it (requestFrame, and the
// frames playback needs next); until it is there status().waiting is true, the last picture
// stays (nothing is drawn), and playback holds; the front end calls dataArrived() when bytes
// came, and the next tick draws. open() of a source whose first frame is not ready succeeds:
// the new chain is the one open, waiting for that frame.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chain/demo_chain.hpp"
#include "render/camera.hpp"
#include "render/gl_caps.hpp"
#include "image/image.hpp"
#include "render/image_overlay.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"
#include "viewer/chain_view.hpp"
#include "viewer/gestures.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer_model.hpp"

namespace stripview {

class LegendOverlay;
class MapOverlay;

struct CompareRun;  // viewer/compare.hpp

struct ViewerOptions {
    // Capabilities the front end takes away (the settings `batch` and `instancing=off` take
    // theirs away besides, viewer/settings.hpp).
    CapsOverrides caps;
    // What the setting instancing=auto means here. 1: instanced draws where the context has
    // them; 0: meshes replicated per slot; -1: replicated on software GL, instanced elsewhere.
    // SwiftShader draws every instance as a draw of its own, at least one of its 128-triangle
    // batches each, where replicated plates fill the batches (docs/benchmark-history.md, "Sides
    // turned away from the eye, and replicated plates on software GL"); llvmpipe is as fast
    // either way, and a replicated batch costs its strips' copies of the mesh (render: 1).
    int instancing = -1;
    bool frustumCulling = true;    // what cannot show is not sent (RendererOptions; same picture)
    // Whether GL is a software rasterizer (for aa=auto): -1 from GL_RENDERER (GlCaps::software);
    // 0 or 1 where the front end knows better (a browser masks GL_RENDERER).
    int softwareGl = -1;
    size_t flushEveryStrips = 0;   // low memory: RendererOptions::flushEveryStrips
    // The front end owns the context (its window or canvas; RendererOptions::ownsContext):
    // no GL state is read back in a frame. Off where the viewer draws in a host's frame.
    bool ownsContext = false;
    // False: the front end shows the legend beside its frames (the web page's HTML legend), so
    // the frames drawn on its surface have none; screenshots have it as the settings say.
    bool frameLegend = true;
};

// aa=auto: the antialiased frame comes once nothing moved for this long (seconds of ticks),
// so that a pause between two pointer events of one drag does not cost a frame at rest.
constexpr double kRestSeconds = 0.25;

// lod=auto on software GL: the level-of-detail tolerance of frames while moving, in pixels
// (LayerStyle::lodFloorPixels). At 1 px the whole demo chain at 1280x720 takes about a fifth
// fewer vertices than at the still picture's tolerance (docs/benchmark-history.md, "A coarser
// level of detail while moving on software GL"); a frame on screen for
// a thirtieth of a second does not show a pixel's outline error, the frame at rest has none.
constexpr double kMovingLodPixels = 1.0;

// Where a draw goes: a framebuffer (0: the window or canvas) of width x height pixels.
struct DrawTarget {
    unsigned framebuffer = 0;
    int width = 0, height = 0;
    // The target's own antialiasing, in samples (a supersampled RenderTarget says 4, as
    // GL_SAMPLES cannot); -1: GL_SAMPLES of the framebuffer.
    int samples = -1;
};


// The picked plate at the current time.
struct PickedPlate {
    int plate = -1;
    std::string type;
    double pitch = 0, strain = 0, twist = 0, phi0 = 0, phi1 = 0, du0 = 0, du1 = 0, f0 = 0, f1 = 0;
    std::string field, unit;
    glm::dvec3 midpoint{0.0};
    bool valid = true;  // false: the state is NaN/Inf in this frame (not drawn)
};
// "plate 561 (8.7 mm): strain 2.31e-04, twist 0.001 rad, ..." for a title line or a log, its
// numbers by io/number_format.hpp's formatValue.
std::string describePick(const PickedPlate& p);

struct ViewerStatus {
    std::string source;
    size_t plates = 0, types = 0, frames = 0, frame = 0;  // frame: at or after the time
    double t0 = 0, t1 = 0, time = 0, speed = 1, zoom = 1;  // zoom: the factor drawn (auto resolved)
    bool playing = false, loop = true, autoZoom = false;
    size_t scanned = 0;            // frames in the global field range so far
    bool scanDone = false, waiting = false, dirty = false, lost = false;
    int restores = 0;              // context restores survived
    std::string error;             // the last failure while drawing
    std::vector<std::string> warnings;  // plates skipped in this frame
    int width = 0, height = 0;     // of the last draw
    // "at rest (software GL)", "every frame (4x MSAA)", "by the surface (4 samples)", "off", ...
    std::string antialias;
    bool antialiased = false;      // the last frame was (by the viewer or the surface)
    // "auto (1 px while moving: software GL)", "auto", "fine", "off"
    std::string levelOfDetail;
    bool coarseFrame = false;      // the last frame was drawn at kMovingLodPixels
    int surfaceSamples = 0;        // GL_SAMPLES of the last draw's target framebuffer
    DrawStats stats;
    double drawMs = 0;             // CPU side of the last draw
    int framesDrawn = 0;
    // Frames drawn per second over about the last second of ticks (0 until two): what the
    // screen showed, whatever the GL work behind each cost.
    double framesPerSecond = 0;
    std::string batching, context;
    int batchSize = 0, maxVertexUniformVectors = 0;
    bool instanced = false;
    std::optional<Legend> legend;  // when field colours are on
    RangeMode range = RangeMode::Global;
    std::optional<PickedPlate> picked;
    std::vector<int> selection;  // Viewer::selection(): the picked plates, `picked` the last
    // The rigid body under the last pick, when a pick hit one (a pin, a sheave): its index in
    // the chain's bodies, its type's name and kind ("pin", "sheave", "mesh").
    int pickedBody = -1;
    std::string pickedBodyType, pickedBodyKind;
    size_t bodies = 0;  // rigid bodies in the chain
    std::vector<std::string> fields;  // the plates' field names, the shown (or read) one first
    // What the colours show ("field:stress", "curvature"), and every choice with its title
    // ("stress [MPa]"), fields first: the web page's colour menu.
    std::string colorBy;
    std::vector<std::pair<std::string, std::string>> colorOptions;
    // Comparing two runs (Viewer::openCompare): B's name, and the layout drawn: "side" (two
    // views), "overlay" (B a ghost over A) or "single" (A alone; with colorby=diff:Q, A's
    // plates coloured by A - B, whose largest |A - B| in this frame is largestDifference);
    // "" when not comparing.
    std::string compare, compareLayout;
    double largestDifference = 0;
    FieldRange fieldRange;  // what the colours map in the last frame
};

// The status as JSON text (the web page's sv_info; tests), legend gradient included.
std::string statusJson(const ViewerStatus& s);

class Viewer {
public:
    using GetProc = void* (*)(const char*);
    Viewer(GetProc getProc, const ViewerOptions& options);
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    // Replaces the chain; all or nothing: on any exception (FormatError, a plate type the mesh
    // generator rejects, a first frame that cannot be read) the previous one stays. A first
    // frame that is not ready yet (a streamed source) is asked for: the chain opens, and
    // status().waiting says so until it has arrived and been drawn (a read that fails then
    // is status().error, as for any frame).
    void open(std::unique_ptr<FrameSource> source, const std::string& name);
    bool hasSource() const { return model_.hasSource(); }
    // A second run of the same chain (viewer/compare.hpp), drawn side by side on one clock
    // and one camera (the left half A, the right half B), or, with colorby=diff:Q, A's plates
    // coloured by A - B in one view. Throws InputError (not the same chain) and changes
    // nothing; needs a source open. closeCompare, or open() of another chain, goes back to A
    // alone (diff:Q to Q).
    void openCompare(std::unique_ptr<FrameSource> b, const std::string& name);
    void closeCompare();
    bool comparing() const { return model_.comparing(); }
    const ChainInfo& info() const { return model_.info(); }  // of the open source (precondition: hasSource())
    // The open source, for analysis beside the view (viewer/analysis_jobs.hpp); opens()
    // counts the sources opened, so a job made from an earlier one can tell it is stale.
    FrameSource& frameSource() { return model_.frameSource(); }
    size_t opens() const { return model_.opens(); }
    // B's source while comparing (else nullptr), for A, B and A - B beside the view;
    // compares() counts openCompare/closeCompare, so a job reading B can tell it is stale.
    FrameSource* compareSource() { return model_.compareSource(); }
    size_t compares() const { return model_.compares(); }

    // One key of the settings vocabulary; throws InputError("<key>: ...") and changes nothing.
    void set(const std::string& key, const std::string& value);
    // Many keys ("k=v&k=v", a URL hash or a saved view). Good keys apply; the problems of the
    // others are returned joined ("" when none).
    std::string setState(const std::string& state);
    std::string state() const { return model_.state(); }
    const ViewSettings& settings() const { return model_.settings(); }

    void command(Command c);

    // Pointer input, as fractions of the view height (three.js OrbitControls convention).
    void orbit(double dx, double dy) { model_.orbit(dx, dy); }
    void pan(double dx, double dy) { model_.pan(dx, dy); }
    void dolly(double steps) { model_.dolly(steps); }  // > 0 closer

    // Advances playback to `now` (seconds on any steady clock) and draws into `target` if
    // anything changed since the last draw (or the target's size did). True when it drew.
    bool tick(double nowSeconds, const DrawTarget& target);
    // Draws now, changed or not, what the screen shows (a window whose back buffer a swap left
    // undefined; `--fps`): after a change (a time set, an orbit) the frame while moving, with
    // the lighter antialiasing and level of detail of software GL (above); drawAtRest for the
    // still picture. With `now`, the draw counts as a presented frame for the frame rate.
    void redraw(const DrawTarget& target, double nowSeconds = -1);
    // Draws the frame at rest now (antialiased where the settings ask for it, see above),
    // whether or not it is owed: a scripted run's last picture.
    void drawAtRest(const DrawTarget& target);
    // Reads every remaining frame for the global field range at once (native front ends;
    // the browser scans a slice per tick instead).
    void finishScan() { model_.finishScan(); }
    // Bytes of a streaming source arrived: draw again if a frame was waiting for them.
    void dataArrived() { model_.dataArrived(); }
    // Whether the frames a picture at `time` reads (the run's, and a compared run's) are ready;
    // asks for those that are not (then dataArrived, and ask again). What a video asks before
    // each frame (viewer/recording.hpp).
    bool readyAt(double time) { return model_.readyAt(time); }

    // Colour-ID pass at (x, y) pixels of the last draw from the top left; selects that plate
    // (or none on the background). Returns the plate index or -1.
    int pick(int x, int y);

    ViewerStatus status() const;
    // The camera of the next draw (the tracking camera moved with its plate), near and far
    // set: what a test projects points with.
    Camera viewCamera() const { return model_.camera(); }
    const GlCaps& caps() const { return caps_; }
    // The legend of the picture drawn last (zoom, time, plates; the colour bar when field
    // colours are on), as the viewer draws it over its pictures (setting `legend`): for a
    // front end that shows it itself (ViewerOptions::frameLegend).
    Legend legend() const { return model_.haveFrame() ? model_.frame().legend : Legend{}; }
    // The GL-free model behind the pictures (viewer/viewer_model.hpp).
    const ViewerModel& model() const { return model_; }

    // The current view as a still picture at any size: the frame at rest, antialiased with
    // the setting `samples` (1: drawn straight, no target of its own), and, when `overlays`, the legend and text (setting `legend`) and
    // the chain map corner (setting `chainmap`, read to the end first) drawn over it as in the
    // window: what `render`, video frames and the viewers' screenshots are. Needs no draw
    // before it (a headless model drawn at rest). Throws std::runtime_error when there is
    // nothing to show yet.
    Image screenshot(int width, int height, bool transparent, bool legend);
    std::vector<uint8_t> screenshotPng(int width, int height, bool transparent, bool legend);

    // WebGL context loss: drop every GL object (the calls are no-ops on a lost context);
    // restore: detect the caps again and rebuild them all.
    void contextLost();
    void contextRestored(GetProc getProc);

private:
    std::unique_ptr<StripRenderer> makeRenderer(const std::vector<SceneMesh>& meshes) const;
    std::unique_ptr<BodyRenderer> makeBodyRenderer(const std::vector<Mesh>& meshes) const;
    void makeRenderers();  // of the model's meshes (none while the context is lost)
    void takeChanges();    // the model's change set: renderers remade, levels chosen afresh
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

    ViewerModel model_;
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
    double drawMs_ = 0;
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

    // --- pointer gestures and the selection (viewer/gestures.hpp) ---
public:
    // A raw pointer event of a view viewWidth x viewHeight in the event's unit (CSS pixels, the
    // window's pixels), drawn last at status().width x height: orbits, pans, dollies, or on a
    // click picks and changes the selection (the gestures in viewer/gestures.hpp). True when it
    // was a click (status().picked and selection() say what it picked).
    bool pointer(const PointerEvent& e, double viewWidth, double viewHeight);
    // The selected plates in the order added; the last is the `pick` setting. A pick set any
    // other way (set("pick"), pick(x, y), a new chain) makes it that plate alone.
    const std::vector<int>& selection() const { return model_.selection(); }
    // Sets it (plates out of range dropped, each once), the pick its last: the plots panel's.
    void select(const std::vector<int>& plates) { model_.selectPlates(plates); }

private:
    // The colour-ID pass at a pixel of the last draw: a plate, -1 the background, kNoPick when
    // nothing is drawn there (no frame, outside the view, a lost context).
    static constexpr int kNoPick = -2;
    int plateAt(int x, int y);
    GestureRecognizer gestures_;
};

}  // namespace stripview
