#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace stripview {

Camera fitCamera(const Bounds& b, const glm::dvec3& direction, const glm::dvec3& up, double fovY,
                 double aspect) {
    Camera c;
    c.fovY = fovY;
    c.up = up;
    if (b.empty()) return c;
    // View basis: f from the target towards the eye, right and true up across the view.
    const glm::dvec3 f = glm::normalize(direction);
    glm::dvec3 right = glm::cross(-f, up);
    if (glm::length(right) < 1e-9) right = glm::cross(-f, glm::dvec3(0, 1, 0));
    right = glm::normalize(right);
    const glm::dvec3 upView = glm::cross(right, -f);
    glm::dvec3 corners[8];
    for (int i = 0; i < 8; ++i)
        corners[i] = glm::dvec3(i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z);
    // Centre the box across the view, then back off until every corner is inside the frustum.
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const glm::dvec3& p : corners) {
        const glm::dvec3 v = p - b.centre();
        x0 = std::min(x0, glm::dot(v, right));
        x1 = std::max(x1, glm::dot(v, right));
        y0 = std::min(y0, glm::dot(v, upView));
        y1 = std::max(y1, glm::dot(v, upView));
    }
    c.target = b.centre() + right * (x0 + x1) / 2.0 + upView * (y0 + y1) / 2.0;
    const double tanY = std::tan(glm::radians(fovY) / 2), tanX = tanY * aspect;
    double distance = 0;
    for (const glm::dvec3& p : corners) {
        const glm::dvec3 v = p - c.target;
        const double z = glm::dot(v, f);
        distance = std::max({distance, z + std::abs(glm::dot(v, right)) / tanX, z + std::abs(glm::dot(v, upView)) / tanY});
    }
    distance = std::max(distance * 1.06, 1e-9);  // a small margin around the scene
    c.eye = c.target + f * distance;
    const double r = std::max(b.radius(), 1e-9);
    c.nearPlane = std::max(distance - 2 * r, distance * 1e-3);
    c.farPlane = distance + 2 * r;
    return c;
}

namespace {

// fitCamera's margin: the scene's extent shrunk by this inside the rectangle.
constexpr double kFitMargin = 1.06;

// Of one picture axis: the distance at which the points' across coordinates a (and towards
// the eye w) fit between NDC n0 < n1 (tanHalf: of that axis' half field of view), and the
// camera's offset across there. A point at depth z = d - w lies at NDC (a - s) / (z tanHalf):
// n0 z T <= a - s <= n1 z T is linear in (s, d), so the least d is in closed form.
struct AxisFit {
    double distance = 0, lo = 0, hi = 0;  // at a distance d the offset s may lie in [hi - n1 T d, lo - n0 T d]
};
AxisFit axisFit(const std::vector<glm::dvec3>& local, int axis, double tanHalf, double n0, double n1) {
    AxisFit r;
    double hi = -1e300, lo = 1e300;  // max(a + n1 T w), min(a + n0 T w)
    for (const glm::dvec3& v : local) {
        hi = std::max(hi, v[axis] + n1 * tanHalf * v.z);
        lo = std::min(lo, v[axis] + n0 * tanHalf * v.z);
    }
    r.distance = (hi - lo) / ((n1 - n0) * tanHalf);
    r.hi = hi;
    r.lo = lo;
    return r;
}

// The rectangle as NDC ranges (y up), shrunk by the margin about its centre.
void ndcRange(const PictureRect& rect, double& x0, double& x1, double& y0, double& y1) {
    const double cx = rect.x0 + rect.x1 - 1, cy = 1 - (rect.y0 + rect.y1);
    const double hx = (rect.x1 - rect.x0) / kFitMargin, hy = (rect.y1 - rect.y0) / kFitMargin;
    x0 = cx - hx, x1 = cx + hx, y0 = cy - hy, y1 = cy + hy;
}

}  // namespace

FitPoints fitPoints(const std::vector<glm::dvec3>& points, const glm::dvec3& direction, const glm::dvec3& up) {
    FitPoints p;
    p.up = up;
    p.f = glm::normalize(direction);
    glm::dvec3 right = glm::cross(-p.f, up);
    if (glm::length(right) < 1e-9) right = glm::cross(-p.f, glm::dvec3(0, 1, 0));
    p.right = glm::normalize(right);
    p.upView = glm::cross(p.right, -p.f);
    Bounds b;
    for (const glm::dvec3& q : points) b.add(q);
    p.origin = b.empty() ? glm::dvec3(0.0) : b.centre();
    p.local.reserve(points.size());
    for (const glm::dvec3& q : points) {
        const glm::dvec3 v = q - p.origin;
        p.local.push_back({glm::dot(v, p.right), glm::dot(v, p.upView), glm::dot(v, p.f)});
    }
    return p;
}

double fitDistance(const FitPoints& p, double fovY, double aspect, const PictureRect& rect) {
    if (rect.x1 <= rect.x0 || rect.y1 <= rect.y0) return 1e300;
    if (p.local.empty()) return 0;
    double x0, x1, y0, y1;
    ndcRange(rect, x0, x1, y0, y1);
    const double tanY = std::tan(glm::radians(fovY) / 2), tanX = tanY * aspect;
    double front = -1e300;  // the nearest point must stay in front of the eye
    for (const glm::dvec3& v : p.local) front = std::max(front, v.z);
    return std::max({axisFit(p.local, 0, tanX, x0, x1).distance, axisFit(p.local, 1, tanY, y0, y1).distance,
                     front + 1e-9 * (1 + std::abs(front))});
}

Camera fitCameraInto(const FitPoints& p, double fovY, double aspect, const PictureRect& rect, double radius) {
    Camera c;
    c.fovY = fovY;
    c.up = p.up;
    const double d = std::max(fitDistance(p, fovY, aspect, rect), 1e-9);
    double x0, x1, y0, y1;
    ndcRange(rect, x0, x1, y0, y1);
    const double tanY = std::tan(glm::radians(fovY) / 2), tanX = tanY * aspect;
    // The offsets allowed at d: [hi - n1 T d, lo - n0 T d] per axis; the middle of each.
    const AxisFit ax = axisFit(p.local, 0, tanX, x0, x1), ay = axisFit(p.local, 1, tanY, y0, y1);
    const double s = 0.5 * ((ax.hi - x1 * tanX * d) + (ax.lo - x0 * tanX * d));
    const double t = 0.5 * ((ay.hi - y1 * tanY * d) + (ay.lo - y0 * tanY * d));
    c.target = p.origin + p.right * s + p.upView * t;
    c.eye = c.target + p.f * d;
    const double r = std::max(radius, 1e-9);
    c.nearPlane = std::max(d - 2 * r, d * 1e-3);
    c.farPlane = d + 2 * r;
    return c;
}

bool projectToPicture(const Camera& c, double aspect, const glm::dvec3& point, glm::dvec2& at) {
    const glm::dvec3 f = glm::normalize(c.target - c.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(f, c.up)), up = glm::cross(right, f);
    const glm::dvec3 v = point - c.eye;
    const double z = glm::dot(v, f);
    if (z <= 0) return false;
    const double tanY = std::tan(glm::radians(c.fovY) / 2), tanX = tanY * aspect;
    at = {0.5 + 0.5 * glm::dot(v, right) / (z * tanX), 0.5 - 0.5 * glm::dot(v, up) / (z * tanY)};
    return true;
}

Orbit orbitFrom(const Camera& c, double sceneRadius) {
    Orbit o;
    const glm::dvec3 d = c.eye - c.target;
    o.target = c.target;
    o.distance = std::max(glm::length(d), 1e-12);
    o.yaw = std::atan2(d.y, d.x);
    o.pitch = std::asin(std::clamp(d.z / o.distance, -1.0, 1.0));
    // A view straight down (or up) has no yaw of its own: take it from the up vector, so the
    // first drag does not turn the picture, and stay off the pole where z-up lookAt fails.
    if (std::abs(o.pitch) > 1.55) {
        const glm::dvec3 u = o.pitch > 0 ? -c.up : c.up;
        if (std::hypot(u.x, u.y) > 1e-9) o.yaw = std::atan2(u.y, u.x);
        o.pitch = std::clamp(o.pitch, -1.55, 1.55);
    }
    o.fovY = c.fovY;
    o.radius = std::max(sceneRadius, 1e-12);
    return o;
}

Camera cameraFrom(const Orbit& o) {
    Camera c;
    c.target = o.target;
    c.eye = o.target + o.distance * glm::dvec3(std::cos(o.pitch) * std::cos(o.yaw), std::cos(o.pitch) * std::sin(o.yaw),
                                               std::sin(o.pitch));
    c.up = {0, 0, 1};
    c.fovY = o.fovY;
    c.nearPlane = std::max(o.distance - 2 * o.radius, o.distance * 1e-3);
    c.farPlane = o.distance + 2 * o.radius;
    return c;
}

void orbitRotate(Orbit& o, double dx, double dy) {
    o.yaw -= dx * M_PI;
    // Stop short of the poles, where z-up orbiting flips.
    o.pitch = std::clamp(o.pitch + dy * M_PI, -1.55, 1.55);
}

void orbitPan(Orbit& o, double dx, double dy) {
    const Camera c = cameraFrom(o);
    const glm::dvec3 forward = glm::normalize(c.target - c.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, c.up));
    const glm::dvec3 up = glm::cross(right, forward);
    // A drag across the whole view height moves the target by the visible height.
    const double visible = 2 * o.distance * std::tan(glm::radians(o.fovY) / 2);
    o.target += (-dx * right + dy * up) * visible;
}

void orbitDolly(Orbit& o, double steps) { o.distance *= std::pow(0.9, steps); }

glm::mat4 viewMatrix(const Camera& c, const glm::dvec3& origin) {
    return glm::mat4(glm::lookAt(c.eye - origin, c.target - origin, c.up));
}

glm::mat4 projectionMatrix(const Camera& c, double aspect) {
    return glm::mat4(glm::perspective(glm::radians(c.fovY), aspect, c.nearPlane, c.farPlane));
}

}  // namespace stripview
