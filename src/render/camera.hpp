// A look-at camera in double (chain coordinates are large next to the deformations), and
// fitting it to a scene's bounds. The renderer subtracts a scene origin before going to
// float, so view matrices are built relative to that origin.
//
// A fit into part of the picture (the rest taken by a legend, viewer/picture_layout.hpp):
//   const FitPoints pts = fitPoints(points, direction, up);        // once per view direction
//   const double d = fitDistance(pts, 30, aspect, {0, 0.2, 0.8, 1}); // how far it must be
//   Camera c = fitCameraInto(pts, 30, aspect, {0, 0.2, 0.8, 1}, radius);
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace stripview {

struct Bounds {
    glm::dvec3 lo{1e300}, hi{-1e300};
    void add(const glm::dvec3& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
    void add(const Bounds& b) { if (!b.empty()) { add(b.lo); add(b.hi); } }
    bool empty() const { return lo.x > hi.x; }
    glm::dvec3 centre() const { return (lo + hi) * 0.5; }
    double radius() const { return empty() ? 0.0 : 0.5 * glm::length(hi - lo); }
};

struct Camera {
    glm::dvec3 eye{0, -3, 2}, target{0, 0, 0}, up{0, 0, 1};
    double fovY = 30;  // degrees
    double nearPlane = 0.01, farPlane = 100;
};

// Looks at the bounds' centre from `direction` (target -> eye) so that the bounding sphere
// fills the view of the given aspect, with a small margin.
Camera fitCamera(const Bounds& b, const glm::dvec3& direction, const glm::dvec3& up, double fovY,
                 double aspect);

// A rectangle of the picture as fractions of its width and height from its top left.
struct PictureRect {
    double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
    bool whole() const { return x0 <= 0 && y0 <= 0 && x1 >= 1 && y1 >= 1; }
    bool operator==(const PictureRect& o) const { return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1; }
};

// Points in the view basis of a direction (target -> eye) and up, as fitCamera makes it: per
// point (across to the right, up the view, towards the eye) from `origin`.
struct FitPoints {
    glm::dvec3 origin{0.0}, f{0, 0, 1}, right{1, 0, 0}, upView{0, 1, 0}, up{0, 0, 1};
    std::vector<glm::dvec3> local;
};
FitPoints fitPoints(const std::vector<glm::dvec3>& points, const glm::dvec3& direction, const glm::dvec3& up);
// The distance (along the direction, from the plane through `origin`) at which every point
// lies inside `rect` of the picture, with fitCamera's margin; the camera is moved across the
// view (never turned) to centre them there. Infinity for an empty rectangle, 0 without points.
double fitDistance(const FitPoints& p, double fovY, double aspect, const PictureRect& rect);
// The camera of that fit: the view direction and up of `p`, near and far around `radius`.
Camera fitCameraInto(const FitPoints& p, double fovY, double aspect, const PictureRect& rect, double radius);
// Where `point` lies in the picture of `c` (fractions from its top left); false behind the eye.
bool projectToPicture(const Camera& c, double aspect, const glm::dvec3& point, glm::dvec2& at);

// View matrix with the scene origin moved to 0 (what the shader's positions are relative to).
glm::mat4 viewMatrix(const Camera& c, const glm::dvec3& origin);
glm::mat4 projectionMatrix(const Camera& c, double aspect);

// An orbit around a target (three.js OrbitControls convention, as the web viewer): drag with
// the left button orbits, with the right button (or shift + left) pans, the wheel dollies.
// z is up; yaw about z, pitch above the xy plane, both in radians.
struct Orbit {
    glm::dvec3 target{0.0};
    double distance = 1, yaw = 0, pitch = 0.5;
    double fovY = 30;
    double radius = 1;  // of the scene, for the near and far planes
};

Orbit orbitFrom(const Camera& c, double sceneRadius);
Camera cameraFrom(const Orbit& o);
// dx, dy: pointer motion as a fraction of the view height.
void orbitRotate(Orbit& o, double dx, double dy);
void orbitPan(Orbit& o, double dx, double dy);
// steps > 0 moves closer (each step 10%).
void orbitDolly(Orbit& o, double steps);

}  // namespace stripview
