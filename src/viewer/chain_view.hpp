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
#include "render/legend.hpp"

namespace stripview {

enum class RangeMode { Frame, Global, Fixed };

struct ChainView {
    double zoom = 100;            // deformation zoom K
    bool autoZoom = false;        // K such that the largest deformation is autoFraction of a pitch
    double autoFraction = 0.1;
    DeformOptions kinematics;
    bool undeformedOverlay = false;  // the rigidly placed rest shape (zoom 0), translucent green
    bool fieldColors = true;
    RangeMode range = RangeMode::Global;
    double fixedMin = 0, fixedMax = 1;
    ColorMap map = ColorMap::Viridis;
    std::string tessellation = "default";
    bool levelOfDetail = true;    // lod=auto: each plate at the coarsest level that looks the same
    std::string view = "iso";     // iso | top | front | side
    size_t focusFirst = 0, focusCount = 0;  // > 0: the camera frames only these plates
    int width = 1280, height = 720;
    std::string colorBy;          // what the colours show: "field:NAME" or "NAME"; "" the first field
    bool pins = true;             // rigid bodies other than pulleys (pins, meshes)
    PulleyDisplay pulleys = PulleyDisplay::Cut;
};

// The field number `view.colorBy` names in `info`: 0 when empty; throws InputError
// "color-by: no field 'X' (fields: stress, tension)" when there is none of that name.
size_t colorField(const ChainInfo& info, const ChainView& view);

struct FieldRange {
    double min = 1e300, max = -1e300;
    void add(double v) { min = std::min(min, v); max = std::max(max, v); }
    bool empty() const { return min > max; }
};

// Over the end values f0, f1 of the valid plates (the Hermite curve between stays close).
FieldRange frameFieldRange(const std::vector<StripState>& states);
// Over every frame of the source (reads them all once), field number `field`.
FieldRange sourceFieldRange(FrameSource& source, size_t field = 0);

// The largest deformation of any plate at zoom 1, as a length: max over plates of the
// extension |L - l|, the bending deflection (~ l (|du0| + |du1|) / 4) and the twist
// (|phi1 - phi0| times half the plate height).
double largestDeformation(const ChainInfo& info, const std::vector<StripState>& states);
// 1 when the largest deformation is below a millionth of the largest pitch (rounding), and
// clamped to 1..1e6.
double autoZoomFactor(const ChainInfo& info, const std::vector<StripState>& states, double fraction);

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
// (SceneMesh::coarser), built once per source.
std::vector<SceneMesh> plateMeshes(const ChainInfo& info, const std::string& tessellation);
// Meshes of every rigid body type (chain/body_mesh.hpp), built once per source.
std::vector<Mesh> bodyMeshes(const ChainInfo& info);

// `sourceName` leads warnings; `globalRange` (optional) avoids re-reading all frames. With
// `bodies` (bodyMeshes of the source) the scene has the rigid bodies too, read through
// `bodyCache` (one of the caller's, as `cache`; without one each call reads its frames).
ChainFrame chainFrame(FrameSource& source, const std::string& sourceName, double time, const ChainView& view,
                      FrameCache& cache, const std::vector<SceneMesh>& meshes,
                      const FieldRange* globalRange = nullptr, const std::vector<Mesh>* bodies = nullptr,
                      BodyCache* bodyCache = nullptr);

}  // namespace stripview
