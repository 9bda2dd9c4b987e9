// Property tests of the strip kinematics over many random states (tests/support).
#include <gtest/gtest.h>

#include <cmath>

#include "core/strip.hpp"
#include "support/random_states.hpp"

using namespace stripview;
using stripview::test::kAllOptions;
using stripview::test::StateGenerator;
using glm::dvec3;
using glm::dmat3;

namespace {

constexpr int kStates = 400;
constexpr int kPointsPerState = 24;

// Euler-Rodrigues (spec section 3), written here independently of the core.
dmat3 rotation(double psi, const dvec3& m) {
    const double c = std::cos(psi), s = std::sin(psi);
    dmat3 R;
    for (int col = 0; col < 3; ++col) {
        dvec3 v(0);
        v[col] = 1;
        R[col] = c * v + (1 - c) * glm::dot(m, v) * m + s * glm::cross(m, v);
    }
    return R;
}

// The paper's route to the chord frame: P(beta nu) P(alpha k), then the twist P(phi tau).
dmat3 paperRigidRotation(const dvec3& tau, double phi) {
    const double alpha = std::atan2(tau.y, tau.x), beta = -std::asin(tau.z);
    const dvec3 nu(-std::sin(alpha), std::cos(alpha), 0);
    return rotation(phi, tau) * rotation(beta, nu) * rotation(alpha, {0, 0, 1});
}

double maxAbs(const dmat3& m) {
    double r = 0;
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i) r = std::max(r, std::abs(m[c][i]));
    return r;
}

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

double angleDegrees(const dvec3& a, const dvec3& b) {
    return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

}  // namespace

TEST(Kinematics, RestStateMapsEveryPointToItself) {
    StateGenerator g(1);
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripFrame<double> f = prepareStrip(restState(l), l);
        for (const DeformOptions& o : kAllOptions)
            for (int k = 0; k < kPointsPerState; ++k) {
                const dvec3 r = g.point(l);
                const dvec3 n = g.unitVector();
                const DeformedVertex<double> v = deformVertex(f, l, r, n, o);
                ASSERT_LT(glm::length(v.position - r), 1e-14 * l);
                ASSERT_LT(glm::length(v.normal - n), 1e-14);
            }
    }
}

TEST(Kinematics, RigidMotionOfRestStateIsReproduced) {
    StateGenerator g(2);
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const dvec3 tau = g.chordDirection(), t(g.uniform(-5, 5), g.uniform(-5, 5), g.uniform(-1, 1));
        const double phi = g.uniform(-M_PI, M_PI);
        StripState s;
        s.A = t - 0.5 * l * tau;
        s.B = t + 0.5 * l * tau;
        s.phi0 = s.phi1 = phi;
        const dmat3 Rot = paperRigidRotation(tau, phi);
        const StripFrame<double> f = prepareStrip(s, l);
        for (const DeformOptions& o : kAllOptions)
            for (int k = 0; k < kPointsPerState; ++k) {
                const dvec3 r = g.point(l), n = g.unitVector();
                const DeformedVertex<double> v = deformVertex(f, l, r, n, o);
                ASSERT_LT(glm::length(v.position - (t + Rot * r)), 1e-12 * l);
                ASSERT_LT(glm::length(v.normal - Rot * n), 1e-12);
            }
    }
}

TEST(Kinematics, CrossSectionRotationIsOrthonormal) {
    StateGenerator g(3);
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripFrame<double> f = prepareStrip(g.state(l), l);
        for (KinematicsMode mode : {KinematicsMode::Exact, KinematicsMode::Simplified})
            for (int k = 0; k < 16; ++k) {
                const dmat3 P = crossSection(f, g.uniform(-0.3, 1.3), mode).P;
                ASSERT_LT(maxAbs(glm::transpose(P) * P - dmat3(1.0)), 1e-13);
                ASSERT_NEAR(glm::determinant(P), 1.0, 1e-13);
            }
    }
}

TEST(Kinematics, PositionAndRotationContinuousAtBothPins) {
    StateGenerator g(4);
    const double eps = 1e-9;
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripFrame<double> f = prepareStrip(g.state(l), l);
        for (const DeformOptions& o : kAllOptions)
            for (double pin : {0.0, 1.0}) {
                const double y = g.uniform(-0.25, 0.25) * l, z = g.uniform(-0.05, 0.05) * l;
                const dvec3 below(l * (pin - eps - 0.5), y, z), above(l * (pin + eps - 0.5), y, z);
                const dvec3 Rb = deformPosition(f, l, below, o), Ra = deformPosition(f, l, above, o);
                ASSERT_LT(glm::length(Ra - Rb), 10 * eps * l);
                const dmat3 Fb = deformationGradient(f, l, below, o);
                const dmat3 Fa = deformationGradient(f, l, above, o);
                // The section rotation (columns j, k of F) is continuous; dR/dx is too, since
                // the ends continue along T(pc) and the middle has dR/dx -> L/l ... see below.
                ASSERT_LT(glm::length(Fa[1] - Fb[1]) + glm::length(Fa[2] - Fb[2]), 1e-6);
            }
    }
}

TEST(Kinematics, CrossSectionPerpendicularToFiniteDifferenceTangent) {
    StateGenerator g(5);
    const double h = 1e-6;
    double worst = 0;
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripFrame<double> f = prepareStrip(g.state(l), l);
        for (int k = 0; k < 16; ++k) {
            const double p = g.uniform(0, 1);
            const CrossSection<double> c = crossSection(f, p, KinematicsMode::Exact);
            const dvec3 T = glm::normalize(crossSection(f, p + h, KinematicsMode::Exact).R0 -
                                           crossSection(f, p - h, KinematicsMode::Exact).R0);
            worst = std::max({worst, std::abs(glm::dot(c.P[1], T)), std::abs(glm::dot(c.P[2], T))});
            ASSERT_LT(glm::length(c.P[0] - T), 1e-7);
        }
    }
    EXPECT_LT(worst, 1e-7);
}

TEST(Kinematics, SimplifiedModeIsNotPerpendicularUnderTwistAndBending) {
    // The converse of the test above: dropping c_nu must be visible, or the mode is a no-op.
    StripState s = restState(1.0);
    s.phi1 = 0.6;
    s.du0 = 0.4;
    s.du1 = -0.3;
    const StripFrame<double> f = prepareStrip(s, 1.0);
    const double p = 0.3, h = 1e-6;
    const dvec3 T = glm::normalize(crossSection(f, p + h, KinematicsMode::Simplified).R0 -
                                   crossSection(f, p - h, KinematicsMode::Simplified).R0);
    EXPECT_GT(std::abs(glm::dot(crossSection(f, p, KinematicsMode::Simplified).P[1], T)), 1e-3);
}

TEST(Kinematics, EndSlopesAreTheGivenOnes) {
    StateGenerator g(6);
    const double h = 1e-6;
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripState s = g.state(l);
        const StripFrame<double> f = prepareStrip(s, l);
        for (double pin : {0.0, 1.0}) {
            // R0' = tau + u' n_f - u phi' nu_f and u(pin) = 0, so u' = (R0' . n_f) / (R0' . tau).
            const dvec3 dR = crossSection(f, pin + h, KinematicsMode::Exact).R0 -
                             crossSection(f, pin - h, KinematicsMode::Exact).R0;
            const double phi = pin == 0 ? f.phi0 : f.phi0 + f.dphi;
            const dvec3 nf = std::cos(phi) * f.chord.n - std::sin(phi) * f.chord.nu;
            const double slope = glm::dot(dR, nf) / glm::dot(dR, f.chord.tau);
            ASSERT_NEAR(slope, pin == 0 ? s.du0 : s.du1, 1e-7) << "state " << i << " pin " << pin;
        }
    }
}

TEST(Kinematics, SimplifiedEqualsExactWithoutTwistRateOrDeflection) {
    StateGenerator g(7);
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        StripState s = g.state(l);
        if (i % 2) s.phi1 = s.phi0;   // no twist rate
        else s.du0 = s.du1 = 0;       // no deflection
        const StripFrame<double> f = prepareStrip(s, l);
        for (bool rigid : {true, false})
            for (int k = 0; k < kPointsPerState; ++k) {
                const dvec3 r = g.point(l), n = g.unitVector();
                const DeformOptions ex{KinematicsMode::Exact, rigid, NormalMode::Exact};
                const DeformOptions si{KinematicsMode::Simplified, rigid, NormalMode::Exact};
                const DeformedVertex<double> a = deformVertex(f, l, r, n, ex), b = deformVertex(f, l, r, n, si);
                ASSERT_LT(glm::length(a.position - b.position), 1e-14 * (10 + l));
                ASSERT_LT(glm::length(a.normal - b.normal), 1e-12);
            }
    }
}

TEST(Zoom, OneIsTheIdentityAndContinuousAroundIt) {
    StateGenerator g(8);
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripState s = g.state(l);
        const StripState z = zoomState(s, l, 1.0);
        ASSERT_EQ(z.A, s.A);
        ASSERT_EQ(z.B, s.B);
        ASSERT_EQ(z.phi0, s.phi0);
        ASSERT_EQ(z.du1, s.du1);
        const StripFrame<double> f1 = prepareStrip(s, l, 1.0), fn = prepareStrip(s, l, 1.0 + 1e-9);
        const dvec3 r = g.point(l);
        ASSERT_LT(glm::length(deformPosition(f1, l, r, {}) - deformPosition(fn, l, r, {})), 1e-7 * l);
    }
}

TEST(Zoom, ScalesTheDeformationAndKeepsTheRigidPart) {
    StateGenerator g(9);
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length(), K = g.uniform(0.5, 200);
        const StripState s = g.state(l);
        const StripState z = zoomState(s, l, K);
        const double L = glm::length(s.B - s.A), LK = glm::length(z.B - z.A);
        if (l + K * (L - l) <= 0) continue;  // clamped; see DegenerateInputsGiveFiniteOutput
        ASSERT_NEAR(LK - l, K * (L - l), 1e-9 * (1 + K));
        ASSERT_LT(glm::length((z.A + z.B) - (s.A + s.B)), 1e-12 * 20);
        ASSERT_LT(glm::length(glm::normalize(z.B - z.A) - glm::normalize(s.B - s.A)), 1e-12);
        ASSERT_NEAR(z.phi1 - z.phi0, K * (s.phi1 - s.phi0), 1e-12 * K);
        ASSERT_NEAR(z.phi0 + z.phi1, s.phi0 + s.phi1, 1e-12);
        ASSERT_NEAR(z.du0, K * s.du0, 1e-12 * K);
        ASSERT_NEAR(z.du1, K * s.du1, 1e-12 * K);
    }
}

TEST(Zoom, ZeroGivesTheRigidlyPlacedRestShape) {
    StateGenerator g(10);
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripState s = g.state(l);
        const dvec3 M = (s.A + s.B) / 2.0, tau = glm::normalize(s.B - s.A);
        const dmat3 Rot = paperRigidRotation(tau, (s.phi0 + s.phi1) / 2);
        const StripFrame<double> f = prepareStrip(s, l, 0.0);
        for (const DeformOptions& o : kAllOptions)
            for (int k = 0; k < kPointsPerState; ++k) {
                const dvec3 r = g.point(l), n = g.unitVector();
                const DeformedVertex<double> v = deformVertex(f, l, r, n, o);
                ASSERT_LT(glm::length(v.position - (M + Rot * r)), 1e-12 * 10);
                ASSERT_LT(glm::length(v.normal - Rot * n), 1e-12);
            }
    }
}

TEST(RigidEnds, KeepEveryDistanceBetweenTheirPoints) {
    StateGenerator g(11);
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripFrame<double> f = prepareStrip(g.state(l), l, g.uniform(1, 100));
        const DeformOptions o{g.uniform(0, 1) < 0.5 ? KinematicsMode::Exact : KinematicsMode::Simplified,
                              true, NormalMode::Exact};
        for (double side : {-1.0, 1.0})
            for (int k = 0; k < 8; ++k) {
                auto endPoint = [&] {
                    const double p = side < 0 ? g.uniform(-0.3, 0) : g.uniform(1, 1.3);
                    return dvec3(l * (p - 0.5), g.uniform(-0.25, 0.25) * l, g.uniform(-0.05, 0.05) * l);
                };
                const dvec3 a = endPoint(), b = endPoint();
                const double d0 = glm::length(a - b);
                const double d1 = glm::length(deformPosition(f, l, a, o) - deformPosition(f, l, b, o));
                ASSERT_NEAR(d1, d0, 1e-12 * (1 + 20));
            }
    }
}

TEST(RigidEnds, OffMakesTheEndsFollowTheCubic) {
    StripState s = restState(1.0);
    s.du0 = 0.3;
    s.du1 = 0.3;
    const StripFrame<double> f = prepareStrip(s, 1.0);
    const dvec3 r(-0.8, 0.1, 0), q(-0.7, 0.1, 0);
    const DeformOptions on{}, off{KinematicsMode::Exact, false, NormalMode::Exact};
    const double dOn = glm::length(deformPosition(f, 1.0, r, on) - deformPosition(f, 1.0, q, on));
    const double dOff = glm::length(deformPosition(f, 1.0, r, off) - deformPosition(f, 1.0, q, off));
    EXPECT_NEAR(dOn, 0.1, 1e-12);
    EXPECT_GT(std::abs(dOff - 0.1), 1e-4);
}

TEST(Normals, DeformationGradientMatchesFiniteDifferences) {
    StateGenerator g(12);
    const double h = 1e-6;
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripFrame<double> f = prepareStrip(g.state(l), l, g.uniform(1, 5));
        for (const DeformOptions& o : kAllOptions)
            for (int k = 0; k < 8; ++k) {
                const dvec3 r = k % 2 ? g.middlePoint(l) : g.endPoint(l);
                const dmat3 F = deformationGradient(f, l, r, o);
                for (int c = 0; c < 3; ++c) {
                    dvec3 e(0);
                    e[c] = h * l;
                    const dvec3 fd = (deformPosition(f, l, r + e, o) - deformPosition(f, l, r - e, o)) / (2 * h * l);
                    ASSERT_LT(glm::length(fd - F[c]), 1e-6) << "column " << c << " state " << i;
                }
            }
    }
}

TEST(Normals, ExactNormalsAgreeWithAFinelyTessellatedSurface) {
    // A box face of the strip tessellated with spacing h; the normal of each small deformed
    // triangle pair (cross product of its edges) against the exact normal at its centre.
    StateGenerator g(13);
    const double h = 1e-4;
    double worst = 0;
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        const StripFrame<double> f = prepareStrip(g.state(l), l, g.uniform(1, 3));
        const DeformOptions o{g.uniform(0, 1) < 0.5 ? KinematicsMode::Exact : KinematicsMode::Simplified,
                              g.uniform(0, 1) < 0.5, NormalMode::Exact};
        for (int k = 0; k < 12; ++k) {
            const dvec3 r = g.point(l);
            // Faces: z = const (normal k) with edges along x, y; y = const (normal j) with z, x.
            const bool top = k % 2 == 0;
            const dvec3 e1 = top ? dvec3(h * l, 0, 0) : dvec3(0, 0, h * l);
            const dvec3 e2 = top ? dvec3(0, h * l, 0) : dvec3(h * l, 0, 0);
            const dvec3 n = glm::normalize(glm::cross(e1, e2));
            const dvec3 a = deformPosition(f, l, r - 0.5 * e1 - 0.5 * e2, o);
            const dvec3 b = deformPosition(f, l, r + 0.5 * e1 - 0.5 * e2, o);
            const dvec3 c = deformPosition(f, l, r + 0.5 * e1 + 0.5 * e2, o);
            const dvec3 d = deformPosition(f, l, r - 0.5 * e1 + 0.5 * e2, o);
            const dvec3 facet = glm::cross(c - a, d - b);  // quad normal (diagonals)
            const double angle = angleDegrees(deformVertex(f, l, r, n, o).normal, facet);
            worst = std::max(worst, angle);
            ASSERT_LT(angle, 0.5) << "state " << i;
        }
    }
    std::printf("exact normal vs tessellated surface: worst %.3g degree\n", worst);
}

TEST(Normals, RotatedNormalIsOffUnderTwistExactOneIsNot) {
    // Why the exact mode exists: the paper's P n leans by the shear of a twisted face.
    StripState s = restState(1.0);
    s.phi1 = 0.8;
    const StripFrame<double> f = prepareStrip(s, 1.0);
    // Top face (normal k) away from the axis: twist shears it by atan(y phi') = 11 degrees.
    const dvec3 r(0.1, 0.25, 0.0), n(0, 0, 1);
    const DeformOptions ex{}, rot{KinematicsMode::Exact, true, NormalMode::Rotated};
    const dvec3 e1(1e-5, 0, 0), e2(0, 1e-5, 0);
    const dvec3 facet = glm::cross(deformPosition(f, 1.0, r + e1, ex) - deformPosition(f, 1.0, r - e1, ex),
                                   deformPosition(f, 1.0, r + e2, ex) - deformPosition(f, 1.0, r - e2, ex));
    EXPECT_LT(angleDegrees(deformVertex(f, 1.0, r, n, ex).normal, facet), 0.01);
    EXPECT_GT(angleDegrees(deformVertex(f, 1.0, r, n, rot).normal, facet), 5.0);
}

TEST(Degenerate, InputsGiveFiniteOutput) {
    StateGenerator g(14);
    const double l = 1.0;
    std::vector<StripState> states;
    StripState zeroLength = restState(l);
    zeroLength.B = zeroLength.A;
    zeroLength.phi1 = 0.5;
    zeroLength.du0 = 0.2;
    states.push_back(zeroLength);
    StripState vertical = restState(l);
    vertical.A = {0, 0, -0.5};
    vertical.B = {0, 0, 0.5};
    vertical.phi1 = 0.3;
    vertical.du1 = 0.1;
    states.push_back(vertical);
    StripState compressed = restState(l);
    compressed.B.x = -0.4;  // L = 0.1: any zoom > 1.11 would invert the chord
    states.push_back(compressed);
    for (int i = 0; i < 20; ++i) states.push_back(g.state(l));
    for (const StripState& s : states)
        for (double K : {0.0, 1.0, 1e3, 1e12, 1e300})
            for (const DeformOptions& o : kAllOptions) {
                const StripFrame<double> f = prepareStrip(s, l, K);
                const StripFrame<float> ff = toFloat(f);
                for (int k = 0; k < 8; ++k) {
                    const dvec3 r = g.point(l), n = g.unitVector();
                    const DeformedVertex<double> v = deformVertex(f, l, r, n, o);
                    ASSERT_TRUE(finite(v.position) && finite(v.normal) && std::isfinite(v.field)) << K;
                    ASSERT_NEAR(glm::length(v.normal), 1.0, 1e-9);
                    if (K <= 1e3) {  // float has no room for a 1e12 chord; double does
                        const DeformedVertex<float> w = deformVertex(ff, 1.0f, glm::vec3(r), glm::vec3(n), o);
                        ASSERT_TRUE(std::isfinite(w.position.x + w.position.y + w.position.z + w.normal.x +
                                                  w.normal.y + w.normal.z));
                    }
                }
            }
}

TEST(Degenerate, ChordFrameFallbacks) {
    const ChordFrame<double> zero = chordFrame({1, 2, 3}, {1, 2, 3});
    EXPECT_EQ(zero.L, 0.0);
    EXPECT_EQ(zero.tau, dvec3(1, 0, 0));
    const ChordFrame<double> up = chordFrame({0, 0, 0}, {0, 0, 2});
    EXPECT_EQ(up.nu, dvec3(0, 1, 0));
    EXPECT_NEAR(glm::dot(up.n, up.tau), 0.0, 1e-15);
    EXPECT_NEAR(glm::determinant(dmat3(up.tau, up.nu, up.n)), 1.0, 1e-15);
}

TEST(Degenerate, NonFiniteStateIsInvalid) {
    StripState s = restState(1.0);
    EXPECT_TRUE(isFinite(s));
    for (double bad : {NAN, INFINITY, -INFINITY}) {
        StripState t = s;
        t.A.y = bad;
        EXPECT_FALSE(isFinite(t));
        t = s;
        t.g1 = bad;
        EXPECT_FALSE(isFinite(t));
    }
}

TEST(Precision, FloatDriftFromDoubleIsBelowTheParityBudget) {
    // The shader evaluates in float. Strips are placed near the origin of the object frame
    // (the renderer sends plate-local chords), so the drift is relative to the strip length.
    // States: simulation-sized (strain ~1e-3) at zooms up to 100, or zoomed-sized at zoom 1.
    StateGenerator g(15);
    double worstPos = 0, worstNormal = 0;
    for (int i = 0; i < kStates; ++i) {
        const double l = g.length();
        StripState s = g.state(l);
        const double zoom = std::abs(s.du0) + std::abs(s.du1) < 2e-3 ? g.uniform(1, 100) : 1.0;
        const dvec3 M = (s.A + s.B) / 2.0;
        s.A -= M;
        s.B -= M;
        const StripFrame<double> f = prepareStrip(s, l, zoom);
        const StripFrame<float> ff = toFloat(f);
        for (const DeformOptions& o : kAllOptions)
            for (int k = 0; k < 8; ++k) {
                const dvec3 r = g.point(l), n = g.unitVector();
                const DeformedVertex<double> d = deformVertex(f, l, r, n, o);
                const DeformedVertex<float> v = deformVertex(ff, float(l), glm::vec3(r), glm::vec3(n), o);
                worstPos = std::max(worstPos, glm::length(dvec3(v.position) - d.position) / l);
                worstNormal = std::max(worstNormal, glm::length(dvec3(v.normal) - d.normal));
            }
    }
    std::printf("float vs double: worst position error %.3g of l, normal %.3g\n", worstPos, worstNormal);
    RecordProperty("float_position_drift", std::to_string(worstPos));
    EXPECT_LT(worstPos, 1e-5);
    EXPECT_LT(worstNormal, 1e-4);
}
