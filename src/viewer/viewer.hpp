// The one viewer controller that every front end drives: the native window (`stripview
// view`), the browser page (web/main.cpp), scripted headless runs and programs that embed
// stripview. It owns the chain source, time and playback, the camera, every display option,
// the field-range scan, picking and screenshots; a front end only turns its events into these
// calls and says where to draw. Knows no window system: it draws into the framebuffer given.
// This header is the facade, the public API (installed under include/stripview with the
// headers it includes, viewer/viewer_types.hpp for its plain types): it shows no renderer
// type and includes no GL header. Behind it are two parts, held by pointer: the GL-free model
// of what is shown (viewer/viewer_model.hpp: runs, time, settings, camera, selection, the
// frames, the change set; tested without GL) and the drawer (viewer/drawer.hpp: renderers,
// targets, the legend and chain map overlays), which draws every picture from the model: its
// frames, screenshots, `render`, video frames. Both are internal (not installed).
//
// How to use (a GL ES 2 / WebGL context current):
//   Viewer v(getProcAddress, {});
//   v.open(std::make_unique<DemoChain>(DemoParams{}), "demo");   // or any FrameSource
//   v.setState("zoom=250&mode=simplified");      // the settings vocabulary (docs/settings.md)
//   v.command(Command::Play);                    // play, pause, step over the real frame times
//   while (running) {
//       v.orbit(dx, dy);                          // pointer input, as fractions of the height
//       if (v.tick(nowSeconds, {fbo, width, height})) present();   // draws only when changed
//   }
//   int plate = v.pick(x, y);                    // colour-ID pass at a pixel of the last draw
//   std::vector<uint8_t> png = v.screenshotPng(3840, 2160, false, true);
//   std::string link = v.state();                // the same view in another front end
//   v.drawAtRest({fbo, w, h}); Image img = readTarget({fbo, w, h});   // a host's own framebuffer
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

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "chain/chain.hpp"
#include "image/image.hpp"
#include "image/legend.hpp"
#include "viewer/gestures.hpp"
#include "viewer/viewer_types.hpp"

namespace stripview {

// Internal (their headers are not installed): for the CLI, the web page's glue and the tests.
class Drawer;         // viewer/drawer.hpp
class ViewerModel;    // viewer/viewer_model.hpp
struct ViewSettings;  // viewer/settings.hpp
struct Camera;        // render/camera.hpp

// The colour of the framebuffer a draw went into (the host's own, after drawAtRest or tick;
// 0 a window's back buffer before present), top row first: what a host saves or shows.
Image readTarget(const DrawTarget& target);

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
    bool hasSource() const;
    // A second run of the same chain (viewer/compare.hpp), drawn side by side on one clock
    // and one camera (the left half A, the right half B), or, with colorby=diff:Q, A's plates
    // coloured by A - B in one view. Throws InputError (not the same chain) and changes
    // nothing; needs a source open. closeCompare, or open() of another chain, goes back to A
    // alone (diff:Q to Q).
    void openCompare(std::unique_ptr<FrameSource> b, const std::string& name);
    void closeCompare();
    bool comparing() const;
    const ChainInfo& info() const;  // of the open source (precondition: hasSource())
    // The open source, for analysis beside the view (viewer/analysis_jobs.hpp); opens()
    // counts the sources opened, so a job made from an earlier one can tell it is stale.
    FrameSource& frameSource();
    size_t opens() const;
    // B's source while comparing (else nullptr), for A, B and A - B beside the view;
    // compares() counts openCompare/closeCompare, so a job reading B can tell it is stale.
    FrameSource* compareSource();
    size_t compares() const;

    // One key of the settings vocabulary (viewer/settings.hpp: the table of keys, docs/settings.md's
    // settings table); throws InputError("<key>: ...") and changes nothing.
    void set(const std::string& key, const std::string& value);
    // Many keys ("k=v&k=v", a URL hash or a saved view). Good keys apply; the problems of the
    // others are returned joined ("" when none).
    std::string setState(const std::string& state);
    std::string state() const;
    // The vocabulary itself as JSON: per key its name, type, default, choices with their labels,
    // CLI option, meaning and front ends (docs/settings.md's table), what a host builds its
    // controls from, as the web page does. Needs no context.
    static std::string settingsTable();

    void command(Command c);

    // Pointer input, as fractions of the view height (three.js OrbitControls convention).
    void orbit(double dx, double dy);
    void pan(double dx, double dy);
    void dolly(double steps);  // > 0 closer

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
    void finishScan();
    // A run at a URL (the page): the scan reads frames only while the picture uses it.
    void scanOnlyWhenUsed(bool on);
    // The run-wide scan's field range over the frames it read (before the legend's ticks
    // widen it): `info`'s range of that field once the scan is done.
    FieldRange scannedRange() const;
    // Whether the picture depends on that scan (ViewerModel::pictureUsesScan).
    bool pictureUsesScan() const;
    // A run being written (`view --follow`): takes the frames it published since and returns
    // how many; a picture at the last frame moves on to the new last one.
    size_t follow();
    // Bytes of a streaming source arrived: draw again if a frame was waiting for them.
    void dataArrived();
    // Whether the frames a picture at `time` reads (the run's, and a compared run's) are ready;
    // asks for those that are not (then dataArrived, and ask again). What a video asks before
    // each frame (viewer/recording.hpp).
    bool readyAt(double time);

    // Colour-ID pass at (x, y) pixels of the last draw from the top left; selects that plate
    // (or none on the background). Returns the plate index or -1.
    int pick(int x, int y);

    ViewerStatus status() const;
    // The legend of the picture drawn last (zoom, time, plates; the colour bar when field
    // colours are on), as the viewer draws it over its pictures (setting `legend`): for a
    // front end that shows it itself (ViewerOptions::frameLegend).
    Legend legend() const;

    // The current view as a still picture at any size: the frame at rest, antialiased with
    // the setting `samples` (1: drawn straight, no target of its own), and, when `overlays`,
    // the legend and text (setting `legend`) and the chain map corner (setting `chainmap`,
    // read to the end first) drawn over it as in the window: what `render`, video frames and
    // the viewers' screenshots are. Needs no draw before it (a headless model drawn at rest).
    // Throws std::runtime_error when there is nothing to show yet. With the page's own legend
    // (ViewerOptions::frameLegend off, reserve): the camera `render` fits (ShotFit).
    Image screenshot(int width, int height, bool transparent, bool overlays, ShotFit fit = ShotFit::AsDrawn);
    std::vector<uint8_t> screenshotPng(int width, int height, bool transparent, bool overlays,
                                       ShotFit fit = ShotFit::AsDrawn);

    // WebGL context loss: drop every GL object (the calls are no-ops on a lost context);
    // restore: detect the caps again and rebuild them all.
    void contextLost();
    void contextRestored(GetProc getProc);

    // --- pointer gestures and the selection (viewer/gestures.hpp) ---
    // A raw pointer event of a view viewWidth x viewHeight in the event's unit (CSS pixels, the
    // window's pixels), drawn last at status().width x height: orbits, pans, dollies, or on a
    // click picks and changes the selection (the gestures in viewer/gestures.hpp). True when it
    // was a click (status().picked and selection() say what it picked).
    bool pointer(const PointerEvent& e, double viewWidth, double viewHeight);
    // The selected plates in the order added; the last is the `pick` setting. A pick set any
    // other way (set("pick"), pick(x, y), a new chain) makes it that plate alone.
    const std::vector<int>& selection() const;
    // Sets it (plates out of range dropped, each once), the pick its last: the plots panel's.
    void select(const std::vector<int>& plates);
    // Boxes of the picture (pixels from its top left) a front end covers with its own
    // overlays (the page's HTML legend): the camera fit leaves them free
    // (ViewerModel::setReserved, viewer/picture_layout.hpp).
    void reserve(const std::vector<LegendBox>& boxes);

    // --- internal: the parts behind the facade, their types in headers not installed ---
    // The settings as parsed (viewer/settings.hpp).
    const ViewSettings& settings() const;
    // The camera of the next draw (the tracking camera moved with its plate), near and far
    // set (render/camera.hpp): what a test projects points with.
    Camera viewCamera() const;
    // The GL-free model behind the pictures (viewer/viewer_model.hpp) and the drawer
    // (viewer/drawer.hpp: its caps, renderers).
    const ViewerModel& model() const { return *model_; }
    const Drawer& drawer() const { return *drawer_; }

private:
    std::unique_ptr<ViewerModel> model_;
    std::unique_ptr<Drawer> drawer_;
    GestureRecognizer gestures_;
};

}  // namespace stripview
