// The uniform-array layout of strip.vert: what one strip costs in uniform rows, how many
// strips fit a batch under GL_MAX_VERTEX_UNIFORM_VECTORS, and packing a strip's zoomed state
// into its 4 vec4 rows (layout documented in shaders/strip.vert and docs/rendering.md).
//
//   StripFrame<double> f = prepareStrip(state, l, zoom);   // zoom in double (core)
//   packStrip(f, sceneOrigin, plateIndex + 1, rows);        // 16 floats
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "chain/chain.hpp"
#include "core/strip.hpp"

namespace stripview {

constexpr int kRowsPerStrip = 4;
// Vertex-stage uniforms besides the strip array: u_modelView (4 rows), u_projection (4),
// u_mesh (1). The GL test sums the active uniforms to check this.
constexpr int kGlobalVertexUniformRows = 9;
constexpr int kFloatsPerStrip = kRowsPerStrip * 4;

// Largest batch the limit allows (at least 1), capped at `cap`.
int stripsPerBatch(int maxVertexUniformVectors, int cap = 1024);

// Writes the 16 floats of one strip. The midpoint is stored relative to `origin` (in
// double, before the cast) so float keeps its precision for chains far from the origin;
// pickId is the plate index + 1 (0 means none).
void packStrip(const StripFrame<double>& f, const glm::dvec3& origin, uint32_t pickId, float* out);

// The rigid bodies' layout (shaders/body.vert): 3 rows per body, u_modelView and u_projection.
constexpr int kRowsPerBody = 3;
constexpr int kGlobalBodyUniformRows = 8;
constexpr int kFloatsPerBody = kRowsPerBody * 4;
int bodiesPerBatch(int maxVertexUniformVectors, int cap = 1024);

// Writes the 12 floats of one body: position relative to `origin` (in double, then cast), its
// field, the orientation (x, y, z, w) and the pick id.
void packBody(const BodyPose& pose, const glm::dvec3& origin, uint32_t pickId, float* out);

}  // namespace stripview
