// strip.vert on Mesa llvmpipe: GPU/CPU parity through real readback, and the GLES2 limits
// checked rather than assumed (Mesa reports 4096 vertex uniform vectors, so a program that
// links here proves nothing about a 128-vector device).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>

#include "core/strip.hpp"
#include "platform/surface.hpp"
#include "render/packing.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"
#include "shaders/embedded_shaders.hpp"
#include "support/random_states.hpp"

using namespace stripview;

namespace {

platform::Surface makeContext() {
    platform::SurfaceOptions o;
    o.width = 64;
    o.height = 64;
    return platform::Surface::create(o);
}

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
    platform::Surface ctx = makeContext();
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
    platform::Surface ctx = makeContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    StripRenderer r(caps);
    EXPECT_EQ(r.batchSize(), stripsPerBatch(caps.maxVertexUniformVectors));
    EXPECT_GT(r.batchSize(), 29);  // Mesa: 4096 vectors -> 1021 strips per draw
}

// Each variant is linked once, its uniforms located then; variants whose fields select no
// #define share a program.
TEST(StripShader, ProgramsAreBuiltOnceWithTheirUniformLocations) {
    platform::Surface ctx = makeContext();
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

// Every vertex of many random states and every mode through the real strip.vert, read back
// from a float render target, against the C++ core in double.
TEST(StripShader, ParityWithTheCppCore) {
    platform::Surface ctx = makeContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    if (!caps.floatRenderTarget) GTEST_SKIP() << "no float render target in this context: " << caps.version;
    StripRenderer renderer(caps);
    const int batch = std::min(renderer.batchSize(), 64);
    constexpr int W = 64, H = 64;  // one pixel per vertex
    constexpr int kVertices = W * H;
    FloatTarget target(caps, W, H);

    test::StateGenerator g(2024);
    double worstPosition = 0, worstNormal = 0, worstField = 0;
    for (int round = 0; round < 4; ++round) {
        const double l = g.length();
        std::vector<StripState> states;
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
        std::vector<float> attribs;  // position 3, normal 3, texcoord 2, slot 1, pixel 2
        std::vector<glm::dvec3> points, normals;
        for (int i = 0; i < kVertices; ++i) {
            const glm::dvec3 r = g.point(l), n = g.unitVector();
            points.push_back(glm::dvec3(glm::vec3(r)));  // exactly what the GPU gets
            normals.push_back(glm::dvec3(glm::vec3(n)));
            const float px = (2.0f * float(i % W) + 1.0f) / W - 1.0f, py = (2.0f * float(i / W) + 1.0f) / H - 1.0f;
            attribs.insert(attribs.end(), {float(r.x), float(r.y), float(r.z), float(n.x), float(n.y), float(n.z), 0.f,
                                           0.f, float(i % batch), px, py});
        }
        Buffer vbo = Buffer::create();
        vbo.upload(GL_ARRAY_BUFFER, attribs.data(), attribs.size() * sizeof(float), GL_STATIC_DRAW);

        for (const DeformOptions& v : kVariants) {
            SCOPED_TRACE(variantName(v) + " round " + std::to_string(round));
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
            std::vector<float> out[3];
            const ParityOutput outputs[3] = {ParityOutput::Position, ParityOutput::Normal, ParityOutput::Field};
            for (int output = 0; output < 3; ++output) {
                const StripProgram& p =
                    renderer.program({v, DeformPath::Gpu, ShaderPass::Parity, false, outputs[output]});
                p.program.use();
                const glm::mat4 identity(1.0f);
                ASSERT_GE(p.uniforms.mesh, 0);
                ASSERT_GE(p.uniforms.strips, 0);
                glUniformMatrix4fv(p.uniforms.modelView, 1, GL_FALSE, &identity[0][0]);
                glUniform4f(p.uniforms.mesh, float(l), 0, 0, 0);
                glUniform4fv(p.uniforms.strips, batch * kRowsPerStrip, packed.data());
                target.bind();
                glClearColor(0, 0, 0, 0);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                glDisable(GL_DEPTH_TEST);
                glDrawArrays(GL_POINTS, 0, kVertices);
                checkGl("parity draw");
                out[output] = target.readFloats();
            }
            for (GLuint a : locs) glDisableVertexAttribArray(a);

            for (int i = 0; i < kVertices; ++i) {
                const int row = H - 1 - i / W, col = i % W;  // readFloats is top-down
                const float* pos = &out[0][size_t(row * W + col) * 4];
                const float* nrm = &out[1][size_t(row * W + col) * 4];
                const float* fld = &out[2][size_t(row * W + col) * 4];
                ASSERT_EQ(pos[3], 1.0f) << "vertex " << i << " was not rasterised";
                const StripFrame<double>& f = frames[size_t(i % batch)];
                const DeformedVertex<double> ref = deformVertex(f, l, points[size_t(i)], normals[size_t(i)], v);
                const double dp = glm::length(glm::dvec3(pos[0], pos[1], pos[2]) - ref.position) / l;
                const glm::dvec3 gn(nrm[0], nrm[1], nrm[2]);
                const double dn = glm::length(glm::normalize(gn) - ref.normal);
                const double df = std::abs(double(fld[0]) - ref.field) / (1 + std::abs(ref.field));
                ASSERT_LT(dp, 1e-5) << "vertex " << i;
                ASSERT_LT(dn, 1e-4) << "vertex " << i;
                ASSERT_LT(df, 1e-5) << "vertex " << i;
                ASSERT_EQ(fld[1], float(i % batch + 1)) << "pick id of vertex " << i;
                worstPosition = std::max(worstPosition, dp);
                worstNormal = std::max(worstNormal, dn);
                worstField = std::max(worstField, df);
            }
        }
    }
    std::printf("GPU vs CPU: worst position %.3g of l, normal %.3g, field %.3g (%s)\n", worstPosition, worstNormal,
                worstField, caps.version.c_str());
}
