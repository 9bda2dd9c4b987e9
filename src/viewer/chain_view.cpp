#include "viewer/chain_view.hpp"

#include <cmath>
#include <cstdio>

#include "chain/plate_mesh.hpp"
#include "viewer/draw_scene.hpp"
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

FieldRange sourceFieldRange(FrameSource& source) {
    FieldRange r;
    std::vector<StripState> states;
    for (size_t k = 0; k < source.info().frameCount(); ++k) {
        source.readFrame(k, states);
        const FieldRange f = frameFieldRange(states);
        if (!f.empty()) {
            r.add(f.min);
            r.add(f.max);
        }
    }
    return r;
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
    const double d = largestDeformation(info, states);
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

std::vector<SceneMesh> plateMeshes(const ChainInfo& info, const std::string& tessellation) {
    // Only types some plate uses get a real mesh: a file may list thousands it never uses.
    // The others hold one degenerate triangle, so indices stay the file's and no renderer
    // refuses an empty mesh; no strip ever draws it.
    std::vector<uint8_t> used(info.types.size(), 0);
    for (uint32_t t : info.plateType)
        if (t < used.size()) used[t] = 1;
    Mesh placeholder;
    placeholder.positions.assign(3, glm::vec3(0));
    placeholder.normals.assign(3, glm::vec3(0, 0, 1));
    placeholder.texcoords.assign(3, glm::vec2(0));
    placeholder.indices = {0, 1, 2};
    std::vector<SceneMesh> meshes;
    meshes.reserve(info.types.size());
    const PlateMeshOptions options = stripview::tessellation(tessellation);
    for (size_t t = 0; t < info.types.size(); ++t)
        meshes.push_back({used[t] ? makePlateMesh(info.types[t], options) : placeholder, info.types[t].pitch});
    return meshes;
}

ChainFrame chainFrame(FrameSource& source, const std::string& sourceName, double time, const ChainView& view,
                      FrameCache& cache, const std::vector<SceneMesh>& meshes, const FieldRange* globalRange) {
    const ChainInfo& info = source.info();
    ChainFrame f;
    f.time = time;
    Scene& s = f.scene;
    s.meshes = meshes;
    s.width = view.width;
    s.height = view.height;
    statesAtTime(source, time, s.strips.states, cache);
    s.strips.meshOfStrip = info.plateType;

    // Plates with NaN/Inf in this frame are skipped; the rest still render.
    s.strips.visible.assign(s.strips.states.size(), 1);
    const std::vector<double>& times = info.frameTimes;
    const size_t nearest = size_t(std::lower_bound(times.begin(), times.end(), time) - times.begin());
    const std::vector<PlateIssue> issues = findInvalidPlates(s.strips.states);
    for (const PlateIssue& issue : issues) s.strips.visible[issue.plate] = 0;
    if (!issues.empty())  // one line however many: 1000 NaN plates are not 1000 warnings
        f.warnings.push_back(summarizeIssues(sourceName, std::min(nearest, times.size() - 1), issues) +
                             (issues.size() > 1 ? " (" + std::to_string(issues.size()) + " plates skipped)" : " (skipped)"));

    f.zoom = view.autoZoom ? autoZoomFactor(info, s.strips.states, view.autoFraction) : view.zoom;
    LayerStyle deformed;
    deformed.kinematics = view.kinematics;
    deformed.zoom = f.zoom;
    deformed.fieldColors = view.fieldColors;
    deformed.material = {0.25f, 0.75f, 0.5f, 48.0f};
    s.layers.push_back({deformed, false});
    if (view.undeformedOverlay) {
        LayerStyle rest = deformed;
        rest.zoom = 0;
        rest.fieldColors = false;
        rest.color = {0.25f, 0.85f, 0.35f, 0.35f};
        s.layers.push_back({rest, false});
    }

    switch (view.range) {
        case RangeMode::Fixed: f.fieldRange.min = view.fixedMin; f.fieldRange.max = view.fixedMax; break;
        case RangeMode::Frame: f.fieldRange = frameFieldRange(s.strips.states); break;
        case RangeMode::Global: f.fieldRange = globalRange ? *globalRange : sourceFieldRange(source); break;
    }
    if (f.fieldRange.empty()) f.fieldRange = {0, 1};
    if (f.fieldRange.max <= f.fieldRange.min) f.fieldRange.max = f.fieldRange.min + 1;  // a constant field
    s.field.map = view.map;
    s.field.min = f.fieldRange.min;
    s.field.max = f.fieldRange.max;

    viewDirection(view.view, s.camera.direction, s.camera.up);
    s.camera.fit = true;
    s.camera.camera.fovY = 30;
    if (view.focusCount > 0) {
        if (view.focusFirst + view.focusCount > s.strips.states.size())
            throw InputError("focus: plates " + std::to_string(view.focusFirst) + ".." +
                             std::to_string(view.focusFirst + view.focusCount - 1) + " past the last plate " +
                             std::to_string(s.strips.states.size() - 1));
        Scene part = s;
        part.strips.states.assign(s.strips.states.begin() + long(view.focusFirst),
                                  s.strips.states.begin() + long(view.focusFirst + view.focusCount));
        part.strips.meshOfStrip.assign(s.strips.meshOfStrip.begin() + long(view.focusFirst),
                                       s.strips.meshOfStrip.begin() + long(view.focusFirst + view.focusCount));
        part.strips.visible.assign(s.strips.visible.begin() + long(view.focusFirst),
                                   s.strips.visible.begin() + long(view.focusFirst + view.focusCount));
        s.camera.camera = fitCamera(sceneBounds(part), s.camera.direction, s.camera.up, 30,
                                    double(s.width) / s.height);
        s.camera.fit = false;
    }

    char line[128];
    std::snprintf(line, sizeof line, "zoom %.4gx%s", f.zoom, view.autoZoom ? " (auto)" : "");
    f.legend.lines.push_back(line);
    std::snprintf(line, sizeof line, "t = %.4f s", time);
    f.legend.lines.push_back(line);
    std::snprintf(line, sizeof line, "%zu plates%s", s.strips.states.size(),
                  view.kinematics.mode == KinematicsMode::Simplified ? ", simplified" : "");
    f.legend.lines.push_back(line);
    if (view.fieldColors) {
        f.legend.title = info.fieldName + (info.fieldUnit.empty() ? "" : " [" + info.fieldUnit + "]");
        f.legend.map = view.map;
        f.legend.min = f.fieldRange.min;
        f.legend.max = f.fieldRange.max;
    }
    return f;
}

}  // namespace stripview
