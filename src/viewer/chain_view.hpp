// A chain from a FrameSource (results file, CSV or the built-in demo) turned into a Scene at
// one time: plate meshes per type, interpolated states, the zoom (explicit or auto), the
// field range (per frame, global over all frames, or fixed) and the legend. `stripview
// render`, the viewers and the tests build chain pictures through this one path.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "viewer/scene.hpp"
#include "chain/chain.hpp"
#include "chain/interpolate.hpp"
#include "chain/quantity_spec.hpp"
#include "analysis/envelope.hpp"
#include "image/legend.hpp"
#include "viewer/viewer_types.hpp"

namespace stripview {

// RangeMode, FieldRange, LodMode, ChainView: viewer/viewer_types.hpp (GL-free, public).

// What `view.colorBy` names in `info` (the first field when empty); throws InputError
// "color-by: no field or quantity 'X' (fields: stress, tension; quantities: ...)".
QuantitySpec colorQuantity(const ChainInfo& info, const ChainView& view);
// The range mode drawn: Auto resolved (Symmetric for a signed quantity on a diverging map, else
// Global), the others as they are.
RangeMode effectiveRange(const ChainView& view, const QuantitySpec& q);
// Whether a range mode needs the whole run read (Global, Symmetric, Auto).
inline bool rangeOfRun(RangeMode m) { return m != RangeMode::Frame && m != RangeMode::Fixed; }
// The colour range of `values` (a frame's or the run's) in `mode`, widened to round ticks;
// Fixed: view.fixedMin..fixedMax as given. Never empty, never zero wide.
FieldRange colourRangeOf(const FieldRange& values, RangeMode mode, const ChainView& view);

// The field to read with the states for it.
inline size_t colorField(const ChainInfo& info, const ChainView& view) { return colorQuantity(info, view).field; }

// Over the end values f0, f1 of the valid plates (the Hermite curve between stays close).
FieldRange frameFieldRange(const std::vector<StripState>& states);
// Over every frame of the source (reads them all once), field number `field`.
FieldRange sourceFieldRange(FrameSource& source, size_t field = 0);
// The same for any quantity (its field numbers as showQuantity writes them).
FieldRange sourceQuantityRange(FrameSource& source, const QuantitySpec& q);

// The largest deformation of any plate at zoom 1, as a length: max over plates of the
// extension |L - l|, the bending deflection (~ l (|du0| + |du1|) / 4) and the twist
// (|phi1 - phi0| times half the plate height).
double largestDeformation(const ChainInfo& info, const std::vector<StripState>& states);
// fraction * pitch / deformation for the largest pitch; 1 when the deformation is below a
// millionth of it (rounding), and clamped to 1..1e6.
double autoZoomOf(const ChainInfo& info, double deformation, double fraction);
// The auto zoom of one frame's states.
double autoZoomFactor(const ChainInfo& info, const std::vector<StripState>& states, double fraction);

// What one pass over the frames gives: the range of the quantity shown (the global colour
// range) and the largest deformation, which sets the run's auto zoom: one factor for every
// frame, so that playing does not breathe. Front ends that scan step by step add frames.
struct RunScan {
    FieldRange range;
    double deformation = 0;  // the largest of largestDeformation over the frames added
    size_t frames = 0;
    // Colouring by an envelope (max:Q, min:Q, range:Q): per plate the envelope of Q over the
    // frames added so far (analysis/envelope.hpp), made by the first add with such a quantity.
    std::shared_ptr<EnvelopePass> envelope;
    // The bodies' field (settings `bodyfield`) over the frames given to addBodies: a scan made
    // withBodies gives each frame's poses (bodiesShown says when a view needs them).
    bool withBodies = false;
    FieldRange bodyRange;
    void addBodies(const std::vector<BodyPose>& poses);
    // One frame's states, read with the quantity's field and shown (showQuantity).
    void add(const ChainInfo& info, const std::vector<StripState>& shown);
    // The same, and the envelope of q's quantity when q is one (frames are added in order
    // from frame 0: the scan's frame count is the frame's index).
    void add(const ChainInfo& info, const std::vector<StripState>& shown, const QuantitySpec& q);
};
// Adds the next frame (run.frames) of the source to `run`: its states read with q's field and
// shown, and the bodies' field when run.withBodies and the bodies carry one. `states` and
// `poses` are the caller's buffers, kept between frames.
void scanNextFrame(FrameSource& source, const QuantitySpec& q, RunScan& run, std::vector<StripState>& states,
                   std::vector<BodyPose>& poses);
// Every frame of the source, once; `bodies`: the bodies' field too (RunScan::withBodies).
RunScan scanRun(FrameSource& source, const QuantitySpec& q, bool bodies = false);

// Whether `view` colours the bodies of a run by their field: bodyfield=1 and a run whose
// bodies carry one (ChainInfo::bodiesHaveField).
inline bool bodyFieldShown(const ChainInfo& info, const ChainView& view) {
    return view.bodyField && info.bodiesHaveField && info.bodyCount() > 0;
}
// The range of the bodies' field (finite values) in one frame's poses.
FieldRange bodyFieldRange(const std::vector<BodyPose>& poses);
// The body field's colour range: `range` over the bodies' values (`values` the frame's or
// the run's); Auto: Symmetric on a diverging map where the values take both signs, else
// Global; Fixed: the run's (the fixed bounds are the plates'). Widened to round ticks.
FieldRange bodyColourRange(const FieldRange& frame, const FieldRange& run, const ChainView& view);

// The iso/top/front/side view directions and up vectors; throws InputError for others.
void viewDirection(const std::string& view, glm::dvec3& direction, glm::dvec3& up);

struct ChainFrame {
    Scene scene;
    double time = 0;
    double zoom = 1;           // the factor used (auto resolved)
    FieldRange fieldRange;     // what the colours map
    std::vector<std::string> warnings;  // plates skipped in this frame, one line each
    Legend legend;
};

// Meshes of every plate type at a tessellation preset, with their coarser levels of detail
// (SceneMesh::coarser), built once per source. A type no plate uses has an empty mesh (its
// pitch kept): chainFrame's scene holds the used ones alone, and addSceneMeshes skips the
// empty ones, so the renderer's mesh ids are the scene's.
std::vector<SceneMesh> plateMeshes(const ChainInfo& info, const std::string& tessellation);
// Meshes of every rigid body type (chain/body_mesh.hpp), built once per source; empty for a
// type no body uses (the scene and a BodyRenderer hold the used ones alone, as above).
std::vector<Mesh> bodyMeshes(const ChainInfo& info);

// A picture costs memory and time in proportion to the vertices drawn (docs/limits.md):
// render refuses a scene past this (drawnVertices), the viewer a chain it opens whose plates
// (per layer) and shown bodies would pass it.
constexpr size_t kMaxDrawnVertices = 256000000;
// The vertices of every plate (its type's mesh, per layer: the overlay is a second) and of
// every body `view` shows. Throws InputError past kMaxDrawnVertices, naming what lowers it.
void checkChainVertices(const ChainInfo& info, const std::vector<SceneMesh>& meshes, const std::vector<Mesh>& bodies,
                        const ChainView& view);

// The meshes of a run as its frames hold them, made once per run (and tessellation): the
// used plate and body types' alone (plateMeshes and bodyMeshes leave the others empty), held
// in SharedList so that a frame refers to them and copies none, and per plate (body) its
// mesh's index among them. Renderers take the per-type lists (addSceneMeshes skips the empty
// ones), so their mesh ids are these indices.
struct RunMeshes {
    SharedList<SceneMesh> plates;
    SharedList<MeshExtent> extents;  // meshExtent of each of `plates` (Scene::extents)
    std::vector<uint32_t> meshOfPlate;
    SharedList<Mesh> bodies;
    std::vector<uint32_t> meshOfBody;
    bool haveBodies = false;  // made with the bodies' meshes: the frames show the bodies
};
// `bodies`: bodyMeshes of the source, or none (the frames without their bodies).
RunMeshes runMeshes(const ChainInfo& info, const std::vector<SceneMesh>& plates, const std::vector<Mesh>* bodies);

// `sourceName` leads warnings; `run` (optional; partial while a scan goes on) is the run's
// range and deformation: without it, a view that needs them (global range, auto zoom) reads
// every frame. With
// `bodies` (bodyMeshes of the source) the scene has the rigid bodies too, read through
// `bodyCache` (one of the caller's, as `cache`; without one each call reads its frames).
ChainFrame chainFrame(FrameSource& source, const std::string& sourceName, double time, const ChainView& view,
                      FrameCache& cache, const std::vector<SceneMesh>& meshes,
                      const RunScan* run = nullptr, const std::vector<Mesh>* bodies = nullptr,
                      BodyCache* bodyCache = nullptr);
// The same with the run's meshes made once (runMeshes): the frame's scene refers to them.
ChainFrame chainFrame(FrameSource& source, const std::string& sourceName, double time, const ChainView& view,
                      FrameCache& cache, const RunMeshes& meshes, const RunScan* run = nullptr,
                      BodyCache* bodyCache = nullptr);

}  // namespace stripview
