// The run as an animated glTF 2.0 binary (.glb) for general 3D tools and web pages (three.js,
// Blender, model viewers): every plate a node with its rigid motion, its deformation as morph
// targets, the field as vertex colour, the pins and sheaves nodes of their own.
//
// How to use:
//   GltfFrames frames;                          // the frames to write, each with every plate
//   frames.times = {...}; frames.states = {...}; frames.poses = {...};
//   GltfOptions o;                               // zoom, kinematics, field -> sRGB colour
//   o.color = [&](double f) { return sampleColorMap(map, float((f - lo) / (hi - lo))); };
//   uint64_t guess = estimateGlbBytes(info, plateMeshes, bodyMeshes, frames.times.size());
//   GltfStats s = writeGlb(info, plateMeshes, bodyMeshes, frames, o, put);
//   // s.maxDeviation: metres between what a glTF viewer draws and the CPU reference
//
// What the file holds (chain z up is turned to glTF's y up by the root node, "stripview"):
// * One mesh per plate type (plateMeshes[type], the strip's object frame), shared by its plates,
//   with kGltfMorphTargets morph targets: 14 of the shape (POSITION and NORMAL) and 15 of the
//   colour (COLOR_0). Each target defines all three attributes; the ones it does not move are
//   accessors without a buffer view (zeros, no bytes).
// * One node per plate: translation = chord midpoint M, rotation = the chord frame (tau, nu, n)
//   turned by the twist at the middle (phi0 + phi1) / 2, weights = the 29 below. Its local
//   shape is a function of the zoomed chord stretch L / l - 1, twist phi1 - phi0 and end slopes
//   du0, du1 alone; the shape targets are its second-order Taylor expansion at rest (central
//   differences of deformVertex), weighted by those four numbers, their squares and products.
// * The colour: piecewise linear along p between 5 nodes p = 0, 1/4, .., 1 (hat functions, one
//   target per node and channel) over a white base COLOR_0, weighted by the linear-light colour
//   of the field there minus 1 (a viewer that ignores colour targets shows white plates).
// * One node per body (pins, sheaves): its type's mesh (bodyMeshes[type]) at its pose, steel
//   grey. A plate whose state is not finite in a frame is scaled to 0 there.
// * One animation "run": per node translation, rotation (and scale where needed) and the
//   plates' weights, LINEAR, time 0 = the first frame written. The asset's extras hold the
//   source, zoom, field name and unit, and the run time of the first frame.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "chain/chain.hpp"
#include "chain/mesh.hpp"
#include "chain/results_file.hpp"
#include "core/strip.hpp"

namespace stripview {

constexpr int kGltfShapeTargets = 14;  // 4 parameters, their 4 squares and 6 products
constexpr int kGltfColorNodes = 5;     // along p
constexpr int kGltfMorphTargets = kGltfShapeTargets + 3 * kGltfColorNodes;

struct GltfFrames {
    std::vector<double> times;                    // s, increasing
    std::vector<std::vector<StripState>> states;  // per frame, every plate (unzoomed, the field shown)
    std::vector<std::vector<BodyPose>> poses;     // per frame, every body (or empty: no bodies)
};

struct GltfOptions {
    double zoom = 1;
    DeformOptions kinematics;
    std::function<glm::vec3(double field)> color;  // sRGB 0..1; empty: all white
    std::vector<uint8_t> bodiesShown;              // per body (empty: all)
    std::string source = "stripview", fieldName = "field", fieldUnit;
};

struct GltfStats {
    uint64_t bytes = 0;
    size_t frames = 0, plateNodes = 0, bodyNodes = 0;
    // Largest distance (m) over every vertex of every plate in every frame between the position
    // a glTF viewer computes from the file's floats and the CPU reference (deformPosition in
    // double, what the GPU parity tests hold the shader to), and the largest colour difference
    // (sRGB 0..1, per channel) against the colour of the vertex's own field value.
    double maxDeviation = 0, maxColorDeviation = 0;
};

// About what writeGlb will write (within a few per cent), before any work.
uint64_t estimateGlbBytes(const ChainInfo& info, const std::vector<Mesh>& plateMeshes,
                          const std::vector<Mesh>& bodyMeshes, size_t frames);

// Builds the whole file in memory and gives it to put in one piece. Throws
// std::invalid_argument when the frames or meshes do not match info, or no frame is given.
GltfStats writeGlb(const ChainInfo& info, const std::vector<Mesh>& plateMeshes, const std::vector<Mesh>& bodyMeshes,
                   const GltfFrames& frames, const GltfOptions& options, const PutBytes& put);

}  // namespace stripview
