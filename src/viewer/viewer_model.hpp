// The GL-free model of what a viewer shows: the chain source (and a second run compared with
// it), its plate and body meshes, the run-wide scan (colour range, auto zoom, envelopes), time
// and playback, the settings, the camera (orbit, fit, the tracking camera), the selection and
// the frames of the current state, and the set of what changed since a drawer last looked.
// viewer/viewer.hpp's Viewer is this model plus the drawer (GL) that draws it; the model is
// tested without any GL context (tests/cpu/test_viewer_model.cpp, also as wasm).
//
// How to use:
//   ViewerModel m;
//   m.setState("zoom=250&mode=simplified");      // the settings vocabulary (viewer/settings.hpp)
//   m.open(std::make_unique<DemoChain>(DemoParams{}), "demo");
//   m.command(Command::Play);
//   m.advance(now);                              // playback to `now` (seconds, any steady clock)
//   m.scanStep();                                // a slice of the run-wide scan
//   if (m.prepare(width, height)) {              // the frames and camera for a view this big
//       draw(m.frame(), m.camera());             // the drawer's part
//   }
//   unsigned c = m.takeChanges();                // kPicture | kRenderers | kLevels: what to redo
//
// Errors: open() and set() throw (FormatError, InputError, std::invalid_argument) and leave
// the model as it was; a frame that cannot be read keeps the last one and sets error().
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chain/chain.hpp"
#include "render/camera.hpp"
#include "viewer/chain_view.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer_types.hpp"

namespace stripview {

struct CompareRun;

// A slice of reading (the run-wide scan, the chain map) gives back control after this long
// per tick, so that playing and a streamed file go on meanwhile.
constexpr double kScanSliceMs = 8;

// Command, parseCommand: viewer/viewer_types.hpp.

class ViewerModel {
public:
    // What changed since takeChanges() was last asked (the picture is owed until drawn()).
    enum Change : unsigned {
        kPicture = 1u << 0,  // something shown changed: draw again
        kRenderers = 1u << 1,  // renderers made again: other meshes, or instancing or the uniform cap
        kLevels = 1u << 2,   // a new state: levels of detail chosen afresh (no hysteresis)
    };

    ViewerModel();
    ~ViewerModel();
    ViewerModel(const ViewerModel&) = delete;
    ViewerModel& operator=(const ViewerModel&) = delete;

    // --- the runs ---
    // Replaces the chain; all or nothing (the previous one stays on an exception). A first
    // frame not read yet (a streamed file) leaves waiting() true until it is.
    void open(std::unique_ptr<FrameSource> source, const std::string& name);
    bool hasSource() const { return source_ != nullptr; }
    void openCompare(std::unique_ptr<FrameSource> b, const std::string& name);  // viewer/compare.hpp
    void closeCompare();
    bool comparing() const { return compare_ != nullptr; }
    const ChainInfo& info() const;  // precondition: hasSource()
    FrameSource& frameSource();
    FrameSource* compareSource();
    size_t opens() const { return opens_; }
    size_t compares() const { return compares_; }
    const std::string& sourceName() const;
    const std::string& compareName() const;
    const std::vector<SceneMesh>& meshes() const;  // A's plate meshes (B draws with them)
    const std::vector<Mesh>& bodyMeshes() const;

    // --- settings and commands ---
    void set(const std::string& key, const std::string& value);  // throws InputError, changes nothing
    std::string setState(const std::string& state);              // good keys apply; problems returned
    std::string state() const;                                   // the camera as drawn included
    const ViewSettings& settings() const { return settings_; }
    void command(Command c);
    // Pointer input, as fractions of the view height (three.js OrbitControls convention).
    void orbit(double dx, double dy);
    void pan(double dx, double dy);
    void dolly(double steps);  // > 0 closer
    // The plate picked (-1: none; past the last plate: none): setting `pick`; the selection
    // becomes that plate alone.
    void select(int plate);
    // The selected plates in the order added (viewer/gestures.hpp); the last is the `pick`
    // setting. A pick set any other way (select, set("pick"), a new chain) makes it that plate
    // alone.
    const std::vector<int>& selection() const;
    void selectPlates(const std::vector<int>& plates);  // out-of-range ones dropped, each once
    // A click on `plate` (-1: the background): alone, or with `add` (shift) in or out.
    void clickSelect(int plate, bool add);

    // --- time and reading ---
    // Playback to `now`; true when the time moved.
    bool advance(double now);
    bool playing() const { return playing_; }
    void scanStep();   // a slice of the run-wide scan (A, then B)
    // A run at a URL (the page): the scan reads frames only while the picture uses it
    // (pictureUsesScan), so a view of one frame at a time fetches only its frames.
    void scanOnlyWhenUsed(bool on) { scanOnlyWhenUsed_ = on; }
    void finishScan(); // every remaining frame at once (stops where a streamed frame is missing)
    // A run being written: takes the frames its source published since (FrameSource::refresh)
    // and returns how many; a time at the last frame moves to the new last (as `tail -f`).
    size_t follow();
    bool scanDone() const;
    // Whether the picture depends on the run-wide scan (a range over the run, auto zoom, an
    // envelope): a still picture that does not reads only the frames at its time.
    bool pictureUsesScan() const;
    size_t scannedFrames() const;
    // The scan's range of the quantity it reads, over the frames scanned (empty before).
    FieldRange scannedRange() const;
    // Whether the frames the time needs are there (both runs); asks for them when not.
    bool readyAt(double time);
    void dataArrived() { dirty_ = dirty_ || waiting_; }
    bool waiting() const { return waiting_; }

    // --- what is drawn ---
    // The frames and camera of the current state for a view of width x height (A's view: half
    // the target side by side, viewWidth). False when there is nothing to show yet.
    bool prepare(int width, int height);
    bool haveFrame() const { return haveFrame_; }
    ChainFrame& frame() { return frame_; }
    const ChainFrame& frame() const { return frame_; }
    ChainFrame& compareFrame() { return compareFrame_; }  // B's (a ghost for layout overlay)
    Camera camera() const;  // the camera of the next draw (tracking applied, near and far set)
    CompareLayout layout() const;  // Side, Overlay or Single (Single when not comparing)
    bool sideBySide() const;
    int viewWidth(int width) const;  // of A's view in a target this wide
    ChainView shownView(ChainView v) const;  // colorby diff:Q as Q while comparing
    std::string mapQuantity() const;  // what the chain map overlay maps (its instantaneous form)
    double largestDifference() const { return largestDifference_; }
    // The legend as the pictures draw it: shrunk or in part left out where the last fit found
    // too little room beside the model for all of it (viewer/picture_layout.hpp).
    Legend drawnLegend(const Legend& legend) const { return shrunkLegend(legend, legendFit_); }
    const LegendFit& legendFit() const { return legendFit_; }
    double modelScale() const { return modelScale_; }  // of the last fit, against one without overlays
    // What the fit leaves room for: the legend when the pictures draw it (not where the front
    // end shows its own, ViewerOptions::frameLegend), and boxes of the picture (pixels from
    // its top left at the size drawn; side by side, each half's part of them) a front end
    // covers (the page's HTML legend). The next fit
    // (a new chain, a preset view, Command::Fit) uses them; other boxes refit a camera that
    // is still the fit (not orbited, not given by a state).
    void setLegendDrawn(bool drawn) { legendDrawn_ = drawn; }
    void setReserved(const std::vector<LegendBox>& boxes);
    // A picture where the front end shows its own legend (the page's Save PNG, its recorded
    // video): between beginShot and endShot the camera and the legend's fit are those
    // `stripview render` fits at the frame's size as set, with no front-end boxes: beside the
    // legend (as the settings say) when `legend`, else without it (`render --no-legend`).
    // Only while the camera is still the fit (an orbited or given one stays) and only where
    // the pictures do not draw the legend or boxes are reserved: for render, video and the
    // native viewers nothing changes. endShot gives the front end's camera back.
    void beginShot(bool legend);
    void endShot();

    // --- the change set ---
    unsigned takeChanges();            // the bits above; kPicture stays until drawn()
    void drawn() { dirty_ = false; moving_ = false; }
    void redrawOwed() { dirty_ = true; }
    bool pictureOwed() const { return dirty_; }
    // Playback, an orbit or a time scrub since the last drawn(): a frame while moving.
    bool moving() const { return moving_; }
    const std::string& error() const { return error_; }
    void setError(const std::string& e) { error_ = e; }

private:
    struct Source;

    void adopt(ViewSettings next, const std::vector<std::string>& keys);
    bool rebuildFrame(int width, int height);  // false when a read is pending
    void compareFrames(const ChainView& view);
    void fit();
    double shownRadius() const;
    bool cameraReady() const { return haveCamera_ && !fitRequested_ && !clipPending_; }
    Orbit& beginOrbit();
    void prefetchAhead();
    // The tracking camera (settings `track`): a plate's pose, the one the camera was set at
    // (the anchor) and the one drawn now; the drawn camera is the set one moved by now * anchor^-1.
    struct PlatePose {
        glm::dvec3 origin{0.0};
        glm::dmat3 axes{1.0};
        bool operator==(const PlatePose& o) const { return origin == o.origin && axes == o.axes; }
    };
    bool platePose(PlatePose& out) const;  // false: no valid state of the plate in this frame
    std::string trackProblem(const ViewSettings& s) const;
    void updateTrack();
    Camera tracked(Camera c) const;

    std::unique_ptr<Source> source_;
    size_t opens_ = 0;
    std::unique_ptr<CompareRun> compare_;  // the second run, while comparing
    size_t compares_ = 0;
    ChainFrame compareFrame_;              // its frame, drawn with frame_
    double largestDifference_ = 0;         // colorby diff:Q: of the last frame
    ViewSettings settings_;     // its time is the time shown once a source is open
    bool playing_ = false;
    bool scanOnlyWhenUsed_ = false;
    double lastNow_ = -1;

    bool haveFrame_ = false;
    ChainFrame frame_;
    // The camera: as given (a state, or the fit), until the first drag makes it an orbit,
    // which from then on is the state (no conversion back and forth per event).
    Camera camera_;
    Orbit orbit_;
    bool haveCamera_ = false, orbiting_ = false, fitRequested_ = true, clipPending_ = false, radiusPending_ = false;
    double sceneRadius_ = 0;
    LegendFit legendFit_;             // of the last fit
    double modelScale_ = 1;
    bool legendDrawn_ = true;
    bool fitted_ = false;             // camera_ is the last fit's (no state's camera since)
    std::vector<LegendBox> reserved_;
    struct ShotSaved {  // what beginShot changed
        Camera camera;
        LegendFit legendFit;
        double modelScale, sceneRadius;
        bool legendDrawn, anchorPending, radiusPending;
        std::vector<LegendBox> reserved;
    };
    std::optional<ShotSaved> shot_;
    std::optional<PlatePose> trackAnchor_, trackNow_;
    bool anchorPending_ = true;  // the next fresh frame is where the camera was set

    bool dirty_ = true, waiting_ = false, moving_ = false;
    unsigned pending_ = 0;  // kRenderers | kLevels since takeChanges
    mutable std::vector<int> selection_;  // followPick'ed to settings_.picked when read
    std::string error_;
};

}  // namespace stripview
