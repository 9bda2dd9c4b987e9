#include "core/strip.hpp"

#include <algorithm>
#include <iterator>
#include <cmath>
#include <limits>

namespace stripview {

namespace {

// Zoom factors beyond this change nothing visible (a 1e-4 strain is already 100 l) and
// would overflow the chord length; larger factors are clamped to it.
constexpr double kMaxZoom = 1e6;
// Zoomed slopes beyond this are a right angle to within 1e-6 rad; clamping keeps
// 1 + c_n^2 finite in float (the shader) for any zoom.
constexpr double kMaxSlope = 1e6;

template <class T>
using Vec3 = glm::vec<3, T>;

template <class T>
struct Evaluation {
    Vec3<T> R;     // deformed position
    Vec3<T> dRdp;  // derivative along p at fixed (y, z); only where the middle formula holds
    glm::mat<3, 3, T> P;
    T field;
    bool inRigidEnd;
};

// Spec section 12, steps 1-6, plus dR/dp for the deformation gradient (section 11).
// The bending rotation Q (section 6) is the minimal rotation taking i to
// t = (1, c_nu, c_n)/s, s = sqrt(1 + c_nu^2 + c_n^2); in closed form (no trigonometry):
//   Q = [[1/s, -a/s, -b/s], [a/s, 1 - a^2 k, -a b k], [b/s, -a b k, 1 - b^2 k]],
//   a = c_nu, b = c_n, k = 1/(s (s + 1)),
// with 1 - a^2 k written as (1 + b^2 + s) k (no cancellation in float for steep slopes).
template <class T>
Evaluation<T> evaluate(const StripFrame<T>& f, T l, const Vec3<T>& r, const DeformOptions& o,
                       bool wantDerivative) {
    // Clamping x (not p) keeps the rest state exact: in the middle d.x is exactly 0 and
    // xc * (L / l) is exactly x when L == l.
    const T xc = o.rigidEnds ? std::clamp(r.x, -l / T(2), l / T(2)) : r.x;
    const T pc = axialCoordinate(xc, l);
    const Vec3<T> d(r.x - xc, r.y, r.z);

    const T phi = f.phi0 + pc * f.dphi;
    const T cphi = std::cos(phi), sphi = std::sin(phi);
    const Vec3<T>& tau = f.chord.tau;
    const Vec3<T> nuf = cphi * f.chord.nu + sphi * f.chord.n;
    const Vec3<T> nf = cphi * f.chord.n - sphi * f.chord.nu;

    const T p2 = pc * pc, p3 = p2 * pc;
    const T H0 = T(1) - T(3) * p2 + T(2) * p3;
    const T H1 = pc - T(2) * p2 + p3;
    const T H2 = T(3) * p2 - T(2) * p3;
    const T H3 = p3 - p2;
    const T dH1 = T(1) - T(4) * pc + T(3) * p2;
    const T dH3 = T(3) * p2 - T(2) * pc;

    const T L = f.chord.L;
    const T h = f.du0 * H1 + f.du1 * H3;  // u / L
    const T u = L * h;
    const T b = f.du0 * dH1 + f.du1 * dH3;  // c_n = u'
    const bool exact = o.mode == KinematicsMode::Exact;
    // c_nu = -u phi' = -(u / L) (phi1 - phi0): no division by L, so L = 0 stays finite.
    const T a = exact ? -h * f.dphi : T(0);

    const T s = std::sqrt(T(1) + a * a + b * b);
    const T k = T(1) / (s * (s + T(1)));
    const T m = a * d.y + b * d.z;
    const Vec3<T> q((d.x - m) / s, a * d.x / s + d.y - a * k * m, b * d.x / s + d.z - b * k * m);

    Evaluation<T> e;
    e.R = f.M + (xc * (L / l) + q.x) * tau + (u + q.z) * nf + q.y * nuf;
    const glm::mat<3, 3, T> P1(tau, nuf, nf);
    const glm::mat<3, 3, T> Q(Vec3<T>(T(1) / s, a / s, b / s),
                              Vec3<T>(-a / s, (T(1) + b * b + s) * k, -a * b * k),
                              Vec3<T>(-b / s, -a * b * k, (T(1) + a * a + s) * k));
    e.P = P1 * Q;
    e.field = f.f0 * H0 + f.g0 * H1 + f.f1 * H2 + f.g1 * H3;
    e.inRigidEnd = xc != r.x;
    e.dRdp = Vec3<T>(0);

    if (wantDerivative && !e.inRigidEnd) {
        // Here d.x = 0, so q = (-m/s, y - a k m, z - b k m).
        const T ddH1 = T(6) * pc - T(4);
        const T ddH3 = T(6) * pc - T(2);
        const T da = exact ? -b * f.dphi : T(0);
        const T db = f.du0 * ddH1 + f.du1 * ddH3;
        const T ds = (a * da + b * db) / s;
        const T dk = -k * k * (T(2) * s + T(1)) * ds;
        const T dm = da * d.y + db * d.z;
        const Vec3<T> dq(-dm / s + m * ds / (s * s), -(da * k * m + a * dk * m + a * k * dm),
                         -(db * k * m + b * dk * m + b * k * dm));
        // d/dp of A + p L tau + u n_f + P1 q, with n_f' = -dphi nu_f and nu_f' = dphi n_f.
        e.dRdp = (L + dq.x) * tau + (L * b + dq.z + f.dphi * q.y) * nf +
                 (dq.y - u * f.dphi - f.dphi * q.z) * nuf;
    }
    return e;
}

template <class T>
Vec3<T> safeNormalize(const Vec3<T>& v, const Vec3<T>& fallback) {
    const T len = glm::length(v);
    return (len > T(0) && std::isfinite(len)) ? v / len : fallback;
}

template <class T>
glm::mat<3, 3, T> gradientFrom(const Evaluation<T>& e, T l) {
    const Vec3<T> dRdx = e.inRigidEnd ? e.P[0] : e.dRdp / l;
    return glm::mat<3, 3, T>(dRdx, e.P[1], e.P[2]);
}

}  // namespace

StripState restState(double l) {
    StripState s;
    s.A = {-l / 2, 0, 0};
    s.B = {l / 2, 0, 0};
    return s;
}

bool isFinite(const StripState& s) {
    const double v[] = {s.A.x, s.A.y, s.A.z, s.B.x, s.B.y, s.B.z, s.phi0, s.phi1,
                        s.du0, s.du1, s.f0,  s.g0,  s.f1,  s.g1};
    return std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); });
}

ChordFrame<double> chordFrame(const glm::dvec3& A, const glm::dvec3& B) {
    ChordFrame<double> c;
    c.L = glm::length(B - A);
    c.tau = c.L > 0 && std::isfinite(c.L) ? (B - A) / c.L : glm::dvec3(1, 0, 0);
    // sqrt, not std::hypot: tau is a unit vector, so x^2 + y^2 neither overflows nor
    // underflows where it matters (planar > 1e-12), and hypot costs several times more.
    const double planar = std::sqrt(c.tau.x * c.tau.x + c.tau.y * c.tau.y);
    if (planar > 1e-12) {
        const glm::dvec3 tperp(c.tau.x / planar, c.tau.y / planar, 0);
        c.nu = glm::dvec3(-tperp.y, tperp.x, 0);  // k x tperp
    } else {
        c.nu = glm::dvec3(0, 1, 0);  // tau parallel to k: the projection is undefined
    }
    c.n = glm::cross(c.tau, c.nu);
    return c;
}

namespace {

// zoomState with the chord frame of s already at hand (prepareStrip needs it too).
StripState zoomWithChord(const StripState& s, double l, double zoom, const ChordFrame<double>& c) {
    if (zoom == 1.0) return s;  // exactly the identity, not l + (L - l) rounded
    zoom = std::min(zoom, kMaxZoom);
    const glm::dvec3 M = (s.A + s.B) * 0.5;
    const double LK = std::max(0.0, l + zoom * (c.L - l));
    StripState z = s;
    z.A = M - (LK / 2) * c.tau;
    z.B = M + (LK / 2) * c.tau;
    const double phim = (s.phi0 + s.phi1) / 2;
    z.phi0 = phim + zoom * (s.phi0 - phim);
    z.phi1 = phim + zoom * (s.phi1 - phim);
    z.du0 = std::clamp(zoom * s.du0, -kMaxSlope, kMaxSlope);
    z.du1 = std::clamp(zoom * s.du1, -kMaxSlope, kMaxSlope);
    return z;
}

}  // namespace

StripState zoomState(const StripState& s, double l, double zoom) {
    if (zoom == 1.0) return s;
    return zoomWithChord(s, l, zoom, chordFrame(s.A, s.B));
}

namespace {
thread_local unsigned long long preparedOnThisThread = 0;
}  // namespace

unsigned long long prepareStripCalls() { return preparedOnThisThread; }

StripFrame<double> prepareStrip(const StripState& s, double l, double zoom) {
    ++preparedOnThisThread;
    // The direction comes from the unzoomed chord, so a zoom that shrinks L_K to 0 keeps it.
    const ChordFrame<double> c = chordFrame(s.A, s.B);
    const StripState z = zoomWithChord(s, l, zoom, c);
    StripFrame<double> f;
    // Zoom keeps the midpoint and the direction and sets the length to L_K: take them as
    // they are rather than back from z.A, z.B (rounded, and a square root more).
    f.M = (s.A + s.B) * 0.5;
    f.chord = c;
    if (zoom != 1.0) f.chord.L = std::max(0.0, l + std::min(zoom, kMaxZoom) * (c.L - l));
    // Keep the angle small: float sin/cos lose accuracy far from 0 (platform notes, Trig).
    // remainder(x, 2 pi) is x itself for |x| <= pi (the usual case) and costs ~20 ns.
    f.phi0 = std::abs(z.phi0) <= M_PI ? z.phi0 : std::remainder(z.phi0, 2 * M_PI);
    f.dphi = z.phi1 - z.phi0;
    f.du0 = z.du0;
    f.du1 = z.du1;
    f.f0 = z.f0;
    f.g0 = z.g0;
    f.f1 = z.f1;
    f.g1 = z.g1;
    return f;
}

StripFrame<float> toFloat(const StripFrame<double>& f) {
    StripFrame<float> g;
    g.M = glm::vec3(f.M);
    g.chord = {float(f.chord.L), glm::vec3(f.chord.tau), glm::vec3(f.chord.nu),
               glm::vec3(f.chord.n)};
    g.phi0 = float(f.phi0);
    g.dphi = float(f.dphi);
    g.du0 = float(f.du0);
    g.du1 = float(f.du1);
    g.f0 = float(f.f0);
    g.g0 = float(f.g0);
    g.f1 = float(f.f1);
    g.g1 = float(f.g1);
    return g;
}

template <class T>
CrossSection<T> crossSection(const StripFrame<T>& f, T p, KinematicsMode mode) {
    // The axis point at p is the image of (x(p), 0, 0); l cancels, take l = 1.
    DeformOptions o;
    o.mode = mode;
    o.rigidEnds = false;
    const Evaluation<T> e = evaluate(f, T(1), Vec3<T>(p - T(0.5), 0, 0), o, false);
    return {e.R, e.P, e.field};
}

template <class T>
Vec3<T> deformPosition(const StripFrame<T>& f, T l, const Vec3<T>& r, const DeformOptions& o) {
    return evaluate(f, l, r, o, false).R;
}

template <class T>
glm::mat<3, 3, T> deformationGradient(const StripFrame<T>& f, T l, const Vec3<T>& r,
                                      const DeformOptions& o) {
    return gradientFrom(evaluate(f, l, r, o, true), l);
}

template <class T>
DeformedVertex<T> deformVertex(const StripFrame<T>& f, T l, const Vec3<T>& r, const Vec3<T>& n,
                               const DeformOptions& o) {
    const bool exactNormal = o.normal == NormalMode::Exact;
    const Evaluation<T> e = evaluate(f, l, r, o, exactNormal);
    const Vec3<T> rotated = safeNormalize(e.P * n, n);
    Vec3<T> normal = rotated;
    if (exactNormal) {
        // cofactor(F) n = n.x (F1 x F2... ): columns c1, c2, c3 give
        // det(F) F^-T n = n.x (c2 x c3) + n.y (c3 x c1) + n.z (c1 x c2).
        const glm::mat<3, 3, T> F = gradientFrom(e, l);
        const Vec3<T> cof = n.x * glm::cross(F[1], F[2]) + n.y * glm::cross(F[2], F[0]) +
                            n.z * glm::cross(F[0], F[1]);
        normal = safeNormalize(cof, rotated);
    }
    return {e.R, normal, e.field};
}

#define STRIPVIEW_INSTANTIATE(T)                                                              \
    template CrossSection<T> crossSection(const StripFrame<T>&, T, KinematicsMode);           \
    template Vec3<T> deformPosition(const StripFrame<T>&, T, const Vec3<T>&,                  \
                                    const DeformOptions&);                                    \
    template glm::mat<3, 3, T> deformationGradient(const StripFrame<T>&, T, const Vec3<T>&,   \
                                                   const DeformOptions&);                     \
    template DeformedVertex<T> deformVertex(const StripFrame<T>&, T, const Vec3<T>&,          \
                                            const Vec3<T>&, const DeformOptions&);
STRIPVIEW_INSTANTIATE(float)
STRIPVIEW_INSTANTIATE(double)
#undef STRIPVIEW_INSTANTIATE

}  // namespace stripview
