// Reading the strip inputs that `stripview deform`, scene files and tests share.
//
// Every failure is an InputError whose message names the key path (e.g. "state.phi0: ..."),
// so the command line can print it as one line and exit with status 2.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/limits.hpp"
#include "core/strip.hpp"

namespace stripview {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

using Json = nlohmann::json;

// Parses text as JSON; `source` (a file name or "stdin") leads the message on failure. A text
// nested deeper than limits::kMaxJsonDepth or of more than maxValues values (containers,
// strings and keys, numbers, literals) is refused before the parser builds anything
// (docs/limits.md).
Json parseJson(const std::string& text, const std::string& source, size_t maxValues = limits::kMaxJsonValues);

// Refuses a key of obj that is not in `known`, naming it (escaped) and the closest known key:
// "zooom: unknown key (did you mean zoom?)". One misspelt key must not be ignored silently.
void requireKnownKeys(const Json& obj, const std::vector<std::string>& known, const std::string& path);

// A finite number at obj[key]; `path` is the key path of obj for messages ("" at the top).
double requireNumber(const Json& obj, const char* key, const std::string& path);
double optionalNumber(const Json& obj, const char* key, double fallback, const std::string& path);
bool optionalBool(const Json& obj, const char* key, bool fallback, const std::string& path);
// One of `choices` (the first is the default when the key is absent).
std::string optionalChoice(const Json& obj, const char* key, const std::vector<std::string>& choices,
                           const std::string& path);
glm::dvec3 requireVec3(const Json& obj, const char* key, const std::string& path);
std::vector<glm::dvec3> requireVec3List(const Json& obj, const char* key, const std::string& path);

// A strip state object: A, B, phi0, phi1, du0, du1 required; f0 g0 f1 g1 default to 0; no
// other key. Values past core/limits.hpp (|A|, |B| <= 1e6 m, angles and slopes <= 1e6, fields
// <= 1e30) are refused like NaN.
StripState parseStripState(const Json& obj, const std::string& path);

// "mode", "rigid_ends", "normal" keys of obj (all optional: an absent one is fallback's).
DeformOptions parseDeformOptions(const Json& obj, const std::string& path, const DeformOptions& fallback = {});

}  // namespace stripview
