// Drawing a Scene with an existing renderer into whatever framebuffer is bound: the camera
// fit, the view matrices, the layers in order. `stripview render`, both viewers and the tests
// draw through these; src/app/render_scene.hpp adds the offscreen context around them.
#pragma once

#include "render/camera.hpp"
#include "render/body_renderer.hpp"
#include "render/strip_renderer.hpp"
#include "viewer/scene.hpp"
#include "viewer/settings.hpp"

namespace stripview {

// The vertices a draw of the scene sends: every shown strip's mesh per layer, and every shown
// body's (pins and pulleys as the scene shows them). What a picture costs grows with it.
size_t drawnVertices(const Scene& scene);

// Uploads the scene's meshes with their levels of detail; mesh i of the scene is mesh i of
// the renderer when it had none before. Empty meshes (plateMeshes' unused types) are left
// out, as chainFrame leaves them out of its scene.
void addSceneMeshes(StripRenderer& renderer, const std::vector<SceneMesh>& meshes);

// The bounds of the deformed strips of every layer (vertices sampled from the mesh).
Bounds sceneBounds(const Scene& scene);

// The camera the scene asks for at its image aspect (fitted, or as given).
Camera sceneCamera(const Scene& scene);

// `camera` with near and far planes around a scene of this radius, as cameraFrom(Orbit) sets
// them: what a camera given as eye/target/up (a view state) is drawn with.
Camera clippedCamera(Camera camera, double sceneRadius);

// A view state's camera (clipped to the scene) and picked plate applied to a chain frame's
// scene, as the viewer draws them: what `stripview render --state` renders.
void applyViewCamera(Scene& scene, const ViewSettings& s);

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

// Draws the scene's layers (opaque first, then translucent) and the highlighted strip into the
// bound framebuffer, through the viewport the caller has set. The renderer itself never clears
// (render/strip_renderer.hpp, "In someone else's GL frame"); `clear` is the caller's choice,
// and a Background clear follows the colour/depth masks and scissor the caller has set, like
// any glClear. Leaves the GL state as it was (the clear colour too).
// `bodies` draws scene.bodies (pins with the opaque layers, pulleys per their display, the
// translucent ones after everything opaque); without one they are left out.
DrawStats drawScene(StripRenderer& renderer, const Scene& scene, const Camera& camera, DeformPath path,
                    SceneClear clear = SceneClear::Background, BodyRenderer* bodies = nullptr);

// The pick pass of a whole scene into the bound framebuffer (cleared to id 0): plate i as
// i + 1, body j as plateCount + j + 1, as drawScene shows them.
void drawScenePickIds(StripRenderer& renderer, BodyRenderer* bodies, const Scene& scene, const Camera& camera);

// The style of the pins or the pulleys of a scene (BodyStyle) for this camera.
BodyStyle bodyStyle(const Scene& scene, bool pulleys, const Camera& camera);

}  // namespace stripview
