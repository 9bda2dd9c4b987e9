// View-frustum culling of strips: a sphere around every vertex a strip's deformed mesh can
// reach, from the numbers the packing pass already has (the zoomed chord length, the slopes)
// and a few per mesh, tested against the six planes of the view. No vertex is deformed for
// it: the bound is analytic (spec sections 1, 5, 8), and conservative, so a culled strip
// would not have put one pixel on the screen.
//
//   const MeshExtent e = meshExtent(mesh, l);                  // once per mesh
//   const Frustum fr = frustumOf(view.projection, view.modelView);   // once per draw
//   const StripFrame<double> f = prepareStrip(state, l, zoom); // the packing pass's own
//   if (sphereOutside(fr, glm::vec3(f.M - origin), stripBoundRadius(f, e, kinematics))) skip;
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "chain/chain.hpp"
#include "chain/mesh.hpp"
#include "core/strip.hpp"

namespace stripview {

// What of a mesh the bound needs, in its undeformed object frame (x along the strip).
struct MeshExtent {
    double l = 1;
    double overhang = 0;       // largest |x| beyond the pins: max(|x|) - l/2, >= 0
    double sectionRadius = 0;  // largest distance of a vertex from the x axis
    double hermite = 0;        // max |H1(p)|, |H3(p)| over the mesh's p range (the ends included)
};
MeshExtent meshExtent(const Mesh& mesh, double l);

// Every deformed vertex of the strip lies within this distance of f.M.
double stripBoundRadius(const StripFrame<double>& f, const MeshExtent& e, const DeformOptions& kinematics);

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

// Back-face culling before the draw: a strip mesh's flat faces (its triangles in planes
// z = const of the object frame, facing +k or -k: a plate's two sides) where one of them is
// wholly turned away from the eye. A pass that culls back faces would drop every triangle of
// it anyway, so the picture is the same without it, and the rasterizer is spared its vertices
// and triangles (a plate's level of 104 triangles loses 26; SwiftShader takes 128 a batch).
//
//   const FaceSplit split = splitFaces(mesh);                       // once per mesh
//   const FacesShown s = facesShown(f, e, kinematics, modelView, perspective, f.M - origin, r);
//   // draw split.indices[split.front ..] (PlusZHidden), [0 .. size - split.back) (MinusZHidden)
struct FaceSplit {
    std::vector<uint32_t> indices;  // the mesh's triangles: the +k face first, the -k face last
    uint32_t plusZ = 0, minusZ = 0; // how many indices the two runs hold (0: no such face)
};
FaceSplit splitFaces(const Mesh& mesh);

enum class FacesShown : uint8_t { Both, PlusZHidden, MinusZHidden };

// Whether the +k or the -k face of a strip is wholly turned away from the eye: the faces'
// normal at the middle (crossSection at p = 1/2) against the direction to the eye, with a
// margin that bounds how far the normal turns over the strip (the twist, the bending slopes
// and the tilt that the twist gives an off-axis face: |dphi| (1/2 + sectionRadius / L) +
// 1.25 (|du0| + |du1|)) and how far the direction to the eye turns over the strip's bounding
// sphere (radius `radius` around `centre`, in the space modelView maps from). Both when the
// ends are not rigid (the cubic's slopes grow beyond the pins) or nothing is certain.
FacesShown facesShown(const StripFrame<double>& f, const MeshExtent& e, const DeformOptions& kinematics,
                      const glm::mat4& modelView, bool perspective, const glm::dvec3& centre, double radius);

}  // namespace stripview
