// Camera fitting and the orbit controls (no GL).
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.hpp"

using namespace stripview;

TEST(Camera, FitPutsEveryCornerInsideTheFrustum) {
    Bounds b;
    b.add({-1, -2, 0});
    b.add({3, 1, 0.5});
    for (double aspect : {0.5, 1.0, 2.0}) {
        const Camera c = fitCamera(b, {0.3, -1, 0.8}, {0, 0, 1}, 30, aspect);
        const glm::mat4 vp = projectionMatrix(c, aspect) * viewMatrix(c, glm::dvec3(0));
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 p(i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z);
            const glm::vec4 q = vp * glm::vec4(glm::vec3(p), 1.0f);
            EXPECT_LE(std::abs(q.x / q.w), 1.0f);
            EXPECT_LE(std::abs(q.y / q.w), 1.0f);
            EXPECT_GT(q.w, 0.0f);
        }
    }
}

TEST(Orbit, RoundTripsTheCameraAndMovesAsDocumented) {
    Camera c;
    c.eye = {1, -3, 2};
    c.target = {0.5, 0.2, -0.1};
    Orbit o = orbitFrom(c, 1.0);
    const Camera back = cameraFrom(o);
    EXPECT_LT(glm::length(back.eye - c.eye), 1e-12);
    const double d = o.distance;
    orbitDolly(o, 1);
    EXPECT_NEAR(o.distance, 0.9 * d, 1e-12);
    const glm::dvec3 t = o.target;
    orbitPan(o, 0.1, 0);
    EXPECT_GT(glm::length(o.target - t), 0);
    EXPECT_NEAR(glm::dot(o.target - t, glm::dvec3(0, 0, 1)), 0.0, 1e-12);  // a sideways pan stays level
    orbitRotate(o, 0, 10);
    EXPECT_LE(o.pitch, 1.55);  // clamped short of the pole
}

TEST(Orbit, AViewStraightDownStaysAUsableCamera) {
    Camera top;
    top.eye = {0, 0, 5};
    top.target = {0, 0, 0};
    top.up = {0, 1, 0};
    const Camera c = cameraFrom(orbitFrom(top, 1.0));
    const glm::mat4 v = viewMatrix(c, glm::dvec3(0));
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) ASSERT_TRUE(std::isfinite(v[i][k]));
    EXPECT_GT(glm::normalize(c.eye - c.target).z, 0.99);  // still looking down
    // ... with the screen's up where the top camera had it (+y), not turned by a guessed yaw.
    const glm::vec4 upOnScreen = v * glm::vec4(0, 1, 0, 0);
    EXPECT_GT(upOnScreen.y, 0.9f);
}
