// `stripview video [FILE] -o run.mp4|.webm|.gif`: the chain rendered offscreen frame by frame
// through the viewer core (the same settings, camera and pictures as `render` and `view`) and
// encoded with FFmpeg: over --from .. --to at --speed simulation seconds per video second, or
// the zoom sweep (--sweep-zoom 0:K: the time held, the zoom 0 -> K -> 0 over --duration).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/chain_input.hpp"
#include "app/commands.hpp"
#include "app/video_output.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "platform/surface.hpp"

namespace stripview::app {

namespace {

struct VideoArgs {
    ChainInputArgs chain;  // input, every view setting (shared with render and view)
    std::string output, sweep;
    int width = 1280, height = 720, fps = 30, crf = -1;  // batch, instancing: settings keys
    double from = NAN, to = NAN, duration = 2;
    bool noLegend = false, noCulling = false, verbose = false;
};

// "0:K" -> K; throws InputError.
double sweepZoom(const std::string& text) {
    char* end = nullptr;
    const double k = text.compare(0, 2, "0:") == 0 ? std::strtod(text.c_str() + 2, &end) : NAN;
    if (!end || *end != '\0' || text.size() == 2 || !(k >= 0 && k <= 1e6))
        throw InputError("--sweep-zoom: expected 0:K with K a factor 0..1e6, got '" + printable(text, 40) + "'");
    return k;
}

bool given(const ChainInputArgs& a, const char* option) {
    for (const ChainInputArgs::Given& g : a.given)
        if (g.option == option) return true;
    return false;
}

VideoPlan videoPlanFrom(const VideoArgs& a, const ChainInfo& info, const ViewSettings& s) {
    VideoPlan p;
    p.fps = a.fps;
    p.speed = s.speed;
    p.sweep = !a.sweep.empty();
    if (p.sweep) {
        p.sweepZoom = sweepZoom(a.sweep);
        p.sweepSeconds = a.duration;
        p.from = chainTime(info, a.chain, s);  // --time or --frame: the time held
        if (!std::isnan(a.from) || !std::isnan(a.to))
            throw InputError("--sweep-zoom: holds one time (--time or --frame), not --from/--to");
    } else {
        if (a.chain.frame >= 0 || given(a.chain, "--time"))
            throw InputError(std::string(a.chain.frame >= 0 ? "--frame" : "--time") +
                             ": a video runs over --from .. --to (a held time is for --sweep-zoom)");
        p.from = std::isnan(a.from) ? info.frameTimes.front() : a.from;
        p.to = std::isnan(a.to) ? info.frameTimes.back() : a.to;
    }
    checkVideoPlan(p, info);
    return p;
}

int runVideo(const VideoArgs& a) {
    if (!videoBuilt()) {  // a board build: one line, whatever else the command line says
        std::cerr << "stripview video: " << noVideoMessage() << "\n";
        return kExitBadInput;
    }
    const std::string name = chainInputName(a.chain);
    return reportFailures("video", printable(name), [&] {
        // Everything that can be checked before minutes of rendering.
        checkOutputName(a.output);
        checkOutputIsNotInput(a.output, chainInputFiles(a.chain));
        VideoOutput out;
        out.path = a.output;
        out.params.width = a.width;
        out.params.height = a.height;
        out.params.fps = a.fps;
        out.params.crf = a.crf;
        out.legend = !a.noLegend;
        checkVideoParams(videoFormatOf(a.output), out.params);
        const ViewSettings settings = chainSettings(a.chain);
        std::unique_ptr<FrameSource> source = openChainInput(a.chain);
        const VideoPlan plan = videoPlanFrom(a, source->info(), settings);
        checkPlatesOfView(source->info(), settings);

        platform::SurfaceOptions so;
        so.backend = platform::Backend::Headless;
        platform::Surface surface = platform::Surface::create(so);
        ViewerOptions options;
        options.frustumCulling = !a.noCulling;
        Viewer viewer(surface.procAddress(), options);
        viewer.setState(formatSettings(settings));  // checked already: nothing is refused
        viewer.open(std::move(source), name);
        viewer.finishScan();  // the global field range over every frame, as render has it

        FrameProgress progress("video");
        out.progress = [&progress](int done, int total) { progress(done, total); };
        if (a.verbose)
            out.drawn = [](int i, const VideoFrameAt& at, const Camera& c) {
                std::fprintf(stderr, "frame %d: time %s, zoom %s, cam %s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", i,
                             exactNumber(at.time).c_str(), at.zoom < 0 ? "-" : exactNumber(at.zoom).c_str(),
                             exactNumber(c.eye.x).c_str(), exactNumber(c.eye.y).c_str(), exactNumber(c.eye.z).c_str(),
                             exactNumber(c.target.x).c_str(), exactNumber(c.target.y).c_str(),
                             exactNumber(c.target.z).c_str(), exactNumber(c.up.x).c_str(), exactNumber(c.up.y).c_str(),
                             exactNumber(c.up.z).c_str(), exactNumber(c.fovY).c_str());
            };
        try {
            writeVideo(viewer, plan, out);
        } catch (...) {
            progress.clear();
            throw;
        }
        progress.clear();
        for (const std::string& w : viewer.status().warnings) std::cerr << "stripview video: warning: " << w << "\n";
        if (a.verbose)
            std::cerr << "wrote " << printable(a.output) << " (" << videoFrameCount(plan) << " frames, " << a.width
                      << "x" << a.height << ", " << formatValue(plan.fps, 6) << " fps, " << videoCodecName(videoFormatOf(a.output))
                      << ")\n";
        return kExitOk;
    });
}

}  // namespace

CommandRun addVideoCommand(CLI::App& app) {
    auto a = std::make_shared<VideoArgs>();
    CLI::App* cmd = app.add_subcommand(
        "video", "Render a results file (.svr, .csv) or the demo chain to a video: .mp4 (H.264), .webm (VP9), .gif");
    addChainInputOptions(cmd, a->chain);
    cmd->add_option("-o,--output", a->output, "Output video: .mp4 (H.264), .webm (VP9) or .gif")->required();
    cmd->add_option("--fps", a->fps, "Video frames per second, 1..240 (a .gif 1..100; 30)")->check(CLI::Range(1, 240));
    cmd->add_option("--from", a->from, "Simulation time of the first frame, s (default: the first frame's)");
    cmd->add_option("--to", a->to, "Simulation time the video ends at, s (default: the last frame's)");
    addSettingOption(cmd, a->chain, "--speed", "speed", "Simulation seconds per video second (1)");
    cmd->add_option("--sweep-zoom", a->sweep, "0:K: hold the time (--time) and zoom 0 -> K -> 0 (a scale factor animation)");
    cmd->add_option("--duration", a->duration, "Seconds of video of the zoom sweep (2)");
    cmd->add_option("--width", a->width, "Video width (1280)")->check(CLI::Range(16, 16384));
    cmd->add_option("--height", a->height, "Video height (720)")->check(CLI::Range(16, 16384));
    cmd->add_option("--crf", a->crf, "Quality: constant rate factor, lower is better (H.264 18, VP9 30)")
        ->check(CLI::Range(0, 63));
    for (const char* key : {"samples", "batch", "instancing"}) addKeyOption(cmd, a->chain, key);
    cmd->add_flag("--no-culling", a->noCulling, kNoCullingHelp);
    cmd->add_flag("--no-legend", a->noLegend, "No legend in the frames");
    cmd->add_flag("-v,--verbose", a->verbose, "Print each frame's time, zoom and camera");
    addChainDisplayOptions(cmd, a->chain);
    return [a] { return runVideo(*a); };
}

}  // namespace stripview::app
