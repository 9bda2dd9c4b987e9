#include "io/json_input.hpp"

#include <cmath>
#include <cstdio>

#include "core/limits.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"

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

// |value| <= bound, checked on a number already known to be finite.
double bounded(double v, double bound, const std::string& where, const char* unit) {
    if (std::fabs(v) > bound) {
        throw InputError(where + ": " + formatValue(v, 6) + " is beyond the bound of " + formatValue(bound, 6) + unit +
                         " (docs/limits.md)");
    }
    return v;
}

bool isJsonSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isJsonStructure(char c) { return c == '[' || c == '{' || c == ']' || c == '}' || c == ',' || c == ':'; }

// One pass over the text, building nothing: refuses a nesting deeper than kMaxJsonDepth or
// more than maxValues values (containers, strings and keys, numbers and literals), at the
// byte where the bound is passed (counted from 1, as the parser's messages count). Malformed
// text is left to the parser, which reports it.
void checkJsonBounds(const std::string& text, const std::string& source, size_t maxValues) {
    size_t depth = 0, values = 0;
    bool inString = false, inScalar = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;  // the escaped byte cannot end the string
            else if (c == '"') inString = false;
            continue;
        }
        const bool scalarByte = !isJsonSpace(c) && !isJsonStructure(c) && c != '"';
        const bool starts = c == '"' || c == '[' || c == '{' || (scalarByte && !inScalar);
        inScalar = scalarByte;
        if (c == '"') inString = true;
        if (c == ']' || c == '}') {
            if (depth == 0) return;  // unbalanced: the parser says where
            --depth;
        }
        if ((c == '[' || c == '{') && ++depth > limits::kMaxJsonDepth)
            throw InputError(source + ": JSON nested deeper than " + std::to_string(limits::kMaxJsonDepth) +
                             " levels at byte " + std::to_string(i + 1) + " (docs/limits.md)");
        if (starts && ++values > maxValues)
            throw InputError(source + ": more than " + std::to_string(maxValues) +
                             " JSON values (docs/limits.md), the one at byte " + std::to_string(i + 1) + " among them");
    }
}

}  // namespace

void requireKnownKeys(const Json& obj, const std::vector<std::string>& known, const std::string& path) {
    if (!obj.is_object()) return;
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool ok = false;
        for (const std::string& k : known) ok = ok || it.key() == k;
        if (ok) continue;
        const std::string near = closestName(it.key(), known);
        throw InputError(join(path, printable(it.key(), 60)) + ": unknown key" +
                         (near.empty() ? "" : " (did you mean " + join(path, near) + "?)"));
    }
}

// Reads the text up to its first error, building nothing, for the last key before it.
struct LastKeyReader : nlohmann::json_sax<Json> {
    std::string lastKey;
    bool key(string_t& k) override {
        lastKey = k;
        return true;
    }
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
};

Json parseJson(const std::string& text, const std::string& source, size_t maxValues) {
    checkJsonBounds(text, source, maxValues);  // before anything is built or recursed over
    // The parser reports a byte offset; the last key before it makes the message findable. It
    // is found by a second reading, on failure only: the parser with a callback erases
    // discarded values by a scan of the parent at each object's end, quadratic in an array of
    // objects (4 M of "{}" took minutes).
    const auto where = [&] {
        LastKeyReader reader;
        Json::sax_parse(text, &reader);
        // The key is the input's own text: escaped, so a "\n" or "\u001b" in it stays on the line.
        return reader.lastKey.empty() ? std::string()
                                      : " (in the value of \"" + printable(reader.lastKey, 60) + "\")";
    };
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& e) {
        throw InputError(source + ": malformed JSON at byte " + std::to_string(e.byte) + where());
    } catch (const Json::exception& e) {
        // e.g. out_of_range 406: a number beyond double, which JSON cannot mean as Inf
        const std::string what = e.what();
        throw InputError(source + ": " + printable(what.substr(what.find(']') + 2), 120) + where());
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
    requireKnownKeys(obj, {"A", "B", "phi0", "phi1", "du0", "du1", "f0", "g0", "f1", "g1"}, path);
    StripState s;
    s.A = requireVec3(obj, "A", path);
    s.B = requireVec3(obj, "B", path);
    for (const char* key : {"A", "B"})
        for (int c = 0; c < 3; ++c)
            bounded((key[0] == 'A' ? s.A : s.B)[c], limits::kMaxCoordinate,
                    join(path, key) + "[" + std::to_string(c) + "]", " m");
    const std::string p = path;
    s.phi0 = bounded(requireNumber(obj, "phi0", path), limits::kMaxAngle, join(p, "phi0"), "");
    s.phi1 = bounded(requireNumber(obj, "phi1", path), limits::kMaxAngle, join(p, "phi1"), "");
    s.du0 = bounded(requireNumber(obj, "du0", path), limits::kMaxAngle, join(p, "du0"), "");
    s.du1 = bounded(requireNumber(obj, "du1", path), limits::kMaxAngle, join(p, "du1"), "");
    s.f0 = bounded(optionalNumber(obj, "f0", 0, path), limits::kMaxField, join(p, "f0"), "");
    s.g0 = bounded(optionalNumber(obj, "g0", 0, path), limits::kMaxField, join(p, "g0"), "");
    s.f1 = bounded(optionalNumber(obj, "f1", 0, path), limits::kMaxField, join(p, "f1"), "");
    s.g1 = bounded(optionalNumber(obj, "g1", 0, path), limits::kMaxField, join(p, "g1"), "");
    return s;
}

DeformOptions parseDeformOptions(const Json& obj, const std::string& path, const DeformOptions& fallback) {
    DeformOptions o = fallback;
    if (obj.contains("mode"))
        o.mode = optionalChoice(obj, "mode", {"exact", "simplified"}, path) == "exact" ? KinematicsMode::Exact
                                                                                       : KinematicsMode::Simplified;
    o.rigidEnds = optionalBool(obj, "rigid_ends", fallback.rigidEnds, path);
    if (obj.contains("normal"))
        o.normal = optionalChoice(obj, "normal", {"exact", "rotated"}, path) == "exact" ? NormalMode::Exact
                                                                                        : NormalMode::Rotated;
    return o;
}

}  // namespace stripview
