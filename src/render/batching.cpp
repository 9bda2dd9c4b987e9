#include "render/batching.hpp"

#include <algorithm>
#include <stdexcept>

namespace stripview {

Batching::Batching(const GlCaps& caps, bool forceReplicated, int batchSize)
    : divisor_(caps.vertexAttribDivisor),
      drawInstanced_(caps.drawElementsInstanced),
      instanced_(caps.instancing && !forceReplicated),
      batchSize_(std::max(1, batchSize)) {}

BatchedMesh Batching::upload(size_t vertexCount, int floatsPerVertex,
                             const std::function<void(size_t, std::vector<float>&)>& write) {
    if (vertexCount == 0 || vertexCount > kMaxShortIndexVertices)
        throw std::invalid_argument("batched mesh: 1 to 65535 vertices, got " + std::to_string(vertexCount));
    BatchedMesh m;
    m.vertexCount = vertexCount;
    m.floatsPerVertex = floatsPerVertex;
    m.copies = instanced_ ? 1 : int(std::min<size_t>(size_t(batchSize_), kMaxShortIndexVertices / vertexCount));
    std::vector<float> vertices;
    vertices.reserve(size_t(m.copies) * vertexCount * size_t(floatsPerVertex + (instanced_ ? 0 : 1)));
    for (int c = 0; c < m.copies; ++c)
        for (size_t i = 0; i < vertexCount; ++i) {
            write(i, vertices);
            if (!instanced_) vertices.push_back(float(c));
        }
    m.vertices = Buffer::create();
    m.vertices.upload(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(float), GL_STATIC_DRAW);
    if (instanced_ && !slots_) {
        std::vector<float> slots(static_cast<size_t>(batchSize_));
        for (int i = 0; i < batchSize_; ++i) slots[size_t(i)] = float(i);
        slots_ = Buffer::create();
        slots_.upload(GL_ARRAY_BUFFER, slots.data(), slots.size() * sizeof(float), GL_STATIC_DRAW);
    }
    return m;
}

void Batching::bind(const BatchedMesh& m, std::initializer_list<BatchAttribute> attributes, GLuint slot) const {
    const int floats = m.floatsPerVertex + (instanced_ ? 0 : 1);
    const GLsizei stride = GLsizei(floats * sizeof(float));
    m.vertices.bind(GL_ARRAY_BUFFER);
    size_t offset = 0;
    for (const BatchAttribute& a : attributes) {
        setAttribute(a.location, a.components, stride, offset);
        offset += size_t(a.components);
    }
    if (instanced_) {
        slots_.bind(GL_ARRAY_BUFFER);
        setAttribute(slot, 1, sizeof(float), 0);
    } else {
        setAttribute(slot, 1, stride, size_t(m.floatsPerVertex));
    }
    if (divisor_) {
        for (const BatchAttribute& a : attributes) divisor_(a.location, 0);
        divisor_(slot, instanced_ ? 1 : 0);
    }
}

BatchCounts Batching::draw(const BatchedMesh& m, int variant, BatchUniform uniform, const float* rows, size_t count,
                           size_t maxPerDraw, const std::function<void(size_t)>& before) const {
    BatchCounts c;
    m.runs.indices[variant].bind(GL_ELEMENT_ARRAY_BUFFER);
    const GLsizei indices = GLsizei(m.runs.indexCount[variant]);
    const size_t per = std::max<size_t>(1, std::min(perDraw(m), maxPerDraw));
    const size_t floatsPerItem = size_t(uniform.rowsPerItem) * 4;
    for (size_t start = 0; start < count; start += per) {
        const size_t n = std::min(per, count - start);
        if (before) before(n);
        glUniform4fv(uniform.location, GLsizei(n * size_t(uniform.rowsPerItem)), rows + start * floatsPerItem);
        if (instanced_)
            drawInstanced_(GL_TRIANGLES, indices, GL_UNSIGNED_SHORT, nullptr, GLsizei(n));
        else
            glDrawElements(GL_TRIANGLES, GLsizei(indices * GLsizei(n)), GL_UNSIGNED_SHORT, nullptr);
        c.drawCalls += 1;
        c.items += n;
        c.vertices += m.runs.vertexCount[variant] * n;
        c.bytes += n * floatsPerItem * sizeof(float);
    }
    return c;
}

}  // namespace stripview
