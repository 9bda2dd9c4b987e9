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
#include "viewer/still.hpp"
#include "viewer/viewer.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "platform/surface.hpp"

namespace stripview::app {

namespace {

struct RenderArgs {
    ChainInputArgs chain;  // input, time, view settings (shared with export and view)
    std::string output;
    int width = 0, height = 0;  // samples, deform, instancing and the uniform cap: settings keys
    bool noCulling = false, verbose = false, noLegend = false, lowMemory = false;
    std::string compare;        // --compare B: a second run of the same chain
    std::string compareLayout;  // side | single | overlay (default: single for diff:Q, else side)
    int quality = kDefaultJpegQuality;  // -o x.jpg
};

// `-o -` writes the PNG to standard output (e.g. piped into a viewer); `-o x.jpg` a JPEG.
constexpr OutputOptions kPngOutput{true};

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A scene file's drawing, from the same settings keys as a chain's (samples, deform,
// instancing, batch).
RenderSettings settingsFrom(const RenderArgs& a) {
    const ViewSettings v = chainSettings(a.chain);
    RenderSettings s;
    s.path = v.deform;
    s.samples = a.lowMemory ? 1 : v.samples;
    s.flushEveryStrips = a.lowMemory ? kLowMemoryFlushStrips : 0;
    s.caps.maxVertexUniformVectors = v.batch;
    s.caps.disableInstancing = v.instancing == Instancing::Off;
    s.forceReplicated = v.instancing == Instancing::Off;
    s.frustumCulling = !a.noCulling;
    return s;
}

void printReport(const RenderArgs& a, const RenderReport& r, DeformPath deform, const Image& image) {
    if (!a.verbose) return;
    std::cerr << "context: " << r.context << "\n"
              << "batching: " << r.batching << "\n"
              << "deform: " << (deform == DeformPath::Cpu ? "cpu" : "gpu") << ", strips drawn: " << r.stats.strips << ", bodies drawn: " << r.stats.bodies
              << " (" << r.stats.culled << " outside the view), draw calls: " << r.stats.drawCalls
              << ", vertices: " << r.stats.vertices << " (" << r.stats.coarser
              << " strips at a coarser level of detail), bytes sent: " << r.stats.bytesUploaded
              << ", flushes: " << r.stats.flushes << "\n"
              << "wrote " << printable(a.output) << " (" << image.width << "x" << image.height << ")\n";
}

int renderSceneFile(const RenderArgs& a) {
    Scene scene = loadScene(a.chain.input);
    if (a.width > 0) scene.width = a.width;
    if (a.height > 0) scene.height = a.height;
    RenderReport report;
    const RenderSettings settings = settingsFrom(a);
    const Image image = renderSceneOffscreen(scene, settings, &report);
    writeImage(image, a.output, a.quality, kPngOutput);
    printReport(a, report, settings.path, image);
    return kExitOk;
}

// B opened as A is, checked against A before any GL: the same chain, the time in its run,
// A's colour quantity in it, a layout that can show what the colours say.
std::unique_ptr<FrameSource> openComparison(const RenderArgs& a, const FrameSource& sourceA, const ViewSettings& settings,
                                            double time) {
    const std::string nameA = chainInputName(a.chain), nameB = a.compare;
    ChainInputArgs argsB = a.chain;
    argsB.input = a.compare;
    std::unique_ptr<FrameSource> b = openChainInput(argsB);
    const ChainInfo& infoA = sourceA.info();
    checkComparable(infoA, b->info(), nameA, nameB);
    checkTimeInRun(b->info(), time, nameB);
    QuantitySpec q;
    try {
        q = parseQuantitySpec(infoA, settings.view.colorBy);
    } catch (const InputError& e) {
        throw InputError(std::string("color-by: ") + e.what());
    }
    const bool difference = q.difference;
    // B's field by A's field's name (the default is each run's first field, maybe another one).
    std::string shown = difference ? settings.view.colorBy.substr(5) : settings.view.colorBy;
    if (shown.empty() && !infoA.fields.front().name.empty()) shown = "field:" + infoA.fields.front().name;
    quantitiesOfB(infoA, b->info(), {parseQuantitySpec(infoA, shown)}, nameB);
    if (difference && (settings.layout == CompareLayout::Side || settings.layout == CompareLayout::Overlay))
        throw InputError(std::string("--compare-layout ") + compareLayoutName(settings.layout) +
                         ": diff:Q colours one view, A's plates by A - B (use single)");
    return b;
}

void printChainReport(const RenderArgs& a, const StillPicture& p) {
    const ViewerStatus& st = p.status;
    for (const std::string& w : st.warnings) std::cerr << "stripview render: warning: " << w << "\n";
    if (!a.verbose) return;
    printReport(a, {st.context, st.batching, st.stats}, p.deform, p.image);
    std::cerr << "zoom: " << st.zoom << ", field range: " << st.fieldRange.min << " .. " << st.fieldRange.max << "\n";
    if (st.compareLayout == "single" && st.colorBy.rfind("diff:", 0) == 0)
        std::cerr << "largest |A - B|: " << st.largestDifference << "\n";
}

// A chain (and `--compare B`, a second run of it): the viewer's still picture of a headless
// model drawn at rest (viewer/still.hpp), the one `view --screenshot`, video frames, the page
// and the Python package's render() show for the same settings. Both runs at the same
// simulation time, each interpolated between its own frames; side by side, B as a ghost over
// A, or A coloured by A - B (the layout).
int renderChain(const RenderArgs& a) {
    const std::string name = chainInputName(a.chain);
    ViewSettings settings = chainSettings(a.chain);
    if (a.noLegend) settings.legend = false;
    if (a.lowMemory) settings.samples = 1;  // one sample: no 4-sample target
    if (!a.compareLayout.empty()) applySetting(settings, "layout", a.compareLayout);
    const int width = a.width > 0 ? a.width : settings.view.width, height = a.height > 0 ? a.height : settings.view.height;
    std::unique_ptr<FrameSource> source = openChainInput(a.chain);
    const double time = chainTime(source->info(), a.chain, settings);
    checkPlatesOfView(source->info(), settings);  // one picture is the tracked view at its own time
    if (a.compare.empty()) colorQuantity(source->info(), settings.view);  // diff:Q needs --compare B
    std::unique_ptr<FrameSource> b = a.compare.empty() ? nullptr : openComparison(a, *source, settings, time);

    const StillPicture p = renderStill(std::move(source), name, std::move(b), a.compare, settings, time, width,
                                       height, stillViewerOptions(!a.noCulling, a.lowMemory));
    writeImage(p.image, a.output, a.quality, kPngOutput);
    printChainReport(a, p);
    return kExitOk;
}

int runRender(const RenderArgs& a) {
    return reportFailures("render", printable(chainInputName(a.chain)), [&] {
        checkOutputName(a.output, kPngOutput);  // before minutes of rendering
        checkOutputIsNotInput(a.output, chainInputFiles(a.chain, a.compare));
        imageFormatOf(a.output);                // .png, .jpg or .jpeg
        if (endsWith(a.chain.input, ".json")) {
            if (!a.compare.empty()) throw InputError("--compare: compares two chains, not scene files");
            return renderSceneFile(a);
        }
        return renderChain(a);
    });
}

}  // namespace

CommandRun addRenderCommand(CLI::App& app) {
    auto a = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand(
        "render",
        "Render a scene (.json), a results file (.svr, .csv) or, with no input, the demo chain to a PNG or JPEG");
    addChainInputOptions(cmd, a->chain);
    cmd->get_option("input")->description("Scene (.json), results file (.svr, .csv); none: the built-in demo chain");
    cmd->add_option("-o,--output", a->output, "Output picture: .png, or .jpg / .jpeg (JPEG, --quality)")->required();
    cmd->add_option("--quality", a->quality, "JPEG quality 1..100 (default 92)")->check(CLI::Range(1, 100));
    cmd->add_option("--width", a->width, "Image width (default: the scene's; chains 1280)")->check(CLI::Range(1, 16384));
    cmd->add_option("--height", a->height, "Image height (default: the scene's; chains 720)")->check(CLI::Range(1, 16384));
    CLI::Option* samples = addKeyOption(cmd, a->chain, "samples");
    cmd->add_flag("--low-memory", a->lowMemory,
                  "For small boards: one sample, and the draws flushed every 100 plates (a software "
                  "rasterizer then holds that many plates' triangles at a time, not the frame's)")
        ->excludes(samples);
    for (const char* key : {"deform", "batch", "instancing"}) addKeyOption(cmd, a->chain, key);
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
    return [a] {
        if (a->compare.empty()) a->compare = a->chain.linkCompare;  // --state LINK with ?compare=
        return runRender(*a);
    };
}

}  // namespace stripview::app
