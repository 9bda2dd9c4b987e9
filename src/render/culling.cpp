#include "render/culling.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include <glm/gtc/quaternion.hpp>

#include "chain/body_mesh.hpp"

namespace stripview {

namespace {

// The bending deflection's Hermite weights of the slopes (spec section 5).
double h1(double p) { return p - 2 * p * p + p * p * p; }
double h3(double p) { return -p * p + p * p * p; }

}  // namespace

MeshExtent meshExtent(const Mesh& mesh, double l) {
    MeshExtent e;
    e.l = l;
    double xMax = l / 2;
    for (const glm::vec3& v : mesh.positions) {
        xMax = std::max(xMax, double(std::abs(v.x)));
        e.sectionRadius = std::max(e.sectionRadius, std::hypot(double(v.y), double(v.z)));
    }
    e.overhang = xMax - l / 2;
    // Sampled over the mesh's whole p range (the cubic continues past the pins when the ends
    // are not rigid), with a margin for what falls between samples.
    const double a = e.overhang / l;
    const int n = 512;
    for (int i = 0; i <= n; ++i) {
        const double p = -a + (1 + 2 * a) * i / n;
        e.hermite = std::max({e.hermite, std::abs(h1(p)), std::abs(h3(p))});
    }
    e.hermite *= 1.05;
    return e;
}

Frustum frustumOf(const glm::mat4& projection, const glm::mat4& modelView) {
    const glm::mat4 c = projection * modelView;
    // Gribb & Hartmann: the planes are row 4 +- rows 1..3 of the clip matrix.
    const glm::vec4 r0(c[0][0], c[1][0], c[2][0], c[3][0]), r1(c[0][1], c[1][1], c[2][1], c[3][1]),
        r2(c[0][2], c[1][2], c[2][2], c[3][2]), r3(c[0][3], c[1][3], c[2][3], c[3][3]);
    Frustum f{{r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2}};
    for (glm::vec4& p : f.planes) p /= std::max(glm::length(glm::vec3(p)), 1e-30f);
    return f;
}

bool sphereOutside(const Frustum& f, const glm::vec3& centre, float radius) {
    for (const glm::vec4& p : f.planes)
        if (glm::dot(glm::vec3(p), centre) + p.w < -radius) return true;
    return false;
}

std::vector<MeshPatch> meshPatches(const Mesh& mesh, uint32_t trianglesPerPatch) {
    const uint32_t step = 3 * std::max<uint32_t>(1, trianglesPerPatch);
    const uint32_t total = uint32_t(mesh.indices.size());
    std::vector<MeshPatch> patches;
    for (uint32_t first = 0; first < total; first += step) {
        MeshPatch p;
        p.indices = {first, std::min(step, total - first)};
        p.lo = p.hi = glm::dvec3(mesh.positions.at(mesh.indices[first]));
        std::unordered_set<uint32_t> used;
        for (uint32_t k = first; k < first + p.indices.count; ++k) {
            const glm::dvec3 v(mesh.positions.at(mesh.indices[k]));
            p.lo = glm::min(p.lo, v);
            p.hi = glm::max(p.hi, v);
            used.insert(mesh.indices[k]);
        }
        p.vertices = uint32_t(used.size());
        patches.push_back(p);
    }
    return patches;
}

namespace {

// Whether the whole box, placed at `pose`, lies beyond the plane by more than a margin for the
// shader's float arithmetic (a ten-thousandth of the box's size).
bool boxCutAway(const MeshPatch& p, const BodyPose& pose, const glm::dvec4& plane) {
    const glm::dvec3 n(plane);
    const double margin = 1e-4 * glm::length(p.hi - p.lo) * glm::length(n);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner(c & 1 ? p.hi.x : p.lo.x, c & 2 ? p.hi.y : p.lo.y, c & 4 ? p.hi.z : p.lo.z);
        if (glm::dot(n, placePoint(pose, corner)) + plane.w >= -margin) return false;
    }
    return true;
}

}  // namespace

KeptPart keptPart(const std::vector<MeshPatch>& patches, const BodyPose& pose, const glm::dvec4& plane) {
    KeptPart kept;
    for (const MeshPatch& p : patches) {
        if (boxCutAway(p, pose, plane)) continue;
        kept.vertices += p.vertices;
        IndexRange* last = kept.ranges.empty() ? nullptr : &kept.ranges.back();
        if (last && last->first + last->count == p.indices.first)
            last->count += p.indices.count;
        else
            kept.ranges.push_back(p.indices);
    }
    return kept;
}

FaceSplit splitFaces(const Mesh& mesh) {
    FaceSplit split;
    const double cone = std::cos(kWallCone);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t* tri = &mesh.indices[t];
        const glm::dvec3 a(mesh.positions[tri[0]]), b(mesh.positions[tri[1]]), c(mesh.positions[tri[2]]);
        glm::dvec3 n = glm::cross(b - a, c - a);  // outward: counter-clockwise from outside
        const double len = glm::length(n);
        int group = kOtherFaces;
        if (len > 0) {
            n /= len;
            // Flat in z within float rounding: the plane z = const, its normal +-k.
            if (std::abs(n.x) <= 1e-6 && std::abs(n.y) <= 1e-6) group = n.z > 0 ? kPlusZ : kMinusZ;
            else if (std::abs(n.y) >= cone) group = n.y > 0 ? kPlusY : kMinusY;
        }
        split.groups[group].insert(split.groups[group].end(), tri, tri + 3);
    }
    return split;
}

std::vector<uint32_t> shownIndices(const FaceSplit& split, FacesShown shown) {
    std::vector<uint32_t> out;
    for (int g = 0; g < kFaceGroups; ++g) {
        if ((g == kPlusZ && shown.z == 1) || (g == kMinusZ && shown.z == 2) || (g == kPlusY && shown.y == 1) ||
            (g == kMinusY && shown.y == 2))
            continue;
        out.insert(out.end(), split.groups[g].begin(), split.groups[g].end());
    }
    return out;
}

namespace {

// 1: the + side of `axis` (eye space, unit) is wholly turned away, 2: the - side, 0: neither;
// `bound` radians how far the sides' normals may stray from the axis.
uint8_t sideTurnedAway(const glm::dvec3& axis, const glm::dvec3& toEye, double bound) {
    if (!(bound < 1.5)) return 0;  // nothing certain near a quarter turn
    // A few hundredths more for what the bound leaves out (the exact kinematics' shear terms, float).
    const double need = std::sin(bound) + 0.03;
    const double s = glm::dot(axis, toEye);
    return s < -need ? 1 : s > need ? 2 : 0;
}

// The unit direction from `centre` (the space modelView maps from) to the eye, in eye space,
// and how far it turns over a sphere of `radius` there; false inside the sphere.
bool towardsEye(const glm::mat4& modelView, bool perspective, const glm::dvec3& centre, double radius,
                glm::dvec3& toEye, double& spread) {
    toEye = glm::dvec3(0, 0, 1);  // orthographic: the eye looks down -z everywhere
    spread = 0;
    if (!perspective) return true;
    const glm::dvec3 c = glm::dmat3(modelView) * centre + glm::dvec3(modelView[3]);
    const double d = glm::length(c);
    if (!(d > radius * 1.01)) return false;
    toEye = -c / d;
    spread = std::asin(radius / d);
    return true;
}

}  // namespace

FacesShown facesShown(const StripFrame<double>& f, const MeshExtent& e, const DeformOptions& kinematics,
                      const glm::mat4& modelView, bool perspective, const glm::dvec3& centre, double radius) {
    if (!kinematics.rigidEnds || !(f.chord.L > 0)) return {};
    glm::dvec3 toEye;
    double spread = 0;
    if (!towardsEye(modelView, perspective, centre, radius, toEye, spread)) return {};
    const glm::dmat3 rotation(modelView);
    const glm::dmat3 P = crossSection(f, 0.5, kinematics.mode).P;
    const double turn = std::abs(f.dphi) * (0.5 + e.sectionRadius / f.chord.L) + 1.25 * (std::abs(f.du0) + std::abs(f.du1));
    FacesShown shown;
    shown.z = sideTurnedAway(glm::normalize(rotation * P[2]), toEye, turn + spread);
    shown.y = sideTurnedAway(glm::normalize(rotation * P[1]), toEye, turn + spread + kWallCone);
    return shown;
}

FacesShown bodyFacesShown(const BodyPose& pose, const glm::mat4& modelView, bool perspective, const glm::dvec3& centre,
                          double radius) {
    glm::dvec3 toEye;
    double spread = 0;
    if (!towardsEye(modelView, perspective, centre, radius, toEye, spread)) return {};
    const glm::dmat3 rotation = glm::dmat3(modelView) * glm::mat3_cast(pose.orientation);
    FacesShown shown;
    shown.z = sideTurnedAway(glm::normalize(rotation[2]), toEye, spread);
    shown.y = sideTurnedAway(glm::normalize(rotation[1]), toEye, spread + kWallCone);
    return shown;
}

}  // namespace stripview
