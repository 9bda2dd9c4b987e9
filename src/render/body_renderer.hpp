// Draws rigid bodies (rocker pins, pulley sheaves, meshes) with body.vert: per body 3 vec4
// uniforms (position, orientation, pick id), per vertex its undeformed mesh; shaded by
// strip.frag with the strips' lighting and colour maps, picked by pick.frag.
//
// How to use (a GL context current):
//   BodyRenderer r(caps);
//   uint32_t pin = r.addMesh(makeBodyMesh(pinType));  // once per body type
//   BodyDraw d{poses, meshOfBody};                    // per frame
//   d.firstPickId = plateCount;                       // body i picks as plateCount + i + 1
//   r.draw(d, BodyStyle{}, FieldStyle{}, view);
//
// Batching is the strips' (render/batching.hpp): batchSize() bodies per draw from
// GL_MAX_VERTEX_UNIFORM_VECTORS (uniform layout in shaders/body.vert); with instancing one mesh
// copy drawn batchSize() times, without it the mesh replicated once per slot (16-bit indices).
// A mesh of more than 65535 vertices is drawn in parts that each fit 16-bit indices
// (gl_pass.hpp: shortIndexParts); its bodies count once in DrawStats::bodies and culled.
// The GL state it sets and puts back is the strip renderer's (see there), with attribute
// locations 0, 1, 3, 4 (position, normal, slot, parity pixel). Bodies wholly outside the view
// are not sent (a sphere around each mesh). With a cut-away (BodyStyle::clip), the parts of a
// body wholly beyond the plane are not sent either (render/culling.hpp, keptPart): such a body
// is drawn on its own, in the index ranges it keeps; the picture is the same. Both are
// RendererOptions::frustumCulling. Where the pass culls back faces (opaque, not cut), the sides
// of a body wholly turned away from the eye (a pin's end, the walls facing +-j) are not sent
// (render/culling.hpp, bodyFacesShown; RendererOptions::faceCulling).
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "chain/chain.hpp"
#include "chain/mesh.hpp"
#include "render/batching.hpp"
#include "render/culling.hpp"
#include "render/strip_renderer.hpp"

namespace stripview {


enum class BodyPass { Shade, Pick, Parity };
enum class BodyParityOutput { Position, Normal };

struct BodyProgramVariant {
    BodyPass pass = BodyPass::Shade;
    bool fieldColors = false;  // Shade
    bool clip = false;         // Shade, Pick
    BodyParityOutput parity = BodyParityOutput::Position;
};

struct BodyUniforms {
    GLint modelView = -1, projection = -1, bodies = -1;
    GLint color = -1, lightDir = -1, material = -1, colorMap = -1, fieldRange = -1, clipPlane = -1;
};

class BodyRenderer {
public:
    explicit BodyRenderer(const GlCaps& caps, const RendererOptions& options = {});

    // Uploads a body mesh (object frame), of any size. Returns its id. An empty mesh (a mesh
    // body whose triangles are all degenerate) has an id and draws nothing.
    uint32_t addMesh(const Mesh& mesh);

    DrawStats draw(const BodyDraw& bodies, const BodyStyle& style, const FieldStyle& field, const ViewParams& view);
    // Colour-ID pass: body i drawn as the 24-bit colour firstPickId + i + 1.
    DrawStats drawPickIds(const BodyDraw& bodies, const BodyStyle& style, const ViewParams& view);

    int batchSize() const { return batching_.batchSize(); }
    bool instanced() const { return batching_.instanced(); }

    // Compiled and located on first use (public for the GL tests).
    struct ProgramEntry {
        Program program;
        BodyUniforms uniforms;
    };
    const ProgramEntry& program(const BodyProgramVariant& variant);

private:
    // One part of a body mesh (all of it, where it fits 16-bit indices).
    struct GpuMesh {
        uint32_t mesh = 0;        // the addMesh id it is a part of
        bool firstPart = true;    // counts the mesh's bodies in the stats
        BatchedMesh batch;  // vertices and index runs (render/batching.hpp); runs[0] every triangle
        float radius = 0;  // of the sphere about the body origin holding every vertex of the mesh
        std::vector<MeshPatch> patches;  // for a cut-away
    };
    // A body of a cut-away drawn alone: what it keeps of its mesh.
    struct PartBody {
        size_t body = 0;
        KeptPart kept;
    };
    // `cut`: the world clip plane of a cut-away, or null.
    // culls: the pass culls back faces (the sides wholly turned away may then be left out).
    DrawStats drawBatches(const BodyDraw& bodies, const BodyUniforms& u, const ViewParams& view,
                          const glm::dvec4* cut, bool culls);
    DrawStats drawMeshPart(const BodyDraw& bodies, const GpuMesh& g, const BodyUniforms& u, const ViewParams& view,
                       const glm::dvec4* cut, bool culls);
    void uploadPart(const Mesh& part, uint32_t mesh, bool first, float radius);
    DrawStats drawPacked(const GpuMesh& g, const BodyUniforms& u, int variant, size_t count);
    DrawStats drawParts(const BodyDraw& d, const GpuMesh& g, const BodyUniforms& u, const ViewParams& view,
                        const std::vector<PartBody>& parts);
    void setShading(const BodyUniforms& u, const BodyStyle& style, const FieldStyle& field, const ViewParams& view);
    void setClip(const BodyUniforms& u, const BodyStyle& style, const ViewParams& view);

    GlCaps caps_;  // a copy, so the renderer outlives the caps it was made from
    RendererOptions options_;
    GlStateCache stateCache_;
    Batching batching_;
    std::vector<GpuMesh> meshes_;  // the parts of every mesh, in addMesh order
    uint32_t meshCount_ = 0;
    std::map<unsigned, ProgramEntry> programs_;
    std::map<ColorMap, Texture> colorMaps_;
    std::vector<float> packed_[kFaceVariants];  // per draw: the rows of the bodies drawn whole, by FaceRuns variant
};

}  // namespace stripview
