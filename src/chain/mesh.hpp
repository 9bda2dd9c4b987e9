// A triangle mesh in a strip's object frame (axis along x, middle part -l/2..l/2), as the
// strip shader consumes it: the shader deforms positions and normals per vertex.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace stripview {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;    // unit, per vertex (faces with a crease get own vertices)
    std::vector<glm::vec2> texcoords;  // (p, v): axial coordinate p = x/l + 1/2, v across
    std::vector<uint32_t> indices;     // triangles, counter-clockwise seen from outside

    size_t vertexCount() const { return positions.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace stripview
