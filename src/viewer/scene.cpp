#include "viewer/scene.hpp"

#include <cmath>

#include "chain/body_mesh.hpp"
#include "chain/plate_mesh.hpp"
#include "core/limits.hpp"
#include "io/input_file.hpp"
#include "io/text.hpp"
#include "render/culling.hpp"
#include "viewer/settings.hpp"

namespace stripview {

namespace {

glm::vec4 parseColor(const Json& obj, const char* key, glm::vec4 fallback, const std::string& path) {
    if (!obj.contains(key)) return fallback;
    const Json& v = obj.at(key);
    const std::string where = path.empty() ? key : path + "." + key;
    if (!v.is_array() || (v.size() != 3 && v.size() != 4))
        throw InputError(where + ": expected [r, g, b] or [r, g, b, a] in 0..1");
    glm::vec4 c(1);
    for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_number()) throw InputError(where + ": expected numbers");
        const double x = v[i].get<double>();
        if (!(x >= 0 && x <= 1)) throw InputError(where + ": components must be in 0..1");
        c[int(i)] = float(x);
    }
    return c;
}

SceneLayer parseLayer(const Json& obj, const LayerStyle& base, const std::string& path) {
    if (!obj.is_object()) throw InputError(path + ": expected an object");
    if (!path.empty())  // the top level's keys are checked by parseScene
        requireKnownKeys(obj, {"shape", "mode", "rigid_ends", "normal", "zoom", "color", "field_colors"}, path);
    SceneLayer layer;
    layer.rest = optionalChoice(obj, "shape", {"deformed", "rest"}, path) == "rest";
    LayerStyle& l = layer.style;
    l = base;
    l.kinematics = parseDeformOptions(obj, path, base.kinematics);  // the keys it lacks are the base's
    l.zoom = optionalNumber(obj, "zoom", base.zoom, path);
    if (l.zoom < 0 || l.zoom > limits::kMaxZoom)
        throw InputError((path.empty() ? "" : path + ".") + "zoom: must be >= 0 and at most 1e6");
    l.color = parseColor(obj, "color", base.color, path);
    l.fieldColors = optionalBool(obj, "field_colors", base.fieldColors, path);
    return layer;
}

SceneMesh parseMesh(const Json& obj, const std::string& path) {
    if (!obj.is_object()) throw InputError(path + ": expected an object");
    const std::string kind = optionalChoice(obj, "kind", {"box", "plate"}, path);
    if (kind == "box")
        requireKnownKeys(obj, {"kind", "l", "end", "width", "thickness", "segments"}, path);
    else
        requireKnownKeys(obj, {"kind", "pitch", "length", "height", "thickness", "window_length", "window_height",
                               "tessellation"}, path);
    SceneMesh m;
    try {
        if (kind == "box") {
            StripBoxOptions o;
            o.middleLength = optionalNumber(obj, "l", o.middleLength, path);
            o.endLength = optionalNumber(obj, "end", o.endLength, path);
            o.width = optionalNumber(obj, "width", o.width, path);
            o.thickness = optionalNumber(obj, "thickness", o.thickness, path);
            const double segments = optionalNumber(obj, "segments", o.segmentsAlong, path);
            if (!(segments >= 1 && segments <= kMaxSceneSegments) || segments != std::floor(segments))
                throw InputError(path + ".segments: must be a whole number in 1.." + std::to_string(kMaxSceneSegments));
            if (!(o.middleLength >= limits::kMinLength && o.middleLength <= limits::kMaxLength))
                throw InputError(path + ": l must be in 1e-9..1e6 m");
            o.segmentsAlong = int(segments);
            m.mesh = makeStripBox(o);
            m.l = o.middleLength;
        } else {
            PlateType t;
            t.pitch = optionalNumber(obj, "pitch", t.pitch, path);
            t.length = optionalNumber(obj, "length", t.length, path);
            t.height = optionalNumber(obj, "height", t.height, path);
            t.thickness = optionalNumber(obj, "thickness", t.thickness, path);
            t.windowLength = optionalNumber(obj, "window_length", t.windowLength, path);
            t.windowHeight = optionalNumber(obj, "window_height", t.windowHeight, path);
            const std::string tess = optionalChoice(obj, "tessellation", {"default", "coarse", "fine"}, path);
            m.mesh = makePlateMesh(t, tessellation(tess));
            m.l = t.pitch;
        }
    } catch (const std::invalid_argument& e) {
        throw InputError(path + ": " + e.what());
    }
    if (m.mesh.vertexCount() > kMaxMeshVertices)  // the renderer's 16-bit indices
        throw InputError(path + ": " + std::to_string(m.mesh.vertexCount()) + " vertices, more than the " +
                         std::to_string(kMaxMeshVertices) + " one mesh may have (fewer segments)");
    return m;
}

CameraSpec parseCamera(const Json& obj, const std::string& path) {
    CameraSpec c;
    if (!obj.is_object()) throw InputError(path + ": expected an object");
    requireKnownKeys(obj, {"fov", "up", "eye", "target", "near", "far", "direction"}, path);
    c.camera.fovY = optionalNumber(obj, "fov", 30, path);
    if (!(c.camera.fovY > 1 && c.camera.fovY < 170)) throw InputError(path + ".fov: must be in (1, 170) degrees");
    if (obj.contains("up")) c.up = c.camera.up = requireVec3(obj, "up", path);
    if (obj.contains("eye") || obj.contains("target")) {
        c.fit = false;
        c.camera.eye = requireVec3(obj, "eye", path);
        c.camera.target = requireVec3(obj, "target", path);
        c.camera.up = c.up;
        const double d = glm::length(c.camera.eye - c.camera.target);
        if (!(d > 0)) throw InputError(path + ": eye and target must differ");
        c.camera.nearPlane = optionalNumber(obj, "near", d * 0.01, path);
        c.camera.farPlane = optionalNumber(obj, "far", d * 100, path);
        if (!(c.camera.nearPlane > 0)) throw InputError(path + ".near: must be > 0");
        if (!(c.camera.farPlane > c.camera.nearPlane)) throw InputError(path + ".far: must be > near");
    } else if (obj.contains("direction")) {
        c.direction = requireVec3(obj, "direction", path);
    }
    if (glm::length(c.direction) == 0) throw InputError(path + ".direction: must not be zero");
    // A view needs an up that is not along it (lookAt would divide by zero: a blank image).
    const glm::dvec3 view = c.fit ? c.direction : c.camera.eye - c.camera.target;
    if (!(glm::length(c.up) > 0)) throw InputError(path + ".up: must not be zero");
    if (glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up))) < 1e-6)
        throw InputError(path + ".up: must not be parallel to the view direction");
    return c;
}

}  // namespace

Scene parseScene(const Json& doc, const std::string& fileName) {
    try {
        if (!doc.is_object()) throw InputError("document: expected an object");
        requireKnownKeys(doc, {"about", "mesh", "strips", "shape", "zoom", "mode", "rigid_ends", "normal", "color",
                               "field_colors", "overlay", "layers", "field", "camera", "background", "width",
                               "height"}, "");
        Scene s;
        if (!doc.contains("mesh")) throw InputError("mesh: missing");
        s.meshes.push_back(parseMesh(doc.at("mesh"), "mesh"));

        if (!doc.contains("strips")) throw InputError("strips: missing");
        const Json& strips = doc.at("strips");
        if (!strips.is_array() || strips.empty()) throw InputError("strips: expected a non-empty array of states");
        if (strips.size() > kMaxSceneStrips)
            throw InputError("strips: " + std::to_string(strips.size()) + " states, more than the " +
                             std::to_string(kMaxSceneStrips) + " a scene may have (a chain belongs in a results file)");
        for (size_t i = 0; i < strips.size(); ++i) {
            s.strips.states.push_back(parseStripState(strips[i], "strips[" + std::to_string(i) + "]"));
            s.strips.meshOfStrip.push_back(0);
        }

        const SceneLayer firstLayer = parseLayer(doc, LayerStyle{}, "");
        const LayerStyle& first = firstLayer.style;
        if (doc.contains("layers")) {
            const Json& layers = doc.at("layers");
            if (!layers.is_array() || layers.empty()) throw InputError("layers: expected a non-empty array");
            if (layers.size() > kMaxSceneLayers)
                throw InputError("layers: at most " + std::to_string(kMaxSceneLayers));
            for (size_t i = 0; i < layers.size(); ++i)
                s.layers.push_back(parseLayer(layers[i], first, "layers[" + std::to_string(i) + "]"));
        } else {
            s.layers.push_back(firstLayer);
            if (doc.contains("overlay")) {
                LayerStyle base = first;
                base.color = glm::vec4(1.0f, 0.85f, 0.1f, 0.45f);  // the paper's translucent yellow
                s.layers.push_back(parseLayer(doc.at("overlay"), base, "overlay"));
            }
        }

        if (doc.contains("field")) {
            const Json& f = doc.at("field");
            if (!f.is_object()) throw InputError("field: expected an object");
            requireKnownKeys(f, {"colormap", "range"}, "field");
            try {
                s.field.map = parseColorMap(optionalChoice(f, "colormap", colorMapList(), "field"));
            } catch (const std::invalid_argument& e) {
                throw InputError(std::string("field.colormap: ") + e.what());
            }
            if (f.contains("range")) {
                const Json& r = f.at("range");
                if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
                    throw InputError("field.range: expected [min, max]");
                s.field.min = r[0].get<double>();
                s.field.max = r[1].get<double>();
                if (!(s.field.max > s.field.min)) throw InputError("field.range: max must be > min");
            }
            for (SceneLayer& l : s.layers)
                if (!doc.contains("field_colors") && l.style.color.a >= 1.0f) l.style.fieldColors = true;
        }
        const size_t drawn = s.strips.states.size() * s.meshes[0].mesh.vertexCount() * s.layers.size();
        if (drawn > kMaxSceneVertices)
            throw InputError("strips: " + std::to_string(s.strips.states.size()) + " strips x " +
                             std::to_string(s.meshes[0].mesh.vertexCount()) + " mesh vertices x " +
                             std::to_string(s.layers.size()) + " layers = " + std::to_string(drawn) +
                             " vertices to draw, more than the " + std::to_string(kMaxSceneVertices) +
                             " a scene may have (fewer strips or mesh.segments)");
        if (doc.contains("camera")) s.camera = parseCamera(doc.at("camera"), "camera");
        s.background = parseColor(doc, "background", s.background, "");
        s.width = int(optionalNumber(doc, "width", s.width, ""));
        s.height = int(optionalNumber(doc, "height", s.height, ""));
        if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
            throw InputError("width/height: must be in 1..16384");
        return s;
    } catch (const InputError& e) {
        throw InputError(fileName + ": " + e.what());
    }
}

Scene loadScene(const std::string& path) {
    std::string text;
    try {  // never blocks, regular files only, at most kMaxSceneBytes (io/input_file.hpp)
        text = readTextFile(path, kMaxSceneBytes);
    } catch (const InputFileError& e) {
        throw InputError(e.what());
    }
    const std::string name = printable(path);
    return parseScene(parseJson(text, name, limits::kMaxSceneJsonValues), name);
}

bool bodyShown(const SceneBodies& b, size_t i) {
    const bool pulley = i < b.isPulley.size() && b.isPulley[i];
    return (pulley ? b.pulleys != PulleyDisplay::Off : b.pins) && (b.draw.visible.empty() || b.draw.visible[i]);
}

std::vector<MeshExtent> sceneExtents(const Scene& scene) {
    if (scene.extents.size() == scene.meshes.size()) return scene.extents;  // the run's (19 us a frame for the demo's)
    std::vector<MeshExtent> e;
    e.reserve(scene.meshes.size());
    for (const SceneMesh& m : scene.meshes) e.push_back(meshExtent(m.mesh, m.l));
    return e;
}

std::vector<StripState> restStates(const Scene& scene) {
    std::vector<StripState> rest(scene.strips.states.size());
    for (size_t i = 0; i < rest.size(); ++i) rest[i] = restState(scene.meshes.at(scene.strips.meshOfStrip.at(i)).l);
    return rest;
}

namespace {

void prepareLayers(const Scene& scene, std::vector<PreparedStrips>& out) {
    const std::vector<MeshExtent> extents = sceneExtents(scene);
    std::vector<StripState> rest;
    out.resize(scene.layers.size());
    for (size_t k = 0; k < scene.layers.size(); ++k) {
        const SceneLayer& layer = scene.layers[k];
        if (layer.rest && rest.empty()) rest = restStates(scene);
        prepareStrips(out[k], layer.rest ? rest : scene.strips.states, scene.strips.meshOfStrip, scene.strips.visible,
                      extents, layer.style.zoom, layer.style.kinematics);
    }
}

}  // namespace

void prepareScene(Scene& scene) { prepareLayers(scene, scene.prepared); }

bool scenePrepared(const Scene& scene) {
    if (scene.prepared.size() != scene.layers.size()) return false;
    for (size_t k = 0; k < scene.layers.size(); ++k)
        if (!scene.prepared[k].matches(scene.strips.states.size(), scene.layers[k].style.zoom,
                                       scene.layers[k].style.kinematics))
            return false;
    return true;
}

const std::vector<PreparedStrips>& preparedLayers(const Scene& scene, std::vector<PreparedStrips>& scratch) {
    if (scenePrepared(scene)) return scene.prepared;
    prepareLayers(scene, scratch);
    return scratch;
}

BodyDraw bodyGroup(const SceneBodies& b, bool pulleys) {
    BodyDraw d = b.draw;
    d.visible.assign(d.poses.size(), 0);
    for (size_t i = 0; i < d.poses.size(); ++i)
        d.visible[i] = (i < b.isPulley.size() && b.isPulley[i]) == pulleys && bodyShown(b, i);
    return d;
}

BodyStyle bodyStyle(const Scene& scene, bool pulleys, const Camera& camera) {
    BodyStyle style;
    style.fieldColors = scene.bodies.fieldColors;
    if (!pulleys) return style;  // pins: steel, opaque
    style.color = {0.46f, 0.52f, 0.6f, 1.0f};
    const SceneBodies& b = scene.bodies;
    if (b.pulleys == PulleyDisplay::Translucent) style.color.a = 0.3f;
    if (b.pulleys == PulleyDisplay::Cut) {
        // Keep the side of the mid-plane away from the eye.
        glm::dvec3 n = glm::normalize(b.cutNormal);
        if (glm::dot(n, b.cutCentre - camera.eye) < 0) n = -n;
        style.clip = true;
        style.clipPlane = glm::dvec4(n, -glm::dot(n, b.cutCentre));
    }
    return style;
}

size_t drawnVertices(const Scene& scene) {
    size_t strips = 0;
    for (size_t i = 0; i < scene.strips.states.size(); ++i)
        if (scene.strips.visible.empty() || scene.strips.visible[i])
            strips += scene.meshes.at(scene.strips.meshOfStrip[i]).mesh.vertexCount();
    size_t bodies = 0;
    for (int pulleys = 0; pulleys < 2; ++pulleys) {
        const BodyDraw d = bodyGroup(scene.bodies, bool(pulleys));
        for (size_t i = 0; i < d.poses.size(); ++i)
            if (d.visible[i]) bodies += scene.bodies.meshes.at(d.meshOfBody[i]).vertexCount();
    }
    return strips * scene.layers.size() + bodies;
}

namespace {

// Each point the bounds and fits sample (`add(point)`): vertices of the shown bodies (unless
// `plates` is set, a close-up's plates alone) and of the deformed strips of every layer.
// A plate's vertices are sampled every n / perPlate (a close-up of a few plates: each one's
// outline matters; a whole chain: its many plates are small).
template <class Add>
void samplePoints(const Scene& scene, const CameraSpec* plates, size_t perPlate, Add add) {
    if (!plates) {
        const SceneBodies& bodies = scene.bodies;
        for (int pulleys = 0; pulleys < 2; ++pulleys) {
            const BodyDraw d = bodyGroup(bodies, bool(pulleys));
            for (size_t i = 0; i < d.poses.size(); ++i) {
                if (!d.visible[i]) continue;
                const Mesh& m = bodies.meshes.at(d.meshOfBody[i]);
                const size_t step = std::max<size_t>(1, m.vertexCount() / 256);
                for (size_t v = 0; v < m.vertexCount(); v += step) add(placePoint(d.poses[i], glm::dvec3(m.positions[v])));
            }
        }
    }
    if (scene.layers.empty()) return;
    std::vector<PreparedStrips> scratch;
    const std::vector<PreparedStrips>& prepared = preparedLayers(scene, scratch);
    const size_t first = plates ? plates->focusFirst : 0;
    const size_t end = plates ? std::min(scene.strips.states.size(), first + plates->focusCount) : scene.strips.states.size();
    for (size_t i = first; i < end; ++i) {
        // Only what is drawn: a skipped (NaN, Inf or absurd) plate must not stretch the fit.
        if (!prepared.front().valid[i]) continue;
        if (plates && !scene.strips.visible.empty() && !scene.strips.visible[i]) continue;
        const SceneMesh& m = scene.meshes.at(scene.strips.meshOfStrip[i]);
        const size_t n = m.mesh.vertexCount();
        const size_t step = std::max<size_t>(1, n / perPlate);
        for (size_t k = 0; k < scene.layers.size(); ++k) {
            const StripFrame<double>& f = prepared[k].frames[i];
            for (size_t v = 0; v < n; v += step)
                add(deformPosition(f, m.l, glm::dvec3(m.mesh.positions[v]), scene.layers[k].style.kinematics));
        }
    }
}

}  // namespace

Bounds sceneBounds(const Scene& scene) {
    Bounds b;
    samplePoints(scene, nullptr, 64, [&](const glm::dvec3& p) { b.add(p); });
    return b;
}

std::vector<glm::dvec3> sceneFitPoints(const Scene& scene) {
    std::vector<glm::dvec3> points;
    const size_t plates = scene.camera.focusCount > 0 ? scene.camera.focusCount : scene.strips.states.size();
    const size_t perPlate = std::max<size_t>(64, 65536 / std::max<size_t>(1, plates));  // about 64k points in all
    samplePoints(scene, scene.camera.focusCount > 0 ? &scene.camera : nullptr, perPlate,
                 [&](const glm::dvec3& p) { points.push_back(p); });
    return points;
}

Bounds sceneFitBounds(const Scene& scene) {
    if (scene.camera.focusCount == 0) return sceneBounds(scene);
    Bounds b;
    samplePoints(scene, &scene.camera, 64, [&](const glm::dvec3& p) { b.add(p); });
    return b;
}

Camera sceneCamera(const Scene& scene) {
    if (!scene.camera.fit) return scene.camera.camera;
    return fitCamera(sceneFitBounds(scene), scene.camera.direction, scene.camera.up, scene.camera.camera.fovY,
                     double(scene.width) / scene.height);
}

Camera clippedCamera(Camera c, double sceneRadius) {
    const double d = glm::length(c.eye - c.target), r = std::max(sceneRadius, 1e-12);
    c.nearPlane = std::max(d - 2 * r, d * 1e-3);
    c.farPlane = d + 2 * r;
    return c;
}

void applyViewCamera(Scene& scene, const ViewSettings& s) {
    if (s.camera) {
        scene.camera.fit = false;
        scene.camera.camera = clippedCamera(*s.camera, sceneBounds(scene).radius());
    }
    if (s.picked >= 0 && size_t(s.picked) < scene.strips.states.size()) scene.highlights = {s.picked};
}

}  // namespace stripview
