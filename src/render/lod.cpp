#include "render/lod.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stripview {

LodLevel lodLevel(const Mesh& mesh, double l, double outlineError) {
    std::vector<double> xs;
    xs.reserve(mesh.positions.size());
    LodLevel lv;
    for (const glm::vec3& p : mesh.positions) {
        xs.push_back(p.x);
        lv.sectionRadius = std::max(lv.sectionRadius, std::hypot(double(p.y), double(p.z)));
    }
    std::sort(xs.begin(), xs.end());
    const double tol = 1e-6 * l, half = l / 2;
    for (size_t i = 1; i < xs.size(); ++i) {
        const double gap = xs[i] - xs[i - 1];
        if (gap <= tol) continue;
        lv.column = std::max(lv.column, gap / l);
        if (xs[i - 1] >= -half - tol && xs[i] <= half + tol) lv.middleColumn = std::max(lv.middleColumn, gap / l);
    }
    lv.outlineError = outlineError;
    return lv;
}

double levelError(const LodLevel& level, const StripFrame<double>& f, const DeformOptions& kinematics) {
    const double dp = kinematics.rigidEnds ? level.middleColumn : level.column;
    const double bend = f.chord.L * std::max(std::abs(4 * f.du0 + 2 * f.du1), std::abs(2 * f.du0 + 4 * f.du1));
    const double twist = level.sectionRadius * f.dphi * f.dphi;
    return (bend + twist) * dp * dp / 8 + level.outlineError;
}

double fieldError(const LodLevel& level, const StripFrame<double>& f, const DeformOptions& kinematics, double range) {
    const double dp = kinematics.rigidEnds ? level.middleColumn : level.column;
    // f'' of the Hermite cubic (f0, g0, f1, g1) is linear in p: largest at an end.
    const double a = std::abs(-6 * f.f0 - 4 * f.g0 + 6 * f.f1 - 2 * f.g1);
    const double b = std::abs(6 * f.f0 + 2 * f.g0 - 6 * f.f1 + 4 * f.g1);
    return std::max(a, b) * dp * dp / 8 / range;
}

LodScale lodScale(const glm::mat4& projection, const glm::mat4& modelView, const glm::ivec2& viewport) {
    LodScale s;
    s.modelView = modelView;
    if (viewport.x <= 0 || viewport.y <= 0) return s;
    // Pixels per unit of x_eye at clip w = 1: half the viewport times the projection's scale.
    s.sx = 0.5 * viewport.x * std::abs(projection[0][0]);
    s.sy = 0.5 * viewport.y * std::abs(projection[1][1]);
    s.w1 = projection[2][3];
    s.w0 = projection[3][3];
    s.valid = true;
    return s;
}

double pixelsPerMetre(const LodScale& s, const glm::dvec3& centre, double radius) {
    if (!s.valid) return std::numeric_limits<double>::infinity();
    const glm::mat4& m = s.modelView;
    const double z = m[0][2] * centre.x + m[1][2] * centre.y + m[2][2] * centre.z + m[3][2];
    // The eye looks down -z: the sphere's nearest point is at z + radius; its w there the
    // smallest, so the scale the largest over the sphere.
    const double w = s.w1 * (z + (s.w1 < 0 ? radius : -radius)) + s.w0;
    if (!(w > 1e-9)) return std::numeric_limits<double>::infinity();
    return std::max(s.sx, s.sy) / w;
}

double lodTolerance(double lengthPixels, double floorPixels, double errorLength, double maxPixels) {
    if (!(lengthPixels > 0) || !std::isfinite(lengthPixels)) return floorPixels;
    return std::max(floorPixels, std::min(maxPixels, errorLength / lengthPixels));
}

int chooseLevel(const std::vector<LodLevel>& levels, const StripFrame<double>& f, const DeformOptions& kinematics,
                double ppm, double tolerance, int previous, double fieldRange) {
    const int n = int(levels.size());
    if (n <= 1 || !std::isfinite(ppm)) return 0;
    // In units of the tolerance: the larger of the geometric and the colour error.
    auto error = [&](int k) {
        const LodLevel& lv = levels[size_t(k)];
        const double geometric = levelError(lv, f, kinematics) * ppm;
        if (!(fieldRange > 0)) return geometric;
        return std::max(geometric, fieldError(lv, f, kinematics, fieldRange) / kFieldTolerance * tolerance);
    };
    int k = std::clamp(previous < 0 ? n - 1 : previous, 0, n - 1);
    if (previous < 0) {  // a first choice: the coarsest within the tolerance
        while (k > 0 && error(k) > tolerance) --k;
        return k;
    }
    if (error(k) > tolerance) {
        while (k > 0 && error(k) > tolerance) --k;
        return k;
    }
    while (k + 1 < n && error(k + 1) <= kCoarsen * tolerance) ++k;
    return k;
}

}  // namespace stripview
