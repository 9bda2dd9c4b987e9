// Offscreen rendering of a Scene through the headless platform (a context of its own, an
// antialiased target, read back): what `stripview render`, `stripview gallery` and the image
// tests call. Drawing itself is viewer/draw_scene.hpp's.
#pragma once

#include <string>

#include "viewer/draw_scene.hpp"
#include "render/gl_caps.hpp"
#include "render/image.hpp"

namespace stripview::app {

struct RenderSettings {
    DeformPath path = DeformPath::Gpu;
    int samples = 4;            // antialiasing: MSAA where the context has it, else supersampling
    CapsOverrides caps;         // e.g. force the GLES2 minimum of 128 uniform vectors
    bool forceReplicated = false;
    bool frustumCulling = true;
    bool faceCulling = true;      // RendererOptions::faceCulling
    size_t flushEveryStrips = 0;  // low memory: RendererOptions::flushEveryStrips
};

struct RenderReport {
    std::string context;   // GL version and renderer
    std::string batching;  // StripRenderer::describe()
    DrawStats stats;       // all layers together
};

// Throws platform::PlatformError / GlError when GL fails (never returns a black image).
Image renderSceneOffscreen(const Scene& scene, const RenderSettings& settings, RenderReport* report = nullptr);
// The same with `ghost` (viewer/compare.hpp overlayScene) drawn over the scene: render
// --compare-layout overlay.
Image renderOverlayOffscreen(const Scene& scene, const Scene& ghost, const RenderSettings& settings,
                             RenderReport* report = nullptr);

}  // namespace stripview::app
