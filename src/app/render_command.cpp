// `stripview render [INPUT] -o out.png`: a scene file (.json), a results file (.svr, .csv),
// or with no INPUT the built-in demo chain, rendered offscreen to one PNG.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/chain_input.hpp"
#include "app/chain_view.hpp"
#include "app/commands.hpp"
#include "app/render_scene.hpp"
#include "chain/results_file.hpp"
#include "platform/surface.hpp"

namespace stripview::app {

namespace {

struct RenderArgs {
    ChainInputArgs chain;  // input, time, zoom, kinematics (shared with export and view)
    std::string output;
    int width = 0, height = 0, samples = 4, maxUniformVectors = 0;
    std::string deform = "gpu";
    bool noInstancing = false, verbose = false;
    // chains
    std::string range = "global", colormap = "viridis", view = "iso", focus;
    double rangeMin = NAN, rangeMax = NAN;
    bool overlay = false, noField = false, noLegend = false;
};

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

ChainView chainViewFrom(const RenderArgs& a) {
    ChainView v;
    const ZoomChoice zoom = parseZoom(a.chain);
    v.autoZoom = zoom.autoZoom;
    v.zoom = zoom.zoom;
    v.autoFraction = a.chain.autoFraction;
    v.kinematics = kinematicsOf(a.chain);
    v.undeformedOverlay = a.overlay;
    v.fieldColors = !a.noField;
    v.range = a.range == "frame" ? RangeMode::Frame : a.range == "fixed" ? RangeMode::Fixed : RangeMode::Global;
    if (v.range == RangeMode::Fixed) {
        if (std::isnan(a.rangeMin) || std::isnan(a.rangeMax) || !(a.rangeMax > a.rangeMin))
            throw InputError("--range fixed: needs --range-min < --range-max");
        v.fixedMin = a.rangeMin;
        v.fixedMax = a.rangeMax;
    }
    v.map = parseColorMap(a.colormap);
    v.tessellation = a.chain.tessellation;
    v.view = a.view;
    if (!a.focus.empty()) {
        unsigned long first = 0, last = 0;
        char tail = 0;
        if (std::sscanf(a.focus.c_str(), "%lu:%lu%c", &first, &last, &tail) != 2 || last < first)
            throw InputError("--focus: expected FIRST:LAST plate indices, got '" + a.focus + "'");
        v.focusFirst = first;
        v.focusCount = last - first + 1;
    }
    if (a.width > 0) v.width = a.width;
    if (a.height > 0) v.height = a.height;
    return v;
}

RenderSettings settingsFrom(const RenderArgs& a) {
    RenderSettings s;
    s.path = a.deform == "cpu" ? DeformPath::Cpu : DeformPath::Gpu;
    s.samples = a.samples;
    s.caps.maxVertexUniformVectors = a.maxUniformVectors;
    s.caps.disableInstancing = a.noInstancing;
    s.forceReplicated = a.noInstancing;
    return s;
}

void printReport(const RenderArgs& a, const RenderReport& r, const Image& image) {
    if (!a.verbose) return;
    std::cerr << "context: " << r.context << "\n"
              << "batching: " << r.batching << "\n"
              << "deform: " << a.deform << ", strips drawn: " << r.stats.strips << ", draw calls: " << r.stats.drawCalls
              << ", vertices: " << r.stats.vertices << ", bytes sent: " << r.stats.bytesUploaded << "\n"
              << "wrote " << a.output << " (" << image.width << "x" << image.height << ")\n";
}

int renderSceneFile(const RenderArgs& a) {
    Scene scene;
    try {
        scene = loadScene(a.chain.input);
    } catch (const InputError& e) {
        std::cerr << "stripview render: " << e.what() << "\n";
        return kExitBadInput;
    }
    if (a.width > 0) scene.width = a.width;
    if (a.height > 0) scene.height = a.height;
    RenderReport report;
    const Image image = renderSceneOffscreen(scene, settingsFrom(a), &report);
    writePng(image, a.output);
    printReport(a, report, image);
    return kExitOk;
}

int renderChain(const RenderArgs& a) {
    const std::string name = chainInputName(a.chain);
    try {
        const ChainView view = chainViewFrom(a);
        std::unique_ptr<FrameSource> source = openChainInput(a.chain);
        const ChainInfo& info = source->info();
        const double time = chainTime(info, a.chain);
        FrameCache cache;
        ChainFrame frame = chainFrame(*source, name, time, view, cache, plateMeshes(info, view.tessellation));
        for (const std::string& w : frame.warnings) std::cerr << "warning: " << w << "\n";
        RenderReport report;
        Image image = renderSceneOffscreen(frame.scene, settingsFrom(a), &report);
        if (!a.noLegend) drawLegend(image, frame.legend);
        writePng(image, a.output);
        printReport(a, report, image);
        if (a.verbose)
            std::cerr << "zoom: " << frame.zoom << ", field range: " << frame.fieldRange.min << " .. "
                      << frame.fieldRange.max << "\n";
    } catch (const InputError& e) {
        std::cerr << "stripview render: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const FormatError& e) {
        std::cerr << "stripview render: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const std::invalid_argument& e) {
        std::cerr << "stripview render: " << name << ": " << e.what() << "\n";
        return kExitBadInput;
    }
    return kExitOk;
}

int runRender(const RenderArgs& a) {
    try {
        return endsWith(a.chain.input, ".json") ? renderSceneFile(a) : renderChain(a);
    } catch (const std::exception& e) {  // GL or platform failures, an unwritable output
        std::cerr << "stripview render: " << e.what() << "\n";
        return kExitFailure;
    }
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
    cmd->add_flag("-v,--verbose", a->verbose, "Print context, batching, draw calls, zoom and range");
    cmd->add_flag("--overlay", a->overlay, "Chains: the undeformed chain, translucent green");
    cmd->add_flag("--no-field", a->noField, "Chains: plain grey, no field colours");
    cmd->add_flag("--no-legend", a->noLegend, "Chains: no legend in the image");
    cmd->add_option("--range", a->range, "Chains: field colour range: global (all frames) | frame | fixed")
        ->check(CLI::IsMember({"global", "frame", "fixed"}));
    cmd->add_option("--range-min", a->rangeMin, "With --range fixed");
    cmd->add_option("--range-max", a->rangeMax, "With --range fixed");
    cmd->add_option("--colormap", a->colormap, "viridis | coolwarm")->check(CLI::IsMember({"viridis", "coolwarm"}));
    cmd->add_option("--view", a->view, "Chains: iso | top | front | side")->check(CLI::IsMember({"iso", "top", "front", "side"}));
    cmd->add_option("--focus", a->focus, "Chains: frame the camera on plates FIRST:LAST (a close-up)");
    return [a] { return runRender(*a); };
}

}  // namespace stripview::app
