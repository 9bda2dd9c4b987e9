#include "viewer/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"
#include "viewer/settings.hpp"

namespace stripview {

namespace {

std::string difference(const ChainInfo& a, const ChainInfo& b, const std::string& nameA, const std::string& nameB) {
    if (a.plateCount() != b.plateCount())
        return "plates: " + std::to_string(a.plateCount()) + " in " + nameA + ", " + std::to_string(b.plateCount()) +
               " in " + nameB;
    for (size_t i = 0; i < a.plateCount(); ++i) {
        const PlateType& ta = a.types.at(a.plateType[i]);
        const PlateType& tb = b.types.at(b.plateType[i]);
        if (ta.pitch != tb.pitch)
            return "plate " + std::to_string(i) + ": pitch " + exactNumber(ta.pitch * 1e3) + " mm in " + nameA + ", " +
                   exactNumber(tb.pitch * 1e3) + " mm in " + nameB;
    }
    return "";
}

void addRange(FieldRange& r, const FieldRange& o) {
    if (o.empty()) return;
    r.add(o.min);
    r.add(o.max);
}

}  // namespace

void checkComparable(const ChainInfo& a, const ChainInfo& b, const std::string& nameA, const std::string& nameB) {
    const std::string d = difference(a, b, printable(nameA, 80), printable(nameB, 80));
    if (!d.empty())
        throw InputError(printable(nameA, 80) + " and " + printable(nameB, 80) + " are not the same chain: " + d);
}

void checkTimeInRun(const ChainInfo& b, double time, const std::string& nameB) {
    const double t0 = b.frameTimes.front(), t1 = b.frameTimes.back();
    if (time < t0 || time > t1)
        throw InputError("compare: t = " + exactNumber(time) + " s is outside " + printable(nameB, 80) + "'s run (" +
                         exactNumber(t0) + " .. " + exactNumber(t1) + " s)");
}

Camera cameraOfBoth(const Scene& a, const Scene& b) {
    const CameraSpec& c = a.camera;
    if (!c.fit) return c.camera;
    Bounds both = sceneFitBounds(a);
    both.add(sceneFitBounds(b));
    return fitCamera(both, c.direction, c.up, c.camera.fovY, double(a.width) / a.height);
}

RunScan runOfBoth(const RunScan& own, const RunScan& other) {
    RunScan both = own;
    addRange(both.range, other.range);
    addRange(both.bodyRange, other.bodyRange);
    both.deformation = std::max(own.deformation, other.deformation);
    return both;
}

void shareRange(ChainFrame& a, ChainFrame& b) {
    FieldRange r = a.fieldRange;
    addRange(r, b.fieldRange);
    for (ChainFrame* f : {&a, &b}) {
        f->fieldRange = r;
        f->scene.field.min = r.min;
        f->scene.field.max = r.max;
        f->legend.min = r.min;
        f->legend.max = r.max;
    }
    // The bodies' colour bar too, where both colour them.
    if (!a.scene.bodies.fieldColors || !b.scene.bodies.fieldColors) return;
    FieldRange body{a.scene.bodies.field.min, a.scene.bodies.field.max};
    addRange(body, {b.scene.bodies.field.min, b.scene.bodies.field.max});
    for (ChainFrame* f : {&a, &b}) {
        f->scene.bodies.field.min = f->legend.bodies.min = body.min;
        f->scene.bodies.field.max = f->legend.bodies.max = body.max;
    }
}

double colourByDifference(ChainFrame& a, const ChainFrame& b, const ChainInfo& info, const QuantitySpec& q) {
    std::vector<StripState>& sa = a.scene.strips.states;
    const std::vector<StripState>& sb = b.scene.strips.states;
    double largest = 0;
    for (size_t i = 0; i < sa.size() && i < sb.size(); ++i) {
        StripState& s = sa[i];
        s.f0 -= sb[i].f0, s.g0 -= sb[i].g0, s.f1 -= sb[i].f1, s.g1 -= sb[i].g1;
        const bool drawn = a.scene.strips.visible.empty() || a.scene.strips.visible[i];
        if (!drawn || (!b.scene.strips.visible.empty() && !b.scene.strips.visible[i])) {
            if (!a.scene.strips.visible.empty()) a.scene.strips.visible[i] = 0;  // no B to subtract
            continue;
        }
        double lo, hi;
        hermiteRange({s.f0, s.g0, s.f1, s.g1}, lo, hi);
        largest = std::max({largest, std::abs(lo), std::abs(hi)});
    }
    // Zero everywhere stays zero in the middle of the map.
    const double half = largest > 0 ? largest : 1;
    a.fieldRange = {-half, half};
    a.scene.field = {ColorMap::CoolWarm, -half, half};
    QuantitySpec d = q;
    d.difference = true;
    a.legend.title = quantityTitle(info, d);
    a.legend.map = ColorMap::CoolWarm;
    a.legend.min = -half;
    a.legend.max = half;
    return largest;
}

Scene overlayScene(const Scene& a, Scene b, const glm::vec4& colour) {
    b.meshes = a.meshes;
    b.extents = a.extents;
    b.strips.meshOfStrip = a.strips.meshOfStrip;
    b.bodies = SceneBodies{};
    b.highlights.clear();
    b.camera = a.camera;
    b.width = a.width, b.height = a.height;
    std::vector<SceneLayer> layers;
    for (SceneLayer layer : b.layers) {
        if (layer.rest) continue;  // the rest shape is A's to show
        layer.style.fieldColors = false;
        layer.style.color = colour;
        layers.push_back(layer);
        break;  // the deformed layer alone: one ghost
    }
    b.layers = std::move(layers);
    return b;
}

std::unique_ptr<CompareRun> openCompareRun(const ChainInfo& a, const std::string& nameA,
                                           std::unique_ptr<FrameSource> b, const std::string& nameB) {
    checkComparable(a, b->info(), nameA, nameB);
    validateChainInfo(b->info(), nameB);
    auto run = std::make_unique<CompareRun>();
    const ChainInfo& ib = b->info();
    run->sameBodies = ib.bodyType == a.bodyType && ib.bodyTypes.size() == a.bodyTypes.size();
    if (run->sameBodies) run->bodyMeshes = bodyMeshes(ib);
    const std::string& first = a.fields.front().name;
    if (!first.empty()) {  // the default colour is A's first field: B's by name
        if (ib.fieldIndex(first) == ib.fieldCount())
            throw InputError(printable(nameB, 80) + " has no field '" + printable(first, 40) + "' (" +
                             printable(nameA, 80) + "'s first, the default colour)");
        run->defaultColour = "field:" + first;
    }
    run->frames = std::move(b);
    run->name = nameB;
    return run;
}

ChainFrame compareFrame(CompareRun& b, double time, const ChainView& view, const RunScan* runOfA,
                        const RunMeshes& meshesOfA) {
    ChainView shown = view;
    if (shown.colorBy.empty()) shown.colorBy = b.defaultColour;
    if (!b.meshes.plates.sameAs(meshesOfA.plates)) {  // once per A's meshes (a tessellation)
        b.meshes = b.sameBodies ? runMeshes(b.frames->info(), {}, &b.bodyMeshes) : RunMeshes{};
        b.meshes.plates = meshesOfA.plates;
        b.meshes.extents = meshesOfA.extents;
        b.meshes.meshOfPlate = meshesOfA.meshOfPlate;
    }
    ChainFrame f = chainFrame(*b.frames, b.name, time, shown, b.cache, b.meshes, runOfA, &b.bodyCache);
    const std::vector<double>& t = b.frames->info().frameTimes;
    if (time < t.front() || time > t.back())
        f.warnings.push_back("compare: t = " + exactNumber(time) + " s is outside " + printable(b.name, 80) +
                             "'s run (" + exactNumber(t.front()) + " .. " + exactNumber(t.back()) +
                             " s): B shows its nearest end");
    return f;
}

}  // namespace stripview
