// Frustum culling's bound (render/culling.hpp): every vertex the CPU core deforms lies inside
// the sphere, over random states, zooms, kinematics modes, and box and plate meshes; the
// frustum test keeps what touches the view and drops only what is wholly outside.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "chain/plate_mesh.hpp"
#include "render/culling.hpp"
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
