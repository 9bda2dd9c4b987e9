// body.vert on Mesa llvmpipe: GPU/CPU parity of the rigid placement through real readback,
// the GLES2 uniform budget at 128 vectors, and the same picture with and without instancing.
#include <gtest/gtest.h>

#include <random>

#include "chain/body_mesh.hpp"
#include "chain/demo_chain.hpp"
#include "platform/surface.hpp"
#include "render/body_renderer.hpp"
#include "image/image.hpp"
#include "render/packing.hpp"
#include "render/render_target.hpp"
#include "viewer/chain_view.hpp"
#include "viewer/draw_scene.hpp"
#include "support/gl_context.hpp"

using namespace stripview;
using stripview::test::headlessContext;

namespace {

int activeVertexRows(const Program& p) {
    int rows = 0;
    GLint count = 0;
    glGetProgramiv(p.id(), GL_ACTIVE_UNIFORMS, &count);
    for (GLint i = 0; i < count; ++i) {
        char name[256];
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(p.id(), GLuint(i), sizeof name, nullptr, &size, &type, name);
        const std::string n = name;
        if (n.rfind("u_modelView", 0) == 0 || n.rfind("u_projection", 0) == 0 || n.rfind("u_bodies", 0) == 0)
            rows += size * (type == GL_FLOAT_MAT4 ? 4 : 1);
    }
    return rows;
}

}  // namespace

TEST(BodyShader, SmallestBatchFitsTheGles2UniformMinimum) {
    platform::Surface ctx = headlessContext();
    CapsOverrides o;
    o.maxVertexUniformVectors = 128;
    const GlCaps caps = detectCaps(ctx.procAddress(), o);
    BodyRenderer r(caps);
    EXPECT_EQ(r.batchSize(), bodiesPerBatch(128));
    EXPECT_EQ(r.batchSize(), 40);
    for (const BodyPass pass : {BodyPass::Shade, BodyPass::Pick})
        for (bool clip : {false, true}) {
            const int rows = activeVertexRows(r.program({pass, pass == BodyPass::Shade, clip}).program);
            EXPECT_EQ(rows, kGlobalBodyUniformRows + r.batchSize() * kRowsPerBody);
            EXPECT_LE(rows, 128);
        }
}

// Every vertex of random poses through the real body.vert, read back from a float target,
// against placePoint and the rotated normal in double.
TEST(BodyShader, ParityWithTheCppPlacement) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    if (!caps.floatRenderTarget) GTEST_SKIP() << "no float render target in this context: " << caps.version;
    BodyRenderer renderer(caps);
    constexpr int W = 64, H = 64, kVertices = W * H, kBatch = 32;
    FloatTarget target(caps, W, H);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<BodyPose> poses(kBatch);
    std::vector<float> packed(size_t(kBatch) * kFloatsPerBody);
    for (int b = 0; b < kBatch; ++b) {
        poses[size_t(b)].position = {0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)};
        poses[size_t(b)].orientation = glm::normalize(glm::dquat(u(rng), u(rng), u(rng), u(rng)));
        poses[size_t(b)].field = 100 * u(rng);
        packBody(poses[size_t(b)], glm::dvec3(0), uint32_t(b + 1), &packed[size_t(b) * kFloatsPerBody]);
    }
    std::vector<float> attribs;  // position 3, normal 3, slot 1, pixel 2
    std::vector<glm::dvec3> points, normals;
    for (int i = 0; i < kVertices; ++i) {
        const glm::dvec3 p = glm::dvec3(glm::vec3(0.01 * u(rng), 0.01 * u(rng), 0.02 * u(rng)));
        const glm::dvec3 n = glm::dvec3(glm::vec3(glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)))));
        points.push_back(p);
        normals.push_back(n);
        const float px = (2.0f * float(i % W) + 1.0f) / W - 1.0f, py = (2.0f * float(i / W) + 1.0f) / H - 1.0f;
        attribs.insert(attribs.end(), {float(p.x), float(p.y), float(p.z), float(n.x), float(n.y), float(n.z),
                                       float(i % kBatch), px, py});
    }
    Buffer vbo = Buffer::create();
    vbo.upload(GL_ARRAY_BUFFER, attribs.data(), attribs.size() * sizeof(float), GL_STATIC_DRAW);
    const GLuint locs[] = {0, 1, 3, 4};
    const int sizes[] = {3, 3, 1, 2};
    size_t offset = 0;
    for (int a = 0; a < 4; ++a) {
        glEnableVertexAttribArray(locs[a]);
        glVertexAttribPointer(locs[a], sizes[a], GL_FLOAT, GL_FALSE, 9 * sizeof(float),
                              reinterpret_cast<const void*>(offset * sizeof(float)));
        offset += size_t(sizes[a]);
    }
    std::vector<float> out[2];
    const BodyParityOutput outputs[2] = {BodyParityOutput::Position, BodyParityOutput::Normal};
    for (int k = 0; k < 2; ++k) {
        const auto& p = renderer.program({BodyPass::Parity, false, false, outputs[k]});
        p.program.use();
        const glm::mat4 identity(1.0f);
        glUniformMatrix4fv(p.uniforms.modelView, 1, GL_FALSE, &identity[0][0]);
        glUniform4fv(p.uniforms.bodies, kBatch * kRowsPerBody, packed.data());
        target.bind();
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_DEPTH_TEST);
        glDrawArrays(GL_POINTS, 0, kVertices);
        checkGl("body parity draw");
        out[k] = target.readFloats();
    }
    for (GLuint a : locs) glDisableVertexAttribArray(a);
    double worst = 0, worstNormal = 0;
    for (int i = 0; i < kVertices; ++i) {
        const int row = H - 1 - i / W, col = i % W;
        const float* pos = &out[0][size_t(row * W + col) * 4];
        const float* nrm = &out[1][size_t(row * W + col) * 4];
        ASSERT_EQ(pos[3], 1.0f) << "vertex " << i << " was not rasterised";
        const BodyPose& pose = poses[size_t(i % kBatch)];
        const glm::dvec3 ref = placePoint(pose, points[size_t(i)]);
        const glm::dvec3 refN = pose.orientation * normals[size_t(i)];
        const double dp = glm::length(glm::dvec3(pos[0], pos[1], pos[2]) - ref);
        const double dn = glm::length(glm::dvec3(nrm[0], nrm[1], nrm[2]) - refN);
        ASSERT_LT(dp, 1e-7) << "vertex " << i;  // metres: float at 0.07 m
        ASSERT_LT(dn, 1e-5) << "vertex " << i;
        worst = std::max(worst, dp);
        worstNormal = std::max(worstNormal, dn);
    }
    std::printf("body.vert vs C++: worst position %.3g m, normal %.3g (%s)\n", worst, worstNormal, caps.version.c_str());
}

// The demo's pins and sheaves draw the same pixels at 128 vectors without instancing (many
// small batches, replicated meshes) as in the default batching.
TEST(BodyShader, SamePictureAtTheGles2MinimumWithoutInstancing) {
    constexpr int W = 320, H = 200;
    platform::Surface ctx = headlessContext(W, H);
    DemoParams p;
    p.links = 50;
    p.platesAcross = 2;
    p.frames = 2;
    DemoChain demo(p);
    ChainView view;
    view.width = W;
    view.height = H;
    view.pulleys = PulleyDisplay::Opaque;
    FrameCache cache;
    const std::vector<Mesh> bodies = bodyMeshes(demo.info());
    ChainFrame frame = chainFrame(demo, "demo", 0, view, cache, plateMeshes(demo.info(), "coarse"), nullptr, &bodies);
    frame.scene.layers.clear();  // the bodies alone
    Image images[2];
    for (int k = 0; k < 2; ++k) {
        CapsOverrides o;
        if (k == 1) {
            o.maxVertexUniformVectors = 128;
            o.disableInstancing = true;
        }
        const GlCaps caps = detectCaps(ctx.procAddress(), o);
        StripRenderer strips(caps);
        BodyRenderer b(caps);
        for (const Mesh& m : bodies) b.addMesh(m);
        if (k == 1) {
            EXPECT_FALSE(b.instanced());
            EXPECT_EQ(b.batchSize(), 40);
        }
        RenderTarget target(caps, W, H, 1);
        target.bind();
        const DrawStats s = drawScene(strips, frame.scene, sceneCamera(frame.scene), DeformPath::Gpu,
                                      SceneClear::Background, &b);
        EXPECT_EQ(s.bodies, demo.info().bodyCount());
        if (k == 1) {
            EXPECT_GE(s.drawCalls, 4);  // 100 pins in batches of at most 40
        }
        images[k] = target.readPixels();
    }
    const ImageDiff d = compareImages(images[0], images[1], 0);
    EXPECT_EQ(d.differingPixels, 0);
    int drawn = 0;
    for (size_t i = 0; i < images[0].rgba.size(); i += 4) drawn += images[0].rgba[i] < 250;
    EXPECT_GT(drawn, 1000) << "the bodies are on the picture";
}

namespace body_shader_caps_copy {

int poisonCalls = 0;
void GL_APIENTRY poisonDivisor(GLuint, GLuint) { ++poisonCalls; }
void GL_APIENTRY poisonDrawElementsInstanced(GLenum, GLsizei, GLenum, const void*, GLsizei) { ++poisonCalls; }

}  // namespace body_shader_caps_copy

// The renderers keep their own copy of the caps they are made from. `StripRenderer
// r(detectCaps(p))` compiled when they held a reference, and every draw then read a dead
// temporary (AddressSanitizer: stack-use-after-scope). Here renderers made from temporaries
// draw the demo's plates and pins, and renderers whose caps object is changed after they were
// made (its GL entry points replaced by ones that count their calls) draw the same pixels as
// untouched ones and never call what the changed object holds.
TEST(BodyShader, RenderersKeepACopyOfTheCapsTheyAreMadeFrom) {
    using namespace body_shader_caps_copy;
    constexpr int W = 160, H = 100;
    platform::Surface ctx = headlessContext(W, H);
    DemoParams p;
    p.links = 50;
    p.platesAcross = 2;
    p.frames = 2;
    DemoChain demo(p);
    ChainView view;
    view.width = W;
    view.height = H;
    view.pulleys = PulleyDisplay::Opaque;
    FrameCache cache;
    const std::vector<Mesh> bodies = bodyMeshes(demo.info());
    const ChainFrame frame =
        chainFrame(demo, "demo", 0, view, cache, plateMeshes(demo.info(), "coarse"), nullptr, &bodies);
    const GlCaps caps = detectCaps(ctx.procAddress());
    const auto picture = [&](StripRenderer& strips, BodyRenderer& bodyRenderer) {
        for (const SceneMesh& m : frame.scene.meshes) strips.addMesh(m.mesh, m.l);
        for (const Mesh& m : bodies) bodyRenderer.addMesh(m);
        RenderTarget target(caps, W, H, 1);
        target.bind();
        drawScene(strips, frame.scene, sceneCamera(frame.scene), DeformPath::Gpu, SceneClear::Background,
                  &bodyRenderer);
        return target.readPixels();
    };
    StripRenderer referenceStrips(caps);
    BodyRenderer referenceBodies(caps);
    const Image reference = picture(referenceStrips, referenceBodies);

    StripRenderer stripsFromTemporary(detectCaps(ctx.procAddress()));
    BodyRenderer bodiesFromTemporary(detectCaps(ctx.procAddress()));
    GlCaps changed = detectCaps(ctx.procAddress());
    StripRenderer stripsFromChanged(changed);
    BodyRenderer bodiesFromChanged(changed);
    changed.vertexAttribDivisor = poisonDivisor;
    changed.drawElementsInstanced = poisonDrawElementsInstanced;
    changed.maxVertexUniformVectors = 0;
    const Image a = picture(stripsFromTemporary, bodiesFromChanged);
    const Image b = picture(stripsFromChanged, bodiesFromTemporary);

    EXPECT_EQ(poisonCalls, 0);
    EXPECT_EQ(compareImages(reference, a, 0).differingPixels, 0);
    EXPECT_EQ(compareImages(reference, b, 0).differingPixels, 0);
    int drawn = 0;
    for (size_t i = 0; i < reference.rgba.size(); i += 4) drawn += reference.rgba[i] < 250;
    EXPECT_GT(drawn, 1000) << "the chain is on the picture";
}
