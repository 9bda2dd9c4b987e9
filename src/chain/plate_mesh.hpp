// Mesh generators for the strip shader: a tessellated box (a plain test strip) and the plate
// of a rocker-pin CVT chain.
//
//   Mesh box   = makeStripBox({});                               // l = 1, ends 0.2 each
//   Mesh plate = makePlateMesh(PlateType{}, tessellation("default"));
//   PlateOutline o = plateOutline(PlateType{});                 // the shape's exact numbers
//
// Levels of detail (coarser tessellations of one plate, finest first, for the renderer):
//   std::vector<PlateLevel> levels = plateLevels(PlateType{}, tessellation("default"));
//
// Both meshes lie in the strip's object frame (axis x, middle part -l/2 <= x <= l/2), are closed,
// have per-face vertices where a crease is (own normal per face), unit normals, texcoords
// (p = x/l + 1/2, v = y/height + 1/2) and counter-clockwise triangles seen from outside. The
// shader bends along x, so both are cut into columns along x (no triangle wider than one column)
// and always have a column exactly at x = +-l/2, where the bending kinks into the rigid ends.
//
// The plate (all lengths from PlateType, in metres; y up, thickness along z):
//
//   - Outer contour: a rounded rectangle, length x height, corner radius
//     0.45 min(length, height), whose top and bottom edges have a slight waist: between the corner
//     arcs they dip by 0.04 height at x = 0 (a cosine, tangent to the arcs).
//   - One window (through hole), windowLength x windowHeight, centred. With h = windowHeight/2,
//     xw = windowLength/2, the pin contact line xp = pitch/2 and d = xw - xp:
//       * top and bottom edges straight at y = +-h,
//       * at each corner a lobe: an arc of radius r tangent to the edge, reaching x = +-xw at
//         y = +-(h - r) (windowLength is the window's full extent in x),
//       * in the middle of each end a nose of material, an arc of radius r through (+-xp, 0)
//         tangent to both lobes: the pins bear there, so the window's end contour passes through
//         x = +-pitch/2 at y = 0.
//     One radius for lobes and nose makes the arcs meet tangentially: r^2 - (4d + 2h) r + d^2 + h^2
//     = 0, r = 2d + h - sqrt(3d^2 + 4dh). d = 0 (pitch = windowLength) gives semicircular ends.
//   - Valid when every length is finite and > 0, length > windowLength, height > windowHeight,
//     windowLength >= windowHeight, windowLength - windowHeight <= pitch <= windowLength, and the
//     window stays inside the outer contour; otherwise std::invalid_argument naming the parameter.
#pragma once

#include <string_view>

#include "chain/chain.hpp"
#include "chain/mesh.hpp"

namespace stripview {

struct StripBoxOptions {
    double middleLength = 1.0;  // l, > 0
    double endLength = 0.2;     // each end beyond the pins, >= 0
    double width = 0.3;         // along y, > 0
    double thickness = 0.05;    // along z, > 0
    int segmentsAlong = 64;     // no column wider than (total length)/segmentsAlong; middle and
                                // ends are split evenly on their own (so up to 2 more columns)
    int segmentsAcross = 4;     // y on the +-z faces, z on the +-y faces, both on the end caps
};

// A box centred at the origin, x from -(l/2 + end) to l/2 + end. Texcoord v = y/width + 1/2.
// Throws std::invalid_argument naming the option that is out of range.
Mesh makeStripBox(const StripBoxOptions& options = {});

// The outline a mesh follows:
//   Exact: the exact contour of the file comment, columns at even arc angles and at every
//     piece's ends (13 at the least), the contour points on the columns.
//   Polygon: the whole outline, window included, as chords between few points of it: the
//     middle, the pin lines, the window lobes' extremes and the ends, plus arcSegments chords
//     per quarter turn of the outer corners beyond the window (and of a lobe that begins
//     before the pin line); columns only there (and the segmentsAlong filling): a chord may
//     span several pieces. The default plate at {1, 1}: 7 columns, 104 vertices and
//     triangles, under the 128 a software rasterizer's batch takes (SwiftShader's
//     MaxBatchSize: one batch per instanced plate); at {1, 2} 120, with the outline closer
//     than the exact floor's (0.25 against 0.45 mm).
//   NoWindowPolygon: for the farthest level of detail, the outer contour alone (no window) as
//     a polygon through every piece's ends, the pin lines and arcSegments chords per quarter
//     turn, columns only there (and the segmentsAlong filling).
enum class PlateOutlineKind { Exact, NoWindowPolygon, Polygon };

struct PlateMeshOptions {
    int segmentsAlong = 48;  // no column of the plate wider than length/segmentsAlong, >= 1
    int arcSegments = 12;    // per quarter turn of every rounded contour, >= 1
    PlateOutlineKind outline = PlateOutlineKind::Exact;
};

// "coarse", "default", "fine"; any other name throws std::invalid_argument naming it.
PlateMeshOptions tessellation(std::string_view name);

// The plate's shape in numbers (see the top of this file); validates the PlateType.
struct PlateOutline {
    double halfLength = 0;        // length/2
    double halfHeight = 0;        // height/2
    double cornerRadius = 0;      // outer corner arcs, centred at (+-(halfLength - rc), +-(halfHeight - rc))
    double waistDepth = 0;        // dip of the outer top/bottom edge at x = 0
    double pinX = 0;              // pitch/2: the window end contour at y = 0
    double windowHalfLength = 0;  // windowLength/2: the lobes' extreme x
    double windowHalfHeight = 0;  // windowHeight/2
    double windowRadius = 0;      // r of lobes (centred at (+-(xw - r), +-(h - r))) and noses
                                  // (centred at (+-(xp + r), 0))
};
PlateOutline plateOutline(const PlateType& type);

// The one validation of a plate type, the rules above, used by the mesh generator and by every
// reader (validateChainInfo): throws std::invalid_argument naming the field in the file's words
// ("window_length 0.5 must be > 0 and < length 0.0137"). plateOutline and makePlateMesh prefix
// "PlateType '<name>': ".
void validatePlateType(const PlateType& type);

// The plate mesh of the file comment. Throws std::invalid_argument naming a bad PlateType field
// or option.
Mesh makePlateMesh(const PlateType& type, const PlateMeshOptions& options = {});

// How far the polygonal outline of a tessellation can stray from the exact contour, in metres:
// the largest distance of a piece of the contour from its chord (sampled); for
// NoWindowPolygon the larger of the outer contour's distance from the polygon and a quarter
// of the window's height (windowHeight / 4): at the default quarter-pixel tolerance the window
// goes where it covers under a pixel. The level-of-detail choice adds it to the bending's
// sampling error.
double plateOutlineError(const PlateType& type, const PlateMeshOptions& options);

// One level of detail of a plate type: its mesh and plateOutlineError.
struct PlateLevel {
    PlateMeshOptions options;
    Mesh mesh;
    double outlineError = 0;
};

// The plate at `finest`, then coarser levels, fewer vertices each: segmentsAlong and
// arcSegments halved together (the arcs no lower than 2 until the last level, {1, 1}), down to
// the floor of the exact outline, whose every piece ends on a column (13 of them); then the
// Polygon outline at {1, 2} and {1, 1} (a finer level whose outline strays as far or farther
// is left out), then {1, 2, NoWindowPolygon} (9 columns). The default plate has 1848, 1000,
// 552, 376, 344, 120, 104 and 72 vertices. Every level is a makePlateMesh, so
// it keeps what the file comment says every plate mesh has: a column on each pin line (the
// window noses' ends), the kink of the rigid ends there, the ends beyond the pins; the strip
// shader bends them all alike.
std::vector<PlateLevel> plateLevels(const PlateType& type, const PlateMeshOptions& finest);

}  // namespace stripview
