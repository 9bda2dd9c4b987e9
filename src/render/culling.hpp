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

}  // namespace stripview
