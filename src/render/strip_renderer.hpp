// Draws many strips with strip.vert: per plate a few vec4 uniforms, per vertex the
// undeformed mesh. This is the renderer the CLI, the viewers and the tests share.
//
// How to use (a GL context current, see platform/surface.hpp):
//   GlCaps caps = detectCaps(ctx.procAddress());
//   StripRenderer r(caps);                // keeps a copy of caps (a temporary will do)
//   uint32_t plate = r.addMesh(makePlateMesh(type, {}), type.pitch);  // once per plate type
//   StripDraw d{states, meshOfStrip};     // per frame: states[i] is drawn with mesh meshOfStrip[i]
//   ViewParams v = ...;                   // camera matrices relative to v.origin
//   DrawStats s = r.draw(d, LayerStyle{}, FieldStyle{}, v);
//   // or, the frame prepared once for every pass (core/prepared_strips.hpp):
//   PreparedStrips p = prepareStrips(states, meshOfStrip, {}, r.extents(), layer.zoom, layer.kinematics);
//   r.draw(d, p, layer, FieldStyle{}, v);  r.drawPickIds(d, p, layer, v);
//
// Level of detail (render/lod.hpp): coarser tessellations of a mesh, coarsest last, drawn by
// the same strip shader; a layer with levelOfDetail draws each strip at the coarsest level
// whose error stays under the tolerance of RendererOptions (lodPixels, a quarter of a pixel
// for long strips, more for short ones) on screen (ViewParams::viewport says how
// big a pixel is), strips of one level batched together:
//   for (const PlateLevel& lv : levels) r.addLevel(plate, lv.mesh, lv.outlineError);
//
// A frozen snapshot (the `static` limit of `stripview bench`): deformed once on the CPU,
// then drawn every frame with nothing sent to GL:
//   StaticStrips snap = r.bakeStatic(d, layer, v);
//   r.drawStatic(snap, layer, FieldStyle{}, v);   // v.origin must be the one baked with
//
// Batching (docs/rendering.md, "The uniform-array layout"): strips are drawn in batches of batchSize(), which
// comes from GL_MAX_VERTEX_UNIFORM_VECTORS at run time. With instancing (ES 3, or
// EXT/ANGLE_instanced_arrays) one mesh copy is drawn batchSize() times with a per-instance
// slot; without it the mesh is replicated once per slot in one vertex buffer (16-bit
// indices, so at most 65535 vertices per batch, as Mali-400 class GPUs need).
//
// In someone else's GL frame (an embedding program owns the context and draws around us):
//   - The caller owns the target: draws go to the bound framebuffer, through its viewport,
//     scissor, colour mask and stencil state, none of which the renderer changes. Nothing is
//     ever cleared: clearing is the caller's (app::drawScene clears when asked to).
//   - Each draw, drawPickIds and drawStatic sets what its pass needs: depth test on; opaque:
//     blend off, depth func GL_LESS, depth writes on, no polygon offset, no culling (back
//     faces with GL_CCW front faces where LayerStyle::cullBackFaces);
//     translucent (LayerStyle::color.a < 1): blend SRC_ALPHA / ONE_MINUS_SRC_ALPHA, depth
//     func GL_LEQUAL, no depth writes, polygon offset (-1, -1), back faces culled with
//     GL_CCW front faces; pick ids: as opaque. It binds its program, its vertex and index
//     buffers, vertex attributes 0-4 (and their instancing divisors where the context has
//     instancing) and, with field colours, the colour map on texture unit 0.
//   - All of that is put back as it was before the call (render/gl_state.hpp: GlStateBackup
//     lists what is saved; with RendererOptions::ownsContext, as it was before the first
//     call): blend enable and factors, depth test, func and mask, cull face
//     enable, mode and front face, polygon offset, the program, the GL_ARRAY_BUFFER and
//     GL_ELEMENT_ARRAY_BUFFER bindings, attributes 0-4 (enabled, pointer, buffer, divisor),
//     the active texture unit and unit 0's GL_TEXTURE_2D. addMesh and bakeStatic put back the
//     two buffer bindings. Uniform values belong to the renderer's own programs.
//   - The host's vertex array object, if one is bound, is used and left as it was. Expected
//     as GL leaves them: divisors on 0-4 where the context has no instancing entry point
//     (CapsOverrides::disableInstancing), and the pixel unpack state (alignment, ES 3 unpack
//     buffer) at the first draw with each colour map, which uploads its table.
//   - No glGetError unless glChecks() (render/gl_caps.hpp), no glFinish, no glReadPixels:
//     a draw only queues work. Programs are built on a variant's first draw; a compile or
//     link failure throws GlError with the info log.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "chain/mesh.hpp"
#include "core/prepared_strips.hpp"
#include "core/strip.hpp"
#include "image/colormap.hpp"
#include "render/batching.hpp"
#include "render/culling.hpp"
#include "render/render_types.hpp"
#include "render/lod.hpp"
#include "render/gl_objects.hpp"
#include "render/gl_pass.hpp"
#include "render/gl_state.hpp"

namespace stripview {

struct RendererOptions {
    bool forceReplicated = false;  // ignore instancing even where the context has it
    // Strips and bodies wholly outside the view are not sent (render/culling.hpp: a
    // conservative sphere per strip from its zoomed state, per body around its mesh), nor the
    // parts of a cut-away body wholly beyond its clip plane; the picture is the same either way.
    bool frustumCulling = true;
    // Opaque strips are sent roughly nearest first, so the depth test rejects what they hide
    // before it is shaded (translucent ones keep their order: blending depends on it).
    bool frontToBack = true;
    // Where the pass culls back faces, the sides of a strip wholly turned away from the eye (a
    // plate's front or back, the walls of its long edges on one side; render/culling.hpp:
    // facesShown), and of a body (bodyFacesShown), are not sent at all; the picture is the same.
    bool faceCulling = true;
    int maxStripsPerBatch = 1024;  // upper cap on top of the uniform limit
    // Level of detail: the largest error on screen, in pixels, a coarser level may make
    // (render/lod.hpp, lodTolerance). A quarter for a strip longer than lodErrorLength /
    // lodPixels (48 px): any change of the outline moves some antialiasing samples, and at 0.25
    // the demo's close-up of the tight span (plates 100 to 170 px long) stays the same to the
    // pixel (at 0.5: 1391 pixels over 24 differ at 960x540). Shorter strips may be off by
    // lodErrorLength / length, up to lodMaxPixels: the whole chain at 1280x720 (plates 15 to 25
    // px) then takes about 348 vertices a plate instead of 552 and differs on 0.30 % of the
    // pixels (tests/gl/test_lod.cpp; the goal is 0.5 %), at 640x360 on 0.49 % (0.26 % at the
    // quarter pixel everywhere); a ceiling of 0.75 px gave 0.72 % there.
    double lodPixels = 0.25;
    double lodErrorLength = 12;  // pixels x pixels
    double lodMaxPixels = 0.5;
    // Low memory (small boards): a glFlush after every this many strips, 0 never. A software
    // rasterizer (llvmpipe) bins every triangle of a frame before it rasterizes any, so its
    // memory grows with the frame's triangles; flushing caps it at this many strips' worth.
    // Off by default: a tiler GPU pays for each flush with a framebuffer store and reload.
    size_t flushEveryStrips = 0;
    // The front end owns the GL context (the viewers' windows and canvas): nobody else draws
    // in it, so the state the draws put back is read once, not before every draw (a round trip
    // to the GPU process in a browser: render/gl_state.hpp, GlStateCache). Off: a guest in
    // someone else's frame, which may change the state between two draws.
    bool ownsContext = false;
};

// The flush interval of the low-memory mode (render/view --low-memory).
constexpr size_t kLowMemoryFlushStrips = 100;


struct ViewParams {
    glm::mat4 modelView{1.0f};   // world -> eye, with the scene origin moved to 0
    glm::mat4 projection{1.0f};
    glm::dvec3 origin{0.0};      // subtracted from every strip position in double
    glm::vec3 lightDirEye = glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f));
    glm::ivec2 viewport{0};      // pixels the projection maps to; 0: unknown, no level of detail
};


// Which fragment stage a program has, and so which pass it draws.
enum class ShaderPass {
    Shade,   // strip.frag: light, colour, translucency, optionally field colours
    Pick,    // pick.frag: the strip's 24-bit id (drawPickIds)
    Parity,  // tests only: strip.vert with STRIP_PARITY + parity.frag, one output per program
};
enum class ParityOutput { Position, Normal, Field };  // parity.frag: -, PARITY_NORMAL, PARITY_FIELD

// One program of the renderer: every #define it is compiled with follows from these fields.
struct ProgramVariant {
    DeformOptions kinematics;           // strip.vert's defines; the CPU path has none
    DeformPath path = DeformPath::Gpu;  // Cpu: passthrough.vert (ShaderPass::Shade only)
    ShaderPass pass = ShaderPass::Shade;
    bool fieldColors = false;           // Shade: FIELD_COLORS
    ParityOutput parity = ParityOutput::Position;  // Parity only
};

// Uniform locations of one program, looked up once when it is linked; -1 where the program
// has no such (active) uniform, which glUniform* ignores.
struct StripUniforms {
    GLint modelView = -1, projection = -1;  // every program
    GLint mesh = -1, strips = -1;           // strip.vert: u_mesh, u_strips
    GLint color = -1, lightDir = -1, material = -1;  // strip.frag
    GLint colorMap = -1, fieldRange = -1;            // strip.frag with FIELD_COLORS
};

struct StripProgram {
    Program program;
    StripUniforms uniforms;
};

// DrawStats: render/render_types.hpp (GL-free: the viewer's status shows it).
// Strips deformed once on the CPU and kept in GL vertex buffers (StripRenderer::bakeStatic),
// drawn by passthrough.vert with nothing sent per frame. Move-only: it owns the buffers.
struct StaticStrips {
    struct Chunk {
        uint32_t mesh = 0;
        size_t strips = 0;  // copies of the mesh in `vertices`
        Buffer vertices;
    };
    std::vector<Chunk> chunks;
    glm::dvec3 origin{0.0};  // the view origin the positions are relative to
    size_t bytes = 0;        // uploaded once by bakeStatic
};

class StripRenderer {
public:
    explicit StripRenderer(const GlCaps& caps, const RendererOptions& options = {});

    // Uploads a mesh (undeformed, object frame) whose middle part has length l. Returns its id.
    uint32_t addMesh(const Mesh& mesh, double l);
    // A coarser tessellation of mesh `mesh` (same l, same object frame), coarser than every
    // level added before; outlineError: how far its outline strays from the exact shape (m).
    // LevelShape::Simpler: it leaves holes out (the plate's far level, without the window);
    // a frame while moving (LayerStyle::lodFloorPixels) takes it only within the still
    // tolerance, so that no window closes while the view moves and opens again at rest.
    enum class LevelShape { Same, Simpler };
    void addLevel(uint32_t mesh, const Mesh& coarser, double outlineError, LevelShape shape = LevelShape::Same);
    int levelCount(uint32_t mesh) const { return int(meshes_.at(mesh).levels.size()); }
    // Forgets the levels of the last frames (the hysteresis): the next draw chooses afresh, as
    // a new renderer would. For a jump (a new view state, another picture size), so that the
    // same state gives the same picture whatever came before.
    void forgetLevels() { lastLevel_.clear(); }

    DrawStats draw(const StripDraw& strips, const LayerStyle& layer, const FieldStyle& field,
                   const ViewParams& view, DeformPath path = DeformPath::Gpu);
    // The same with the strips prepared already (core/prepared_strips.hpp: their frames and
    // bounds at layer.zoom, once per frame for every pass and reader): culling, the level of
    // detail, packing and the CPU path read `prepared` and call prepareStrip for none. The
    // strips drawn are still those of strips.visible. Throws std::invalid_argument when
    // prepared.matches(states, layer.zoom, layer.kinematics) does not hold. The draw without
    // it prepares the strips once itself (prepareStrips with the meshes' extents).
    DrawStats draw(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer,
                   const FieldStyle& field, const ViewParams& view, DeformPath path = DeformPath::Gpu);
    // Colour-ID pass (pick.frag): strip i is drawn as the 24-bit colour i + 1.
    DrawStats drawPickIds(const StripDraw& strips, const LayerStyle& layer, const ViewParams& view);
    DrawStats drawPickIds(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer,
                          const ViewParams& view);
    // The extent of each mesh (addMesh's order): what prepareStrips needs to prepare a draw.
    const std::vector<MeshExtent>& extents() const { return extents_; }

    // The CPU path's vertices of every visible strip at this layer's zoom, uploaded once.
    StaticStrips bakeStatic(const StripDraw& strips, const LayerStyle& layer, const ViewParams& view);
    // Draws a snapshot of this renderer's meshes; throws std::invalid_argument when
    // view.origin differs from the one it was baked with.
    DrawStats drawStatic(const StaticStrips& snapshot, const LayerStyle& layer, const FieldStyle& field,
                         const ViewParams& view);

    const RendererOptions& options() const { return options_; }
    int batchSize() const { return batching_.batchSize(); }
    bool instanced() const { return batching_.instanced(); }
    std::string describe() const;

    // The program of a variant, compiled, linked and its uniforms located on first use, then
    // kept (public for the GL tests, which read the active uniforms of the smallest batch and
    // draw the parity variant). Throws GlError with the driver's info log when it does not
    // build.
    const StripProgram& program(const ProgramVariant& variant);

private:
    // One tessellation of a mesh in GL buffers.
    struct GpuLevel {
        BatchedMesh batch;                       // vertices and index runs (render/batching.hpp)
        LodLevel lod;
        LevelShape shape = LevelShape::Same;
    };
    struct GpuMesh {
        double l = 1;
        std::vector<GpuLevel> levels;            // [0]: the mesh of addMesh, then coarser
        std::vector<LodLevel> lods;              // levels[k].lod, for chooseLevel
        size_t vertexCount = 0, indexCount = 0;  // of levels[0]
        Buffer cpuVertices, cpuIndices;          // CPU path: streamed vertices, indices of cpuCopies
        int cpuCopies = 0;
        Mesh source;                             // undeformed, for the CPU path
        MeshExtent extent;                       // for the culling bound
    };

    // field: the colour range (for the level of detail) where the layer has field colours.
    // culls: the pass culls back faces (a face wholly turned away may then be left out).
    DrawStats drawGpu(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer,
                      const ViewParams& view, const StripUniforms& uniforms, bool culls,
                      const FieldStyle* field = nullptr);
    DrawStats drawCpu(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer,
                      const ViewParams& view);
    // The strips of a draw prepared into prepared_ (a draw not given them); throws as draw.
    const PreparedStrips& prepareOwn(const StripDraw& strips, const LayerStyle& layer);
    static void checkPrepared(const StripDraw& strips, const PreparedStrips& prepared, const LayerStyle& layer);
    void ensureCpuIndices(GpuMesh& g);
    GpuLevel uploadLevel(const Mesh& mesh, double l, double outlineError);
    // The level of a strip; `last` its level in the last frame (255: none), updated.
    // `radius`: the strip's stripBoundRadius, computed once per strip for these three.
    int levelOf(uint8_t& last, const StripFrame<double>& f, double radius, const GpuMesh& g, const LayerStyle& layer,
                const LodScale& scale, const ViewParams& view, double fieldRange) const;
    // The FacesShown::variant() of a strip at level lv: 0 unless the pass culls back faces.
    int shownOf(const StripFrame<double>& f, double radius, const GpuMesh& g, const GpuLevel& lv,
                const LayerStyle& layer, bool culls, const ViewParams& view) const;
    // Sets the vertex attributes and draws `kept` strips of packed rows with one level and
    // index run (variant). RendererOptions::flushEveryStrips: flushes the draws so far when
    // the next `nextStrips` would take them past the interval.
    void flushIfDue(size_t nextStrips, DrawStats& stats);
    void drawLevel(const GpuLevel& lv, int variant, const float* rows, size_t kept, const StripUniforms& u,
                   DrawStats& stats);
    // `ids` roughly nearest first for an opaque layer (front to back), else as they are.
    const std::vector<size_t>& drawOrder(const std::vector<size_t>& ids, const StripDraw& strips,
                                         const LayerStyle& layer, const ViewParams& view);
    // Whether frustum culling leaves this strip out (never when it is off).
    bool culledStrip(const StripFrame<double>& f, double radius, const GpuMesh& g, const ViewParams& view,
                     const Frustum& frustum) const;
    // Fills cpuScratch_ with the deformed vertices of strips ids[0..count) (CPU path layout).
    void deformChunk(const GpuMesh& g, const PreparedStrips& prepared, const size_t* ids, size_t count,
                     const LayerStyle& layer, const glm::dvec3& origin);
    // Draws `count` copies of g from the bound CPU-layout vertex buffer.
    void drawCpuChunk(const GpuMesh& g, size_t count);
    const StripProgram& shadeProgram(const LayerStyle& layer, DeformPath path);
    void setShading(const StripUniforms& u, const LayerStyle& layer, const FieldStyle& field,
                    const ViewParams& view);
    // Visible strip indices per mesh. Kept from the last call while meshOfStrip and visible
    // are unchanged (a chain's plates keep their meshes from frame to frame), so a frame
    // compares two small arrays instead of regrouping.
    const std::vector<std::vector<size_t>>& stripsByMesh(const StripDraw& strips);

    GlCaps caps_;  // a copy: `StripRenderer r(detectCaps(p))` must not keep a dangling reference
    RendererOptions options_;
    GlStateCache stateCache_;
    Batching batching_;
    size_t stripsSinceFlush_ = 0;  // RendererOptions::flushEveryStrips
    std::vector<GpuMesh> meshes_;
    std::vector<MeshExtent> extents_;  // meshes_[m].extent
    PreparedStrips prepared_;          // a draw's own (prepareOwn)
    std::map<unsigned, StripProgram> programs_;  // by variantKey()
    std::map<ColorMap, Texture> colorMaps_;
    // Per draw: 16 floats per strip in the draw order, its list (level and faces shown), and
    // the rows again grouped by list.
    std::vector<float> packed_, byList_;
    std::vector<uint8_t> listOf_;
    // The level of each strip last drawn, per strip count of the StripDraw (a chain and its
    // one-strip highlight keep their own), for the hysteresis. 255: none yet.
    std::map<size_t, std::vector<uint8_t>> lastLevel_;
    std::vector<float> depth_;     // per strip of one mesh: distance along the view
    std::vector<size_t> ordered_;  // the strips of one mesh, roughly nearest first
    std::vector<std::vector<size_t>> groups_;  // stripsByMesh, for groupedMeshOfStrip_ / Visible_
    std::vector<uint32_t> groupedMeshOfStrip_;
    std::vector<uint8_t> groupedVisible_;
    bool groupsValid_ = false;
    std::vector<float> cpuScratch_;   // CPU path: deformed vertices of one chunk
};

// The shader text with `defines` inserted after its #version line.
std::string withDefines(const char* source, const std::vector<std::string>& defines);

}  // namespace stripview
