// The picture layout (viewer/picture_layout.hpp) without GL: a fit into part of the picture
// puts every point there, the whole-picture fit stays when nothing is under the legend, and
// a legend too big for the picture shrinks or leaves parts out rather than cover the model.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/camera.hpp"
#include "viewer/picture_layout.hpp"

using namespace stripview;

namespace picture_layout_test {

// A flat chain-like loop of points in the xy plane, 0.3 x 0.1.
std::vector<glm::dvec3> loop() {
    std::vector<glm::dvec3> p;
    for (int i = 0; i < 200; ++i) {
        const double a = i * 2 * M_PI / 200;
        p.push_back({0.15 * std::cos(a), 0.05 * std::sin(a), 0.01 * (i % 2)});
    }
    return p;
}

// The points' extent in the picture of `c` (fractions).
PictureRect extent(const std::vector<glm::dvec3>& points, const Camera& c, double aspect) {
    PictureRect r{1e9, 1e9, -1e9, -1e9};
    for (const glm::dvec3& p : points) {
        glm::dvec2 at;
        EXPECT_TRUE(projectToPicture(c, aspect, p, at));
        r.x0 = std::min(r.x0, at.x), r.y0 = std::min(r.y0, at.y), r.x1 = std::max(r.x1, at.x), r.y1 = std::max(r.y1, at.y);
    }
    return r;
}

LayoutInput input(int w, int h) {
    LayoutInput in;
    in.points = loop();
    in.direction = {0.35, -0.75, 1.0};
    in.width = w;
    in.height = h;
    in.radius = 0.2;
    in.plain = fitCamera([&] { Bounds b; for (auto& p : in.points) b.add(p); return b; }(), in.direction, in.up, 30,
                         double(w) / h);
    return in;
}

bool anyUnder(const std::vector<glm::dvec3>& points, const Camera& c, int w, int h, const std::vector<LegendBox>& boxes) {
    for (const glm::dvec3& p : points) {
        glm::dvec2 at;
        if (!projectToPicture(c, double(w) / h, p, at)) continue;
        for (const LegendBox& b : boxes)
            if (at.x * w >= b.x0 && at.x * w < b.x1 && at.y * h >= b.y0 && at.y * h < b.y1) return true;
    }
    return false;
}

}  // namespace picture_layout_test

using namespace picture_layout_test;

TEST(PictureLayout, AFitIntoPartOfThePictureKeepsEveryPointThereAndFillsIt) {
    const std::vector<glm::dvec3> points = loop();
    const FitPoints p = fitPoints(points, {0.35, -0.75, 1.0}, {0, 0, 1});
    const double aspect = 16.0 / 9;
    for (const PictureRect& rect : {PictureRect{}, PictureRect{0, 0.3, 1, 1}, PictureRect{0.5, 0, 1, 0.6},
                                    PictureRect{0.1, 0.2, 0.4, 0.9}}) {
        const Camera c = fitCameraInto(p, 30, aspect, rect, 0.2);
        const PictureRect e = extent(points, c, aspect);
        EXPECT_GE(e.x0, rect.x0 - 1e-9);
        EXPECT_GE(e.y0, rect.y0 - 1e-9);
        EXPECT_LE(e.x1, rect.x1 + 1e-9);
        EXPECT_LE(e.y1, rect.y1 + 1e-9);
        // Tight along one axis: the margin (1.06) alone between the points and the rectangle.
        const double fx = (e.x1 - e.x0) / (rect.x1 - rect.x0), fy = (e.y1 - e.y0) / (rect.y1 - rect.y0);
        EXPECT_NEAR(std::max(fx, fy), 1 / 1.06, 1e-6);
        EXPECT_NEAR(glm::dot(glm::normalize(c.eye - c.target), p.f), 1, 1e-9) << "the view is not turned";
    }
}

TEST(PictureLayout, TheWholePictureFitStaysWhenNothingIsUnderTheOverlays) {
    LayoutInput in = input(640, 360);
    in.reserved = {{0, 0, 20, 20}};  // a corner the loop does not reach
    ASSERT_FALSE(anyUnder(in.points, in.plain, 640, 360, in.reserved));
    const PictureLayout l = layoutPicture(in);
    EXPECT_TRUE(l.area.whole());
    EXPECT_EQ(l.camera.eye, in.plain.eye);
    EXPECT_EQ(l.modelScale, 1);
}

TEST(PictureLayout, TheModelIsFittedBesideWhatCoversIt) {
    LayoutInput in = input(640, 360);
    const PictureRect e = extent(in.points, in.plain, 640.0 / 360);
    in.reserved = {{int(e.x1 * 640) - 40, int(e.y0 * 360), 640, int(e.y1 * 360) + 1}};  // over the loop's right end
    ASSERT_TRUE(anyUnder(in.points, in.plain, 640, 360, in.reserved));
    const PictureLayout l = layoutPicture(in);
    EXPECT_FALSE(l.area.whole());
    EXPECT_FALSE(anyUnder(in.points, l.camera, 640, 360, in.reserved));
    // Smaller than in the whole picture: the distance of the fit beside the box is larger.
    const FitPoints p = fitPoints(in.points, in.direction, in.up);
    EXPECT_GT(glm::length(l.camera.eye - l.camera.target), fitDistance(p, 30, 640.0 / 360, {}));
    EXPECT_EQ(l.modelScale, 1) << "a reserved box does not shrink: nothing gave way";
}

TEST(PictureLayout, ALegendTooBigForThePictureShrinksOrLeavesPartsOut) {
    Legend legend;
    legend.title = "stress [MPa]";
    legend.min = 0, legend.max = 500;
    legend.lines = {"zoom 106.9x (auto)", "t = 0.0000 s", "1000 plates"};
    legend.fontScale = 3;  // the text three times its size in a small picture
    LayoutInput in = input(320, 180);
    in.legends = {&legend};
    const PictureLayout l = layoutPicture(in);
    EXPECT_FALSE(l.legend == LegendFit{}) << "drawn as it is";
    EXPECT_GE(l.modelScale, kKeepModel);
    EXPECT_FALSE(anyUnder(in.points, l.camera, 320, 180, legendBoxes(shrunkLegend(legend, l.legend), 320, 180)));
    // The same legend at its own size in a big picture: all of it.
    legend.fontScale = 1;
    LayoutInput big = input(1920, 1080);
    big.legends = {&legend};
    EXPECT_TRUE(layoutPicture(big).legend == LegendFit{});
}
