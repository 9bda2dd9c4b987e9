// Frustum culling's bound (render/culling.hpp): every vertex the CPU core deforms lies inside
// the sphere, over random states, zooms, kinematics modes, and box and plate meshes; the
// frustum test keeps what touches the view and drops only what is wholly outside. A cut-away
// body keeps every triangle with a vertex on the kept side of its plane, over random poses and
// planes, and leaves out the rest where the patches allow.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <glm/gtc/quaternion.hpp>

#include <array>
#include <set>

#include "chain/body_mesh.hpp"
#include "chain/demo_chain.hpp"
#include "chain/plate_mesh.hpp"
#include "render/culling.hpp"
#include "support/body_types.hpp"
#include "support/random_states.hpp"

using namespace stripview;

namespace {

struct Case {
    Mesh mesh;
    double l;
};

std::vector<Case> meshes() {
    StripBoxOptions box;
    box.middleLength = 1.0;
    box.endLength = 0.35;
    box.segmentsAlong = 24;
    PlateType plate;  // the default 8.7 mm plate
    PlateMeshOptions coarse;
    coarse.segmentsAlong = 16;
    return {{makeStripBox(box), 1.0}, {makePlateMesh(plate, coarse), plate.pitch}};
}

}  // namespace

TEST(Culling, EveryDeformedVertexIsInsideTheBound) {
    test::StateGenerator gen(11);
    double worst = 0;  // largest distance / bound seen
    for (const Case& c : meshes()) {
        const MeshExtent e = meshExtent(c.mesh, c.l);
        EXPECT_GT(e.overhang, 0);
        EXPECT_GT(e.sectionRadius, 0);
        for (int i = 0; i < 300; ++i) {
            const StripState s = gen.state(c.l);
            const double zoom = i % 3 == 0 ? 1.0 : i % 3 == 1 ? 100.0 : 1000.0;
            DeformOptions k;
            k.mode = i % 2 ? KinematicsMode::Exact : KinematicsMode::Simplified;
            k.rigidEnds = i % 4 < 2;
            const StripFrame<double> f = prepareStrip(s, c.l, zoom);
            const double bound = stripBoundRadius(f, e, k);
            for (const glm::vec3& v : c.mesh.positions) {
                const double d = glm::length(deformPosition(f, c.l, glm::dvec3(v), k) - f.M);
                ASSERT_LE(d, bound * (1 + 1e-12)) << "state " << i << ", zoom " << zoom;
                worst = std::max(worst, d / bound);
            }
        }
    }
    // Conservative, not absurd: the farthest vertex is a fair part of the bound.
    EXPECT_GT(worst, 0.5);
    std::printf("farthest vertex / bound: %.3f\n", worst);
}

TEST(Culling, TheFrustumKeepsWhatTouchesTheViewAndDropsWhatIsOutside) {
    const glm::mat4 proj = glm::perspective(glm::radians(30.0f), 1.5f, 0.1f, 10.0f);
    const glm::mat4 view = glm::lookAt(glm::vec3(0, -5, 0), glm::vec3(0), glm::vec3(0, 0, 1));
    const Frustum f = frustumOf(proj, view);
    EXPECT_FALSE(sphereOutside(f, glm::vec3(0), 0.01f));         // the centre of the view
    EXPECT_TRUE(sphereOutside(f, glm::vec3(0, -6, 0), 0.5f));    // behind the eye
    EXPECT_TRUE(sphereOutside(f, glm::vec3(0, 20, 0), 1.0f));    // past the far plane
    EXPECT_TRUE(sphereOutside(f, glm::vec3(10, 0, 0), 1.0f));    // far to the right
    // Half the vertical field of view is 15 degrees: at 5 m the edge is 5 tan(15) = 1.34 m up.
    const float edge = 5.0f * std::tan(glm::radians(15.0f));
    EXPECT_FALSE(sphereOutside(f, glm::vec3(0, 0, edge + 0.2f), 0.3f));  // straddles the top
    EXPECT_TRUE(sphereOutside(f, glm::vec3(0, 0, edge + 0.5f), 0.3f));   // just above it
    EXPECT_FALSE(sphereOutside(f, glm::vec3(0, 0, edge + 0.5f), 0.6f));  // larger: touches
}

namespace {

// Whether triangle t (its first index) lies in one of the ranges.
bool inRanges(const std::vector<IndexRange>& ranges, uint32_t t) {
    for (const IndexRange& r : ranges)
        if (t >= r.first && t < r.first + r.count) return true;
    return false;
}

}  // namespace

TEST(CutAway, PatchesCoverEveryTriangleOnceAndBoxTheirVertices) {
    for (const Mesh& m : {makeBodyMesh(test::sheaveType(), {48}), makeBodyMesh(test::squarePin())}) {
        const std::vector<MeshPatch> patches = meshPatches(m, 20);
        uint32_t next = 0;
        for (const MeshPatch& p : patches) {
            EXPECT_EQ(p.indices.first, next);
            EXPECT_LE(p.indices.count, 60u);
            EXPECT_EQ(p.indices.count % 3, 0u);
            next += p.indices.count;
            EXPECT_GT(p.vertices, 0u);
            EXPECT_LE(p.vertices, p.indices.count);
            for (uint32_t k = p.indices.first; k < p.indices.first + p.indices.count; ++k) {
                const glm::dvec3 v(m.positions[m.indices[k]]);
                EXPECT_TRUE(glm::all(glm::lessThanEqual(p.lo, v)) && glm::all(glm::lessThanEqual(v, p.hi)));
            }
        }
        EXPECT_EQ(next, m.indices.size());
    }
}

TEST(CutAway, KeepsEveryTriangleWithAVertexOnTheKeptSide) {
    test::StateGenerator gen(23);
    const Mesh sheave = makeBodyMesh(test::sheaveType(), {48});
    const std::vector<MeshPatch> patches = meshPatches(sheave);
    size_t leftOut = 0, total = 0, partial = 0;
    for (int trial = 0; trial < 400; ++trial) {
        BodyPose pose;
        pose.position = glm::dvec3(gen.uniform(-1, 1), gen.uniform(-1, 1), gen.uniform(-1, 1));
        pose.orientation = glm::angleAxis(gen.uniform(0, 6.3), gen.unitVector());
        // A plane through the body: normal random, or (half the trials) along its axis, as
        // the chain's mid-plane cuts a pulley; offset within the body's size.
        const glm::dvec3 axis = pose.orientation * glm::dvec3(0, 0, 1);
        const glm::dvec3 n = trial % 2 ? gen.unitVector() : (gen.uniform(0, 1) < 0.5 ? axis : -axis);
        const glm::dvec3 through = pose.position + axis * gen.uniform(-0.02, 0.02);
        const glm::dvec4 plane(n, -glm::dot(n, through));
        const KeptPart kept = keptPart(patches, pose, plane);
        for (uint32_t t = 0; t < sheave.indices.size(); t += 3) {
            bool anyKept = false;
            for (uint32_t k = t; k < t + 3; ++k)
                anyKept |= glm::dot(n, placePoint(pose, glm::dvec3(sheave.positions[sheave.indices[k]]))) + plane.w >= 0;
            const bool drawn = inRanges(kept.ranges, t);
            if (anyKept) {
                ASSERT_TRUE(drawn) << "trial " << trial << ": triangle " << t / 3 << " has a kept vertex";
            }
            leftOut += !drawn;
            ++total;
        }
        partial += !kept.ranges.empty() && kept.vertices < sheave.vertexCount();
        for (size_t r = 1; r < kept.ranges.size(); ++r)  // merged: no two ranges touch
            EXPECT_LT(kept.ranges[r - 1].first + kept.ranges[r - 1].count, kept.ranges[r].first);
    }
    std::printf("cut-away: %zu of %zu triangles left out, %zu of 400 bodies in part\n", leftOut, total, partial);
    EXPECT_GT(leftOut, total / 10);  // the axial cuts leave out whole bands
    EXPECT_GT(partial, 100u);
}

TEST(CutAway, APlaneBesideTheBodyKeepsAllOrNothingOneThroughItPart) {
    const Mesh pin = makeBodyMesh(test::squarePin());
    const std::vector<MeshPatch> patches = meshPatches(pin, 2);  // a side or half an end each
    ASSERT_GT(patches.size(), 2u);
    BodyPose pose;
    pose.position = {0.5, 0, 0};
    const KeptPart all = keptPart(patches, pose, {1, 0, 0, -0.4});  // the body (x 0.5..0.501): kept
    ASSERT_EQ(all.ranges.size(), 1u);
    EXPECT_EQ(all.ranges[0].first, 0u);
    EXPECT_EQ(all.ranges[0].count, pin.indices.size());
    EXPECT_GE(all.vertices, pin.vertexCount());
    EXPECT_TRUE(keptPart(patches, pose, {-1, 0, 0, 0.4}).ranges.empty());  // kept x < 0.4 only
    // A plane through the middle (x = 0.5005) leaves out the side at x = 0.5 alone.
    const KeptPart half = keptPart(patches, pose, {1, 0, 0, -(0.5 + 0.5e-3)});
    EXPECT_EQ(half.vertices, all.vertices - 4);
}

// The faces split (render/culling.hpp): every triangle in one group, the flat faces' vertex
// normals +-k, the walls' triangles within kWallCone of +-j; and the runs shown leave out
// exactly the groups named.
TEST(FaceCulling, TheSplitPutsEveryTriangleInOneGroup) {
    auto triangles = [](const std::vector<uint32_t>& idx) {
        std::multiset<std::array<uint32_t, 3>> t;
        for (size_t i = 0; i < idx.size(); i += 3) t.insert({idx[i], idx[i + 1], idx[i + 2]});
        return t;
    };
    for (const Case& c : meshes()) {
        const FaceSplit s = splitFaces(c.mesh);
        EXPECT_EQ(triangles(shownIndices(s, {})), triangles(c.mesh.indices));
        size_t total = 0;
        for (int g = 0; g < kFaceGroups; ++g) {
            total += s.groups[g].size();
            if (g != kOtherFaces) { EXPECT_FALSE(s.groups[g].empty()) << "group " << g; }
        }
        EXPECT_EQ(total, c.mesh.indices.size());
        for (int g : {kPlusZ, kMinusZ})
            for (uint32_t i : s.groups[g]) EXPECT_EQ(c.mesh.normals[i], glm::vec3(0, 0, g == kPlusZ ? 1 : -1));
        for (int g : {kPlusY, kMinusY})
            for (size_t t = 0; t < s.groups[g].size(); t += 3) {
                const uint32_t* tri = &s.groups[g][t];
                const glm::dvec3 a(c.mesh.positions[tri[0]]), b(c.mesh.positions[tri[1]]), d(c.mesh.positions[tri[2]]);
                const glm::dvec3 n = glm::normalize(glm::cross(b - a, d - a));
                EXPECT_GE(g == kPlusY ? n.y : -n.y, std::cos(kWallCone) - 1e-9);
            }
        const size_t n = c.mesh.indices.size();
        EXPECT_EQ(shownIndices(s, {1, 0}).size(), n - s.groups[kPlusZ].size());
        EXPECT_EQ(shownIndices(s, {2, 2}).size(), n - s.groups[kMinusZ].size() - s.groups[kMinusY].size());
        EXPECT_EQ(triangles(shownIndices(s, {0, 1})).count({s.groups[kPlusY][0], s.groups[kPlusY][1], s.groups[kPlusY][2]}),
                  0u);
    }
}

// A side left out is turned away from the eye at every triangle, deformed by the CPU core
// (exact and simplified kinematics, zooms 1 to 1000), from eyes all round at distances of 2
// to 200 strip lengths, perspective and orthographic; and the test is not timid: it leaves out
// a side for most of the strips where one is wholly turned away.
TEST(FaceCulling, ASideLeftOutIsTurnedAwayFromTheEyeEverywhere) {
    test::StateGenerator gen(23);
    int leftOut[2] = {0, 0}, turnedAway[2] = {0, 0};
    for (const Case& c : meshes()) {
        const MeshExtent e = meshExtent(c.mesh, c.l);
        const FaceSplit split = splitFaces(c.mesh);
        for (int i = 0; i < 2000; ++i) {
            const StripState s = gen.state(c.l);
            const double zoom = i % 3 == 0 ? 1.0 : i % 3 == 1 ? 100.0 : 1000.0;
            DeformOptions k;
            k.mode = i % 2 ? KinematicsMode::Exact : KinematicsMode::Simplified;
            k.rigidEnds = i % 10 != 0;
            const StripFrame<double> f = prepareStrip(s, c.l, zoom);
            const bool perspective = i % 5 != 0;
            const glm::dvec3 eye = f.M + gen.unitVector() * c.l * gen.uniform(2, 200);
            const glm::mat4 modelView = glm::lookAt(glm::vec3(eye), glm::vec3(f.M), glm::vec3(0, 0, 1));
            const FacesShown shown =
                facesShown(f, e, k, modelView, perspective, f.M, stripBoundRadius(f, e, k));
            if (!k.rigidEnds) { EXPECT_EQ(shown.variant(), 0); }
            const glm::dvec3 viewDir = glm::normalize(f.M - eye);  // orthographic: one direction
            // Whether every triangle of a group faces away (GL would cull it).
            auto away = [&](int group) {
                const std::vector<uint32_t>& idx = split.groups[group];
                for (size_t t = 0; t < idx.size(); t += 3) {
                    glm::dvec3 v[3];
                    for (int j = 0; j < 3; ++j) v[j] = deformPosition(f, c.l, glm::dvec3(c.mesh.positions[idx[t + j]]), k);
                    const glm::dvec3 normal = glm::cross(v[1] - v[0], v[2] - v[0]);
                    const glm::dvec3 toEye = perspective ? eye - v[0] : -viewDir;
                    if (glm::dot(normal, toEye) >= 0) return false;
                }
                return true;
            };
            const uint8_t sides[2] = {shown.z, shown.y};
            for (int a = 0; a < 2; ++a) {
                const int plus = a == 0 ? kPlusZ : kPlusY, minus = a == 0 ? kMinusZ : kMinusY;
                const bool plusAway = away(plus), minusAway = away(minus);
                if (plusAway || minusAway) ++turnedAway[a];
                if (sides[a] != 0) ++leftOut[a];
                if (sides[a] == 1) { ASSERT_TRUE(plusAway) << "axis " << a << ", case " << i << ", zoom " << zoom; }
                if (sides[a] == 2) { ASSERT_TRUE(minusAway) << "axis " << a << ", case " << i << ", zoom " << zoom; }
            }
        }
    }
    std::printf("faces left out in %d cases of %d with one wholly turned away; walls: %d of %d\n", leftOut[0],
                turnedAway[0], leftOut[1], turnedAway[1]);
    EXPECT_GT(leftOut[0], turnedAway[0] / 2);
    EXPECT_GT(leftOut[1], turnedAway[1] / 3);
}

// The same for rigid bodies (bodyFacesShown): the demo's rocker pin and a square pin in random
// poses, seen from all round at 2 to 200 times their size, perspective and orthographic: every
// triangle of a side left out faces away from the eye, and most sides wholly turned away are
// left out.
TEST(FaceCulling, ABodySideLeftOutIsTurnedAwayFromTheEye) {
    DemoParams p;
    p.links = 50;
    const ChainInfo info = DemoChain(p).info();
    std::vector<BodyType> pins = {test::squarePin()};
    for (const BodyType& t : info.bodyTypes)
        if (t.kind == BodyKind::Pin) pins.push_back(t);
    ASSERT_GE(pins.size(), 2u);
    test::StateGenerator gen(31);
    int leftOut = 0, turnedAway = 0;
    for (const BodyType& type : pins) {
        const Mesh mesh = makeBodyMesh(type);
        const FaceSplit split = splitFaces(mesh);
        double radius = 0;
        for (const glm::vec3& v : mesh.positions) radius = std::max(radius, double(glm::length(v)));
        for (int i = 0; i < 2000; ++i) {
            BodyPose pose;
            pose.position = glm::dvec3(gen.uniform(-1, 1), gen.uniform(-1, 1), gen.uniform(-1, 1));
            pose.orientation = glm::angleAxis(gen.uniform(0, 6.3), gen.unitVector());
            const bool perspective = i % 5 != 0;
            const glm::dvec3 eye = pose.position + gen.unitVector() * radius * gen.uniform(2, 200);
            const glm::mat4 modelView = glm::lookAt(glm::vec3(eye), glm::vec3(pose.position), glm::vec3(gen.unitVector()));
            const FacesShown shown = bodyFacesShown(pose, modelView, perspective, pose.position, radius);
            const glm::dvec3 viewDir = glm::normalize(pose.position - eye);
            auto away = [&](int group) {
                const std::vector<uint32_t>& idx = split.groups[group];
                for (size_t t = 0; t < idx.size(); t += 3) {
                    glm::dvec3 v[3];
                    for (int j = 0; j < 3; ++j) v[j] = placePoint(pose, glm::dvec3(mesh.positions[idx[t + j]]));
                    const glm::dvec3 normal = glm::cross(v[1] - v[0], v[2] - v[0]);
                    if (glm::dot(normal, perspective ? eye - v[0] : -viewDir) >= 0) return false;
                }
                return !idx.empty();
            };
            const uint8_t sides[2] = {shown.z, shown.y};
            for (int a = 0; a < 2; ++a) {
                const bool plusAway = away(a == 0 ? kPlusZ : kPlusY), minusAway = away(a == 0 ? kMinusZ : kMinusY);
                turnedAway += plusAway || minusAway;
                leftOut += sides[a] != 0;
                if (sides[a] == 1) { ASSERT_TRUE(plusAway) << type.name << " axis " << a << ", case " << i; }
                if (sides[a] == 2) { ASSERT_TRUE(minusAway) << type.name << " axis " << a << ", case " << i; }
            }
        }
    }
    std::printf("body sides left out: %d of %d wholly turned away\n", leftOut, turnedAway);
    EXPECT_GT(leftOut, turnedAway / 2);
}
