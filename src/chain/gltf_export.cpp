#include "chain/gltf_export.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

namespace stripview {

namespace {

using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedInt = 5125, kUnsignedShort = 5123;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr double kStep = 1e-3;  // central differences of the local shape (double: ~1e-12 m)

// The four numbers a plate's shape in its own frame depends on (zoomed).
using Params = std::array<double, 4>;  // stretch L / l - 1, twist phi1 - phi0, du0, du1

Params paramsOf(const StripFrame<double>& f, double l) { return {f.chord.L / l - 1, f.dphi, f.du0, f.du1}; }

// The shape targets' weights: the parameters, then their squares, then their products i < j
// (the targets hold the matching Taylor coefficients).
std::array<double, kGltfShapeTargets> shapeWeights(const Params& p) {
    std::array<double, kGltfShapeTargets> w{};
    int k = 0;
    for (int i = 0; i < 4; ++i) w[k++] = p[i];
    for (int i = 0; i < 4; ++i) w[k++] = p[i] * p[i];
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) w[k++] = p[i] * p[j];
    return w;
}

// The plate's own frame: origin the chord midpoint, axes tau and the chord's nu, n turned by
// the twist at the middle. Columns of the rotation.
glm::dmat3 plateAxes(const StripFrame<double>& f) {
    const double phim = f.phi0 + f.dphi / 2, c = std::cos(phim), s = std::sin(phim);
    return glm::dmat3(f.chord.tau, c * f.chord.nu + s * f.chord.n, c * f.chord.n - s * f.chord.nu);
}

// The shape in the plate's frame for parameters p: the same kinematics with M = 0, the chord
// along x and the twist centred on the middle.
struct LocalShape {
    std::vector<glm::dvec3> positions, normals;
};
LocalShape localShape(const Mesh& mesh, double l, const Params& p, const DeformOptions& o) {
    StripFrame<double> f{};
    f.M = glm::dvec3(0);
    f.chord = {l * (1 + p[0]), {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    f.phi0 = -p[1] / 2;
    f.dphi = p[1];
    f.du0 = p[2];
    f.du1 = p[3];
    LocalShape s;
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const DeformedVertex<double> d =
            deformVertex(f, l, glm::dvec3(mesh.positions[v]), glm::dvec3(mesh.normals[v]), o);
        s.positions.push_back(d.position);
        s.normals.push_back(d.normal);
    }
    return s;
}

// The 14 shape targets (position and normal offsets) of one plate type: second-order Taylor
// coefficients at rest, by central differences.
struct ShapeTargets {
    std::vector<std::vector<glm::vec3>> positions, normals;  // [target][vertex]
};
ShapeTargets shapeTargets(const Mesh& mesh, double l, const DeformOptions& o) {
    auto at = [&](std::initializer_list<std::pair<int, double>> steps) {
        Params p{};
        for (auto [i, h] : steps) p[size_t(i)] += h;
        return localShape(mesh, l, p, o);
    };
    const LocalShape rest = at({});
    ShapeTargets t;
    auto add = [&](const std::function<glm::dvec3(size_t, bool)>& coefficient) {
        std::vector<glm::vec3> dp(mesh.vertexCount()), dn(mesh.vertexCount());
        for (size_t v = 0; v < dp.size(); ++v) {
            dp[v] = glm::vec3(coefficient(v, true));
            dn[v] = glm::vec3(coefficient(v, false));
        }
        t.positions.push_back(std::move(dp));
        t.normals.push_back(std::move(dn));
    };
    auto pick = [](const LocalShape& s, size_t v, bool position) { return position ? s.positions[v] : s.normals[v]; };
    const double h = kStep;
    std::vector<LocalShape> plus, minus;
    for (int i = 0; i < 4; ++i) {
        plus.push_back(at({{i, h}}));
        minus.push_back(at({{i, -h}}));
    }
    for (int i = 0; i < 4; ++i)  // d/dp_i
        add([&](size_t v, bool pos) { return (pick(plus[i], v, pos) - pick(minus[i], v, pos)) / (2 * h); });
    for (int i = 0; i < 4; ++i)  // 1/2 d2/dp_i2
        add([&](size_t v, bool pos) {
            return (pick(plus[i], v, pos) - 2.0 * pick(rest, v, pos) + pick(minus[i], v, pos)) / (2 * h * h);
        });
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {  // d2/dp_i dp_j
            const LocalShape pp = at({{i, h}, {j, h}}), pm = at({{i, h}, {j, -h}}), mp = at({{i, -h}, {j, h}}),
                             mm = at({{i, -h}, {j, -h}});
            add([&](size_t v, bool pos) {
                return (pick(pp, v, pos) - pick(pm, v, pos) - pick(mp, v, pos) + pick(mm, v, pos)) / (4 * h * h);
            });
        }
    return t;
}

// p of a vertex as the field sees it (rigid ends: clamped), and its colour hat weights.
// (Without rigid ends the field goes on past p = 0 and 1; the colour keeps the end's there.)
double fieldP(const glm::vec3& r, double l) { return std::clamp(axialCoordinate(double(r.x), l), 0.0, 1.0); }
// The field at p (core/strip.cpp's Hermite interpolation of f0, g0, f1, g1).
double hermiteField(const StripFrame<double>& f, double p) {
    const double p2 = p * p, p3 = p2 * p;
    return f.f0 * (1 - 3 * p2 + 2 * p3) + f.g0 * (p - 2 * p2 + p3) + f.f1 * (3 * p2 - 2 * p3) + f.g1 * (p3 - p2);
}
double hat(double p, int node) {
    const double d = std::abs(p * (kGltfColorNodes - 1) - node);
    return std::max(0.0, 1 - d);
}
double nodeP(int node) { return double(node) / (kGltfColorNodes - 1); }

double toLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double toSrgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; }

// glTF stores quaternions x, y, z, w; consecutive frames on the same side (slerp the short way).
std::array<float, 4> storedQuat(const glm::dquat& q, std::array<float, 4>* previous) {
    std::array<float, 4> s{float(q.x), float(q.y), float(q.z), float(q.w)};
    if (previous && s[0] * (*previous)[0] + s[1] * (*previous)[1] + s[2] * (*previous)[2] + s[3] * (*previous)[3] < 0)
        for (float& c : s) c = -c;
    return s;
}

glm::dmat3 rotationOf(const std::array<float, 4>& q) {
    return glm::mat3_cast(glm::dquat(double(q[3]), double(q[0]), double(q[1]), double(q[2])));
}

// The binary chunk and the JSON that indexes it.
class Glb {
public:
    json doc = json::object();

    int view(const void* data, size_t n, int target = 0) {
        while (bin_.size() % 4) bin_.push_back('\0');
        json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", n}};
        if (target) v["target"] = target;
        bin_.append(static_cast<const char*>(data), n);
        return push("bufferViews", v);
    }
    int floats(const std::vector<float>& values, const char* type, int components, bool minMax, int target = 0) {
        const int v = view(values.data(), values.size() * sizeof(float), target);
        json a = {{"bufferView", v}, {"componentType", kFloat}, {"count", values.size() / size_t(components)},
                  {"type", type}};
        if (minMax) addMinMax(a, values, components);
        return push("accessors", a);
    }
    int vec3s(const std::vector<glm::vec3>& values, bool minMax, int target = kArrayBuffer) {
        std::vector<float> flat;
        flat.reserve(values.size() * 3);
        for (const glm::vec3& v : values) flat.insert(flat.end(), {v.x, v.y, v.z});
        return floats(flat, "VEC3", 3, minMax, target);
    }
    // Zeros without a buffer view (glTF 2.0, 3.6.2.1): no bytes in the file.
    int zeros(size_t count, bool minMax) {
        json a = {{"componentType", kFloat}, {"count", count}, {"type", "VEC3"}};
        if (minMax) a["min"] = a["max"] = json::array({0.0, 0.0, 0.0});
        return push("accessors", a);
    }
    int indices(const std::vector<uint32_t>& idx, size_t vertexCount) {
        int v = 0, type = kUnsignedInt;
        if (vertexCount <= 65535) {
            std::vector<uint16_t> s(idx.begin(), idx.end());
            v = view(s.data(), s.size() * 2, kElementArrayBuffer);
            type = kUnsignedShort;
        } else {
            v = view(idx.data(), idx.size() * 4, kElementArrayBuffer);
        }
        return push("accessors", {{"bufferView", v}, {"componentType", type}, {"count", idx.size()}, {"type", "SCALAR"}});
    }
    int push(const char* key, json value) {
        json& list = doc[key];
        if (list.is_null()) list = json::array();
        list.push_back(std::move(value));
        return int(list.size() - 1);
    }
    size_t binBytes() const { return bin_.size(); }

    // GLB: the 12-byte header, the JSON chunk (padded with spaces), the BIN chunk (zeros).
    std::string file() {
        doc["buffers"] = json::array({{{"byteLength", bin_.size()}}});
        std::string text = doc.dump();
        while (text.size() % 4) text.push_back(' ');
        while (bin_.size() % 4) bin_.push_back('\0');
        const uint64_t total = 12 + 8 + text.size() + 8 + bin_.size();
        if (total > UINT32_MAX) throw std::invalid_argument("glb: more than 4 GiB, the format's limit");
        std::string out;
        out.reserve(size_t(total));
        auto u32 = [&](uint32_t x) { out.append(reinterpret_cast<const char*>(&x), 4); };  // little-endian hosts
        u32(0x46546C67);  // "glTF"
        u32(2);
        u32(uint32_t(total));
        u32(uint32_t(text.size()));
        u32(0x4E4F534A);  // "JSON"
        out += text;
        u32(uint32_t(bin_.size()));
        u32(0x004E4942);  // "BIN"
        out += bin_;
        return out;
    }

private:
    static void addMinMax(json& a, const std::vector<float>& v, int n) {
        std::vector<double> lo(size_t(n), 1e300), hi(size_t(n), -1e300);
        for (size_t i = 0; i < v.size(); ++i) {
            lo[i % size_t(n)] = std::min(lo[i % size_t(n)], double(v[i]));
            hi[i % size_t(n)] = std::max(hi[i % size_t(n)], double(v[i]));
        }
        a["min"] = lo;
        a["max"] = hi;
    }
    std::string bin_;
};

int material(Glb& g, const char* name, const glm::dvec3& linear) {
    return g.push("materials", {{"name", name},
                                {"pbrMetallicRoughness",
                                 {{"baseColorFactor", {linear.x, linear.y, linear.z, 1.0}},
                                  {"metallicFactor", 0.0},
                                  {"roughnessFactor", 0.6}}}});
}

// A plate type's mesh: the rest shape, white (what a viewer without colour targets shows), with
// the shape and colour targets (the hats sum to 1, so white + sum hat (c - 1) = sum hat c); what the
// plate loop needs to rebuild a viewer's positions and colours.
struct TypeMesh {
    int mesh = -1;
    ShapeTargets shape;
    std::vector<std::array<float, kGltfColorNodes>> hats;  // per vertex
    std::vector<double> xs;                                 // the distinct x of the vertices
};
TypeMesh plateMesh(Glb& g, const Mesh& mesh, double l, const DeformOptions& o, int mat, const std::string& name) {
    const size_t n = mesh.vertexCount();
    TypeMesh m;
    m.shape = shapeTargets(mesh, l, o);
    m.hats.resize(n);
    for (const glm::vec3& r : mesh.positions) m.xs.push_back(r.x);
    std::sort(m.xs.begin(), m.xs.end());
    m.xs.erase(std::unique(m.xs.begin(), m.xs.end()), m.xs.end());
    for (size_t v = 0; v < n; ++v)
        for (int node = 0; node < kGltfColorNodes; ++node)
            m.hats[v][size_t(node)] = float(hat(fieldP(mesh.positions[v], l), node));
    json attributes = {{"POSITION", g.vec3s(mesh.positions, true)},
                       {"NORMAL", g.vec3s(mesh.normals, false)},
                       {"COLOR_0", g.vec3s(std::vector<glm::vec3>(n, glm::vec3(1.0f)), false)}};
    const int zeroPosition = g.zeros(n, true), zero = g.zeros(n, false);
    json targets = json::array();
    for (size_t t = 0; t < m.shape.positions.size(); ++t)
        targets.push_back({{"POSITION", g.vec3s(m.shape.positions[t], true)},
                           {"NORMAL", g.vec3s(m.shape.normals[t], false)},
                           {"COLOR_0", zero}});
    for (int node = 0; node < kGltfColorNodes; ++node)
        for (int c = 0; c < 3; ++c) {
            std::vector<glm::vec3> colour(n, glm::vec3(0));
            for (size_t v = 0; v < n; ++v) colour[v][c] = m.hats[v][size_t(node)];
            targets.push_back({{"POSITION", zeroPosition}, {"NORMAL", zero}, {"COLOR_0", g.vec3s(colour, false)}});
        }
    json primitive = {{"attributes", attributes},
                      {"indices", g.indices(mesh.indices, n)},
                      {"material", mat},
                      {"targets", targets}};
    // No mesh weights: every node has its own (the validator's UNUSED_MESH_WEIGHTS otherwise).
    m.mesh = g.push("meshes", {{"name", name}, {"primitives", json::array({primitive})}});
    return m;
}

// The largest distance and colour difference over a plate's vertices between what a viewer
// computes from the stored floats (base + weighted targets, turned and moved) and the CPU
// reference.
void measure(const Mesh& mesh, const TypeMesh& m, const StripFrame<double>& f, double l, const GltfOptions& o,
             const std::array<float, kGltfMorphTargets>& w, const std::array<float, 4>& q, const glm::vec3& at,
             const glm::dvec3& origin, GltfStats& stats) {
    const glm::dmat3 R = rotationOf(q);
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const glm::dvec3 exact = deformPosition(f, l, glm::dvec3(mesh.positions[v]), o.kinematics);
        glm::dvec3 local(mesh.positions[v]);
        for (int t = 0; t < kGltfShapeTargets; ++t) local += double(w[size_t(t)]) * glm::dvec3(m.shape.positions[size_t(t)][v]);
        const glm::dvec3 drawn = R * local + glm::dvec3(at);
        stats.maxDeviation = std::max(stats.maxDeviation, glm::length(drawn - (exact - origin)));
    }
    if (!o.color) return;
    // The colour depends on x alone: once per distinct x of the mesh.
    for (size_t i = 0; i < m.xs.size(); ++i) {
        const double x = m.xs[i];
        const double p = o.kinematics.rigidEnds ? fieldP(glm::vec3(float(x), 0, 0), l) : axialCoordinate(x, l);
        const glm::dvec3 want = o.color(hermiteField(f, p));
        const double pc = fieldP(glm::vec3(float(x), 0, 0), l);
        for (int c = 0; c < 3; ++c) {
            double linear = 1;  // the base colour, white
            for (int n = 0; n < kGltfColorNodes; ++n)
                linear += double(float(hat(pc, n))) * double(w[size_t(kGltfShapeTargets + 3 * n + c)]);
            stats.maxColorDeviation = std::max(stats.maxColorDeviation, std::abs(toSrgb(linear) - want[c]));
        }
    }
}

int bodyMesh(Glb& g, const Mesh& mesh, int mat, const std::string& name) {
    json primitive = {{"attributes", {{"POSITION", g.vec3s(mesh.positions, true)}, {"NORMAL", g.vec3s(mesh.normals, false)}}},
                      {"indices", g.indices(mesh.indices, mesh.vertexCount())},
                      {"material", mat}};
    return g.push("meshes", {{"name", name}, {"primitives", json::array({primitive})}});
}

// One node's animation: translation, rotation, optional scale and weights, frame by frame.
struct Track {
    std::vector<float> translation, rotation, scale, weights;
    bool hides = false;  // some frame scales it to 0
};

void addChannels(Glb& g, json& animation, int timeAccessor, int node, const Track& t) {
    auto channel = [&](const std::vector<float>& values, const char* type, int components, const char* path) {
        const int output = g.floats(values, type, components, false);
        json& samplers = animation["samplers"];
        samplers.push_back({{"input", timeAccessor}, {"output", output}, {"interpolation", "LINEAR"}});
        animation["channels"].push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
    };
    channel(t.translation, "VEC3", 3, "translation");
    channel(t.rotation, "VEC4", 4, "rotation");
    if (t.hides) channel(t.scale, "VEC3", 3, "scale");
    if (!t.weights.empty()) channel(t.weights, "SCALAR", 1, "weights");
}

void check(const ChainInfo& info, const std::vector<Mesh>& plateMeshes, const std::vector<Mesh>& bodyMeshes,
           const GltfFrames& frames, const GltfOptions& o) {
    if (frames.times.empty()) throw std::invalid_argument("glb: no frame to write");
    if (frames.states.size() != frames.times.size() ||
        (!frames.poses.empty() && frames.poses.size() != frames.times.size()))
        throw std::invalid_argument("glb: one list of states (and of poses) per time");
    for (size_t k = 1; k < frames.times.size(); ++k)
        if (!(frames.times[k] > frames.times[k - 1])) throw std::invalid_argument("glb: times must increase");
    for (const auto& s : frames.states)
        if (s.size() != info.plateCount()) throw std::invalid_argument("glb: a frame's states do not match the plates");
    for (const auto& p : frames.poses)
        if (p.size() != info.bodyCount()) throw std::invalid_argument("glb: a frame's poses do not match the bodies");
    if (plateMeshes.size() < info.types.size() || (info.bodyCount() && bodyMeshes.size() < info.bodyTypes.size()))
        throw std::invalid_argument("glb: a mesh per plate type and body type");
    if (!o.bodiesShown.empty() && o.bodiesShown.size() != info.bodyCount())
        throw std::invalid_argument("glb: bodiesShown does not match the bodies");
}

// The origin the nodes are placed from (so their floats keep the small motions): the first
// frame's mean chord midpoint.
glm::dvec3 originOf(const std::vector<StripState>& states) {
    glm::dvec3 c(0.0);
    size_t n = 0;
    for (const StripState& s : states)
        if (isFinite(s)) c += 0.5 * (s.A + s.B), ++n;
    return n ? c / double(n) : c;
}

}  // namespace

uint64_t estimateGlbBytes(const ChainInfo& info, const std::vector<Mesh>& plateMeshes,
                          const std::vector<Mesh>& bodyMeshes, size_t frames) {
    uint64_t bytes = 4096;
    for (size_t t = 0; t < info.types.size() && t < plateMeshes.size(); ++t)
        bytes += plateMeshes[t].vertexCount() * (24 + kGltfShapeTargets * 24 + 3 * kGltfColorNodes * 12) +
                 plateMeshes[t].indices.size() * 4 + 4000;
    for (const Mesh& m : bodyMeshes) bytes += m.vertexCount() * 24 + m.indices.size() * 4;
    const uint64_t perPlateFrame = (3 + 4 + kGltfMorphTargets) * 4, perBodyFrame = (3 + 4) * 4;
    bytes += info.plateCount() * (frames * perPlateFrame + 1200);  // + the node's JSON
    bytes += info.bodyCount() * (frames * perBodyFrame + 600);
    return bytes + frames * 4;
}

GltfStats writeGlb(const ChainInfo& info, const std::vector<Mesh>& plateMeshes, const std::vector<Mesh>& bodyMeshes,
                   const GltfFrames& frames, const GltfOptions& o, const PutBytes& put) {
    check(info, plateMeshes, bodyMeshes, frames, o);
    Glb g;
    GltfStats stats;
    stats.frames = frames.times.size();
    g.doc["asset"] = {{"version", "2.0"},
                      {"generator", "stripview export"},
                      {"extras",
                       {{"source", o.source},
                        {"zoom", o.zoom},
                        {"field", o.fieldName},
                        {"fieldUnit", o.fieldUnit},
                        {"firstFrameTime", frames.times.front()}}}};
    const glm::dvec3 origin = originOf(frames.states.front());
    // z up -> y up: -90 degrees about x; the origin's offset after that turn.
    const double r = std::sqrt(0.5);
    const int root = g.push("nodes", {{"name", "stripview"},
                                      {"rotation", {-r, 0.0, 0.0, r}},
                                      {"translation", {origin.x, origin.z, -origin.y}},
                                      {"children", json::array()}});
    g.doc["scenes"] = json::array({{{"nodes", {root}}}});
    g.doc["scene"] = 0;

    std::vector<float> times;
    for (double t : frames.times) times.push_back(float(t - frames.times.front()));
    const int timeAccessor = g.floats(times, "SCALAR", 1, true, 0);
    json animation = {{"name", "run"}, {"samplers", json::array()}, {"channels", json::array()}};

    const int plateMaterial = material(g, "plates", glm::dvec3(1.0));
    std::vector<TypeMesh> typeMesh(info.types.size());
    for (uint32_t t : info.plateType)
        if (typeMesh.at(t).mesh < 0)
            typeMesh[t] = plateMesh(g, plateMeshes[t], info.types[t].pitch, o.kinematics, plateMaterial, info.types[t].name);

    for (size_t i = 0; i < info.plateCount(); ++i) {
        const uint32_t type = info.plateType[i];
        const double l = info.types[type].pitch;
        Track track;
        std::array<float, 4> q{0, 0, 0, 1};
        glm::vec3 at(0.0f);
        for (size_t k = 0; k < frames.times.size(); ++k) {
            const StripState& s = frames.states[k][i];
            const bool finite = isFinite(s);
            std::array<float, kGltfMorphTargets> w{};
            if (finite) {
                const StripFrame<double> f = prepareStrip(s, l, o.zoom);
                const auto shape = shapeWeights(paramsOf(f, l));
                for (int t = 0; t < kGltfShapeTargets; ++t) w[size_t(t)] = float(shape[size_t(t)]);
                for (int n = 0; n < kGltfColorNodes; ++n) {
                    const glm::dvec3 c = o.color ? glm::dvec3(o.color(hermiteField(f, nodeP(n))))
                                                 : glm::dvec3(1.0);
                    for (int c3 = 0; c3 < 3; ++c3) w[size_t(kGltfShapeTargets + 3 * n + c3)] = float(toLinear(c[c3]) - 1);
                }
                q = storedQuat(glm::quat_cast(plateAxes(f)), k ? &q : nullptr);
                at = glm::vec3(f.M - origin);
                measure(plateMeshes[type], typeMesh[type], f, l, o, w, q, at, origin, stats);
            } else {
                track.hides = true;  // the last finite pose (or the origin), scaled to 0
            }
            track.translation.insert(track.translation.end(), {at.x, at.y, at.z});
            track.rotation.insert(track.rotation.end(), q.begin(), q.end());
            const float scale = finite ? 1.0f : 0.0f;
            track.scale.insert(track.scale.end(), {scale, scale, scale});
            track.weights.insert(track.weights.end(), w.begin(), w.end());
        }
        json node = {{"name", "plate_" + std::to_string(i)},
                     {"mesh", typeMesh[type].mesh},
                     {"translation", {track.translation[0], track.translation[1], track.translation[2]}},
                     {"rotation", {track.rotation[0], track.rotation[1], track.rotation[2], track.rotation[3]}},
                     {"weights", std::vector<float>(track.weights.begin(), track.weights.begin() + kGltfMorphTargets)}};
        if (track.scale[0] == 0) node["scale"] = {0.0, 0.0, 0.0};
        const int id = g.push("nodes", node);
        g.doc["nodes"][size_t(root)]["children"].push_back(id);
        addChannels(g, animation, timeAccessor, id, track);
        ++stats.plateNodes;
    }

    if (info.bodyCount() && !frames.poses.empty()) {
        const glm::dvec3 steel(toLinear(0.62), toLinear(0.64), toLinear(0.68));
        const int bodyMaterial = material(g, "bodies", steel);
        std::vector<int> typeMeshB(info.bodyTypes.size(), -1);
        for (size_t j = 0; j < info.bodyCount(); ++j) {
            if (!o.bodiesShown.empty() && !o.bodiesShown[j]) continue;
            const uint32_t type = info.bodyType[j];
            if (typeMeshB.at(type) < 0) typeMeshB[type] = bodyMesh(g, bodyMeshes[type], bodyMaterial, info.bodyTypes[type].name);
            Track track;
            std::array<float, 4> q{0, 0, 0, 1};
            for (size_t k = 0; k < frames.times.size(); ++k) {
                const BodyPose& p = frames.poses[k][j];
                const glm::vec3 at(p.position - origin);
                q = storedQuat(glm::normalize(p.orientation), k ? &q : nullptr);
                track.translation.insert(track.translation.end(), {at.x, at.y, at.z});
                track.rotation.insert(track.rotation.end(), q.begin(), q.end());
            }
            const int id = g.push("nodes", {{"name", "body_" + std::to_string(j)},
                                            {"mesh", typeMeshB[type]},
                                            {"translation", {track.translation[0], track.translation[1], track.translation[2]}},
                                            {"rotation", {track.rotation[0], track.rotation[1], track.rotation[2], track.rotation[3]}}});
            g.doc["nodes"][size_t(root)]["children"].push_back(id);
            addChannels(g, animation, timeAccessor, id, track);
            ++stats.bodyNodes;
        }
    }
    g.doc["animations"] = json::array({animation});
    const std::string file = g.file();
    stats.bytes = file.size();
    put(file);
    return stats;
}

}  // namespace stripview
