// Level of detail per strip: of a mesh's tessellations (finest first, the same object frame
// and the same strip shader), the coarsest whose geometric error on screen stays under a
// pixel, chosen from numbers the packing pass already has.
//
//   LodLevel lv = lodLevel(mesh, l, outlineError);            // once per level of a mesh
//   LodScale sc = lodScale(view.projection, view.modelView, view.viewport);   // once per draw
//   const double ppm = pixelsPerMetre(sc, f.M - view.origin, radius);  // per strip
//   const double tol = lodTolerance(ppm * l, 0.25, 12, 0.75);           // per strip
//   k = chooseLevel(levels, f, extent, kinematics, ppm, tol, previousLevel);
//
// The error of a level at one strip (metres, then times pixels per metre at the nearest point
// of its bounding sphere): the sampling of the bending, the sag of the deflection cubic
// between two columns (|u''| dp^2 / 8 with u = L (du0 H1 + du1 H3), so |u''| <= L max(|4 du0 +
// 2 du1|, |2 du0 + 4 du1|)); the twist's helix between two columns (radius (dphi dp)^2 / 8);
// and the outline's own chord error (plate_mesh.hpp: plateOutlineError). The ends beyond the
// pins are rigid unless the kinematics say otherwise, and every level has a column on the pin
// lines, so the kink there costs nothing.
//
// With field colours the field's cubic along the strip is interpolated linearly between two
// columns as well: a level must also keep that within kFieldTolerance of the colour range
// (fieldError, |f''| dp^2 / 8 over the range).
//
// The tolerance per strip (lodTolerance): a quarter of a pixel for a strip long on screen, so
// that a close-up is the same to the pixel; errorLength / length for a short one, up to a
// ceiling. The pixels a level can change lie along the outline, about error x outline length,
// so a short strip then changes no more of them than a long one at the floor
// (docs/benchmark-history.md, "What the 1000-plate frame at 1280x720 consists of":
// the whole demo chain, plates 15 to 25 pixels long, drops from 552 to 344 vertices a plate).
//
// Hysteresis: a strip moves to a finer level as soon as its level's error exceeds the
// tolerance, and to a coarser one only when that one's error is under kCoarsen times it, so
// orbiting does not make levels flicker at the threshold.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "chain/mesh.hpp"
#include "core/strip.hpp"
#include "render/culling.hpp"

namespace stripview {

constexpr double kCoarsen = 0.7;
constexpr double kFieldTolerance = 0.004;  // of the colour range: about one of 256 steps

struct LodLevel {
    double middleColumn = 0;  // widest column between the pins, as a fraction dp of l
    double column = 0;        // widest column anywhere (the ends bend too without rigid ends)
    double outlineError = 0;  // metres
    double sectionRadius = 0; // largest distance of a vertex from the x axis
};
LodLevel lodLevel(const Mesh& mesh, double l, double outlineError);

// Error of a level at a strip, in metres of the deformed strip.
double levelError(const LodLevel& level, const StripFrame<double>& f, const DeformOptions& kinematics);

// The field's sampling error of a level at a strip, as a fraction of `range` (max - min).
double fieldError(const LodLevel& level, const StripFrame<double>& f, const DeformOptions& kinematics, double range);

// Pixels per metre of the view, from the projection and the viewport size in pixels.
struct LodScale {
    glm::mat4 modelView{1.0f};
    double sx = 0, sy = 0;    // pixels per unit of x and y in clip space over w
    double w0 = 0, w1 = 0;    // clip w = w1 * z_eye + w0 (perspective: w1 = -1, w0 = 0)
    bool valid = false;       // viewport known
};
LodScale lodScale(const glm::mat4& projection, const glm::mat4& modelView, const glm::ivec2& viewport);

// Pixels per metre at the point of the sphere nearest the eye; infinity when the sphere
// reaches the eye's plane (nothing but the finest level will do).
// `centre` is in the space modelView maps from (the view origin subtracted).
double pixelsPerMetre(const LodScale& scale, const glm::dvec3& centre, double radius);

// The tolerance in pixels for a strip `lengthPixels` long on screen: errorLength /
// lengthPixels, no less than floorPixels and no more than maxPixels (floorPixels where the
// length is not finite: nearest the eye).
double lodTolerance(double lengthPixels, double floorPixels, double errorLength, double maxPixels);

// The level for a strip: `previous` is its level in the last frame (-1: none yet);
// fieldRange > 0: field colours over that range (0: none).
int chooseLevel(const std::vector<LodLevel>& levels, const StripFrame<double>& f, const DeformOptions& kinematics,
                double pixelsPerMetre, double tolerancePixels, int previous, double fieldRange = 0);

}  // namespace stripview
