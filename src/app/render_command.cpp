// `stripview render SCENE.json -o out.png`: one scene file to one PNG, offscreen.
#include <iostream>

#include "app/commands.hpp"
#include "app/render_scene.hpp"
#include "platform/context.hpp"

namespace stripview::app {

namespace {

struct RenderArgs {
    std::string scene, output;
    int width = 0, height = 0, samples = 4, maxUniformVectors = 0;
    std::string deform = "gpu";
    bool noInstancing = false, verbose = false;
};

int runRender(const RenderArgs& a) {
    Scene scene;
    try {
        scene = loadScene(a.scene);
    } catch (const InputError& e) {
        std::cerr << "stripview render: " << e.what() << "\n";
        return kExitBadInput;
    }
    if (a.width > 0) scene.width = a.width;
    if (a.height > 0) scene.height = a.height;
    RenderSettings s;
    s.path = a.deform == "cpu" ? DeformPath::Cpu : DeformPath::Gpu;
    s.samples = a.samples;
    s.caps.maxVertexUniformVectors = a.maxUniformVectors;
    s.caps.disableInstancing = a.noInstancing;
    s.forceReplicated = a.noInstancing;
    try {
        RenderReport report;
        const Image image = renderSceneOffscreen(scene, s, &report);
        writePng(image, a.output);
        if (a.verbose)
            std::cerr << "context: " << report.context << "\n"
                      << "batching: " << report.batching << "\n"
                      << "deform: " << a.deform << ", strips drawn: " << report.stats.strips
                      << ", draw calls: " << report.stats.drawCalls << ", vertices: " << report.stats.vertices
                      << ", bytes sent: " << report.stats.bytesUploaded << "\n"
                      << "wrote " << a.output << " (" << image.width << "x" << image.height << ")\n";
    } catch (const std::exception& e) {
        std::cerr << "stripview render: " << e.what() << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace

CommandRun addRenderCommand(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene file to a PNG (offscreen, headless EGL)");
    cmd->add_option("scene", args->scene, "Scene JSON (see README)")->required();
    cmd->add_option("-o,--output", args->output, "Output PNG")->required();
    cmd->add_option("--width", args->width, "Image width (default: the scene's)")->check(CLI::Range(1, 16384));
    cmd->add_option("--height", args->height, "Image height (default: the scene's)")->check(CLI::Range(1, 16384));
    cmd->add_option("--samples", args->samples, "Antialiasing samples (1 = off)")->check(CLI::Range(1, 16));
    cmd->add_option("--deform", args->deform, "gpu: strip shader; cpu: C++ core + pass-through shader")
        ->check(CLI::IsMember({"gpu", "cpu"}));
    cmd->add_option("--max-uniform-vectors", args->maxUniformVectors,
                    "Cap GL_MAX_VERTEX_UNIFORM_VECTORS (128 = the GLES2 minimum)")->check(CLI::Range(16, 1 << 20));
    cmd->add_flag("--no-instancing", args->noInstancing, "Replicate the mesh per slot even where instancing exists");
    cmd->add_flag("-v,--verbose", args->verbose, "Print context, batching and draw calls");
    return [args] { return runRender(*args); };
}

}  // namespace stripview::app
