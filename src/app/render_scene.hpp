// Offscreen rendering of a scene file's Scene through the headless platform (a context of its
// own, an antialiased target, read back): what `stripview render` of a .json, `stripview
// gallery` and the image tests call. Drawing itself is viewer/draw_scene.hpp's; a chain's
// picture is the Viewer's (Viewer::screenshot), never this.
#pragma once

#include <string>

#include "viewer/draw_scene.hpp"
#include "render/gl_caps.hpp"
#include "image/image.hpp"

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

}  // namespace stripview::app
