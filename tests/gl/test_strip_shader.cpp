// strip.vert on Mesa llvmpipe: GPU/CPU parity through real readback, and the GLES2 limits
// checked rather than assumed (Mesa reports 4096 vertex uniform vectors, so a program that
// links here proves nothing about a 128-vector device).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>

#include "core/quantity.hpp"
#include "core/strip.hpp"
#include "platform/surface.hpp"
#include "render/packing.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"
#include "shaders/embedded_shaders.hpp"
#include "support/random_states.hpp"
#include "support/gl_context.hpp"

using namespace stripview;
using stripview::test::headlessContext;

namespace {

const DeformOptions kVariants[] = {
    {KinematicsMode::Exact, true, NormalMode::Exact},       {KinematicsMode::Exact, false, NormalMode::Exact},
    {KinematicsMode::Simplified, true, NormalMode::Exact},  {KinematicsMode::Simplified, false, NormalMode::Exact},
    {KinematicsMode::Exact, true, NormalMode::Rotated},     {KinematicsMode::Exact, false, NormalMode::Rotated},
    {KinematicsMode::Simplified, true, NormalMode::Rotated}, {KinematicsMode::Simplified, false, NormalMode::Rotated},
};

std::string variantName(const DeformOptions& o) {
    return std::string(o.mode == KinematicsMode::Exact ? "exact" : "simplified") +
           (o.rigidEnds ? "/rigid" : "/free") + (o.normal == NormalMode::Exact ? "/exact-n" : "/rotated-n");
}

// Uniform rows a GLES2 implementation must reserve: every array element and every scalar
// or vector takes a whole vec4 row, a matN takes N rows (GLSL ES 1.00 Appendix A.7).
int rowsOf(GLenum type) {
    switch (type) {
        case GL_FLOAT_MAT2: return 2;
        case GL_FLOAT_MAT3: return 3;
        case GL_FLOAT_MAT4: return 4;
        default: return 1;
    }
}

bool isFragmentUniform(const std::string& name) {
    for (const char* f : {"u_color", "u_lightDir", "u_material", "u_colorMap", "u_fieldRange"})
        if (name == f) return true;
    return false;
}

struct UniformBudget {
    int vertexRows = 0, fragmentRows = 0, attributes = 0;
};

UniformBudget budgetOf(const Program& p) {
    UniformBudget b;
    GLint count = 0;
    glGetProgramiv(p.id(), GL_ACTIVE_UNIFORMS, &count);
    for (GLint i = 0; i < count; ++i) {
        char name[256];
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(p.id(), GLuint(i), sizeof name, nullptr, &size, &type, name);
        std::string n = name;
        if (n.size() > 3 && n.compare(n.size() - 3, 3, "[0]") == 0) n.resize(n.size() - 3);
        (isFragmentUniform(n) ? b.fragmentRows : b.vertexRows) += size * rowsOf(type);
    }
    glGetProgramiv(p.id(), GL_ACTIVE_ATTRIBUTES, &b.attributes);
    return b;
}

// Varying rows declared by a shader source (each float..vec4 varying is one row).
int varyingRows(const char* source) {
    const std::regex decl(R"(^\s*varying\s+(float|vec2|vec3|vec4|mat2|mat3|mat4)\s+\w+\s*;)");
    int rows = 0;
    std::istringstream in(source);
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, decl)) rows += m[1] == "mat2" ? 2 : m[1] == "mat3" ? 3 : m[1] == "mat4" ? 4 : 1;
    }
    return rows;
}

}  // namespace

TEST(StripShader, SmallestBatchFitsTheGles2UniformMinimum) {
    platform::Surface ctx = headlessContext();
    CapsOverrides o;
    o.maxVertexUniformVectors = 128;
    const GlCaps caps = detectCaps(ctx.procAddress(), o);
    StripRenderer r(caps);
    EXPECT_EQ(r.batchSize(), stripsPerBatch(128));
    EXPECT_EQ(r.batchSize(), 29);  // the number tests/shaders/validate_shaders.sh checks with
    for (const DeformOptions& v : kVariants)
        for (const ShaderPass pass : {ShaderPass::Shade, ShaderPass::Pick})
            for (bool field : {false, true}) {
                if (field && pass == ShaderPass::Pick) continue;
                SCOPED_TRACE(variantName(v) + (pass == ShaderPass::Pick ? " pick" : " shade") + (field ? " field" : ""));
                const UniformBudget b = budgetOf(r.program({v, DeformPath::Gpu, pass, field}).program);
                EXPECT_LE(b.vertexRows, 128);
                EXPECT_EQ(b.vertexRows, kGlobalVertexUniformRows + r.batchSize() * kRowsPerStrip);
                EXPECT_LE(b.fragmentRows, 16);
                EXPECT_LE(b.attributes, 8);
            }
    const UniformBudget parity = budgetOf(r.program({kVariants[0], DeformPath::Gpu, ShaderPass::Parity}).program);
    EXPECT_LE(parity.vertexRows, 128);
    for (const char* s : {"strip.vert", "passthrough.vert"}) EXPECT_LE(varyingRows(shaders::shaderSource(s)), 8) << s;
    EXPECT_GT(varyingRows(shaders::strip_vert), 0);  // the parser saw them
}

TEST(StripShader, BatchSizeFollowsTheDriverLimit) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    StripRenderer r(caps);
    EXPECT_EQ(r.batchSize(), stripsPerBatch(caps.maxVertexUniformVectors));
    EXPECT_GT(r.batchSize(), 29);  // Mesa: 4096 vectors -> 1021 strips per draw
}

// Each variant is linked once, its uniforms located then; variants whose fields select no
// #define share a program.
TEST(StripShader, ProgramsAreBuiltOnceWithTheirUniformLocations) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    StripRenderer r(caps);
    const ProgramVariant fieldShade{kVariants[0], DeformPath::Gpu, ShaderPass::Shade, true};
    const StripProgram& a = r.program(fieldShade);
    EXPECT_EQ(&a, &r.program(fieldShade));
    const GLuint id = a.program.id();
    EXPECT_EQ(a.uniforms.modelView, glGetUniformLocation(id, "u_modelView"));
    EXPECT_EQ(a.uniforms.strips, glGetUniformLocation(id, "u_strips"));
    EXPECT_EQ(a.uniforms.fieldRange, glGetUniformLocation(id, "u_fieldRange"));
    for (GLint loc : {a.uniforms.modelView, a.uniforms.projection, a.uniforms.mesh, a.uniforms.strips,
                      a.uniforms.color, a.uniforms.lightDir, a.uniforms.material, a.uniforms.colorMap,
                      a.uniforms.fieldRange})
        EXPECT_GE(loc, 0);

    const StripProgram& plain = r.program({kVariants[0]});
    EXPECT_NE(&plain, &a);
    EXPECT_EQ(plain.uniforms.colorMap, -1);
    EXPECT_NE(&r.program({kVariants[1]}), &plain);  // another kinematics: another program
    EXPECT_EQ(&r.program({kVariants[0], DeformPath::Gpu, ShaderPass::Pick, true}),
              &r.program({kVariants[0], DeformPath::Gpu, ShaderPass::Pick, false}));
    EXPECT_EQ(r.program({kVariants[0], DeformPath::Gpu, ShaderPass::Pick}).uniforms.color, -1);

    const StripProgram& cpu = r.program({kVariants[0], DeformPath::Cpu});
    EXPECT_EQ(&cpu, &r.program({kVariants[7], DeformPath::Cpu}));  // passthrough.vert has no kinematics
    EXPECT_EQ(cpu.uniforms.strips, -1);
    EXPECT_GE(cpu.uniforms.color, 0);
    EXPECT_THROW(r.program({kVariants[0], DeformPath::Cpu, ShaderPass::Pick}), std::invalid_argument);
    checkGl("program variants");
}

namespace {

constexpr int kParityW = 64, kParityH = 64;  // one pixel per vertex
constexpr int kParityVertices = kParityW * kParityH;

// The vertex buffer of a parity draw: vertex i at r[i] with normal n[i], in strip slot
// i % batch, drawn as a point at pixel i (row-major from the bottom left).
Buffer parityVertices(const std::vector<glm::dvec3>& points, const std::vector<glm::dvec3>& normals, int batch) {
    std::vector<float> attribs;  // position 3, normal 3, texcoord 2, slot 1, pixel 2
    for (int i = 0; i < kParityVertices; ++i) {
        const glm::dvec3& r = points[size_t(i)];
        const glm::dvec3& n = normals[size_t(i)];
        const float px = (2.0f * float(i % kParityW) + 1.0f) / kParityW - 1.0f;
        const float py = (2.0f * float(i / kParityW) + 1.0f) / kParityH - 1.0f;
        attribs.insert(attribs.end(), {float(r.x), float(r.y), float(r.z), float(n.x), float(n.y), float(n.z), 0.f,
                                       0.f, float(i % batch), px, py});
    }
    Buffer vbo = Buffer::create();
    vbo.upload(GL_ARRAY_BUFFER, attribs.data(), attribs.size() * sizeof(float), GL_STATIC_DRAW);
    return vbo;
}

// One parity pass of strip.vert over the bound parityVertices: what `output` writes per
// vertex, read back top-down (readFloats).
std::vector<float> parityPass(StripRenderer& renderer, FloatTarget& target, const DeformOptions& v,
                              ParityOutput output, double l, int batch, const std::vector<float>& packed) {
    const GLsizei stride = 11 * sizeof(float);
    const GLuint locs[] = {0, 1, 2, 3, 4};
    const int sizes[] = {3, 3, 2, 1, 2};
    size_t offset = 0;
    for (int a = 0; a < 5; ++a) {
        glEnableVertexAttribArray(locs[a]);
        glVertexAttribPointer(locs[a], sizes[a], GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<const void*>(offset * sizeof(float)));
        offset += size_t(sizes[a]);
    }
    const StripProgram& p = renderer.program({v, DeformPath::Gpu, ShaderPass::Parity, false, output});
    p.program.use();
    const glm::mat4 identity(1.0f);
    EXPECT_GE(p.uniforms.mesh, 0);
    EXPECT_GE(p.uniforms.strips, 0);
    glUniformMatrix4fv(p.uniforms.modelView, 1, GL_FALSE, &identity[0][0]);
    glUniform4f(p.uniforms.mesh, float(l), 0, 0, 0);
    glUniform4fv(p.uniforms.strips, batch * kRowsPerStrip, packed.data());
    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glDrawArrays(GL_POINTS, 0, kParityVertices);
    checkGl("parity draw");
    for (GLuint a : locs) glDisableVertexAttribArray(a);
    return target.readFloats();
}

// Vertex i's four floats in a top-down read-back of the parity target.
const float* parityPixel(const std::vector<float>& out, int i) {
    const int row = kParityH - 1 - i / kParityW, col = i % kParityW;
    return &out[size_t(row * kParityW + col) * 4];
}

}  // namespace

// Every vertex of many random states and every mode through the real strip.vert, read back
// from a float render target, against the C++ core in double.
TEST(StripShader, ParityWithTheCppCore) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    if (!caps.floatRenderTarget) GTEST_SKIP() << "no float render target in this context: " << caps.version;
    StripRenderer renderer(caps);
    const int batch = std::min(renderer.batchSize(), 64);
    FloatTarget target(caps, kParityW, kParityH);

    test::StateGenerator g(2024);
    double worstPosition = 0, worstNormal = 0, worstField = 0;
    for (int round = 0; round < 4; ++round) {
        const double l = g.length();
        std::vector<float> packed(size_t(batch) * kFloatsPerStrip);
        std::vector<StripFrame<double>> frames;
        for (int s = 0; s < batch; ++s) {
            StripState st = g.state(l);
            const glm::dvec3 M = (st.A + st.B) / 2.0;  // near the origin, as the renderer sends it
            st.A -= M * 0.9;
            st.B -= M * 0.9;
            const bool small = std::abs(st.du0) < 2e-3;
            frames.push_back(prepareStrip(st, l, small ? g.uniform(1, 100) : 1.0));
            packStrip(frames.back(), glm::dvec3(0), uint32_t(s + 1), &packed[size_t(s) * kFloatsPerStrip]);
        }
        std::vector<glm::dvec3> points, normals;
        for (int i = 0; i < kParityVertices; ++i) {
            points.push_back(glm::dvec3(glm::vec3(g.point(l))));  // exactly what the GPU gets
            normals.push_back(glm::dvec3(glm::vec3(g.unitVector())));
        }
        const Buffer vbo = parityVertices(points, normals, batch);

        for (const DeformOptions& v : kVariants) {
            SCOPED_TRACE(variantName(v) + " round " + std::to_string(round));
            const std::vector<float> pos = parityPass(renderer, target, v, ParityOutput::Position, l, batch, packed);
            const std::vector<float> nrm = parityPass(renderer, target, v, ParityOutput::Normal, l, batch, packed);
            const std::vector<float> fld = parityPass(renderer, target, v, ParityOutput::Field, l, batch, packed);
            for (int i = 0; i < kParityVertices; ++i) {
                const float* P = parityPixel(pos, i);
                const float* N = parityPixel(nrm, i);
                const float* F = parityPixel(fld, i);
                ASSERT_EQ(P[3], 1.0f) << "vertex " << i << " was not rasterised";
                const StripFrame<double>& f = frames[size_t(i % batch)];
                const DeformedVertex<double> ref = deformVertex(f, l, points[size_t(i)], normals[size_t(i)], v);
                const double dp = glm::length(glm::dvec3(P[0], P[1], P[2]) - ref.position) / l;
                const glm::dvec3 gn(N[0], N[1], N[2]);
                const double dn = glm::length(glm::normalize(gn) - ref.normal);
                const double df = std::abs(double(F[0]) - ref.field) / (1 + std::abs(ref.field));
                ASSERT_LT(dp, 1e-5) << "vertex " << i;
                ASSERT_LT(dn, 1e-4) << "vertex " << i;
                ASSERT_LT(df, 1e-5) << "vertex " << i;
                ASSERT_EQ(F[1], float(i % batch + 1)) << "pick id of vertex " << i;
                worstPosition = std::max(worstPosition, dp);
                worstNormal = std::max(worstNormal, dn);
                worstField = std::max(worstField, df);
            }
        }
    }
    std::printf("GPU vs CPU: worst position %.3g of l, normal %.3g, field %.3g (%s)\n", worstPosition, worstNormal,
                worstField, caps.version.c_str());
}

// The kinematic quantities drawn by sending their Hermite form in the field's place: the
// shader's per-vertex value at every vertex equals the quantity the core computes from the
// unzoomed state at the vertex's axial coordinate (clamped in the rigid ends), at any zoom.
TEST(StripShader, QuantitiesThroughTheShaderMatchTheCore) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    if (!caps.floatRenderTarget) GTEST_SKIP() << "no float render target in this context: " << caps.version;
    StripRenderer renderer(caps);
    const int batch = std::min(renderer.batchSize(), 64);
    FloatTarget target(caps, kParityW, kParityH);
    test::StateGenerator g(77);
    const double l = 0.0087;
    std::vector<StripState> states;
    for (int s = 0; s < batch; ++s) {
        StripState st = restState(l);  // a chain plate's small deformation near the origin
        st.B.x += g.uniform(-2e-5, 2e-5);
        st.phi0 = g.uniform(-3e-3, 3e-3), st.phi1 = g.uniform(-3e-3, 3e-3);
        st.du0 = g.uniform(-2e-3, 2e-3), st.du1 = g.uniform(-2e-3, 2e-3);
        states.push_back(st);
    }
    std::vector<glm::dvec3> points, normals;
    for (int i = 0; i < kParityVertices; ++i) {
        points.push_back(glm::dvec3(glm::vec3(g.uniform(-0.8, 0.8) * l, g.uniform(-0.003, 0.003), 0.0007)));
        normals.push_back({0, 0, 1});
    }
    const Buffer vbo = parityVertices(points, normals, batch);
    size_t count = 0;
    const QuantityInfo* all = kinematicQuantities(count);
    for (size_t k = 0; k < count; ++k) {
        SCOPED_TRACE(all[k].name);
        std::vector<float> packed(size_t(batch) * kFloatsPerStrip);
        std::vector<HermiteValues> truth;
        for (int s = 0; s < batch; ++s) {
            StripState st = states[size_t(s)];
            truth.push_back(quantityHermite(st, l, all[k].quantity));
            setField(st, truth.back());
            packStrip(prepareStrip(st, l, 100), glm::dvec3(0), uint32_t(s + 1), &packed[size_t(s) * kFloatsPerStrip]);
        }
        const std::vector<float> fld = parityPass(renderer, target, kVariants[0], ParityOutput::Field, l, batch, packed);
        double worst = 0, scale = 0;
        for (const HermiteValues& h : truth) scale = std::max({scale, std::abs(h.f0), std::abs(h.f1)});
        ASSERT_GT(scale, 0);
        for (int i = 0; i < kParityVertices; ++i) {
            const double p = std::clamp(points[size_t(i)].x / l + 0.5, 0.0, 1.0);
            const double want = hermiteAt(truth[size_t(i % batch)], p);
            worst = std::max(worst, std::abs(double(parityPixel(fld, i)[0]) - want) / scale);
        }
        EXPECT_LT(worst, 1e-5);
        std::printf("%s: worst GPU vs core %.3g of the largest value\n", all[k].name, worst);
    }
}
