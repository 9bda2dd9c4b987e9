// The demo's pins coloured by their own field (issue 32, item 5), read back: each pin pixel's
// colour is the colour map's at its body's contact force (the body under it found by the
// colour-ID pass), the most loaded pins the map's top colour; and the second colour bar is in
// the picture, off the model (viewer/picture_layout.hpp), in `render` too.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "chain/demo_chain.hpp"
#include "image/colormap.hpp"
#include "image/image.hpp"
#include "render/render_target.hpp"
#include "support/gl_context.hpp"
#include "support/run_process.hpp"
#include "support/small_demo.hpp"
#include "viewer/viewer.hpp"
#include "viewer/viewer_model.hpp"

using namespace stripview;

namespace body_field_gl {

constexpr int kW = 320, kH = 200;

// No torque ripple: the tight span's pins carry 2 x 1500 N, a round tick, so the colour range
// (widened to round ticks) ends at their force and they take the map's top colour.
DemoParams forces() {
    DemoParams p = stripview::test::smallDemo(4, true);
    p.pinForces = true;
    p.torqueRipple = 0;
    return p;
}

// The map position t in 0..1 whose colour c best explains pixel p as k c + s (1, 1, 1), the
// strip shader's lighting (a diffuse factor, a white specular part), k > 0, s >= 0.
double bestFit(ColorMap map, const glm::dvec3& p) {
    double best = -1, bestError = 1e300;
    for (int i = 0; i <= 128; ++i) {
        const double t = i / 128.0;
        const glm::dvec3 c(sampleColorMap(map, float(t)));
        // Least squares in (k, s): [c.c c.1; c.1 3] [k s] = [c.p 1.p].
        const double cc = glm::dot(c, c), c1 = c.x + c.y + c.z, cp = glm::dot(c, p), p1 = p.x + p.y + p.z;
        const double det = cc * 3 - c1 * c1;
        double k = (cp * 3 - c1 * p1) / det, s = (cc * p1 - c1 * cp) / det;
        if (s < 0) s = 0, k = cp / cc;
        if (k <= 0) continue;
        const glm::dvec3 r = k * c + glm::dvec3(s) - p;
        const double e = glm::dot(r, r);
        if (e < bestError) bestError = e, best = t;
    }
    return best;
}

glm::dvec3 rgb(const Image& img, int x, int y) {
    const uint8_t* q = pixelAt(img, x, y);
    return glm::dvec3(q[0], q[1], q[2]) / 255.0;
}

}  // namespace body_field_gl

using namespace body_field_gl;

TEST(BodyFieldGl, PinPixelsTakeTheMapColourOfTheirForce) {
    const auto t0 = std::chrono::steady_clock::now();
    platform::Surface context = stripview::test::headlessContext(kW, kH);
    const GlCaps caps = detectCaps(context.procAddress());
    RenderTarget target(caps, kW, kH, 1);
    Viewer viewer(context.procAddress(), {});
    // Plates grey and sheaves off: every coloured pixel is a pin's. No antialiasing: a pixel
    // is one body's.
    ASSERT_EQ(viewer.setState("field=0&pulleys=off&legend=0&aa=off&view=top&bodyfield=1"), "");
    viewer.open(std::make_unique<DemoChain>(forces()), "demo");
    viewer.finishScan();
    viewer.drawAtRest({target.framebuffer(), kW, kH});
    const Image coloured = target.readPixels();
    const FieldStyle range = viewer.model().frame().scene.bodies.field;
    ASSERT_TRUE(viewer.model().frame().scene.bodies.fieldColors);
    const std::vector<BodyPose> poses = viewer.model().frame().scene.bodies.draw.poses;
    double hi = 0;
    for (const BodyPose& p : poses) hi = std::max(hi, p.field);
    ASSERT_EQ(hi, range.max) << "the top of the range is some pin's";

    // Which pixels are whose: the colour-ID pass, at pin pixels (those unlike the plain grey).
    int checked = 0, near = 0, top = 0, topNear = 0;
    double worst = 0;
    for (int y = 2; y < kH - 2; y += 2)
        for (int x = 2; x < kW - 2; x += 2) {
            const glm::dvec3 p = rgb(coloured, x, y);
            const double spread = std::max({p.x, p.y, p.z}) - std::min({p.x, p.y, p.z});
            if (spread < 0.12) continue;  // grey plates, white background
            viewer.pick(x, y);
            const int body = viewer.status().pickedBody;
            if (body < 0) continue;
            const double t = std::clamp((poses[size_t(body)].field - range.min) / (range.max - range.min), 0.0, 1.0);
            const double fit = bestFit(range.map, p);
            ++checked;
            near += std::abs(fit - t) < 0.12;
            worst = std::max(worst, std::abs(fit - t));
            if (t > 0.95) ++top, topNear += fit > 0.85;
            if (checked >= 120) goto done;
        }
done:
    std::printf("%d pin pixels: %d within 0.12 of their force's place on the map (worst %.2f), %d of %d top ones "
                "in the top colours; %.1f s\n",
                checked, near, worst, topNear, top,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_GT(checked, 30);
    EXPECT_GE(near, checked * 9 / 10);
    ASSERT_GT(top, 3) << "some pixels of the most loaded pins";
    EXPECT_GE(topNear, top * 9 / 10);

    // Off: the same pins in plain steel, none of them in the map's colours.
    viewer.set("bodyfield", "0");
    viewer.drawAtRest({target.framebuffer(), kW, kH});
    const Image plain = target.readPixels();
    int colourful = 0;
    for (size_t i = 0; i < plain.rgba.size(); i += 4)
        colourful += std::max({plain.rgba[i], plain.rgba[i + 1], plain.rgba[i + 2]}) -
                         std::min({plain.rgba[i], plain.rgba[i + 1], plain.rgba[i + 2]}) >= 31;
    EXPECT_EQ(colourful, 0);
}

TEST(BodyFieldGl, TheSecondBarIsInThePictureAndOffTheModel) {
    const auto t0 = std::chrono::steady_clock::now();
    platform::Surface context = stripview::test::headlessContext(64, 64);
    Viewer viewer(context.procAddress(), {});
    ASSERT_EQ(viewer.setState("samples=1&bodyfield=1"), "");
    viewer.open(std::make_unique<DemoChain>(forces()), "demo");
    viewer.finishScan();
    const int sizes[][2] = {{640, 360}, {320, 180}};
    for (const auto& size : sizes) {
        const int w = size[0], h = size[1];
        viewer.set("legend", "1");
        viewer.set("view", "iso");  // fitted at this size
        const Image a = viewer.screenshot(w, h, false, true);
        const Legend drawn = viewer.model().drawnLegend(viewer.model().frame().legend);
        viewer.set("legend", "0");  // the same camera: the mask of the model
        const Image b = viewer.screenshot(w, h, false, true);
        const std::vector<LegendBox> boxes = legendBoxes(drawn, w, h);
        int onModel = 0, inBodyBar = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const uint8_t *pa = pixelAt(a, x, y), *pb = pixelAt(b, x, y);
                const bool overlay = std::abs(pa[0] - pb[0]) > 2 || std::abs(pa[1] - pb[1]) > 2 || std::abs(pa[2] - pb[2]) > 2;
                const bool model = !(pb[0] > 252 && pb[1] > 252 && pb[2] > 252);
                onModel += overlay && model;
                if (boxes.size() == 3 && overlay && x >= boxes[2].x0 && x < boxes[2].x1 && y >= boxes[2].y0 &&
                    y < boxes[2].y1)
                    ++inBodyBar;
            }
        std::printf("%dx%d: model %.0f%% of its fit without overlays, %zu legend boxes, %d pixels of the bodies' bar\n",
                    w, h, 100 * viewer.model().modelScale(), boxes.size(), inBodyBar);
        EXPECT_EQ(onModel, 0) << w << "x" << h << ": legend pixels on the model";
        if (w >= 640) {
            ASSERT_EQ(boxes.size(), 3u) << "lines, the plates' bar, the bodies' bar";
            EXPECT_EQ(drawn.bodies.title, "contact force [N]");
            // Its colours and text over the picture (its white paper may lie on white).
            EXPECT_GT(inBodyBar, (boxes[2].x1 - boxes[2].x0) * (boxes[2].y1 - boxes[2].y0) / 10);
        }
    }
    std::printf("%.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

TEST(BodyFieldGl, RenderColoursTheDemoPinsFromAFile) {
    const std::string run = stripview::test::scratch("body-field.svr"), a = stripview::test::scratch("body-field.png"),
                      b = stripview::test::scratch("body-plain.png");
    ASSERT_EQ(stripview::test::runStripview("demo --links 50 --across 2 --frames 4 --pin-forces -o " + run).status, 0);
    const std::string size = " --width 320 --height 200 --no-legend --no-field --pulleys off";
    auto r = stripview::test::runStripview("render " + run + " --body-field" + size + " -o " + a);
    ASSERT_EQ(r.status, 0) << r.err;
    r = stripview::test::runStripview("render " + run + size + " -o " + b);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image ca = readPng(a), cb = readPng(b);
    // The pins change colour, the plates do not: the tight span's pins high on the map, the
    // slack span's low.
    int changed = 0, high = 0, low = 0;
    for (int y = 0; y < ca.height; ++y)
        for (int x = 0; x < ca.width; ++x) {
            const glm::dvec3 p = rgb(ca, x, y), q = rgb(cb, x, y);
            if (glm::length(p - q) <= 0.1) continue;
            ++changed;
            const double t = bestFit(ColorMap::Viridis, p);
            high += t > 0.6;
            low += t >= 0 && t < 0.3;
        }
    std::printf("render: %d pin pixels changed, %d high on the map, %d low\n", changed, high, low);
    EXPECT_GT(changed, 200);
    EXPECT_GT(high, 20);
    EXPECT_GT(low, 20);
}
