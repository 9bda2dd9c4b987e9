// Two runs of the same chain compared (viewer/viewer.hpp openCompare): the
// runs are matched by simulation time, not by frame index, each interpolated at the common
// time; one camera and one colour range for both; or A's plates coloured by A - B.
//
// How to use:
//   checkComparable(a.info(), b.info(), "a.svr", "b.svr");   // InputError naming what differs
//   ChainFrame fa = chainFrame(a, ...), fb = chainFrame(b, ...);   // the same view and time
//   shareRange(fa, fb);                          // side by side: one colour scale
//   colourByDifference(fa, fb, info, q);         // or: A's plates coloured by A - B
//   Scene ghost = overlayScene(fa.scene, fb.scene);   // or: B as a translucent ghost over A
//   drawOverlay(renderer, &bodies, fa.scene, ghost, camera, DeformPath::Gpu);  // viewer/draw_scene.hpp
// The Viewer draws every compared picture through these (its layout setting): `view
// --compare`, `render --compare` (a headless viewer), the page.
#pragma once

#include <memory>
#include <string>

#include "chain/chain.hpp"
#include "chain/interpolate.hpp"
#include "chain/quantity_spec.hpp"
#include "viewer/chain_view.hpp"

namespace stripview {

// Throws InputError("a.svr and b.svr are not the same chain: plates: 1000 in a.svr, 800 in
// b.svr") when the plate counts or a plate's type (pitch) differ.
void checkComparable(const ChainInfo& a, const ChainInfo& b, const std::string& nameA, const std::string& nameB);
// Throws InputError when `time` is outside B's run (A's is the caller's to check).
void checkTimeInRun(const ChainInfo& b, double time, const std::string& nameB);

// A's camera spec fitted to both scenes' bounds at A's aspect (as given when A's is not a fit).
Camera cameraOfBoth(const Scene& a, const Scene& b);

// A's plates coloured by their quantity minus B's (both frames built with the quantity shown,
// chain/quantity_spec.hpp showQuantity): the Hermite forms subtract exactly, so the
// difference is exact at every vertex. A diverging map (cool to warm) centred at zero over
// the largest |A - B| of the frame, which it returns; the legend says "A - B".
double colourByDifference(ChainFrame& a, const ChainFrame& b, const ChainInfo& info, const QuantitySpec& q);

// Overlay: B's scene as a ghost to draw over A's with A's camera: its deformed layer in one
// colour (no field colours; A keeps its own), translucent (kGhostColour's alpha), so A shows
// through it and B shows where it lies in front of A or on it (depth tested against A, the
// renderer's translucent pass: GL_LEQUAL with a polygon offset, so where the runs agree B
// tints A). B's meshes are A's (the same chain, checkComparable: plate i has A's mesh); B's
// rigid bodies and highlight are left out.
constexpr glm::vec4 kGhostColour{0.95f, 0.45f, 0.10f, 0.45f};
Scene overlayScene(const Scene& a, Scene b, const glm::vec4& colour = kGhostColour);


// The second run of a viewer comparing two (Viewer::openCompare, `view A --compare B`, the
// web page's "Compare with"): B's source with its meshes and caches. Its frames take A's view,
// A's time and A's run scan (one zoom, one colour range); a time outside B's run shows B's
// nearest end, with a warning.
struct CompareRun {
    std::unique_ptr<FrameSource> frames;
    std::string name;
    std::vector<Mesh> bodyMeshes;
    bool sameBodies = false;  // B's rigid bodies are of A's types (else B is drawn without them)
    std::string defaultColour;  // "field:NAME" of A's first field: B's own first may be another
    FrameCache cache;
    BodyCache bodyCache;
    RunScan run;  // B's own scan (range, deformation, envelope), joined with A's (runOfBoth)
    RunMeshes meshes;  // A's plate meshes and B's bodies (compareFrame makes it once per A's)
    bool scanDone() const { return run.frames >= frames->info().frameCount(); }
};
// A's scan joined with B's for the frames of both: one zoom (the larger deformation) and one
// colour range (the union), the envelope `own`'s (each run's plates coloured by their own).
RunScan runOfBoth(const RunScan& own, const RunScan& other);
// Both frames' colour ranges made their union (field, legend), so that the same colour is the
// same value on both sides: the frames' own ranges per the view (global, frame, envelope).
void shareRange(ChainFrame& a, ChainFrame& b);
// Throws InputError (checkComparable; B without A's first field, the default colour, by its
// name) before anything is read.
std::unique_ptr<CompareRun> openCompareRun(const ChainInfo& a, const std::string& nameA,
                                           std::unique_ptr<FrameSource> b, const std::string& nameB);
// B's frame drawn with A's meshes and renderers: `meshesOfA` (plate i has A's mesh of plate i,
// checkComparable), B's bodies only where they are of A's body types.
ChainFrame compareFrame(CompareRun& b, double time, const ChainView& view, const RunScan* runOfA,
                        const RunMeshes& meshesOfA);

}  // namespace stripview
