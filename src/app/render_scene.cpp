#include "app/render_scene.hpp"

#include "platform/surface.hpp"
#include "render/render_target.hpp"

namespace stripview::app {

namespace {

Image render(const Scene& scene, const RenderSettings& settings, RenderReport* report) {
    platform::SurfaceOptions o;
    o.width = scene.width;
    o.height = scene.height;
    platform::Surface context = platform::Surface::create(o);
    const GlCaps caps = detectCaps(context.procAddress(), settings.caps);
    RendererOptions ro;
    ro.forceReplicated = settings.forceReplicated;
    ro.frustumCulling = settings.frustumCulling;
    ro.faceCulling = settings.faceCulling;
    ro.flushEveryStrips = settings.flushEveryStrips;
    StripRenderer renderer(caps, ro);
    addSceneMeshes(renderer, scene.meshes);
    BodyRenderer bodies(caps, ro);
    for (const Mesh& m : scene.bodies.meshes) bodies.addMesh(m);
    RenderTarget target(caps, scene.width, scene.height, settings.samples);
    target.bind();
    const DrawStats stats =
        drawScene(renderer, scene, sceneCamera(scene), settings.path, SceneClear::Background, &bodies);
    Image image = target.readPixels();
    if (report) {
        report->context = caps.version + " / " + caps.renderer;
        report->batching = renderer.describe();
        report->stats = stats;
    }
    return image;
}

}  // namespace

Image renderSceneOffscreen(const Scene& scene, const RenderSettings& settings, RenderReport* report) {
    return render(scene, settings, report);
}

}  // namespace stripview::app
