// Random strip states for property tests: a rigid placement of the chord anywhere, plus
// extension, twist and bending of magnitudes from "simulation" (1e-4) up to "zoomed"
// (tens of percent), so that the exaggerated regime the renderer exists for is covered.
#pragma once

#include <random>

#include "core/strip.hpp"

namespace stripview::test {

struct StateGenerator {
    std::mt19937_64 rng;
    explicit StateGenerator(uint64_t seed) : rng(seed) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    glm::dvec3 unitVector() {
        for (;;) {
            glm::dvec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            const double n = glm::length(v);
            if (n > 0.1 && n <= 1) return v / n;
        }
    }
    // Mostly in-plane directions (a chain lies close to OXY), sometimes any direction.
    glm::dvec3 chordDirection() {
        if (uniform(0, 1) < 0.2) return unitVector();
        const double a = uniform(-M_PI, M_PI), tilt = uniform(-0.3, 0.3);
        return glm::normalize(glm::dvec3(std::cos(a), std::sin(a), tilt));
    }
    double length() { return uniform(0.5, 3.0); }

    StripState state(double l) {
        const double scale = uniform(0, 1) < 0.5 ? 1e-3 : 0.3;  // small or zoomed-sized
        const glm::dvec3 tau = chordDirection();
        const glm::dvec3 M(uniform(-5, 5), uniform(-5, 5), uniform(-1, 1));
        const double L = l * (1 + uniform(-0.3, 0.3) * scale);
        StripState s;
        s.A = M - 0.5 * L * tau;
        s.B = M + 0.5 * L * tau;
        const double phim = uniform(-M_PI, M_PI);
        s.phi0 = phim + uniform(-1, 1) * scale;
        s.phi1 = phim + uniform(-1, 1) * scale;
        s.du0 = uniform(-1, 1) * scale;
        s.du1 = uniform(-1, 1) * scale;
        s.f0 = uniform(-2, 2);
        s.g0 = uniform(-2, 2);
        s.f1 = uniform(-2, 2);
        s.g1 = uniform(-2, 2);
        return s;
    }

    // A point of a plate-like body: in the middle part or in either end (p in [-0.3, 1.3]).
    glm::dvec3 point(double l) {
        return {l * (uniform(-0.3, 1.3) - 0.5), uniform(-0.25, 0.25) * l, uniform(-0.05, 0.05) * l};
    }
    glm::dvec3 middlePoint(double l) {
        return {l * (uniform(0.02, 0.98) - 0.5), uniform(-0.25, 0.25) * l, uniform(-0.05, 0.05) * l};
    }
    glm::dvec3 endPoint(double l) {
        const double p = uniform(0, 1) < 0.5 ? uniform(-0.3, -0.001) : uniform(1.001, 1.3);
        return {l * (p - 0.5), uniform(-0.25, 0.25) * l, uniform(-0.05, 0.05) * l};
    }
};

inline const DeformOptions kAllOptions[] = {
    {KinematicsMode::Exact, true, NormalMode::Exact},
    {KinematicsMode::Exact, false, NormalMode::Exact},
    {KinematicsMode::Simplified, true, NormalMode::Exact},
    {KinematicsMode::Simplified, false, NormalMode::Exact},
    {KinematicsMode::Exact, true, NormalMode::Rotated},
    {KinematicsMode::Simplified, false, NormalMode::Rotated},
};

}  // namespace stripview::test
