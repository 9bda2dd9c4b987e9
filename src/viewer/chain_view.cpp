#include "viewer/chain_view.hpp"

#include <cmath>
#include <cstdio>

#include "chain/body_mesh.hpp"
#include "chain/plate_mesh.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"
#include "render/culling.hpp"
#include "viewer/scene.hpp"
#include "viewer/playback.hpp"
#include "chain/results_file.hpp"

namespace stripview {

FieldRange frameFieldRange(const std::vector<StripState>& states) {
    FieldRange r;
    for (const StripState& s : states)
        if (isDrawable(s)) {
            r.add(s.f0);
            r.add(s.f1);
        }
    return r;
}

FieldRange sourceFieldRange(FrameSource& source, size_t field) {
    QuantitySpec q;
    q.field = field;
    return sourceQuantityRange(source, q);
}

FieldRange sourceQuantityRange(FrameSource& source, const QuantitySpec& q) { return scanRun(source, q).range; }

void RunScan::add(const ChainInfo& info, const std::vector<StripState>& shown) {
    const FieldRange f = frameFieldRange(shown);
    if (!f.empty()) {
        range.add(f.min);
        range.add(f.max);
    }
    deformation = std::max(deformation, largestDeformation(info, shown));
    ++frames;
}

void RunScan::add(const ChainInfo& info, const std::vector<StripState>& shown, const QuantitySpec& q) {
    if (q.envelope != Envelope::None) {
        // showQuantity leaves the kinematics and a field as read: Q's value is the same from them.
        if (!envelope) envelope = std::make_shared<EnvelopePass>(info, std::vector<QuantitySpec>{q});
        envelope->add(frames, q.field, shown);
    }
    add(info, shown);
}

void RunScan::addBodies(const std::vector<BodyPose>& poses) {
    const FieldRange f = bodyFieldRange(poses);
    if (!f.empty()) bodyRange.add(f.min), bodyRange.add(f.max);
}

void scanNextFrame(FrameSource& source, const QuantitySpec& q, RunScan& run, std::vector<StripState>& states,
                   std::vector<BodyPose>& poses) {
    const ChainInfo& info = source.info();
    source.readFrame(run.frames, states, q.field);
    showQuantity(info, q, states);
    if (run.withBodies && info.bodiesHaveField && info.bodyCount() > 0) {
        source.readBodyPoses(run.frames, poses);
        run.addBodies(poses);
    }
    run.add(info, states, q);  // the frame counted last: it is the index read above
}

RunScan scanRun(FrameSource& source, const QuantitySpec& q, bool bodies) {
    RunScan r;
    r.withBodies = bodies;
    std::vector<StripState> states;
    std::vector<BodyPose> poses;
    while (r.frames < source.info().frameCount()) scanNextFrame(source, q, r, states, poses);
    return r;
}

FieldRange bodyFieldRange(const std::vector<BodyPose>& poses) {
    FieldRange r;
    for (const BodyPose& p : poses)
        if (std::isfinite(p.field)) r.add(p.field);
    return r;
}

FieldRange bodyColourRange(const FieldRange& frame, const FieldRange& run, const ChainView& view) {
    RangeMode mode = view.range == RangeMode::Fixed ? RangeMode::Global : view.range;
    FieldRange values = run;
    if (!frame.empty()) values.add(frame.min), values.add(frame.max);  // a scan on its way has not seen it
    if (mode == RangeMode::Auto)
        mode = isDiverging(view.map) && !values.empty() && values.min < 0 && values.max > 0 ? RangeMode::Symmetric
                                                                                           : RangeMode::Global;
    return colourRangeOf(mode == RangeMode::Frame ? frame : values, mode, view);
}

double largestDeformation(const ChainInfo& info, const std::vector<StripState>& states) {
    double d = 0;
    for (size_t i = 0; i < states.size() && i < info.plateType.size(); ++i) {
        const StripState& s = states[i];
        if (!isDrawable(s)) continue;
        const PlateType& t = info.types.at(info.plateType[i]);
        const double L = glm::length(s.B - s.A);
        d = std::max({d, std::abs(L - t.pitch), t.pitch * (std::abs(s.du0) + std::abs(s.du1)) / 4,
                      std::abs(s.phi1 - s.phi0) * t.height / 2});
    }
    return d;
}

double autoZoomFactor(const ChainInfo& info, const std::vector<StripState>& states, double fraction) {
    return autoZoomOf(info, largestDeformation(info, states), fraction);
}

double autoZoomOf(const ChainInfo& info, double d, double fraction) {
    double pitch = 0;
    for (const PlateType& t : info.types) pitch = std::max(pitch, t.pitch);
    // Below a millionth of a pitch is rounding (a chord stored in float is good to ~6e-8 of
    // it), not a deformation to magnify a million times.
    if (!(d > 1e-6 * pitch)) return 1.0;
    return std::clamp(fraction * pitch / d, 1.0, 1e6);
}

void viewDirection(const std::string& view, glm::dvec3& direction, glm::dvec3& up) {
    up = {0, 0, 1};
    if (view == "iso") direction = {0.35, -0.75, 1.0};
    else if (view == "top") direction = {0, 0, 1}, up = {0, 1, 0};
    else if (view == "front") direction = {0, -1, 0.02};
    else if (view == "side") direction = {1, 0, 0.02};
    else throw InputError("view: expected one of iso|top|front|side");
}

QuantitySpec colorQuantity(const ChainInfo& info, const ChainView& view) {
    QuantitySpec q;
    try {
        q = parseQuantitySpec(info, view.colorBy);
    } catch (const InputError& e) {
        throw InputError(std::string("color-by: ") + e.what());
    }
    if (q.difference)
        throw InputError("color-by: " + printable(view.colorBy, 40) + ": a difference needs a second run (--compare B)");
    return q;
}

namespace {

// Per type: whether some plate (body) has it.
std::vector<uint8_t> usedTypes(const std::vector<uint32_t>& typeOf, size_t types) {
    std::vector<uint8_t> used(types, 0);
    for (uint32_t t : typeOf)
        if (t < used.size()) used[t] = 1;
    return used;
}

const Mesh& meshOf(const Mesh& m) { return m; }
const Mesh& meshOf(const SceneMesh& m) { return m.mesh; }

// The non-empty meshes of `perType` (those of the used types), in type order, with `index`
// (per plate or body: its type) made an index among them. Renderers are given these alone:
// an unused type costs no GPU buffers and no pass over the bodies.
template <class M>
std::vector<M> usedMeshes(const std::vector<M>& perType, std::vector<uint32_t>& index) {
    std::vector<uint32_t> compact(perType.size(), 0);
    std::vector<M> used;
    for (size_t t = 0; t < perType.size(); ++t) {
        compact[t] = uint32_t(used.size());
        if (meshOf(perType[t]).vertexCount() > 0) used.push_back(perType[t]);
    }
    if (used.size() < perType.size())
        for (uint32_t& i : index) i = compact.at(i);
    return used;
}

}  // namespace

std::vector<Mesh> bodyMeshes(const ChainInfo& info) {
    // Only types some body uses get a mesh (a sheave's is about 49 kB; a file may list 65536
    // types and use one); the others are empty.
    const std::vector<uint8_t> used = usedTypes(info.bodyType, info.bodyTypes.size());
    std::vector<Mesh> meshes(info.bodyTypes.size());
    for (size_t t = 0; t < info.bodyTypes.size(); ++t)
        if (used[t]) meshes[t] = makeBodyMesh(info.bodyTypes[t]);
    return meshes;
}

std::vector<SceneMesh> plateMeshes(const ChainInfo& info, const std::string& tessellation) {
    // Only types some plate uses get a mesh: a file may list thousands it never uses. The
    // others are empty (their pitch kept), and a scene holds the used ones alone.
    const std::vector<uint8_t> used = usedTypes(info.plateType, info.types.size());
    std::vector<SceneMesh> meshes;
    meshes.reserve(info.types.size());
    const PlateMeshOptions options = stripview::tessellation(tessellation);
    for (size_t t = 0; t < info.types.size(); ++t) {
        if (!used[t]) {
            meshes.push_back({Mesh{}, info.types[t].pitch, {}});
            continue;
        }
        std::vector<PlateLevel> levels = plateLevels(info.types[t], options);
        SceneMesh m{std::move(levels.front().mesh), info.types[t].pitch, {}};
        m.coarser.assign(std::make_move_iterator(levels.begin() + 1), std::make_move_iterator(levels.end()));
        meshes.push_back(std::move(m));
    }
    return meshes;
}

void checkChainVertices(const ChainInfo& info, const std::vector<SceneMesh>& meshes, const std::vector<Mesh>& bodies,
                        const ChainView& view) {
    size_t plates = 0, shownBodies = 0;
    for (uint32_t t : info.plateType) plates += meshes.at(t).mesh.vertexCount();
    for (uint32_t t : info.bodyType) {
        const bool pulley = info.bodyTypes.at(t).kind == BodyKind::Sheave;
        if (pulley ? view.pulleys != PulleyDisplay::Off : view.pins) shownBodies += bodies.at(t).vertexCount();
    }
    const size_t drawn = plates * (view.undeformedOverlay ? 2 : 1) + shownBodies;
    if (drawn > kMaxDrawnVertices)
        throw InputError(std::to_string(drawn) + " vertices to draw, more than the " + std::to_string(kMaxDrawnVertices) +
                         " one image may have (--tessellation coarse, --no-pins, --pulleys off)");
}

namespace {

// Plates with NaN/Inf (or absurd values) in this frame are skipped; the rest still render.
// One warning line however many: 1000 NaN plates are not 1000 warnings.
void skipInvalidPlates(ChainFrame& f, const ChainInfo& info, const std::string& sourceName) {
    StripDraw& strips = f.scene.strips;
    strips.visible.assign(strips.states.size(), 1);
    const std::vector<PlateIssue> issues = findInvalidPlates(strips.states);
    for (const PlateIssue& issue : issues) strips.visible[issue.plate] = 0;
    if (issues.empty()) return;
    f.warnings.push_back(summarizeIssues(sourceName, frameAtOrAfter(info.frameTimes, f.time), issues) +
                         (issues.size() > 1 ? " (" + std::to_string(issues.size()) + " plates skipped)" : " (skipped)"));
}

// The deformed chain, and the rigidly placed rest shape over it when asked (translucent green).
void addLayers(Scene& s, const ChainView& view, double zoom) {
    LayerStyle deformed;
    deformed.kinematics = view.kinematics;
    deformed.zoom = zoom;
    deformed.fieldColors = view.fieldColors;
    deformed.material = {0.25f, 0.75f, 0.5f, 48.0f};
    deformed.cullBackFaces = true;  // closed, opaque plates: their inside is never seen
    deformed.levelOfDetail = view.lod != LodMode::Off;
    s.layers.push_back({deformed, false});
    if (view.undeformedOverlay) {
        LayerStyle rest = deformed;
        rest.cullBackFaces = false;  // translucent: its far side shows through
        rest.zoom = 0;
        rest.fieldColors = false;
        rest.color = {0.25f, 0.85f, 0.35f, 0.35f};
        s.layers.push_back({rest, false});
    }
}

// What the colours map: never empty, never zero wide (a constant field).
FieldRange colourRange(const std::vector<StripState>& states, const ChainView& view, const QuantitySpec& q,
                       const FieldRange& globalRange) {
    const RangeMode mode = effectiveRange(view, q);
    return colourRangeOf(mode == RangeMode::Frame ? frameFieldRange(states) : globalRange, mode, view);
}

// The camera of the preset view, fitted to the whole chain when drawn or, for a close-up, to
// the focused plates now.
void chooseCamera(Scene& s, const ChainView& view) {
    viewDirection(view.view, s.camera.direction, s.camera.up);
    s.camera.fit = true;
    s.camera.camera.fovY = 30;
    if (view.focusCount == 0) return;
    const size_t first = view.focusFirst, end = view.focusFirst + view.focusCount;
    if (end > s.strips.states.size())
        throw InputError("focus: plates " + std::to_string(first) + ".." + std::to_string(end - 1) +
                         " past the last plate " + std::to_string(s.strips.states.size() - 1));
    s.camera.focusFirst = first;  // the fit (sceneCamera, viewer/picture_layout.hpp) frames these plates
    s.camera.focusCount = view.focusCount;
}

// The chain's mid-plane for cut pulleys: through the centroid of the plate midpoints, normal to
// the loop they run round (the area vector of the polygon through them).
void chainMidPlane(SceneBodies& b, const std::vector<StripState>& states, const std::vector<uint8_t>& visible) {
    glm::dvec3 c(0.0), area(0.0);
    std::vector<glm::dvec3> mids;
    for (size_t i = 0; i < states.size(); ++i)
        if (visible.empty() || visible[i]) mids.push_back(0.5 * (states[i].A + states[i].B));
    if (mids.empty()) return;
    for (const glm::dvec3& m : mids) c += m / double(mids.size());
    for (size_t i = 0; i < mids.size(); ++i) area += glm::cross(mids[i] - c, mids[(i + 1) % mids.size()] - c);
    b.cutCentre = c;
    if (glm::length(area) > 0) b.cutNormal = glm::normalize(area);
}

void addBodies(ChainFrame& f, FrameSource& source, const ChainView& view, const RunMeshes& meshes,
               BodyCache* cache) {
    const ChainInfo& info = source.info();
    if (info.bodyCount() == 0) return;
    SceneBodies& b = f.scene.bodies;
    BodyCache local;
    bodiesAtTime(source, f.time, b.draw.poses, cache ? *cache : local);
    b.draw.meshOfBody = meshes.meshOfBody;
    b.meshes = meshes.bodies;
    b.draw.firstPickId = uint32_t(info.plateCount());
    b.isPulley.resize(info.bodyCount());
    for (size_t i = 0; i < info.bodyCount(); ++i)
        b.isPulley[i] = info.bodyTypes.at(info.bodyType[i]).kind == BodyKind::Sheave;
    b.pins = view.pins;
    b.pulleys = view.pulleys;
    chainMidPlane(b, f.scene.strips.states, f.scene.strips.visible);
}

}  // namespace

RangeMode effectiveRange(const ChainView& view, const QuantitySpec& q) {
    if (view.range != RangeMode::Auto) return view.range;
    return isDiverging(view.map) && quantitySigned(q) ? RangeMode::Symmetric : RangeMode::Global;
}

FieldRange colourRangeOf(const FieldRange& values, RangeMode mode, const ChainView& view) {
    FieldRange r = values;
    if (mode == RangeMode::Fixed) r.min = view.fixedMin, r.max = view.fixedMax;
    if (r.empty()) r = {0, 1};
    if (mode == RangeMode::Symmetric) {
        const double m = std::max(std::abs(r.min), std::abs(r.max));
        r = {-m, m};
    }
    if (r.max <= r.min) r.max = r.min + (r.min != 0 ? std::abs(r.min) * 0.1 : 1);
    if (mode == RangeMode::Fixed) return r;
    const AxisTicks t = widenedTicks(r.min, r.max, view.ticks);
    return {t.lo, t.hi};
}

namespace {

Legend legendOf(const ChainFrame& f, const ChainInfo& info, const ChainView& view) {
    Legend l;
    l.fontScale = float(view.fontScale);
    l.lines.push_back("zoom " + formatValue(f.zoom) + "x" + (view.autoZoom ? " (auto)" : ""));
    l.lines.push_back("t = " + formatFixed(f.time, 4) + " s");
    l.lines.push_back(std::to_string(f.scene.strips.states.size()) + " plates" +
                      (view.kinematics.mode == KinematicsMode::Simplified ? ", simplified" : ""));
    if (view.fieldColors) {
        l.title = quantityTitle(info, colorQuantity(info, view));
        l.map = view.map;
        l.min = f.fieldRange.min;
        l.max = f.fieldRange.max;
        l.ticks = view.ticks;
    }
    if (f.scene.bodies.fieldColors) {
        l.bodies.title = bodyFieldTitle(info);
        l.bodies.map = f.scene.bodies.field.map;
        l.bodies.min = f.scene.bodies.field.min;
        l.bodies.max = f.scene.bodies.field.max;
        l.ticks = view.ticks;
    }
    return l;
}

// Colouring by an envelope: each plate in one colour, its envelope value over the frames the
// run has scanned (all of them once the scan is done), the range of those values the global
// one. A plate with no value yet (a scan on its way) is not drawn in this frame.
void showEnvelope(ChainFrame& f, const RunScan& run, const QuantitySpec& q, FieldRange& values) {
    StripDraw& strips = f.scene.strips;
    if (!run.envelope) {
        strips.visible.assign(strips.states.size(), 0);
        return;
    }
    const EnvelopeResult e = run.envelope->results().front();
    applyEnvelope(strips.states, e, q.envelope);
    for (size_t i = 0; i < strips.states.size(); ++i)
        if (!std::isfinite(strips.states[i].f0)) strips.visible[i] = 0;
    double lo = 0, hi = 0;
    if (envelopeRange(e, q.envelope, lo, hi)) values.add(lo), values.add(hi);
}

}  // namespace

RunMeshes runMeshes(const ChainInfo& info, const std::vector<SceneMesh>& plates, const std::vector<Mesh>* bodies) {
    RunMeshes m;
    m.meshOfPlate = info.plateType;
    m.plates = usedMeshes(plates, m.meshOfPlate);
    std::vector<MeshExtent> extents;
    for (const SceneMesh& p : m.plates) extents.push_back(meshExtent(p.mesh, p.l));
    m.extents = std::move(extents);
    if (bodies) {
        m.meshOfBody = info.bodyType;
        m.bodies = usedMeshes(*bodies, m.meshOfBody);
        m.haveBodies = true;
    }
    return m;
}

ChainFrame chainFrame(FrameSource& source, const std::string& sourceName, double time, const ChainView& view,
                      FrameCache& cache, const std::vector<SceneMesh>& meshes, const RunScan* run,
                      const std::vector<Mesh>* bodies, BodyCache* bodyCache) {
    return chainFrame(source, sourceName, time, view, cache, runMeshes(source.info(), meshes, bodies), run, bodyCache);
}

ChainFrame chainFrame(FrameSource& source, const std::string& sourceName, double time, const ChainView& view,
                      FrameCache& cache, const RunMeshes& meshes, const RunScan* run, BodyCache* bodyCache) {
    const ChainInfo& info = source.info();
    ChainFrame f;
    f.time = time;
    Scene& s = f.scene;
    s.width = view.width;
    s.height = view.height;
    const QuantitySpec q = colorQuantity(info, view);
    statesAtTime(source, time, s.strips.states, cache, q.field);
    showQuantity(info, q, s.strips.states);
    s.strips.meshOfStrip = meshes.meshOfPlate;
    s.meshes = meshes.plates;  // the run's: no mesh copied
    s.extents = meshes.extents;
    skipInvalidPlates(f, info, sourceName);
    if (meshes.haveBodies) addBodies(f, source, view, meshes, bodyCache);
    const bool bodyColours = meshes.haveBodies && bodyFieldShown(info, view);
    RunScan local;
    if ((!run && (view.autoZoom || rangeOfRun(effectiveRange(view, q)) || q.envelope != Envelope::None)) ||
        (bodyColours && view.range != RangeMode::Frame && (!run || !run->withBodies))) {
        local = scanRun(source, q, bodyColours);
        run = &local;
    }
    if (bodyColours) {
        SceneBodies& b = f.scene.bodies;
        const FieldRange r = bodyColourRange(bodyFieldRange(b.draw.poses), run ? run->bodyRange : FieldRange{}, view);
        b.fieldColors = true;
        b.field = {view.map, r.min, r.max};
    }
    FieldRange envelopeValues;
    if (q.envelope != Envelope::None) showEnvelope(f, *run, q, envelopeValues);
    // The frame shown counts too: a scan still on its way has not seen it yet.
    if (view.autoZoom)
        f.zoom = autoZoomOf(info, std::max(run->deformation, largestDeformation(info, s.strips.states)), view.autoFraction);
    else
        f.zoom = view.zoom;
    addLayers(s, view, f.zoom);
    f.fieldRange = colourRange(s.strips.states, view, q,
                               q.envelope != Envelope::None ? envelopeValues : run ? run->range : FieldRange{});
    s.field = {view.map, f.fieldRange.min, f.fieldRange.max};
    chooseCamera(s, view);
    f.legend = legendOf(f, info, view);
    return f;
}

}  // namespace stripview
