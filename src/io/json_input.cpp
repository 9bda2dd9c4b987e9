#include "io/json_input.hpp"

#include <cmath>

namespace stripview {

namespace {

std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

std::string typeName(const Json& j) { return j.type_name(); }

double asFiniteNumber(const Json& v, const std::string& where) {
    if (!v.is_number()) throw InputError(where + ": expected a number, got " + typeName(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw InputError(where + ": must be finite");
    return x;
}

glm::dvec3 asVec3(const Json& v, const std::string& where) {
    if (!v.is_array() || v.size() != 3)
        throw InputError(where + ": expected an array of 3 numbers");
    return {asFiniteNumber(v[0], where + "[0]"), asFiniteNumber(v[1], where + "[1]"),
            asFiniteNumber(v[2], where + "[2]")};
}

const Json& require(const Json& obj, const char* key, const std::string& path) {
    if (!obj.is_object()) throw InputError((path.empty() ? "document" : path) + ": expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) throw InputError(join(path, key) + ": missing");
    return *it;
}

}  // namespace

Json parseJson(const std::string& text, const std::string& source) {
    // The parser reports a byte offset; the last key it read makes the message findable.
    std::string lastKey;
    const Json::parser_callback_t trackKeys = [&](int, Json::parse_event_t event, Json& parsed) {
        if (event == Json::parse_event_t::key) lastKey = parsed.get<std::string>();
        return true;
    };
    auto where = [&] { return lastKey.empty() ? std::string() : " (in the value of \"" + lastKey + "\")"; };
    try {
        return Json::parse(text, trackKeys);
    } catch (const Json::parse_error& e) {
        throw InputError(source + ": malformed JSON at byte " + std::to_string(e.byte) + where());
    } catch (const Json::exception& e) {
        // e.g. out_of_range 406: a number beyond double, which JSON cannot mean as Inf
        const std::string what = e.what();
        throw InputError(source + ": " + what.substr(what.find(']') + 2) + where());
    }
}

double requireNumber(const Json& obj, const char* key, const std::string& path) {
    return asFiniteNumber(require(obj, key, path), join(path, key));
}

double optionalNumber(const Json& obj, const char* key, double fallback, const std::string& path) {
    if (!obj.contains(key)) return fallback;
    return requireNumber(obj, key, path);
}

bool optionalBool(const Json& obj, const char* key, bool fallback, const std::string& path) {
    if (!obj.contains(key)) return fallback;
    const Json& v = obj.at(key);
    if (!v.is_boolean()) throw InputError(join(path, key) + ": expected true or false, got " + typeName(v));
    return v.get<bool>();
}

std::string optionalChoice(const Json& obj, const char* key, const std::vector<std::string>& choices,
                           const std::string& path) {
    if (!obj.contains(key)) return choices.front();
    const Json& v = obj.at(key);
    if (v.is_string()) {
        for (const auto& c : choices)
            if (v.get<std::string>() == c) return c;
    }
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
    throw InputError(join(path, key) + ": expected one of " + list);
}

glm::dvec3 requireVec3(const Json& obj, const char* key, const std::string& path) {
    return asVec3(require(obj, key, path), join(path, key));
}

std::vector<glm::dvec3> requireVec3List(const Json& obj, const char* key, const std::string& path) {
    const Json& v = require(obj, key, path);
    const std::string where = join(path, key);
    if (!v.is_array()) throw InputError(where + ": expected an array of [x,y,z]");
    std::vector<glm::dvec3> out;
    out.reserve(v.size());
    for (size_t i = 0; i < v.size(); ++i) out.push_back(asVec3(v[i], where + "[" + std::to_string(i) + "]"));
    return out;
}

StripState parseStripState(const Json& obj, const std::string& path) {
    if (!obj.is_object()) throw InputError((path.empty() ? "state" : path) + ": expected an object");
    StripState s;
    s.A = requireVec3(obj, "A", path);
    s.B = requireVec3(obj, "B", path);
    s.phi0 = requireNumber(obj, "phi0", path);
    s.phi1 = requireNumber(obj, "phi1", path);
    s.du0 = requireNumber(obj, "du0", path);
    s.du1 = requireNumber(obj, "du1", path);
    s.f0 = optionalNumber(obj, "f0", 0, path);
    s.g0 = optionalNumber(obj, "g0", 0, path);
    s.f1 = optionalNumber(obj, "f1", 0, path);
    s.g1 = optionalNumber(obj, "g1", 0, path);
    return s;
}

DeformOptions parseDeformOptions(const Json& obj, const std::string& path) {
    DeformOptions o;
    o.mode = optionalChoice(obj, "mode", {"exact", "simplified"}, path) == "exact"
                 ? KinematicsMode::Exact
                 : KinematicsMode::Simplified;
    o.rigidEnds = optionalBool(obj, "rigid_ends", true, path);
    o.normal = optionalChoice(obj, "normal", {"exact", "rotated"}, path) == "exact" ? NormalMode::Exact
                                                                                    : NormalMode::Rotated;
    return o;
}

}  // namespace stripview
