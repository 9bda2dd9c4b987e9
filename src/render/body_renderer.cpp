#include "render/body_renderer.hpp"

#include <algorithm>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_pass.hpp"
#include "render/gl_state.hpp"
#include "render/packing.hpp"

namespace stripview {

namespace {

constexpr GLuint kPosition = 0, kNormal = 1, kSlot = 3, kParityPixel = 4;
constexpr int kAttributeCount = 5;  // locations 0..kParityPixel, saved and restored by each draw

unsigned variantKey(const BodyProgramVariant& v) {
    unsigned key = unsigned(v.pass);
    if (v.pass == BodyPass::Shade && v.fieldColors) key |= 1u << 2;
    if (v.pass != BodyPass::Parity && v.clip) key |= 1u << 3;
    if (v.pass == BodyPass::Parity) key |= unsigned(v.parity) << 4;
    return key;
}

Program linkVariant(const BodyProgramVariant& v, int batchSize) {
    std::vector<std::string> vs = {"BODIES_PER_BATCH " + std::to_string(batchSize)}, fs;
    const char* frag = "strip.frag";
    if (v.pass == BodyPass::Parity) {
        vs.push_back("BODY_PARITY");
        frag = "parity.frag";
        if (v.parity == BodyParityOutput::Normal) fs.push_back("PARITY_NORMAL");
    } else {
        if (v.pass == BodyPass::Pick) frag = "pick.frag";
        if (v.pass == BodyPass::Shade && v.fieldColors) fs.push_back("FIELD_COLORS");
        if (v.clip) fs.push_back("CLIP_PLANE");
    }
    return Program::link(withDefines(requireShader("body.vert"), vs), withDefines(requireShader(frag), fs),
                         {{"a_position", kPosition}, {"a_normal", kNormal}, {"a_slot", kSlot},
                          {"a_parityPixel", kParityPixel}});
}

BodyUniforms locateUniforms(const Program& p) {
    BodyUniforms u;
    u.modelView = p.uniformLocation("u_modelView");
    u.projection = p.uniformLocation("u_projection");
    u.bodies = p.uniformLocation("u_bodies");
    u.color = p.uniformLocation("u_color");
    u.lightDir = p.uniformLocation("u_lightDir");
    u.material = p.uniformLocation("u_material");
    u.colorMap = p.uniformLocation("u_colorMap");
    u.fieldRange = p.uniformLocation("u_fieldRange");
    u.clipPlane = p.uniformLocation("u_clipPlane");
    return u;
}

}  // namespace

BodyRenderer::BodyRenderer(const GlCaps& caps, const RendererOptions& options)
    : caps_(caps),
      options_(options),
      stateCache_(options.ownsContext),
      batching_(caps, options.forceReplicated, bodiesPerBatch(caps.maxVertexUniformVectors, options.maxStripsPerBatch)) {}

uint32_t BodyRenderer::addMesh(const Mesh& mesh) {
    if (mesh.vertexCount() == 0 || mesh.indices.empty()) return meshCount_++;  // all degenerate: nothing to draw
    float radius = 0;
    for (const glm::vec3& p : mesh.positions) radius = std::max(radius, glm::length(p));
    GlBufferBackup saved;
    bool first = true;
    for (const Mesh& part : shortIndexParts(mesh)) {
        uploadPart(part, meshCount_, first, radius);
        first = false;
    }
    debugCheckGl("upload body mesh");
    return meshCount_++;
}

void BodyRenderer::uploadPart(const Mesh& mesh, uint32_t id, bool first, float radius) {
    GpuMesh g;
    g.mesh = id;
    g.firstPart = first;
    g.radius = radius;
    g.patches = meshPatches(mesh);
    g.batch = batching_.upload(mesh.vertexCount(), 6, [&](size_t i, std::vector<float>& out) {
        const glm::vec3 &p = mesh.positions[i], &n = mesh.normals[i];
        out.insert(out.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    });
    g.batch.runs = uploadFaceRuns(mesh, g.batch.copies);
    meshes_.push_back(std::move(g));
}

const BodyRenderer::ProgramEntry& BodyRenderer::program(const BodyProgramVariant& v) {
    const unsigned key = variantKey(v);
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second;
    ProgramEntry e;
    e.program = linkVariant(v, batchSize());
    e.uniforms = locateUniforms(e.program);
    return programs_.emplace(key, std::move(e)).first->second;
}

void BodyRenderer::setClip(const BodyUniforms& u, const BodyStyle& style, const ViewParams& view) {
    if (!style.clip) return;
    // World plane -> relative to the origin -> eye space: planes map by the inverse transpose.
    const glm::dvec3 n(style.clipPlane);
    const glm::dvec4 relative(n, style.clipPlane.w + glm::dot(n, view.origin));
    const glm::dvec4 eye = glm::transpose(glm::inverse(glm::dmat4(view.modelView))) * relative;
    glUniform4f(u.clipPlane, float(eye.x), float(eye.y), float(eye.z), float(eye.w));
}

void BodyRenderer::setShading(const BodyUniforms& u, const BodyStyle& style, const FieldStyle& field,
                              const ViewParams& view) {
    glUniformMatrix4fv(u.modelView, 1, GL_FALSE, glm::value_ptr(view.modelView));
    glUniformMatrix4fv(u.projection, 1, GL_FALSE, glm::value_ptr(view.projection));
    glUniform4fv(u.color, 1, glm::value_ptr(style.color));
    glUniform3fv(u.lightDir, 1, glm::value_ptr(glm::normalize(view.lightDirEye)));
    glUniform4fv(u.material, 1, glm::value_ptr(style.material));
    setClip(u, style, view);
    if (!style.fieldColors) return;
    glActiveTexture(GL_TEXTURE0);  // the one unit the draw's state backup restores
    auto it = colorMaps_.find(field.map);
    if (it == colorMaps_.end()) it = colorMaps_.emplace(field.map, colorMapTexture(field.map)).first;
    it->second.bind();
    glUniform1i(u.colorMap, 0);
    const double span = field.max - field.min;
    glUniform2f(u.fieldRange, float(field.min), float(span != 0 ? 1.0 / span : 0.0));
}

DrawStats BodyRenderer::draw(const BodyDraw& bodies, const BodyStyle& style, const FieldStyle& field,
                             const ViewParams& view) {
    DrawStats s;
    {
        GlStateBackup saved(stateCache_, kAttributeCount, caps_.vertexAttribDivisor);
        const ProgramEntry& p = program({BodyPass::Shade, style.fieldColors, style.clip});
        p.program.use();
        setShading(p.uniforms, style, field, view);
        setPassState(style.color.a < 1.0f, style.cullBackFaces && !style.clip);
        // Translucent bodies keep their order (blending), a cut one shows its inside.
        const bool culls = style.cullBackFaces && !style.clip && style.color.a >= 1.0f;
        s = drawBatches(bodies, p.uniforms, view, style.clip ? &style.clipPlane : nullptr, culls);
    }
    debugCheckGl("draw bodies");
    return s;
}

DrawStats BodyRenderer::drawPickIds(const BodyDraw& bodies, const BodyStyle& style, const ViewParams& view) {
    DrawStats s;
    {
        GlStateBackup saved(stateCache_, kAttributeCount, caps_.vertexAttribDivisor);
        const ProgramEntry& p = program({BodyPass::Pick, false, style.clip});
        p.program.use();
        glUniformMatrix4fv(p.uniforms.modelView, 1, GL_FALSE, glm::value_ptr(view.modelView));
        glUniformMatrix4fv(p.uniforms.projection, 1, GL_FALSE, glm::value_ptr(view.projection));
        setClip(p.uniforms, style, view);
        setPassState(false, style.cullBackFaces && !style.clip);  // ids are never blended
        s = drawBatches(bodies, p.uniforms, view, style.clip ? &style.clipPlane : nullptr,
                        style.cullBackFaces && !style.clip);
    }
    debugCheckGl("draw body pick ids");
    return s;
}

DrawStats BodyRenderer::drawBatches(const BodyDraw& d, const BodyUniforms& u, const ViewParams& view,
                                    const glm::dvec4* cut, bool culls) {
    if (d.meshOfBody.size() != d.poses.size())
        throw std::invalid_argument("BodyDraw: meshOfBody and poses differ in size");
    if (!d.visible.empty() && d.visible.size() != d.poses.size())
        throw std::invalid_argument("BodyDraw: visible and poses differ in size");
    DrawStats stats;
    for (const GpuMesh& g : meshes_) {
        DrawStats part = drawMeshPart(d, g, u, view, cut, culls);
        if (!g.firstPart) part.bodies = part.culled = 0;  // counted with the mesh's first part
        stats.add(part);
    }
    return stats;
}

// The bodies of g's mesh, drawn with part g of it.
DrawStats BodyRenderer::drawMeshPart(const BodyDraw& d, const GpuMesh& g, const BodyUniforms& u, const ViewParams& view,
                                 const glm::dvec4* cut, bool culls) {
    DrawStats stats;
    const Frustum frustum = frustumOf(view.projection, view.modelView);
    const bool perspective = perspectiveProjection(view.projection);
    std::vector<PartBody> parts;
    size_t count[kFaceVariants] = {}, total = 0;  // bodies packed, per FaceRuns variant
    for (size_t i = 0; i < d.poses.size(); ++i) {
        if (d.meshOfBody[i] != g.mesh || (!d.visible.empty() && !d.visible[i])) continue;
        const glm::vec3 centre(d.poses[i].position - view.origin);
        if (options_.frustumCulling && sphereOutside(frustum, centre, g.radius * 1.001f)) {
            ++stats.culled;
            continue;
        }
        if (cut && options_.frustumCulling) {
            KeptPart kept = keptPart(g.patches, d.poses[i], *cut);
            if (kept.ranges.empty()) {
                ++stats.culled;  // wholly cut away
                continue;
            }
            if (kept.ranges.size() > 1 || kept.ranges[0].count < g.batch.runs.indexCount[0]) {
                parts.push_back({i, std::move(kept)});
                continue;
            }
        }
        const int v = culls && options_.faceCulling
                          ? g.batch.runs.variant(bodyFacesShown(d.poses[i], view.modelView, perspective,
                                                          d.poses[i].position - view.origin, g.radius))
                          : 0;
        std::vector<float>& to = packed_[v];
        to.resize((count[v] + 1) * kFloatsPerBody);
        packBody(d.poses[i], view.origin, uint32_t(d.firstPickId + i + 1), &to[count[v]++ * kFloatsPerBody]);
        ++total;
    }
    if (total == 0 && parts.empty()) return stats;
    batching_.bind(g.batch, {{kPosition, 3}, {kNormal, 3}}, kSlot);
    for (int v = 0; v < kFaceVariants; ++v)
        if (count[v] > 0) stats.add(drawPacked(g, u, v, count[v]));
    g.batch.runs.indices[0].bind(GL_ELEMENT_ARRAY_BUFFER);
    stats.add(drawParts(d, g, u, view, parts));
    return stats;
}

// The `count` bodies in packed_[variant], whole but for the sides it leaves out, in batches.
DrawStats BodyRenderer::drawPacked(const GpuMesh& g, const BodyUniforms& u, int variant, size_t count) {
    const BatchCounts c = batching_.draw(g.batch, variant, {u.bodies, kRowsPerBody}, packed_[variant].data(), count);
    DrawStats stats;
    stats.drawCalls = c.drawCalls;
    stats.bodies = c.items;
    if (variant != 0) stats.oneSided = c.items;
    stats.vertices = c.vertices;
    stats.bytesUploaded = c.bytes;
    return stats;
}

// Each body in slot 0, its kept ranges of the first copy's indices (slot 0 in both layouts).
DrawStats BodyRenderer::drawParts(const BodyDraw& d, const GpuMesh& g, const BodyUniforms& u,
                                  const ViewParams& view, const std::vector<PartBody>& parts) {
    DrawStats stats;
    float packed[kFloatsPerBody];
    for (const PartBody& part : parts) {
        packBody(d.poses[part.body], view.origin, uint32_t(d.firstPickId + part.body + 1), packed);
        glUniform4fv(u.bodies, kRowsPerBody, packed);
        for (const IndexRange& r : part.kept.ranges) {
            const void* offset = reinterpret_cast<const void*>(uintptr_t(r.first) * sizeof(uint16_t));
            glDrawElements(GL_TRIANGLES, GLsizei(r.count), GL_UNSIGNED_SHORT, offset);
            stats.drawCalls += 1;
        }
        stats.bodies += 1;
        stats.vertices += std::min(part.kept.vertices, g.batch.vertexCount);
        stats.bytesUploaded += kFloatsPerBody * sizeof(float);
    }
    return stats;
}

}  // namespace stripview
