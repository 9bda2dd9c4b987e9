// View-frustum culling of strips: a sphere around every vertex a strip's deformed mesh can
// reach, from the numbers the packing pass already has (the zoomed chord length, the slopes)
// and a few per mesh, tested against the six planes of the view. No vertex is deformed for
// it: the bound is analytic (spec sections 1, 5, 8), and conservative, so a culled strip
// would not have put one pixel on the screen.
//
//   const MeshExtent e = meshExtent(mesh, l);                  // once per mesh
//   const Frustum fr = frustumOf(view.projection, view.modelView);   // once per draw
//   const PreparedStrips p = prepareStrips(...);  // once per frame (core/prepared_strips.hpp)
//   if (sphereOutside(fr, glm::vec3(p.frames[i].M - origin), float(p.radius[i]))) skip;
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "chain/chain.hpp"
#include "chain/mesh.hpp"
#include "core/prepared_strips.hpp"
#include "core/strip.hpp"

namespace stripview {

// The extent of a mesh of middle length l (MeshExtent, core/prepared_strips.hpp, with
// stripBoundRadius: every deformed vertex of the strip lies within it of f.M).
MeshExtent meshExtent(const Mesh& mesh, double l);

// The six planes (inside: dot(n, p) + d >= 0), normalised, in the space modelView maps from.
struct Frustum {
    glm::vec4 planes[6];
};
Frustum frustumOf(const glm::mat4& projection, const glm::mat4& modelView);
bool sphereOutside(const Frustum& f, const glm::vec3& centre, float radius);

// Cut-aways of rigid bodies (the pulleys cut in half): the parts of a body's mesh wholly on
// the side a clip plane drops need not be drawn at all, where the fragment shader would shade
// and discard every pixel of them.
//
//   const std::vector<MeshPatch> patches = meshPatches(mesh);      // once per mesh
//   const KeptPart kept = keptPart(patches, pose, plane);          // per body and frame

// A run of a mesh's index buffer, in indices.
struct IndexRange {
    uint32_t first = 0, count = 0;
};

// Consecutive triangles of a mesh (in index order, which the body meshes emit part by part),
// their bounding box in the object frame and how many vertices they use.
struct MeshPatch {
    IndexRange indices;
    glm::dvec3 lo{0.0}, hi{0.0};
    uint32_t vertices = 0;
};
// The mesh's triangles in patches of at most trianglesPerPatch (>= 1).
std::vector<MeshPatch> meshPatches(const Mesh& mesh, uint32_t trianglesPerPatch = 64);

// What a body at `pose` keeps of its mesh on the kept side of `plane` (world coordinates;
// kept where dot(plane.xyz, p) + plane.w >= 0): the index ranges of its patches there, adjacent
// ones merged (the whole mesh as one range when nothing is wholly cut away, none when
// everything is), and the patches' vertices. Conservative: a patch is left out only when every
// corner of its box lies beyond the plane by more than a ten-thousandth of the box's size, so
// no pixel that the discard would keep is lost.
struct KeptPart {
    std::vector<IndexRange> ranges;
    size_t vertices = 0;  // the kept patches' (a vertex two of them share counts twice)
};
KeptPart keptPart(const std::vector<MeshPatch>& patches, const BodyPose& pose, const glm::dvec4& plane);

// Back-face culling before the draw: a strip mesh's triangles in groups by their normal in
// the object frame: the flat faces in planes z = const facing +k and -k (a plate's two sides),
// the walls facing within kWallCone of +j and of -j (a plate's long edges, the outer contour's
// and the window's), and the rest. A pass that culls back faces would drop every triangle of a
// group wholly turned away from the eye anyway, so the picture is the same without it, and the
// rasterizer is spared its vertices and triangles (the plate's level of 104 triangles loses 26
// with a face, up to 18 more with the walls of one side; SwiftShader takes 128 a batch).
//
//   const FaceSplit split = splitFaces(mesh);                                  // once per mesh
//   const FacesShown s = facesShown(f, e, kinematics, modelView, perspective, f.M - origin, r);
//   draw shownIndices(split, s)                                     // one of 9 runs per mesh
enum FaceGroup : int { kPlusZ, kMinusZ, kPlusY, kMinusY, kOtherFaces, kFaceGroups };
constexpr double kWallCone = 0.2;  // radians

struct FaceSplit {
    std::vector<uint32_t> groups[kFaceGroups];  // the mesh's indices, 3 per triangle, by group
};
FaceSplit splitFaces(const Mesh& mesh);

// Of the +-k faces and of the +-j walls, which side is left out: 0 neither, 1 the + side,
// 2 the - side. variant(): 3 z + y, 0 (everything) to 8.
struct FacesShown {
    uint8_t z = 0, y = 0;
    int variant() const { return 3 * z + y; }
};
constexpr int kFaceVariants = 9;
// The indices of the groups shown, in the order of FaceGroup.
std::vector<uint32_t> shownIndices(const FaceSplit& split, FacesShown shown);

// Which sides of a strip are wholly turned away from the eye: the faces' normal (and the walls'
// axis) at the middle, crossSection at p = 1/2, against the direction to the eye, with a
// margin that bounds how far they turn over the strip (the twist, the bending slopes and the
// tilt that the twist gives an off-axis face: |dphi| (1/2 + sectionRadius / L) +
// 1.25 (|du0| + |du1|); for the walls kWallCone more) and how far the direction to the eye
// turns over the strip's bounding sphere (radius `radius` around `centre`, in the space
// modelView maps from). Nothing left out when the ends are not rigid (the cubic's slopes grow
// beyond the pins) or nothing is certain.
FacesShown facesShown(const StripFrame<double>& f, const MeshExtent& e, const DeformOptions& kinematics,
                      const glm::mat4& modelView, bool perspective, const glm::dvec3& centre, double radius);
// Whether clip w comes from z_eye (a perspective projection; orthographic: w = 1).
inline bool perspectiveProjection(const glm::mat4& projection) { return projection[2][3] != 0; }
// The same for a rigid body at `pose`, whose sides keep their directions in the object frame
// (no margin for turning): `centre` its position in the space modelView maps from, `radius`
// its bounding sphere's.
FacesShown bodyFacesShown(const BodyPose& pose, const glm::mat4& modelView, bool perspective, const glm::dvec3& centre,
                          double radius);

}  // namespace stripview
