// Offscreen rendering of a Scene through the headless platform: what `stripview render`,
// `stripview gallery` and the image tests all call.
#pragma once

#include <string>

#include "app/scene.hpp"
#include "render/gl_caps.hpp"
#include "render/image.hpp"

namespace stripview::app {

struct RenderSettings {
    DeformPath path = DeformPath::Gpu;
    int samples = 4;            // antialiasing: MSAA where the context has it, else supersampling
    CapsOverrides caps;         // e.g. force the GLES2 minimum of 128 uniform vectors
    bool forceReplicated = false;
};

struct RenderReport {
    std::string context;   // GL version and renderer
    std::string batching;  // StripRenderer::describe()
    DrawStats stats;       // all layers together
};

// The bounds of the deformed strips of every layer (vertices sampled from the mesh).
Bounds sceneBounds(const Scene& scene);

// The camera the scene asks for at its image aspect (fitted, or as given).
Camera sceneCamera(const Scene& scene);

// Throws platform::PlatformError / GlError when GL fails (never returns a black image).
Image renderSceneOffscreen(const Scene& scene, const RenderSettings& settings, RenderReport* report = nullptr);

// The renderer's view of `camera` at the scene's aspect, origin at the camera target: what
// drawScene draws with, for extra passes over the same picture (picking, a highlight).
ViewParams sceneView(const Scene& scene, const Camera& camera);

// What drawScene does to the bound framebuffer before it draws.
enum class SceneClear {
    Background,  // colour to scene.background, depth to 1: a picture of its own (the CLI, the
                 // viewers, the goldens)
    None,        // nothing: the strips go over what is there, hidden by what its depth buffer
                 // holds (a guest in another program's frame)
};

// Draws the scene's layers with an existing renderer into the bound framebuffer, through its
// viewport: opaque layers first, then translucent ones. The renderer itself never clears
// (strip_renderer.hpp, "In someone else's GL frame"); `clear` is the caller's choice, and a
// Background clear follows the colour/depth masks and scissor the caller has set, like any
// glClear. Leaves the GL state as it was (the clear colour too).
DrawStats drawScene(StripRenderer& renderer, const Scene& scene, const Camera& camera, DeformPath path,
                    SceneClear clear = SceneClear::Background);

}  // namespace stripview::app
