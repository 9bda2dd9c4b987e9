// A prepared frame: every strip's zoom + chord frame (prepareStrip), the radius of a sphere
// round its deformed mesh and whether it is drawn, computed once per time and zoom and then
// read by everything that needs them: the camera fit, culling, the level of detail, packing,
// the CPU deform path, picking and tracking. GL-free (plain arithmetic over core/strip.hpp).
//
// How to use:
//   std::vector<MeshExtent> extents = {meshExtent(mesh, l), ...};   // once per mesh (render/culling.hpp)
//   PreparedStrips p = prepareStrips(states, meshOfStrip, visible, extents, zoom, kinematics);
//   if (p.valid[i]) use(p.frames[i], p.radius[i]);   // == prepareStrip(states[i], l, zoom)
//   p.matches(states.size(), zoom, kinematics);       // made for this many strips at this zoom
#pragma once

#include <cstdint>
#include <vector>

#include "core/strip.hpp"

namespace stripview {

// What of a strip's mesh the bound needs, in its undeformed object frame (x along the strip).
// render/culling.hpp meshExtent measures a mesh.
struct MeshExtent {
    double l = 1;
    double overhang = 0;       // largest |x| beyond the pins: max(|x|) - l/2, >= 0
    double sectionRadius = 0;  // largest distance of a vertex from the x axis
    double hermite = 0;        // max |H1(p)|, |H3(p)| over the mesh's p range (the ends included)
};

// Every deformed vertex of the strip lies within this distance of f.M (spec sections 1, 5, 8:
// analytic and conservative, no vertex deformed).
double stripBoundRadius(const StripFrame<double>& f, const MeshExtent& e, const DeformOptions& kinematics);

struct PreparedStrips {
    std::vector<StripFrame<double>> frames;  // prepareStrip(states[i], l of its mesh, zoom); zero where !valid
    std::vector<double> radius;              // stripBoundRadius of frames[i]; 0 where !valid
    std::vector<uint8_t> valid;              // drawn in this frame (the draw's visible; all when it has none)
    double zoom = 1;
    bool rigidEnds = true;                   // the radius's kinematics (the one option it depends on)
    // Made for `count` strips at this zoom with this kinematics' bound.
    bool matches(size_t count, double zoom, const DeformOptions& kinematics) const {
        return frames.size() == count && this->zoom == zoom && rigidEnds == kinematics.rigidEnds;
    }
};

// states[i] with the extent (and so l) extents[meshOfStrip[i]]; visible: empty (all) or one
// per state. Throws std::invalid_argument when the sizes differ or a strip names no extent.
// The strips not visible are not prepared.
PreparedStrips prepareStrips(const std::vector<StripState>& states, const std::vector<uint32_t>& meshOfStrip,
                             const std::vector<uint8_t>& visible, const std::vector<MeshExtent>& extents,
                             double zoom, const DeformOptions& kinematics);
// The same into `out`, reusing its storage (a frame after frame).
void prepareStrips(PreparedStrips& out, const std::vector<StripState>& states, const std::vector<uint32_t>& meshOfStrip,
                   const std::vector<uint8_t>& visible, const std::vector<MeshExtent>& extents, double zoom,
                   const DeformOptions& kinematics);

// Strip i of `p` alone (a one-strip draw of it), nothing computed again.
PreparedStrips preparedStrip(const PreparedStrips& p, size_t i);
// Strips `which` of `p`, in that order (a draw of a few of them: the highlighted selection).
// Throws std::out_of_range for an index past p's strips.
PreparedStrips preparedSubset(const PreparedStrips& p, const std::vector<size_t>& which);

}  // namespace stripview
