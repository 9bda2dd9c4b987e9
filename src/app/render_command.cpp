// `stripview render [INPUT] -o out.png`: a scene file (.json), a results file (.svr, .csv),
// or with no INPUT the built-in demo chain, rendered offscreen to one PNG.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/chain_input.hpp"
#include "app/compare_input.hpp"
#include "viewer/chain_view.hpp"
#include "app/commands.hpp"
#include "app/render_scene.hpp"
#include "chain/results_file.hpp"
#include "viewer/compare.hpp"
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
    bool noInstancing = false, noCulling = false, verbose = false, noLegend = false, lowMemory = false;
    std::string compare;        // --compare B: a second run of the same chain
    std::string compareLayout;  // side | single | overlay (default: single for diff:Q, else side)
};

// `-o -` writes the PNG to standard output (e.g. piped into a viewer).
constexpr OutputOptions kPngOutput{true};

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

RenderSettings settingsFrom(const RenderArgs& a) {
    RenderSettings s;
    s.path = a.deform == "cpu" ? DeformPath::Cpu : DeformPath::Gpu;
    s.samples = a.lowMemory ? 1 : a.samples;
    s.flushEveryStrips = a.lowMemory ? kLowMemoryFlushStrips : 0;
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
              << " strips at a coarser level of detail), bytes sent: " << r.stats.bytesUploaded
              << ", flushes: " << r.stats.flushes << "\n"
              << "wrote " << printable(a.output) << " (" << image.width << "x" << image.height << ")\n";
}

// A chain's picture costs memory and time in proportion to the vertices drawn (docs/limits.md).
constexpr size_t kMaxChainVertices = 256000000;

void checkDrawnVertices(const Scene& s) {
    const size_t drawn = drawnVertices(s);  // the plates' and the bodies'
    if (drawn > kMaxChainVertices)
        throw InputError(std::to_string(drawn) + " vertices to draw, more than the " + std::to_string(kMaxChainVertices) +
                         " one image may have (--tessellation coarse, --focus A:B, --no-pins, --pulleys off)");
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

// One run's frame at `time` with `view` (the chain's camera and tracking settings applied).
ChainFrame runFrame(FrameSource& source, const std::string& name, double time, const ChainView& view,
                    const ViewSettings& settings) {
    FrameCache cache;
    const std::vector<Mesh> bodies = bodyMeshes(source.info());
    ChainFrame frame = chainFrame(source, name, time, view, cache, plateMeshes(source.info(), view.tessellation),
                                  nullptr, &bodies);
    applyViewCamera(frame.scene, settings);
    checkDrawnVertices(frame.scene);
    for (const std::string& w : frame.warnings) std::cerr << "stripview render: warning: " << w << "\n";
    return frame;
}

Image drawFrame(const RenderArgs& a, const ChainFrame& frame, RenderReport& report) {
    Image image = renderSceneOffscreen(frame.scene, settingsFrom(a), &report);
    if (!a.noLegend) drawLegend(image, frame.legend);
    return image;
}

void printFrame(const RenderArgs& a, const ChainFrame& frame) {
    if (a.verbose)
        std::cerr << "zoom: " << frame.zoom << ", field range: " << frame.fieldRange.min << " .. "
                  << frame.fieldRange.max << "\n";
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
    checkPlatesOfView(info, settings);  // one picture is the tracked view at its own time
    const ChainFrame frame = runFrame(*source, name, time, view, settings);
    RenderReport report;
    const Image image = drawFrame(a, frame, report);
    writePng(image, a.output, kPngOutput);
    printReport(a, report, image);
    printFrame(a, frame);
    return kExitOk;
}

// Image a on the left, b on the right (the same height).
Image sideBySide(const Image& a, const Image& b) {
    Image out = makeImage(a.width + b.width, a.height);
    for (int y = 0; y < a.height; ++y) {
        std::copy_n(&a.rgba[size_t(y) * size_t(a.width) * 4], size_t(a.width) * 4, pixelAt(out, 0, y));
        std::copy_n(&b.rgba[size_t(y) * size_t(b.width) * 4], size_t(b.width) * 4, pixelAt(out, a.width, y));
    }
    return out;
}

// `render A --compare B`: both runs at the same simulation time (each interpolated between its
// own frames), side by side with one camera and one colour range, or A coloured by A - B.
int renderComparison(const RenderArgs& a) {
    const std::string nameA = chainInputName(a.chain), nameB = a.compare;
    const ViewSettings settings = chainSettings(a.chain);
    ChainView view = settings.view;
    if (a.width > 0) view.width = a.width;
    if (a.height > 0) view.height = a.height;
    std::unique_ptr<FrameSource> sourceA = openChainInput(a.chain);
    ChainInputArgs argsB = a.chain;
    argsB.input = a.compare;
    std::unique_ptr<FrameSource> sourceB = openChainInput(argsB);
    checkComparable(sourceA->info(), sourceB->info(), nameA, nameB);
    const double time = chainTime(sourceA->info(), a.chain, settings);
    checkTimeInRun(sourceB->info(), time, nameB);
    checkPlatesOfView(sourceA->info(), settings);

    QuantitySpec q;
    try {
        q = parseQuantitySpec(sourceA->info(), view.colorBy);
    } catch (const InputError& e) {
        throw InputError(std::string("color-by: ") + e.what());
    }
    const bool difference = q.difference;
    const std::string layout = a.compareLayout.empty() ? (difference ? "single" : "side") : a.compareLayout;
    if (difference) view.colorBy = view.colorBy.substr(5);  // each run shows Q; A then takes A - B
    // B's field by A's field's name (the default is each run's first field, maybe another one).
    const ChainInfo& infoA = sourceA->info();
    if (view.colorBy.empty() && !infoA.fields.front().name.empty()) view.colorBy = "field:" + infoA.fields.front().name;
    quantitiesOfB(infoA, sourceB->info(), {parseQuantitySpec(infoA, view.colorBy)}, nameB);
    const bool side = layout == "side", overlay = layout == "overlay";
    if ((side || overlay) && difference)
        throw InputError("--compare-layout " + layout + ": diff:Q colours one view, A's plates by A - B (use single)");
    if (side) view.width = std::max(1, view.width / 2);
    if (view.autoZoom) {  // one zoom for both: from the larger of the two runs' deformations
        const QuantitySpec shown = parseQuantitySpec(sourceA->info(), view.colorBy);
        const double d = std::max(scanRun(*sourceA, shown).deformation, scanRun(*sourceB, shown).deformation);
        view.zoom = autoZoomOf(sourceA->info(), d, view.autoFraction);
        view.autoZoom = false;
    }

    ChainFrame fa = runFrame(*sourceA, nameA, time, view, settings);
    ChainFrame fb = runFrame(*sourceB, nameB, time, view, settings);
    shareCameraAndRange(fa, fb);
    const double largest =
        difference ? colourByDifference(fa, fb, sourceA->info(), parseQuantitySpec(sourceA->info(), view.colorBy)) : 0;
    fa.legend.lines.insert(fa.legend.lines.begin(), "A: " + printable(nameA, 60));
    fb.legend.lines.insert(fb.legend.lines.begin(), "B: " + printable(nameB, 60));
    if (!side) fa.legend.lines.insert(fa.legend.lines.begin() + 1, (overlay ? "B (orange): " : "B: ") + printable(nameB, 60));
    RenderReport report;
    Image image;
    if (side) {
        image = sideBySide(drawFrame(a, fa, report), drawFrame(a, fb, report));
    } else if (overlay) {
        image = renderOverlayOffscreen(fa.scene, overlayScene(fa.scene, fb.scene), settingsFrom(a), &report);
        if (!a.noLegend) drawLegend(image, fa.legend);
    } else {
        image = drawFrame(a, fa, report);
    }
    writePng(image, a.output, kPngOutput);
    printReport(a, report, image);
    printFrame(a, fa);
    if (a.verbose && difference) std::cerr << "largest |A - B|: " << largest << "\n";
    return kExitOk;
}

int runRender(const RenderArgs& a) {
    return reportFailures("render", printable(chainInputName(a.chain)), [&] {
        checkOutputName(a.output, kPngOutput);  // before minutes of rendering
        checkOutputIsNotInput(a.output, chainInputFiles(a.chain, a.compare));
        if (endsWith(a.chain.input, ".json")) {
            if (!a.compare.empty()) throw InputError("--compare: compares two chains, not scene files");
            return renderSceneFile(a);
        }
        return a.compare.empty() ? renderChain(a) : renderComparison(a);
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
    CLI::Option* samples =
        cmd->add_option("--samples", a->samples, "Antialiasing samples (1 = off)")->check(CLI::Range(1, 16));
    cmd->add_flag("--low-memory", a->lowMemory,
                  "For small boards: one sample, and the draws flushed every 100 plates (a software "
                  "rasterizer then holds that many plates' triangles at a time, not the frame's)")
        ->excludes(samples);
    cmd->add_option("--deform", a->deform, "gpu: strip shader; cpu: C++ core + pass-through shader")
        ->check(CLI::IsMember({"gpu", "cpu"}));
    cmd->add_option("--max-uniform-vectors", a->maxUniformVectors,
                    "Cap GL_MAX_VERTEX_UNIFORM_VECTORS (128 = the GLES2 minimum)")->check(CLI::Range(16, 1 << 20));
    cmd->add_flag("--no-instancing", a->noInstancing, "Replicate the mesh per slot even where instancing exists");
    cmd->add_flag("--no-culling", a->noCulling, kNoCullingHelp);
    cmd->add_flag("-v,--verbose", a->verbose, "Print context, batching, draw calls, zoom and range");
    cmd->add_flag("--no-legend", a->noLegend, "Chains: no legend in the image");
    cmd->add_option("--compare", a->compare,
                    "A second run of the same chain (.svr, .csv), at the same simulation time: side by side, "
                    "or with --color-by diff:Q the difference A - B");
    cmd->add_option("--compare-layout", a->compareLayout,
                    "side: two views, one camera, one colour range (the default); overlay: B a translucent "
                    "orange ghost over A, one camera; single: A alone (for diff:Q)")
        ->check(CLI::IsMember({"side", "single", "overlay"}));
    addChainDisplayOptions(cmd, a->chain);
    return [a] { return runRender(*a); };
}

}  // namespace stripview::app
