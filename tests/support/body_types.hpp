// Rigid body types for the tests: a square pin, a sheave with a hub, a dome of any size.
#pragma once

#include <algorithm>
#include <cmath>

#include "chain/chain.hpp"

namespace stripview::test {

// A 1 x 2 mm square outline, 30 mm long: x 0..1e-3, y 0..2e-3, z -0.015..0.015.
inline BodyType squarePin() {
    BodyType t;
    t.name = "square";
    t.kind = BodyKind::Pin;
    t.outline = {{0, 0}, {1e-3, 0}, {1e-3, 2e-3}, {0, 2e-3}};
    t.length = 0.03;
    return t;
}

inline BodyType sheaveType() {
    BodyType t;
    t.name = "sheave";
    t.kind = BodyKind::Sheave;
    t.coneHalfAngle = 0.19;
    t.innerRadius = 0.02;
    t.outerRadius = 0.08;
    t.hubRadius = 0.015;
    t.hubLength = 0.01;
    return t;
}

// A dome of n x n vertices over a 3 x 3 cm square (z up to 1.4 cm), every triangle at its own
// angle: 2 (n - 1)^2 triangles, 6 (n - 1)^2 vertices once flat-shaded (makeBodyMesh).
inline BodyType dome(int n) {
    BodyType d;
    d.name = "dome";
    d.kind = BodyKind::Mesh;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double u = 2.0 * i / (n - 1) - 1, v = 2.0 * j / (n - 1) - 1;
            d.vertices.push_back(glm::vec3(0.015 * u, 0.015 * v, 0.01 * std::sqrt(std::max(0.0, 2.0 - u * u - v * v))));
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const uint32_t a = uint32_t(j * n + i), b = a + 1, c = a + uint32_t(n), e = c + 1;
            d.triangles.insert(d.triangles.end(), {a, b, e, a, e, c});
        }
    return d;
}

}  // namespace stripview::test
