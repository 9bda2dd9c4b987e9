// The renderer as a guest in a GL frame it does not own (an embedding program's context):
// it checks GL errors only when asked (gl_caps.hpp: glChecks), puts back every piece of state
// it changes (strip_renderer.hpp lists them) and clears nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

#include "app/render_scene.hpp"
#include "app/scene.hpp"
#include "platform/context.hpp"
#include "render/gl_caps.hpp"
#include "render/render_target.hpp"
#include "render/strip_renderer.hpp"

using namespace stripview;

namespace {

// Every GL test in this binary draws with the per-draw checks on, and so do the stripview
// processes the CLI tests start (they inherit the environment).
const bool kChecksOn = [] {
    setGlChecks(true);
    setenv("STRIPVIEW_GL_CHECKS", "1", 1);
    return true;
}();

// Two bent strips side by side in a 64 x 48 picture, opaque, field colours.
app::Scene smallScene() {
    Json doc = Json::parse(R"({"mesh": {"kind": "box", "l": 1, "end": 0.2, "width": 0.25, "thickness": 0.04,
                               "segments": 16},
                               "strips": [{"A": [-0.5, 0, 0], "B": [0.5, 0, 0], "phi0": 0, "phi1": 0.3,
                                           "du0": 0.1, "du1": 0},
                                          {"A": [-0.5, 0.6, 0], "B": [0.5, 0.6, 0.1], "phi0": -0.2, "phi1": 0,
                                           "du0": 0, "du1": 0}],
                               "field": {"colormap": "coolwarm", "range": [0, 1]},
                               "camera": {"direction": [0.3, -1, 1.2]}, "width": 64, "height": 48})");
    return app::parseScene(doc, "guest");
}

class Guest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(kChecksOn && glChecks());
        platform::ContextOptions o;
        context.emplace(platform::Context::create(o));
        caps = detectCaps(context->procAddress());
        scene = smallScene();
        renderer.emplace(caps);
        for (const app::SceneMesh& m : scene.meshes) renderer->addMesh(m.mesh, m.l);
        target.emplace(caps, scene.width, scene.height, 1);
        target->bind();
    }
    void TearDown() override { setGlChecks(true); }

    std::optional<platform::Context> context;
    GlCaps caps;
    app::Scene scene;
    std::optional<StripRenderer> renderer;
    std::optional<RenderTarget> target;
};

}  // namespace

// With the checks off a draw never calls glGetError: an error flag the host left pending is
// still there for the host afterwards. With them on, the draw reports it.
TEST_F(Guest, DrawsLeaveTheHostsErrorFlagsUnlessChecking) {
    const ViewParams view = app::sceneView(scene, app::sceneCamera(scene));
    setGlChecks(false);
    glBindBuffer(0x1234, 0);  // GL_INVALID_ENUM, the host's
    renderer->draw(scene.strips, scene.layers.front().style, scene.field, view);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    setGlChecks(true);
    glBindBuffer(0x1234, 0);
    try {
        renderer->draw(scene.strips, scene.layers.front().style, scene.field, view);
        ADD_FAILURE() << "no GlError";
    } catch (const GlError& e) {
        EXPECT_EQ(std::string(e.what()), "draw strips: GL_INVALID_ENUM");
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}
