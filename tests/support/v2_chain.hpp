// A small version 2 chain for tests: 3 plates of 2 types, 3 frames, 3 fields ("stress" MPa,
// "contact" N, "bending" MPa), body types of every kind (a pin, a sheave, a mesh), 4 bodies
// (types 0 0 1 2) with a field ("force" N), orientations of length 2.5 (writers normalise).
//
//   MemorySource src = test::v2Chain();
//   writeResults(path, src);   // 554 header bytes + 3 frames of 476 (docs/results-format.md)
#pragma once

#include <cmath>
#include <vector>

#include "chain/memory_source.hpp"

namespace stripview::test {

inline ChainInfo v2ChainInfo() {
    ChainInfo info;
    PlateType outer;
    outer.name = "outer";
    PlateType inner = outer;
    inner.name = "inner";
    inner.pitch = 0.0081;
    inner.length = 0.0129;
    info.types = {outer, inner};
    info.plateType = {1, 0, 0};
    info.frameTimes = {0.25, 0.251, 0.252};
    info.fields = {{"stress", "MPa"}, {"contact", "N"}, {"bending", "MPa"}};
    BodyType pin;
    pin.name = "rocker pin";
    pin.kind = BodyKind::Pin;
    pin.outline = {{0, 0}, {0.003, 0}, {0.0025, 0.002}, {0.0005, 0.002}};
    pin.length = 0.025;
    BodyType sheave;
    sheave.name = "fixed sheave";
    sheave.kind = BodyKind::Sheave;
    sheave.coneHalfAngle = 0.19;
    sheave.innerRadius = 0.03;
    sheave.outerRadius = 0.1;
    sheave.hubRadius = 0.02;
    sheave.hubLength = 0.03;
    BodyType mesh;
    mesh.name = "block";
    mesh.kind = BodyKind::Mesh;
    mesh.vertices = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}, {0, 0, 0.01f}};
    mesh.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    info.bodyTypes = {pin, sheave, mesh};
    info.bodyType = {0, 0, 1, 2};
    info.bodiesHaveField = true;
    info.bodyField = {"force", "N"};
    return info;
}

// Plate i of frame k: a rest state moved along x, with field values that name k and i.
inline StripState v2State(size_t k, size_t i, double pitch) {
    StripState s = restState(pitch);
    s.A.x += 0.01 * double(i) + 1e-6 * double(k);
    s.B.x += 0.01 * double(i) + 1e-6 * double(k) + 1e-7 * double(i);  // a strain per plate
    s.A.y = s.B.y = 0.001 * double(k);
    s.phi0 = 0.1 * double(i);
    s.phi1 = s.phi0 + 1e-4 * double(k + 1);
    s.du0 = 1e-4 * double(i);
    s.du1 = -1e-4 * double(k);
    s.f0 = 100 + 10 * double(k) + double(i);
    s.g0 = 0.5;
    s.f1 = 200 + 10 * double(k) + double(i);
    s.g1 = -0.5;
    return s;
}

// Field c (>= 1) of plate i in frame k, as (f0, g0, f1, g1).
inline glm::dvec4 v2Field(size_t c, size_t k, size_t i) {
    const double base = 1000 * double(c) + 10 * double(k) + double(i);
    return {base, 0.25 * double(c), base + 0.5, -0.25 * double(c)};
}

// Body j of frame k: about 5 cm apart, turning about z by 0.1 rad per frame and body.
inline BodyPose v2Pose(size_t k, size_t j) {
    BodyPose p;
    p.position = {0.05 * double(j) + 1e-6 * double(k), -0.02, 0.001 * double(k)};
    const double a = 0.1 * double(k + j + 1);
    p.orientation = glm::dquat(2.5 * std::cos(a / 2), 0, 0, 2.5 * std::sin(a / 2));  // length 2.5
    p.field = 3 * double(j) + 0.125 * double(k);
    return p;
}

inline MemorySource v2Chain(ChainInfo info = v2ChainInfo()) {
    std::vector<StripState> states;
    std::vector<glm::dvec4> fields;
    std::vector<BodyPose> poses;
    for (size_t k = 0; k < info.frameCount(); ++k)
        for (size_t i = 0; i < info.plateCount(); ++i)
            states.push_back(v2State(k, i, info.types[info.plateType[i]].pitch));
    for (size_t k = 0; k < info.frameCount(); ++k)
        for (size_t i = 0; i < info.plateCount(); ++i)
            for (size_t c = 1; c < info.fieldCount(); ++c) fields.push_back(v2Field(c, k, i));
    for (size_t k = 0; k < info.frameCount(); ++k)
        for (size_t j = 0; j < info.bodyCount(); ++j) poses.push_back(v2Pose(k, j));
    return MemorySource(std::move(info), std::move(states), std::move(fields), std::move(poses));
}

}  // namespace stripview::test
