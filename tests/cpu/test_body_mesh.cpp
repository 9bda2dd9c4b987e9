// Rigid body meshes (chain/body_mesh.hpp) and the demo's bodies: closed, outward, the sizes
// they are given; pins where the joints are, sheaves where the groove is as wide as the pins.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <set>
#include <tuple>

#include "chain/body_mesh.hpp"
#include "chain/demo_chain.hpp"
#include "chain/interpolate.hpp"
#include "chain/results_file.hpp"
#include "support/body_types.hpp"

using namespace stripview;
using stripview::test::sheaveType;
using stripview::test::squarePin;

namespace {

// Every edge of the triangles, by the positions of its ends, is met once in each direction:
// the surface is closed and consistently wound.
void expectClosed(const Mesh& m) {
    using Key = std::tuple<float, float, float, float, float, float>;
    std::map<Key, int> edges;
    for (size_t k = 0; k < m.indices.size(); k += 3)
        for (int e = 0; e < 3; ++e) {
            const glm::vec3 a = m.positions[m.indices[k + e]], b = m.positions[m.indices[k + (e + 1) % 3]];
            if (a == b) continue;
            edges[Key(a.x, a.y, a.z, b.x, b.y, b.z)] += 1;
            edges[Key(b.x, b.y, b.z, a.x, a.y, a.z)] -= 1;
        }
    int open = 0;
    for (const auto& [key, n] : edges) open += n != 0;
    EXPECT_EQ(open, 0) << "edges without their opposite";
}

// The signed volume (divergence theorem) of a closed, outward mesh is positive.
double signedVolume(const Mesh& m) {
    double v = 0;
    for (size_t k = 0; k < m.indices.size(); k += 3) {
        const glm::dvec3 a(m.positions[m.indices[k]]), b(m.positions[m.indices[k + 1]]), c(m.positions[m.indices[k + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6;
    }
    return v;
}

// Vertex normals agree with the faces they belong to (within the smoothing of curved parts).
void expectNormalsAlongFaces(const Mesh& m) {
    for (size_t k = 0; k < m.indices.size(); k += 3) {
        const glm::dvec3 a(m.positions[m.indices[k]]), b(m.positions[m.indices[k + 1]]), c(m.positions[m.indices[k + 2]]);
        const glm::dvec3 face = glm::cross(b - a, c - a);
        if (!(glm::length(face) > 0)) continue;
        for (int e = 0; e < 3; ++e)
            ASSERT_GT(glm::dot(glm::normalize(face), glm::dvec3(m.normals[m.indices[k + e]])), 0.5)
                << "triangle " << k / 3;
    }
}

}  // namespace

TEST(BodyMesh, PinIsTheOutlineExtrudedClosedAndOutward) {
    const BodyType t = squarePin();
    const Mesh m = makeBodyMesh(t);
    expectClosed(m);
    expectNormalsAlongFaces(m);
    EXPECT_NEAR(signedVolume(m), 1e-3 * 2e-3 * 0.03, 1e-12);
    for (const glm::vec3& p : m.positions) {
        EXPECT_NEAR(std::abs(p.z), 0.015f, 1e-7f);
        EXPECT_GE(p.x, -1e-9f);
        EXPECT_LE(p.y, 2e-3f + 1e-9f);
    }
    BodyType clockwise = t;
    clockwise.outline.assign(t.outline.rbegin(), t.outline.rend());
    EXPECT_NEAR(signedVolume(makeBodyMesh(clockwise)), 6e-8, 1e-12) << "either winding gives an outward mesh";
}

// Where the side is smooth, neighbouring quads share their vertices (one per distinct position
// and normal): the demo's rounded rocker pin has fewer vertices than a quad per edge and two
// caps would (6 per outline point), and no two vertices repeat each other.
TEST(BodyMesh, SmoothSurfacesShareTheirVertices) {
    DemoChain demo(DemoParams{});
    const ChainInfo& info = demo.info();
    for (const BodyType& t : info.bodyTypes) {
        const Mesh m = makeBodyMesh(t, {48});
        std::set<std::array<float, 6>> seen;
        for (size_t i = 0; i < m.vertexCount(); ++i) {
            const glm::vec3 &p = m.positions[i], &n = m.normals[i];
            EXPECT_TRUE(seen.insert({p.x, p.y, p.z, n.x, n.y, n.z}).second) << t.name << ": vertex " << i;
        }
        EXPECT_EQ(m.texcoords.size(), m.vertexCount());
        expectClosed(m);
        if (t.kind == BodyKind::Pin) {
            EXPECT_LT(m.vertexCount(), 6 * t.outline.size() * 3 / 4) << t.name;
        }
        if (t.kind == BodyKind::Sheave) {  // rings of 48 (the seam once), the two axis points once
            EXPECT_EQ((m.vertexCount() - 2) % 48, 0u) << t.name;
        }
    }
}

TEST(BodyMesh, ConcaveOutlineIsTriangulatedInside) {
    BodyType t = squarePin();
    t.outline = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};  // a U
    t.length = 1;
    const Mesh m = makeBodyMesh(t);
    expectClosed(m);
    EXPECT_NEAR(signedVolume(m), 9 - 2, 1e-5);  // the U's area times the length
}

TEST(BodyMesh, SheaveIsClosedOutwardWithItsConeAndHub) {
    const BodyType t = sheaveType();
    const Mesh m = makeBodyMesh(t, {48});
    expectClosed(m);
    expectNormalsAlongFaces(m);
    EXPECT_GT(signedVolume(m), 0);
    float zMax = -1, zMin = 1, rMax = 0;
    for (const glm::vec3& p : m.positions) {
        zMax = std::max(zMax, p.z);
        zMin = std::min(zMin, p.z);
        rMax = std::max(rMax, glm::length(glm::vec2(p)));
    }
    EXPECT_NEAR(zMax, t.hubLength, 1e-7);
    EXPECT_NEAR(rMax, t.outerRadius, 1e-7);
    const double zo = -(t.outerRadius - t.innerRadius) * std::tan(t.coneHalfAngle);
    EXPECT_NEAR(zMin, zo - kSheaveRimShare * t.outerRadius, 1e-7);
    // The working face: points between the radii lie on the cone.
    int onCone = 0;
    for (size_t i = 0; i < m.vertexCount(); ++i) {
        const double r = glm::length(glm::dvec2(m.positions[i]));
        const glm::dvec3 n(m.normals[i]);
        if (std::abs(n.z - std::cos(t.coneHalfAngle)) > 1e-6) continue;
        ++onCone;
        EXPECT_NEAR(m.positions[i].z, -(r - t.innerRadius) * std::tan(t.coneHalfAngle), 1e-7);
    }
    EXPECT_GT(onCone, 48);
}

TEST(BodyMesh, TriangleMeshKeepsItsTriangles) {
    BodyType t;
    t.kind = BodyKind::Mesh;
    t.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    t.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};  // a tetrahedron, outward
    const Mesh m = makeBodyMesh(t);
    EXPECT_EQ(m.triangleCount(), 4u);
    expectClosed(m);
    expectNormalsAlongFaces(m);
    EXPECT_NEAR(signedVolume(m), 1.0 / 6, 1e-6);
}

TEST(DemoBodies, SheavesThenAPinPairPerJoint) {
    DemoParams p;
    p.links = 60;
    p.platesAcross = 4;
    p.frames = 3;
    DemoChain c(p);
    const ChainInfo& info = c.info();
    validateChainInfo(info, "demo");
    ASSERT_EQ(info.bodyCount(), 4u + 2u * 60u);
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(info.bodyTypes[info.bodyType[i]].kind, BodyKind::Sheave);
    for (size_t i = 4; i < info.bodyCount(); ++i) EXPECT_EQ(info.bodyTypes[info.bodyType[i]].kind, BodyKind::Pin);
    ASSERT_EQ(info.fieldCount(), 3u);
    EXPECT_EQ(info.fields[2].name, "tension");

    const DemoPose pose = c.poseAt(0.01);
    std::vector<BodyPose> bodies;
    c.bodiesFromPose(pose, bodies);
    ASSERT_EQ(bodies.size(), info.bodyCount());
    const BodyType& pin = info.bodyTypes[info.bodyType[4]];
    for (size_t k = 0; k < 60; ++k)
        for (int side = 0; side < 2; ++side) {
            const BodyPose& b = bodies[4 + 2 * k + size_t(side)];
            EXPECT_NEAR(glm::length(b.orientation), 1.0, 1e-12);
            EXPECT_LT(glm::length(b.position - pose.pins[k].position), 1e-12) << "pin " << k;
            // The pin's axis is the chain's width, tilted by the pin's tilt.
            const glm::dvec3 axis = b.orientation * glm::dvec3(0, 0, 1);
            EXPECT_NEAR(std::abs(axis.z), std::cos(pose.pins[k].tilt), 1e-9);
        }
    // The pins are longer than the chain is wide (plate z from its link's first pin).
    double zPlates = 0;
    std::vector<StripState> states;
    c.statesFromPose(pose, states);
    for (size_t i = 0; i < states.size(); ++i)
        zPlates = std::max(zPlates, std::abs(states[i].A.z - pose.pins[i / 4].position.z));
    EXPECT_GT(pin.length / 2, zPlates + info.types[0].thickness / 2);

    // At the driver's running radius the fixed sheave's face is half a pin length below the
    // groove plane, the moving one's above it.
    const BodyType& drive = info.bodyTypes[info.bodyType[0]];
    const double R = c.nominalGeometry().driverRadius;
    for (int side = 0; side < 2; ++side) {
        const BodyPose& b = bodies[size_t(side)];
        const glm::dvec3 face = placePoint(b, {R, 0, -(R - drive.innerRadius) * std::tan(drive.coneHalfAngle)});
        EXPECT_NEAR(face.z, (side == 0 ? -0.5 : 0.5) * pin.length, 1e-9);
        EXPECT_NEAR(glm::length(glm::dvec2(face) - pose.geometry.driverCentre), R, 1e-9);
    }
    // What readBodyPoses gives is the pose at the frame's time.
    std::vector<BodyPose> read;
    c.readBodyPoses(1, read);
    std::vector<BodyPose> direct;
    c.bodiesAt(info.frameTimes[1], direct);
    ASSERT_EQ(read.size(), direct.size());
    for (size_t i = 0; i < read.size(); ++i) EXPECT_EQ(read[i].position, direct[i].position);
}

TEST(DemoBodies, CanBeLeftOut) {
    DemoParams p;
    p.links = 50;
    p.platesAcross = 1;
    p.pins = false;
    EXPECT_EQ(DemoChain(p).info().bodyCount(), 4u);
    p.pulleys = false;
    EXPECT_EQ(DemoChain(p).info().bodyCount(), 0u);
    p.pins = true;
    EXPECT_EQ(DemoChain(p).info().bodyCount(), 100u);
}

TEST(BodyInterpolation, PositionLinearOrientationAlongTheShorterArc) {
    BodyPose a, b;
    a.position = {0, 0, 0};
    b.position = {2, 0, 0};
    a.orientation = glm::angleAxis(0.0, glm::dvec3(0, 0, 1));
    b.orientation = -glm::angleAxis(0.4, glm::dvec3(0, 0, 1));  // the same turn as +, the long way round
    a.field = 1;
    b.field = 3;
    const BodyPose m = lerp(a, b, 0.5);
    EXPECT_EQ(m.position, glm::dvec3(1, 0, 0));
    EXPECT_DOUBLE_EQ(m.field, 2);
    const glm::dvec3 x = m.orientation * glm::dvec3(1, 0, 0);
    EXPECT_NEAR(std::atan2(x.y, x.x), 0.2, 1e-12);
    EXPECT_EQ(lerp(a, b, 0).position, a.position);
    EXPECT_EQ(lerp(a, b, 1).orientation, b.orientation);
}
