#include "viewer/draw_scene.hpp"

#include <algorithm>



namespace stripview {

namespace {

// The selected strips: each drawn over itself, translucent (StripRenderer offsets translucent layers
// towards the eye, so it wins the depth test on the plate itself).
constexpr glm::vec4 kHighlight{1.0f, 0.42f, 0.05f, 0.6f};

// `first`: the first layer's prepared strips, whose style and frames the highlights take (the
// states, even where that layer draws the rest shape: then the draw prepares its strips).
DrawStats drawHighlights(StripRenderer& renderer, const Scene& scene, const PreparedStrips& first,
                         const ViewParams& view, DeformPath path) {
    if (scene.layers.empty()) return {};
    StripDraw some;
    std::vector<size_t> which;
    for (int h : scene.highlights) {
        const size_t i = size_t(h);
        if (h < 0 || i >= scene.strips.states.size()) continue;
        if (!scene.strips.visible.empty() && !scene.strips.visible[i]) continue;
        which.push_back(i);
        some.states.push_back(scene.strips.states[i]);
        some.meshOfStrip.push_back(scene.strips.meshOfStrip[i]);
    }
    if (which.empty()) return {};
    LayerStyle style = scene.layers.front().style;
    style.fieldColors = false;
    style.color = kHighlight;
    if (scene.layers.front().rest) return renderer.draw(some, style, scene.field, view, path);
    return renderer.draw(some, preparedSubset(first, which), style, scene.field, view, path);
}

// Puts the host's clear colour back, unless the renderer's context is the front end's own
// (RendererOptions::ownsContext): the query would wait for the GPU in a browser.
void clearToBackground(const glm::vec4& background, bool ownsContext) {
    GLfloat previous[4] = {0, 0, 0, 0};
    if (!ownsContext) glGetFloatv(GL_COLOR_CLEAR_VALUE, previous);
    glClearColor(background.r, background.g, background.b, background.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!ownsContext) glClearColor(previous[0], previous[1], previous[2], previous[3]);
}

}  // namespace

void addSceneMeshes(StripRenderer& renderer, const std::vector<SceneMesh>& meshes) {
    for (const SceneMesh& m : meshes) {
        if (m.mesh.vertexCount() == 0) continue;  // a type no plate uses (plateMeshes): not in the scene
        const uint32_t id = renderer.addMesh(m.mesh, m.l);
        for (const PlateLevel& lv : m.coarser)
            renderer.addLevel(id, lv.mesh, lv.outlineError,
                              lv.options.outline == PlateOutlineKind::NoWindowPolygon ? StripRenderer::LevelShape::Simpler
                                                                                     : StripRenderer::LevelShape::Same);
    }
}

ViewParams sceneView(const Scene& scene, const Camera& camera) {
    ViewParams view;
    view.origin = camera.target;
    view.modelView = viewMatrix(camera, view.origin);
    view.projection = projectionMatrix(camera, double(scene.width) / scene.height);
    view.viewport = {scene.width, scene.height};
    return view;
}

DrawStats drawScene(StripRenderer& renderer, const Scene& scene, const Camera& camera, DeformPath path,
                    SceneClear clear, BodyRenderer* bodies) {
    ViewParams view = sceneView(scene, camera);
    // The level of detail counts the pixels drawn, which a supersampled target (ES 2) has more
    // of than the scene's image: the caller's viewport says (a state query, no stall).
    GLint viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, viewport);
    if (viewport[2] > 0 && viewport[3] > 0) view.viewport = {viewport[2], viewport[3]};
    if (clear == SceneClear::Background) clearToBackground(scene.background, renderer.options().ownsContext);
    std::vector<PreparedStrips> scratch;
    const std::vector<PreparedStrips>& prepared = preparedLayers(scene, scratch);
    StripDraw rest;
    for (const SceneLayer& layer : scene.layers)
        if (layer.rest && rest.states.empty()) {
            rest = scene.strips;
            rest.states = restStates(scene);
        }
    BodyDraw groups[2];
    BodyStyle styles[2];
    if (bodies)
        for (int pulleys = 0; pulleys < 2; ++pulleys) {
            groups[pulleys] = bodyGroup(scene.bodies, bool(pulleys));
            styles[pulleys] = bodyStyle(scene, bool(pulleys), camera);
        }
    DrawStats stats;
    // Opaque layers first: translucent ones blend over them without writing depth.
    for (int translucent = 0; translucent < 2; ++translucent) {
        for (size_t k = 0; k < scene.layers.size(); ++k) {
            const SceneLayer& layer = scene.layers[k];
            if ((layer.style.color.a < 1.0f) == bool(translucent))
                stats.add(renderer.draw(layer.rest ? rest : scene.strips, prepared[k], layer.style, scene.field, view,
                                        path));
        }
        for (int g = 0; g < 2 && bodies; ++g)
            if ((styles[g].color.a < 1.0f) == bool(translucent) && !groups[g].poses.empty())
                stats.add(bodies->draw(groups[g], styles[g], scene.bodies.field, view));
    }
    if (!scene.highlights.empty() && !prepared.empty()) stats.add(drawHighlights(renderer, scene, prepared.front(), view, path));
    return stats;
}

void drawScenePickIds(StripRenderer& renderer, BodyRenderer* bodies, const Scene& scene, const Camera& camera) {
    const ViewParams view = sceneView(scene, camera);
    clearToBackground(glm::vec4(0.0f), renderer.options().ownsContext);
    if (!scene.layers.empty()) {
        std::vector<PreparedStrips> scratch;
        const std::vector<PreparedStrips>& prepared = preparedLayers(scene, scratch);
        const SceneLayer& first = scene.layers.front();
        // A first layer of the rest shape picks the plates where they are drawn (as before:
        // the states, at its zoom).
        if (first.rest) renderer.drawPickIds(scene.strips, first.style, view);
        else renderer.drawPickIds(scene.strips, prepared.front(), first.style, view);
    }
    if (!bodies) return;
    for (int pulleys = 0; pulleys < 2; ++pulleys) {
        const BodyStyle style = bodyStyle(scene, bool(pulleys), camera);
        if (style.color.a < 1.0f) continue;  // see-through: picks what is behind
        const BodyDraw d = bodyGroup(scene.bodies, bool(pulleys));
        if (!d.poses.empty()) bodies->drawPickIds(d, style, view);
    }
}

DrawStats drawOverlay(StripRenderer& renderer, BodyRenderer* bodies, const Scene& a, const Scene& ghost,
                      const Camera& camera, DeformPath path, SceneClear clear) {
    DrawStats stats = drawScene(renderer, a, camera, path, clear, bodies);
    stats.add(drawScene(renderer, ghost, camera, path, SceneClear::None, nullptr));
    return stats;
}

DrawStats drawSideBySide(StripRenderer& renderer, BodyRenderer* bodies, const Scene& a, const Scene& b,
                         const Camera& camera, DeformPath path) {
    GLint viewport[4], scissor[4];
    glGetIntegerv(GL_VIEWPORT, viewport);  // the area to split: a supersampled target's is k times the image
    glGetIntegerv(GL_SCISSOR_BOX, scissor);
    const GLboolean scissorOn = glIsEnabled(GL_SCISSOR_TEST);
    const int x = viewport[0], y = viewport[1], width = viewport[2], height = viewport[3];
    const int half = std::max(1, width / 2);
    glEnable(GL_SCISSOR_TEST);
    DrawStats stats;
    const struct {
        const Scene& scene;
        int x, w;
    } sides[] = {{a, x, half}, {b, x + half, std::max(1, width - half)}};
    for (const auto& side : sides) {
        glViewport(side.x, y, side.w, height);
        glScissor(side.x, y, side.w, height);
        stats.add(drawScene(renderer, side.scene, camera, path, SceneClear::Background, bodies));
    }
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glScissor(scissor[0], scissor[1], scissor[2], scissor[3]);
    if (!scissorOn) glDisable(GL_SCISSOR_TEST);
    return stats;
}

}  // namespace stripview
