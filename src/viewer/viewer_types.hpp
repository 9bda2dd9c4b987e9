// The plain types of the Viewer's API (viewer/viewer.hpp): its options, where a draw goes,
// what it reports (status, picks), the playback commands, and the field range and range modes
// the status shows. GL-free and free of the renderers' headers, shared by the facade, the
// GL-free model (viewer/viewer_model.hpp) and the drawer (viewer/drawer.hpp, internal).
//
// How to use:
//   ViewerOptions o; o.frameLegend = false;       // the page shows its own legend
//   Viewer v(getProc, o);
//   v.command(parseCommand("play"));
//   ViewerStatus st = v.status();                 // statusJson(st): the web page's sv_info
//   if (st.picked) log(describePick(*st.picked));
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "image/legend.hpp"
#include "render/render_types.hpp"  // DrawStats, CapsOverrides: plain structs, no GL

namespace stripview {

// The camera of a screenshot where the front end shows its own legend beside the canvas (the
// page; ViewerModel::beginShot): AsDrawn, `render`'s fit for what the picture draws (beside
// the legend with the overlays, the fit without them as `render --no-legend`); ForLegend,
// the fit beside the legend though the overlays are left out (the model where the picture
// with the legend has it: its mask, or a picture to lay one's own legend on). Where the
// pictures draw the legend themselves (render, video, the native viewers) both are the camera
// as it is.
enum class ShotFit { AsDrawn, ForLegend };

// How the colour range is set (settings `range`; viewer/chain_view.hpp): per frame, over every
// frame of the run, over every frame and centred at zero (-m..m, m the largest magnitude),
// fixed, or Auto: Symmetric for a signed quantity on a diverging map, else Global.
enum class RangeMode { Frame, Global, Fixed, Symmetric, Auto };
const char* rangeModeName(RangeMode m);  // "frame", "global", "fixed", "symmetric", "auto"

struct FieldRange {
    double min = 1e300, max = -1e300;
    void add(double v) { min = std::min(min, v); max = std::max(max, v); }
    bool empty() const { return min > max; }
};

// How the pulley sheaves are drawn.
enum class PulleyDisplay {
    Off,
    Translucent,  // see-through: the wrapped chain shows
    Opaque,
    Cut,          // only the half behind the chain's mid-plane, as the camera sees it, so the
                  // wrapped chain lies on the far sheaves in full view (the default)
};

// The level of detail (lod=...). Auto and Fine draw each plate at the coarsest level that
// looks the same; Auto also lets the viewers draw the frames while moving on software GL at a
// coarser tolerance (viewer/viewer.hpp, kMovingLodPixels), where Fine keeps every frame at the
// still picture's. Off: every plate at its finest level.
enum class LodMode { Auto, Fine, Off };

// How a chain is shown (the view part of the settings, viewer/settings.hpp): zoom, kinematics,
// colours, camera preset, focus, which bodies. viewer/chain_view.hpp turns it into a scene.
struct ChainView {
    double zoom = 100;            // deformation zoom K when not autoZoom
    // The default: K such that the run's largest deformation is autoFraction of a pitch.
    bool autoZoom = true;
    double autoFraction = 0.2;    // ~ zoom 100 on the demo chain, the paper's factor
    DeformOptions kinematics;
    bool undeformedOverlay = false;  // the rigidly placed rest shape (zoom 0), translucent green
    bool fieldColors = true;
    // The rigid bodies (pins, sheaves) coloured by their own field (the results' body field,
    // e.g. the demo pins' contact force in N) with a second colour bar: settings `bodyfield`.
    // Its range follows `range` over the bodies' values (fixed: over the run, as the fixed
    // bounds are the plates'); a run whose bodies carry no field draws them plain.
    bool bodyField = false;
    // Auto, Global, Symmetric and Frame ranges are widened to the enclosing round ticks of the
    // legend (io/ticks.hpp's widenedTicks), a fixed one is kept.
    RangeMode range = RangeMode::Auto;
    double fixedMin = 0, fixedMax = 1;
    TickOptions ticks;            // the legend's tick count and number format
    ColorMap map = ColorMap::Viridis;
    std::string tessellation = "default";
    LodMode lod = LodMode::Auto;
    std::string view = "iso";     // iso | top | front | side
    size_t focusFirst = 0, focusCount = 0;  // > 0: the camera frames only these plates
    int width = 1280, height = 720;
    double fontScale = 1;         // the legend's text size factor (image/font.hpp textSize)
    std::string colorBy;          // what the colours show (chain/quantity_spec.hpp); "" the first field
    bool pins = true;             // rigid bodies other than pulleys (pins, meshes)
    PulleyDisplay pulleys = PulleyDisplay::Cut;
};

enum class Command { Play, Pause, Toggle, First, Previous, Next, Last, Fit };
// "play", "pause", "toggle", "first", "prev", "next", "last", "fit"; throws InputError.
Command parseCommand(const std::string& name);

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
    // Of drawMs, the model's part (ViewerModel::prepare: the chain frame at the time, its
    // prepared strips, the fit or tracking camera); the rest is the renderers' and GL's.
    double prepareMs = 0;
    int framesDrawn = 0;
    // Frames drawn per second over about the last second of ticks (0 until two): what the
    // screen showed, whatever the GL work behind each cost.
    double framesPerSecond = 0;
    std::string batching, context;
    int batchSize = 0, maxVertexUniformVectors = 0;
    bool instanced = false;
    std::optional<Legend> legend;  // when field colours (or the bodies' field colours) are on
    RangeMode range = RangeMode::Global;
    std::optional<PickedPlate> picked;
    std::vector<int> selection;  // Viewer::selection(): the picked plates, `picked` the last
    // The rigid body under the last pick, when a pick hit one (a pin, a sheave): its index in
    // the chain's bodies, its type's name and kind ("pin", "sheave", "mesh").
    int pickedBody = -1;
    std::string bodyField;  // the bodies' field as a title ("contact force [N]"), "" when they carry none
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

}  // namespace stripview
