// Level-of-detail choice (render/lod.hpp): the error model, pixels per metre from the view,
// and the hysteresis that keeps levels from flickering at a threshold.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "chain/plate_mesh.hpp"
#include "core/strip.hpp"
#include "render/lod.hpp"

using namespace stripview;

namespace {

StripFrame<double> bent(double l, double du0, double du1, double dphi = 0) {
    StripState s = restState(l);
    s.du0 = du0;
    s.du1 = du1;
    s.phi1 = dphi;
    return prepareStrip(s, l, 1.0);
}

std::vector<LodLevel> plateLodLevels() {
    const PlateType t;
    std::vector<LodLevel> out;
    for (const PlateLevel& lv : plateLevels(t, tessellation("default")))
        out.push_back(lodLevel(lv.mesh, t.pitch, lv.outlineError));
    return out;
}

}  // namespace

TEST(Lod, ColumnsAreMeasuredFromTheMesh) {
    const PlateType t;
    const std::vector<PlateLevel> levels = plateLevels(t, {8, 1});
    const LodLevel lv = lodLevel(levels[0].mesh, t.pitch, 0);
    // No column wider than length / 8, and between the pins at least one that wide or close.
    EXPECT_LE(lv.column, t.length / 8 / t.pitch * (1 + 1e-6));
    EXPECT_GT(lv.middleColumn, 0);
    EXPECT_LE(lv.middleColumn, lv.column);
    EXPECT_NEAR(lv.sectionRadius, std::hypot(t.height / 2, t.thickness / 2), 0.1 * t.height);
}

TEST(Lod, TheErrorGrowsWithBendingTwistAndColumnWidth) {
    LodLevel lv;
    lv.middleColumn = 0.1;
    lv.column = 0.2;
    lv.sectionRadius = 0.003;
    const DeformOptions rigid;
    const double l = 0.0087;
    EXPECT_EQ(levelError(lv, bent(l, 0, 0), rigid), 0.0);
    // A pure bend with du0 = -du1 = s: |u''| <= L max(|4s - 2s|, |2s - 4s|) = 2 L s.
    const double s = 0.05;
    EXPECT_NEAR(levelError(lv, bent(l, s, -s), rigid), 2 * l * s * 0.01 / 8, 1e-12);
    EXPECT_GT(levelError(lv, bent(l, 0, 0, 0.2), rigid), 0.0);
    DeformOptions free = rigid;
    free.rigidEnds = false;  // the ends bend too: the widest column anywhere counts
    EXPECT_NEAR(levelError(lv, bent(l, s, -s), free), 4 * levelError(lv, bent(l, s, -s), rigid), 1e-12);
    lv.outlineError = 1e-5;
    EXPECT_NEAR(levelError(lv, bent(l, 0, 0), rigid), 1e-5, 1e-15);
}

TEST(Lod, PixelsPerMetreFollowTheDistanceAndTheViewport) {
    const glm::mat4 proj = glm::perspective(glm::radians(30.0f), 16.0f / 9, 0.1f, 100.0f);
    const glm::mat4 mv(1.0f);  // eye at the origin looking down -z
    const LodScale s = lodScale(proj, mv, {1280, 720});
    const double near = pixelsPerMetre(s, {0, 0, -10}, 0), far = pixelsPerMetre(s, {0, 0, -20}, 0);
    EXPECT_NEAR(near, 720 / 2 / std::tan(glm::radians(15.0)) / 10, 1e-3 * near);
    EXPECT_NEAR(near / far, 2, 1e-6);
    EXPECT_GT(pixelsPerMetre(s, {0, 0, -10}, 1), near) << "the sphere's nearest point counts";
    EXPECT_TRUE(std::isinf(pixelsPerMetre(s, {0, 0, -1}, 2))) << "a sphere around the eye";
    EXPECT_TRUE(std::isinf(pixelsPerMetre(lodScale(proj, mv, {0, 0}), {0, 0, -10}, 0))) << "no viewport";
    const LodScale half = lodScale(proj, mv, {640, 360});
    EXPECT_NEAR(pixelsPerMetre(half, {0, 0, -10}, 0), near / 2, 1e-6 * near);
    const LodScale ortho = lodScale(glm::ortho(-2.0f, 2.0f, -1.0f, 1.0f, 0.1f, 100.0f), mv, {800, 400});
    EXPECT_NEAR(pixelsPerMetre(ortho, {0, 0, -50}, 0), 200, 1e-3);
}

TEST(Lod, SmallerOnScreenMeansCoarserAndNeverPastTheTolerance) {
    const std::vector<LodLevel> levels = plateLodLevels();
    const StripFrame<double> f = bent(PlateType{}.pitch, 0.02, -0.01, 0.05);
    const DeformOptions k;
    int previousLevel = 0;
    for (double ppm : {1e6, 1e5, 3e4, 1e4, 3e3, 1e3, 1e2}) {
        const int level = chooseLevel(levels, f, k, ppm, 1.0, -1);
        EXPECT_GE(level, previousLevel) << ppm;
        if (level > 0) {
            EXPECT_LE(levelError(levels[size_t(level)], f, k) * ppm, 1.0) << ppm;
        }
        if (level + 1 < int(levels.size())) {
            EXPECT_GT(levelError(levels[size_t(level) + 1], f, k) * ppm, 1.0) << ppm;
        }
        previousLevel = level;
    }
    EXPECT_EQ(chooseLevel(levels, f, k, 1e9, 1.0, -1), 0);
    EXPECT_EQ(chooseLevel(levels, f, k, 1.0, 1.0, -1), int(levels.size()) - 1);
    EXPECT_EQ(chooseLevel(levels, f, k, INFINITY, 1.0, 3), 0);
}

// The tolerance per strip: the floor for long strips (a close-up stays the same to the pixel),
// errorLength / length for short ones, never past the ceiling; the floor where the strip
// reaches the eye (no finite length).
TEST(Lod, TheToleranceGrowsForShortStripsBetweenTheFloorAndTheCeiling) {
    EXPECT_EQ(lodTolerance(1000, 0.25, 12, 0.75), 0.25);
    EXPECT_EQ(lodTolerance(48, 0.25, 12, 0.75), 0.25);
    EXPECT_DOUBLE_EQ(lodTolerance(24, 0.25, 12, 0.75), 0.5);
    EXPECT_DOUBLE_EQ(lodTolerance(20, 0.25, 12, 0.75), 0.6);
    EXPECT_EQ(lodTolerance(16, 0.25, 12, 0.75), 0.75);
    EXPECT_EQ(lodTolerance(2, 0.25, 12, 0.75), 0.75);
    EXPECT_EQ(lodTolerance(INFINITY, 0.25, 12, 0.75), 0.25);
    EXPECT_EQ(lodTolerance(NAN, 0.25, 12, 0.75), 0.25);
    EXPECT_EQ(lodTolerance(0, 0.25, 12, 0.75), 0.25);
    double previous = 0;
    for (double px = 400; px > 1; px *= 0.8) {
        const double t = lodTolerance(px, 0.25, 12, 0.75);
        EXPECT_GE(t, previous) << px;
        previous = t;
    }
}

TEST(Lod, HysteresisKeepsALevelNearItsThreshold) {
    const std::vector<LodLevel> levels = plateLodLevels();
    const StripFrame<double> f = bent(PlateType{}.pitch, 0.02, -0.01, 0.05);
    const DeformOptions k;
    // The scale at which level 2 is exactly at the tolerance.
    const double at = 1.0 / levelError(levels[2], f, k);
    EXPECT_EQ(chooseLevel(levels, f, k, at * 0.99, 1.0, -1), 2);
    EXPECT_EQ(chooseLevel(levels, f, k, at * 1.01, 1.0, -1), 1);
    // Coming from level 1, a little smaller is not enough to go coarser...
    EXPECT_EQ(chooseLevel(levels, f, k, at * 0.9, 1.0, 1), 1);
    // ...a margin of kCoarsen is.
    EXPECT_EQ(chooseLevel(levels, f, k, at * kCoarsen * 0.99, 1.0, 1), 2);
    // Level 2 is kept until it is past the tolerance itself.
    EXPECT_EQ(chooseLevel(levels, f, k, at * 0.999, 1.0, 2), 2);
    EXPECT_EQ(chooseLevel(levels, f, k, at * 1.001, 1.0, 2), 1);
    // Orbiting back and forth across the threshold: one change, not one per frame.
    int level = -1, changes = 0;
    for (int i = 0; i < 40; ++i) {
        const int next = chooseLevel(levels, f, k, at * (i % 2 ? 0.97 : 1.03), 1.0, level);
        if (level >= 0 && next != level) ++changes;
        level = next;
    }
    EXPECT_LE(changes, 1);
}
