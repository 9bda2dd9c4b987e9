#include "viewer/settings.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "io/json_input.hpp"
#include "io/text.hpp"
#include "render/colormap.hpp"

namespace stripview {

namespace {

const std::vector<std::string> kKeys = {"zoom", "fraction", "time", "mode",  "rigid", "overlay", "normal",
                                        "field", "map",     "range", "min",  "max",   "view",    "focus",
                                        "tess", "lod",   "speed", "loop",  "cam",  "pick",  "colorby",
                                        "pins",  "pulleys", "track", "follow", "chainmap", "aa", "layout"};

const char* pulleyName(PulleyDisplay p) {
    switch (p) {
        case PulleyDisplay::Off: return "off";
        case PulleyDisplay::Translucent: return "translucent";
        case PulleyDisplay::Opaque: return "opaque";
        case PulleyDisplay::Cut: return "cut";
    }
    return "cut";
}

double number(const std::string& key, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(key + ": expected a number, got '" + printable(text, 40) + "'");
    return v;
}

bool flag(const std::string& key, const std::string& text) {
    if (text == "1" || text == "true" || text == "on") return true;
    if (text == "0" || text == "false" || text == "off") return false;
    throw InputError(key + ": expected 1 or 0, got '" + printable(text, 40) + "'");
}

const char* onOff(bool b) { return b ? "1" : "0"; }

const char* lodName(LodMode m) { return m == LodMode::Off ? "off" : m == LodMode::Fine ? "fine" : "auto"; }

std::string choice(const std::string& key, const std::string& value, std::initializer_list<const char*> options) {
    std::string list;
    for (const char* o : options) {
        if (value == o) return value;
        list += (list.empty() ? "" : " | ") + std::string(o);
    }
    throw InputError(key + ": expected " + list + ", got '" + printable(value, 40) + "'");
}

const char* rangeName(RangeMode m) {
    return m == RangeMode::Global ? "global" : m == RangeMode::Frame ? "frame" : "fixed";
}

Camera parseCamera(const std::string& value) {
    std::vector<double> c;
    std::istringstream in(value);
    std::string part;
    while (std::getline(in, part, ',') && c.size() <= 10) c.push_back(number("cam", part));
    if (c.size() != 9 && c.size() != 10) throw InputError("cam: expected 9 numbers (eye, target, up) and an optional fov");
    Camera cam;
    cam.eye = {c[0], c[1], c[2]};
    cam.target = {c[3], c[4], c[5]};
    cam.up = {c[6], c[7], c[8]};
    if (c.size() == 10) {
        if (!(c[9] > 1 && c[9] < 170)) throw InputError("cam: the field of view must be in 1..170 degrees");
        cam.fovY = c[9];
    }
    if (!(glm::length(cam.eye - cam.target) > 0) || !(glm::length(glm::cross(cam.eye - cam.target, cam.up)) > 0))
        throw InputError("cam: the eye must differ from the target and the up vector from the view direction");
    return cam;
}

// A plate index as plain digits, at most 1e9 (sscanf's %lu would take "-1" as 2^64 - 1).
bool plateIndex(const std::string& text, size_t& out) {
    if (text.empty() || text.size() > 10 || text.find_first_not_of("0123456789") != std::string::npos) return false;
    out = size_t(std::stoull(text));
    return out <= 1000000000;
}

void parseFocus(ChainView& v, const std::string& value) {
    if (value.empty()) {
        v.focusFirst = v.focusCount = 0;
        return;
    }
    const size_t colon = value.find(':');
    size_t first = 0, last = 0;
    if (colon == std::string::npos || !plateIndex(value.substr(0, colon), first) ||
        !plateIndex(value.substr(colon + 1), last) || last < first)
        throw InputError("focus: expected FIRST:LAST plate indices, FIRST <= LAST, got '" + printable(value, 40) + "'");
    v.focusFirst = first;
    v.focusCount = last - first + 1;
}

// The keys of ChainView's display and kinematics; false when `key` is none of them.
bool applyViewKey(ChainView& v, const std::string& key, const std::string& value) {
    if (key == "zoom") {
        if (value == "auto") {
            v.autoZoom = true;
        } else {
            char* end = nullptr;
            const double z = std::strtod(value.c_str(), &end);
            if (value.empty() || *end != '\0' || !(z >= 0 && z <= 1e6))
                throw InputError("zoom: expected a factor 0..1e6 or 'auto', got '" + printable(value, 40) + "'");
            v.zoom = z;
            v.autoZoom = false;
        }
    } else if (key == "fraction") {
        const double f = number(key, value);
        if (!(f > 0 && f <= 1)) throw InputError("fraction: must be in (0, 1], got '" + printable(value, 40) + "'");
        v.autoFraction = f;
    } else if (key == "mode") {
        v.kinematics.mode = choice(key, value, {"exact", "simplified"}) == "exact" ? KinematicsMode::Exact
                                                                                   : KinematicsMode::Simplified;
    } else if (key == "rigid") {
        v.kinematics.rigidEnds = flag(key, value);
    } else if (key == "normal") {
        v.kinematics.normal = choice(key, value, {"exact", "rotated"}) == "exact" ? NormalMode::Exact
                                                                                  : NormalMode::Rotated;
    } else if (key == "overlay") {
        v.undeformedOverlay = flag(key, value);
    } else if (key == "field") {
        v.fieldColors = flag(key, value);
    } else if (key == "map") {
        v.map = parseColorMap(choice(key, value, {"viridis", "coolwarm"}));
    } else if (key == "range") {
        const std::string r = choice(key, value, {"global", "frame", "fixed"});
        v.range = r == "global" ? RangeMode::Global : r == "frame" ? RangeMode::Frame : RangeMode::Fixed;
    } else if (key == "min") {
        v.fixedMin = number(key, value);
    } else if (key == "max") {
        v.fixedMax = number(key, value);
    } else if (key == "view") {
        v.view = choice(key, value, {"iso", "top", "front", "side"});
    } else if (key == "focus") {
        parseFocus(v, value);
    } else if (key == "tess") {
        v.tessellation = choice(key, value, {"coarse", "default", "fine"});
    } else if (key == "colorby") {
        if (value.size() > 1024 || !isValidUtf8(value) || value.find_first_of("&=\n\r") != std::string::npos)
            throw InputError("colorby: expected a field name without '&', '=' or line breaks, got '" +
                             printable(value, 40) + "'");
        v.colorBy = value;  // checked against the chain's fields when drawn (chain_view.hpp)
    } else if (key == "pins") {
        v.pins = flag(key, value);

    } else if (key == "pulleys") {
        const std::string p = choice(key, value, {"off", "translucent", "opaque", "cut"});
        v.pulleys = p == "off" ? PulleyDisplay::Off : p == "translucent" ? PulleyDisplay::Translucent
                  : p == "opaque" ? PulleyDisplay::Opaque : PulleyDisplay::Cut;
    } else if (key == "lod") {
        const std::string lod = choice(key, value, {"auto", "fine", "off"});
        v.lod = lod == "off" ? LodMode::Off : lod == "fine" ? LodMode::Fine : LodMode::Auto;
    } else {
        return false;
    }
    return true;
}

void applyOne(ViewSettings& s, const std::string& key, const std::string& value) {
    if (applyViewKey(s.view, key, value)) {
        if (key == "view" || key == "focus") s.camera.reset();  // a preset view or a close-up is fitted
        return;
    }
    if (key == "time") {
        s.time = number(key, value);
    } else if (key == "speed") {
        const double v = number(key, value);
        if (!(v > 0 && v <= 100)) throw InputError("speed: expected 0 < speed <= 100, got '" + printable(value, 40) + "'");
        s.speed = v;
    } else if (key == "loop") {
        s.loop = flag(key, value);
    } else if (key == "cam") {
        s.camera = parseCamera(value);
    } else if (key == "pick") {
        const double p = number(key, value);
        if (p != std::floor(p) || p < -1 || p > 1e9) throw InputError("pick: expected a plate index or -1");
        s.picked = int(p);
    } else if (key == "track") {
        const double p = number(key, value);
        if (p != std::floor(p) || p < -1 || p > 1e9) throw InputError("track: expected a plate index or -1");
        s.track = int(p);
    } else if (key == "follow") {
        s.trackPosition = choice(key, value, {"frame", "position"}) == "position";
    } else if (key == "chainmap") {
        s.chainMap = flag(key, value);
    } else if (key == "aa") {
        const std::string a = choice(key, value, {"auto", "on", "off"});
        s.antialias = a == "auto" ? Antialias::Auto : a == "on" ? Antialias::On : Antialias::Off;
    } else if (key == "layout") {
        const std::string l = choice(key, value, {"auto", "side", "overlay", "single"});
        s.layout = l == "side" ? CompareLayout::Side : l == "overlay" ? CompareLayout::Overlay
                 : l == "single" ? CompareLayout::Single : CompareLayout::Auto;
    } else {
        const std::string near = closestName(key, kKeys);
        std::string known;
        for (const std::string& k : kKeys) known += (known.empty() ? "" : ", ") + k;
        throw InputError(printable(key, 40) + ": unknown key" + (near.empty() ? "" : " (did you mean " + near + "?)") +
                         " (" + known + ")");
    }
}

// "k=v" pairs split at '&' and at line ends; # starts a comment line.
std::vector<std::string> pairsOf(const std::string& text) {
    std::vector<std::string> pairs;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!line.empty() && line[0] == '#') continue;
        std::istringstream in(line);
        std::string pair;
        while (std::getline(in, pair, '&'))
            if (!pair.empty()) pairs.push_back(pair);
    }
    return pairs;
}

}  // namespace

const char* antialiasName(Antialias a) {
    switch (a) {
        case Antialias::Auto: return "auto";
        case Antialias::On: return "on";
        case Antialias::Off: return "off";
    }
    return "auto";
}

const char* compareLayoutName(CompareLayout l) {
    switch (l) {
        case CompareLayout::Auto: return "auto";
        case CompareLayout::Side: return "side";
        case CompareLayout::Overlay: return "overlay";
        case CompareLayout::Single: return "single";
    }
    return "auto";
}

void applySetting(ViewSettings& s, const std::string& key, const std::string& value) {
    ViewSettings next = s;
    applyOne(next, key, value);
    s = next;
}

void checkSettings(const ViewSettings& s) {
    const ChainView& v = s.view;
    if (v.range == RangeMode::Fixed && !(v.fixedMax > v.fixedMin))
        throw InputError("range: fixed needs min < max, got min " + exactNumber(v.fixedMin) + ", max " +
                         exactNumber(v.fixedMax));
}

std::string applySettings(ViewSettings& s, const std::string& text, std::vector<std::string>* applied) {
    // The first problems that fit in about 300 characters, then how many more: 9000 unknown
    // keys are one short line, not 1.7 MB.
    constexpr size_t kShownChars = 300;
    std::string errors;
    size_t problems = 0, shown = 0;
    const auto fail = [&](const std::string& e) {
        if (shown == problems++ && (errors.empty() || errors.size() + 2 + e.size() <= kShownChars))
            errors += (errors.empty() ? "" : "; ") + e, ++shown;
    };
    ViewSettings next = s;
    for (const std::string& pair : pairsOf(text)) {
        const size_t eq = pair.find('=');
        try {
            const std::string key = pair.substr(0, eq);
            applyOne(next, key, eq == std::string::npos ? "" : pair.substr(eq + 1));
            if (applied) applied->push_back(key);
        } catch (const InputError& e) {
            fail(e.what());
        }
    }
    try {
        checkSettings(next);
    } catch (const InputError& e) {  // the range stays as it was; the other keys apply
        fail(e.what());
        next.view.range = s.view.range;
        next.view.fixedMin = s.view.fixedMin;
        next.view.fixedMax = s.view.fixedMax;
    }
    if (problems > shown) errors += "; and " + std::to_string(problems - shown) + " more";
    s = next;
    return errors;
}

void applySettingsStrict(ViewSettings& s, const std::string& text, const std::string& what) {
    ViewSettings next = s;
    const std::string errors = applySettings(next, text);
    if (!errors.empty()) throw InputError(what + ": " + errors);
    s = next;
}

std::string formatSettings(const ViewSettings& s) {
    const ChainView& v = s.view;
    std::string t = "zoom=" + (v.autoZoom ? std::string("auto") : exactNumber(v.zoom));
    if (!std::isnan(s.time)) t += "&time=" + exactNumber(s.time);
    t += std::string("&mode=") + (v.kinematics.mode == KinematicsMode::Exact ? "exact" : "simplified");
    t += std::string("&rigid=") + onOff(v.kinematics.rigidEnds);
    t += std::string("&overlay=") + onOff(v.undeformedOverlay);
    t += std::string("&normal=") + (v.kinematics.normal == NormalMode::Exact ? "exact" : "rotated");
    t += std::string("&field=") + onOff(v.fieldColors);
    t += std::string("&map=") + colorMapName(v.map);
    t += std::string("&range=") + rangeName(v.range);
    if (v.range == RangeMode::Fixed) t += "&min=" + exactNumber(v.fixedMin) + "&max=" + exactNumber(v.fixedMax);
    t += "&view=" + v.view;
    t += "&speed=" + exactNumber(s.speed);
    t += std::string("&loop=") + onOff(s.loop);
    const ChainView defaults;
    if (v.autoFraction != defaults.autoFraction) t += "&fraction=" + exactNumber(v.autoFraction);
    if (v.tessellation != defaults.tessellation) t += "&tess=" + v.tessellation;
    if (!v.colorBy.empty()) t += "&colorby=" + v.colorBy;
    if (v.pins != defaults.pins) t += std::string("&pins=") + onOff(v.pins);
    if (v.pulleys != defaults.pulleys) t += std::string("&pulleys=") + pulleyName(v.pulleys);
    if (v.lod != defaults.lod) t += std::string("&lod=") + lodName(v.lod);
    if (v.focusCount > 0)
        t += "&focus=" + std::to_string(v.focusFirst) + ":" + std::to_string(v.focusFirst + v.focusCount - 1);
    if (s.picked >= 0) t += "&pick=" + std::to_string(s.picked);
    if (s.track >= 0) t += "&track=" + std::to_string(s.track);
    if (s.trackPosition) t += "&follow=position";
    if (s.chainMap) t += "&chainmap=1";
    if (s.antialias != Antialias::Auto) t += std::string("&aa=") + antialiasName(s.antialias);
    if (s.layout != CompareLayout::Auto) t += std::string("&layout=") + compareLayoutName(s.layout);
    if (s.camera) {
        const Camera& c = *s.camera;
        t += "&cam=";
        const double n[9] = {c.eye.x, c.eye.y, c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z};
        for (int i = 0; i < 9; ++i) t += (i ? "," : "") + exactNumber(n[i]);
        if (c.fovY != Camera{}.fovY) t += "," + exactNumber(c.fovY);
    }
    return t;
}

}  // namespace stripview
