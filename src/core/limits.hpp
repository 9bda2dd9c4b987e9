// The bounds every reader applies to the numbers of a strip state (docs/limits.md). A value
// past them is treated like NaN: a results file's plate is skipped with a warning, a scene or
// `stripview deform` input is refused. They keep every product the kinematics forms (zoom
// times deformation, positions minus the scene origin in float) finite and meaningful.
#pragma once

#include <cstddef>

namespace stripview::limits {

// |A|, |B| components and deform points, in metres: a chain is metres across, not 1e6 m.
constexpr double kMaxCoordinate = 1e6;
// |phi0|, |phi1|, |du0|, |du1|: radians and slopes; beyond this they have no geometric meaning.
constexpr double kMaxAngle = 1e6;
// |f0|, |g0|, |f1|, |g1|: field values and slopes (a stress in MPa is far below this).
constexpr double kMaxField = 1e30;
// The middle length l of `stripview deform` and of a scene mesh, in metres.
constexpr double kMinLength = 1e-9, kMaxLength = 1e6;
// The deformation zoom K (auto zoom clamps to the same).
constexpr double kMaxZoom = 1e6;

// Results format v2 (docs/limits.md): counts a header may give, checked before anything is
// allocated (and, where frames hold them, against the file size as well).
constexpr size_t kMaxFields = 256;           // plate fields: each costs 16 bytes per plate and frame
// Plate types: each costs ~300 B of memory and a check of its outline (tens of us) to open,
// used or not (a chain has a handful).
constexpr size_t kMaxPlateTypes = 65536;
constexpr size_t kMaxBodyTypes = 65536;
constexpr size_t kMaxBodies = size_t(1) << 24;
constexpr size_t kMaxParameters = 1024;        // a run's named parameters (format v3)
// Frames an appended file (format v3) has room for: its time table is 8 bytes per frame.
constexpr size_t kMaxFrameCapacity = size_t(1) << 24;
constexpr size_t kMaxOutlinePoints = 1024;   // a pin's cross-section (tens of points in practice)
// All pin outlines together: the simplicity check is n^2 per outline, so this bounds what a
// hostile file costs to open (64 outlines of 1024 points, 3.4e7 edge pairs: 0.25 s measured,
// Release, load 13 on 2 cores).
constexpr size_t kMaxOutlinePointsTotal = 65536;
constexpr size_t kMaxMeshVertices = 65535;   // the renderer's 16-bit indices, as a scene mesh
constexpr size_t kMaxMeshTriangles = size_t(1) << 18;

// Every JSON input (scenes, `stripview deform`): checked by one pass over the text before the
// parser builds anything. Whatever walks a document (a copy, a dump) recurses once per level,
// so the depth is bounded well inside any stack; each value (a container, string, key, number
// or literal) costs up to ~110 bytes as a document (an empty object), so their count bounds
// its memory: 4 Mi values 0.45 GB, 256 Ki values 28 MB, besides the strings' own bytes.
constexpr size_t kMaxJsonDepth = 64;
constexpr size_t kMaxJsonValues = size_t(1) << 22;       // `deform`: 1 M points [x, y, z]
constexpr size_t kMaxSceneJsonValues = size_t(1) << 18;  // a scene: 4096 strips are 110 000 at most

}  // namespace stripview::limits
