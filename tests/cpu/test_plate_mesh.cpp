// Mesh generators (chain/plate_mesh.hpp): closed, right volume, right normals and winding,
// columns on the pins, texcoords, tessellation bounds, parameter checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "chain/plate_mesh.hpp"

using namespace stripview;
using glm::dvec2;
using glm::dvec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

dvec3 position(const Mesh& m, uint32_t i) { return dvec3(m.positions[i]); }

double normalAngleDegrees(const dvec3& a, const dvec3& b) {
    const double c = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(c, -1.0, 1.0)));
}

// Vertices welded by position within `tol` (neighbouring grid cells are searched, so two equal
// points never land apart).
std::vector<uint32_t> weld(const Mesh& m, double tol) {
    std::map<std::array<int64_t, 3>, std::vector<uint32_t>> cells;
    std::vector<uint32_t> rep(m.vertexCount());
    for (uint32_t i = 0; i < m.vertexCount(); ++i) {
        const dvec3 p = position(m, i);
        const std::array<int64_t, 3> c{static_cast<int64_t>(std::floor(p.x / tol)),
                                       static_cast<int64_t>(std::floor(p.y / tol)),
                                       static_cast<int64_t>(std::floor(p.z / tol))};
        bool found = false;
        for (int dx = -1; dx <= 1 && !found; ++dx)
            for (int dy = -1; dy <= 1 && !found; ++dy)
                for (int dz = -1; dz <= 1 && !found; ++dz) {
                    auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
                    if (it == cells.end()) continue;
                    for (uint32_t j : it->second)
                        if (glm::length(position(m, j) - p) <= tol) {
                            rep[i] = rep[j];
                            found = true;
                            break;
                        }
                }
        if (!found) rep[i] = i;
        cells[c].push_back(i);
    }
    return rep;
}

// Every edge (by position) is used by exactly two triangles, once in each direction, and no
// triangle collapses.
testing::AssertionResult closedAndConsistent(const Mesh& m, double tol) {
    if (m.indices.size() % 3 != 0) return testing::AssertionFailure() << "index count not a multiple of 3";
    for (uint32_t i : m.indices)
        if (i >= m.vertexCount()) return testing::AssertionFailure() << "index " << i << " out of range";
    const std::vector<uint32_t> rep = weld(m, tol);
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const uint32_t v[3] = {rep[m.indices[t]], rep[m.indices[t + 1]], rep[m.indices[t + 2]]};
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
            auto f = testing::AssertionFailure();
            f << "triangle " << t / 3 << " is degenerate:";
            for (int k = 0; k < 3; ++k) {
                const dvec3 p = position(m, m.indices[t + k]);
                f << " (" << p.x << ", " << p.y << ", " << p.z << ")";
            }
            return f;
        }
        for (int k = 0; k < 3; ++k) ++directed[{v[k], v[(k + 1) % 3]}];
    }
    for (const auto& [e, n] : directed) {
        auto back = directed.find({e.second, e.first});
        const int opposite = back == directed.end() ? 0 : back->second;
        if (n != 1 || opposite != 1) {
            const dvec3 a = position(m, e.first), b = position(m, e.second);
            return testing::AssertionFailure()
                   << "edge (" << a.x << ", " << a.y << ", " << a.z << ") -> (" << b.x << ", " << b.y
                   << ", " << b.z << ") used " << n << " times, reversed " << opposite << " times";
        }
    }
    return testing::AssertionSuccess();
}

// Divergence theorem: (1/3) sum over triangles of (centroid . area normal).
double enclosedVolume(const Mesh& m) {
    double v = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const dvec3 a = position(m, m.indices[t]), b = position(m, m.indices[t + 1]),
                    c = position(m, m.indices[t + 2]);
        v += glm::dot(a, glm::cross(b, c)) / 6;
    }
    return v;
}

dvec3 geometricNormal(const Mesh& m, size_t t) {
    const dvec3 a = position(m, m.indices[t]), b = position(m, m.indices[t + 1]),
                c = position(m, m.indices[t + 2]);
    return glm::cross(b - a, c - a);
}

struct Box3 {
    dvec3 lo{std::numeric_limits<double>::max()}, hi{-std::numeric_limits<double>::max()};
};
Box3 bounds(const Mesh& m) {
    Box3 b;
    for (const glm::vec3& p : m.positions) {
        b.lo = glm::min(b.lo, dvec3(p));
        b.hi = glm::max(b.hi, dvec3(p));
    }
    return b;
}

double maxTriangleExtentX(const Mesh& m) {
    double e = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const double x0 = m.positions[m.indices[t]].x, x1 = m.positions[m.indices[t + 1]].x,
                     x2 = m.positions[m.indices[t + 2]].x;
        e = std::max(e, std::max({x0, x1, x2}) - std::min({x0, x1, x2}));
    }
    return e;
}

bool hasVertexAtX(const Mesh& m, float x, float tol) {
    return std::any_of(m.positions.begin(), m.positions.end(),
                       [&](const glm::vec3& p) { return std::abs(p.x - x) <= tol; });
}

// ---- the plate, restated from the documentation of plate_mesh.hpp ---------------------------

PlateType plate87() {
    PlateType t;
    t.name = "p87";
    return t;
}
PlateType plate95() {
    PlateType t;
    t.name = "p95";
    t.pitch = 0.0095;
    t.length = 0.0149;
    t.height = 0.0064;
    t.thickness = 0.0015;
    t.windowLength = 0.0113;
    t.windowHeight = 0.0032;
    return t;
}
PlateType semicircleEnds() {  // pitch = windowLength: no nose, semicircular window ends
    PlateType t = plate87();
    t.name = "semicircle";
    t.pitch = t.windowLength;
    return t;
}
PlateType deepNose() {  // the lowest pitch allowed: the nose reaches in by windowHeight/2
    PlateType t = plate87();
    t.name = "deep";
    t.pitch = t.windowLength - t.windowHeight;
    return t;
}
std::vector<PlateType> plateVariants() { return {plate87(), plate95(), semicircleEnds(), deepNose()}; }

// Antiderivative of sqrt(r^2 - u^2).
double circleIntegral(double u, double r) {
    u = std::clamp(u, -r, r);
    return (u * std::sqrt(r * r - u * u) + r * r * std::asin(u / r)) / 2;
}

// Area of the plate face (outer contour minus window) from the documented shape: rounded
// rectangle with a cosine waist, window of straight edges, corner lobes and noses of one radius.
double analyticFaceArea(const PlateType& t) {
    const double L2 = t.length / 2, H2 = t.height / 2, rc = 0.45 * std::min(t.length, t.height);
    const double w = 0.04 * t.height, xc = L2 - rc;
    const double outerQuarter = H2 * xc - w * xc / 2 + (H2 - rc) * rc + kPi * rc * rc / 4;

    const double h = t.windowHeight / 2, xw = t.windowLength / 2, xp = t.pitch / 2, d = xw - xp;
    const double r = 2 * d + h - std::sqrt(3 * d * d + 4 * d * h);
    const dvec2 lobe(xw - r, h - r), nose(xp + r, 0);
    EXPECT_NEAR(glm::length(lobe - nose), 2 * r, 1e-12) << "lobe and nose arcs must touch";
    const double tx = (lobe.x + nose.x) / 2;
    const double underTop = h * (xw - r) + (h - r) * r + kPi * r * r / 4;
    const double underNose = circleIntegral(tx - nose.x, r) - circleIntegral(-r, r);
    const double underLobe = (h - r) * (xw - tx) - (circleIntegral(r, r) - circleIntegral(tx - lobe.x, r));
    return 4 * (outerQuarter - (underTop - underNose - underLobe));
}

// Front-face (z = +t/2) triangles, to ask whether a point of the xy plane is material.
struct FaceCover {
    std::vector<std::array<dvec2, 3>> tris;
    explicit FaceCover(const Mesh& m) {
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            bool front = true;
            std::array<dvec2, 3> tri;
            for (int k = 0; k < 3; ++k) {
                front = front && m.normals[m.indices[t + k]].z > 0.99f;
                tri[k] = dvec2(position(m, m.indices[t + k]));
            }
            if (front) tris.push_back(tri);
        }
    }
    bool material(const dvec2& p) const {
        for (const auto& t : tris) {
            auto side = [&](const dvec2& a, const dvec2& b) {
                return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
            };
            const double s0 = side(t[0], t[1]), s1 = side(t[1], t[2]), s2 = side(t[2], t[0]);
            if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return true;
        }
        return false;
    }
};

// Points of the exact contour in the upper-right quadrant (the outline is mirrored), from the
// documented shape: waist, corner arc and side; window edge, lobe and nose arcs.
std::vector<dvec2> exactQuadrantContour(const PlateType& t, int n = 200) {
    const double L2 = t.length / 2, H2 = t.height / 2, rc = 0.45 * std::min(t.length, t.height);
    const double w = 0.04 * t.height, xc = L2 - rc;
    const double h = t.windowHeight / 2, xw = t.windowLength / 2, xp = t.pitch / 2, d = xw - xp;
    const double r = 2 * d + h - std::sqrt(3 * d * d + 4 * d * h);
    const dvec2 lobe(xw - r, h - r), nose(xp + r, 0), touch = (lobe + nose) * 0.5;
    std::vector<dvec2> p;
    auto arc = [&](const dvec2& c, double rad, double a0, double a1) {
        for (int k = 0; k <= n; ++k) {
            const double a = a0 + (a1 - a0) * k / n;
            p.push_back(c + rad * dvec2(std::cos(a), std::sin(a)));
        }
    };
    for (int k = 0; k <= n; ++k) {
        const double x = xc * k / n;
        p.push_back({x, H2 - w * (1 + std::cos(kPi * x / xc)) / 2});
        p.push_back({lobe.x * k / n, h});
        p.push_back({L2, (H2 - rc) * k / n});
    }
    arc({xc, H2 - rc}, rc, 0, kPi / 2);
    const dvec2 tl = touch - lobe, tn = touch - nose;
    arc(lobe, r, std::atan2(tl.y, tl.x), kPi / 2);
    if (d > 0) arc(nose, r, std::atan2(tn.y, tn.x), kPi);
    return p;
}

// The front face's boundary edges (used by one front triangle): the outline the mesh draws.
std::vector<std::array<dvec2, 2>> frontOutline(const Mesh& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    std::map<std::pair<uint32_t, uint32_t>, std::array<dvec2, 2>> edges;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        if (m.normals[m.indices[t]].z < 0.99f) continue;
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = m.indices[t + k], b = m.indices[t + (k + 1) % 3];
            const auto key = std::minmax(a, b);
            ++uses[key];
            edges[key] = {dvec2(position(m, a)), dvec2(position(m, b))};
        }
    }
    std::vector<std::array<dvec2, 2>> out;
    for (const auto& [key, n] : uses)
        if (n == 1) out.push_back(edges[key]);
    return out;
}

double distanceToSegment(const dvec2& p, const dvec2& a, const dvec2& b) {
    const dvec2 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + t * ab));
}

bool throwsNaming(const std::function<void()>& f, const std::string& needle, std::string* message) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        *message = e.what();
        return message->find(needle) != std::string::npos;
    } catch (...) {
        *message = "another exception type";
        return false;
    }
    *message = "nothing thrown";
    return false;
}

#define EXPECT_THROW_NAMING(stmt, needle)                                              \
    do {                                                                               \
        std::string msg_;                                                              \
        EXPECT_TRUE(throwsNaming([&] { (void)(stmt); }, needle, &msg_))                \
            << #stmt << " should throw std::invalid_argument naming '" << needle      \
            << "': " << msg_;                                                          \
    } while (0)

const char* kPresets[] = {"coarse", "default", "fine"};

}  // namespace

// ---- box --------------------------------------------------------------------------------------

TEST(StripBoxMesh, ClosedWithExactVolumeAndBounds) {
    for (const StripBoxOptions& o :
         {StripBoxOptions{}, StripBoxOptions{2.0, 0.5, 0.4, 0.1, 16, 1}, StripBoxOptions{1.0, 0.0, 0.3, 0.05, 7, 3}}) {
        const Mesh m = makeStripBox(o);
        const double len = o.middleLength + 2 * o.endLength;
        EXPECT_TRUE(closedAndConsistent(m, 1e-7 * len));
        EXPECT_NEAR(enclosedVolume(m), len * o.width * o.thickness, 1e-6 * len * o.width * o.thickness);
        const Box3 b = bounds(m);
        // Compared in float: GCC 12 at -O2 folds a double -> float -> double round trip of a
        // whole glm vector (SLP vectorizer), so dvec3(vec3(d)) may not round.
        const glm::vec3 half(len / 2, o.width / 2, o.thickness / 2);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(static_cast<float>(b.lo[k]), -half[k]);
            EXPECT_EQ(static_cast<float>(b.hi[k]), half[k]);
        }
        EXPECT_LE(maxTriangleExtentX(m), len / o.segmentsAlong * (1 + 1e-6));
    }
}

TEST(StripBoxMesh, ExactFaceNormalsAndOutwardWinding) {
    const Mesh m = makeStripBox({});
    ASSERT_EQ(m.normals.size(), m.vertexCount());
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const dvec3 g = geometricNormal(m, t);
        for (int k = 0; k < 3; ++k) {
            const dvec3 n(m.normals[m.indices[t + k]]);
            EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
            EXPECT_LT(normalAngleDegrees(n, g), 1e-3) << "triangle " << t / 3;
            // The normal is an axis and points away from the centre on its face.
            const dvec3 p = position(m, m.indices[t + k]);
            EXPECT_GT(glm::dot(n, p), 0);
        }
    }
}

TEST(StripBoxMesh, ColumnsAtThePinsAndAxialTexcoord) {
    StripBoxOptions o;
    o.middleLength = 1.3;
    o.endLength = 0.17;
    o.segmentsAlong = 10;  // the pins fall between uniform columns of the whole length
    const Mesh m = makeStripBox(o);
    EXPECT_TRUE(hasVertexAtX(m, -0.65f, 0));
    EXPECT_TRUE(hasVertexAtX(m, 0.65f, 0));
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        EXPECT_NEAR(m.texcoords[i].x, m.positions[i].x / 1.3 + 0.5, 1e-6);
        EXPECT_NEAR(m.texcoords[i].y, m.positions[i].y / o.width + 0.5, 1e-6);
    }
}

TEST(StripBoxMesh, BadOptionsThrowNamingTheOption) {
    auto with = [](auto change) {
        StripBoxOptions o;
        change(o);
        return o;
    };
    EXPECT_THROW_NAMING(makeStripBox(with([](auto& o) { o.middleLength = 0; })), "middleLength");
    EXPECT_THROW_NAMING(makeStripBox(with([](auto& o) { o.endLength = -0.1; })), "endLength");
    EXPECT_THROW_NAMING(makeStripBox(with([](auto& o) { o.width = NAN; })), "width");
    EXPECT_THROW_NAMING(makeStripBox(with([](auto& o) { o.thickness = -1; })), "thickness");
    EXPECT_THROW_NAMING(makeStripBox(with([](auto& o) { o.segmentsAlong = 0; })), "segmentsAlong");
    EXPECT_THROW_NAMING(makeStripBox(with([](auto& o) { o.segmentsAcross = 0; })), "segmentsAcross");
}

// ---- plate ------------------------------------------------------------------------------------

TEST(PlateMesh, ClosedAndConsistentlyWound) {
    for (const PlateType& t : plateVariants())
        for (const char* preset : kPresets) {
            SCOPED_TRACE(t.name + " " + preset);
            const Mesh m = makePlateMesh(t, tessellation(preset));
            EXPECT_EQ(m.normals.size(), m.vertexCount());
            EXPECT_EQ(m.texcoords.size(), m.vertexCount());
            EXPECT_TRUE(closedAndConsistent(m, 1e-6 * t.length));
        }
}

TEST(PlateMesh, VolumeIsFaceAreaTimesThicknessAndConverges) {
    for (const PlateType& t : plateVariants()) {
        SCOPED_TRACE(t.name);
        const double expected = analyticFaceArea(t) * t.thickness;
        // Plain bounds on the analytic value: below the bounding box less the window's straight
        // part; above the rectangle between the corner arcs under the waist, less the window's box.
        const double rc = 0.45 * std::min(t.length, t.height), w = 0.04 * t.height;
        EXPECT_LT(expected, (t.length * t.height - (t.windowLength - t.windowHeight) * t.windowHeight) *
                                t.thickness);
        EXPECT_GT(expected,
                  ((t.length - 2 * rc) * (t.height - 2 * w) - t.windowLength * t.windowHeight) * t.thickness);
        double previous = std::numeric_limits<double>::max();
        for (const char* preset : kPresets) {
            const Mesh m = makePlateMesh(t, tessellation(preset));
            const double v = enclosedVolume(m);
            EXPECT_GT(v, 0) << preset;
            const double error = std::abs(v - expected) / expected;
            EXPECT_LT(error, std::string(preset) == "coarse" ? 2e-2 : 2e-3) << preset;
            EXPECT_LT(error, previous) << preset << ": finer must be closer";
            previous = error;
        }
    }
}

TEST(PlateMesh, NormalsAreUnitAndAgreeWithTheirTriangles) {
    for (const PlateType& t : plateVariants())
        for (const char* preset : kPresets) {
            SCOPED_TRACE(t.name + " " + preset);
            const PlateMeshOptions o = tessellation(preset);
            const Mesh m = makePlateMesh(t, o);
            // A wall chord of a circle turns by about one arc step (up to 1.3 where an arc's last
            // step is longer), and its normal lies halfway between its ends' normals.
            const double wallLimit = 0.65 * 90.0 / o.arcSegments + 0.25;
            double worstWall = 0;
            for (size_t i = 0; i < m.vertexCount(); ++i) EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-6f);
            for (size_t k = 0; k < m.indices.size(); k += 3) {
                const dvec3 g = geometricNormal(m, k);
                for (int j = 0; j < 3; ++j) {
                    const dvec3 n(m.normals[m.indices[k + j]]);
                    const double a = normalAngleDegrees(n, g);
                    if (std::abs(n.z) > 0.5) {
                        EXPECT_EQ(std::abs(n.z), 1.0);
                        EXPECT_LT(a, 1e-3) << "front/back triangle " << k / 3;
                    } else {
                        EXPECT_EQ(n.z, 0.0);
                        worstWall = std::max(worstWall, a);
                    }
                }
            }
            EXPECT_LT(worstWall, wallLimit);
            EXPECT_GT(worstWall, 0.0);  // the walls are curved: a test that saw none would be blind
        }
}

TEST(PlateMesh, WallNormalsPointAwayFromTheMaterial) {
    for (const PlateType& t : plateVariants()) {
        SCOPED_TRACE(t.name);
        const Mesh m = makePlateMesh(t, tessellation("default"));
        const FaceCover cover(m);
        const double eps = 1e-4 * t.height;
        int window = 0, outer = 0;
        for (size_t i = 0; i < m.vertexCount(); ++i) {
            const dvec3 n(m.normals[i]), p(m.positions[i]);
            if (n.z != 0 || p.z < 0) continue;
            const bool inWindow = std::abs(p.x) <= t.windowLength / 2 * (1 + 1e-6) &&
                                  std::abs(p.y) <= t.windowHeight / 2 * (1 + 1e-6);
            ++(inWindow ? window : outer);
            const dvec2 q(p), d(n);
            EXPECT_FALSE(cover.material(q + eps * d)) << "in front of (" << p.x << ", " << p.y << ")";
            EXPECT_TRUE(cover.material(q - eps * d)) << "behind (" << p.x << ", " << p.y << ")";
            // On the straight window edges the normal points at the window's centre line.
            if (inWindow && std::abs(p.x) < (t.windowLength - t.windowHeight) / 2 - 1e-9) {
                EXPECT_EQ(dvec2(n), dvec2(0, p.y > 0 ? -1 : 1));
            }
        }
        EXPECT_GT(window, 50);
        EXPECT_GT(outer, 50);
        // The centre of the window is a hole, the ligament above it is material.
        EXPECT_FALSE(cover.material({0, 0}));
        EXPECT_TRUE(cover.material({0, (t.windowHeight / 2 + t.height * 0.46) / 2}));
    }
}

TEST(PlateMesh, PinLinesAreSampledWhereThePinsBear) {
    for (const PlateType& t : plateVariants()) {
        SCOPED_TRACE(t.name);
        const Mesh m = makePlateMesh(t, tessellation("coarse"));
        const float xp = static_cast<float>(t.pitch / 2);
        for (float s : {-1.0f, 1.0f}) {
            // Front face vertices on the pin line at the outer contour, top and bottom.
            int frontOnPin = 0;
            bool nose = false;
            for (size_t i = 0; i < m.vertexCount(); ++i) {
                const glm::vec3& p = m.positions[i];
                if (p.x != s * xp) continue;
                if (m.normals[i].z == 1.0f) ++frontOnPin;
                // The window end contour passes through (+-pitch/2, 0), normal into the hole.
                if (std::abs(p.y) < 1e-9f && m.normals[i].z == 0.0f) {
                    nose = true;
                    EXPECT_NEAR(m.normals[i].x, -s, 1e-6f);
                }
            }
            EXPECT_GE(frontOnPin, 2);
            EXPECT_TRUE(nose) << "no window vertex at x = " << s * xp << ", y = 0";
        }
    }
}

TEST(PlateMesh, BoundsTexcoordsAndColumnWidth) {
    for (const PlateType& t : plateVariants())
        for (const char* preset : kPresets) {
            SCOPED_TRACE(t.name + " " + preset);
            const PlateMeshOptions o = tessellation(preset);
            const Mesh m = makePlateMesh(t, o);
            const Box3 b = bounds(m);
            const double ft = 1e-6 * t.length;  // float rounding
            EXPECT_NEAR(b.lo.x, -t.length / 2, ft);
            EXPECT_NEAR(b.hi.x, t.length / 2, ft);
            EXPECT_NEAR(b.lo.y, -t.height / 2, ft);
            EXPECT_NEAR(b.hi.y, t.height / 2, ft);
            EXPECT_NEAR(b.lo.z, -t.thickness / 2, ft);
            EXPECT_NEAR(b.hi.z, t.thickness / 2, ft);
            EXPECT_LE(maxTriangleExtentX(m), t.length / o.segmentsAlong * (1 + 1e-5));
            for (size_t i = 0; i < m.vertexCount(); ++i) {
                ASSERT_NEAR(m.texcoords[i].x, m.positions[i].x / t.pitch + 0.5, 1e-5);
                ASSERT_NEAR(m.texcoords[i].y, m.positions[i].y / t.height + 0.5, 1e-5);
            }
        }
}

TEST(PlateMesh, PresetsGrowAndDefaultFitsABatch) {
    const PlateType t = plate87();
    const size_t coarse = makePlateMesh(t, tessellation("coarse")).vertexCount();
    const size_t normal = makePlateMesh(t, tessellation("default")).vertexCount();
    const size_t fine = makePlateMesh(t, tessellation("fine")).vertexCount();
    EXPECT_LT(coarse, normal);
    EXPECT_LT(normal, fine);
    EXPECT_LE(coarse, 1000u);
    EXPECT_LE(normal, 2500u);  // many plates per 65536-vertex batch
    EXPECT_GE(fine, 3000u);
    EXPECT_EQ(makePlateMesh(t).vertexCount(), normal);  // PlateMeshOptions{} is "default"
}

TEST(PlateMesh, UnknownPresetThrowsNamingIt) {
    EXPECT_THROW_NAMING(tessellation("ultra"), "ultra");
    EXPECT_THROW_NAMING(tessellation(""), "''");
}

TEST(PlateMesh, BadParametersThrowNamingTheParameter) {
    auto with = [](auto change) {
        PlateType t = plate87();
        change(t);
        return t;
    };
    for (double bad : {0.0, -0.001, double(NAN), double(INFINITY)}) {
        EXPECT_THROW_NAMING(makePlateMesh(with([&](PlateType& t) { t.pitch = bad; })), "': pitch");
        EXPECT_THROW_NAMING(makePlateMesh(with([&](PlateType& t) { t.length = bad; })), "': length");
        EXPECT_THROW_NAMING(makePlateMesh(with([&](PlateType& t) { t.height = bad; })), "': height");
        EXPECT_THROW_NAMING(makePlateMesh(with([&](PlateType& t) { t.thickness = bad; })), "': thickness");
        EXPECT_THROW_NAMING(makePlateMesh(with([&](PlateType& t) { t.windowLength = bad; })),
                            "': window_length");
        EXPECT_THROW_NAMING(makePlateMesh(with([&](PlateType& t) { t.windowHeight = bad; })),
                            "': window_height");
    }
    EXPECT_THROW_NAMING(makePlateMesh(with([](PlateType& t) { t.length = t.windowLength; })), "': window_length");
    EXPECT_THROW_NAMING(makePlateMesh(with([](PlateType& t) { t.height = t.windowHeight; })), "': window_height");
    EXPECT_THROW_NAMING(makePlateMesh(with([](PlateType& t) { t.pitch = t.windowLength * 1.01; })), "': pitch");
    EXPECT_THROW_NAMING(makePlateMesh(with([](PlateType& t) {
                            t.pitch = (t.windowLength - t.windowHeight) * 0.99;
                        })),
                        "': pitch");
    EXPECT_THROW_NAMING(makePlateMesh(with([](PlateType& t) {
                            t.windowLength = 0.0025;  // shorter than high
                            t.pitch = 0.0025;
                        })),
                        "': window_length");
    // Taller window than the waisted plate leaves room for.
    EXPECT_THROW_NAMING(makePlateMesh(with([](PlateType& t) { t.windowHeight = 0.0057; })), "window_height");
    EXPECT_THROW_NAMING(makePlateMesh(plate87(), {0, 12}), "segmentsAlong");
    EXPECT_THROW_NAMING(makePlateMesh(plate87(), {48, 0}), "arcSegments");
    // The edges of the valid pitch range are valid.
    EXPECT_NO_THROW(makePlateMesh(semicircleEnds()));
    EXPECT_NO_THROW(makePlateMesh(deepNose()));
}

TEST(PlateMesh, OutlineMatchesTheDocumentedShape) {
    const PlateOutline o = plateOutline(plate87());
    EXPECT_DOUBLE_EQ(o.pinX, 0.0087 / 2);
    EXPECT_DOUBLE_EQ(o.windowHalfLength, 0.0104 / 2);
    EXPECT_DOUBLE_EQ(o.cornerRadius, 0.45 * 0.0060);
    // Lobe and nose arcs touch: |(xw - r, h - r) - (xp + r, 0)| = 2r.
    const dvec2 lobe(o.windowHalfLength - o.windowRadius, o.windowHalfHeight - o.windowRadius);
    const dvec2 nose(o.pinX + o.windowRadius, 0);
    EXPECT_NEAR(glm::length(lobe - nose), 2 * o.windowRadius, 1e-15);
    EXPECT_GT(o.windowRadius, 0);
    EXPECT_LT(o.windowRadius, o.windowHalfHeight);
    EXPECT_DOUBLE_EQ(plateOutline(semicircleEnds()).windowRadius, 0.0030 / 2);
}

// ---- levels of detail -------------------------------------------------------------------------

TEST(PlateLevels, CoarserDownToTheGeneratorsFloorKeepingPinsAndEnds) {
    for (const PlateType& t : plateVariants())
        for (const char* preset : kPresets) {
            SCOPED_TRACE(t.name + " " + preset);
            const std::vector<PlateLevel> levels = plateLevels(t, tessellation(preset));
            ASSERT_GE(levels.size(), 3u);
            const Mesh finest = makePlateMesh(t, tessellation(preset));
            EXPECT_EQ(levels[0].mesh.positions, finest.positions) << "level 0 is the preset itself";
            const Box3 full = bounds(finest);
            double previousError = 0;
            for (size_t k = 0; k < levels.size(); ++k) {
                const PlateLevel& lv = levels[k];
                SCOPED_TRACE("level " + std::to_string(k));
                EXPECT_TRUE(closedAndConsistent(lv.mesh, 1e-6 * t.length));
                if (k > 0) {
                    EXPECT_LT(lv.mesh.vertexCount(), levels[k - 1].mesh.vertexCount());
                }
                EXPECT_GE(lv.outlineError, previousError);
                previousError = lv.outlineError;
                // The pin lines, where the rigid ends kink, and the ends beyond them.
                const float xp = float(t.pitch / 2), tol = float(1e-6 * t.length);
                EXPECT_TRUE(hasVertexAtX(lv.mesh, xp, tol) && hasVertexAtX(lv.mesh, -xp, tol));
                const Box3 b = bounds(lv.mesh);
                EXPECT_NEAR(b.lo.x, full.lo.x, tol);
                EXPECT_NEAR(b.hi.x, full.hi.x, tol);
                EXPECT_LE(b.hi.y, full.hi.y + tol);  // no coarser level reaches beyond the finest
                EXPECT_GT(enclosedVolume(lv.mesh), 0.8 * enclosedVolume(finest));
            }
            // The floor of the exact outline: the 13 columns every piece of it ends on; then the
            // outer contour alone as a polygon, a few dozen vertices.
            ASSERT_EQ(levels.back().options.outline, PlateOutlineKind::NoWindowPolygon);
            EXPECT_LE(levels[levels.size() - 2].mesh.vertexCount(), 300u);
            EXPECT_LE(levels.back().mesh.vertexCount(), 100u);
            std::printf("%s %s: vertices per level", t.name.c_str(), preset);
            for (const PlateLevel& lv : levels) std::printf(" %zu", lv.mesh.vertexCount());
            std::printf("\n");
        }
}

TEST(PlateLevels, ThePolygonOutlineKeepsTheWindowWithinItsError) {
    for (const PlateType& t : plateVariants())
        for (int arcs : {1, 2}) {
            SCOPED_TRACE(t.name + " arcs " + std::to_string(arcs));
            const PlateMeshOptions o{1, arcs, PlateOutlineKind::Polygon};
            const Mesh m = makePlateMesh(t, o);
            EXPECT_TRUE(closedAndConsistent(m, 1e-6 * t.length));
            // The window is a hole; the ligaments above it and the nose where the pins bear are not.
            const FaceCover cover(m);
            const double h = t.windowHeight / 2, H2 = t.height / 2, xp = t.pitch / 2, xw = t.windowLength / 2;
            EXPECT_FALSE(cover.material({0, 0}));
            EXPECT_FALSE(cover.material({0, 0.9 * h}));
            EXPECT_TRUE(cover.material({0, (h + 0.96 * H2) / 2}));
            EXPECT_TRUE(cover.material({0, -(h + 0.96 * H2) / 2}));
            if (xw - xp > 0.1 * h) EXPECT_TRUE(cover.material({(xp + xw) / 2, 0}));
            EXPECT_TRUE(hasVertexAtX(m, float(xp), float(1e-6 * t.length)));
            // The drawn outline against the exact contour, sampled here from the documented shape:
            // its largest distance is the error the generator reports (which samples its own way).
            const std::vector<std::array<dvec2, 2>> outline = frontOutline(m);
            double worst = 0;
            for (const dvec2& p : exactQuadrantContour(t)) {
                double best = std::numeric_limits<double>::infinity();
                for (const auto& e : outline) best = std::min(best, distanceToSegment(p, e[0], e[1]));
                worst = std::max(worst, best);
            }
            const double reported = plateOutlineError(t, o);
            EXPECT_LE(worst, reported * 1.02 + 1e-6 * t.length);
            EXPECT_GE(worst, reported * 0.9);
            EXPECT_LT(reported, t.windowHeight / 2) << "closer than the window's half height";
        }
    // The default plate: under the 128 triangles of a software rasterizer's batch (SwiftShader's
    // MaxBatchSize), with the window, at about half the exact outline's floor.
    for (int arcs : {1, 2}) {
        const Mesh m = makePlateMesh(plate87(), {1, arcs, PlateOutlineKind::Polygon});
        EXPECT_LE(m.triangleCount(), 128u) << arcs;
        EXPECT_LT(double(m.vertexCount()), 0.55 * double(makePlateMesh(plate87(), {1, 1}).vertexCount())) << arcs;
    }
}

TEST(PlateLevels, OutlineErrorIsTheChordsDistanceFromTheContour) {
    const PlateType t = plate87();
    const PlateOutline o = plateOutline(t);
    // An arc of radius r split into chords no wider than w strays at most w^2 / (8 r) +
    // O(w^4); the corner at the default preset: columns at most length / 48 apart.
    const double rc = o.cornerRadius, w = t.length / 48;
    EXPECT_LE(plateOutlineError(t, {48, 1000}), 1.01 * w * w / (8 * std::min(rc, o.windowRadius)));
    // {1, 1}: at least the corner's sagitta between its own two columns at most.
    EXPECT_GT(plateOutlineError(t, {1, 1}), 0.01 * rc);
    EXPECT_LE(plateOutlineError(t, {1, 1}), o.halfHeight);
    // Finer in either direction: no larger, and at the presets well under a tenth of a millimetre.
    for (const auto& [coarse, fine] : std::vector<std::pair<PlateMeshOptions, PlateMeshOptions>>{
             {{48, 3}, {48, 12}}, {{6, 12}, {48, 12}}, {{1, 1}, {12, 3}}, {{12, 3}, {48, 12}}})
        EXPECT_LE(plateOutlineError(t, fine), plateOutlineError(t, coarse));
    EXPECT_LT(plateOutlineError(t, tessellation("default")), 2e-5);
    // Without the window: a quarter of its height at least, and the polygon of the outer
    // contour within a chord's sagitta of the corner (two chords a quarter turn) beyond that.
    const PlateMeshOptions polygon{1, 2, PlateOutlineKind::NoWindowPolygon};
    EXPECT_GE(plateOutlineError(t, polygon), t.windowHeight / 4);
    EXPECT_LE(plateOutlineError(t, polygon), std::max(t.windowHeight / 4, 1.01 * rc * (1 - std::cos(kPi / 8))));
    EXPECT_THROW(plateOutlineError(t, {0, 1}), std::invalid_argument);
}
