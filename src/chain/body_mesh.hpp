// Meshes of the rigid bodies (chain.hpp: BodyType) in their object frames, for the rigid
// renderer (render/body_renderer.hpp), picking and export.
//
//   Mesh pin    = makeBodyMesh(pinType);          // the outline extruded along z
//   Mesh sheave = makeBodyMesh(sheaveType, {64});  // 64 segments around the axis
//
// Every mesh is closed, counter-clockwise seen from outside, with unit normals: per face where
// there is a crease, shared where a surface is smooth (a pin outline turning by less than
// kSmoothTurn between edges, around a sheave). The sheave (axis z; see chain.hpp): the working
// cone from innerRadius at z = 0 to outerRadius at z = -(outer - inner) tan(coneHalfAngle), a
// rim of 0.06 outerRadius down to the flat back, and, inside innerRadius, a flat ring at z = 0
// and the hub (the shaft) from z = 0 to hubLength. A Mesh body is its triangles with face normals
// (the degenerate ones left out; where all are, the first, which covers no pixel: a valid type's
// mesh is never empty).
#pragma once

#include "chain/chain.hpp"
#include "chain/mesh.hpp"

namespace stripview {

struct BodyMeshOptions {
    int segmentsAround = 96;  // of a sheave's circles, >= 8
};

// Radians: a pin outline's corners that turn by less are smooth (shared normals).
constexpr double kSmoothTurn = 0.6;
// Sheave rim height as a share of the outer radius (the back is flat below it).
constexpr double kSheaveRimShare = 0.06;

// The mesh of a valid body type (validateBodyType, chain/results_file.hpp, checks one; every
// source's ChainInfo passes validateChainInfo before it is drawn). Throws
// std::invalid_argument for segmentsAround < 8 or an unknown kind.
Mesh makeBodyMesh(const BodyType& type, const BodyMeshOptions& options = {});

// Where a point of the body's object frame is at `pose` (turned, then moved): the CPU
// reference of shaders/body.vert.
inline glm::dvec3 placePoint(const BodyPose& pose, const glm::dvec3& p) {
    return pose.position + pose.orientation * p;
}

}  // namespace stripview
