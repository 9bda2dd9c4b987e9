// `stripview deform`: one JSON document on stdin -> deformed points on stdout.
#include <cstdio>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>

#include "app/commands.hpp"
#include "core/strip.hpp"
#include "io/json_input.hpp"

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

DeformRequest parseRequest(const Json& doc) {
    if (!doc.is_object()) throw InputError("document: expected an object");
    DeformRequest r;
    r.l = requireNumber(doc, "l", "");
    if (r.l <= 0) throw InputError("l: must be > 0");
    if (!doc.contains("state")) throw InputError("state: missing");
    r.state = parseStripState(doc.at("state"), "state");
    r.zoom = optionalNumber(doc, "zoom", 1.0, "");
    if (r.zoom < 0) throw InputError("zoom: must be >= 0");
    r.options = parseDeformOptions(doc, "");
    r.points = requireVec3List(doc, "points", "");
    if (doc.contains("normals")) {
        r.hasNormals = true;
        r.normals = requireVec3List(doc, "normals", "");
        if (r.normals.size() != r.points.size())
            throw InputError("normals: expected " + std::to_string(r.points.size()) +
                             " entries (one per point), got " + std::to_string(r.normals.size()));
        for (size_t i = 0; i < r.normals.size(); ++i)
            if (glm::length(r.normals[i]) == 0)
                throw InputError("normals[" + std::to_string(i) + "]: must not be zero");
    }
    return r;
}

void printVec3List(std::string& out, const char* key, const std::vector<glm::dvec3>& v) {
    char buf[96];
    out += "\"";
    out += key;
    out += "\": [";
    for (size_t i = 0; i < v.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%s[%.17g, %.17g, %.17g]", i ? ", " : "", v[i].x, v[i].y, v[i].z);
        out += buf;
    }
    out += "]";
}

int runDeform() {
    const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    DeformRequest req;
    try {
        const Json doc = parseJson(text, "stdin");
        req = parseRequest(doc);
    } catch (const InputError& e) {
        std::cerr << "stripview deform: " << e.what() << "\n";
        return kExitBadInput;
    }

    const StripFrame<double> frame = prepareStrip(req.state, req.l, req.zoom);
    std::vector<glm::dvec3> points, normals;
    std::vector<double> field;
    for (size_t i = 0; i < req.points.size(); ++i) {
        const glm::dvec3 n = req.hasNormals ? glm::normalize(req.normals[i]) : glm::dvec3(0, 0, 1);
        const DeformedVertex<double> v = deformVertex(frame, req.l, req.points[i], n, req.options);
        points.push_back(v.position);
        if (req.hasNormals) normals.push_back(v.normal);
        field.push_back(v.field);
    }

    // The whole document is built first so that nothing is printed unless all of it is.
    std::string out = "{";
    printVec3List(out, "points", points);
    if (req.hasNormals) {
        out += ", ";
        printVec3List(out, "normals", normals);
    }
    out += ", \"field\": [";
    char buf[32];
    for (size_t i = 0; i < field.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", field[i]);
        out += buf;
    }
    out += "]}\n";
    std::fwrite(out.data(), 1, out.size(), stdout);
    return kExitOk;
}

}  // namespace

CommandRun addDeformCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "deform", "Deform points by one strip state: JSON on stdin, JSON on stdout (see README)");
    (void)cmd;
    return [] { return runDeform(); };
}

}  // namespace stripview::app
