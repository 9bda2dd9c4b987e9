#include "render/strip_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <initializer_list>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_pass.hpp"
#include "render/gl_state.hpp"
#include "render/lod.hpp"
#include "render/packing.hpp"

namespace stripview {

namespace {

constexpr GLuint kPosition = 0, kNormal = 1, kTexcoord = 2, kSlot = 3, kParityPixel = 4;
constexpr GLuint kFieldPick = 3;  // passthrough.vert
constexpr int kAttributeCount = 5;  // locations 0..kParityPixel, saved and restored by each draw
constexpr int kMaxLevels = 16;  // of detail, per mesh
constexpr int kCpuFloats = 10;  // CPU path vertex: position 3, normal 3, field + pick id 2, texcoord 2

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

// Per vertex of the GPU path: position, normal, texcoord (+ slot when replicated: batching.hpp).
constexpr int kGpuFloats = 8;
void appendVertex(std::vector<float>& out, const Mesh& m, size_t i) {
    const glm::vec3& p = m.positions[i];
    const glm::vec3& n = m.normals[i];
    const glm::vec2 t = i < m.texcoords.size() ? m.texcoords[i] : glm::vec2(0);
    out.insert(out.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y});
}

void setPassState(const LayerStyle& layer) { stripview::setPassState(layer.color.a < 1.0f, layer.cullBackFaces); }

// A number per distinct program: the fields that select no #define (the CPU path's kinematics,
// the field flag outside Shade, the parity output outside Parity) are left out, so variants
// that compile to the same program share it.
unsigned variantKey(const ProgramVariant& v) {
    const bool cpu = v.path == DeformPath::Cpu;
    unsigned key = unsigned(v.pass) | (cpu ? 1u : 0u) << 2;
    if (!cpu)
        key |= (v.kinematics.mode == KinematicsMode::Simplified ? 1u : 0u) << 3 |
               (v.kinematics.rigidEnds ? 0u : 1u) << 4 | (v.kinematics.normal == NormalMode::Rotated ? 1u : 0u) << 5;
    if (v.pass == ShaderPass::Shade && v.fieldColors) key |= 1u << 6;
    if (v.pass == ShaderPass::Parity) key |= unsigned(v.parity) << 7;
    return key;
}

std::vector<std::string> vertexDefines(const ProgramVariant& v, int batchSize) {
    std::vector<std::string> vs = {"STRIPS_PER_BATCH " + std::to_string(batchSize)};
    if (v.kinematics.mode == KinematicsMode::Simplified) vs.push_back("STRIP_SIMPLIFIED");
    if (!v.kinematics.rigidEnds) vs.push_back("STRIP_NO_RIGID_ENDS");
    if (v.kinematics.normal == NormalMode::Rotated) vs.push_back("STRIP_ROTATED_NORMAL");
    if (v.pass == ShaderPass::Parity) vs.push_back("STRIP_PARITY");
    return vs;
}

std::vector<std::string> fragmentDefines(const ProgramVariant& v) {
    if (v.pass == ShaderPass::Shade && v.fieldColors) return {"FIELD_COLORS"};
    if (v.pass == ShaderPass::Parity && v.parity == ParityOutput::Normal) return {"PARITY_NORMAL"};
    if (v.pass == ShaderPass::Parity && v.parity == ParityOutput::Field) return {"PARITY_FIELD"};
    return {};
}

const char* fragmentShader(ShaderPass pass) {
    switch (pass) {
        case ShaderPass::Pick: return "pick.frag";
        case ShaderPass::Parity: return "parity.frag";
        case ShaderPass::Shade: break;
    }
    return "strip.frag";
}

Program linkVariant(const ProgramVariant& v, int batchSize) {
    const std::string frag = withDefines(requireShader(fragmentShader(v.pass)), fragmentDefines(v));
    if (v.path == DeformPath::Cpu) {
        if (v.pass != ShaderPass::Shade) throw std::invalid_argument("the CPU path has only ShaderPass::Shade");
        return Program::link(requireShader("passthrough.vert"), frag,
                             {{"a_position", kPosition}, {"a_normal", kNormal}, {"a_texcoord", kTexcoord},
                              {"a_fieldPick", kFieldPick}});
    }
    return Program::link(withDefines(requireShader("strip.vert"), vertexDefines(v, batchSize)), frag,
                         {{"a_position", kPosition}, {"a_normal", kNormal}, {"a_texcoord", kTexcoord},
                          {"a_slot", kSlot}, {"a_parityPixel", kParityPixel}});
}

StripUniforms locateUniforms(const Program& p) {
    StripUniforms u;
    u.modelView = p.uniformLocation("u_modelView");
    u.projection = p.uniformLocation("u_projection");
    u.mesh = p.uniformLocation("u_mesh");
    u.strips = p.uniformLocation("u_strips");
    u.color = p.uniformLocation("u_color");
    u.lightDir = p.uniformLocation("u_lightDir");
    u.material = p.uniformLocation("u_material");
    u.colorMap = p.uniformLocation("u_colorMap");
    u.fieldRange = p.uniformLocation("u_fieldRange");
    return u;
}

}  // namespace

std::string withDefines(const char* source, const std::vector<std::string>& defines) {
    std::string s = source;
    const size_t eol = s.find('\n');
    if (s.rfind("#version", 0) != 0 || eol == std::string::npos)
        throw GlError("shader source does not start with a #version line");
    std::string block;
    for (const std::string& d : defines) block += "#define " + d + "\n";
    return s.substr(0, eol + 1) + block + s.substr(eol + 1);
}

StripRenderer::StripRenderer(const GlCaps& caps, const RendererOptions& options)
    : caps_(caps),
      options_(options),
      stateCache_(options.ownsContext),
      batching_(caps, options.forceReplicated, stripsPerBatch(caps.maxVertexUniformVectors, options.maxStripsPerBatch)) {}

std::string StripRenderer::describe() const {
    std::ostringstream s;
    s << "batches of up to " << batchSize() << " strips ("
      << (instanced() ? "instanced, " + caps_.instancingSource : std::string("replicated mesh"))
      << "), " << caps_.maxVertexUniformVectors << " vertex uniform vectors";
    return s.str();
}

StripRenderer::GpuLevel StripRenderer::uploadLevel(const Mesh& mesh, double l, double outlineError) {
    if (mesh.vertexCount() == 0 || mesh.indices.empty()) throw std::invalid_argument("addMesh: empty mesh");
    if (mesh.vertexCount() > kMaxShortIndexVertices)
        throw std::invalid_argument("addMesh: more than 65535 vertices in one plate mesh");
    GpuLevel lv;
    lv.lod = lodLevel(mesh, l, outlineError);
    lv.batch = batching_.upload(mesh.vertexCount(), kGpuFloats,
                                [&](size_t i, std::vector<float>& out) { appendVertex(out, mesh, i); });
    lv.batch.runs = uploadFaceRuns(mesh, lv.batch.copies);
    debugCheckGl("upload strip mesh");
    return lv;
}

uint32_t StripRenderer::addMesh(const Mesh& mesh, double l) {
    if (mesh.vertexCount() == 0 || mesh.indices.empty()) throw std::invalid_argument("addMesh: empty mesh");
    if (!(l > 0)) throw std::invalid_argument("addMesh: l must be > 0");
    GlBufferBackup saved;
    GpuMesh g;
    g.l = l;
    g.levels.push_back(uploadLevel(mesh, l, 0));
    g.lods.push_back(g.levels.back().lod);
    g.vertexCount = mesh.vertexCount();
    g.indexCount = mesh.indices.size();
    g.source = mesh;
    g.extent = meshExtent(mesh, l);
    extents_.push_back(g.extent);
    meshes_.push_back(std::move(g));
    groupsValid_ = false;  // the groups are sized by the mesh count
    return uint32_t(meshes_.size() - 1);
}

void StripRenderer::addLevel(uint32_t mesh, const Mesh& coarser, double outlineError, LevelShape shape) {
    if (mesh >= meshes_.size()) throw std::invalid_argument("addLevel: no mesh " + std::to_string(mesh));
    GpuMesh& g = meshes_[mesh];
    const MeshExtent e = meshExtent(coarser, g.l);
    // The culling bound is the finest level's: a coarser one must not reach further.
    if (e.overhang > g.extent.overhang * 1.001 + 1e-9 * g.l || e.sectionRadius > g.extent.sectionRadius * 1.001 + 1e-9 * g.l)
        throw std::invalid_argument("addLevel: the coarser mesh reaches beyond the finest");
    if (g.levels.size() >= size_t(kMaxLevels)) throw std::invalid_argument("addLevel: at most 16 levels per mesh");
    GlBufferBackup saved;
    g.levels.push_back(uploadLevel(coarser, g.l, outlineError));
    g.levels.back().shape = shape;
    g.lods.push_back(g.levels.back().lod);
}

const StripProgram& StripRenderer::program(const ProgramVariant& v) {
    const unsigned key = variantKey(v);
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second;
    StripProgram p;
    p.program = linkVariant(v, batchSize());
    p.uniforms = locateUniforms(p.program);
    return programs_.emplace(key, std::move(p)).first->second;
}

const std::vector<std::vector<size_t>>& StripRenderer::stripsByMesh(const StripDraw& d) {
    if (d.meshOfStrip.size() != d.states.size())
        throw std::invalid_argument("StripDraw: meshOfStrip and states differ in size");
    if (!d.visible.empty() && d.visible.size() != d.states.size())
        throw std::invalid_argument("StripDraw: visible and states differ in size");
    if (groupsValid_ && d.meshOfStrip == groupedMeshOfStrip_ && d.visible == groupedVisible_) return groups_;
    groupsValid_ = false;
    std::vector<std::vector<size_t>> groups(meshes_.size());
    for (size_t i = 0; i < d.states.size(); ++i) {
        if (!d.visible.empty() && !d.visible[i]) continue;
        if (d.meshOfStrip[i] >= meshes_.size())
            throw std::invalid_argument("StripDraw: strip " + std::to_string(i) + " names mesh " +
                                        std::to_string(d.meshOfStrip[i]) + " of " +
                                        std::to_string(meshes_.size()));
        groups[d.meshOfStrip[i]].push_back(i);
    }
    groups_ = std::move(groups);
    groupedMeshOfStrip_ = d.meshOfStrip;
    groupedVisible_ = d.visible;
    groupsValid_ = true;
    return groups_;
}

const StripProgram& StripRenderer::shadeProgram(const LayerStyle& layer, DeformPath path) {
    ProgramVariant v;
    v.kinematics = layer.kinematics;
    v.path = path;
    v.fieldColors = layer.fieldColors;
    return program(v);
}

void StripRenderer::setShading(const StripUniforms& u, const LayerStyle& layer, const FieldStyle& field,
                               const ViewParams& view) {
    glUniformMatrix4fv(u.modelView, 1, GL_FALSE, glm::value_ptr(view.modelView));
    glUniformMatrix4fv(u.projection, 1, GL_FALSE, glm::value_ptr(view.projection));
    glUniform4fv(u.color, 1, glm::value_ptr(layer.color));
    glUniform3fv(u.lightDir, 1, glm::value_ptr(glm::normalize(view.lightDirEye)));
    glUniform4fv(u.material, 1, glm::value_ptr(layer.material));
    if (layer.fieldColors) {
        glActiveTexture(GL_TEXTURE0);  // the one unit the draw's state backup restores
        auto it = colorMaps_.find(field.map);
        if (it == colorMaps_.end()) it = colorMaps_.emplace(field.map, colorMapTexture(field.map)).first;
        it->second.bind();
        glUniform1i(u.colorMap, 0);
        const double span = field.max - field.min;
        glUniform2f(u.fieldRange, float(field.min),
                    float(span != 0 ? 1.0 / span : 0.0));
    }
}

const PreparedStrips& StripRenderer::prepareOwn(const StripDraw& strips, const LayerStyle& layer) {
    stripsByMesh(strips);  // its checks (sizes, mesh ids) first
    prepareStrips(prepared_, strips.states, strips.meshOfStrip, strips.visible, extents_, layer.zoom, layer.kinematics);
    return prepared_;
}

void StripRenderer::checkPrepared(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer) {
    if (!prepared.matches(strips.states.size(), layer.zoom, layer.kinematics))
        throw std::invalid_argument("draw: the prepared strips are not those of this draw (count, zoom or ends)");
}

DrawStats StripRenderer::draw(const StripDraw& strips, const LayerStyle& layer, const FieldStyle& field,
                              const ViewParams& view, DeformPath path) {
    const auto t0 = Clock::now();
    const PreparedStrips& prepared = prepareOwn(strips, layer);
    const double preparing = seconds(t0);
    DrawStats s = draw(strips, prepared, layer, field, view, path);
    s.cpuSeconds += preparing;
    return s;
}

DrawStats StripRenderer::draw(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer,
                              const FieldStyle& field, const ViewParams& view, DeformPath path) {
    checkPrepared(strips, prepared, layer);
    const bool cpu = path == DeformPath::Cpu;
    DrawStats s;
    {
        GlStateBackup saved(stateCache_, kAttributeCount, caps_.vertexAttribDivisor);
        const StripProgram& p = shadeProgram(layer, path);
        p.program.use();
        setShading(p.uniforms, layer, field, view);
        setPassState(layer);
        // Translucent layers cull too (gl_pass.hpp), but one-sided strips would be drawn apart
        // from the rest, out of the order their blending depends on.
        const bool culls = layer.cullBackFaces && layer.color.a >= 1.0f;
        s = cpu ? drawCpu(strips, prepared, layer, view) : drawGpu(strips, prepared, layer, view, p.uniforms, culls, &field);
    }
    debugCheckGl(cpu ? "draw strips (CPU deform)" : "draw strips");
    return s;
}

DrawStats StripRenderer::drawPickIds(const StripDraw& strips, const LayerStyle& layer, const ViewParams& view) {
    return drawPickIds(strips, prepareOwn(strips, layer), layer, view);
}

DrawStats StripRenderer::drawPickIds(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer,
                                     const ViewParams& view) {
    checkPrepared(strips, prepared, layer);
    ProgramVariant v;
    v.kinematics = layer.kinematics;
    v.pass = ShaderPass::Pick;
    DrawStats s;
    {
        GlStateBackup saved(stateCache_, kAttributeCount, caps_.vertexAttribDivisor);
        const StripProgram& p = program(v);
        p.program.use();
        glUniformMatrix4fv(p.uniforms.modelView, 1, GL_FALSE, glm::value_ptr(view.modelView));
        glUniformMatrix4fv(p.uniforms.projection, 1, GL_FALSE, glm::value_ptr(view.projection));
        setPassState(false, layer.cullBackFaces);  // ids are never blended
        s = drawGpu(strips, prepared, layer, view, p.uniforms, layer.cullBackFaces);
    }
    debugCheckGl("draw pick ids");
    return s;
}

const std::vector<size_t>& StripRenderer::drawOrder(const std::vector<size_t>& ids, const StripDraw& strips,
                                                   const LayerStyle& layer, const ViewParams& view) {
    if (!options_.frontToBack || layer.color.a < 1.0f || ids.size() < 2) return ids;
    // Distance along the view of each chord midpoint (A + B) / 2, which zoom keeps (relative
    // to the origin in double first: the coordinates may be large); the eye looks down -z.
    const glm::dvec3 row(view.modelView[0][2], view.modelView[1][2], view.modelView[2][2]);
    depth_.resize(ids.size());
    float nearest = INFINITY, farthest = -INFINITY;
    for (size_t k = 0; k < ids.size(); ++k) {
        const StripState& s = strips.states[ids[k]];
        depth_[k] = -float(glm::dot(row, (s.A + s.B) * 0.5 - view.origin));
        nearest = std::min(nearest, depth_[k]);
        farthest = std::max(farthest, depth_[k]);
    }
    // Roughly front to back, in linear time: a counting sort into depth slabs (the order
    // inside a slab is the given one), all the early depth test needs.
    constexpr int kSlabs = 32;
    const float scale = farthest > nearest ? (kSlabs - 0.001f) / (farthest - nearest) : 0.0f;
    size_t start[kSlabs + 1] = {};
    for (float d : depth_) ++start[int((d - nearest) * scale) + 1];
    for (int b = 0; b < kSlabs; ++b) start[b + 1] += start[b];
    ordered_.resize(ids.size());
    for (size_t k = 0; k < ids.size(); ++k) ordered_[start[int((depth_[k] - nearest) * scale)]++] = ids[k];
    return ordered_;
}

bool StripRenderer::culledStrip(const StripFrame<double>& f, double r, const GpuMesh& g, const ViewParams& view,
                                const Frustum& frustum) const {
    if (!options_.frustumCulling) return false;
    // A hair larger than the bound: the test runs in float, relative to the scene origin.
    return sphereOutside(frustum, glm::vec3(f.M - view.origin), float(r * 1.001 + 1e-6 * g.l));
}

int StripRenderer::levelOf(uint8_t& last, const StripFrame<double>& f, double radius, const GpuMesh& g,
                           const LayerStyle& layer, const LodScale& scale, const ViewParams& view,
                           double fieldRange) const {
    const double ppm = pixelsPerMetre(scale, f.M - view.origin, radius);
    const double still = lodTolerance(ppm * g.l, options_.lodPixels, options_.lodErrorLength, options_.lodMaxPixels);
    int k = chooseLevel(g.lods, f, layer.kinematics, ppm, std::max(layer.lodFloorPixels, still),
                        last == 255 ? -1 : last, fieldRange);
    // A frame while moving may take coarser levels, but no simpler shape than the still
    // picture's: no window closes while moving to open again at rest.
    while (k > 0 && g.levels[size_t(k)].shape == LevelShape::Simpler && g.lods[size_t(k)].outlineError * ppm > still)
        --k;
    last = uint8_t(k);
    return k;
}

int StripRenderer::shownOf(const StripFrame<double>& f, double radius, const GpuMesh& g, const GpuLevel& lv,
                           const LayerStyle& layer, bool culls, const ViewParams& view) const {
    if (!culls || !options_.faceCulling || !(lv.batch.runs.faceSides || lv.batch.runs.wallSides)) return 0;
    return lv.batch.runs.variant(facesShown(f, g.extent, layer.kinematics, view.modelView,
                                      perspectiveProjection(view.projection), f.M - view.origin, radius));
}

void StripRenderer::flushIfDue(size_t nextStrips, DrawStats& stats) {
    if (options_.flushEveryStrips == 0) return;
    if (stripsSinceFlush_ > 0 && stripsSinceFlush_ + nextStrips > options_.flushEveryStrips) {
        glFlush();  // not glFinish: the rasterizer works on these while the next ones are sent
        stats.flushes += 1;
        stripsSinceFlush_ = 0;
    }
    stripsSinceFlush_ += nextStrips;
}

void StripRenderer::drawLevel(const GpuLevel& lv, int variant, const float* rows, size_t kept, const StripUniforms& u,
                              DrawStats& stats) {
    batching_.bind(lv.batch, {{kPosition, 3}, {kNormal, 3}, {kTexcoord, 2}}, kSlot);
    const size_t maxPerDraw = options_.flushEveryStrips > 0 ? options_.flushEveryStrips : size_t(-1);
    const BatchCounts c = batching_.draw(lv.batch, variant, {u.strips, kRowsPerStrip}, rows, kept, maxPerDraw,
                                         [&](size_t n) { flushIfDue(n, stats); });
    stats.drawCalls += c.drawCalls;
    stats.strips += c.items;
    stats.vertices += c.vertices;
    if (variant != 0) stats.oneSided += c.items;
    stats.bytesUploaded += c.bytes;
}

DrawStats StripRenderer::drawGpu(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer,
                                 const ViewParams& view, const StripUniforms& u, bool culls, const FieldStyle* field) {
    DrawStats stats;
    const double fieldRange = field && layer.fieldColors ? std::abs(field->max - field->min) : 0;
    const Frustum frustum = frustumOf(view.projection, view.modelView);
    const LodScale scale = lodScale(view.projection, view.modelView, view.viewport);
    const auto tg = Clock::now();
    const auto& groups = stripsByMesh(strips);
    stats.cpuSeconds += seconds(tg);
    for (size_t m = 0; m < groups.size(); ++m) {
        const std::vector<size_t>& ids = groups[m];
        if (ids.empty()) continue;
        const GpuMesh& g = meshes_[m];
        glUniform4f(u.mesh, float(g.l), 0, 0, 0);
        stats.bytesUploaded += 16;

        // The prepared zoom + chord frames in double, then float rows (the only per-frame
        // data) of the strips in view, each with its list: kFaceVariants k +
        // FacesShown::variant() for level k.
        const auto t0 = Clock::now();
        const bool lod = layer.levelOfDetail && g.levels.size() > 1 && scale.valid;
        const size_t lists = kFaceVariants * (lod ? g.levels.size() : 1);
        std::vector<uint8_t>* last = nullptr;
        if (lod) {
            if (lastLevel_.size() > 8 && !lastLevel_.count(strips.states.size())) lastLevel_.clear();
            last = &lastLevel_[strips.states.size()];
            if (last->size() != strips.states.size()) last->assign(strips.states.size(), 255);
        }
        packed_.resize(ids.size() * kFloatsPerStrip);
        listOf_.resize(ids.size());
        size_t start[kFaceVariants * kMaxLevels + 1] = {};
        size_t keptAll = 0;
        for (size_t id : drawOrder(ids, strips, layer, view)) {
            const StripFrame<double>& f = prepared.frames[id];
            const double radius = prepared.radius[id];  // culling, level, sides
            if (culledStrip(f, radius, g, view, frustum)) continue;
            const size_t k = lod ? size_t(levelOf((*last)[id], f, radius, g, layer, scale, view, fieldRange)) : 0;
            const size_t list = kFaceVariants * k + size_t(shownOf(f, radius, g, g.levels[k], layer, culls, view));
            packStrip(f, view.origin, uint32_t(id + 1), &packed_[keptAll * kFloatsPerStrip]);
            listOf_[keptAll++] = uint8_t(list);
            ++start[list + 1];
        }
        // The rows of one list together, each list in the draw order (a counting sort).
        for (size_t list = 0; list < lists; ++list) start[list + 1] += start[list];
        byList_.resize(keptAll * kFloatsPerStrip);
        size_t next[kFaceVariants * kMaxLevels];
        std::copy(start, start + lists, next);
        for (size_t i = 0; i < keptAll; ++i)
            std::copy_n(&packed_[i * kFloatsPerStrip], kFloatsPerStrip, &byList_[next[listOf_[i]]++ * kFloatsPerStrip]);
        stats.culled += ids.size() - keptAll;
        stats.coarser += keptAll - start[kFaceVariants];
        stats.cpuSeconds += seconds(t0);
        for (size_t list = 0; list < lists; ++list)
            if (start[list + 1] > start[list])
                drawLevel(g.levels[list / kFaceVariants], int(list % kFaceVariants),
                          &byList_[start[list] * kFloatsPerStrip], start[list + 1] - start[list], u, stats);
    }
    return stats;
}

void StripRenderer::ensureCpuIndices(GpuMesh& g) {
    if (g.cpuCopies != 0) return;
    g.cpuCopies = int(std::max<size_t>(1, kMaxShortIndexVertices / g.vertexCount));
    const std::vector<uint16_t> idx = replicatedIndices(g.source.indices, g.source.vertexCount(), g.cpuCopies);
    g.cpuIndices = Buffer::create();
    g.cpuIndices.upload(GL_ELEMENT_ARRAY_BUFFER, idx.data(), idx.size() * sizeof(uint16_t), GL_STATIC_DRAW);
    g.cpuVertices = Buffer::create();
}

void StripRenderer::deformChunk(const GpuMesh& g, const PreparedStrips& prepared, const size_t* ids, size_t count,
                                const LayerStyle& layer, const glm::dvec3& origin) {
    const float l = float(g.l);
    cpuScratch_.resize(count * g.vertexCount * kCpuFloats);
    float* out = cpuScratch_.data();
    for (size_t k = 0; k < count; ++k) {
        StripFrame<double> fd = prepared.frames[ids[k]];
        fd.M -= origin;
        const StripFrame<float> f = toFloat(fd);
        const float pick = float(ids[k] + 1);
        for (size_t i = 0; i < g.vertexCount; ++i) {
            const DeformedVertex<float> v =
                deformVertex(f, l, g.source.positions[i], g.source.normals[i], layer.kinematics);
            const glm::vec2 t = i < g.source.texcoords.size() ? g.source.texcoords[i] : glm::vec2(0);
            const float row[kCpuFloats] = {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y,
                                           v.normal.z,   v.field,      pick,         t.x,        t.y};
            out = std::copy(std::begin(row), std::end(row), out);
        }
    }
}

void StripRenderer::drawCpuChunk(const GpuMesh& g, size_t count) {
    const GLsizei stride = kCpuFloats * sizeof(float);
    setAttribute(kPosition, 3, stride, 0);
    setAttribute(kNormal, 3, stride, 3);
    setAttribute(kFieldPick, 2, stride, 6);
    setAttribute(kTexcoord, 2, stride, 8);
    setDivisors(caps_.vertexAttribDivisor, {kPosition, kNormal, kFieldPick, kTexcoord}, kSlot, 0);
    g.cpuIndices.bind(GL_ELEMENT_ARRAY_BUFFER);
    glDrawElements(GL_TRIANGLES, GLsizei(g.indexCount * count), GL_UNSIGNED_SHORT, nullptr);
}

DrawStats StripRenderer::drawCpu(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer,
                                 const ViewParams& view) {
    DrawStats stats;
    const auto tg = Clock::now();
    const auto& groups = stripsByMesh(strips);
    const Frustum frustum = frustumOf(view.projection, view.modelView);
    stats.cpuSeconds += seconds(tg);
    for (size_t m = 0; m < groups.size(); ++m) {
        GpuMesh& g = meshes_[m];
        std::vector<size_t> ids;  // the strips of this mesh in view
        for (size_t id : groups[m])
            if (!culledStrip(prepared.frames[id], prepared.radius[id], g, view, frustum)) ids.push_back(id);
        stats.culled += groups[m].size() - ids.size();
        if (ids.empty()) continue;
        ensureCpuIndices(g);
        for (size_t start = 0; start < ids.size(); start += size_t(g.cpuCopies)) {
            const size_t count = std::min(size_t(g.cpuCopies), ids.size() - start);
            const auto t0 = Clock::now();
            deformChunk(g, prepared, &ids[start], count, layer, view.origin);
            stats.cpuSeconds += seconds(t0);
            const size_t bytes = cpuScratch_.size() * sizeof(float);
            g.cpuVertices.upload(GL_ARRAY_BUFFER, cpuScratch_.data(), bytes, GL_STREAM_DRAW);
            drawCpuChunk(g, count);
            stats.drawCalls += 1;
            stats.strips += count;
            stats.vertices += g.vertexCount * count;
            stats.bytesUploaded += bytes;
        }
    }
    return stats;
}

StaticStrips StripRenderer::bakeStatic(const StripDraw& strips, const LayerStyle& layer, const ViewParams& view) {
    StaticStrips snap;
    snap.origin = view.origin;
    GlBufferBackup saved;
    const PreparedStrips& prepared = prepareOwn(strips, layer);
    const auto& groups = stripsByMesh(strips);
    for (size_t m = 0; m < groups.size(); ++m) {
        const std::vector<size_t>& ids = groups[m];
        if (ids.empty()) continue;
        GpuMesh& g = meshes_[m];
        ensureCpuIndices(g);
        for (size_t start = 0; start < ids.size(); start += size_t(g.cpuCopies)) {
            StaticStrips::Chunk c;
            c.mesh = uint32_t(m);
            c.strips = std::min(size_t(g.cpuCopies), ids.size() - start);
            deformChunk(g, prepared, &ids[start], c.strips, layer, view.origin);
            const size_t bytes = cpuScratch_.size() * sizeof(float);
            c.vertices = Buffer::create();
            c.vertices.upload(GL_ARRAY_BUFFER, cpuScratch_.data(), bytes, GL_STATIC_DRAW);
            snap.bytes += bytes;
            snap.chunks.push_back(std::move(c));
        }
    }
    debugCheckGl("bake static strips");
    return snap;
}

DrawStats StripRenderer::drawStatic(const StaticStrips& snap, const LayerStyle& layer, const FieldStyle& field,
                                    const ViewParams& view) {
    if (view.origin != snap.origin)
        throw std::invalid_argument("drawStatic: the view origin differs from the one baked with");
    DrawStats stats;
    {
        GlStateBackup saved(stateCache_, kAttributeCount, caps_.vertexAttribDivisor);
        const StripProgram& p = shadeProgram(layer, DeformPath::Cpu);
        p.program.use();
        setShading(p.uniforms, layer, field, view);
        setPassState(layer);
        for (const StaticStrips::Chunk& c : snap.chunks) {
            const GpuMesh& g = meshes_.at(c.mesh);
            c.vertices.bind(GL_ARRAY_BUFFER);
            drawCpuChunk(g, c.strips);
            stats.drawCalls += 1;
            stats.strips += c.strips;
            stats.vertices += g.vertexCount * c.strips;
        }
    }
    debugCheckGl("draw static strips");
    return stats;
}

}  // namespace stripview
