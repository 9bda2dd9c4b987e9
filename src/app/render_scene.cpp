#include "app/render_scene.hpp"

#include <algorithm>

#include "platform/surface.hpp"
#include "render/render_target.hpp"

namespace stripview::app {

Bounds sceneBounds(const Scene& scene) {
    Bounds b;
    for (size_t i = 0; i < scene.strips.states.size(); ++i) {
        const SceneMesh& m = scene.meshes.at(scene.strips.meshOfStrip[i]);
        const size_t n = m.mesh.vertexCount();
        const size_t step = std::max<size_t>(1, n / 64);
        for (const SceneLayer& layer : scene.layers) {
            const StripState& state = layer.rest ? restState(m.l) : scene.strips.states[i];
            const StripFrame<double> f = prepareStrip(state, m.l, layer.style.zoom);
            for (size_t v = 0; v < n; v += step)
                b.add(deformPosition(f, m.l, glm::dvec3(m.mesh.positions[v]), layer.style.kinematics));
        }
    }
    return b;
}

Camera sceneCamera(const Scene& scene) {
    if (!scene.camera.fit) return scene.camera.camera;
    return fitCamera(sceneBounds(scene), scene.camera.direction, scene.camera.up, scene.camera.camera.fovY,
                     double(scene.width) / scene.height);
}

ViewParams sceneView(const Scene& scene, const Camera& camera) {
    ViewParams view;
    view.origin = camera.target;
    view.modelView = viewMatrix(camera, view.origin);
    view.projection = projectionMatrix(camera, double(scene.width) / scene.height);
    return view;
}

namespace {

void clearToBackground(const glm::vec4& background) {
    GLfloat previous[4] = {0, 0, 0, 0};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, previous);
    glClearColor(background.r, background.g, background.b, background.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(previous[0], previous[1], previous[2], previous[3]);
}

}  // namespace

DrawStats drawScene(StripRenderer& renderer, const Scene& scene, const Camera& camera, DeformPath path,
                    SceneClear clear) {
    const ViewParams view = sceneView(scene, camera);
    if (clear == SceneClear::Background) clearToBackground(scene.background);
    StripDraw rest = scene.strips;
    for (size_t i = 0; i < rest.states.size(); ++i) rest.states[i] = restState(scene.meshes.at(rest.meshOfStrip[i]).l);
    DrawStats stats;
    // Opaque layers first: translucent ones blend over them without writing depth.
    for (int translucent = 0; translucent < 2; ++translucent)
        for (const SceneLayer& layer : scene.layers)
            if ((layer.style.color.a < 1.0f) == bool(translucent))
                stats.add(renderer.draw(layer.rest ? rest : scene.strips, layer.style, scene.field, view, path));
    return stats;
}

Image renderSceneOffscreen(const Scene& scene, const RenderSettings& settings, RenderReport* report) {
    platform::SurfaceOptions o;
    o.width = scene.width;
    o.height = scene.height;
    platform::Surface context = platform::Surface::create(o);
    const GlCaps caps = detectCaps(context.procAddress(), settings.caps);
    RendererOptions ro;
    ro.forceReplicated = settings.forceReplicated;
    StripRenderer renderer(caps, ro);
    for (const SceneMesh& m : scene.meshes) renderer.addMesh(m.mesh, m.l);
    RenderTarget target(caps, scene.width, scene.height, settings.samples);
    target.bind();
    const DrawStats stats = drawScene(renderer, scene, sceneCamera(scene), settings.path);
    Image image = target.readPixels();
    if (report) {
        report->context = caps.version + " / " + caps.renderer;
        report->batching = renderer.describe();
        report->stats = stats;
    }
    return image;
}

}  // namespace stripview::app
