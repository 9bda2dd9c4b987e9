// Small rigid body types for the CPU tests: a square pin and a sheave with a hub.
#pragma once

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

}  // namespace stripview::test
