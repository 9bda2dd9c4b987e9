#include "viewer/picture_layout.hpp"

#include <algorithm>
#include <cmath>

namespace stripview {

namespace {

bool overlaps(const LegendBox& a, const LegendBox& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// Whether a point of the model lies in (or at the edge of) one of the boxes for `camera`.
bool covered(const std::vector<glm::dvec3>& points, const Camera& camera, int width, int height,
             const std::vector<LegendBox>& boxes) {
    const double aspect = double(width) / height;
    for (const glm::dvec3& p : points) {
        glm::dvec2 at;
        if (!projectToPicture(camera, aspect, p, at)) continue;
        const double x = at.x * width, y = at.y * height;
        for (const LegendBox& b : boxes)
            if (x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1) return true;
    }
    return false;
}

// The legends' boxes as drawn with `fit`, a few pixels larger (the model is sampled at its
// vertices, and lines have width), and the reserved ones.
std::vector<LegendBox> boxesOf(const LayoutInput& in, const LegendFit& fit, std::vector<LegendBox>* drawn) {
    std::vector<LegendBox> boxes;
    const int gap = std::max(2, int(std::lround(std::min(in.width, in.height) * 0.01)));
    for (const Legend* l : in.legends)
        for (const LegendBox& b : legendBoxes(shrunkLegend(*l, fit), in.width, in.height)) {
            if (drawn) drawn->push_back(b);
            boxes.push_back({b.x0 - gap, b.y0 - gap, b.x1 + gap, b.y1 + gap});
        }
    for (const LegendBox& b : in.reserved) {
        if (drawn) drawn->push_back(b);
        boxes.push_back({b.x0 - gap, b.y0 - gap, b.x1 + gap, b.y1 + gap});
    }
    return boxes;
}

}  // namespace

PictureRect freeArea(const FitPoints& points, double fovY, int width, int height, const std::vector<LegendBox>& boxes,
                     double* distance) {
    const double aspect = double(width) / height;
    std::vector<int> xs0{0}, xs1{width}, ys0{0}, ys1{height};
    for (const LegendBox& b : boxes) {
        xs0.push_back(b.x1), xs1.push_back(b.x0);
        ys0.push_back(b.y1), ys1.push_back(b.y0);
    }
    PictureRect best{0, 0, 0, 0};
    double bestDistance = 1e300;
    for (int x0 : xs0)
        for (int x1 : xs1)
            for (int y0 : ys0)
                for (int y1 : ys1) {
                    x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width), y1 = std::min(y1, height);
                    if (x1 <= x0 || y1 <= y0) continue;
                    const LegendBox r{x0, y0, x1, y1};
                    if (std::any_of(boxes.begin(), boxes.end(), [&](const LegendBox& b) { return overlaps(r, b); }))
                        continue;
                    const PictureRect rect{double(x0) / width, double(y0) / height, double(x1) / width,
                                           double(y1) / height};
                    const double d = fitDistance(points, fovY, aspect, rect);
                    if (d < bestDistance) bestDistance = d, best = rect;
                }
    if (distance) *distance = bestDistance;
    return best;
}

LegendBox chainMapBox(int width, int height) {
    if (width < 200 || height < 150) return {};
    const int w = std::clamp(int(width * 0.45), 160, 640), h = std::clamp(int(height * 0.4), 120, 400);
    return {8, height - h - 8, 8 + w, height - 8};
}

PictureLayout layoutPicture(const LayoutInput& in) {
    PictureLayout out;
    out.camera = in.plain;
    if (in.width <= 0 || in.height <= 0 || in.points.empty()) return out;
    const FitPoints points = fitPoints(in.points, in.direction, in.up);
    // The size to keep is the model's beside what cannot shrink (the reserved boxes, the chain
    // map corner): the legend gives way to the model, not to them.
    double whole = fitDistance(points, in.fovY, double(in.width) / in.height, {});
    const std::vector<LegendBox> fixed = boxesOf(in, {0.5f, false, false}, nullptr);
    if (!fixed.empty()) freeArea(points, in.fovY, in.width, in.height, fixed, &whole);
    // Largest first: the legend at its size, smaller text, without the lines, without the bar.
    static const LegendFit kFits[] = {{1, true, true}, {0.75f, true, true}, {0.5f, true, true}, {0.5f, false, true},
                                      {0.5f, false, false}};
    for (const LegendFit& fit : kFits) {
        std::vector<LegendBox> drawn;
        const std::vector<LegendBox> boxes = boxesOf(in, fit, &drawn);
        out.legend = fit;
        out.boxes = drawn;
        if (boxes.empty() || !covered(in.points, in.plain, in.width, in.height, boxes)) {
            out.camera = in.plain;
            out.area = {};
            out.modelScale = 1;
            return out;
        }
        double d = 0;
        const PictureRect area = freeArea(points, in.fovY, in.width, in.height, boxes, &d);
        const double scale = d > 0 && d < 1e300 ? whole / d : 0;
        const bool last = &fit == &kFits[std::size(kFits) - 1];
        if (scale >= kKeepModel || (last && scale > 0)) {
            out.camera = fitCameraInto(points, in.fovY, double(in.width) / in.height, area, in.radius);
            out.area = area;
            out.modelScale = scale;
            return out;
        }
    }
    out.camera = in.plain;  // no room at all (reserved boxes over the whole picture)
    return out;
}

}  // namespace stripview
