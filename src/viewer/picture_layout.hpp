// Where a picture's overlays go and where the model goes: the legend's boxes (image/legend.hpp:
// the text lines top left, the colour bar top right) and any room a front end keeps for
// itself (the page's HTML legend), and the camera fit that frames the model in the rest.
// GL-free, one layout for every picture: ViewerModel fits with it (render, video frames, the
// native and headless viewer, the page), the drawer draws the legend as it chose.
//
// The rule (docs/rendering.md, "Legend and text"): the fit into the whole picture is kept
// when no point of the model lies under an overlay; else the model is fitted into the
// largest free rectangle beside the overlays, if it keeps at least kKeepModel of its size
// there (against its fit beside the reserved boxes alone, which do not shrink); else the
// text is drawn smaller (3/4, then 1/2), then without the text lines, then without the
// colour bar, until it does.
//
// How to use:
//   LayoutInput in;
//   in.points = sceneFitPoints(scene); in.direction = ...; in.width = 640; in.height = 360;
//   in.legends = {&frame.legend}; in.plain = sceneCamera(scene);
//   const PictureLayout l = layoutPicture(in);
//   camera = l.camera; drawn = shrunkLegend(frame.legend, l.legend);
#pragma once

#include <vector>

#include "image/legend.hpp"
#include "render/camera.hpp"

namespace stripview {

// The least size (along the picture, against the fit into the whole of it) the model keeps
// beside a legend of full size; a smaller one shrinks or leaves out parts of the legend.
constexpr double kKeepModel = 0.75;

struct LayoutInput {
    std::vector<glm::dvec3> points;     // what is to stay clear of the overlays (sceneFitPoints)
    glm::dvec3 direction{0, -1, 0}, up{0, 0, 1};  // the fit's view (CameraSpec)
    double fovY = 30;
    double radius = 1;                  // of the scene: near and far planes
    int width = 0, height = 0;          // of one view (A's half, side by side)
    std::vector<const Legend*> legends; // laid out in each view at that size (A's, B's beside it)
    std::vector<LegendBox> reserved;    // pixels of the view a front end keeps besides
    Camera plain;                       // the fit into the whole picture (sceneCamera)
};

struct PictureLayout {
    Camera camera;
    LegendFit legend;        // how the legends are drawn (shrunkLegend)
    PictureRect area;        // where the model was fitted (whole: `plain` kept)
    double modelScale = 1;   // the model's size against its fit beside the reserved boxes alone
                             // (into the whole picture without any)
    std::vector<LegendBox> boxes;  // what the overlays take, as drawn
};
PictureLayout layoutPicture(const LayoutInput& in);

// The chain map corner's box (settings `chainmap`, viewer/map_overlay.hpp) in a picture of
// width x height: the bottom left, 45 % x 40 % (none below 200 x 150).
LegendBox chainMapBox(int width, int height);

// The largest-model fit of `points` into a rectangle of a width x height picture free of
// `boxes` (candidates: the maximal rectangles between them); whole picture without boxes.
// `distance` (optional) gets the fit's distance (fitDistance).
PictureRect freeArea(const FitPoints& points, double fovY, int width, int height, const std::vector<LegendBox>& boxes,
                     double* distance = nullptr);

}  // namespace stripview
