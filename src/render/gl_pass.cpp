#include "render/gl_pass.hpp"

#include <cstdint>
#include <unordered_set>

#include "shaders/embedded_shaders.hpp"

namespace stripview {

const char* requireShader(const char* name) {
    const char* s = shaders::shaderSource(name);
    if (!s) throw GlError(std::string("embedded shader not found: ") + name);
    return s;
}

namespace {

// Back faces culled, counter-clockwise front faces (the meshes' winding).
void cullBackFaces(bool on) {
    if (!on) {
        glDisable(GL_CULL_FACE);
        return;
    }
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
}

}  // namespace

void setPassState(bool translucent, bool cull) {
    glEnable(GL_DEPTH_TEST);
    if (!translucent) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
        glDisable(GL_POLYGON_OFFSET_FILL);
        cullBackFaces(cull);
        return;
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);  // translucent overlays must not hide what is drawn after them
    // An overlay often coincides with the opaque strip (rigid ends, the rest shape under a
    // pure compression): pull it towards the eye so it wins the depth test everywhere rather
    // than z-fighting in a speckle.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -1.0f);
    glDepthFunc(GL_LEQUAL);
    cullBackFaces(true);  // only the near side of a closed translucent body, or it is tinted twice
}

void setAttribute(GLuint location, int components, GLsizei stride, size_t offsetFloats) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetFloats * sizeof(float)));
}

void setDivisors(GlVertexAttribDivisorFn divisor, std::initializer_list<GLuint> locations, GLuint slot,
                 GLuint slotDivisor) {
    if (!divisor) return;
    for (GLuint a : locations) divisor(a, a == slot ? slotDivisor : 0);
}

Texture colorMapTexture(ColorMap map) {
    Texture t = Texture::create();
    t.bind();
    const auto table = colorMapTable(map);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, table.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

std::vector<uint16_t> replicatedIndices(const std::vector<uint32_t>& indices, size_t vertexCount, int copies) {
    std::vector<uint16_t> idx;
    idx.reserve(indices.size() * size_t(copies));
    for (int c = 0; c < copies; ++c)
        for (uint32_t i : indices) idx.push_back(uint16_t(i + size_t(c) * vertexCount));
    return idx;
}

std::vector<Mesh> shortIndexParts(const Mesh& mesh, size_t maxVertices) {
    if (mesh.vertexCount() <= maxVertices) return {mesh};
    constexpr uint32_t kNone = UINT32_MAX;
    std::vector<Mesh> parts(1);
    std::vector<uint32_t> local(mesh.vertexCount(), kNone), used;  // the current part's numbers
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        size_t fresh = 0;
        for (size_t k = t; k < t + 3; ++k) fresh += local[mesh.indices[k]] == kNone;
        if (parts.back().vertexCount() + fresh > maxVertices) {
            for (uint32_t v : used) local[v] = kNone;
            used.clear();
            parts.emplace_back();
        }
        Mesh& part = parts.back();
        for (size_t k = t; k < t + 3; ++k) {
            const uint32_t v = mesh.indices[k];
            if (local[v] == kNone) {
                local[v] = uint32_t(part.vertexCount());
                used.push_back(v);
                part.positions.push_back(mesh.positions[v]);
                part.normals.push_back(mesh.normals[v]);
                if (!mesh.texcoords.empty())  // what appendVertex reads: 0 past the end
                    part.texcoords.push_back(v < mesh.texcoords.size() ? mesh.texcoords[v] : glm::vec2(0));
            }
            part.indices.push_back(local[v]);
        }
    }
    return parts;
}

FaceRuns uploadFaceRuns(const Mesh& mesh, int copies) {
    FaceRuns r;
    const FaceSplit split = splitFaces(mesh);
    r.faceSides = !split.groups[kPlusZ].empty() && !split.groups[kMinusZ].empty();
    r.wallSides = !split.groups[kPlusY].empty() && !split.groups[kMinusY].empty();
    for (uint8_t z = 0; z < (r.faceSides ? 3 : 1); ++z)
        for (uint8_t y = 0; y < (r.wallSides ? 3 : 1); ++y) {
            const FacesShown shown{z, y};
            const int v = shown.variant();
            // Every triangle in the mesh's own order (index ranges of it stay valid: keptPart).
            const std::vector<uint32_t> run = v == 0 ? mesh.indices : shownIndices(split, shown);
            r.indexCount[v] = run.size();
            r.vertexCount[v] = std::unordered_set<uint32_t>(run.begin(), run.end()).size();
            const std::vector<uint16_t> idx = replicatedIndices(run, mesh.vertexCount(), copies);
            r.indices[v] = Buffer::create();
            r.indices[v].upload(GL_ELEMENT_ARRAY_BUFFER, idx.data(), idx.size() * sizeof(uint16_t), GL_STATIC_DRAW);
        }
    return r;
}

int FaceRuns::variant(FacesShown shown) const {
    if (!faceSides) shown.z = 0;
    if (!wallSides) shown.y = 0;
    return shown.variant();
}

}  // namespace stripview
