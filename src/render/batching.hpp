// The batching under the strip and the rigid-body renderers: up to batchSize() items (strips,
// bodies) per draw call, each item a run of vec4 rows in the program's uniform array (the
// layouts in shaders/strip.vert and shaders/body.vert), the item's slot in that array read
// from the vertex attribute a_slot. With instancing one copy of a mesh is drawn batchSize()
// times and the slot is a per-instance attribute; without it the mesh is replicated once per
// slot with the slot in every vertex, so one glDrawElements draws `copies` items (16-bit
// indices: copies x vertices <= 65535).
//
// How to use (a GL context current; the caller's GlBufferBackup and attribute backup around):
//   Batching batching(caps, options.forceReplicated, stripsPerBatch(caps.maxVertexUniformVectors));
//   BatchedMesh m = batching.upload(mesh.vertexCount(), 8, [&](size_t i, std::vector<float>& out) {...});
//   m.runs = uploadFaceRuns(mesh, m.copies);             // index buffers of `copies` copies
//   batching.bind(m, {{kPosition, 3}, {kNormal, 3}, {kTexcoord, 2}}, kSlot);
//   BatchCounts c = batching.draw(m, variant, {u.strips, kRowsPerStrip}, rows, count);
#pragma once

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <vector>

#include "render/gl_caps.hpp"
#include "render/gl_objects.hpp"
#include "render/gl_pass.hpp"

namespace stripview {

// A mesh in the batched layout: its vertices (replicated `copies` times, each vertex followed
// by its copy's slot, when not instanced) and its index runs (the caller's uploadFaceRuns).
struct BatchedMesh {
    size_t vertexCount = 0;   // of one copy
    int copies = 1;           // items one draw call of the replicated layout holds
    int floatsPerVertex = 0;  // the caller's, without the slot
    Buffer vertices;
    FaceRuns runs;
};

// A vertex attribute of the caller's, consecutive floats in each vertex.
struct BatchAttribute {
    GLuint location;
    int components;
};

// The uniform array the items' rows go to.
struct BatchUniform {
    GLint location = -1;
    int rowsPerItem = 0;  // vec4 rows
};

// What a draw sent (the renderers add it to their DrawStats).
struct BatchCounts {
    int drawCalls = 0;
    size_t items = 0;
    size_t vertices = 0;  // processed by the vertex stage
    size_t bytes = 0;     // uniform bytes uploaded
};

class Batching {
public:
    // batchSize: items per draw call at the most (packing.hpp stripsPerBatch, bodiesPerBatch).
    Batching(const GlCaps& caps, bool forceReplicated, int batchSize);

    bool instanced() const { return instanced_; }
    int batchSize() const { return batchSize_; }
    // The items one draw of mesh m takes at the most.
    size_t perDraw(const BatchedMesh& m) const { return instanced_ ? size_t(batchSize_) : size_t(m.copies); }

    // Uploads a mesh of `vertexCount` vertices whose vertex i `write` appends
    // (`floatsPerVertex` floats). vertexCount must fit 16-bit indices.
    BatchedMesh upload(size_t vertexCount, int floatsPerVertex,
                       const std::function<void(size_t, std::vector<float>&)>& write);

    // Binds m's vertices to `attributes` (in vertex order) and the slot to location `slot`,
    // with their divisors (set every time: the host may have left its own there).
    void bind(const BatchedMesh& m, std::initializer_list<BatchAttribute> attributes, GLuint slot) const;

    // Draws `count` items of the bound mesh m, their rows from `rows`, with index run
    // `variant`, perDraw(m) at a time (at most maxPerDraw); before(n) runs before each draw of
    // n items (RendererOptions::flushEveryStrips).
    BatchCounts draw(const BatchedMesh& m, int variant, BatchUniform uniform, const float* rows, size_t count,
                     size_t maxPerDraw = size_t(-1), const std::function<void(size_t)>& before = {}) const;

private:
    GlVertexAttribDivisorFn divisor_ = nullptr;
    GlDrawElementsInstancedFn drawInstanced_ = nullptr;
    bool instanced_ = false;
    int batchSize_ = 1;
    Buffer slots_;  // instanced: the slot of each instance, 0 .. batchSize - 1, for every mesh
};

}  // namespace stripview
