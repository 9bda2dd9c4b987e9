#include "chain/results_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <algorithm>
#include <array>
#include <iterator>
#include <optional>

#include "chain/plate_mesh.hpp"
#include "chain/results_encoding.hpp"
#include "core/limits.hpp"
#include "io/input_file.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

constexpr uint64_t kMaxBytes = uint64_t(1) << 63;

std::string num(double v) { return formatValue(v, 9); }

// Little-endian by shifts, so the file reads the same on any host; one append per number
// (a byte at a time was most of a frame's encoding).
void putU32(std::string& b, uint32_t v) {
    char c[4];
    for (int i = 0; i < 4; ++i) c[i] = char((v >> (8 * i)) & 0xff);
    b.append(c, 4);
}
void putU64(std::string& b, uint64_t v) {
    char c[8];
    for (int i = 0; i < 8; ++i) c[i] = char((v >> (8 * i)) & 0xff);
    b.append(c, 8);
}
void putF64(std::string& b, double v) {
    uint64_t u;
    std::memcpy(&u, &v, 8);
    putU64(b, u);
}
void putF32(std::string& b, float v) {
    uint32_t u;
    std::memcpy(&u, &v, 4);
    putU32(b, u);
}
void putString(std::string& b, const std::string& s) {
    putU32(b, uint32_t(s.size()));
    b += s;
}

uint32_t getU32(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
uint64_t getU64(const unsigned char* p) { return uint64_t(getU32(p)) | uint64_t(getU32(p + 4)) << 32; }
double getF64(const unsigned char* p) {
    const uint64_t u = getU64(p);
    double v;
    std::memcpy(&v, &u, 8);
    return v;
}
float getF32(const unsigned char* p) {
    const uint32_t u = getU32(p);
    float v;
    std::memcpy(&v, &u, 4);
    return v;
}

const char* const kStateFields[] = {"A.x", "A.y", "A.z", "B.x", "B.y", "B.z", "phi0",
                                    "phi1", "du0", "du1", "f0",  "g0",  "f1",  "g1"};

void stateValues(const StripState& s, double v[14]) {
    const double a[14] = {s.A.x, s.A.y, s.A.z, s.B.x, s.B.y, s.B.z, s.phi0,
                          s.phi1, s.du0, s.du1, s.f0,  s.g0,  s.f1,  s.g1};
    std::memcpy(v, a, sizeof a);
}

// Reads the header field by field; every length is checked against what is left of the file
// before anything is read or allocated.
// A streamed file's header may not have arrived yet: then the first read missing asks for
// it and sets `waiting`; every read after it gives zeros, and the parse returns at its next
// check of a value (`if (h.waiting) return`), so that nothing is refused or allocated for a
// value that was not read.
struct HeaderReader {
    const ReadAt& readAt;
    uint64_t size;
    const std::string& name;
    const ByteArrival* arrival = nullptr;  // a streamed file's
    uint64_t pos = 0;
    bool waiting = false;

    uint64_t left() const { return size - pos; }

    [[noreturn]] void truncated(const std::string& what, uint64_t n) const {
        throw FormatError(name + ": truncated header: " + what + " needs " + std::to_string(n) +
                          " bytes at offset " + std::to_string(pos) + ", the file has " +
                          std::to_string(size));
    }
    void read(void* dst, uint64_t n, const std::string& what) {
        if (n == 0) return;  // an empty list (no bodies): dst may be null, nothing to ask readAt
        if (!waiting && arrival && n <= left() && !arrival->arrived(pos, n)) {
            arrival->request(pos, n);
            waiting = true;
        }
        if (waiting) {
            std::memset(dst, 0, size_t(n));
            return;
        }
        if (n > left()) truncated(what, n);
        if (readAt(pos, dst, size_t(n)) != n) truncated(what, n);
        pos += n;
    }
    // Steps over n bytes that are not read (they need not have arrived); the caller checked
    // that they fit.
    void skip(uint64_t n) {
        if (!waiting) pos += std::min(n, left());
    }
    uint32_t u32(const std::string& what) {
        unsigned char b[4];
        read(b, 4, what);
        return getU32(b);
    }
    uint64_t u64(const std::string& what) {
        unsigned char b[8];
        read(b, 8, what);
        return getU64(b);
    }
    double f64(const std::string& what) {
        unsigned char b[8];
        read(b, 8, what);
        return getF64(b);
    }
    std::string str(const std::string& what) {
        const uint32_t n = u32(what + " length");
        if (n > kMaxStringBytes)
            throw FormatError(name + ": " + what + " is " + std::to_string(n) + " bytes long (at most " +
                              std::to_string(kMaxStringBytes) + ")");
        std::string s(n, '\0');
        read(s.data(), n, what);
        return s;
    }
};

void checkString(const std::string& s, const std::string& what, const std::string& source) {
    if (s.size() > kMaxStringBytes)
        throw FormatError(source + ": " + what + " is " + std::to_string(s.size()) +
                          " bytes long (at most " + std::to_string(kMaxStringBytes) + ")");
    for (unsigned char c : s)
        if (c < 0x20 || c == 0x7f)  // would break the one-line messages and the CSV form
            throw FormatError(source + ": " + what + " contains a control character");
    if (!isValidUtf8(s))  // the .vtp and the messages must stay well-formed text
        throw FormatError(source + ": " + what + " is not valid UTF-8 (" + printable(s, 40) + ")");
}

float toF32(double v, size_t frame, size_t plate, const char* field, const std::string& path) {
    if (std::isfinite(v) && std::fabs(v) > double(FLT_MAX))
        throw FormatError(path + ": frame " + std::to_string(frame) + ", plate " + std::to_string(plate) +
                          ": " + field + " = " + num(v) + " does not fit the file's float32");
    return float(v);
}

uint64_t satMul(uint64_t a, uint64_t b) {
    uint64_t r;
    return __builtin_mul_overflow(a, b, &r) ? ~uint64_t(0) : r;
}
uint64_t satAdd(uint64_t a, uint64_t b) {
    uint64_t r;
    return __builtin_add_overflow(a, b, &r) ? ~uint64_t(0) : r;
}

// Owns the descriptor shared by the ReadAt of a file-backed ResultsFile.
struct Fd {
    int fd = -1;
    explicit Fd(int f) : fd(f) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

namespace {

// The bound of state value k (kStateFields order): positions, then angles and slopes, then fields.
double boundOf(int k) {
    return k < 6 ? limits::kMaxCoordinate : k < 10 ? limits::kMaxAngle : limits::kMaxField;
}

}  // namespace

namespace {

bool finiteWithin(double v, double bound) { return std::fabs(v) <= bound; }  // NaN fails

// Orientation of three points: > 0 counter-clockwise, 0 collinear.
double cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}
bool onSegment(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
}
// Closed segments ab and cd share a point.
bool segmentsMeet(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) || (d3 == 0 && onSegment(a, b, c)) ||
           (d4 == 0 && onSegment(a, b, d));
}

void checkLength(double v, const char* name, bool zeroOk) {
    if (!std::isfinite(v) || v < 0 || (!zeroOk && v == 0) || v > limits::kMaxLength)
        throw std::invalid_argument(std::string(name) + " is " + num(v) + ", must be " + (zeroOk ? ">= 0" : "> 0") +
                                    " and at most 1e+06 m");
}

void validatePin(const BodyType& t) {
    const auto& o = t.outline;
    if (o.size() < 3 || o.size() > limits::kMaxOutlinePoints)
        throw std::invalid_argument("outline has " + std::to_string(o.size()) + " points, must have 3 .. " +
                                    std::to_string(limits::kMaxOutlinePoints));
    for (size_t i = 0; i < o.size(); ++i)
        if (!finiteWithin(o[i].x, limits::kMaxLength) || !finiteWithin(o[i].y, limits::kMaxLength))
            throw std::invalid_argument("outline point " + std::to_string(i) + " is (" + num(o[i].x) + ", " +
                                        num(o[i].y) + "), not finite or beyond 1e+06 m");
    double area2 = 0;
    for (size_t i = 0; i < o.size(); ++i) area2 += cross(glm::dvec2(0), o[i], o[(i + 1) % o.size()]);
    if (!(area2 > 0))
        throw std::invalid_argument("outline is not counter-clockwise (signed area " + num(area2 / 2) + " m^2)");
    const size_t n = o.size();
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec2 &a = o[i], &b = o[(i + 1) % n];
        if (a == b) throw std::invalid_argument("outline points " + std::to_string(i) + " and " +
                                                std::to_string((i + 1) % n) + " are the same");
        // The next edge may only share b, never fold back along this one.
        const glm::dvec2& c = o[(i + 2) % n];
        if (cross(a, b, c) == 0 && glm::dot(b - a, c - b) < 0)
            throw std::invalid_argument("outline folds back on itself at point " + std::to_string((i + 1) % n));
        for (size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
            if (segmentsMeet(a, b, o[j], o[(j + 1) % n]))
                throw std::invalid_argument("outline is not a simple polygon: edge " + std::to_string(i) +
                                            " meets edge " + std::to_string(j));
        }
    }
    checkLength(t.length, "length", false);
}

void validateSheave(const BodyType& t) {
    if (!(t.coneHalfAngle > 0 && t.coneHalfAngle < M_PI / 2))
        throw std::invalid_argument("cone half angle is " + num(t.coneHalfAngle) + " rad, must be in (0, pi/2)");
    checkLength(t.innerRadius, "inner radius", true);
    checkLength(t.outerRadius, "outer radius", false);
    if (!(t.outerRadius > t.innerRadius))
        throw std::invalid_argument("outer radius " + num(t.outerRadius) + " is not beyond the inner radius " +
                                    num(t.innerRadius));
    checkLength(t.hubRadius, "hub radius", true);
    if (t.hubRadius > t.innerRadius)
        throw std::invalid_argument("hub radius " + num(t.hubRadius) + " is beyond the inner radius " +
                                    num(t.innerRadius));
    checkLength(t.hubLength, "hub length", true);
}

void validateMesh(const BodyType& t) {
    if (t.vertices.empty() || t.vertices.size() > limits::kMaxMeshVertices)
        throw std::invalid_argument("mesh has " + std::to_string(t.vertices.size()) + " vertices, must have 1 .. " +
                                    std::to_string(limits::kMaxMeshVertices));
    const size_t triangles = t.triangles.size() / 3;
    if (t.triangles.size() % 3 != 0 || triangles == 0 || triangles > limits::kMaxMeshTriangles)
        throw std::invalid_argument("mesh has " + std::to_string(t.triangles.size()) +
                                    " triangle indices, must be 3 per triangle, 1 .. " +
                                    std::to_string(limits::kMaxMeshTriangles) + " triangles");
    for (size_t i = 0; i < t.vertices.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (!finiteWithin(t.vertices[i][c], limits::kMaxCoordinate))
                throw std::invalid_argument("vertex " + std::to_string(i) + " is not finite or beyond 1e+06 m");
    for (size_t i = 0; i < t.triangles.size(); ++i)
        if (t.triangles[i] >= t.vertices.size())
            throw std::invalid_argument("triangle " + std::to_string(i / 3) + ": index " +
                                        std::to_string(t.triangles[i]) + " out of range (" +
                                        std::to_string(t.vertices.size()) + " vertices)");
}

}  // namespace

void validateBodyType(const BodyType& t) {
    switch (t.kind) {
        case BodyKind::Pin: return validatePin(t);
        case BodyKind::Sheave: return validateSheave(t);
        case BodyKind::Mesh: return validateMesh(t);
    }
    throw std::invalid_argument("unknown kind " + std::to_string(uint32_t(t.kind)) + " (1 pin, 2 sheave, 3 mesh)");
}

std::string bodyPoseIssue(const BodyPose& p, bool hasField) {
    const char* axis[] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c)
        if (!finiteWithin(p.position[c], limits::kMaxCoordinate))
            return std::string("position.") + axis[c] + " is " + num(p.position[c]) +
                   (std::isfinite(p.position[c]) ? ", beyond the bound of 1e+06" : "");
    const glm::dquat& q = p.orientation;
    const std::string wxyz = "(" + num(q.w) + ", " + num(q.x) + ", " + num(q.y) + ", " + num(q.z) + ")";
    for (double v : {q.w, q.x, q.y, q.z})
        if (!std::isfinite(v)) return "orientation " + wxyz + " is not finite";
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return "orientation " + wxyz + " has zero length";
    if (hasField && !finiteWithin(p.field, limits::kMaxField))
        return "field is " + num(p.field) + (std::isfinite(p.field) ? ", beyond the bound of 1e+30" : "");
    return "";
}

namespace {
double lengthOf(const glm::dquat& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }

}  // namespace

glm::dquat unitOrientation(const glm::dquat& q) {
    return std::fabs(lengthOf(q) - 1) <= kUnitQuaternionTolerance ? q : normalizedOrientation(q);
}

// The float32 w, x, y, z a writer stores: unit within the tolerance after rounding, so that
// the reader returns them as they are.
namespace {
std::array<float, 4> storedOrientation(const glm::dquat& q) {
    auto round = [](const glm::dquat& u) {
        return std::array<float, 4>{float(u.w), float(u.x), float(u.y), float(u.z)};
    };
    std::array<float, 4> r = round(unitOrientation(q));
    if (std::fabs(lengthOf(glm::dquat(r[0], r[1], r[2], r[3])) - 1) > kUnitQuaternionTolerance)
        r = round(normalizedOrientation(q));  // q was just within: its rounding is not
    return r;
}
}  // namespace

glm::dquat normalizedOrientation(const glm::dquat& q) {
    const double m = std::max({std::fabs(q.w), std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)});
    const glm::dquat s(q.w / m, q.x / m, q.y / m, q.z / m);  // |s| in [1, 2]: no overflow, no underflow
    const double l = std::sqrt(s.w * s.w + s.x * s.x + s.y * s.y + s.z * s.z);
    return glm::dquat(s.w / l, s.x / l, s.y / l, s.z / l);
}

bool isDrawable(const StripState& s) {
    double v[14];
    stateValues(s, v);
    for (int k = 0; k < 14; ++k)
        if (!(std::fabs(v[k]) <= boundOf(k))) return false;  // NaN fails too
    return true;
}

std::vector<PlateIssue> findInvalidPlates(const std::vector<StripState>& states) {
    std::vector<PlateIssue> issues;
    for (size_t i = 0; i < states.size(); ++i) {
        double v[14];
        stateValues(states[i], v);
        for (int k = 0; k < 14; ++k)
            if (!(std::fabs(v[k]) <= boundOf(k))) {
                issues.push_back({uint32_t(i), kStateFields[k], v[k]});
                break;
            }
    }
    return issues;
}

std::string describeIssue(const std::string& source, size_t frame, const PlateIssue& issue) {
    std::string what = std::isnan(issue.value) ? "NaN" : std::isinf(issue.value) ? (issue.value > 0 ? "Inf" : "-Inf") : "";
    if (what.empty()) {  // finite but past its bound (core/limits.hpp)
        const int k = int(std::find_if(std::begin(kStateFields), std::end(kStateFields),
                                       [&](const char* f) { return f == issue.field; }) - std::begin(kStateFields));
        what = formatValue(issue.value, 6) + ", beyond the bound of " + formatValue(boundOf(k < 14 ? k : 13), 6);
    }
    return source + ": frame " + std::to_string(frame) + ", plate " + std::to_string(issue.plate) + ": " +
           issue.field + " is " + what;
}

std::string summarizeIssues(const std::string& source, size_t frame, const std::vector<PlateIssue>& issues,
                            size_t shown) {
    if (issues.empty()) return "";
    std::string line = describeIssue(source, frame, issues.front());
    for (size_t i = 1; i < issues.size() && i < shown; ++i)
        line += std::string("; plate ") + std::to_string(issues[i].plate) + ": " + issues[i].field;
    if (issues.size() > shown) line += " and " + std::to_string(issues.size() - shown) + " more plates";
    return line;
}

void validateChainInfo(const ChainInfo& info, const std::string& source) {
    if (info.types.empty()) throw FormatError(source + ": no plate types");
    if (info.plateType.empty()) throw FormatError(source + ": no plates");
    if (info.frameTimes.empty()) throw FormatError(source + ": no frames");
    if (info.types.size() > limits::kMaxPlateTypes)
        throw FormatError(source + ": " + std::to_string(info.types.size()) + " plate types, beyond the bound of " +
                          std::to_string(limits::kMaxPlateTypes) + " (docs/limits.md)");
    for (size_t t = 0; t < info.types.size(); ++t) {
        const PlateType& p = info.types[t];
        const std::string what = "plate type " + std::to_string(t);
        checkString(p.name, what + " name", source);
        const std::string where = source + ": " + what + (p.name.empty() ? "" : " (" + printable(p.name) + ")") + ": ";
        try {
            validatePlateType(p);  // the mesh generator's rules: what reads also renders
        } catch (const std::invalid_argument& e) {
            throw FormatError(where + e.what());
        }
    }
    for (size_t i = 0; i < info.plateType.size(); ++i)
        if (info.plateType[i] >= info.types.size())
            throw FormatError(source + ": plate " + std::to_string(i) + ": type index " +
                              std::to_string(info.plateType[i]) + " out of range (" +
                              std::to_string(info.types.size()) + " types)");
    for (size_t k = 0; k < info.frameTimes.size(); ++k) {
        const double t = info.frameTimes[k];
        if (!std::isfinite(t))
            throw FormatError(source + ": frame " + std::to_string(k) + ": time is " + num(t));
        if (k > 0 && !(t > info.frameTimes[k - 1]))
            throw FormatError(source + ": frame " + std::to_string(k) + ": time " + num(t) +
                              " is not after frame " + std::to_string(k - 1) + "'s " +
                              num(info.frameTimes[k - 1]) + " (times must increase strictly)");
    }
    if (info.fields.empty()) throw FormatError(source + ": no fields (a chain has at least one)");
    if (info.fields.size() > limits::kMaxFields)
        throw FormatError(source + ": " + std::to_string(info.fields.size()) + " fields, beyond the bound of " +
                          std::to_string(limits::kMaxFields) + " (docs/limits.md)");
    for (size_t c = 0; c < info.fields.size(); ++c) {
        // Version 1's messages named "field name": keep them for the one field.
        const std::string what = info.fields.size() == 1 ? "field" : "field " + std::to_string(c);
        checkString(info.fields[c].name, what + " name", source);
        checkString(info.fields[c].unit, what + " unit", source);
        for (size_t d = 0; d < c; ++d)
            if (info.fields[d].name == info.fields[c].name)
                throw FormatError(source + ": field " + std::to_string(c) + ": name '" + printable(info.fields[c].name) +
                                  "' is field " + std::to_string(d) + "'s too (names pick a field: they must differ)");
    }
    if (info.bodyTypes.size() > limits::kMaxBodyTypes)
        throw FormatError(source + ": " + std::to_string(info.bodyTypes.size()) + " body types, beyond the bound of " +
                          std::to_string(limits::kMaxBodyTypes) + " (docs/limits.md)");
    size_t outlinePoints = 0;
    for (const BodyType& b : info.bodyTypes)
        if (b.kind == BodyKind::Pin) outlinePoints += b.outline.size();
    if (outlinePoints > limits::kMaxOutlinePointsTotal)
        throw FormatError(source + ": the pin outlines have " + std::to_string(outlinePoints) +
                          " points together, beyond the bound of " + std::to_string(limits::kMaxOutlinePointsTotal) +
                          " (docs/limits.md)");
    for (size_t t = 0; t < info.bodyTypes.size(); ++t) {
        const BodyType& b = info.bodyTypes[t];
        const std::string what = "body type " + std::to_string(t);
        checkString(b.name, what + " name", source);
        try {
            validateBodyType(b);
        } catch (const std::invalid_argument& e) {
            throw FormatError(source + ": " + what + (b.name.empty() ? "" : " (" + printable(b.name) + ")") + ": " +
                              e.what());
        }
    }
    if (info.bodyType.size() > limits::kMaxBodies)
        throw FormatError(source + ": " + std::to_string(info.bodyType.size()) + " bodies, beyond the bound of " +
                          std::to_string(limits::kMaxBodies) + " (docs/limits.md)");
    for (size_t i = 0; i < info.bodyType.size(); ++i)
        if (info.bodyType[i] >= info.bodyTypes.size())
            throw FormatError(source + ": body " + std::to_string(i) + ": type index " +
                              std::to_string(info.bodyType[i]) + " out of range (" +
                              std::to_string(info.bodyTypes.size()) + " body types)");
    if (info.bodiesHaveField) {
        checkString(info.bodyField.name, "body field name", source);
        checkString(info.bodyField.unit, "body field unit", source);
    }
    validateParameters(info.parameters, source);
}

void validateParameters(const std::vector<RunParameter>& parameters, const std::string& source) {
    if (parameters.size() > limits::kMaxParameters)
        throw FormatError(source + ": " + std::to_string(parameters.size()) + " parameters, beyond the bound of " +
                          std::to_string(limits::kMaxParameters) + " (docs/limits.md)");
    for (size_t i = 0; i < parameters.size(); ++i) {
        const RunParameter& p = parameters[i];
        const std::string what = "parameter " + std::to_string(i);
        if (p.name.empty()) throw FormatError(source + ": " + what + ": the name is empty");
        checkString(p.name, what + " name", source);
        checkString(p.unit, what + " (" + printable(p.name) + ") unit", source);
        if (p.name.find(',') != std::string::npos || p.name.find('"') != std::string::npos)
            throw FormatError(source + ": " + what + " (" + printable(p.name) +
                              "): a name may not contain ',' or '\"' (it is a CSV column and a --x choice)");
        if (!std::isfinite(p.value))
            throw FormatError(source + ": " + what + " (" + printable(p.name) + "): value is " + num(p.value));
        for (size_t j = 0; j < i; ++j)
            if (parameters[j].name == p.name)
                throw FormatError(source + ": " + what + ": name '" + printable(p.name) + "' is parameter " +
                                  std::to_string(j) + "'s too (names must differ)");
    }
}

namespace {

// `count` items of `itemBytes` each must fit what is left of the header before they are
// allocated; `bound` is core/limits.hpp's.
void checkCount(const HeaderReader& h, uint64_t count, uint64_t itemBytes, size_t bound, const std::string& what) {
    if (count > bound)
        throw FormatError(h.name + ": " + what + " " + std::to_string(count) + " is beyond the bound of " +
                          std::to_string(bound) + " (docs/limits.md)");
    if (count > h.left() / itemBytes)
        throw FormatError(h.name + ": " + what + " " + std::to_string(count) + " does not fit the file (" +
                          std::to_string(h.size) + " bytes; truncated, or a corrupt count)");
}

void readBodyType(HeaderReader& h, BodyType& b, const std::string& what) {
    b.name = h.str(what + " name");
    const uint32_t kind = h.u32(what + " kind");
    b.kind = BodyKind(kind);
    std::vector<unsigned char> raw;
    switch (b.kind) {
        case BodyKind::Pin: {
            const uint32_t points = h.u32(what + " outline point count");
            checkCount(h, points, 16, limits::kMaxOutlinePoints, what + " outline point count");
            raw.resize(size_t(points) * 16);
            h.read(raw.data(), raw.size(), what + " outline");
            b.outline.resize(points);
            for (size_t i = 0; i < points; ++i) b.outline[i] = {getF64(&raw[16 * i]), getF64(&raw[16 * i + 8])};
            b.length = h.f64(what + " length");
            return;
        }
        case BodyKind::Sheave: {
            unsigned char g[40];
            h.read(g, 40, what + " geometry");
            double* v[] = {&b.coneHalfAngle, &b.innerRadius, &b.outerRadius, &b.hubRadius, &b.hubLength};
            for (int i = 0; i < 5; ++i) *v[i] = getF64(g + 8 * i);
            return;
        }
        case BodyKind::Mesh: {
            const uint32_t vertices = h.u32(what + " vertex count");
            checkCount(h, vertices, 12, limits::kMaxMeshVertices, what + " vertex count");
            raw.resize(size_t(vertices) * 12);
            h.read(raw.data(), raw.size(), what + " vertices");
            b.vertices.resize(vertices);
            for (size_t i = 0; i < vertices; ++i)
                b.vertices[i] = {getF32(&raw[12 * i]), getF32(&raw[12 * i + 4]), getF32(&raw[12 * i + 8])};
            const uint32_t triangles = h.u32(what + " triangle count");
            checkCount(h, triangles, 12, limits::kMaxMeshTriangles, what + " triangle count");
            raw.resize(size_t(triangles) * 12);
            h.read(raw.data(), raw.size(), what + " triangles");
            b.triangles.resize(size_t(triangles) * 3);
            for (size_t i = 0; i < b.triangles.size(); ++i) b.triangles[i] = getU32(&raw[4 * i]);
            return;
        }
    }
    // The kind decides what follows: nothing after an unknown one can be read.
    if (h.waiting) return;
    throw FormatError(h.name + ": " + what + (b.name.empty() ? "" : " (" + printable(b.name) + ")") +
                      ": unknown kind " + std::to_string(kind) + " (1 pin, 2 sheave, 3 mesh)");
}

// Version 2's header after the frame times: fields, body types, bodies, the body field.
void readVersion2Header(HeaderReader& h, ChainInfo& info) {
    const uint32_t fields = h.u32("field count");
    if (h.waiting) return;
    if (fields == 0) throw FormatError(h.name + ": no fields (a chain has at least one)");
    checkCount(h, fields, 8, limits::kMaxFields, "field count");
    info.fields.resize(fields);
    for (uint32_t c = 0; c < fields; ++c) {
        info.fields[c].name = h.str("field " + std::to_string(c) + " name");
        info.fields[c].unit = h.str("field " + std::to_string(c) + " unit");
    }
    const uint32_t types = h.u32("body type count");
    checkCount(h, types, 16, limits::kMaxBodyTypes, "body type count");
    info.bodyTypes.resize(types);
    for (uint32_t t = 0; t < types; ++t) readBodyType(h, info.bodyTypes[t], "body type " + std::to_string(t));
    const uint64_t bodies = h.u64("body count");
    checkCount(h, bodies, 4, limits::kMaxBodies, "body count");
    std::vector<unsigned char> raw(size_t(bodies) * 4);
    h.read(raw.data(), raw.size(), "body type indices");
    info.bodyType.resize(size_t(bodies));
    for (size_t i = 0; i < bodies; ++i) info.bodyType[i] = getU32(raw.data() + 4 * i);
    const uint32_t hasField = h.u32("body field flag");
    if (h.waiting) return;
    if (hasField > 1)
        throw FormatError(h.name + ": body field flag is " + std::to_string(hasField) + ", must be 0 or 1");
    info.bodiesHaveField = hasField == 1;
    info.bodyField = FieldInfo{"", ""};
    if (info.bodiesHaveField) {
        info.bodyField.name = h.str("body field name");
        info.bodyField.unit = h.str("body field unit");
    }
}

// Version 3's header after version 2's: the run's parameters.
void readParameters(HeaderReader& h, ChainInfo& info) {
    const uint32_t count = h.u32("parameter count");
    if (h.waiting) return;
    checkCount(h, count, 16, limits::kMaxParameters, "parameter count");
    info.parameters.resize(count);
    for (uint32_t i = 0; i < count; ++i) {
        RunParameter& p = info.parameters[i];
        const std::string what = "parameter " + std::to_string(i);
        p.name = h.str(what + " name");
        p.value = h.f64(what + " value");
        p.unit = h.str(what + " unit");
    }
}

// Version 3's published frame count and its check (docs/results-format.md, "Appending"):
// `count` and its bitwise complement, written by one store after the frame's bytes. A reader
// that sees them disagree read while the writer stored them: it reads again.
struct Published {
    uint32_t state = 0;  // 0 complete, 1 being written
    uint64_t frames = 0;
};
constexpr uint64_t kPublishedBytes = 20;  // state u32, count u64, ~count u64
std::optional<Published> decodePublished(const unsigned char* p) {
    const Published r{getU32(p), getU64(p + 4)};
    if (getU64(p + 12) != ~r.frames) return std::nullopt;
    return r;
}
// Reads them in the header (at kPublishedOffset), reading again a few times while they disagree.
std::optional<Published> readPublished(HeaderReader& h) {
    unsigned char p[kPublishedBytes];
    h.read(p, kPublishedBytes, "frame count");
    if (h.waiting) return Published{};
    std::optional<Published> got = decodePublished(p);
    for (int again = 0; !got && again < 100 && !h.arrival; ++again)
        if (h.readAt(kPublishedOffset, p, kPublishedBytes) == kPublishedBytes) got = decodePublished(p);
    if (!got) throw FormatError(h.name + ": the frame count and its check disagree (a corrupt header)");
    if (got->state > 1)
        throw FormatError(h.name + ": state " + std::to_string(got->state) +
                          ", must be 0 (complete) or 1 (being written)");
    return got;
}

}  // namespace

std::unique_ptr<ResultsFile> ResultsFile::open(const std::string& path) {
    uint64_t size = 0;
    std::shared_ptr<Fd> owner;
    try {  // never blocks, regular files only (io/input_file.hpp)
        InputFile in = InputFile::open(path);
        size = in.size();
        owner = std::make_shared<Fd>(in.release());
    } catch (const InputFileError& e) {
        throw FormatError(e.what());
    }
    ReadAt readAt = [owner, path](uint64_t offset, void* dst, size_t n) -> size_t {
        size_t done = 0;
        while (done < n) {
            const ssize_t r = ::pread(owner->fd, static_cast<char*>(dst) + done, n - done,
                                      off_t(offset + done));
            if (r < 0 && errno == EINTR) continue;
            if (r < 0) throw std::runtime_error(path + ": read error: " + std::strerror(errno));
            if (r == 0) break;
            done += size_t(r);
        }
        return done;
    };
    std::unique_ptr<ResultsFile> file = open(std::move(readAt), size, printable(path));
    file->sizeNow_ = [owner]() -> uint64_t {
        struct stat st {};
        return ::fstat(owner->fd, &st) == 0 ? uint64_t(st.st_size) : 0;
    };
    return file;
}

size_t ResultsFile::refresh() {
    if (!growing_) return 0;
    if (sizeNow_) return refresh(sizeNow_());
    if (arrival_.size) return refresh(arrival_.size());
    throw std::logic_error("ResultsFile::refresh(): a streamed file is told its size");
}

size_t ResultsFile::refresh(uint64_t sizeNow) {
    if (!growing_) return 0;
    unsigned char p[kPublishedBytes];
    std::optional<Published> got;
    for (int again = 0; !got && again < 100; ++again) {
        if (readAt_(kPublishedOffset, p, kPublishedBytes) != kPublishedBytes)
            throw FormatError(name_ + ": truncated (the file shrank?)");
        got = decodePublished(p);
    }
    if (!got) return 0;  // the writer stores them this instant: the next refresh reads them
    const uint64_t had = info_.frameCount(), frames = got->frames;
    if (got->state > 1 || frames > capacity_)
        throw FormatError(name_ + ": the header changed (state " + std::to_string(got->state) + ", " +
                          std::to_string(frames) + " frames of room for " + std::to_string(capacity_) + ")");
    if (frames < had)
        throw FormatError(name_ + ": the frame count went down from " + std::to_string(had) + " to " +
                          std::to_string(frames) + " (the file was replaced?)");
    // The frames are published to this reader when their last byte reads too: the size a
    // reader is told may trail the count (a file system that caches sizes, as gVisor's
    // does; an HTTP length fetched before). Until then the follower keeps what it has.
    const uint64_t end = headerBytes_ + frameBytes_ * frames;
    if (frames > had && sizeNow < end) {
        unsigned char last;
        if (arrival_.arrived || readAt_(end - 1, &last, 1) != 1) return 0;
        sizeNow = end;
    }
    std::vector<unsigned char> raw(size_t(8 * (frames - had)));
    if (!raw.empty() && readAt_(timesOffset_ + 8 * had, raw.data(), raw.size()) != raw.size())
        throw FormatError(name_ + ": truncated header (the file shrank?)");
    for (uint64_t k = had; k < frames; ++k) {
        const double t = getF64(&raw[8 * (k - had)]);
        if (!std::isfinite(t) || !(t > info_.frameTimes.back()))
            throw FormatError(name_ + ": frame " + std::to_string(k) + ": time " + num(t) + " is not after frame " +
                              std::to_string(k - 1) + "'s " + num(info_.frameTimes.back()));
        info_.frameTimes.push_back(t);
    }
    size_ = sizeNow;
    growing_ = got->state == 1;
    return size_t(frames - had);
}

std::unique_ptr<ResultsFile> ResultsFile::open(ReadAt readAt, uint64_t size, std::string name) {
    return open(std::move(readAt), ByteArrival{}, size, std::move(name));
}

std::unique_ptr<ResultsFile> ResultsFile::open(ReadAt readAt, ByteArrival arrival, uint64_t size, std::string name) {
    std::unique_ptr<ResultsFile> file(new ResultsFile());
    file->readAt_ = std::move(readAt);
    file->arrival_ = std::move(arrival);
    file->size_ = size;
    file->name_ = std::move(name);
    const std::string& n = file->name_;
    if (size > kMaxBytes) throw FormatError(n + ": larger than 2^63 bytes");
    HeaderReader h{file->readAt_, size, n, file->arrival_.arrived ? &file->arrival_ : nullptr};
    ChainInfo& info = file->info_;

    char magic[8];
    h.read(magic, 8, "magic");
    if (h.waiting) return nullptr;
    if (std::memcmp(magic, kResultsMagic, 8) != 0)
        throw FormatError(n + ": not a stripview results file (wrong magic; expected \"STRIPVWR\"; a CSV must be named *.csv)");
    const uint32_t version = h.u32("version");
    if (h.waiting) return nullptr;
    if (version < 1 || version > kResultsVersion)
        throw FormatError(n + ": unknown version " + std::to_string(version) + " (this stripview reads versions 1 to " +
                          std::to_string(kResultsVersion) + ")");
    Published published;
    if (version >= 3) {
        const std::optional<Published> p = readPublished(h);
        if (h.waiting) return nullptr;
        published = *p;
    }

    const uint32_t typeCount = h.u32("plate type count");
    if (h.waiting) return nullptr;
    if (typeCount == 0) throw FormatError(n + ": no plate types");
    if (typeCount > h.left() / (4 + 48))
        throw FormatError(n + ": plate type count " + std::to_string(typeCount) + " does not fit the file (" +
                          std::to_string(size) + " bytes; truncated, or a corrupt count)");
    if (typeCount > limits::kMaxPlateTypes)  // after the fit: a corrupt count is named as one
        throw FormatError(n + ": plate type count " + std::to_string(typeCount) + " is beyond the bound of " +
                          std::to_string(limits::kMaxPlateTypes) + " (docs/limits.md)");
    info.types.resize(typeCount);
    for (uint32_t t = 0; t < typeCount; ++t) {
        PlateType& p = info.types[t];
        const std::string what = "plate type " + std::to_string(t);
        p.name = h.str(what + " name");
        unsigned char g[48];
        h.read(g, 48, what + " geometry");
        double* fields[] = {&p.pitch, &p.length, &p.height, &p.thickness, &p.windowLength, &p.windowHeight};
        for (int i = 0; i < 6; ++i) *fields[i] = getF64(g + 8 * i);
    }

    const uint64_t plates = h.u64("plate count");
    if (h.waiting) return nullptr;
    if (plates == 0) throw FormatError(n + ": no plates");
    if (plates > h.left() / 4)
        throw FormatError(n + ": plate count " + std::to_string(plates) + " does not fit the file (" +
                          std::to_string(size) + " bytes; truncated, or a corrupt count)");
    std::vector<unsigned char> raw(size_t(plates) * 4);
    h.read(raw.data(), raw.size(), "plate type indices");
    info.plateType.resize(size_t(plates));
    for (size_t i = 0; i < plates; ++i) info.plateType[i] = getU32(raw.data() + 4 * i);

    // Version 3: the frame time table has `slots` entries, the first `frames` published.
    const uint64_t slots = h.u64(version >= 3 ? "frame capacity" : "frame count");
    if (h.waiting) return nullptr;
    const uint64_t frames = version >= 3 ? published.frames : slots;
    if (frames == 0) throw FormatError(n + ": no frames");
    if (frames > slots)
        throw FormatError(n + ": frame count " + std::to_string(frames) + " is beyond the frame capacity " +
                          std::to_string(slots) + " (a corrupt header)");
    // 68 * plates * frames (the least a frame holds, in either version) must not overflow
    // before it is compared with the file size.
    if (plates > kMaxBytes / kStateBytes || frames > (kMaxBytes - h.pos) / (kStateBytes * plates))
        throw FormatError(n + ": counts overflow: " + std::to_string(plates) + " plates x " + std::to_string(frames) +
                          " frames exceed 2^63 bytes");
    if (slots > h.left() / 8)
        throw FormatError(n + ": " + (version >= 3 ? "frame capacity " : "frame count ") + std::to_string(slots) +
                          " does not fit the file (" + std::to_string(size) + " bytes; truncated, or a corrupt count)");
    if (slots > limits::kMaxFrameCapacity && version >= 3)
        throw FormatError(n + ": frame capacity " + std::to_string(slots) + " is beyond the bound of " +
                          std::to_string(limits::kMaxFrameCapacity) + " (docs/limits.md)");
    file->timesOffset_ = h.pos;
    raw.resize(size_t(frames) * 8);
    h.read(raw.data(), raw.size(), "frame times");
    h.skip((slots - frames) * 8);  // the room of a file being written: not read
    info.frameTimes.resize(size_t(frames));
    for (size_t k = 0; k < frames; ++k) info.frameTimes[k] = getF64(raw.data() + 8 * k);

    info.version = version;
    if (version == 1) {
        info.fields = {FieldInfo{}};
        info.fields[0].name = h.str("field name");
        info.fields[0].unit = h.str("field unit");
    } else {
        readVersion2Header(h, info);
        if (version >= 3) readParameters(h, info);
    }
    if (h.waiting) return nullptr;
    file->growing_ = published.state == 1;
    file->capacity_ = slots;
    file->headerBytes_ = h.pos;
    validateChainInfo(info, n);

    // Per frame: plates x (kinematics + fields) + bodies x pose, in saturating arithmetic so
    // that no corrupt count can wrap around before the comparison with the file size.
    const uint64_t plateBytes = version == 1 ? kStateBytes : kKinematicsBytes + kFieldBytes * info.fieldCount();
    const uint64_t frameBytes = satAdd(satMul(plateBytes, plates), satMul(file->bodyPoseBytes(), info.bodyCount()));
    uint64_t need = satMul(frameBytes, frames);
    if (need > kMaxBytes)
        throw FormatError(n + ": counts overflow: " + std::to_string(plates) + " plates, " +
                          std::to_string(info.fieldCount()) + " fields, " + std::to_string(info.bodyCount()) +
                          " bodies x " + std::to_string(frames) + " frames exceed 2^63 bytes");
    uint64_t have = size - h.pos;
    if (have < need && file->growing_ && frameBytes > 0) {
        // A growing file's size as told may trail its count (a size read before the count,
        // a file system that caches sizes): the frames are published when their last byte
        // reads; else those that fit the size told are.
        unsigned char last;
        const uint64_t end = h.pos + need;
        if (!file->arrival_.arrived && file->readAt_(end - 1, &last, 1) == 1) {
            file->size_ = end;
            have = need;
        } else if (have >= frameBytes) {
            info.frameTimes.resize(size_t(have / frameBytes));
            have = need = frameBytes * (have / frameBytes);
        }
    }
    if (have < need)
        throw FormatError(n + ": truncated: " + std::to_string(frames) + " frames of " + std::to_string(plates) +
                          " plates" + (info.fieldCount() > 1 ? ", " + std::to_string(info.fieldCount()) + " fields" : "") +
                          (info.bodyCount() ? ", " + std::to_string(info.bodyCount()) + " bodies" : "") + " need " +
                          std::to_string(need) + " bytes after the header, the file has " + std::to_string(have) +
                          " (frame " + std::to_string(have / frameBytes) + " is incomplete)");
    if (have > need && !file->growing_)  // a file being written may hold the next frame's first bytes
        throw FormatError(n + ": " + std::to_string(have - need) +
                          " bytes after the last frame (counts disagree with the file size)");
    file->frameBytes_ = frameBytes;
    return file;
}

namespace {

// One plate's kinematics record (the first 52 bytes of a v1 plate record, all of a v2 one).
void decodeKinematics(const unsigned char* p, StripState& s) {
    const glm::dvec3 M(getF64(p), getF64(p + 8), getF64(p + 16));
    const glm::dvec3 d(getF32(p + 24), getF32(p + 28), getF32(p + 32));
    s.A = M - 0.5 * d;
    s.B = M + 0.5 * d;
    s.phi0 = getF32(p + 36);
    s.phi1 = s.phi0 + double(getF32(p + 40));
    s.du0 = getF32(p + 44);
    s.du1 = getF32(p + 48);
}

// The inverse of decodeKinematics, so that reading a record and writing it again gives its
// bytes. M = (A + B) / 2 and d = B - A rounded to float32 alone would not: A = M - d/2 and
// B = M + d/2 are rounded, and their mean may be M's neighbour (on the demo, 354 midpoints
// moved by one unit in the last place per .svr -> .csv -> .svr, and on with each trip).
// So the writer stores, of the records that read as A and B, the one nearest to
// ((A + B) / 2, B - A): that formula itself where it reads back as A and B (nearly always),
// and a choice made from A and B alone otherwise, so the next trip makes it again. Ends that
// no record gives (a solver's) are stored as what their mean and chord read as.
struct Chord {
    double m = 0;  // midpoint component
    float d = 0;   // chord component, float32
};
// A value and its neighbours outwards, nearest first (the lower first): N values.
template <int N, class T>
std::array<T, N> outwards(T x) {
    std::array<T, N> r;
    r[0] = x;
    for (int k = 1; k < N; ++k) r[k] = std::nextafter(r[k < 3 ? 0 : k - 2], k % 2 ? T(-INFINITY) : T(INFINITY));
    return r;
}
// The record nearest ((a + b) / 2, dRounded) that reads as a and b, if one is that near
// (3 steps each way in the midpoint, 2 in the chord: what random runs need, tested).
std::optional<Chord> recordOf(double a, double b, float dRounded) {
    const double mean = (a + b) * 0.5, h = 0.5 * double(dRounded);
    if (mean - h == a && mean + h == b) return Chord{mean, dRounded};  // nearly always: no search
    // A record reads as ends whose difference is its chord but for the rounding of the two
    // sums: ends farther from every chord searched (2 float steps each way) are no record's
    // (a solver's doubles, every plate of them), and the search would find nothing.
    const float d = std::fabs(dRounded);
    const double step = double(std::nextafter(d, INFINITY)) - double(d);  // the larger of its two steps
    const double reach = 3 * step + 8 * DBL_EPSILON * std::max(std::fabs(a), std::fabs(b));
    if (!(std::fabs((b - a) - double(dRounded)) <= reach)) return std::nullopt;
    const std::array<double, 7> ms = outwards<7>(mean);
    for (float d : outwards<5>(dRounded)) {
        const double hd = 0.5 * double(d);
        for (double m : ms)
            if (m - hd == a && m + hd == b) return Chord{m, d};
    }
    return std::nullopt;
}
Chord chordOf(double a, double b, float dRounded) {
    if (const auto c = recordOf(a, b, dRounded)) return *c;
    const double mean = (a + b) * 0.5, h = 0.5 * double(dRounded);
    const double readA = mean - h, readB = mean + h;
    if (std::isfinite(readB - readA))
        if (const auto c = recordOf(readA, readB, float(readB - readA))) return *c;
    return {mean, dRounded};
}
// The stored twist of a plate whose phi0 is stored as phi0f: of the float32 t whose sum with
// it is phi1 (what the reader gives), the one nearest phi1 - phi0 rounded; else (a solver's
// phi1) the one nearest of those whose sum is what that rounded twist reads as.
float twistOf(float phi0f, double phi1, float tRounded) {
    if (double(phi0f) + double(tRounded) == phi1) return tRounded;  // nearly always: no search
    for (int pass = 0; pass < 2; ++pass) {
        for (float t : outwards<5>(tRounded))
            if (double(phi0f) + double(t) == phi1) return t;
        phi1 = double(phi0f) + double(tRounded);
        if (!std::isfinite(phi1)) break;
        tRounded = float(phi1 - double(phi0f));
    }
    return tRounded;
}

void decodeField(const unsigned char* p, StripState& s) {
    s.f0 = getF32(p);
    s.g0 = getF32(p + 4);
    s.f1 = getF32(p + 8);
    s.g1 = getF32(p + 12);
}

}  // namespace

uint64_t ResultsFile::fieldOffset(size_t frame, size_t field) const {
    return frameOffset(frame) + (kKinematicsBytes + kFieldBytes * field) * info_.plateCount();
}

uint64_t ResultsFile::bodiesOffset(size_t frame) const { return fieldOffset(frame, info_.fieldCount()); }

bool ResultsFile::frameReady(size_t frame) const {
    return !arrival_.arrived || frame >= info_.frameCount() || arrival_.arrived(frameOffset(frame), frameBytes_);
}

void ResultsFile::requestFrame(size_t frame) {
    if (arrival_.request && frame < info_.frameCount()) arrival_.request(frameOffset(frame), frameBytes_);
}

void ResultsFile::checkFrameAndField(size_t frame, size_t field) const {
    if (frame >= info_.frameCount())
        throw std::out_of_range(name_ + ": frame " + std::to_string(frame) + " of " +
                                std::to_string(info_.frameCount()));
    if (field >= info_.fieldCount())
        throw std::out_of_range(name_ + ": field " + std::to_string(field) + " of " +
                                std::to_string(info_.fieldCount()));
}

void ResultsFile::readPlates(size_t frame, size_t field, std::vector<StripState>& out) {
    checkFrameAndField(frame, field);
    const size_t plates = info_.plateCount();
    auto read = [&](uint64_t offset, size_t n, size_t at) {
        if (readAt_(offset, buffer_.data() + at, n) != n)
            throw FormatError(name_ + ": frame " + std::to_string(frame) + ": truncated (the file shrank?)");
    };
    out.resize(plates);
    if (info_.version == 1) {
        buffer_.resize(size_t(kStateBytes) * plates);
        read(frameOffset(frame), buffer_.size(), 0);
        for (size_t i = 0; i < plates; ++i) {
            decodeKinematics(&buffer_[kStateBytes * i], out[i]);
            decodeField(&buffer_[kStateBytes * i + kKinematicsBytes], out[i]);
        }
        return;
    }
    // Field 0 follows the kinematics: one read. Any other: the two blocks, two reads.
    const size_t kin = size_t(kKinematicsBytes) * plates, fieldBytes = size_t(kFieldBytes) * plates;
    buffer_.resize(kin + fieldBytes);
    if (field == 0) {
        read(frameOffset(frame), kin + fieldBytes, 0);
    } else {
        read(frameOffset(frame), kin, 0);
        read(fieldOffset(frame, field), fieldBytes, kin);
    }
    for (size_t i = 0; i < plates; ++i) {
        decodeKinematics(&buffer_[kKinematicsBytes * i], out[i]);
        decodeField(&buffer_[kin + kFieldBytes * i], out[i]);
    }
}

void ResultsFile::readSelected(size_t frame, size_t field, const std::vector<size_t>& plates,
                               std::vector<StripState>& out) {
    checkFrameAndField(frame, field);
    unsigned char record[kStateBytes];
    auto read = [&](uint64_t offset, size_t n, size_t at) {
        if (readAt_(offset, record + at, n) != n)
            throw FormatError(name_ + ": frame " + std::to_string(frame) + ": truncated (the file shrank?)");
    };
    out.resize(plates.size());
    for (size_t j = 0; j < plates.size(); ++j) {
        const size_t i = plates[j];
        if (i >= info_.plateCount())
            throw std::out_of_range(name_ + ": plate " + std::to_string(i) + " of " +
                                    std::to_string(info_.plateCount()));
        if (info_.version == 1) {
            read(frameOffset(frame) + kStateBytes * i, kStateBytes, 0);
        } else {
            read(frameOffset(frame) + kKinematicsBytes * i, kKinematicsBytes, 0);
            read(fieldOffset(frame, field) + kFieldBytes * i, kFieldBytes, kKinematicsBytes);
        }
        decodeKinematics(record, out[j]);
        decodeField(record + kKinematicsBytes, out[j]);
    }
}

void ResultsFile::readBodies(size_t frame, std::vector<BodyPose>& out) {
    if (frame >= info_.frameCount())
        throw std::out_of_range(name_ + ": frame " + std::to_string(frame) + " of " +
                                std::to_string(info_.frameCount()));
    const size_t bodies = info_.bodyCount(), each = size_t(bodyPoseBytes());
    out.resize(bodies);
    if (bodies == 0) return;
    buffer_.resize(bodies * each);
    if (readAt_(bodiesOffset(frame), buffer_.data(), buffer_.size()) != buffer_.size())
        throw FormatError(name_ + ": frame " + std::to_string(frame) + ": truncated (the file shrank?)");
    for (size_t i = 0; i < bodies; ++i) {
        const unsigned char* p = &buffer_[each * i];
        BodyPose& b = out[i];
        b.position = {getF64(p), getF64(p + 8), getF64(p + 16)};
        b.orientation = glm::dquat(getF32(p + 24), getF32(p + 28), getF32(p + 32), getF32(p + 36));
        b.field = info_.bodiesHaveField ? double(getF32(p + 40)) : 0.0;
        const std::string issue = bodyPoseIssue(b, info_.bodiesHaveField);
        if (!issue.empty())
            throw FormatError(name_ + ": frame " + std::to_string(frame) + ", body " + std::to_string(i) + ": " + issue);
        b.orientation = unitOrientation(b.orientation);  // as stored, when our writer stored it
    }
}

void readFrameForWriting(FrameSource& source, size_t k, std::vector<StripState>& states,
                         const std::string& destination, size_t field) {
    source.readFrame(k, states, field);
    const size_t plates = source.info().plateCount();
    if (states.size() != plates)
        throw std::runtime_error(destination + ": the source gave " + std::to_string(states.size()) +
                                 " states for frame " + std::to_string(k) + ", expected " + std::to_string(plates));
}

void readBodiesForWriting(FrameSource& source, size_t k, std::vector<BodyPose>& poses,
                          const std::string& destination) {
    const ChainInfo& info = source.info();
    source.readBodyPoses(k, poses);
    if (poses.size() != info.bodyCount())
        throw std::runtime_error(destination + ": the source gave " + std::to_string(poses.size()) +
                                 " body poses for frame " + std::to_string(k) + ", expected " +
                                 std::to_string(info.bodyCount()));
    for (size_t i = 0; i < poses.size(); ++i) {
        const std::string issue = bodyPoseIssue(poses[i], info.bodiesHaveField);
        if (!issue.empty())
            throw FormatError(destination + ": frame " + std::to_string(k) + ", body " + std::to_string(i) + ": " + issue);
    }
}

namespace {

uint64_t bodyTypeBytes(const BodyType& b) {
    uint64_t n = 4 + b.name.size() + 4;
    switch (b.kind) {
        case BodyKind::Pin: return n + 4 + 16 * uint64_t(b.outline.size()) + 8;
        case BodyKind::Sheave: return n + 40;
        case BodyKind::Mesh: return n + 4 + 12 * uint64_t(b.vertices.size()) + 4 + 4 * uint64_t(b.triangles.size());
    }
    return n;
}

void putBodyType(std::string& b, const BodyType& t) {
    putString(b, t.name);
    putU32(b, uint32_t(t.kind));
    switch (t.kind) {
        case BodyKind::Pin:
            putU32(b, uint32_t(t.outline.size()));
            for (const glm::dvec2& p : t.outline) putF64(b, p.x), putF64(b, p.y);
            putF64(b, t.length);
            return;
        case BodyKind::Sheave:
            for (double v : {t.coneHalfAngle, t.innerRadius, t.outerRadius, t.hubRadius, t.hubLength}) putF64(b, v);
            return;
        case BodyKind::Mesh:
            putU32(b, uint32_t(t.vertices.size()));
            for (const glm::vec3& v : t.vertices) putF32(b, v.x), putF32(b, v.y), putF32(b, v.z);
            putU32(b, uint32_t(t.triangles.size() / 3));
            for (uint32_t i : t.triangles) putU32(b, i);
            return;
    }
}

}  // namespace

uint64_t frameBytesOf(const ChainInfo& info) {
    return (kKinematicsBytes + kFieldBytes * info.fieldCount()) * info.plateCount() +
           (kBodyPoseBytes + (info.bodiesHaveField ? kBodyFieldBytes : 0)) * info.bodyCount();
}

std::string encodeHeader(const ChainInfo& info, uint64_t capacity, bool growing, uint64_t* timesOffset) {
    std::string b(kResultsMagic, 8);
    putU32(b, kResultsVersion);
    putU32(b, growing ? 1 : 0);
    putU64(b, info.frameCount());
    putU64(b, ~uint64_t(info.frameCount()));
    putU32(b, uint32_t(info.types.size()));
    for (const PlateType& p : info.types) {
        putString(b, p.name);
        for (double v : {p.pitch, p.length, p.height, p.thickness, p.windowLength, p.windowHeight}) putF64(b, v);
    }
    putU64(b, info.plateCount());
    for (uint32_t t : info.plateType) putU32(b, t);
    putU64(b, capacity);
    if (timesOffset) *timesOffset = b.size();
    for (double t : info.frameTimes) putF64(b, t);
    b.append(size_t(8 * (capacity - info.frameCount())), '\0');  // room for the times to come
    putU32(b, uint32_t(info.fieldCount()));
    for (const FieldInfo& f : info.fields) putString(b, f.name), putString(b, f.unit);
    putU32(b, uint32_t(info.bodyTypes.size()));
    for (const BodyType& t : info.bodyTypes) putBodyType(b, t);
    putU64(b, info.bodyCount());
    for (uint32_t t : info.bodyType) putU32(b, t);
    putU32(b, info.bodiesHaveField ? 1 : 0);
    if (info.bodiesHaveField) putString(b, info.bodyField.name), putString(b, info.bodyField.unit);
    putU32(b, uint32_t(info.parameters.size()));
    for (const RunParameter& p : info.parameters) putString(b, p.name), putF64(b, p.value), putString(b, p.unit);
    return b;
}

std::string encodePublished(uint64_t frames, bool growing) {
    std::string b;
    putU32(b, growing ? 1 : 0);
    putU64(b, frames);
    putU64(b, ~frames);
    return b;
}

std::string encodeTime(double t) {
    std::string b;
    putF64(b, t);
    return b;
}

void encodeFrame(FrameSource& source, size_t k, const ChainInfo& info, size_t frameIndex, const std::string& path,
                 std::string& b) {
    std::vector<StripState> states;
    std::vector<BodyPose> poses;
    const size_t plates = info.plateCount();
    readFrameForWriting(source, k, states, path);
    const size_t f = frameIndex;  // what the messages call the frame: its index in the file
    for (size_t i = 0; i < plates; ++i) {
        const StripState& s = states[i];
        const glm::dvec3 d = s.B - s.A;
        const Chord x = chordOf(s.A.x, s.B.x, toF32(d.x, f, i, "B.x - A.x", path));
        const Chord y = chordOf(s.A.y, s.B.y, toF32(d.y, f, i, "B.y - A.y", path));
        const Chord z = chordOf(s.A.z, s.B.z, toF32(d.z, f, i, "B.z - A.z", path));
        const float phi0 = toF32(s.phi0, f, i, "phi0", path);
        const float twist = twistOf(phi0, s.phi1, toF32(s.phi1 - s.phi0, f, i, "phi1 - phi0", path));
        for (double m : {x.m, y.m, z.m}) putF64(b, m);
        for (float v : {x.d, y.d, z.d, phi0, twist, toF32(s.du0, f, i, "du0", path), toF32(s.du1, f, i, "du1", path)})
            putF32(b, v);
    }
    for (size_t c = 0; c < info.fieldCount(); ++c) {
        if (c > 0) readFrameForWriting(source, k, states, path, c);
        for (size_t i = 0; i < plates; ++i) {
            const StripState& s = states[i];
            const std::pair<const char*, double> f32[] = {{"f0", s.f0}, {"g0", s.g0}, {"f1", s.f1}, {"g1", s.g1}};
            for (const auto& [name, v] : f32) {
                if (std::isfinite(v) && std::fabs(v) > double(FLT_MAX))  // the message names the field
                    toF32(v, f, i, (info.fieldCount() > 1 ? info.fields[c].name + "." + name : name).c_str(), path);
                putF32(b, float(v));
            }
        }
    }
    readBodiesForWriting(source, k, poses, path);
    for (size_t i = 0; i < poses.size(); ++i) {
        const BodyPose& p = poses[i];
        putF64(b, p.position.x);
        putF64(b, p.position.y);
        putF64(b, p.position.z);
        for (float v : storedOrientation(p.orientation)) putF32(b, v);
        if (info.bodiesHaveField) {
            if (std::fabs(p.field) > double(FLT_MAX))
                throw FormatError(path + ": frame " + std::to_string(f) + ", body " + std::to_string(i) +
                                  ": field = " + num(p.field) + " does not fit the file's float32");
            putF32(b, float(p.field));
        }
    }
}

uint64_t resultsFileBytes(const ChainInfo& info) {
    uint64_t b = 8 + 4 + 4 + 8 + 8 + 4 + 8 + 8 + 4 + 4 + 8 + 4 + 4;  // magic .. counts, flags, parameter count
    for (const PlateType& p : info.types) b += 4 + p.name.size() + 6 * 8;
    b += 4 * uint64_t(info.plateCount()) + 8 * uint64_t(info.frameCount());
    for (const FieldInfo& f : info.fields) b += 4 + f.name.size() + 4 + f.unit.size();
    for (const BodyType& t : info.bodyTypes) b += bodyTypeBytes(t);
    b += 4 * uint64_t(info.bodyCount());
    if (info.bodiesHaveField) b += 4 + info.bodyField.name.size() + 4 + info.bodyField.unit.size();
    for (const RunParameter& p : info.parameters) b += 4 + p.name.size() + 8 + 4 + p.unit.size();
    return b + frameBytesOf(info) * uint64_t(info.frameCount());
}

void writeResults(const std::string& path, FrameSource& source,
                  const std::function<void(size_t done, size_t total)>& progress, const OutputOptions& options) {
    const ChainInfo& info = source.info();
    validateChainInfo(info, path);
    std::string b = encodeHeader(info, info.frameCount(), false);

    checkOutputName(path, options);
    requireFreeSpace(path, resultsFileBytes(info));  // a run of hours must not end at ENOSPC
    writeAtomically(path, [&](const PutBytes& put) {
        put(b);
        for (size_t k = 0; k < info.frameCount(); ++k) {
            b.clear();
            b.reserve(size_t(frameBytesOf(info)));
            encodeFrame(source, k, info, k, path, b);
            put(b);
            if (progress) progress(k + 1, info.frameCount());
        }
    }, options);
}

void writeAtomically(const std::string& path, const std::function<void(const PutBytes& put)>& produce,
                     const OutputOptions& options) {
    OutputFile out = OutputFile::create(path, options);  // removes its temporary if produce throws
    produce([&](const std::string& bytes) { out.write(bytes); });
    out.commit();
}

}  // namespace stripview
