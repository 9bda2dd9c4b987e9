// `stripview export [INPUT] -o out.ply|out.obj|out.vtp [--frame N | --time T]` and
// `stripview export [INPUT] --all-frames -o out.pvd`: the deformed chain (CPU core, the same
// zoom and kinematics options as render) as a mesh for Blender (PLY, OBJ) or ParaView (VTP, or
// one .vtp per frame and a .pvd collection that plays them). No INPUT: the built-in demo chain.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/chain_input.hpp"
#include "app/export_glb.hpp"
#include "viewer/chain_view.hpp"
#include "app/commands.hpp"
#include "chain/csv_results.hpp"
#include "chain/interpolate.hpp"
#include "chain/mesh_export.hpp"
#include "chain/results_file.hpp"
#include "io/interrupt.hpp"
#include "io/output_file.hpp"
#include "io/output_folder.hpp"
#include "io/text.hpp"
#include "image/colormap.hpp"

namespace stripview::app {

namespace {

struct ExportArgs {
    ChainInputArgs chain;  // input, time, zoom, kinematics (shared with render and view)
    std::string output, format;
    bool allFrames = false;
    bool noColor = false, ascii = false, verbose = false;
    int every = 1;  // --every N (.glb)
};

// "stripview export: 42%" on a terminal, over the whole export.
struct Progress {
    bool on = ::isatty(STDERR_FILENO) != 0;
    int shown = -1;
    void operator()(double fraction) {
        if (!on) return;
        const int percent = int(100 * fraction);
        if (percent == shown) return;
        shown = percent;
        std::fprintf(stderr, "\rstripview export: %d%%", percent);
        std::fflush(stderr);
    }
    void clear() {
        if (on && shown >= 0) std::fprintf(stderr, "\r%*s\r", 30, "");
        shown = -1;
    }
};

struct Plan {
    MeshFormat format = MeshFormat::Ply;
    ViewSettings settings;  // zoom, auto fraction, kinematics, tessellation, time
    bool colors = false;
    ColorMap map = ColorMap::Viridis;
    VtpEncoding encoding = VtpEncoding::Base64;
};

// Every option checked before any work, each error naming the option.
Plan planFrom(const ExportArgs& a) {
    Plan p;
    const bool pvd = hasExtension(a.output, "pvd");
    const char* known[] = {"ply", "obj", "vtp"};
    std::string ext;
    for (const char* e : known)
        if (hasExtension(a.output, e)) ext = e;
    if (!a.format.empty()) {
        try {
            p.format = parseMeshFormat(a.format);
        } catch (const std::invalid_argument& e) {
            throw InputError(std::string("--format: ") + e.what());
        }
        if (a.allFrames && p.format != MeshFormat::Vtp)
            throw InputError("--all-frames: writes .vtp files and a .pvd collection, not --format " + a.format);
        if (!ext.empty() && ext != a.format)
            throw InputError("-o: " + a.output + " does not end in ." + a.format + " (--format " + a.format + ")");
        if (pvd && p.format != MeshFormat::Vtp)
            throw InputError("-o: " + a.output + " is a .pvd collection, of .vtp files, not --format " + a.format);
    } else if (pvd) {
        p.format = MeshFormat::Vtp;
    } else if (!ext.empty()) {
        p.format = parseMeshFormat(ext);
    } else {
        throw InputError("-o: " + a.output + ": cannot tell the format (end the name in .ply, .obj, .vtp or .pvd, or give --format)");
    }
    if (a.allFrames) {
        if (p.format != MeshFormat::Vtp)
            throw InputError(std::string("--all-frames: writes .vtp files and a .pvd collection, not --format ") +
                             meshFormatName(p.format));
        if (!pvd) throw InputError("--all-frames: -o names the .pvd collection, got '" + a.output + "'");
    } else if (pvd) {
        throw InputError("-o: " + a.output + ": a .pvd collection needs --all-frames");
    }
    if (a.ascii && p.format != MeshFormat::Vtp) throw InputError("--ascii: only for vtp");
    p.encoding = a.ascii ? VtpEncoding::Ascii : VtpEncoding::Base64;

    p.settings = chainSettings(a.chain);
    p.colors = p.format != MeshFormat::Vtp && !a.noColor;  // ParaView maps the field itself
    return p;
}

// Plates by their field; rigid bodies (plate index past the plates) steel grey.
void colorize(DeformedMesh& m, size_t plates, ColorMap map, const FieldRange& r) {
    m.colors.resize(m.vertexCount());
    for (size_t i = 0; i < m.vertexCount(); ++i)
        m.colors[i] = m.plate[i] >= plates ? glm::vec3(0.62f, 0.64f, 0.68f)
                                           : sampleColorMap(map, float((m.field[i] - r.min) / (r.max - r.min)));
}

// The meshes a picture of the view draws (chain_view.hpp plateMeshes, bodyMeshes), and the
// plates' alone for the CPU deform.
struct ExportMeshes {
    std::vector<SceneMesh> scene;
    std::vector<Mesh> plates, bodies;
};
ExportMeshes exportMeshes(const ChainInfo& info, const ChainView& v) {
    ExportMeshes m{plateMeshes(info, v.tessellation), {}, bodyMeshes(info)};
    for (const SceneMesh& s : m.scene) m.plates.push_back(s.mesh);
    return m;
}

// The frame a picture of the view shows at `time` (chain_view.hpp chainFrame, as render and
// the viewers build theirs): the states with the quantity shown, the plates skipped, the zoom,
// the colour range, the bodies shown. `run` (the whole run's scan) gives the zoom and range
// that need every frame; without one chainFrame reads them itself.
ChainFrame exportFrame(FrameSource& source, const std::string& name, double time, const ChainView& v,
                       const ExportMeshes& meshes, const RunScan* run, BodyCache& bodyCache) {
    FrameCache cache;
    return chainFrame(source, name, time, v, cache, meshes.scene, run, &meshes.bodies, &bodyCache);
}

// The frame's plates deformed on the CPU, and its bodies as the picture shows them (a cut
// sheave whole: the cut-away is the viewers').
DeformedMesh chainMesh(const ChainInfo& info, const ExportMeshes& meshes, const ChainFrame& f, const ChainView& v,
                       const std::function<void(size_t, size_t)>& progress) {
    DeformedMesh mesh = deformPlates(info, meshes.plates, f.scene.strips.states, f.zoom, v.kinematics, progress);
    const SceneBodies& b = f.scene.bodies;
    if (info.bodyCount() == 0 || b.draw.poses.empty()) return mesh;
    std::vector<uint8_t> shown(b.draw.poses.size());
    for (size_t i = 0; i < shown.size(); ++i) shown[i] = bodyShown(b, i);
    appendBodies(mesh, info, meshes.bodies, b.draw.poses, shown);
    return mesh;
}

void warnFrame(const ChainFrame& f, Progress& progress) {
    if (f.warnings.empty()) return;
    progress.clear();
    for (const std::string& w : f.warnings) std::cerr << "stripview export: warning: " << w << "\n";
}

// A DeformedMesh holds about 44 bytes a vertex (docs/limits.md): 128 M vertices, 5.6 GB.
constexpr size_t kMaxExportVertices = 128000000;

void checkExportVertices(const ChainInfo& info, const std::vector<Mesh>& meshes, const std::vector<StripState>& states) {
    size_t n = 0;
    for (size_t i = 0; i < states.size() && i < info.plateType.size(); ++i)
        if (isDrawable(states[i])) n += meshes.at(info.plateType[i]).vertexCount();
    if (n > kMaxExportVertices)
        throw InputError(std::to_string(n) + " vertices in one mesh, more than the " + std::to_string(kMaxExportVertices) +
                         " an export may have (--tessellation coarse)");
}

MeshExportMeta metaFor(const ChainInfo& info, const std::string& name, double time, double zoom, const QuantitySpec& q) {
    MeshExportMeta meta;
    meta.source = name;
    meta.fieldName = q.quantity == Quantity::Field ? info.fields.at(q.field).name : quantityInfo(q.quantity).name;
    meta.fieldUnit = quantityUnit(info, q);
    meta.time = time;
    meta.zoom = zoom;
    return meta;
}

// Export writes the field the colours show per vertex; an envelope (one value per plate over
// the run) is drawn by render and the viewers, not written here yet.
QuantitySpec instantaneousQuantity(const ChainInfo& info, const ChainView& v) {
    const QuantitySpec q = colorQuantity(info, v);
    if (q.envelope != Envelope::None)
        throw InputError("--color-by: " + quantitySpecName(info, q) + ": export writes instantaneous quantities, not envelopes");
    return q;
}

int exportOne(const ExportArgs& a, const Plan& p, FrameSource& source, const std::string& name) {
    const ChainInfo& info = source.info();
    const ChainView& v = p.settings.view;
    const double time = chainTime(info, a.chain, p.settings);
    const ExportMeshes meshes = exportMeshes(info, v);
    const QuantitySpec q = instantaneousQuantity(info, v);
    const auto start = std::chrono::steady_clock::now();
    Progress progress;
    BodyCache bodyCache;
    const ChainFrame f = exportFrame(source, name, time, v, meshes, nullptr, bodyCache);
    warnFrame(f, progress);
    checkExportVertices(info, meshes.plates, f.scene.strips.states);
    const double zoom = f.zoom;
    DeformedMesh mesh = chainMesh(info, meshes, f, v, [&](size_t done, size_t total) {
        progress(0.9 * double(done) / double(total));
    });
    if (p.colors) colorize(mesh, info.plateCount(), f.scene.field.map, f.fieldRange);  // the picture's range
    exportMesh(a.output, p.format, mesh, metaFor(info, name, time, zoom, q), p.encoding, OutputOptions{true});
    progress.clear();
    if (a.verbose)
        std::cerr << "stripview export: wrote " << a.output << ": " << info.plateCount() << " plates, "
                  << mesh.vertexCount() << " vertices, " << mesh.triangleCount() << " triangles, t = " << time
                  << " s, zoom " << zoom << ", "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    return kExitOk;
}

// The frames as .vtp files in a fresh folder beside the .pvd ("run_frames.<hex>/run_0.vtp"),
// the .pvd written last and exchanged into place (io/output_folder.hpp): a failure or Ctrl-C
// leaves the previous collection whole, a success replaces it whole, and two runs writing one
// .pvd never mix their frames.
int exportAll(const ExportArgs& a, const Plan& p, FrameSource& source, const std::string& name) {
    const ChainInfo& info = source.info();
    const ChainView& v = p.settings.view;
    const ExportMeshes meshes = exportMeshes(info, v);
    const QuantitySpec q = instantaneousQuantity(info, v);
    const auto start = std::chrono::steady_clock::now();
    Progress progress;
    BodyCache bodyCache;

    // One zoom for the whole run, so the animation does not breathe (as in the viewers).
    const RunScan run = v.autoZoom ? scanRun(source, q) : RunScan{};  // VTP: no colours, no range
    double zoom = v.zoom;

    const std::string stem = std::filesystem::path(a.output).stem().string();  // without ".pvd"
    const int digits = int(std::to_string(info.frameCount() - 1).size());
    std::vector<PvdEntry> entries;
    size_t vertices = 0;
    try {
        OutputFolder frames = OutputFolder::create(a.output, stem);
        for (size_t k = 0; k < info.frameCount(); ++k) {
            const ChainFrame f = exportFrame(source, name, info.frameTimes[k], v, meshes, &run, bodyCache);
            warnFrame(f, progress);
            checkExportVertices(info, meshes.plates, f.scene.strips.states);
            zoom = f.zoom;
            const DeformedMesh mesh = chainMesh(info, meshes, f, v, [&](size_t done, size_t total) {
                progress((double(k) + 0.9 * double(done) / double(total)) / double(info.frameCount()));
            });
            char number[32];
            std::snprintf(number, sizeof number, "_%0*zu.vtp", digits, k);
            const std::string file = frames.stem() + number, path = frames.add(file);
            exportMesh(path, MeshFormat::Vtp, mesh, metaFor(info, name, info.frameTimes[k], zoom, q), p.encoding);
            if (k == 0) {  // the frames are about the same size: all of them must fit
                struct stat st {};
                if (::stat(path.c_str(), &st) == 0)
                    requireFreeSpace(path, uint64_t(st.st_size) * (info.frameCount() - 1) + (uint64_t(1) << 20));
            }
            entries.push_back({info.frameTimes[k], frames.relative(file)});
            vertices += mesh.vertexCount();
        }
        OutputFile index = OutputFile::create(a.output);
        writePvd(entries, [&](const std::string& bytes) { index.write(bytes); });
        frames.publishWith(index);
    } catch (...) {
        progress.clear();  // the folder and the index's temporary are removed on the way out
        throw;
    }
    progress.clear();
    if (a.verbose)
        std::cerr << "stripview export: wrote " << a.output << " and " << entries.size() << " .vtp files: "
                  << info.plateCount() << " plates, " << vertices << " vertices in all, zoom " << zoom << ", "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    return kExitOk;
}

int runExport(const ExportArgs& a) {
    if (hasExtension(a.output, "glb"))  // the animated glTF: export_glb.cpp
        return exportGlb(a.chain, a.output, GlbExportArgs{a.format, a.allFrames, a.ascii, a.noColor, a.every, a.verbose});
    const std::string name = printable(chainInputName(a.chain));
    return reportFailures("export", name, [&] {
        const Plan plan = planFrom(a);
        checkOutputName(a.output, OutputOptions{!a.allFrames});  // before any work
        checkOutputIsNotInput(a.output, chainInputFiles(a.chain));
        std::unique_ptr<FrameSource> source = openChainInput(a.chain);
        return a.allFrames ? exportAll(a, plan, *source, name) : exportOne(a, plan, *source, name);
    });
}

}  // namespace

CommandRun addExportCommand(CLI::App& app) {
    auto a = std::make_shared<ExportArgs>();
    CLI::App* cmd = app.add_subcommand(
        "export", "Write the deformed chain as a mesh: PLY/OBJ (Blender), VTP or a .pvd of every frame (ParaView), or the run animated as glTF (.glb)");
    addChainInputOptions(cmd, a->chain);
    cmd->add_option("-o,--output", a->output, "Output .ply, .obj, .vtp, .glb (animated glTF), or .pvd with --all-frames")->required();
    cmd->add_option("--format", a->format, "ply | obj | vtp (default: from the output name)");
    cmd->add_flag("--all-frames", a->allFrames,
                  "vtp: the .pvd collection and one .vtp per frame in a folder beside it (<stem>_frames.<id>/)")
        ->excludes(cmd->get_option("--frame"))
        ->excludes(cmd->get_option("--time"));
    // ply/obj colours: the picture's (settings range, min, max, map: one table, settings.hpp).
    for (const char* key : {"range", "min", "max", "map"}) addKeyOption(cmd, a->chain, key);
    cmd->add_flag("--no-color", a->noColor, "ply/obj: no vertex colours");
    cmd->add_flag("--ascii", a->ascii, "vtp: ASCII data arrays instead of base64");
    cmd->add_flag("-v,--verbose", a->verbose, "Print counts, zoom and time taken");
    cmd->add_option("--every", a->every, "glb: every Nth frame of the run (0, N, 2N, ...; default 1)");
    addBodyOptions(cmd, a->chain);
    return [a] { return runExport(*a); };
}

}  // namespace stripview::app
