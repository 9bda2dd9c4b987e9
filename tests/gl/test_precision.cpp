// What a GLES2 GPU may lack that llvmpipe has (issue 35, classes 8 and 9): highp in the
// fragment stage (Mali-400/450: no GL_FRAGMENT_PRECISION_HIGH, and `precision highp float`
// does not compile there) and 32-bit indices (a body mesh of more than 65535 vertices).
// The fragment stage is imitated by rewriting every fragment source before it is compiled
// (gl_objects.hpp: setFragmentSourceRewrite): the macro named out of existence, and highp
// either refused (an unknown word, as that compiler refuses it) or turned into mediump.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "chain/body_mesh.hpp"
#include "chain/demo_chain.hpp"
#include "render/body_renderer.hpp"
#include "image/image.hpp"
#include "render/image_overlay.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"
#include "shaders/embedded_shaders.hpp"
#include "support/body_types.hpp"
#include "support/gl_context.hpp"
#include "viewer/viewer.hpp"

using namespace stripview;
using stripview::test::headlessContext;

namespace {

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
    return s;
}

std::string withoutHighpMacro(std::string_view source) {
    return replaceAll(std::string(source), "GL_FRAGMENT_PRECISION_HIGH", "NO_FRAGMENT_PRECISION_HIGH");
}
// A highp the preprocessor leaves in fails to compile, as on Mali-400.
std::string highpRefused(std::string_view source) {
    return replaceAll(withoutHighpMacro(source), "highp", "highp_not_supported_in_the_fragment_stage");
}
// Every float of the fragment stage mediump.
std::string highpAsMediump(std::string_view source) {
    return replaceAll(withoutHighpMacro(source), "highp", "mediump");
}

// The rewrite for one test's lifetime.
class FragmentRewrite {
public:
    explicit FragmentRewrite(ShaderSourceRewrite r) { setFragmentSourceRewrite(r); }
    ~FragmentRewrite() { setFragmentSourceRewrite(nullptr); }
    FragmentRewrite(const FragmentRewrite&) = delete;
    FragmentRewrite& operator=(const FragmentRewrite&) = delete;
};

std::vector<DeformOptions> everyKinematics() {
    std::vector<DeformOptions> all;
    for (KinematicsMode mode : {KinematicsMode::Exact, KinematicsMode::Simplified})
        for (bool rigid : {true, false})
            for (NormalMode normal : {NormalMode::Exact, NormalMode::Rotated}) all.push_back({mode, rigid, normal});
    return all;
}

// Every program of the strip and body renderers, the overlay's and the tests' own.
void linkEveryProgram(const GlCaps& caps) {
    StripRenderer strips(caps);
    for (const DeformOptions& k : everyKinematics()) {
        for (bool field : {false, true}) strips.program({k, DeformPath::Gpu, ShaderPass::Shade, field});
        strips.program({k, DeformPath::Gpu, ShaderPass::Pick});
        for (ParityOutput out : {ParityOutput::Position, ParityOutput::Normal, ParityOutput::Field})
            strips.program({k, DeformPath::Gpu, ShaderPass::Parity, false, out});
    }
    for (bool field : {false, true}) strips.program({{}, DeformPath::Cpu, ShaderPass::Shade, field});
    BodyRenderer bodies(caps);
    for (bool clip : {false, true}) {
        for (bool field : {false, true}) bodies.program({BodyPass::Shade, field, clip});
        bodies.program({BodyPass::Pick, false, clip});
    }
    for (BodyParityOutput out : {BodyParityOutput::Position, BodyParityOutput::Normal})
        bodies.program({BodyPass::Parity, false, false, out});
    ImageOverlay overlay(caps);
    Program::link(shaders::test_solid_vert, shaders::test_solid_frag, {{"a_position", 0}});
}

// A flat rectangle in z = 0 facing +z: x -0.4 l .. 0.4 l, y -0.3 l .. 0.3 l.
Mesh flatPlate(double l) {
    Mesh m;
    const float x = float(0.4 * l), y = float(0.3 * l);
    m.positions = {{-x, -y, 0}, {x, -y, 0}, {x, y, 0}, {-x, y, 0}};
    m.normals.assign(4, {0, 0, 1});
    m.texcoords = {{0.1f, 0}, {0.9f, 0}, {0.9f, 1}, {0.1f, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

// The 24-bit id of a pick image's pixel (x right, y up from the bottom, as GL counts).
long idAt(const Image& img, int x, int y) {
    const unsigned char* p = &img.rgba[(size_t(img.height - 1 - y) * size_t(img.width) + size_t(x)) * 4];
    return long(p[0]) + 256L * p[1] + 65536L * p[2];
}

// Pixels of a pick image with id `id`.
int pixelsOfId(const Image& img, long id) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) n += idAt(img, x, y) == id;
    return n;
}

}  // namespace

TEST(Precision, EveryProgramCompilesWithoutFragmentHighp) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    FragmentRewrite rewrite(highpRefused);
    EXPECT_NO_THROW(linkEveryProgram(caps));
    // The control: a fragment stage that asks for highp unconditionally is refused here.
    EXPECT_THROW(Program::link(shaders::test_solid_vert, "precision highp float;\nvoid main() { gl_FragColor = vec4(1.0); }\n"),
                 GlError);
}

// 10 000 plates in a 100 x 100 grid, 4 x 4 pixels each, and a row of 100 bodies picked after
// them (ids 10 001 .. 10 100): each cell's centre names its own plate or body, with every
// float of the fragment stage mediump (a mediump id is exact only up to 2048).
TEST(Precision, PickIdsAreExactWithAMediumpFragmentStage) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    FragmentRewrite rewrite(highpAsMediump);
    constexpr int kCols = 100, kRows = 100, kCell = 4, kPlates = kCols * kRows, kBodies = kCols;
    StripRenderer strips(caps);
    strips.addMesh(flatPlate(1.0), 1.0);
    StripDraw draw;
    for (int i = 0; i < kPlates; ++i) {
        StripState s = restState(1.0);
        const glm::dvec3 at(i % kCols + 0.5, i / kCols + 0.5, 0);
        s.A += at, s.B += at;
        draw.states.push_back(s);
    }
    draw.meshOfStrip.assign(size_t(kPlates), 0);

    BodyType square;
    square.name = "square";
    square.kind = BodyKind::Mesh;
    square.vertices = {{-0.3f, -0.3f, 0}, {0.3f, -0.3f, 0}, {0.3f, 0.3f, 0}, {-0.3f, 0.3f, 0}};
    square.triangles = {0, 1, 2, 0, 2, 3};
    BodyRenderer bodies(caps);
    bodies.addMesh(makeBodyMesh(square));
    BodyDraw bodyDraw;
    for (int j = 0; j < kBodies; ++j) {
        BodyPose p;
        p.position = {j + 0.5, kRows + 0.5, 0};
        bodyDraw.poses.push_back(p);
    }
    bodyDraw.meshOfBody.assign(size_t(kBodies), 0);
    bodyDraw.firstPickId = kPlates;

    RenderTarget target(caps, kCols * kCell, (kRows + 1) * kCell, 1);
    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ViewParams view;
    view.projection = glm::ortho(0.0f, float(kCols), 0.0f, float(kRows + 1), -10.0f, 10.0f);
    view.viewport = {target.width(), target.height()};
    strips.drawPickIds(draw, LayerStyle{}, view);
    BodyStyle style;
    style.cullBackFaces = false;
    style.clip = true;  // pick.frag with CLIP_PLANE too; the plane keeps everything
    style.clipPlane = {0, 0, 1, 5};
    bodies.drawPickIds(bodyDraw, style, view);
    const Image img = target.readPixels();

    int wrong = 0;
    for (int i = 0; i < kPlates + kBodies; ++i) {
        const int x = (i % kCols) * kCell + kCell / 2, y = (i / kCols) * kCell + kCell / 2;
        const long id = idAt(img, x, y);
        if (id != i + 1 && ++wrong <= 5) ADD_FAILURE() << "cell " << i << " picks as id " << id << ", not " << i + 1;
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(idAt(img, 9999 % kCols * kCell + 2, 9999 / kCols * kCell + 2), 10000) << "plate 9 999";
    EXPECT_EQ(idAt(img, 0, 0), 0) << "the background between the cells";
}

// The viewer's whole picture (strips, field colours, the undeformed overlay, cut pulleys,
// pins) and a pick with a mediump fragment stage: the same thing picked, the same picture.
TEST(Precision, TheViewerDrawsAndPicksWithAMediumpFragmentStage) {
    constexpr int kW = 320, kH = 200;
    platform::Surface ctx = headlessContext(kW, kH);
    const GlCaps caps = detectCaps(ctx.procAddress());
    DemoParams demo;
    demo.links = 50;
    demo.frames = 4;
    struct Drawn {
        Image image;
        int plate = -1, body = -1;
    };
    // The picture, and a pick at the first pixel of the chain on the middle row.
    auto draw = [&]() {
        Viewer viewer(ctx.procAddress(), {});
        viewer.open(std::make_unique<DemoChain>(demo), "demo");
        EXPECT_EQ(viewer.setState("field=1&overlay=1&pulleys=cut"), "");
        viewer.finishScan();
        RenderTarget target(caps, kW, kH, 1);
        viewer.redraw({target.framebuffer(), kW, kH});
        Drawn d;
        d.image = target.readPixels();
        for (int x = 0; x < kW; ++x) {
            const unsigned char* p = &d.image.rgba[(size_t(kH / 2) * kW + size_t(x)) * 4];
            if (p[0] < 200 || p[1] < 200 || p[2] < 200) {
                d.plate = viewer.pick(x + 2, kH / 2);
                d.body = viewer.status().pickedBody;
                break;
            }
        }
        return d;
    };
    const Drawn highp = draw();
    Drawn mediump;
    {
        FragmentRewrite rewrite(highpAsMediump);
        mediump = draw();
    }
    EXPECT_TRUE(highp.plate >= 0 || highp.body >= 0) << "nothing picked on the middle row";
    EXPECT_EQ(mediump.plate, highp.plate);
    EXPECT_EQ(mediump.body, highp.body);
    const ImageDiff d = compareImages(highp.image, mediump.image, 8);
    EXPECT_LT(d.differingPixels, kW * kH / 100) << "max channel difference " << d.maxChannelDiff;
}

// A body mesh beyond one draw of 16-bit indices (a dome of 64 800 facets: 194 032 vertices) is
// drawn in parts: seen from above, its pick image covers what a coarser dome's (48 600
// vertices, one part) does, whole and cut in half, instanced or replicated, and it counts as
// one body.
TEST(BodyMeshes, OneBeyondSixteenBitIndicesIsDrawnWhole) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    const Mesh fine = makeBodyMesh(test::dome(181)), coarse = makeBodyMesh(test::dome(91));
    ASSERT_GT(fine.vertexCount(), 3 * kMaxShortIndexVertices - 3000);  // three parts
    ASSERT_LE(coarse.vertexCount(), kMaxShortIndexVertices);
    RenderTarget target(caps, 200, 200, 1);
    ViewParams view;
    view.projection = glm::ortho(-0.02f, 0.02f, -0.02f, 0.02f, -1.0f, 1.0f);
    view.viewport = {200, 200};
    for (bool replicated : {false, true})
        for (bool cut : {false, true}) {
            SCOPED_TRACE(std::string(replicated ? "replicated" : "instanced") + (cut ? ", cut" : ""));
            RendererOptions options;
            options.forceReplicated = replicated;
            BodyRenderer bodies(caps, options);
            EXPECT_EQ(bodies.addMesh(fine), 0u);
            EXPECT_EQ(bodies.addMesh(coarse), 1u);
            BodyStyle style;
            style.clip = cut;
            style.clipPlane = {1, 0, 0, 0};  // keeps x >= 0
            int covered[2] = {};
            for (uint32_t mesh : {0u, 1u}) {
                BodyDraw d;
                d.poses.resize(1);
                d.meshOfBody = {mesh};
                target.bind();
                glClearColor(0, 0, 0, 0);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                const DrawStats stats = bodies.drawPickIds(d, style, view);
                EXPECT_EQ(stats.bodies, 1u);
                EXPECT_GE(stats.drawCalls, mesh == 0 ? 3 : 1);
                covered[mesh] = pixelsOfId(target.readPixels(), 1);
            }
            const int square = 150 * 150 / (cut ? 2 : 1);  // 3 cm of the 4 cm view
            EXPECT_NEAR(covered[0], square, square / 50);
            EXPECT_NEAR(covered[0], covered[1], 200);
        }
}

// A mesh body whose triangles are all degenerate has no mesh to draw: it takes an id and draws
// nothing, the next mesh as before.
TEST(BodyMeshes, AnEmptyOneDrawsNothing) {
    platform::Surface ctx = headlessContext();
    const GlCaps caps = detectCaps(ctx.procAddress());
    BodyRenderer bodies(caps);
    EXPECT_EQ(bodies.addMesh(Mesh{}), 0u);
    EXPECT_EQ(bodies.addMesh(makeBodyMesh(test::dome(11))), 1u);
    BodyDraw d;
    d.poses.resize(2);
    d.meshOfBody = {0, 1};
    RenderTarget target(caps, 64, 64, 1);
    target.bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ViewParams view;
    view.projection = glm::ortho(-0.02f, 0.02f, -0.02f, 0.02f, -1.0f, 1.0f);
    const DrawStats stats = bodies.drawPickIds(d, BodyStyle{}, view);
    EXPECT_EQ(stats.bodies, 1u);
    const Image img = target.readPixels();
    EXPECT_EQ(pixelsOfId(img, 1), 0);
    EXPECT_GT(pixelsOfId(img, 2), 1000);
}
