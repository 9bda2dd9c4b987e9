// `stripview bench`: frame times of the renderer on the demo chain, every configuration in
// one run so that ratios compare like with like (BENCHMARKS.md has the method and figures).
//
//   stripview bench                                   # the full sweep, a table on stdout
//   stripview bench --json > bench.json               # JSON on stdout, the table on stderr
//   stripview bench --plates 1000 --tessellation default --configs gpu,static --frames 50
//
// Configurations:
//   gpu                  strip.vert, uniform arrays, instanced where the context has it
//   gpu-replicated       strip.vert, the mesh replicated per slot (no instancing)
//   gpu-128              gpu with GL_MAX_VERTEX_UNIFORM_VECTORS capped at 128 (29 per batch)
//   gpu-replicated-128   both
//   cpu                  the core deforms every vertex each frame, VBO upload, passthrough.vert
//   static               passthrough.vert on a VBO deformed once: nothing changes per frame,
//                        the limit a per-frame deformation can approach
//   gpu-nocull           gpu sending every strip, in view or not (not in the default set; with
//                        --focus it measures frustum culling)
//   gpu-unsorted         gpu without the front-to-back order of the opaque strips (neither)
//   gpu-lod              gpu with the level of detail per plate (render/lod.hpp)
//   viewer               what `stripview view` and the web viewer run per frame, through the
//                        Viewer class, on the whole demo chain as they show it (plates, rocker
//                        pins, the pulleys cut in half): the time set, interpolation, the chain
//                        frame, camera, packing, level of detail (lod=auto: on software GL the
//                        frames while moving, as these are, at kMovingLodPixels), culling, the draw;
//                        its interp column is all it does outside packing, of which the model's
//                        frame (chain frame, prepared strips, camera) is printed below the row
//   viewer-fine          viewer with lod=fine: every frame at the still picture's tolerance
//   viewer-nolod         viewer with lod=off: every plate at the finest level
//   viewer-plates        viewer with pins=off&pulleys=off: the plates alone, as the gpu configs
//   viewer-replicated    viewer with the meshes replicated per slot (no instancing)
//   viewer-orbit         viewer at one time, the camera orbited a little each frame (a drag at
//                        rest in time): what the viewer redoes when only the camera moves
//
// --focus A:B frames the camera on plates A..B (a close-up, as `render --focus`).
//
// Cases: plate counts (DemoParams::plates; below 500 plates the chain has fewer plates across,
// as the demo needs 50 links) times tessellations, as a cross (every plate count at the default
// tessellation, every tessellation at 1000 plates) or with --sweep grid every pair.
//
// Per frame (gpu, cpu): the time advances by --time-step, the states are interpolated from a
// recording of the demo held in memory (statesAtTime on a MemorySource), the target cleared,
// the strips drawn, then glFinish. Frame time is wall time around all of that, process CPU
// time (every thread, llvmpipe's included) beside it; the CPU parts are timed on their own
// (interpolation around statesAtTime; zoom + packing, or the CPU deform, by
// DrawStats::cpuSeconds). `static` draws and finishes only. The configurations of a case take
// turns frame by frame, so a change in the load of a shared machine hits them alike.
// Warm-up rounds (shader compile, first uploads) are not measured. A case stops after
// --frames rounds or once its measured frames took --budget seconds, whichever comes first
// (but not before --min-frames rounds), so slow cases (10000 plates) cannot stretch the run;
// the centre case (1000 plates, default tessellation) gets twice the budget.
// The frames actually measured are reported (a * in the table). It prints measurements only:
// what they mean against the project's goals is BENCHMARKS.md's to say.
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "viewer/chain_view.hpp"
#include "io/number_format.hpp"
#include "viewer/settings.hpp"
#include "app/commands.hpp"
#include "app/render_scene.hpp"
#include "viewer/viewer.hpp"
#include "chain/demo_chain.hpp"
#include "chain/memory_source.hpp"
#include "io/json_input.hpp"
#include "io/output_file.hpp"
#include "platform/surface.hpp"
#include "render/render_target.hpp"

namespace stripview::app {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU time of the whole process, every thread (llvmpipe's rasterizer threads included): on a
// machine shared with other jobs it counts the work done, where wall time also counts waiting.
double processSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

const std::vector<std::string> kConfigs = {"gpu", "gpu-replicated", "gpu-128", "gpu-replicated-128",
                                           "cpu", "static", "viewer"};
const std::vector<std::string> kAllConfigs = {"gpu",          "gpu-replicated", "gpu-128", "gpu-replicated-128",
                                              "cpu",          "static",         "gpu-nocull", "gpu-unsorted",
                                              "gpu-lod",      "viewer",         "viewer-fine", "viewer-nolod",
                                              "viewer-plates", "viewer-replicated", "viewer-orbit"};

struct BenchArgs {
    int frames = 30, warmup = 3, minFrames = 3;
    double budget = 4;  // s of measured frames per case (all its configurations together)
    std::vector<int> plates = {100, 1000, 10000};
    std::vector<std::string> tessellations = {"coarse", "default", "fine"};
    std::vector<std::string> configs = kConfigs;
    int width = 640, height = 360, samples = 1;
    double zoom = 100, timeStep = 1.0 / 144;  // not a multiple of the 1/60 s recording: frames interpolate
    std::string sweep = "cross", markdown, focus;
    bool json = false, cull = false;
};

struct Spread {
    double median = 0, p10 = 0, p90 = 0;
};

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const double pos = q * double(v.size() - 1);
    const size_t i = size_t(pos);
    const double frac = pos - double(i);
    return i + 1 < v.size() ? v[i] + frac * (v[i + 1] - v[i]) : v[i];
}

Spread spreadOf(const std::vector<double>& v) { return {quantile(v, 0.5), quantile(v, 0.1), quantile(v, 0.9)}; }

struct Result {
    int plates = 0, links = 0, platesAcross = 0;
    std::string tessellation, config, batching;
    size_t verticesPerPlate = 0, trianglesPerPlate = 0;
    int frames = 0, warmupFrames = 0;
    bool cappedByBudget = false;
    Spread frameMs, processMs, interpolateUs, packUs;  // processMs: process CPU time; packUs: zoom + packing (gpu), + deform (cpu)
    Spread modelUs;  // viewer configs: of interpolateUs, the model's frame (ViewerStatus::prepareMs)
    double cpuUs = 0;                       // median of interpolate + pack per frame
    DrawStats perFrame;                     // of the last measured frame (the same every frame)
    size_t staticBytes = 0;                 // static: uploaded once, before the frames
    double verticesPerSecond = 0;           // per frame / median frame time
};

// The demo chain recorded at 60 frames/s for long enough that the run never wraps (it does
// wrap, cleanly, if --frames asks for more): the plates for the renderer's configurations, and
// the whole chain (its rigid bodies too) for the viewer's.
struct Recording {
    std::unique_ptr<MemorySource> source;  // the plates alone (platesOnly)
    std::unique_ptr<MemorySource> whole;   // plates and bodies, the first field
    int links = 0, platesAcross = 0;
    double duration = 0;
};

Recording record(int plates, const BenchArgs& a) {
    DemoParams p;
    // The demo needs at least 50 links: fewer plates across the chain below 500 plates.
    p.platesAcross = std::clamp(plates / 50, 1, 10);
    p.plates = plates;
    const int totalFrames = a.warmup + a.frames + 1;
    const double needed = totalFrames * a.timeStep;
    p.frames = std::max(2, int(std::ceil(needed * 60)) + 1);
    p.duration = p.frames / 60.0;
    DemoChain chain(p);
    const ChainInfo& info = chain.info();
    std::vector<StripState> all, frame;
    std::vector<BodyPose> poses, framePoses;
    all.reserve(info.frameCount() * info.plateCount());
    poses.reserve(info.frameCount() * info.bodyCount());
    for (size_t k = 0; k < info.frameCount(); ++k) {
        chain.readFrame(k, frame);
        all.insert(all.end(), frame.begin(), frame.end());
        chain.readBodyPoses(k, framePoses);
        poses.insert(poses.end(), framePoses.begin(), framePoses.end());
    }
    Recording r;
    r.links = chain.links();
    r.platesAcross = chain.platesAcross();
    r.duration = info.frameTimes.back();
    ChainInfo whole = info;
    whole.fields.resize(1);
    r.whole = std::make_unique<MemorySource>(whole, all, std::vector<glm::dvec4>{}, std::move(poses));
    r.source = std::make_unique<MemorySource>(platesOnly(info), std::move(all));
    return r;
}

struct ConfigSpec {
    bool staticPath = false, replicated = false, noCulling = false, unsorted = false, lod = false;
    bool viewer = false;  // through the Viewer class (lod: lod=auto, or lod=fine with fine)
    bool fine = false;
    bool platesAlone = false;  // viewer with pins=off&pulleys=off
    bool orbit = false;        // viewer at one time, the camera orbiting
    DeformPath path = DeformPath::Gpu;
    int maxUniformVectors = 0;
};

ConfigSpec specOf(const std::string& name) {
    ConfigSpec s;
    if (name == "cpu") s.path = DeformPath::Cpu;
    if (name == "static") s.staticPath = true;
    if (name.find("replicated") != std::string::npos) s.replicated = true;
    if (name == "gpu-nocull") s.noCulling = true;
    if (name == "gpu-unsorted") s.unsorted = true;
    if (name.rfind("viewer", 0) == 0) s.viewer = true;
    s.lod = name == "gpu-lod" || (s.viewer && name != "viewer-nolod");  // every viewer config but nolod
    s.fine = name == "viewer-fine";
    s.platesAlone = name == "viewer-plates";
    s.orbit = name == "viewer-orbit";
    if (name.size() > 4 && name.compare(name.size() - 4, 4, "-128") == 0) s.maxUniformVectors = 128;
    return s;
}

struct Case {
    const Recording* rec = nullptr;
    std::string tessellation;
    std::vector<SceneMesh> meshes;
    StripDraw strips;  // at the first time; the frames overwrite the states
    LayerStyle layer;
    FieldStyle field;
    ViewParams view;
};

Case makeCase(const Recording& rec, const std::string& tessellation, const BenchArgs& a) {
    Case c;
    c.rec = &rec;
    c.tessellation = tessellation;
    c.meshes = plateMeshes(rec.source->info(), tessellation);
    ChainView v;
    v.zoom = a.zoom;
    v.range = RangeMode::Frame;
    v.tessellation = tessellation;
    v.width = a.width;
    v.height = a.height;
    if (!a.focus.empty()) {
        ViewSettings s;
        applySetting(s, "focus", a.focus);  // throws InputError("focus: ...")
        v.focusFirst = s.view.focusFirst;
        v.focusCount = s.view.focusCount;
    }
    FrameCache cache;
    const ChainFrame f = chainFrame(*rec.source, "demo", 0.0, v, cache, c.meshes);
    c.strips = f.scene.strips;
    c.strips.visible.clear();  // the demo has no invalid plates
    c.layer = f.scene.layers.at(0).style;
    c.layer.levelOfDetail = false;  // gpu-lod turns it on
    c.field = f.scene.field;
    c.view = sceneView(f.scene, sceneCamera(f.scene));
    return c;
}

// One configuration of a case: its caps, renderer and (static) snapshot, and its samples.
class Runner {
public:
    Runner(platform::Surface& ctx, Case& c, const std::string& config, const BenchArgs& a)
        : c_(c), spec_(specOf(config)), caps_(detectCaps(ctx.procAddress(), overridesOf(spec_))),
          renderer_(caps_, optionsOf(spec_)), layer_(c.layer) {
        layer_.levelOfDetail = spec_.lod;
        if (spec_.lod)
            addSceneMeshes(renderer_, c.meshes);
        else
            for (const SceneMesh& m : c.meshes) renderer_.addMesh(m.mesh, m.l);
        if (spec_.viewer) openViewer(ctx, a);
        r_.plates = int(c.strips.states.size());
        r_.links = c.rec->links;
        r_.platesAcross = c.rec->platesAcross;
        r_.tessellation = c.tessellation;
        r_.config = config;
        r_.verticesPerPlate = c.meshes.at(0).mesh.vertexCount();
        r_.trianglesPerPlate = c.meshes.at(0).mesh.triangleCount();
        r_.batching = spec_.viewer                    ? "Viewer"  // its own renderer's, after the frames
                      : spec_.staticPath              ? "pre-deformed VBO, passthrough.vert"
                      : spec_.path == DeformPath::Cpu ? "CPU deform, streamed VBO, passthrough.vert"
                                                      : renderer_.describe();
        if (spec_.staticPath) {
            snapshot_ = renderer_.bakeStatic(c.strips, layer_, c.view);
            r_.staticBytes = snapshot_->bytes;
            glFinish();
        }
    }

    // Frame `index` of the run (its time is index * timeStep); returns its wall time.
    double frame(int index, const BenchArgs& a, bool measure, RenderTarget& target) {
        const double t = std::fmod(index * a.timeStep, c_.rec->duration);
        const double p0 = processSeconds();
        const auto t0 = Clock::now();
        double interp = 0;
        DrawStats s;
        if (spec_.viewer) {
            if (spec_.orbit)
                viewer_->orbit(0.002, 0.0);  // about 0.6 degrees a frame, the time held
            else
                viewer_->set("time", exactNumber(t));
            viewer_->redraw({target.framebuffer(), target.drawWidth(), target.drawHeight(), a.samples});
        } else if (spec_.staticPath) {
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            s = renderer_.drawStatic(*snapshot_, layer_, c_.field, c_.view);
        } else {
            statesAtTime(*c_.rec->source, t, c_.strips.states, cache_);
            interp = secondsSince(t0);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            s = renderer_.draw(c_.strips, layer_, c_.field, c_.view, spec_.path);
        }
        glFinish();
        const double wall = secondsSince(t0);
        const double process = processSeconds() - p0;
        if (spec_.viewer) {
            // All of the viewer's frame: what it does outside the renderer's packing goes in
            // the interpolation column (interpolation, chain frame, camera, GL calls).
            const ViewerStatus st = viewer_->status();
            if (!st.error.empty()) throw std::runtime_error("viewer: " + st.error);
            s = st.stats;
            interp = std::max(0.0, st.drawMs * 1e-3 - s.cpuSeconds);
            if (measure) modelUs_.push_back(st.prepareMs * 1e3);
        }
        if (!measure) {
            r_.warmupFrames += 1;
            return wall;
        }
        r_.frames += 1;
        frameMs_.push_back(wall * 1e3);
        processMs_.push_back(process * 1e3);
        interpUs_.push_back(interp * 1e6);
        packUs_.push_back(s.cpuSeconds * 1e6);
        cpuUs_.push_back((interp + s.cpuSeconds) * 1e6);
        r_.perFrame = s;
        return wall;
    }

    Result result(const BenchArgs& a) {
        checkGl("bench frames");
        r_.cappedByBudget = r_.frames < a.frames;
        r_.frameMs = spreadOf(frameMs_);
        r_.processMs = spreadOf(processMs_);
        r_.interpolateUs = spreadOf(interpUs_);
        if (!modelUs_.empty()) r_.modelUs = spreadOf(modelUs_);
        r_.packUs = spreadOf(packUs_);
        r_.cpuUs = quantile(cpuUs_, 0.5);
        r_.verticesPerSecond =
            r_.frameMs.median > 0 ? double(r_.perFrame.vertices) / (r_.frameMs.median * 1e-3) : 0;
        if (viewer_) r_.batching = "Viewer: " + viewer_->status().batching;
        return r_;
    }

private:
    static CapsOverrides overridesOf(const ConfigSpec& s) {
        CapsOverrides o;
        o.maxVertexUniformVectors = s.maxUniformVectors;
        return o;
    }
    static RendererOptions optionsOf(const ConfigSpec& s) {
        RendererOptions o;
        o.forceReplicated = s.replicated;
        o.frustumCulling = !s.noCulling;
        o.frontToBack = !s.unsorted;
        return o;
    }

    // The viewer on a copy of the whole recording, with the case's settings: zoom, per-frame
    // colour range; the camera fitted to what it shows, as `view` fits it.
    void openViewer(platform::Surface& ctx, const BenchArgs& a) {
        ViewerOptions o;
        o.caps = overridesOf(spec_);
        o.instancing = -1;  // instancing=auto as `view` draws; viewer-replicated sets instancing=off
        o.frustumCulling = !spec_.noCulling;
        viewer_ = std::make_unique<Viewer>(ctx.procAddress(), o);
        viewer_->open(std::make_unique<MemorySource>(*c_.rec->whole), "demo");
        std::string state = "zoom=" + exactNumber(a.zoom) + "&range=frame&tess=" + c_.tessellation +
                            "&lod=" + (!spec_.lod ? "off" : spec_.fine ? "fine" : "auto");
        if (spec_.platesAlone) state += "&pins=off&pulleys=off";
        if (spec_.replicated) state += "&instancing=off";
        if (!a.focus.empty()) state += "&focus=" + a.focus;
        const std::string problems = viewer_->setState(state);
        if (!problems.empty()) throw std::runtime_error("viewer settings: " + problems);
    }

    Case& c_;
    ConfigSpec spec_;
    GlCaps caps_;  // before renderer_, which keeps a reference
    StripRenderer renderer_;
    LayerStyle layer_;
    std::unique_ptr<Viewer> viewer_;
    std::optional<StaticStrips> snapshot_;
    FrameCache cache_;
    Result r_;
    std::vector<double> frameMs_, processMs_, interpUs_, packUs_, cpuUs_, modelUs_;
};

// Every configuration of a case, frame by frame in turn (gpu, cpu, static, gpu, ...), so
// that a change in the machine's load hits them alike and their ratios hold. Stops after
// --frames rounds, or once the measured frames of all configurations took
// `budget` seconds (after at least --min-frames rounds).
std::vector<Result> runCase(platform::Surface& ctx, RenderTarget& target, Case& c, const BenchArgs& a,
                            double budget, const std::function<void(const std::string&)>& progress) {
    target.bind();
    c.layer.cullBackFaces = a.cull;  // the layer is opaque
    glClearColor(1, 1, 1, 1);
    std::vector<std::unique_ptr<Runner>> runners;
    for (const std::string& config : a.configs) {
        progress(config + " setup");
        runners.push_back(std::make_unique<Runner>(ctx, c, config, a));
    }
    progress("warm-up");
    const auto warmStart = Clock::now();
    for (int k = 0; k < a.warmup && (k == 0 || secondsSince(warmStart) < budget / 2); ++k)
        for (auto& r : runners) r->frame(k, a, false, target);
    progress("frames");
    const int first = a.warmup;  // warm-up frames that were skipped leave the times as they are
    double measured = 0;
    for (int k = 0; k < a.frames; ++k) {
        if (k >= a.minFrames && measured > budget) break;
        for (auto& r : runners) measured += r->frame(first + k, a, true, target);
    }
    std::vector<Result> results;
    for (auto& r : runners) results.push_back(r->result(a));
    return results;
}

const Result* find(const std::vector<Result>& rs, int plates, const std::string& tess, const std::string& config) {
    for (const Result& r : rs)
        if (r.plates == plates && r.tessellation == tess && r.config == config) return &r;
    return nullptr;
}

struct Ratios {
    int plates = 0;
    std::string tessellation;
    std::optional<double> gpuOverStatic, cpuOverGpu, bytesCpuOverGpu, gpuBytesPerPlate;
    std::optional<double> gpuOverStaticProcess, cpuOverGpuProcess;  // the same by process CPU time
};

std::vector<Ratios> ratiosOf(const std::vector<Result>& rs) {
    std::vector<Ratios> out;
    for (const Result& r : rs) {
        if (std::any_of(out.begin(), out.end(),
                        [&](const Ratios& q) { return q.plates == r.plates && q.tessellation == r.tessellation; }))
            continue;
        Ratios q;
        q.plates = r.plates;
        q.tessellation = r.tessellation;
        const Result* gpu = find(rs, r.plates, r.tessellation, "gpu");
        const Result* cpu = find(rs, r.plates, r.tessellation, "cpu");
        const Result* st = find(rs, r.plates, r.tessellation, "static");
        if (gpu && st) q.gpuOverStatic = gpu->frameMs.median / st->frameMs.median;
        if (gpu && cpu) q.cpuOverGpu = cpu->frameMs.median / gpu->frameMs.median;
        if (gpu && st) q.gpuOverStaticProcess = gpu->processMs.median / st->processMs.median;
        if (gpu && cpu) q.cpuOverGpuProcess = cpu->processMs.median / gpu->processMs.median;
        if (gpu && cpu) q.bytesCpuOverGpu = double(cpu->perFrame.bytesUploaded) / double(gpu->perFrame.bytesUploaded);
        if (gpu) q.gpuBytesPerPlate = double(gpu->perFrame.bytesUploaded) / gpu->plates;
        out.push_back(q);
    }
    return out;
}

const Ratios* findRatios(const std::vector<Ratios>& rs, int plates, const std::string& tess) {
    for (const Ratios& r : rs)
        if (r.plates == plates && r.tessellation == tess) return &r;
    return nullptr;
}

std::string opt(const std::optional<double>& v, int decimals = 2) { return v ? formatFixed(*v, decimals) : "-"; }

void printTable(std::ostream& out, const std::vector<Result>& rs, const std::vector<Ratios>& ratios,
                const std::string& context, const BenchArgs& a, double runS) {
    out << "stripview bench: " << context << ", " << a.width << "x" << a.height << ", samples " << a.samples
        << ", zoom " << formatValue(a.zoom, 6) << "\n";
    std::string lastCase;
    for (const Result& r : rs) {
        const std::string key = std::to_string(r.plates) + "/" + r.tessellation;
        if (key != lastCase) {
            lastCase = key;
            out << "\n" << r.plates << " plates (" << r.links << " links x " << r.platesAcross << "), " << r.tessellation
                << " tessellation, " << r.verticesPerPlate << " vertices and " << r.trianglesPerPlate
                << " triangles per plate\n";
            out << fmt::format("  {:<19} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>11} {:>6} {:>8}\n", "config",
                               "frames", "median ms", "p10 ms", "p90 ms", "proc ms", "interp us", "pack us",
                               "bytes/frame", "draws", "Mvert/s");
        }
        out << fmt::format("  {:<19} {:>5}{} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>11} {:>6} {:>8}\n", r.config, r.frames,
                           r.cappedByBudget ? "*" : " ", formatFixed(r.frameMs.median, 3), formatFixed(r.frameMs.p10, 3),
                           formatFixed(r.frameMs.p90, 3), formatFixed(r.processMs.median, 3),
                           formatFixed(r.interpolateUs.median, 1), formatFixed(r.packUs.median, 1),
                           r.perFrame.bytesUploaded, r.perFrame.drawCalls, formatFixed(r.verticesPerSecond / 1e6, 2));
        if (r.config.rfind("viewer", 0) == 0)  // what of the viewer's interp column its model takes
            out << "      of its interp: the model's frame " << formatFixed(r.modelUs.median, 1) << " us\n";
        if (const Ratios* q = findRatios(ratios, r.plates, r.tessellation);
            q && (&r == &rs.back() || (&r + 1)->plates != r.plates || (&r + 1)->tessellation != r.tessellation))
            out << "  gpu/static " << opt(q->gpuOverStatic) << " (process CPU " << opt(q->gpuOverStaticProcess)
                << "), cpu/gpu " << opt(q->cpuOverGpu) << " (process CPU " << opt(q->cpuOverGpuProcess)
                << "), bytes cpu/gpu " << opt(q->bytesCpuOverGpu, 0) << ", gpu bytes/plate "
                << opt(q->gpuBytesPerPlate, 1) << "\n";
    }
    out << "\n* fewer frames than --frames: stopped by the time budget (" << formatValue(a.budget, 6)
        << " s of measured frames per case, twice that at 1000 plates, default)\n";
    out << "run: " << formatFixed(runS, 1) << " s\n";
}

// The figures as Markdown tables, for BENCHMARKS.md (scripts/bench.sh splices them in).
void writeMarkdown(std::ostream& out, const std::vector<Result>& rs, const std::vector<Ratios>& ratios,
                   const std::string& context, const BenchArgs& a, double runS) {
    out << "Context: " << context << "; " << a.width << "x" << a.height << ", samples " << a.samples << ", zoom "
        << formatValue(a.zoom, 6) << ", time step " << formatFixed(a.timeStep, 5) << " s, back-face culling " << (a.cull ? "on" : "off")
        << "; up to " << a.frames << " frames per configuration (at least " << a.minFrames << "; a budget of "
        << formatValue(a.budget, 6) << " s of measured frames per case, twice that at 1000 plates, default), up to " << a.warmup
        << " warm-up; the whole run took " << formatFixed(runS, 0)
        << " s.\n";
    std::string lastCase;
    for (const Result& r : rs) {
        const std::string key = std::to_string(r.plates) + "/" + r.tessellation;
        if (key != lastCase) {
            lastCase = key;
            out << "\n#### " << r.plates << " plates (" << r.links << " links x " << r.platesAcross << "), "
                << r.tessellation << " tessellation, " << r.verticesPerPlate << " vertices and "
                << r.trianglesPerPlate << " triangles per plate\n\n"
                << "| config | frames | median ms | p10 ms | p90 ms | process CPU ms | interp us | pack us | "
                   "bytes / frame | draws | M vertices / s |\n"
                << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
        }
        out << "| " << r.config << " | " << r.frames << " | " << formatFixed(r.frameMs.median, 1) << " | "
            << formatFixed(r.frameMs.p10, 1) << " | " << formatFixed(r.frameMs.p90, 1) << " | "
            << formatFixed(r.processMs.median, 1) << " | " << formatFixed(r.interpolateUs.median, 0) << " | "
            << formatFixed(r.packUs.median, 0) << " | " << r.perFrame.bytesUploaded << " | "
            << r.perFrame.drawCalls << " | " << formatFixed(r.verticesPerSecond / 1e6, 2) << " |\n";
        const bool last = &r == &rs.back() || (&r + 1)->plates != r.plates || (&r + 1)->tessellation != r.tessellation;
        if (const Ratios* q = findRatios(ratios, r.plates, r.tessellation); q && last)
            out << "\nRatios: gpu / static " << opt(q->gpuOverStatic) << " (process CPU "
                << opt(q->gpuOverStaticProcess) << "), cpu / gpu " << opt(q->cpuOverGpu) << " (process CPU "
                << opt(q->cpuOverGpuProcess) << "), bytes per frame cpu / gpu " << opt(q->bytesCpuOverGpu, 0)
                << ", gpu bytes per plate " << opt(q->gpuBytesPerPlate, 2) << ".\n";
    }
}

Json spreadJson(const Spread& s) { return {{"median", s.median}, {"p10", s.p10}, {"p90", s.p90}}; }

Json optJson(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json toJson(const std::vector<Result>& rs, const std::vector<Ratios>& ratios, const GlCaps& caps,
            const BenchArgs& a, double runS) {
    Json j;
    j["schema"] = "stripview-bench/2";  // 2: no "goals" (verdicts are BENCHMARKS.md's)
    j["context"] = {{"gl_version", caps.version}, {"gl_renderer", caps.renderer}, {"gl_vendor", caps.vendor}};
    j["settings"] = {{"sweep", a.sweep},         {"width", a.width},         {"height", a.height},     {"samples", a.samples},
                     {"frames", a.frames},       {"warmup", a.warmup},     {"min_frames", a.minFrames},
                     {"budget_s", a.budget},     {"zoom", a.zoom},         {"time_step_s", a.timeStep}, {"cull", a.cull},
                     {"focus", a.focus}};
    j["results"] = Json::array();
    for (const Result& r : rs)
        j["results"].push_back({{"plates", r.plates},
                                {"links", r.links},
                                {"plates_across", r.platesAcross},
                                {"tessellation", r.tessellation},
                                {"vertices_per_plate", r.verticesPerPlate},
                {"triangles_per_plate", r.trianglesPerPlate},
                                {"config", r.config},
                                {"batching", r.batching},
                                {"frames", r.frames},
                                {"warmup_frames", r.warmupFrames},
                                {"capped_by_budget", r.cappedByBudget},
                                {"frame_ms", spreadJson(r.frameMs)},
                {"process_cpu_ms", spreadJson(r.processMs)},
                                {"interpolate_us", spreadJson(r.interpolateUs)},
                                {"pack_us", spreadJson(r.packUs)},
                                {"model_frame_us", spreadJson(r.modelUs)},
                                {"cpu_us", r.cpuUs},
                                {"bytes_per_frame", r.perFrame.bytesUploaded},
                                {"static_bytes", r.staticBytes},
                                {"draw_calls_per_frame", r.perFrame.drawCalls},
                                {"strips_per_frame", r.perFrame.strips},
                                {"bodies_per_frame", r.perFrame.bodies},
                                {"vertices_per_frame", r.perFrame.vertices},
                                {"vertices_per_s", r.verticesPerSecond}});
    j["ratios"] = Json::array();
    for (const Ratios& q : ratios)
        j["ratios"].push_back({{"plates", q.plates},
                               {"tessellation", q.tessellation},
                               {"gpu_over_static", optJson(q.gpuOverStatic)},
                               {"cpu_over_gpu", optJson(q.cpuOverGpu)},
                               {"gpu_over_static_process_cpu", optJson(q.gpuOverStaticProcess)},
                               {"cpu_over_gpu_process_cpu", optJson(q.cpuOverGpuProcess)},
                               {"bytes_cpu_over_gpu", optJson(q.bytesCpuOverGpu)},
                               {"gpu_bytes_per_plate", optJson(q.gpuBytesPerPlate)}});
    j["run_s"] = runS;
    return j;
}

// grid: every plate count with every tessellation. cross: every plate count at the middle
// tessellation given ("default" when it is among them) and every tessellation at the middle
// plate count given (1000 by default), the centre once: five cases instead of nine.
std::vector<std::pair<int, std::string>> sweepCases(const BenchArgs& a) {
    std::vector<std::pair<int, std::string>> cases;
    auto add = [&](int p, const std::string& t) {
        if (std::find(cases.begin(), cases.end(), std::make_pair(p, t)) == cases.end()) cases.emplace_back(p, t);
    };
    if (a.sweep == "grid") {
        for (int p : a.plates)
            for (const std::string& t : a.tessellations) add(p, t);
        return cases;
    }
    std::vector<int> plates = a.plates;
    std::sort(plates.begin(), plates.end());
    const int midPlates = plates[(plates.size() - 1) / 2];
    const bool hasDefault = std::count(a.tessellations.begin(), a.tessellations.end(), "default") > 0;
    const std::string midTess = hasDefault ? "default" : a.tessellations[(a.tessellations.size() - 1) / 2];
    for (int p : a.plates) {
        if (p == midPlates)
            for (const std::string& t : a.tessellations) add(p, t);
        else
            add(p, midTess);
    }
    return cases;
}

int runBench(BenchArgs a) {
    std::vector<std::string> configs;  // each once, in the order given
    for (const std::string& c : a.configs)
        if (std::find(configs.begin(), configs.end(), c) == configs.end()) configs.push_back(c);
    a.configs = configs;
    a.minFrames = std::min(a.minFrames, a.frames);
    for (int p : a.plates)
        if (p < 50) {
            std::cerr << "stripview bench: --plates: " << p << " is below 50 (the demo's smallest chain)\n";
            return kExitBadInput;
        }
    try {  // as every front end checks --focus (viewer/settings.hpp), before any GL
        ViewSettings focus;
        applySetting(focus, "focus", a.focus);
    } catch (const InputError& e) {
        std::cerr << "stripview bench: --" << e.what() << "\n";
        return kExitBadInput;
    }
    const auto runStart = Clock::now();
    const bool progress = isatty(STDERR_FILENO);
    try {
        if (!a.markdown.empty()) checkOutputName(a.markdown);  // before minutes of measuring
        platform::SurfaceOptions o;
        o.width = a.width;
        o.height = a.height;
        platform::Surface ctx = platform::Surface::create(o);
        const GlCaps caps = detectCaps(ctx.procAddress());
        RenderTarget target(caps, a.width, a.height, a.samples);
        std::vector<Result> results;
        std::map<int, Recording> recordings;
        for (const auto& [plates, tess] : sweepCases(a)) {
            auto it = recordings.find(plates);
            if (it == recordings.end()) {
                try {
                    it = recordings.emplace(plates, record(plates, a)).first;
                } catch (const std::invalid_argument& e) {
                    std::cerr << "stripview bench: --plates " << plates << ": " << e.what() << "\n";
                    return kExitBadInput;
                }
            }
            Case c = makeCase(it->second, tess, a);
            auto show = [&, plates = plates, tess = tess](const std::string& what) {
                if (progress) std::cerr << "\r" << plates << " plates, " << tess << ": " << what << "            ";
            };
            const double budget = plates == 1000 && tess == "default" ? 2 * a.budget : a.budget;
            for (Result& r : runCase(ctx, target, c, a, budget, show)) results.push_back(std::move(r));
        }
        if (progress) std::cerr << "\r" << std::string(60, ' ') << "\r";
        const std::vector<Ratios> ratios = ratiosOf(results);
        const double runS = secondsSince(runStart);
        const std::string context = caps.version + " / " + caps.renderer;
        if (!a.markdown.empty()) {
            std::ostringstream md;  // then one checked write (io/output_file.hpp)
            writeMarkdown(md, results, ratios, context, a, runS);
            writeFileAtomically(a.markdown, md.str().data(), md.str().size());
        }
        if (a.json) {
            printTable(std::cerr, results, ratios, context, a, runS);
            std::cout << toJson(results, ratios, caps, a, runS).dump(2) << "\n";
        } else {
            printTable(std::cout, results, ratios, context, a, runS);
        }
        flushStandardOutput();  // `>/dev/full` is a failure, not a silent success
    } catch (const std::exception& e) {  // no GL context, a GL error
        std::cerr << "stripview bench: " << e.what() << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace

CommandRun addBenchCommand(CLI::App& app) {
    auto a = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "Frame times of the demo chain: strip shader vs CPU deform vs a static buffer (BENCHMARKS.md)");
    cmd->add_option("--frames", a->frames, "Measured frames per configuration, at most (30)")->check(CLI::Range(1, 100000));
    cmd->add_option("--warmup", a->warmup, "Unmeasured frames first (3)")->check(CLI::Range(0, 1000));
    cmd->add_option("--min-frames", a->minFrames, "Measured frames even past the budget (3)")->check(CLI::Range(1, 1000));
    cmd->add_option("--budget", a->budget, "Seconds of measured frames per case before it stops (4; 1000 plates, default: 8)")
        ->check(CLI::Range(0.0, 3600.0));
    // The demo's largest chain: kMaxLinks (20000) links of 10 plates across (record()).
    cmd->add_option("--plates", a->plates, "Plate counts, comma separated, each 50..200000 (100,1000,10000)")
        ->delimiter(',')
        ->check(CLI::Range(50, 200000));
    cmd->add_option("--tessellation", a->tessellations, "coarse,default,fine (all)")
        ->delimiter(',')
        ->check(CLI::IsMember({"coarse", "default", "fine"}));
    cmd->add_option("--configs", a->configs, "gpu,gpu-replicated,gpu-128,gpu-replicated-128,cpu,static,viewer (these by default); "
                                          "gpu-nocull, gpu-unsorted, gpu-lod, viewer-fine, viewer-nolod, viewer-plates, "
                                          "viewer-replicated, viewer-orbit")
        ->delimiter(',')
        ->check(CLI::IsMember(kAllConfigs));
    cmd->add_option("--width", a->width, "Target width (640)")->check(CLI::Range(1, 16384));
    cmd->add_option("--height", a->height, "Target height (360)")->check(CLI::Range(1, 16384));
    cmd->add_option("--samples", a->samples, "Antialiasing samples, 1 = off (1)")->check(CLI::Range(1, 16));
    cmd->add_option("--zoom", a->zoom, "Deformation zoom (100)")->check(CLI::Range(0.0, 1e6));
    cmd->add_option("--time-step", a->timeStep, "Seconds the demo advances per frame (1/144)")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--sweep", a->sweep, "cross: plates at the middle tessellation + tessellations at the middle "
                                         "plate count (default); grid: every pair")
        ->check(CLI::IsMember({"cross", "grid"}));
    cmd->add_flag("--cull", a->cull, "Back-face culling (the plates are closed and opaque): half the triangles");
    cmd->add_option("--focus", a->focus, "Frame the camera on plates FIRST:LAST (a close-up)");
    cmd->add_option("--markdown", a->markdown, "Also write the tables as Markdown to this file (BENCHMARKS.md)");
    cmd->add_flag("--json", a->json, "JSON on stdout (stable keys, schema stripview-bench/1); the table on stderr");
    return [a] { return runBench(*a); };
}

}  // namespace stripview::app
