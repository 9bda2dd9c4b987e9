// `stripview export [INPUT] -o out.ply|out.obj|out.vtp|out.vtm [--frame N | --time T]` and
// `stripview export [INPUT] --all-frames [--every N] -o out.pvd`: the deformed chain (CPU core,
// the same zoom and kinematics options as render) as meshes for Blender (PLY, OBJ) or ParaView
// (VTP; a .vtm multiblock of plates, pins, sheaves; a .pvd of one .vtm per frame). Every plate
// field and the --quantities asked for are arrays with their unit; the bodies are meshes of
// their own with their field. No INPUT: the built-in demo chain.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/chain_input.hpp"
#include "app/export_glb.hpp"
#include "viewer/chain_view.hpp"
#include "app/commands.hpp"
#include "chain/csv_results.hpp"
#include "chain/interpolate.hpp"
#include "chain/mesh_export.hpp"
#include "chain/quantity_spec.hpp"
#include "chain/results_file.hpp"
#include "io/interrupt.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"
#include "io/output_folder.hpp"
#include "io/text.hpp"
#include "image/colormap.hpp"
#include "viewer/stopwatch.hpp"

namespace stripview::app {

namespace {

// The default --max-size: well above a single frame of any chain the viewers draw, below what
// fills a laptop's disk by mistake (the demo's --all-frames was 959 MB before vertices were
// shared). 0 lifts the limit.
constexpr const char* kDefaultMaxSize = "2G";
// From this size on the estimate is printed before writing (always with --verbose).
constexpr uint64_t kAnnounceBytes = 100000000;

struct ExportArgs {
    ChainInputArgs chain;  // input, time, zoom, kinematics (shared with render and view)
    std::string output, format, quantities, maxSize = kDefaultMaxSize;
    bool allFrames = false;
    size_t every = 1;  // --every N: with --all-frames, and for a .glb
    bool noColor = false, ascii = false, verbose = false;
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
    VtpEncoding encoding = VtpEncoding::Base64;
    uint64_t maxBytes = 0;  // 0: no limit
};

// "500M", "2G", "1.5G", "800k", "123" (bytes), an optional trailing "B"; decimal units.
uint64_t parseSize(const std::string& text) {
    const auto bad = [&] {
        return InputError("--max-size: expected a size like 500M, 2G or 0 (no limit), got '" + text + "'");
    };
    std::string t = text;
    if (!t.empty() && (t.back() == 'B' || t.back() == 'b')) t.pop_back();
    double scale = 1;
    if (!t.empty()) switch (t.back()) {
            case 'k': case 'K': scale = 1e3; break;
            case 'M': case 'm': scale = 1e6; break;
            case 'G': case 'g': scale = 1e9; break;
            case 'T': case 't': scale = 1e12; break;
            default: break;
        }
    if (scale != 1) t.pop_back();
    if (t.empty() || t.find_first_not_of("0123456789.") != std::string::npos) throw bad();
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || !std::isfinite(v) || v * scale > 1e18) throw bad();
    return uint64_t(v * scale);
}

// "959 MB", "12.3 kB": three digits, decimal units (as --max-size takes them).
std::string sizeText(uint64_t bytes) {
    const char* units[] = {"bytes", "kB", "MB", "GB", "TB"};
    double v = double(bytes);
    int u = 0;
    while (v >= 1000 && u < 4) v /= 1000, ++u;
    return (u == 0 ? formatFixed(v, 0) : formatValue(v, 3)) + " " + units[u];
}

// The extensions export writes, each with its format ("pvd": a collection of .vtm, --all-frames).
bool knownExtension(const std::string& output, std::string& ext) {
    for (const char* e : {"ply", "obj", "vtp", "vtm"})
        if (hasExtension(output, e)) ext = e;
    return !ext.empty();
}

// Every option checked before any work, each error naming the option.
Plan planFrom(const ExportArgs& a) {
    Plan p;
    const bool pvd = hasExtension(a.output, "pvd");
    std::string ext;
    knownExtension(a.output, ext);
    if (!a.format.empty()) {
        try {
            p.format = parseMeshFormat(a.format);
        } catch (const std::invalid_argument& e) {
            throw InputError(std::string("--format: ") + e.what());
        }
        if (a.allFrames && p.format != MeshFormat::Vtm)
            throw InputError("--all-frames: writes .vtm files and a .pvd collection, not --format " + a.format);
        if (!ext.empty() && ext != a.format)
            throw InputError("-o: " + a.output + " does not end in ." + a.format + " (--format " + a.format + ")");
        if (pvd && p.format != MeshFormat::Vtm)
            throw InputError("-o: " + a.output + " is a .pvd collection, of .vtm files, not --format " + a.format);
    } else if (pvd) {
        p.format = MeshFormat::Vtm;
    } else if (!ext.empty()) {
        p.format = parseMeshFormat(ext);
    } else {
        throw InputError("-o: " + a.output +
                         ": cannot tell the format (end the name in .ply, .obj, .vtp, .vtm or .pvd, or give --format)");
    }
    if (a.every < 1) throw InputError("--every: expected a whole number >= 1, got " + std::to_string(a.every));
    if (a.allFrames) {
        if (p.format != MeshFormat::Vtm)
            throw InputError(std::string("--all-frames: writes .vtm files and a .pvd collection, not --format ") +
                             meshFormatName(p.format));
        if (!pvd) throw InputError("--all-frames: -o names the .pvd collection, got '" + a.output + "'");
    } else if (pvd) {
        throw InputError("-o: " + a.output + ": a .pvd collection needs --all-frames");
    }
    if (a.every != 1 && !a.allFrames) throw InputError("--every: only with --all-frames or a .glb");
    if (a.ascii && p.format != MeshFormat::Vtp && p.format != MeshFormat::Vtm)
        throw InputError("--ascii: only for vtp and vtm");
    p.encoding = a.ascii ? VtpEncoding::Ascii : VtpEncoding::Base64;
    p.maxBytes = parseSize(a.maxSize);

    p.settings = chainSettings(a.chain);
    p.colors = (p.format == MeshFormat::Ply || p.format == MeshFormat::Obj) && !a.noColor;  // ParaView maps itself
    return p;
}

// The kinematic quantities --quantities names ("all": every one), in the order given, and the
// colour quantity when it is one: each becomes an array beside the fields (which are always
// written). Throws InputError naming the option.
std::vector<Quantity> quantitiesFrom(const ChainInfo& info, const std::string& text, const QuantitySpec& color) {
    std::vector<Quantity> out;
    const auto add = [&](Quantity q) {
        if (q != Quantity::Field && std::find(out.begin(), out.end(), q) == out.end()) out.push_back(q);
    };
    std::stringstream list(text);
    std::string name;
    while (std::getline(list, name, ',')) {
        if (name == "all") {
            size_t n = 0;
            const QuantityInfo* all = kinematicQuantities(n);
            for (size_t i = 0; i < n; ++i) add(all[i].quantity);
            continue;
        }
        QuantitySpec q;
        try {
            q = parseQuantitySpec(info, name);
        } catch (const InputError& e) {
            throw InputError(std::string("--quantities: ") + e.what());
        }
        if (q.envelope != Envelope::None || q.difference)
            throw InputError("--quantities: " + name + ": export writes instantaneous quantities, not envelopes");
        add(q.quantity);  // a field: written anyway
    }
    add(color.quantity);
    return out;
}

// The meshes a picture of the view draws (chain_view.hpp plateMeshes, bodyMeshes), and the
// ones written: the same with their smooth surfaces' vertices shared (weldVertices).
struct ExportMeshes {
    std::vector<SceneMesh> scene;
    std::vector<Mesh> bodies;                // as the picture has them (chainFrame)
    std::vector<Mesh> plates, weldedBodies;  // written
};
ExportMeshes exportMeshes(const ChainInfo& info, const ChainView& v) {
    ExportMeshes m{plateMeshes(info, v.tessellation), bodyMeshes(info), {}, {}};
    for (const SceneMesh& s : m.scene) m.plates.push_back(weldVertices(s.mesh));
    for (const Mesh& b : m.bodies) m.weldedBodies.push_back(weldVertices(b));
    return m;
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

// Export writes the field the colours show per vertex; an envelope (one value per plate over
// the run) is drawn by render and the viewers, not written here yet.
QuantitySpec instantaneousQuantity(const ChainInfo& info, const ChainView& v) {
    const QuantitySpec q = colorQuantity(info, v);
    if (q.envelope != Envelope::None)
        throw InputError("--color-by: " + quantitySpecName(info, q) + ": export writes instantaneous quantities, not envelopes");
    return q;
}

// What one export reads and keeps from frame to frame.
struct Exporter {
    FrameSource& source;
    std::string name;  // the input's, for warnings and headers
    const Plan& plan;
    ExportMeshes meshes;
    QuantitySpec color;
    std::vector<Quantity> quantities;
    BodyCache bodyCache;
    std::vector<FrameCache> fieldCaches;  // one per field (a cache holds one field's frames)
    Progress progress;
};

// One frame as written: the plates with every field and quantity, and the bodies shown, one
// mesh per kind ("pins", "sheaves", "meshes"), each with the body field.
struct FrameMeshes {
    double time = 0, zoom = 1;
    DeformedMesh plates;
    std::vector<std::pair<std::string, DeformedMesh>> bodies;
    size_t bodyCount() const {
        std::set<uint32_t> ids;
        for (const auto& b : bodies) ids.insert(b.second.plate.begin(), b.second.plate.end());
        return ids.size();
    }
};

// Plates by their field (the picture's range and map); rigid bodies steel grey.
void colorize(DeformedMesh& m, ColorMap map, const FieldRange& r) {
    m.colors.resize(m.vertexCount());
    for (size_t i = 0; i < m.vertexCount(); ++i)
        m.colors[i] = sampleColorMap(map, float((m.field[i] - r.min) / (r.max - r.min)));
}
void colorizeBody(DeformedMesh& m) { m.colors.assign(m.vertexCount(), glm::vec3(0.62f, 0.64f, 0.68f)); }

std::string bodyFieldName(const ChainInfo& info) { return info.bodyField.name.empty() ? "body_field" : info.bodyField.name; }

// The frame a picture of the view shows at `time` (chain_view.hpp chainFrame, as render and the
// viewers build theirs: the plates skipped, the zoom, the colour range, the bodies shown),
// deformed on the CPU with each field and quantity as an array. `run` (the whole run's scan)
// gives the zoom that needs every frame; without one chainFrame reads it itself.
FrameMeshes frameMeshes(Exporter& e, double time, const RunScan* run, const std::function<void(double)>& progress) {
    const ChainInfo& info = e.source.info();
    const ChainView& v = e.plan.settings.view;
    FrameCache cache;
    const ChainFrame f = chainFrame(e.source, e.name, time, v, cache, e.meshes.scene, run, &e.meshes.bodies, &e.bodyCache);
    warnFrame(f, e.progress);
    const std::vector<StripState>& shown = f.scene.strips.states;  // skipped plates are not drawable
    checkExportVertices(info, e.meshes.plates, shown);
    FrameMeshes out;
    out.time = time;
    out.zoom = f.zoom;
    out.plates = deformPlates(info, e.meshes.plates, shown, f.zoom, v.kinematics, [&](size_t done, size_t total) {
        progress(0.8 * double(done) / double(total));
    });
    std::vector<HermiteValues> h(info.plateCount());
    std::vector<StripState> states;
    for (size_t c = 0; c < info.fieldCount(); ++c) {
        statesAtTime(e.source, time, states, e.fieldCaches.at(c), c);
        for (size_t i = 0; i < states.size(); ++i) h[i] = fieldHermite(states[i]);
        out.plates.arrays.push_back(
            {info.fields[c].name, info.fields[c].unit, plateValues(info, e.meshes.plates, shown, h, v.kinematics)});
    }
    for (Quantity q : e.quantities) {  // the kinematics, the same in every field's read
        for (size_t i = 0; i < shown.size(); ++i) h[i] = quantityHermite(shown[i], info.types[info.plateType[i]].pitch, q);
        out.plates.arrays.push_back({quantityInfo(q).name, quantityInfo(q).unit,
                                     plateValues(info, e.meshes.plates, shown, h, v.kinematics)});
    }
    progress(0.9);
    if (e.plan.colors) colorize(out.plates, f.scene.field.map, f.fieldRange);

    const SceneBodies& b = f.scene.bodies;
    if (info.bodyCount() == 0 || b.draw.poses.empty()) return out;
    for (BodyKind kind : {BodyKind::Pin, BodyKind::Sheave, BodyKind::Mesh}) {
        std::vector<uint8_t> include(b.draw.poses.size());
        bool any = false;
        for (size_t j = 0; j < include.size(); ++j) {
            include[j] = bodyShown(b, j) && info.bodyTypes[info.bodyType[j]].kind == kind;
            any = any || include[j];
        }
        if (!any) continue;
        DeformedMesh m = placeBodies(info, e.meshes.weldedBodies, b.draw.poses, include);
        if (info.bodiesHaveField) m.arrays.push_back({bodyFieldName(info), info.bodyField.unit, m.field});
        if (e.plan.colors) colorizeBody(m);
        out.bodies.emplace_back(std::string(bodyKindName(kind)) + "s", std::move(m));
    }
    return out;
}

// The bodies of every kind in one mesh (PLY and OBJ hold them as one object or file).
DeformedMesh joined(const std::vector<std::pair<std::string, DeformedMesh>>& bodies) {
    DeformedMesh all;
    for (const auto& [kind, m] : bodies) {
        const uint32_t base = uint32_t(all.vertexCount());
        all.positions.insert(all.positions.end(), m.positions.begin(), m.positions.end());
        all.normals.insert(all.normals.end(), m.normals.begin(), m.normals.end());
        all.field.insert(all.field.end(), m.field.begin(), m.field.end());
        all.plate.insert(all.plate.end(), m.plate.begin(), m.plate.end());
        all.colors.insert(all.colors.end(), m.colors.begin(), m.colors.end());
        for (uint32_t i : m.triangles) all.triangles.push_back(base + i);
        if (all.arrays.empty()) all.arrays = m.arrays;
        else
            for (size_t a = 0; a < m.arrays.size(); ++a)
                all.arrays[a].values.insert(all.arrays[a].values.end(), m.arrays[a].values.begin(), m.arrays[a].values.end());
    }
    return all;
}

MeshExportMeta platesMeta(const Exporter& e, const FrameMeshes& f) {
    const ChainInfo& info = e.source.info();
    MeshExportMeta meta;
    meta.source = e.name;
    meta.fieldName = e.color.quantity == Quantity::Field ? info.fields.at(e.color.field).name : quantityInfo(e.color.quantity).name;
    meta.fieldUnit = quantityUnit(info, e.color);
    meta.scalars = arrayLabel(meta.fieldName, meta.fieldUnit);
    meta.time = f.time;
    meta.zoom = f.zoom;
    return meta;
}

MeshExportMeta bodiesMeta(const Exporter& e, const FrameMeshes& f) {
    const ChainInfo& info = e.source.info();
    MeshExportMeta meta = platesMeta(e, f);
    meta.partName = "body";
    meta.fieldName = info.bodiesHaveField ? bodyFieldName(info) : "";
    meta.fieldUnit = info.bodiesHaveField ? info.bodyField.unit : "";
    meta.scalars = info.bodiesHaveField ? arrayLabel(meta.fieldName, meta.fieldUnit) : "";
    return meta;
}

// One file of an export: its name (beside -o, or in the collection's folder), its bytes, and
// for a text file an upper bound of their count (textBytesBound; 0: count them by writing).
struct Member {
    std::string name;
    std::function<void(const PutBytes&)> produce;
    uint64_t bound = 0;
};

std::string stemOf(const std::string& path) { return std::filesystem::path(path).stem().string(); }
std::string besideOutput(const std::string& output, const std::string& name) {
    return (std::filesystem::path(output).parent_path() / name).string();
}
// The stem as OutputFolder makes it safe (io/output_folder.hpp), for members' names.
std::string safeStem(const std::string& output) { return safeOutputStem(stemOf(output)); }

// Where PLY puts the bodies: "chain.ply" -> "chain_bodies.ply" beside it.
std::string bodiesPly(const std::string& output) { return besideOutput(output, stemOf(output) + "_bodies.ply"); }

// A .vtm and its blocks, one .vtp each: "<prefix>_plates.vtp", "<prefix>_pins.vtp", ...;
// `index` names them as `folder` + name (the folder holding them, relative to the .vtm).
std::vector<Member> vtmMembers(const Exporter& e, const FrameMeshes& f, const std::string& prefix,
                               const std::string& folder, const std::string& index) {
    std::vector<Member> out;
    std::vector<VtmBlock> blocks;
    const MeshExportMeta plates = platesMeta(e, f), bodies = bodiesMeta(e, f);
    const VtpEncoding enc = e.plan.encoding;
    const auto block = [&](const std::string& name, const DeformedMesh& m, const MeshExportMeta& meta) {
        const std::string file = prefix + "_" + name + ".vtp";
        out.push_back({file, [&m, meta, enc](const PutBytes& put) { writeVtp(m, meta, put, enc); },
                       enc == VtpEncoding::Ascii ? textBytesBound(MeshFormat::Vtp, m) : 0});
        blocks.push_back({name, folder + file});
    };
    block("plates", f.plates, plates);
    for (const auto& [kind, m] : f.bodies) block(kind, m, bodies);
    out.push_back({index, [blocks, plates](const PutBytes& put) { writeVtm(blocks, plates, put); }});
    return out;
}

// The files of one frame outside a collection, the first the -o file itself.
std::vector<Member> frameMembers(const Exporter& e, const FrameMeshes& f, const DeformedMesh& bodies,
                                 const std::string& output, const std::string& folder) {
    const MeshExportMeta meta = platesMeta(e, f);
    const std::string file = std::filesystem::path(output).filename().string();
    switch (e.plan.format) {
        case MeshFormat::Ply: {
            std::vector<Member> out{{file, [&f, meta](const PutBytes& put) { writePly(f.plates, meta, put); }}};
            if (bodies.vertexCount())
                out.push_back({std::filesystem::path(bodiesPly(output)).filename().string(),
                               [&bodies, m = bodiesMeta(e, f)](const PutBytes& put) { writePly(bodies, m, put); }});
            return out;
        }
        case MeshFormat::Obj:
            return {{file, [&f, &bodies, meta](const PutBytes& put) {
                         writeObj(f.plates, meta, put, bodies.vertexCount() ? &bodies : nullptr);
                     }, textBytesBound(MeshFormat::Obj, f.plates, bodies.vertexCount() ? &bodies : nullptr)}};
        case MeshFormat::Vtp:
            return {{file, [&f, meta, enc = e.plan.encoding](const PutBytes& put) { writeVtp(f.plates, meta, put, enc); },
                     e.plan.encoding == VtpEncoding::Ascii ? textBytesBound(MeshFormat::Vtp, f.plates) : 0}};
        case MeshFormat::Vtm: return vtmMembers(e, f, safeStem(output), folder, file);
    }
    return {};
}

// The bytes the members write: counted by writing them nowhere (binary: about a tenth of the
// time the deformation takes), a text file's bound taken instead (formatting every number
// twice would double an OBJ's time) unless `exact`.
uint64_t bytesOf(const std::vector<Member>& members, bool exact = false) {
    uint64_t n = 0;
    const PutBytes count = [&](const std::string& bytes) { n += bytes.size(); };
    for (const Member& m : members)
        if (m.bound && !exact) n += m.bound;
        else m.produce(count);
    return n;
}
bool anyBound(const std::vector<Member>& members) {
    return std::any_of(members.begin(), members.end(), [](const Member& m) { return m.bound != 0; });
}

// Before anything is written: the estimate against --max-size (exit 2), printed when large;
// a collection's (.vtm, .pvd) against the free space too (a single file that meets a full
// disk fails with ENOSPC and is removed). `bound`: the estimate is an upper bound ("at most").
void checkSize(const ExportArgs& a, const Plan& p, uint64_t bytes, const std::string& what, bool bound = false) {
    const std::string about = bound ? "at most " : "about ";
    if (p.maxBytes && bytes > p.maxBytes)
        throw InputError("--max-size: " + a.output + " would take " + about + sizeText(bytes) + what + ", more than the " +
                         sizeText(p.maxBytes) + " allowed (--max-size 0: no limit" +
                         (a.allFrames ? "; --every N, --tessellation coarse: less)" : "; --tessellation coarse: less)"));
    if (bytes >= kAnnounceBytes || a.verbose)
        std::cerr << "stripview export: writing " << about << sizeText(bytes) << what << " to " << printable(a.output) << "\n";
    if (p.format == MeshFormat::Vtm) requireFreeSpace(a.output, bytes + (uint64_t(1) << 20));
}

void writeMember(const std::string& path, const Member& m) { writeAtomically(path, m.produce); }

int exportOne(const ExportArgs& a, const Plan& p, FrameSource& source, const std::string& name) {
    const ChainInfo& info = source.info();
    const ChainView& v = p.settings.view;
    const double time = chainTime(info, a.chain, p.settings);
    Exporter e{source, name, p, exportMeshes(info, v), instantaneousQuantity(info, v), {}, {}, {}, {}};
    e.quantities = quantitiesFrom(info, a.quantities, e.color);
    e.fieldCaches.resize(info.fieldCount());
    const auto start = std::chrono::steady_clock::now();
    const FrameMeshes f = frameMeshes(e, time, nullptr, [&](double x) { e.progress(x); });
    const DeformedMesh bodies = p.format == MeshFormat::Vtm || p.format == MeshFormat::Vtp ? DeformedMesh{} : joined(f.bodies);
    if (p.format == MeshFormat::Vtp && !f.bodies.empty()) {
        e.progress.clear();
        std::cerr << "stripview export: warning: " << printable(a.output) << " holds the plates; the " << f.bodyCount()
                  << " bodies are written to a .vtm (-o " << printable(stemOf(a.output)) << ".vtm), not a .vtp\n";
    }
    if (a.output == "-" && bodies.vertexCount())
        throw InputError("-o -: the bodies go to a file of their own beside the PLY; name one (or --no-pins --pulleys off)");
    if (p.format == MeshFormat::Vtm) {
        // The estimate with a folder name of the same length: nothing is made before the check.
        const std::string placeholder(safeStem(a.output).size() + std::string("_frames.").size() + 12, 'x');
        const std::vector<Member> estimate = frameMembers(e, f, bodies, a.output, placeholder + "/");
        e.progress.clear();
        checkSize(a, p, bytesOf(estimate), " in " + std::to_string(estimate.size()) + " files", anyBound(estimate));
        OutputFolder blocks = OutputFolder::create(a.output, safeStem(a.output));
        const std::string folder = std::filesystem::path(blocks.path()).filename().string() + "/";
        std::vector<Member> members = frameMembers(e, f, bodies, a.output, folder);
        const Member index = members.back();
        members.pop_back();
        for (const Member& m : members) writeMember(blocks.add(m.name), m);
        OutputFile out = OutputFile::create(a.output);
        index.produce([&](const std::string& bytes) { out.write(bytes); });
        blocks.publishWith(out);
    } else {
        const std::vector<Member> members = frameMembers(e, f, bodies, a.output, "");
        e.progress.clear();
        checkSize(a, p, bytesOf(members), members.size() > 1 ? " in " + std::to_string(members.size()) + " files" : "",
                  anyBound(members));
        // Every file to its temporary first, then renamed: a failure leaves none of them.
        std::vector<OutputFile> files;
        for (const Member& m : members) {
            files.push_back(OutputFile::create(besideOutput(a.output, m.name), OutputOptions{true}));
            m.produce([&](const std::string& bytes) { files.back().write(bytes); });
        }
        for (size_t i = files.size(); i-- > 0;) files[i].commit();  // -o last
    }
    e.progress.clear();
    if (a.verbose)
        std::cerr << "stripview export: wrote " << a.output << ": " << info.plateCount() << " plates, "
                  << f.plates.vertexCount() << " vertices, " << f.plates.triangleCount() << " triangles, "
                  << f.bodyCount() << " bodies, t = " << formatValue(time, 9) << " s, zoom " << formatValue(f.zoom, 6)
                  << ", " << formatFixed(msSince(start) / 1e3, 1) << " s\n";
    return kExitOk;
}

// The frames as .vtm files (and their blocks' .vtp) in a fresh folder beside the .pvd
// ("run_frames.<hex>/run_0.vtm", "run_0_plates.vtp", ...), the .pvd written last and exchanged
// into place (io/output_folder.hpp): a failure or Ctrl-C leaves the previous collection whole,
// a success replaces it whole, and two runs writing one .pvd never mix their frames. The size
// of the first frame's files times the frames gives the estimate, before anything is written.
int exportAll(const ExportArgs& a, const Plan& p, FrameSource& source, const std::string& name) {
    const ChainInfo& info = source.info();
    const ChainView& v = p.settings.view;
    Exporter e{source, name, p, exportMeshes(info, v), instantaneousQuantity(info, v), {}, {}, {}, {}};
    e.quantities = quantitiesFrom(info, a.quantities, e.color);
    e.fieldCaches.resize(info.fieldCount());
    const auto start = std::chrono::steady_clock::now();

    std::vector<size_t> frames;
    for (size_t k = 0; k < info.frameCount(); k += a.every) frames.push_back(k);
    // One zoom for the whole run, so the animation does not breathe (as in the viewers).
    const RunScan run = v.autoZoom ? scanRun(source, e.color) : RunScan{};
    const std::string stem = safeStem(a.output);
    const int digits = int(std::to_string(info.frameCount() - 1).size());
    const auto prefixOf = [&](size_t k) {
        char number[32];
        std::snprintf(number, sizeof number, "_%0*zu", digits, k);
        return stem + number;
    };
    const auto progressOf = [&](size_t n) {
        return [&e, n, count = frames.size()](double x) { e.progress((double(n) + x) / double(count)); };
    };

    std::vector<PvdEntry> entries;
    size_t vertices = 0;
    double zoom = v.zoom;
    try {
        FrameMeshes first = frameMeshes(e, info.frameTimes[frames[0]], &run, progressOf(0));
        // One frame of many: counted exactly, text or not.
        const uint64_t perFrame =
            bytesOf(vtmMembers(e, first, prefixOf(frames[0]), "", prefixOf(frames[0]) + ".vtm"), true);
        e.progress.clear();
        checkSize(a, p, perFrame * frames.size() + 128 * frames.size(),
                  " (" + std::to_string(frames.size()) + " frames of " + sizeText(perFrame) + ")");
        OutputFolder folder = OutputFolder::create(a.output, stem);
        for (size_t n = 0; n < frames.size(); ++n) {
            const size_t k = frames[n];
            const FrameMeshes f = n == 0 ? std::move(first) : frameMeshes(e, info.frameTimes[k], &run, progressOf(n));
            const std::string prefix = prefixOf(k);
            for (const Member& m : vtmMembers(e, f, prefix, "", prefix + ".vtm")) writeMember(folder.add(m.name), m);
            entries.push_back({info.frameTimes[k], folder.relative(prefix + ".vtm")});
            vertices += f.plates.vertexCount();
            zoom = f.zoom;
        }
        OutputFile index = OutputFile::create(a.output);
        writePvd(entries, [&](const std::string& bytes) { index.write(bytes); });
        folder.publishWith(index);
    } catch (...) {
        e.progress.clear();  // the folder and the index's temporary are removed on the way out
        throw;
    }
    e.progress.clear();
    if (a.verbose)
        std::cerr << "stripview export: wrote " << a.output << " and " << entries.size() << " .vtm files: "
                  << info.plateCount() << " plates, " << vertices << " plate vertices in all, zoom "
                  << formatValue(zoom, 6) << ", " << formatFixed(msSince(start) / 1e3, 1) << " s\n";
    return kExitOk;
}

int runExport(const ExportArgs& a) {
    if (hasExtension(a.output, "glb"))  // the animated glTF: export_glb.cpp
        return exportGlb(a.chain, a.output, GlbExportArgs{a.format, a.allFrames, a.ascii, a.noColor, int(a.every), a.verbose});
    const std::string name = printable(chainInputName(a.chain));
    return reportFailures("export", name, [&] {
        const Plan plan = planFrom(a);
        checkOutputName(a.output, OutputOptions{!a.allFrames && plan.format != MeshFormat::Vtm});  // before any work
        std::vector<std::string> outputs{a.output};
        if (plan.format == MeshFormat::Ply && a.output != "-") outputs.push_back(bodiesPly(a.output));
        for (const std::string& out : outputs) checkOutputIsNotInput(out, chainInputFiles(a.chain));
        std::unique_ptr<FrameSource> source = openChainInput(a.chain);
        return a.allFrames ? exportAll(a, plan, *source, name) : exportOne(a, plan, *source, name);
    });
}

}  // namespace

CommandRun addExportCommand(CLI::App& app) {
    auto a = std::make_shared<ExportArgs>();
    CLI::App* cmd = app.add_subcommand(
        "export", "Write the deformed chain as meshes: PLY/OBJ (Blender), VTP, a VTM of plates and bodies, a .pvd "
                  "of every frame (ParaView), or the run animated as glTF (.glb)");
    addChainInputOptions(cmd, a->chain);
    cmd->add_option("-o,--output", a->output, "Output .ply, .obj, .vtp, .vtm, .glb (animated glTF), or .pvd with --all-frames")->required();
    cmd->add_option("--format", a->format, "ply | obj | vtp | vtm (default: from the output name)");
    cmd->add_flag("--all-frames", a->allFrames,
                  "The .pvd collection and one .vtm per frame in a folder beside it (<stem>_frames.<id>/)")
        ->excludes(cmd->get_option("--frame"))
        ->excludes(cmd->get_option("--time"));
    cmd->add_option("--every", a->every, "--all-frames and .glb: every Nth frame (0, N, 2N, ...)");
    cmd->add_option("--quantities", a->quantities,
                    "Kinematic quantities written as arrays besides every field: strain,twist,twist_rate,curvature,"
                    "slope or all");
    cmd->add_option("--max-size", a->maxSize,
                    std::string("Refuse (exit 2) an export estimated larger than this: 500M, 2G, 0 = no limit (default ") +
                        kDefaultMaxSize + ")");
    // ply/obj colours: the picture's (settings range, min, max, map: one table, settings.hpp).
    for (const char* key : {"range", "min", "max", "map"}) addKeyOption(cmd, a->chain, key);
    cmd->add_flag("--no-color", a->noColor, "ply/obj: no vertex colours");
    cmd->add_flag("--ascii", a->ascii, "vtp/vtm: ASCII data arrays instead of base64");
    cmd->add_flag("-v,--verbose", a->verbose, "Print counts, the size estimate, zoom and time taken");
    addBodyOptions(cmd, a->chain);
    return [a] { return runExport(*a); };
}

}  // namespace stripview::app
