// `stripview deform`: one JSON document on stdin -> deformed points on stdout.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "app/commands.hpp"
#include "core/strip.hpp"
#include "core/limits.hpp"
#include "io/input_file.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"

namespace stripview::app {

namespace {

struct DeformRequest {
    double l = 0;
    StripState state;
    double zoom = 1;
    DeformOptions options;
    std::vector<glm::dvec3> points, normals;
    bool hasNormals = false;
};

// `n` (finite, not zero) scaled to length 1 without overflow or underflow: glm::normalize of
// [1e200, 0, 0] is [0, 0, 0] (its length is inf).
glm::dvec3 unitNormal(const glm::dvec3& n) {
    const double largest = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    return glm::normalize(n / largest);
}

DeformRequest parseRequest(const Json& doc) {
    if (!doc.is_object()) throw InputError("document: expected an object");
    requireKnownKeys(doc, {"l", "state", "zoom", "mode", "rigid_ends", "normal", "points", "normals"}, "");
    DeformRequest r;
    r.l = requireNumber(doc, "l", "");
    if (r.l <= 0) throw InputError("l: must be > 0");
    // 1e-320 would make every ratio to l infinite (docs/limits.md).
    if (r.l < limits::kMinLength || r.l > limits::kMaxLength) throw InputError("l: must be in 1e-9..1e6 m");
    if (!doc.contains("state")) throw InputError("state: missing");
    r.state = parseStripState(doc.at("state"), "state");
    r.zoom = optionalNumber(doc, "zoom", 1.0, "");
    if (r.zoom < 0 || r.zoom > limits::kMaxZoom) throw InputError("zoom: must be >= 0 and at most 1e6");
    r.options = parseDeformOptions(doc, "");
    r.points = requireVec3List(doc, "points", "");
    for (size_t i = 0; i < r.points.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (std::fabs(r.points[i][c]) > limits::kMaxCoordinate)
                throw InputError("points[" + std::to_string(i) + "][" + std::to_string(c) +
                                 "]: beyond the bound of 1e6 m (docs/limits.md)");
    if (doc.contains("normals")) {
        r.hasNormals = true;
        r.normals = requireVec3List(doc, "normals", "");
        if (r.normals.size() != r.points.size())
            throw InputError("normals: expected " + std::to_string(r.points.size()) +
                             " entries (one per point), got " + std::to_string(r.normals.size()));
        for (size_t i = 0; i < r.normals.size(); ++i)
            if (r.normals[i] == glm::dvec3(0.0))  // not by its length: 1e-200 has none, 1e200 an infinite one
                throw InputError("normals[" + std::to_string(i) + "]: must not be zero");
    }
    return r;
}

void printVec3List(std::string& out, const char* key, const std::vector<glm::dvec3>& v) {
    out += "\"";
    out += key;
    out += "\": [";
    for (size_t i = 0; i < v.size(); ++i)
        out += std::string(i ? ", " : "") + "[" + exactNumber(v[i].x) + ", " + exactNumber(v[i].y) + ", " +
               exactNumber(v[i].z) + "]";
    out += "]";
}

bool finite(const std::vector<glm::dvec3>& v) {
    for (const glm::dvec3& p : v)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    return true;
}

int runDeform() {
    DeformRequest req;
    try {
        const std::string text = readTextStream(STDIN_FILENO, "stdin", kMaxDeformBytes);
        const Json doc = parseJson(text, "stdin");
        req = parseRequest(doc);
    } catch (const InputError& e) {
        std::cerr << "stripview deform: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const InputFileError& e) {
        std::cerr << "stripview deform: " << e.what() << "\n";
        return kExitBadInput;
    }

    const StripFrame<double> frame = prepareStrip(req.state, req.l, req.zoom);
    std::vector<glm::dvec3> points, normals;
    std::vector<double> field;
    for (size_t i = 0; i < req.points.size(); ++i) {
        const glm::dvec3 n = req.hasNormals ? unitNormal(req.normals[i]) : glm::dvec3(0, 0, 1);
        const DeformedVertex<double> v = deformVertex(frame, req.l, req.points[i], n, req.options);
        points.push_back(v.position);
        if (req.hasNormals) normals.push_back(v.normal);
        field.push_back(v.field);
    }

    // JSON has no Inf or NaN: a state the bounds let through but the kinematics cannot take
    // (e.g. a huge du with a huge zoom) is refused rather than printed.
    bool ok = finite(points) && finite(normals);
    for (double f : field) ok = ok && std::isfinite(f);
    if (!ok) {
        std::cerr << "stripview deform: state: the deformed points are not finite (the state, zoom and l "
                     "together are too large)\n";
        return kExitBadInput;
    }

    // The whole document is built first so that nothing is printed unless all of it is.
    std::string out = "{";
    printVec3List(out, "points", points);
    if (req.hasNormals) {
        out += ", ";
        printVec3List(out, "normals", normals);
    }
    out += ", \"field\": [";
    for (size_t i = 0; i < field.size(); ++i) out += (i ? ", " : "") + exactNumber(field[i]);
    out += "]}\n";
    try {
        writeStandardOutput(out);  // `>/dev/full` is a failure, not a silent success
    } catch (const OutputError& e) {
        std::cerr << "stripview deform: " << e.what() << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace

CommandRun addDeformCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "deform", "Deform points by one strip state: JSON on stdin, JSON on stdout (see docs/cli.md)");
    (void)cmd;
    return [] { return runDeform(); };
}

}  // namespace stripview::app
