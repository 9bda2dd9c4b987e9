#include "chain/plate_mesh.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "io/number_format.hpp"

namespace stripview {
namespace {


using glm::dvec2;
using glm::dvec3;

std::string number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

// Collects vertices in double next to the float mesh, so that winding is decided from exact
// positions (a thin sliver's float cross product could flip its sign).
struct Builder {
    Mesh mesh;
    std::vector<dvec3> exact;
    double pitch = 1;   // texcoord p = x/pitch + 1/2
    double across = 1;  // texcoord v = y/across + 1/2

    uint32_t vertex(const dvec3& p, const dvec3& n) {
        mesh.positions.emplace_back(p);
        mesh.normals.emplace_back(glm::normalize(n));
        mesh.texcoords.emplace_back(p.x / pitch + 0.5, p.y / across + 0.5);
        exact.push_back(p);
        return static_cast<uint32_t>(exact.size() - 1);
    }
    // Turned so the geometric normal agrees with `outward`, the face's own normal.
    void triangle(uint32_t a, uint32_t b, uint32_t c, const dvec3& outward) {
        const dvec3 g = glm::cross(exact[b] - exact[a], exact[c] - exact[a]);
        if (glm::dot(g, outward) < 0) std::swap(b, c);
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    }
    void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d, const dvec3& outward) {
        triangle(a, b, c, outward);
        triangle(a, c, d, outward);
    }
};

// n + 1 values from a to b, both ends exact.
std::vector<double> linspace(double a, double b, int n) {
    std::vector<double> v(n + 1);
    for (int i = 0; i <= n; ++i) v[i] = a + (b - a) * i / n;
    v[n] = b;
    return v;
}

// A grid face: vertex (i, j) at pos(us[i], vs[j]), all with normal n.
template <class Pos>
void gridFace(Builder& b, const std::vector<double>& us, const std::vector<double>& vs, Pos pos,
              const dvec3& n) {
    const uint32_t first = static_cast<uint32_t>(b.exact.size());
    for (double u : us)
        for (double v : vs) b.vertex(pos(u, v), n);
    const uint32_t nv = static_cast<uint32_t>(vs.size());
    for (uint32_t i = 0; i + 1 < us.size(); ++i)
        for (uint32_t j = 0; j + 1 < nv; ++j) {
            const uint32_t a = first + i * nv + j;
            b.quad(a, a + nv, a + nv + 1, a + 1, n);
        }
}

void requireSegments(int value, const char* name) {
    if (value < 1 || value > 100000)
        throw std::invalid_argument(std::string(name) + " must be within [1, 100000], got " +
                                    std::to_string(value));
}

// ---- the plate contour ------------------------------------------------------------------

// One x-monotone piece of a contour, y = y(x) on [lo, hi], written in the upper-right quadrant
// and mirrored by (mx, my). The normal points out of the material.
struct Branch {
    enum class Kind { Arc, Flat, Waist, Line } kind = Kind::Flat;
    double x0 = 0, x1 = 0;  // quadrant range
    dvec2 c{0};             // Arc: centre; Flat: c.y is the height
    double r = 0;           // Arc: radius
    double half = 1;        // Arc: +1 upper half of the circle, -1 lower half
    double side = 1;        // Arc: +1 normal away from the centre, -1 towards; Flat: normal y
    double a0 = 0, a1 = 0;  // Arc: angle range, for placing columns
    double top = 0, depth = 0, xc = 1;  // Waist
    double ya = 0, yb = 0;              // Line: heights at x0 and x1
    dvec2 na{0}, nb{0};                 // Line: the exact contour's normals there (smooth walls)
    double mx = 1, my = 1;

    double lo() const { return mx > 0 ? x0 : -x1; }
    double hi() const { return mx > 0 ? x1 : -x0; }

    void eval(double x, double& y, dvec2& n) const {
        const double xb = std::clamp(mx * x, x0, x1);
        double yb = c.y;
        dvec2 nb(0, side);
        if (kind == Kind::Arc) {
            // At a vertical tangent sqrt() turns rounding into ~1e-8 r; snap it to the tangent.
            const double dx = xb - c.x, gap = r - std::abs(dx);
            const double dy = gap <= 1e-12 * r ? 0 : half * std::sqrt(gap * (r + std::abs(dx)));
            yb = c.y + dy;
            nb = side * glm::normalize(dvec2(dx, dy));
        } else if (kind == Kind::Line) {
            const double t = x1 > x0 ? (xb - x0) / (x1 - x0) : 0;
            yb = ya + (this->yb - ya) * t;
            nb = glm::normalize(na + (this->nb - na) * t);
        } else if (kind == Kind::Waist) {
            yb = top - depth * (1 + std::cos(M_PI * xb / xc)) / 2;
            const double slope = depth * M_PI / (2 * xc) * std::sin(M_PI * xb / xc);
            nb = glm::normalize(dvec2(-slope, 1));
        }
        y = my * yb;
        n = dvec2(mx * nb.x, my * nb.y);
    }
    double y(double x) const {
        double v;
        dvec2 n;
        eval(x, v, n);
        return v;
    }
};

Branch arc(dvec2 c, double r, double half, double side, double x0, double x1, double a0, double a1) {
    Branch b;
    b.kind = Branch::Kind::Arc;
    b.c = c, b.r = r, b.half = half, b.side = side, b.x0 = x0, b.x1 = x1, b.a0 = a0, b.a1 = a1;
    return b;
}

// Quadrant heights of the outer contour and the window's upper boundary, for the fit check.
double outerTop(const PlateOutline& o, double x) {
    const double xc = o.halfLength - o.cornerRadius;
    if (x <= xc) return o.halfHeight - o.waistDepth * (1 + std::cos(M_PI * x / xc)) / 2;
    const double dx = std::min(x - xc, o.cornerRadius);
    return o.halfHeight - o.cornerRadius + std::sqrt(o.cornerRadius * o.cornerRadius - dx * dx);
}
double windowTop(const PlateOutline& o, double x) {
    const double cx = o.windowHalfLength - o.windowRadius;
    if (x <= cx) return o.windowHalfHeight;
    const double dx = std::min(x - cx, o.windowRadius);
    return o.windowHalfHeight - o.windowRadius + std::sqrt(o.windowRadius * o.windowRadius - dx * dx);
}

}  // namespace

Mesh makeStripBox(const StripBoxOptions& o) {
    auto positive = [](double v, const char* name, bool zeroOk) {
        if (!std::isfinite(v) || v < 0 || (!zeroOk && v == 0))
            throw std::invalid_argument(std::string("StripBoxOptions.") + name + " must be " +
                                        (zeroOk ? ">= 0" : "> 0") + ", got " + number(v));
    };
    positive(o.middleLength, "middleLength", false);
    positive(o.endLength, "endLength", true);
    positive(o.width, "width", false);
    positive(o.thickness, "thickness", false);
    requireSegments(o.segmentsAlong, "StripBoxOptions.segmentsAlong");
    requireSegments(o.segmentsAcross, "StripBoxOptions.segmentsAcross");

    const double half = o.middleLength / 2, xe = half + o.endLength;
    // Each part gets its own even columns, so columns fall exactly on the pins with no sliver
    // beside them; rounding up keeps every column within (total length)/segmentsAlong.
    auto parts = [&](double part) {
        return std::max(1, static_cast<int>(std::ceil(o.segmentsAlong * part / (2 * xe) - 1e-9)));
    };
    const int nEnd = o.endLength > 0 ? parts(o.endLength) : 0;
    const int nMid = parts(o.middleLength);
    std::vector<double> xs;
    if (nEnd > 0) {
        xs = linspace(-xe, -half, nEnd);
        xs.pop_back();
    }
    for (double x : linspace(-half, half, nMid)) xs.push_back(x);
    if (nEnd > 0) {
        const std::vector<double> right = linspace(half, xe, nEnd);
        xs.insert(xs.end(), right.begin() + 1, right.end());
    }
    const double w2 = o.width / 2, t2 = o.thickness / 2;
    const std::vector<double> ys = linspace(-w2, w2, o.segmentsAcross);
    const std::vector<double> zs = linspace(-t2, t2, o.segmentsAcross);

    Builder b;
    b.pitch = o.middleLength;
    b.across = o.width;
    for (double s : {1.0, -1.0}) {
        gridFace(b, xs, ys, [&](double x, double y) { return dvec3(x, y, s * t2); }, {0, 0, s});
        gridFace(b, xs, zs, [&](double x, double z) { return dvec3(x, s * w2, z); }, {0, s, 0});
        gridFace(b, ys, zs, [&](double y, double z) { return dvec3(s * xe, y, z); }, {s, 0, 0});
    }
    return std::move(b.mesh);
}

PlateMeshOptions tessellation(std::string_view name) {
    if (name == "coarse") return {12, 3};
    if (name == "default") return {48, 12};
    if (name == "fine") return {128, 24};
    throw std::invalid_argument("unknown tessellation preset '" + std::string(name) +
                                "' (coarse, default, fine)");
}

namespace {

std::string num9(double v) { return formatValue(v, 9); }

// The outline of a type validatePlateType accepted, with its last rule (the ligament).
PlateOutline outlineOf(const PlateType& t) {
    auto need = [](bool ok, const std::string& rule) {
        if (!ok) throw std::invalid_argument(rule);
    };
    const std::pair<const char*, double> fields[] = {
        {"pitch", t.pitch},   {"length", t.length},       {"height", t.height},
        {"thickness", t.thickness}, {"window_length", t.windowLength}, {"window_height", t.windowHeight}};
    for (const auto& [name, v] : fields) need(std::isfinite(v), std::string(name) + " is " + num9(v));
    need(t.pitch > 0, "pitch is " + num9(t.pitch) + ", must be > 0");
    need(t.length >= t.pitch, "length " + num9(t.length) + " is shorter than the pitch " + num9(t.pitch));
    need(t.height > 0, "height is " + num9(t.height) + ", must be > 0");
    need(t.thickness > 0, "thickness is " + num9(t.thickness) + ", must be > 0");
    need(t.windowLength > 0 && t.windowLength < t.length,
         "window_length " + num9(t.windowLength) + " must be > 0 and < length " + num9(t.length));
    need(t.windowHeight > 0 && t.windowHeight < t.height,
         "window_height " + num9(t.windowHeight) + " must be > 0 and < height " + num9(t.height));
    need(t.windowLength >= t.windowHeight, "window_length " + num9(t.windowLength) +
                                               " must be at least window_height " + num9(t.windowHeight));
    need(t.pitch <= t.windowLength && t.pitch >= t.windowLength - t.windowHeight,
         "pitch " + num9(t.pitch) + " must lie within [window_length - window_height, window_length] = [" +
             num9(t.windowLength - t.windowHeight) + ", " + num9(t.windowLength) +
             "]: the pins bear on the window's end contour");
    PlateOutline o;
    o.halfLength = t.length / 2;
    o.halfHeight = t.height / 2;
    o.cornerRadius = 0.45 * std::min(t.length, t.height);
    o.waistDepth = 0.04 * t.height;
    o.pinX = t.pitch / 2;
    o.windowHalfLength = t.windowLength / 2;
    o.windowHalfHeight = t.windowHeight / 2;
    const double d = std::max(0.0, o.windowHalfLength - o.pinX), h = o.windowHalfHeight;
    // Lobe and nose circles of one radius r, externally tangent: |Cl - Cn| = 2r (file comment).
    o.windowRadius = std::min(h, 2 * d + h - std::sqrt(3 * d * d + 4 * d * h));

    // The ligament between window and outer contour must stay open everywhere.
    const int n = 1024;
    for (int i = 0; i <= n; ++i) {
        const double x = o.windowHalfLength * i / n;
        if (!(outerTop(o, x) > windowTop(o, x)))
            throw std::invalid_argument("the window (window_length " + num9(t.windowLength) + " x window_height " +
                                        num9(t.windowHeight) + ") does not fit inside the outer contour (length " +
                                        num9(t.length) + " x height " + num9(t.height) + ")");
    }
    return o;
}

}  // namespace

void validatePlateType(const PlateType& t) { (void)outlineOf(t); }

PlateOutline plateOutline(const PlateType& t) {
    try {
        return outlineOf(t);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("PlateType '" + t.name + "': " + e.what());
    }
}

namespace {

// The outline's key points in the upper-right quadrant, and the tolerances below which two
// coordinates are one.
struct QuadrantPoints {
    double L2, H2, rc, xc, yv;  // half length and height, corner radius, corner centre
    double h, xw, xp, r;        // window half height and length, pin x, window radius
    dvec2 lobe, nose, touch;    // window lobe centre, nose centre, where they touch
    double tolX, tolY;
};

QuadrantPoints quadrantPoints(const PlateOutline& o) {
    QuadrantPoints q;
    q.L2 = o.halfLength, q.H2 = o.halfHeight, q.rc = o.cornerRadius;
    q.xc = q.L2 - q.rc, q.yv = q.H2 - q.rc;
    q.h = o.windowHalfHeight, q.xw = o.windowHalfLength, q.xp = o.pinX, q.r = o.windowRadius;
    q.lobe = dvec2(q.xw - q.r, q.h - q.r), q.nose = dvec2(q.xp + q.r, 0), q.touch = (q.lobe + q.nose) * 0.5;
    q.tolX = 1e-9 * q.L2, q.tolY = 1e-9 * q.H2;
    return q;
}

// Quadrant pieces (x >= 0, y >= 0): waist, corner, window edge, lobe, nose.
std::vector<Branch> quadrantPieces(const PlateOutline& o, const QuadrantPoints& q) {
    std::vector<Branch> quadrant;
    Branch waist;
    waist.kind = Branch::Kind::Waist;
    waist.x0 = 0, waist.x1 = q.xc, waist.top = q.H2, waist.depth = o.waistDepth, waist.xc = q.xc;
    quadrant.push_back(waist);
    quadrant.push_back(arc({q.xc, q.yv}, q.rc, 1, 1, q.xc, q.L2, 0, M_PI / 2));
    Branch edge;
    edge.c = {0, q.h}, edge.side = -1, edge.x0 = 0, edge.x1 = q.lobe.x;
    quadrant.push_back(edge);
    quadrant.push_back(arc(q.lobe, q.r, 1, -1, q.lobe.x, q.xw, 0, M_PI / 2));
    const dvec2 tl = q.touch - q.lobe, tn = q.touch - q.nose;
    quadrant.push_back(arc(q.lobe, q.r, -1, -1, q.touch.x, q.xw, std::atan2(tl.y, tl.x), 0));
    quadrant.push_back(arc(q.nose, q.r, 1, 1, q.xp, q.touch.x, std::atan2(tn.y, tn.x), M_PI));
    return quadrant;
}

// The quadrant pieces mirrored into all four quadrants, empty ones left out.
std::vector<Branch> mirroredPieces(const std::vector<Branch>& quadrant, double tolX) {
    std::vector<Branch> branches;
    for (const Branch& q : quadrant) {
        if (!(q.x1 - q.x0 > tolX)) continue;  // d = 0: no nose; square window: no straight edge
        for (double mx : {1.0, -1.0})
            for (double my : {1.0, -1.0}) {
                Branch b = q;
                b.mx = mx, b.my = my;
                branches.push_back(b);
            }
    }
    return branches;
}

// The columns `kept` (sorted), with gaps wider than maxGap filled evenly.
std::vector<double> filledColumns(const std::vector<double>& kept, double maxGap) {
    std::vector<double> X;
    for (size_t i = 0; i < kept.size(); ++i) {
        if (i > 0) {
            const double a = kept[i - 1], gap = kept[i] - a;
            const int n = static_cast<int>(std::ceil(gap / maxGap * (1 - 1e-12)));
            for (int k = 1; k < n; ++k) X.push_back(a + gap * k / n);
        }
        X.push_back(kept[i]);
    }
    return X;
}

// Columns: every piece's ends (so each piece spans whole columns; the pin lines are the
// noses' ends), the arcs at even angles (smooth contours), then even filling of wide gaps.
// Candidates are (tolerance, x): an arc sample closer than its tolerance to a column already
// taken is dropped, so arcs of different circles leave no sliver columns side by side.
std::vector<double> columnsOf(const std::vector<Branch>& quadrant, const QuadrantPoints& q,
                              const PlateMeshOptions& options) {
    std::vector<std::pair<double, double>> candidates;
    for (double x : {0.0, q.xp, q.touch.x, q.lobe.x, q.xw, q.xc, q.L2}) {
        candidates.push_back({0, x});
        candidates.push_back({0, -x});
    }
    const double step = M_PI / 2 / options.arcSegments;
    for (const Branch& a : quadrant) {
        if (a.kind != Branch::Kind::Arc || !(a.x1 - a.x0 > q.tolX)) continue;
        auto add = [&](double angle) {
            const double x = a.c.x + a.r * std::cos(angle);
            // A fifth of the local sample spacing (r step |sin|, r step^2 / 2 at a tangent).
            const double tol = 0.2 * a.r * step * std::max(std::abs(std::sin(angle)), step / 2);
            candidates.push_back({tol, x});
            candidates.push_back({tol, -x});
        };
        if (a.a0 == 0 || a.a1 == 0) {
            // Steps counted from angle 0: the lobe's upper and lower halves then share columns.
            const double far = std::abs(a.a0 == 0 ? a.a1 : a.a0);
            for (int k = 1; k * step < far - 0.3 * step; ++k) add(k * step);
        } else {
            const int n = static_cast<int>(std::ceil(std::abs(a.a1 - a.a0) / step - 1e-9));
            for (int k = 1; k < n; ++k) add(a.a0 + (a.a1 - a.a0) * k / n);
        }
    }
    std::sort(candidates.begin(), candidates.end());  // pieces' ends first, then tightest samples
    std::set<double> taken;
    for (const auto& [tol, x] : candidates) {
        if (tol > 0) {
            auto above = taken.lower_bound(x);
            if (above != taken.end() && *above - x < std::max(tol, q.tolX)) continue;
            if (above != taken.begin() && x - *std::prev(above) < std::max(tol, q.tolX)) continue;
        }
        taken.insert(x);
    }
    const std::vector<double> kept(taken.begin(), taken.end());
    return filledColumns(kept, 2 * q.L2 / options.segmentsAlong);
}

// Points of an exact piece where a polygon outline has corners: its ends, `splitX` where it
// falls inside, and for arcs `arcSegments` chords per quarter turn (even angles).
std::vector<double> polygonXs(const Branch& a, int arcSegments, double splitX, double tolX) {
    std::vector<double> xs{a.x0, a.x1};
    if (a.kind == Branch::Kind::Arc) {
        const int n = std::max(1, static_cast<int>(std::ceil(std::abs(a.a1 - a.a0) / (M_PI / 2) * arcSegments - 1e-9)));
        for (int k = 1; k < n; ++k) xs.push_back(a.c.x + a.r * std::cos(a.a0 + (a.a1 - a.a0) * k / n));
    }
    if (splitX > a.x0 + tolX && splitX < a.x1 - tolX) xs.push_back(splitX);
    return xs;
}

// An x-monotone run of exact quadrant pieces (quadrantPieces' indices, left to right) and the
// points of it where a polygon outline has corners.
struct PolygonChain {
    std::vector<size_t> pieces;
    std::vector<double> xs;
};

// The quadrant pieces of a polygon outline, one chain per run of the exact contour:
//   NoWindowPolygon: the outer contour (waist, corner) through every piece's polygonXs.
//   Polygon: three chains, the outer contour, the window's top (edge and upper lobe) and the
//     nose (nose and lower lobe), through their points at the middle, the pin line (xp), the
//     lobe's extreme (xw) and the end, plus arcSegments chords per quarter turn of the corner
//     beyond the window and of the lobe before the pin line. The nose chain's chord from
//     (xp, 0) to (xw, h - r) passes through the point where nose and lobe touch (the middle
//     of their centres), so the window's ends keep their shape with two points each.
std::vector<PolygonChain> polygonChains(const std::vector<Branch>& exact, const QuadrantPoints& q,
                                        const PlateMeshOptions& options) {
    if (options.outline == PlateOutlineKind::NoWindowPolygon) {
        PolygonChain outer{{0, 1}, {}};
        for (size_t i : outer.pieces) {
            const std::vector<double> xs = polygonXs(exact[i], options.arcSegments, q.xp, q.tolX);
            outer.xs.insert(outer.xs.end(), xs.begin(), xs.end());
        }
        return {outer};
    }
    PolygonChain outer{{0, 1}, {0, q.xp, q.xw, q.L2}};
    for (double x : polygonXs(exact[1], options.arcSegments, q.xp, q.tolX))
        if (x > q.xw) outer.xs.push_back(x);
    // Where the lobe begins before the pin line (semicircular window ends), its corners there.
    PolygonChain top{{2, 3}, {0, q.xp, q.xw}};
    for (double x : polygonXs(exact[3], options.arcSegments, q.xp, q.tolX))
        if (x < q.xp) top.xs.push_back(x);
    return {outer, top, {{5, 4}, {q.xp, q.xw}}};
}

// The exact chain at x (the first of its pieces that covers x).
void chainEval(const std::vector<Branch>& exact, const PolygonChain& chain, double x, double tolX, double& y,
               dvec2& n) {
    for (size_t i : chain.pieces) {
        const Branch& b = exact[i];
        if (b.x1 - b.x0 > tolX && x >= b.x0 - tolX && x <= b.x1 + tolX) return b.eval(x, y, n);
    }
    throw std::logic_error("makePlateMesh: a polygon corner off its chain");
}

// One chain as lines between its corners (sorted, one per tolX), heights and normals taken
// from the exact contour there (smooth walls).
std::vector<Branch> chainLines(const std::vector<Branch>& exact, const PolygonChain& chain, double tolX) {
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i : chain.pieces)
        if (exact[i].x1 - exact[i].x0 > tolX) lo = std::min(lo, exact[i].x0), hi = std::max(hi, exact[i].x1);
    std::vector<double> xs;
    for (double x : chain.xs)
        if (x >= lo - tolX && x <= hi + tolX) xs.push_back(std::clamp(x, lo, hi));
    std::sort(xs.begin(), xs.end());
    std::vector<double> kept;
    for (double x : xs)
        if (kept.empty() || x - kept.back() > tolX) kept.push_back(x);
    std::vector<Branch> lines;
    for (size_t k = 0; k + 1 < kept.size(); ++k) {
        Branch l;
        l.kind = Branch::Kind::Line;
        l.x0 = kept[k], l.x1 = kept[k + 1];
        chainEval(exact, chain, l.x0, tolX, l.ya, l.na);
        chainEval(exact, chain, l.x1, tolX, l.yb, l.nb);
        lines.push_back(l);
    }
    return lines;
}

// A polygon outline in the quadrant: every chain's lines. Each chain has a corner on the pin
// line where it crosses it, so that the level still has its column there (the kink into the
// rigid ends).
std::vector<Branch> polygonPieces(const std::vector<Branch>& exact, const QuadrantPoints& q,
                                  const PlateMeshOptions& options) {
    std::vector<Branch> lines;
    for (const PolygonChain& chain : polygonChains(exact, q, options)) {
        const std::vector<Branch> l = chainLines(exact, chain, q.tolX);
        lines.insert(lines.end(), l.begin(), l.end());
    }
    return lines;
}

// Columns of a polygon outline: its corners, mirrored, then even filling of wide gaps.
std::vector<double> polygonColumns(const std::vector<Branch>& lines, const QuadrantPoints& q,
                                   const PlateMeshOptions& options) {
    std::vector<double> xs;
    for (const Branch& l : lines)
        for (double x : {l.x0, l.x1}) xs.insert(xs.end(), {x, -x});
    std::sort(xs.begin(), xs.end());
    std::vector<double> kept;
    for (double x : xs)
        if (kept.empty() || x - kept.back() > q.tolX) kept.push_back(x);
    return filledColumns(kept, 2 * q.L2 / options.segmentsAlong);
}

// Largest distance of the exact pieces of every chain (sampled; arcs by angle) from that
// chain's lines.
double polygonError(const std::vector<Branch>& exact, const QuadrantPoints& q, const PlateMeshOptions& options) {
    double worst = 0;
    for (const PolygonChain& chain : polygonChains(exact, q, options)) {
        const std::vector<Branch> lines = chainLines(exact, chain, q.tolX);
        auto distance = [&](const dvec2& p) {
            double best = std::numeric_limits<double>::infinity();
            for (const Branch& l : lines) {
                const dvec2 a(l.x0, l.ya), ab = dvec2(l.x1, l.yb) - a;
                const double t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
                best = std::min(best, glm::length(p - (a + t * ab)));
            }
            return best;
        };
        for (size_t i : chain.pieces) {
            const Branch& b = exact[i];
            if (!(b.x1 - b.x0 > q.tolX)) continue;
            for (int k = 0; k <= 64; ++k) {
                dvec2 p;
                if (b.kind == Branch::Kind::Arc) {
                    const double angle = b.a0 + (b.a1 - b.a0) * k / 64;
                    p = b.c + b.r * dvec2(std::cos(angle), std::sin(angle));
                } else {
                    p.x = b.x0 + (b.x1 - b.x0) * k / 64;
                    p.y = b.y(p.x);
                }
                worst = std::max(worst, distance(p));
            }
        }
    }
    return worst;
}

// The columns and the contour points on every one, bottom to top.
struct ContourGrid {
    std::vector<double> X;
    std::vector<std::vector<double>> pts;
    double tolX = 0;

    bool covers(const Branch& b, double x) const { return b.lo() - tolX <= x && x <= b.hi() + tolX; }
    size_t find(size_t i, double y) const {
        const std::vector<double>& p = pts[i];
        size_t best = 0;
        for (size_t k = 1; k < p.size(); ++k)
            if (std::abs(p[k] - y) < std::abs(p[best] - y)) best = k;
        return best;
    }
};

ContourGrid contourGrid(std::vector<double> X, const std::vector<Branch>& branches, const QuadrantPoints& q) {
    ContourGrid g;
    g.X = std::move(X);
    g.tolX = q.tolX;
    g.pts.resize(g.X.size());
    for (size_t i = 0; i < g.X.size(); ++i) {
        std::vector<double> ys;
        for (const Branch& b : branches)
            if (g.covers(b, g.X[i])) ys.push_back(b.y(g.X[i]));
        std::sort(ys.begin(), ys.end());
        for (double y : ys)
            if (g.pts[i].empty() || y - g.pts[i].back() > q.tolY) g.pts[i].push_back(y);
    }
    return g;
}

// Front and back: per strip between two columns, each material interval is a convex
// trapezoid whose vertical sides may carry extra contour points (turning points of the other
// side); a zipper triangulates it, so neighbouring strips share every edge.
void addFrontAndBack(Builder& b, const ContourGrid& g, const std::vector<Branch>& branches, double t2) {
    const std::vector<double>& X = g.X;
    const auto& pts = g.pts;
    const size_t N = X.size();
    for (int face = 0; face < 2; ++face) {
        const double z = face == 0 ? t2 : -t2;
        const dvec3 normal(0, 0, face == 0 ? 1 : -1);
        std::vector<std::vector<int64_t>> ids(N);
        for (size_t i = 0; i < N; ++i) ids[i].assign(pts[i].size(), -1);
        auto id = [&](size_t i, size_t k) {
            if (ids[i][k] < 0) ids[i][k] = b.vertex({X[i], pts[i][k], z}, normal);
            return static_cast<uint32_t>(ids[i][k]);
        };
        for (size_t i = 0; i + 1 < N; ++i) {
            const double xa = X[i], xb = X[i + 1], xm = (xa + xb) / 2;
            std::vector<std::pair<double, const Branch*>> active;
            for (const Branch& br : branches)
                if (g.covers(br, xa) && g.covers(br, xb)) active.push_back({br.y(xm), &br});
            std::sort(active.begin(), active.end(),
                      [](const auto& p, const auto& q) { return p.first < q.first; });
            if (active.size() % 2 != 0) throw std::logic_error("makePlateMesh: open contour");
            for (size_t k = 0; k < active.size(); k += 2) {
                const Branch& lo = *active[k].second;
                const Branch& hi = *active[k + 1].second;
                size_t l = g.find(i, lo.y(xa)), lEnd = g.find(i, hi.y(xa));
                size_t rr = g.find(i + 1, lo.y(xb)), rEnd = g.find(i + 1, hi.y(xb));
                while (l < lEnd || rr < rEnd) {
                    const bool advanceLeft =
                        rr == rEnd || (l < lEnd && pts[i][l + 1] < pts[i + 1][rr + 1]);
                    if (advanceLeft) {
                        b.triangle(id(i, l), id(i + 1, rr), id(i, l + 1), normal);
                        ++l;
                    } else {
                        b.triangle(id(i, l), id(i + 1, rr), id(i + 1, rr + 1), normal);
                        ++rr;
                    }
                }
            }
        }
    }
}

// Walls: one strip of quads per piece, smooth normals from the contour. Where two pieces
// meet they are tangent, so they share the vertices. The flat ends at x = +-L2 close them.
void addWalls(Builder& b, const ContourGrid& g, const std::vector<Branch>& branches, double t2,
              const QuadrantPoints& q) {
    const std::vector<double>& X = g.X;
    const size_t N = X.size();
    std::vector<std::vector<int64_t>> wallIds(N);
    for (size_t i = 0; i < N; ++i) wallIds[i].assign(g.pts[i].size(), -1);
    auto wallVertex = [&](size_t i, size_t k, const dvec2& n) {  // top; bottom is top + 1
        int64_t& id = wallIds[i][k];
        if (id < 0 || glm::dot(dvec2(glm::vec2(b.mesh.normals[id])), n) < 1 - 1e-6) {
            id = b.vertex({X[i], g.pts[i][k], t2}, {n.x, n.y, 0});
            b.vertex({X[i], g.pts[i][k], -t2}, {n.x, n.y, 0});
        }
        return static_cast<uint32_t>(id);
    };
    for (const Branch& br : branches) {
        uint32_t prev = 0;
        dvec2 prevN(0);
        bool first = true;
        for (size_t i = 0; i < N; ++i) {
            if (!g.covers(br, X[i])) continue;
            double y;
            dvec2 n;
            br.eval(X[i], y, n);
            const uint32_t v = wallVertex(i, g.find(i, y), n);
            if (!first) b.quad(prev, v, v + 1, prev + 1, dvec3(prevN + n, 0));
            prev = v, prevN = n, first = false;
        }
    }
    if (q.yv > q.tolY)
        for (size_t i : {size_t(0), N - 1}) {
            const dvec2 n(X[i] > 0 ? 1 : -1, 0);
            const uint32_t v0 = wallVertex(i, g.find(i, -q.yv), n), v1 = wallVertex(i, g.find(i, q.yv), n);
            b.quad(v0, v1, v1 + 1, v0 + 1, {n, 0});
        }
}

}  // namespace

Mesh makePlateMesh(const PlateType& type, const PlateMeshOptions& options) {
    requireSegments(options.segmentsAlong, "PlateMeshOptions.segmentsAlong");
    requireSegments(options.arcSegments, "PlateMeshOptions.arcSegments");
    const PlateOutline o = plateOutline(type);
    const QuadrantPoints q = quadrantPoints(o);
    const std::vector<Branch> exact = quadrantPieces(o, q);
    const bool polygon = options.outline != PlateOutlineKind::Exact;
    const std::vector<Branch> quadrant = polygon ? polygonPieces(exact, q, options) : exact;
    const std::vector<Branch> branches = mirroredPieces(quadrant, q.tolX);
    const ContourGrid grid =
        contourGrid(polygon ? polygonColumns(quadrant, q, options) : columnsOf(quadrant, q, options), branches, q);

    Builder b;
    b.pitch = type.pitch;
    b.across = type.height;
    const double t2 = type.thickness / 2;
    addFrontAndBack(b, grid, branches, t2);
    addWalls(b, grid, branches, t2, q);
    return std::move(b.mesh);
}

double plateOutlineError(const PlateType& type, const PlateMeshOptions& options) {
    requireSegments(options.segmentsAlong, "PlateMeshOptions.segmentsAlong");
    requireSegments(options.arcSegments, "PlateMeshOptions.arcSegments");
    const PlateOutline o = plateOutline(type);
    const QuadrantPoints q = quadrantPoints(o);
    const std::vector<Branch> quadrant = quadrantPieces(o, q);
    if (options.outline != PlateOutlineKind::Exact) {
        const double e = polygonError(quadrant, q, options);
        return options.outline == PlateOutlineKind::Polygon ? e : std::max(e, type.windowHeight / 4);
    }
    const std::vector<double> X = columnsOf(quadrant, q, options);
    // Between two columns the mesh's contour is the straight chord of every piece that spans
    // them: the largest distance of the exact piece from its chord, sampled. One quadrant says
    // it all (the outline is mirrored).
    double worst = 0;
    for (const Branch& b : quadrant) {
        if (!(b.x1 - b.x0 > q.tolX)) continue;
        for (size_t i = 0; i + 1 < X.size(); ++i) {
            const double xa = X[i], xb = X[i + 1];
            if (xa < b.x0 - q.tolX || xb > b.x1 + q.tolX) continue;
            const dvec2 pa(xa, b.y(xa)), chord = dvec2(xb, b.y(xb)) - pa;
            const double len = glm::length(chord);
            if (!(len > 0)) continue;
            for (int k = 1; k < 16; ++k) {
                const double x = xa + (xb - xa) * k / 16;
                const dvec2 d = dvec2(x, b.y(x)) - pa;
                worst = std::max(worst, std::abs(d.x * chord.y - d.y * chord.x) / len);
            }
        }
    }
    return worst;
}

std::vector<PlateLevel> plateLevels(const PlateType& type, const PlateMeshOptions& finest) {
    std::vector<PlateLevel> levels;
    PlateMeshOptions o = finest;
    for (;;) {
        Mesh m = makePlateMesh(type, o);
        if (levels.empty() || m.vertexCount() < levels.back().mesh.vertexCount())  // else no coarser
            levels.push_back({o, std::move(m), plateOutlineError(type, o)});
        if (o.segmentsAlong == 1 && o.arcSegments == 1) break;
        // Both halved, the arcs no lower than 2 until the last level, {1, 1}: fewer columns
        // along with a finer outline measured worse pictures (the lighting of long triangles).
        o.arcSegments = o.segmentsAlong == 1 ? 1 : std::max(std::min(2, o.arcSegments), o.arcSegments / 2);
        o.segmentsAlong = std::max(1, o.segmentsAlong / 2);
    }
    // The whole outline as chords: the window kept with about half the exact floor's
    // vertices. A finer level whose outline strays no less is dropped: its only gain would be
    // columns a little narrower between the pins (for the default plate, the exact floor's
    // corner columns at +-(length/2 - cornerRadius)).
    for (int arcs : {2, 1}) {
        const PlateMeshOptions chords{1, arcs, PlateOutlineKind::Polygon};
        PlateLevel lv{chords, makePlateMesh(type, chords), plateOutlineError(type, chords)};
        while (levels.size() > 1 && levels.back().outlineError >= lv.outlineError &&
               levels.back().mesh.vertexCount() > lv.mesh.vertexCount())
            levels.pop_back();
        if (lv.mesh.vertexCount() < levels.back().mesh.vertexCount()) levels.push_back(std::move(lv));
    }
    // Plates a few pixels long, the window under a pixel: the outer contour alone, 9 columns.
    // Two chords per quarter turn: one more would not be chosen earlier (the window's quarter
    // height dominates the error either way), one fewer makes the corners chamfers.
    const PlateMeshOptions polygon{1, 2, PlateOutlineKind::NoWindowPolygon};
    Mesh m = makePlateMesh(type, polygon);
    if (m.vertexCount() < levels.back().mesh.vertexCount())
        levels.push_back({polygon, std::move(m), plateOutlineError(type, polygon)});
    return levels;
}

}  // namespace stripview
