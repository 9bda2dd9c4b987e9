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

// Uploads the scene's meshes with their levels of detail; mesh i of the scene is mesh i of
// the renderer when it had none before. Empty meshes (plateMeshes' unused types) are left
// out, as chainFrame leaves them out of its scene.
void addSceneMeshes(StripRenderer& renderer, const std::vector<SceneMesh>& meshes);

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

// The compare layouts (viewer/compare.hpp makes their scenes). Overlay: A's scene (cleared as `clear` says, with `bodies`), then the ghost over it, into the bound
// framebuffer with A's camera; the GL state left as drawScene leaves it.
DrawStats drawOverlay(StripRenderer& renderer, BodyRenderer* bodies, const Scene& a, const Scene& ghost,
                      const Camera& camera, DeformPath path, SceneClear clear = SceneClear::Background);

// Both runs into the bound framebuffer: the viewport the caller set split in two, A in the
// left half and B in the right, each cleared to its background inside its half only (the
// scissor test), one camera; the viewport and scissor are put back as the caller had them.
// The scenes' sizes are their halves' (their aspect).
DrawStats drawSideBySide(StripRenderer& renderer, BodyRenderer* bodies, const Scene& a, const Scene& b,
                         const Camera& camera, DeformPath path = DeformPath::Gpu);

}  // namespace stripview
