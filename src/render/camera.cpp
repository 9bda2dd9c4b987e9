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
