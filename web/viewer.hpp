// The browser result viewer's state and drawing, free of Emscripten: a chain (any FrameSource)
// at a time, through app::chainFrame, drawn by the renderer the CLI uses into framebuffer 0
// (the canvas), plus picking, screenshots and the view state as text. web/main.cpp owns the
// WebGL context, the input events and the exported functions the page calls.
//
// How to use (a GL context current):
//   Viewer v(getProc, {});                        // opens on the built-in demo chain
//   v.set("zoom", "250");                         // every control and the URL hash go through set()
//   std::string hash = v.state();                 // "zoom=250&time=0&mode=exact&..."
//   while (...) v.tick(nowSeconds, width, height);  // per animation frame; draws when needed
//   v.pick(x, y);  nlohmann::json i = v.info();   // picked plate, status, legend
//   std::vector<uint8_t> png = v.screenshotPng(3840, 2160, true, true);
//
// Streaming sources (a results file read from the browser's File by slices) throw
// PendingRead from FrameSource::readFrame when the bytes are not there yet; the viewer keeps
// showing what it has, and draws again after dataArrived().
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/chain_view.hpp"
#include "chain/demo_chain.hpp"
#include "render/camera.hpp"
#include "render/gl_caps.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"

namespace stripview::web {

// Thrown by a streaming ReadAt when the requested bytes are still on their way. Not a
// std::exception on purpose: no generic handler may mistake it for bad data.
struct PendingRead {};

struct ViewerOptions {
    CapsOverrides caps;            // e.g. maxVertexUniformVectors = 128 (the GLES2 minimum)
    bool forceReplicated = false;  // no instancing even where the context has it
    DemoParams demo;               // the chain shown first (std::invalid_argument when bad)
};

class Viewer {
public:
    Viewer(void* (*getProc)(const char*), const ViewerOptions& options);
    ~Viewer();

    // Replaces the chain; all or nothing: on any exception (FormatError, a plate type the mesh
    // generator rejects, PendingRead while its first frame is read) the previous one stays.
    // prefetch(frame), when given, is told which frames playback will need next.
    void open(std::unique_ptr<FrameSource> source, const std::string& name,
              std::function<void(size_t frame)> prefetch = {});

    // One key of the view state: zoom, time, mode, rigid, overlay, normal, field, map, range,
    // view, cam, speed, loop. Throws InputError("<key>: ...") for a bad key or value.
    void set(const std::string& key, const std::string& value);
    // Many keys, "k=v&k=v" (the URL hash). Bad keys are skipped; their errors joined returned.
    std::string setState(const std::string& state);
    std::string state() const;
    // play, pause, toggle, first, prev, next, last, fit.
    void command(const std::string& name);

    // Pointer input, as fractions of the view height (three.js OrbitControls convention).
    void orbit(double dx, double dy);
    void pan(double dx, double dy);
    void dolly(double steps);  // > 0 closer

    // Advances playback to `now` and draws if anything changed. Returns true when it drew.
    bool tick(double nowSeconds, int width, int height);
    // Bytes of a streaming source arrived: draw again if a frame was waiting for them (the
    // field-range scan of the other frames picks them up by itself).
    void dataArrived() { dirty_ = dirty_ || waiting_; }

    // Colour-ID pass at (x, y) drawing-buffer pixels from the top left; selects that plate (or
    // none on the background). Returns the plate index or -1.
    int pick(int x, int y);

    nlohmann::json info() const;

    // The current view rendered offscreen at any size (antialiased), with the legend burnt in
    // when asked, as PNG bytes.
    std::vector<uint8_t> screenshotPng(int width, int height, bool transparent, bool legend);

    // WebGL context loss: drop every GL object (the calls are no-ops on a lost context);
    // restore: detect the caps again and rebuild them all.
    void contextLost();
    void contextRestored(void* (*getProc)(const char*));

private:
    struct Source {
        std::unique_ptr<FrameSource> frames;
        std::string name;
        std::function<void(size_t)> prefetch;
        std::vector<app::SceneMesh> meshes;
        FrameCache cache;
        size_t scanned = 0;          // frames whose field range is in `range`
        app::FieldRange range;       // over the frames scanned so far
        bool scanDone() const { return scanned >= frames->info().frameCount(); }
    };

    std::unique_ptr<StripRenderer> makeRenderer(const std::vector<app::SceneMesh>& meshes) const;
    void scanStep();
    bool rebuildFrame(int width, int height);  // false when a read is pending
    bool prepare(int width, int height);       // frame + camera of the current state
    void draw(int width, int height);
    void drawHighlight(const app::Scene& scene, const Camera& camera);
    Camera clipped(Camera c) const;
    void fit();
    void stepFrame(int direction);

    ViewerOptions options_;
    GlCaps caps_;
    std::unique_ptr<StripRenderer> renderer_;
    std::unique_ptr<RenderTarget> pickTarget_;
    bool lost_ = false;
    int restores_ = 0;

    std::unique_ptr<Source> source_;
    app::ChainView view_;
    double time_ = 0, speed_ = 1, lastNow_ = -1;
    bool playing_ = false, loop_ = true;

    bool haveFrame_ = false;
    app::ChainFrame frame_;
    Camera camera_;
    bool haveCamera_ = false, fitRequested_ = true, clipPending_ = false;
    double sceneRadius_ = 0;

    int picked_ = -1;
    bool dirty_ = true, waiting_ = false;
    std::string error_;  // the last failure while drawing, shown in the status
    DrawStats stats_;
    double drawMs_ = 0;
    int width_ = 0, height_ = 0;
    int frames_ = 0;
};

}  // namespace stripview::web
