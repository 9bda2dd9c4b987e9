#include "chain/body_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace stripview {

namespace {

using glm::dvec2;

double cross2(dvec2 a, dvec2 b) { return a.x * b.y - a.y * b.x; }

double signedArea(const std::vector<dvec2>& p) {
    double a = 0;
    for (size_t i = 0; i < p.size(); ++i) a += cross2(p[i], p[(i + 1) % p.size()]);
    return 0.5 * a;
}

void addVertex(Mesh& m, glm::dvec3 p, glm::dvec3 n) {
    m.positions.emplace_back(p);
    m.normals.emplace_back(glm::normalize(n));
    m.texcoords.emplace_back(0.0f);
}

// Triangle a b c, or a c b when that is the winding whose face normal points along `outward`.
void addTriangle(Mesh& m, uint32_t a, uint32_t b, uint32_t c, glm::dvec3 outward) {
    const glm::dvec3 pa(m.positions[a]), pb(m.positions[b]), pc(m.positions[c]);
    if (glm::dot(glm::cross(pb - pa, pc - pa), outward) < 0) std::swap(b, c);
    m.indices.insert(m.indices.end(), {a, b, c});
}

// Ear clipping of a simple polygon (counter-clockwise), as index triples into it.
std::vector<uint32_t> triangulate(const std::vector<dvec2>& p) {
    std::vector<uint32_t> left(p.size()), tris;
    for (size_t i = 0; i < p.size(); ++i) left[i] = uint32_t(i);
    auto inside = [&](dvec2 q, dvec2 a, dvec2 b, dvec2 c) {
        return cross2(b - a, q - a) >= 0 && cross2(c - b, q - b) >= 0 && cross2(a - c, q - c) >= 0;
    };
    while (left.size() > 3) {
        bool clipped = false;
        for (size_t i = 0; i < left.size() && !clipped; ++i) {
            const uint32_t ia = left[(i + left.size() - 1) % left.size()], ib = left[i],
                           ic = left[(i + 1) % left.size()];
            if (cross2(p[ib] - p[ia], p[ic] - p[ib]) <= 0) continue;  // reflex or flat
            bool empty = true;
            for (uint32_t q : left)
                if (q != ia && q != ib && q != ic && inside(p[q], p[ia], p[ib], p[ic])) empty = false;
            if (!empty) continue;
            tris.insert(tris.end(), {ia, ib, ic});
            left.erase(left.begin() + long(i));
            clipped = true;
        }
        if (!clipped) break;  // numerically degenerate rest: fan it
    }
    for (size_t i = 1; i + 1 < left.size(); ++i) tris.insert(tris.end(), {left[0], left[i], left[i + 1]});
    return tris;
}

Mesh pinMesh(const BodyType& t) {
    std::vector<dvec2> p = t.outline;
    if (signedArea(p) < 0) p.assign(t.outline.rbegin(), t.outline.rend());
    const size_t n = p.size();
    const double h = 0.5 * t.length;
    std::vector<dvec2> edgeNormal(n);  // outward of edge i -> i + 1
    for (size_t i = 0; i < n; ++i) {
        const dvec2 d = p[(i + 1) % n] - p[i];
        edgeNormal[i] = glm::normalize(dvec2(d.y, -d.x));
    }
    // At vertex i, edge i's normal there: shared with edge i - 1 where the outline is smooth.
    auto normalAt = [&](size_t vertex, size_t edge) {
        const dvec2 a = edgeNormal[(vertex + n - 1) % n], b = edgeNormal[vertex % n];
        if (std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) < kSmoothTurn) return glm::normalize(a + b);
        return edgeNormal[edge];
    };
    Mesh m;
    for (size_t i = 0; i < n; ++i) {  // the side: one quad per edge
        const size_t j = (i + 1) % n;
        const dvec2 n0 = normalAt(i, i), n1 = normalAt(j, i);
        const uint32_t base = uint32_t(m.vertexCount());
        addVertex(m, {p[i], -h}, {n0, 0});
        addVertex(m, {p[j], -h}, {n1, 0});
        addVertex(m, {p[j], h}, {n1, 0});
        addVertex(m, {p[i], h}, {n0, 0});
        const glm::dvec3 out(edgeNormal[i], 0);
        addTriangle(m, base, base + 1, base + 2, out);
        addTriangle(m, base, base + 2, base + 3, out);
    }
    const std::vector<uint32_t> tris = triangulate(p);
    for (double z : {-h, h}) {  // the two end faces
        const uint32_t base = uint32_t(m.vertexCount());
        for (const dvec2& q : p) addVertex(m, {q, z}, {0, 0, z});
        for (size_t k = 0; k < tris.size(); k += 3)
            addTriangle(m, base + tris[k], base + tris[k + 1], base + tris[k + 2], {0, 0, z});
    }
    return m;
}

// A surface of revolution about z between two profile points (r, z), with the profile's
// normals (nr, nz) at each: one ring of quads around the axis.
void addBand(Mesh& m, int segments, dvec2 a, dvec2 na, dvec2 b, dvec2 nb) {
    const uint32_t base = uint32_t(m.vertexCount());
    for (int i = 0; i <= segments; ++i) {
        const double th = 2 * M_PI * (i % segments) / segments;  // the seam: exactly the first ring
        const glm::dvec3 radial(std::cos(th), std::sin(th), 0);
        addVertex(m, radial * a.x + glm::dvec3(0, 0, a.y), radial * na.x + glm::dvec3(0, 0, na.y));
        addVertex(m, radial * b.x + glm::dvec3(0, 0, b.y), radial * nb.x + glm::dvec3(0, 0, nb.y));
    }
    for (int i = 0; i < segments; ++i) {
        const uint32_t v = base + 2 * uint32_t(i);
        const double th = 2 * M_PI * (i + 0.5) / segments;
        const glm::dvec3 radial(std::cos(th), std::sin(th), 0);
        const dvec2 nm = na + nb;  // the face's side, for the winding
        const glm::dvec3 out = radial * nm.x + glm::dvec3(0, 0, nm.y);
        // Degenerate quads at the axis (r = 0) give one real triangle of the two.
        if (a.x > 0) addTriangle(m, v, v + 2, v + 3, out);
        if (b.x > 0) addTriangle(m, v, v + 3, v + 1, out);
    }
}

Mesh sheaveMesh(const BodyType& t, int segments) {
    const double ri = t.innerRadius, ro = t.outerRadius, a = t.coneHalfAngle;
    const double zo = -(ro - ri) * std::tan(a);
    const double zb = zo - kSheaveRimShare * ro;
    const dvec2 up(0, 1), down(0, -1), out(1, 0), cone(std::sin(a), std::cos(a));
    Mesh m;
    addBand(m, segments, {ri, 0}, cone, {ro, zo}, cone);   // working face
    addBand(m, segments, {ro, zo}, out, {ro, zb}, out);    // rim
    addBand(m, segments, {ro, zb}, down, {0, zb}, down);   // back
    if (t.hubRadius > 0 && t.hubLength > 0) {
        addBand(m, segments, {t.hubRadius, 0}, up, {ri, 0}, up);  // ring beside the hub
        addBand(m, segments, {t.hubRadius, t.hubLength}, out, {t.hubRadius, 0}, out);
        addBand(m, segments, {0, t.hubLength}, up, {t.hubRadius, t.hubLength}, up);  // hub end
    } else {
        addBand(m, segments, {0, 0}, up, {ri, 0}, up);
    }
    return m;
}

Mesh triangleMesh(const BodyType& t) {
    Mesh m;
    for (size_t k = 0; k + 2 < t.triangles.size(); k += 3) {
        const glm::dvec3 a(t.vertices[t.triangles[k]]), b(t.vertices[t.triangles[k + 1]]),
            c(t.vertices[t.triangles[k + 2]]);
        glm::dvec3 n = glm::cross(b - a, c - a);
        if (!(glm::length(n) > 0)) continue;  // a degenerate triangle draws nothing
        const uint32_t base = uint32_t(m.vertexCount());
        for (const glm::dvec3& p : {a, b, c}) addVertex(m, p, n);
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    }
    if (m.indices.empty()) {  // every triangle degenerate: the first kept, no pixels, not no mesh
        for (int k = 0; k < 3; ++k) addVertex(m, glm::dvec3(t.vertices[t.triangles[size_t(k)]]), {0, 0, 1});
        m.indices = {0, 1, 2};
    }
    return m;
}

using VertexKey = std::array<float, 6>;  // position, normal

// Equal keys hash alike: -0 is +0 here as it is to ==.
struct VertexKeyHash {
    size_t operator()(const VertexKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (float f : k) {
            uint32_t bits;
            const float x = f + 0.0f;
            std::memcpy(&bits, &x, sizeof bits);
            h = (h ^ bits) * 1099511628211ull;
        }
        return size_t(h ^ (h >> 29));
    }
};

// One vertex for each distinct (position, normal) (the texcoords are all 0 here): the
// generators above emit a vertex per face corner, and where a surface is smooth (a pin's
// rounded side, a sheave's seam) the neighbours' copies are the same numbers. The same
// triangles, fewer vertices to shade.
Mesh welded(const Mesh& m) {
    Mesh out;
    std::unordered_map<VertexKey, uint32_t, VertexKeyHash> index;  // a mesh body has up to 786 432
    index.reserve(m.vertexCount());
    std::vector<uint32_t> remap(m.vertexCount());
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        const glm::vec3 &p = m.positions[i], &n = m.normals[i];
        const auto [it, added] = index.try_emplace({p.x, p.y, p.z, n.x, n.y, n.z}, uint32_t(out.vertexCount()));
        if (added) {
            out.positions.push_back(p);
            out.normals.push_back(n);
            out.texcoords.push_back(m.texcoords[i]);
        }
        remap[i] = it->second;
    }
    out.indices.reserve(m.indices.size());
    for (uint32_t k : m.indices) out.indices.push_back(remap[k]);
    return out;
}

Mesh unwelded(const BodyType& t, const BodyMeshOptions& o) {
    switch (t.kind) {
        case BodyKind::Pin: return pinMesh(t);
        case BodyKind::Sheave: return sheaveMesh(t, o.segmentsAround);
        case BodyKind::Mesh: return triangleMesh(t);
    }
    throw std::invalid_argument("makeBodyMesh: unknown body kind " + std::to_string(uint32_t(t.kind)));
}

}  // namespace

Mesh makeBodyMesh(const BodyType& t, const BodyMeshOptions& o) {
    if (o.segmentsAround < 8) throw std::invalid_argument("segmentsAround must be >= 8");
    return welded(unwelded(t, o));
}

}  // namespace stripview
