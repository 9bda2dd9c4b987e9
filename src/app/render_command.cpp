// `stripview render [INPUT] -o out.png`: a scene file (.json), a results file (.svr, .csv),
// or with no INPUT the built-in demo chain, rendered offscreen to one PNG.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/chain_input.hpp"
#include "viewer/chain_view.hpp"
#include "app/commands.hpp"
#include "app/render_scene.hpp"
#include "chain/results_file.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "platform/surface.hpp"

namespace stripview::app {

namespace {

struct RenderArgs {
    ChainInputArgs chain;  // input, time, view settings (shared with export and view)
    std::string output;
    int width = 0, height = 0, samples = 4, maxUniformVectors = 0;
    std::string deform = "gpu";
    bool noInstancing = false, noCulling = false, verbose = false, noLegend = false;
};

// `-o -` writes the PNG to standard output (e.g. piped into a viewer).
constexpr OutputOptions kPngOutput{true};

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

RenderSettings settingsFrom(const RenderArgs& a) {
    RenderSettings s;
    s.path = a.deform == "cpu" ? DeformPath::Cpu : DeformPath::Gpu;
    s.samples = a.samples;
    s.caps.maxVertexUniformVectors = a.maxUniformVectors;
    s.caps.disableInstancing = a.noInstancing;
    s.forceReplicated = a.noInstancing;
    s.frustumCulling = !a.noCulling;
    return s;
}

void printReport(const RenderArgs& a, const RenderReport& r, const Image& image) {
    if (!a.verbose) return;
    std::cerr << "context: " << r.context << "\n"
              << "batching: " << r.batching << "\n"
              << "deform: " << a.deform << ", strips drawn: " << r.stats.strips << ", bodies drawn: " << r.stats.bodies
              << " (" << r.stats.culled << " outside the view), draw calls: " << r.stats.drawCalls
              << ", vertices: " << r.stats.vertices << " (" << r.stats.coarser
              << " strips at a coarser level of detail), bytes sent: " << r.stats.bytesUploaded << "\n"
              << "wrote " << printable(a.output) << " (" << image.width << "x" << image.height << ")\n";
}

// A chain's picture costs memory and time in proportion to the vertices drawn (docs/limits.md).
constexpr size_t kMaxChainVertices = 256000000;

void checkDrawnVertices(const Scene& s) {
    size_t drawn = 0;
    for (size_t i = 0; i < s.strips.states.size(); ++i)
        if (s.strips.visible.empty() || s.strips.visible[i]) drawn += s.meshes[s.strips.meshOfStrip[i]].mesh.vertexCount();
    drawn *= s.layers.size();
    if (drawn > kMaxChainVertices)
        throw InputError(std::to_string(drawn) + " vertices to draw, more than the " + std::to_string(kMaxChainVertices) +
                         " one image may have (--tessellation coarse, or --focus A:B)");
}

int renderSceneFile(const RenderArgs& a) {
    Scene scene = loadScene(a.chain.input);
    if (a.width > 0) scene.width = a.width;
    if (a.height > 0) scene.height = a.height;
    RenderReport report;
    const Image image = renderSceneOffscreen(scene, settingsFrom(a), &report);
    writePng(image, a.output, kPngOutput);
    printReport(a, report, image);
    return kExitOk;
}

int renderChain(const RenderArgs& a) {
    const std::string name = chainInputName(a.chain);
    const ViewSettings settings = chainSettings(a.chain);
    ChainView view = settings.view;
    if (a.width > 0) view.width = a.width;
    if (a.height > 0) view.height = a.height;
    std::unique_ptr<FrameSource> source = openChainInput(a.chain);
    const ChainInfo& info = source->info();
    const double time = chainTime(info, a.chain, settings);
    checkTrackedPlate(info, settings);  // one picture is the tracked view at its own time
    FrameCache cache;
    const std::vector<Mesh> bodies = bodyMeshes(info);
    ChainFrame frame = chainFrame(*source, name, time, view, cache, plateMeshes(info, view.tessellation), nullptr, &bodies);
    applyViewCamera(frame.scene, settings);
    checkDrawnVertices(frame.scene);
    for (const std::string& w : frame.warnings) std::cerr << "stripview render: warning: " << w << "\n";
    RenderReport report;
    Image image = renderSceneOffscreen(frame.scene, settingsFrom(a), &report);
    if (!a.noLegend) drawLegend(image, frame.legend);
    writePng(image, a.output, kPngOutput);
    printReport(a, report, image);
    if (a.verbose)
        std::cerr << "zoom: " << frame.zoom << ", field range: " << frame.fieldRange.min << " .. "
                  << frame.fieldRange.max << "\n";
    return kExitOk;
}

int runRender(const RenderArgs& a) {
    return reportFailures("render", printable(chainInputName(a.chain)), [&] {
        checkOutputName(a.output, kPngOutput);  // before minutes of rendering
        return endsWith(a.chain.input, ".json") ? renderSceneFile(a) : renderChain(a);
    });
}

}  // namespace

CommandRun addRenderCommand(CLI::App& app) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand(
        "render", "Render a scene (.json), a results file (.svr, .csv) or, with no input, the demo chain to a PNG");
    addChainInputOptions(cmd, a->chain);
    cmd->get_option("input")->description("Scene (.json), results file (.svr, .csv); none: the built-in demo chain");
    cmd->add_option("-o,--output", a->output, "Output PNG")->required();
    cmd->add_option("--width", a->width, "Image width (default: the scene's; chains 1280)")->check(CLI::Range(1, 16384));
    cmd->add_option("--height", a->height, "Image height (default: the scene's; chains 720)")->check(CLI::Range(1, 16384));
    cmd->add_option("--samples", a->samples, "Antialiasing samples (1 = off)")->check(CLI::Range(1, 16));
    cmd->add_option("--deform", a->deform, "gpu: strip shader; cpu: C++ core + pass-through shader")
        ->check(CLI::IsMember({"gpu", "cpu"}));
    cmd->add_option("--max-uniform-vectors", a->maxUniformVectors,
                    "Cap GL_MAX_VERTEX_UNIFORM_VECTORS (128 = the GLES2 minimum)")->check(CLI::Range(16, 1 << 20));
    cmd->add_flag("--no-instancing", a->noInstancing, "Replicate the mesh per slot even where instancing exists");
    cmd->add_flag("--no-culling", a->noCulling, "Send every strip, in view or not (the same picture; for measuring)");
    cmd->add_flag("-v,--verbose", a->verbose, "Print context, batching, draw calls, zoom and range");
    cmd->add_flag("--no-legend", a->noLegend, "Chains: no legend in the image");
    addChainDisplayOptions(cmd, a->chain);
    return [a] { return runRender(*a); };
}

}  // namespace stripview::app
