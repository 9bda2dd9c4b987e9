#include "viewer/settings.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"
#include "image/colormap.hpp"

namespace stripview {

namespace {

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

const char* rangeName(RangeMode m) { return rangeModeName(m); }

}  // namespace

const char* rangeModeName(RangeMode m) {
    switch (m) {
        case RangeMode::Auto: return "auto";
        case RangeMode::Global: return "global";
        case RangeMode::Symmetric: return "symmetric";
        case RangeMode::Frame: return "frame";
        case RangeMode::Fixed: return "fixed";
    }
    return "auto";
}

namespace {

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

// A whole number in lo..hi (or 0 where zero is allowed: none).
int wholeNumber(const std::string& key, const std::string& value, int lo, int hi, bool zero) {
    const double n = number(key, value);
    if (n != std::floor(n) || !((n >= lo && n <= hi) || (zero && n == 0)))
        throw InputError(key + ": expected a whole number " + (zero ? "0 or " : "") + std::to_string(lo) + ".." +
                         std::to_string(hi) + ", got '" + printable(value, 40) + "'");
    return int(n);
}

int plateOrNone(const std::string& key, const std::string& value) {
    const double p = number(key, value);
    if (p != std::floor(p) || p < -1 || p > 1e9) throw InputError(key + ": expected a plate index or -1");
    return int(p);
}

std::string cameraText(const ViewSettings& s) {
    if (!s.camera) return "";
    const Camera& c = *s.camera;
    std::string t;
    const double n[9] = {c.eye.x, c.eye.y, c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z};
    for (int i = 0; i < 9; ++i) t += (i ? "," : "") + exactNumber(n[i]);
    if (c.fovY != Camera{}.fovY) t += "," + exactNumber(c.fovY);
    return t;
}

// canvas=WxH, each 1..8192.
void parseCanvas(ViewSettings& s, const std::string& value) {
    const size_t x = value.find('x');
    size_t w = 0, h = 0;
    if (x == std::string::npos || !plateIndex(value.substr(0, x), w) || !plateIndex(value.substr(x + 1), h) ||
        w < 1 || h < 1 || w > 8192 || h > 8192)
        throw InputError("canvas: expected WxH, each 1..8192, got '" + printable(value, 40) + "'");
    s.page.canvasWidth = int(w);
    s.page.canvasHeight = int(h);
}

// A whole number for the demo chain (its own check, checkDemo, says which are taken).
int demoNumber(const std::string& key, const std::string& value) {
    const double n = number(key, value);
    if (n != std::floor(n) || std::abs(n) > 1e9)
        throw InputError(key + ": expected a whole number, got '" + printable(value, 40) + "'");
    return int(n);
}

// The demo chain's own check (chain/demo_chain.hpp), its message under the key's name.
void checkDemo(const std::string& key, const DemoParams& d) {
    try {
        validateDemoParams(d);
    } catch (const std::invalid_argument& e) {
        const std::string why = e.what();
        const size_t colon = why.find(": ");
        throw InputError(key + ": " + (colon == std::string::npos ? why : why.substr(colon + 2)));
    }
}

using Parse = std::function<void(ViewSettings&, const std::string&)>;
using Text = std::function<std::string(const ViewSettings&)>;

// A whole-number key of the page's demo chain (links, across): `field` of its DemoParams, set
// only when the demo chain's own check takes the whole.
template <int DemoParams::*field>
std::pair<Parse, Text> demoKeyParts(const char* key) {
    return {[key](ViewSettings& s, const std::string& v) {
                DemoParams d = s.page.demo;
                d.*field = demoNumber(key, v);
                checkDemo(key, d);
                s.page.demo = d;
            },
            [](const ViewSettings& s) { return std::to_string(s.page.demo.*field); }};
}

SettingKey named(const char* name, SettingType type) {
    SettingKey k;
    k.name = name;
    k.type = type;
    return k;
}

// A flag key over the bool `ref(s)` returns.
template <class Ref>
SettingKey flagKey(const char* name, Ref ref) {
    SettingKey k = named(name, SettingType::Flag);
    k.choices = {{"1", "on"}, {"0", "off"}};
    k.parse = [ref](ViewSettings& s, const std::string& v) { ref(s) = v == "1"; };
    // ref only reads the flag here: one accessor for both directions.
    k.text = [ref](const ViewSettings& s) { return std::string(onOff(ref(const_cast<ViewSettings&>(s)))); };
    return k;
}

SettingKey choiceKey(const char* name, std::vector<SettingChoice> choices, Parse parse, Text text) {
    SettingKey k = named(name, SettingType::Choice);
    k.choices = std::move(choices);
    k.parse = std::move(parse);
    k.text = std::move(text);
    return k;
}

SettingKey valueKey(const char* name, SettingType type, Parse parse, Text text) {
    SettingKey k = named(name, type);
    k.parse = std::move(parse);
    k.text = std::move(text);
    return k;
}

// The rest of a key: what it means, its CLI option, who uses it, what it changes.
SettingKey with(SettingKey k, const char* about, const char* cli, const char* help, unsigned frontEnds,
                unsigned effects, bool always = false) {
    k.about = about;
    k.cli = cli;
    k.help = help;
    k.frontEnds = frontEnds;
    k.effects = effects;
    k.always = always;
    return k;
}

SettingKey cliFlag(SettingKey k, const char* value) {
    k.cliValue = value;
    return k;
}

// The vocabulary, in the order formatSettings writes it.
std::vector<SettingKey> makeTable() {
    std::vector<SettingKey> t;
    const bool always = true;
    t.push_back(with(valueKey("zoom", SettingType::Number,
                              [](ViewSettings& s, const std::string& value) {
                                  ChainView& v = s.view;
                                  if (value == "auto") {
                                      v.autoZoom = true;
                                      return;
                                  }
                                  char* end = nullptr;
                                  const double z = std::strtod(value.c_str(), &end);
                                  if (value.empty() || *end != '\0' || !(z >= 0 && z <= 1e6))
                                      throw InputError("zoom: expected a factor 0..1e6 or 'auto', got '" +
                                                       printable(value, 40) + "'");
                                  v.zoom = z;
                                  v.autoZoom = false;
                              },
                              [](const ViewSettings& s) {
                                  return s.view.autoZoom ? std::string("auto") : exactNumber(s.view.zoom);
                              }),
                     "a factor 0..1e6, or `auto` (from the run's largest deformation, `fraction`)", "--zoom",
                     "Deformation zoom factor, or 'auto' (the default: from the run's largest deformation)",
                     kEveryFrontEnd, kExtent, always));
    t.back().checkbox = SettingKey::Checkbox{"auto", ""};  // the page's "auto" box beside its zoom
    t.push_back(with(valueKey("time", SettingType::Number,
                              [](ViewSettings& s, const std::string& value) { s.time = number("time", value); },
                              [](const ViewSettings& s) { return std::isnan(s.time) ? "" : exactNumber(s.time); }),
                     "s, any finite time (interpolated between frames); none: the first frame", "--time",
                     "Time in s, interpolated between frames", kEveryFrontEnd, kRedraw));
    t.push_back(with(choiceKey("mode", {{"exact", "exact"}, {"simplified", "simplified"}},
                               [](ViewSettings& s, const std::string& v) {
                                   s.view.kinematics.mode = v == "exact" ? KinematicsMode::Exact : KinematicsMode::Simplified;
                               },
                               [](const ViewSettings& s) {
                                   return std::string(s.view.kinematics.mode == KinematicsMode::Exact ? "exact" : "simplified");
                               }),
                     "the kinematics", "--mode", "exact | simplified kinematics", kEveryFrontEnd, kExtent, always));
    t.push_back(with(cliFlag(flagKey("rigid", [](ViewSettings& s) -> bool& { return s.view.kinematics.rigidEnds; }), "0"),
                     "rigid plate ends", "--no-rigid-ends", "Ends follow the cubic instead of staying rigid",
                     kEveryFrontEnd, kExtent, always));
    t.push_back(with(cliFlag(flagKey("overlay", [](ViewSettings& s) -> bool& { return s.view.undeformedOverlay; }), "1"),
                     "the undeformed chain, translucent", "--overlay", "The undeformed chain, translucent green",
                     kDrawing, kExtent, always));
    t.push_back(with(choiceKey("normal", {{"exact", "exact"}, {"rotated", "rotated"}},
                               [](ViewSettings& s, const std::string& v) {
                                   s.view.kinematics.normal = v == "exact" ? NormalMode::Exact : NormalMode::Rotated;
                               },
                               [](const ViewSettings& s) {
                                   return std::string(s.view.kinematics.normal == NormalMode::Exact ? "exact" : "rotated");
                               }),
                     "the normals", "--normal", "exact | rotated normals", kEveryFrontEnd, kRedraw, always));
    t.push_back(with(cliFlag(flagKey("field", [](ViewSettings& s) -> bool& { return s.view.fieldColors; }), "0"),
                     "field colours (else plain grey)", "--no-field", "Plain grey, no field colours", kDrawing, kRedraw,
                     always));
    t.push_back(with(cliFlag(flagKey("bodyfield", [](ViewSettings& s) -> bool& { return s.view.bodyField; }), "1"),
                     "the pins and sheaves coloured by the bodies' own field (the results' body field, e.g. the "
                     "demo pins' contact force in N), with a second colour bar; its range follows `range` over the "
                     "bodies' values (`fixed`: over all frames); plain where the run's bodies have no field",
                     "--body-field", "Colour the pins and sheaves by the bodies' field (second colour bar)",
                     kDrawing, kRescan));
    std::vector<SettingChoice> maps;
    for (ColorMap m : colorMaps()) maps.push_back({colorMapName(m), colorMapLabel(m)});
    t.push_back(with(choiceKey("map", maps,
                               [](ViewSettings& s, const std::string& v) { s.view.map = parseColorMap(v); },
                               [](const ViewSettings& s) { return std::string(colorMapName(s.view.map)); }),
                     "the colour map: sequential viridis, cividis, batlow; diverging coolwarm, vik, roma (for a signed "
                     "quantity: `range=auto` centres them at zero)",
                     "--colormap", "viridis | cividis | batlow | coolwarm | vik | roma", kEveryFrontEnd, kRedraw, always));
    t.push_back(with(choiceKey("range",
                               {{"auto", "auto"},
                                {"global", "all frames"},
                                {"symmetric", "all frames, centred at 0"},
                                {"frame", "this frame"},
                                {"fixed", "fixed (min, max)", false}},
                               [](ViewSettings& s, const std::string& r) {
                                   s.view.range = r == "auto"        ? RangeMode::Auto
                                                : r == "global"    ? RangeMode::Global
                                                : r == "symmetric" ? RangeMode::Symmetric
                                                : r == "frame"     ? RangeMode::Frame
                                                                   : RangeMode::Fixed;
                               },
                               [](const ViewSettings& s) { return std::string(rangeName(s.view.range)); }),
                     "the field colour range: over all frames; the same centred at zero (-m..m, m the largest "
                     "magnitude); this frame; or `min`..`max` (both given, `min` < `max`; the command line refuses "
                     "bounds without `fixed`). `auto`: `symmetric` for a signed quantity (strain, twist, "
                     "twist_rate, curvature, slope, their max: and min:, diff:) on a diverging map, else `global`. "
                     "All but `fixed` are widened to the legend's enclosing round ticks",
                     "--range", "Field colour range: auto | global (all frames) | symmetric (centred at 0) | frame | fixed",
                     kEveryFrontEnd, kRedraw, always));
    const auto fixed = [](const ViewSettings& s) { return s.view.range == RangeMode::Fixed; };
    SettingKey min = with(valueKey("min", SettingType::Number,
                                   [](ViewSettings& s, const std::string& v) { s.view.fixedMin = number("min", v); },
                                   [](const ViewSettings& s) { return exactNumber(s.view.fixedMin); }),
                          "the fixed colour range's low end (with `range=fixed`)", "--range-min", "With --range fixed",
                          kEveryFrontEnd, kRedraw);
    min.written = fixed;
    t.push_back(min);
    SettingKey max = with(valueKey("max", SettingType::Number,
                                   [](ViewSettings& s, const std::string& v) { s.view.fixedMax = number("max", v); },
                                   [](const ViewSettings& s) { return exactNumber(s.view.fixedMax); }),
                          "the fixed colour range's high end (with `range=fixed`)", "--range-max", "With --range fixed",
                          kEveryFrontEnd, kRedraw);
    max.written = fixed;
    t.push_back(max);
    t.push_back(with(valueKey("ticks", SettingType::Number,
                              [](ViewSettings& s, const std::string& v) { s.view.ticks.count = wholeNumber("ticks", v, 3, 15, false); },
                              [](const ViewSettings& s) { return std::to_string(s.view.ticks.count); }),
                     "the legend's ticks wanted, 3..15, give or take one (round, on a 1-2-5 step)", "--ticks",
                     "Legend ticks wanted, 3..15 (6: 5 to 7 round ticks)", kEveryFrontEnd, kRedraw));
    t.push_back(with(choiceKey("notation", {{"auto", "auto"}, {"fixed", "fixed"}, {"scientific", "scientific"}},
                               [](ViewSettings& s, const std::string& v) {
                                   s.view.ticks.format = v == "fixed"        ? NumberFormat::Fixed
                                                       : v == "scientific" ? NumberFormat::Scientific
                                                                           : NumberFormat::Auto;
                               },
                               [](const ViewSettings& s) { return std::string(numberFormatName(s.view.ticks.format)); }),
                     "the legend's numbers: plain, with the power of ten in the title when the ticks are below 1e-3 "
                     "or from 1e5 on (`auto`), always plain (`fixed`), always with the largest tick's power of ten "
                     "(`scientific`)",
                     "--notation", "Legend numbers: auto | fixed | scientific", kEveryFrontEnd, kRedraw));
    t.push_back(with(choiceKey("view", {{"iso", "Iso"}, {"top", "Top"}, {"front", "Front"}, {"side", "Side"}},
                               [](ViewSettings& s, const std::string& v) {
                                   s.view.view = v;
                                   s.camera.reset();  // a preset view is fitted
                               },
                               [](const ViewSettings& s) { return s.view.view; }),
                     "the camera preset (fits the camera)", "--view", "iso | top | front | side", kDrawing, kRefit,
                     always));
    SettingKey speed = with(valueKey("speed", SettingType::Number,
                                     [](ViewSettings& s, const std::string& value) {
                                         const double v = number("speed", value);
                                         if (!(v > 0 && v <= 100))
                                             throw InputError("speed: expected 0 < speed <= 100, got '" +
                                                              printable(value, 40) + "'");
                                         s.speed = v;
                                     },
                                     [](const ViewSettings& s) { return exactNumber(s.speed); }),
                            "playback: simulation seconds per second, 0 < s <= 100", "--speed",
                            "Playback speed (1: real time)", kView | kVideo | kWeb, kRedraw, always);
    speed.choices = {{"0.1", "0.1×"}, {"0.25", "0.25×"}, {"0.5", "0.5×"}, {"1", "1×"}, {"2", "2×"}, {"4", "4×"}};
    t.push_back(speed);
    t.push_back(with(flagKey("loop", [](ViewSettings& s) -> bool& { return s.loop; }),
                     "playback: past the last frame back to the first, else stop there", "", "", kView | kWeb, kRedraw,
                     always));
    t.push_back(with(valueKey("fraction", SettingType::Number,
                              [](ViewSettings& s, const std::string& value) {
                                  const double f = number("fraction", value);
                                  if (!(f > 0 && f <= 1))
                                      throw InputError("fraction: must be in (0, 1], got '" + printable(value, 40) + "'");
                                  s.view.autoFraction = f;
                              },
                              [](const ViewSettings& s) { return exactNumber(s.view.autoFraction); }),
                     "auto zoom: the largest deformation as this fraction of a pitch, (0, 1]", "--auto-fraction",
                     "Auto zoom shows the largest deformation as this fraction of a pitch over the run (0.2)",
                     kEveryFrontEnd, kExtent));
    t.push_back(with(choiceKey("tess", {{"coarse", "coarse"}, {"default", "default"}, {"fine", "fine"}},
                               [](ViewSettings& s, const std::string& v) { s.view.tessellation = v; },
                               [](const ViewSettings& s) { return s.view.tessellation; }),
                     "the plate meshes", "--tessellation", "coarse | default | fine plate meshes", kEveryFrontEnd,
                     kRemesh | kExtent));
    t.push_back(with(valueKey("colorby", SettingType::Text,
                              [](ViewSettings& s, const std::string& value) {
                                  if (value.size() > 1024 || !isValidUtf8(value) ||
                                      value.find_first_of("&=\n\r") != std::string::npos)
                                      throw InputError(
                                          "colorby: expected a field name without '&', '=' or line breaks, got '" +
                                          printable(value, 40) + "'");
                                  s.view.colorBy = value;  // checked against the chain's fields when drawn (chain_view.hpp)
                              },
                              [](const ViewSettings& s) { return s.view.colorBy; }),
                     "the field the colours show, by name (`field:NAME` or `NAME`), a kinematic quantity, or an "
                     "envelope `max:Q`, `min:Q`, `range:Q`; empty: the first field",
                     "--field,--color-by",
                     "What the colours show: a field (NAME or field:NAME, default the first) or strain, twist, "
                     "twist_rate, curvature, slope",
                     kEveryFrontEnd, kRescan));
    t.push_back(with(cliFlag(flagKey("pins", [](ViewSettings& s) -> bool& { return s.view.pins; }), "0"),
                     "the rigid bodies other than pulleys (rocker pins, meshes)", "--no-pins",
                     "Leave out the rocker pins (and other rigid bodies but pulleys)", kEveryFrontEnd, kExtent));
    t.push_back(with(choiceKey("pulleys",
                               {{"off", "off"}, {"translucent", "translucent"}, {"opaque", "opaque"}, {"cut", "cut in half"}},
                               [](ViewSettings& s, const std::string& p) {
                                   s.view.pulleys = p == "off"           ? PulleyDisplay::Off
                                                  : p == "translucent" ? PulleyDisplay::Translucent
                                                  : p == "opaque"      ? PulleyDisplay::Opaque
                                                                       : PulleyDisplay::Cut;
                               },
                               [](const ViewSettings& s) { return std::string(pulleyName(s.view.pulleys)); }),
                     "the pulleys; `cut`: only the half behind the chain's mid-plane as the camera sees it, so the "
                     "wrapped chain lies in full view on the far sheaves",
                     "--pulleys", "off | translucent | opaque | cut (default: cut in half)", kEveryFrontEnd, kExtent));
    t.push_back(with(choiceKey("lod", {{"auto", "auto"}, {"fine", "fine"}, {"off", "off"}},
                               [](ViewSettings& s, const std::string& lod) {
                                   s.view.lod = lod == "off" ? LodMode::Off : lod == "fine" ? LodMode::Fine : LodMode::Auto;
                               },
                               [](const ViewSettings& s) { return std::string(lodName(s.view.lod)); }),
                     "each plate at the coarsest level of detail that looks the same, or always the finest; with "
                     "`auto` the viewers draw the frames while moving on software GL at a 1 px tolerance and the "
                     "frame at rest at the still picture's, `fine` every frame at the still picture's",
                     "--lod",
                     "auto | fine | off: each plate at the coarsest level of detail that looks the same (auto; the "
                     "viewers coarser while moving on software GL, fine: not), or always the finest",
                     kDrawing, kRedraw));
    t.back().checkbox = SettingKey::Checkbox{"auto", "off"};  // the page's "level of detail" box
    t.push_back(with(valueKey("focus", SettingType::Text,
                              [](ViewSettings& s, const std::string& value) {
                                  parseFocus(s.view, value);
                                  s.camera.reset();  // a close-up is fitted
                              },
                              [](const ViewSettings& s) {
                                  const ChainView& v = s.view;
                                  return v.focusCount == 0 ? std::string()
                                                           : std::to_string(v.focusFirst) + ":" +
                                                                 std::to_string(v.focusFirst + v.focusCount - 1);
                              }),
                     "`FIRST:LAST` plates framed (a close-up), or empty", "--focus",
                     "Frame the camera on plates FIRST:LAST (a close-up)", kDrawing, kRefit));
    t.push_back(with(valueKey("pick", SettingType::Number,
                              [](ViewSettings& s, const std::string& v) { s.picked = plateOrNone("pick", v); },
                              [](const ViewSettings& s) { return std::to_string(s.picked); }),
                     "the picked plate, highlighted, or -1", "", "", kView | kWeb, kRedraw));
    SettingKey track = with(valueKey("track", SettingType::Number,
                                     [](ViewSettings& s, const std::string& v) { s.track = plateOrNone("track", v); },
                                     [](const ViewSettings& s) { return std::to_string(s.track); }),
                            "the plate the camera moves with (its chord frame: it stays put on screen), or -1",
                            "--track", "The camera moves with this plate's chord frame (it stays put)", kDrawing,
                            kAnchor);
    track.choices = {{"-1", "off"}};
    t.push_back(track);
    t.push_back(with(cliFlag(choiceKey("follow", {{"frame", "turning with it"}, {"position", "its midpoint only"}},
                                       [](ViewSettings& s, const std::string& v) { s.trackPosition = v == "position"; },
                                       [](const ViewSettings& s) {
                                           return std::string(s.trackPosition ? "position" : "frame");
                                       }),
                             "position"),
                     "with `track`: turn with the plate, or follow its midpoint only", "--track-position",
                     "With --track: follow the midpoint only, no turning", kDrawing, kAnchor));
    t.push_back(with(flagKey("chainmap", [](ViewSettings& s) -> bool& { return s.chainMap; }),
                     "the chain map corner (the shown quantity by plate over time, viewer/map_overlay.hpp), in the "
                     "viewers' frames and in every still picture of the state (`render --state`, screenshots, video)",
                     "", "", kDrawing, kRedraw));
    t.push_back(with(choiceKey("aa", {{"auto", "auto"}, {"on", "on"}, {"off", "off"}},
                               [](ViewSettings& s, const std::string& a) {
                                   s.antialias = a == "auto" ? Antialias::Auto : a == "on" ? Antialias::On : Antialias::Off;
                               },
                               [](const ViewSettings& s) { return std::string(antialiasName(s.antialias)); }),
                     "the viewers' own antialiasing where their surface has none (a window, `view --backend "
                     "headless`, a canvas on software GL); auto: at rest on a software rasterizer, nothing on a GPU; "
                     "`render`, `gallery`, `export`, `video` always draw 4 samples",
                     "--aa",
                     "auto | on | off: antialiasing by the viewer (auto: on a software rasterizer when the picture "
                     "is at rest, frames while it moves at one sample; on a GPU as the window is)",
                     kView | kWeb, kRedraw));
    t.push_back(with(choiceKey("layout",
                               {{"auto", "auto"}, {"side", "side by side"}, {"overlay", "B over A"}, {"single", "A alone"}},
                               [](ViewSettings& s, const std::string& l) {
                                   s.layout = l == "side"      ? CompareLayout::Side
                                            : l == "overlay" ? CompareLayout::Overlay
                                            : l == "single"  ? CompareLayout::Single
                                                             : CompareLayout::Auto;
                               },
                               [](const ViewSettings& s) { return std::string(compareLayoutName(s.layout)); }),
                     "how two compared runs are drawn (viewer/compare.hpp): side by side, B as a translucent ghost "
                     "over A, or A alone; auto: `single` for `colorby=diff:Q`, else `side`; ignored without a second run",
                     "", "", kRender | kView | kWeb, kRedraw));
    t.push_back(with(flagKey("legend", [](ViewSettings& s) -> bool& { return s.legend; }),
                     "the legend and text over the view (colour bar, zoom, time, the runs compared), in every "
                     "picture: the window, its screenshots, `render`, video frames (the page shows it as HTML)",
                     "", "", kDrawing, kRedraw));
    t.push_back(with(valueKey("fontScale", SettingType::Number,
                              [](ViewSettings& s, const std::string& v) {
                                  const double k = number("fontScale", v);
                                  if (!(k >= 0.25 && k <= 8))
                                      throw InputError("fontScale: expected a factor 0.25..8, got '" + printable(v, 40) + "'");
                                  s.view.fontScale = k;
                              },
                              [](const ViewSettings& s) { return exactNumber(s.view.fontScale); }),
                     "the burnt-in text's size (legend, text lines) times the picture's own (its smaller side / 26 "
                     "pixels), 0.25..8", "--font-scale", "Text size factor, 0.25..8 (1: the picture's smaller side / 26)",
                     kDrawing, kRedraw));
    t.push_back(with(valueKey("samples", SettingType::Number,
                              [](ViewSettings& s, const std::string& v) { s.samples = wholeNumber("samples", v, 1, 16, false); },
                              [](const ViewSettings& s) { return std::to_string(s.samples); }),
                     "antialiasing samples of a still picture (`render`, screenshots, video frames; 1 = off): MSAA "
                     "where the context has it, else supersampling", "--samples", "Antialiasing samples (1 = off)",
                     kDrawing, kRedraw));
    t.push_back(with(choiceKey("deform", {{"gpu", "strip shader"}, {"cpu", "C++ core"}},
                               [](ViewSettings& s, const std::string& v) {
                                   s.deform = v == "cpu" ? DeformPath::Cpu : DeformPath::Gpu;
                               },
                               [](const ViewSettings& s) { return std::string(s.deform == DeformPath::Cpu ? "cpu" : "gpu"); }),
                     "how the strips are deformed: the strip shader, or the C++ core with a pass-through shader (the "
                     "same picture by the paper's formulas on the CPU)", "--deform",
                     "gpu: strip shader; cpu: C++ core + pass-through shader", kDrawing, kRedraw));
    t.push_back(with(cliFlag(choiceKey("instancing", {{"auto", "auto"}, {"on", "instanced"}, {"off", "replicated"}},
                                       [](ViewSettings& s, const std::string& v) {
                                           s.instancing = v == "on" ? Instancing::On : v == "off" ? Instancing::Off : Instancing::Auto;
                                       },
                                       [](const ViewSettings& s) {
                                           return std::string(s.instancing == Instancing::On    ? "on"
                                                              : s.instancing == Instancing::Off ? "off"
                                                                                                : "auto");
                                       }),
                             "off"),
                     "instanced draws of the plates' meshes, or the meshes replicated per slot (the same picture); "
                     "auto: replicated on software GL in the viewers, instanced in `render`", "--no-instancing",
                     "Replicate the mesh per slot even where instancing exists", kDrawing, kRenderers));
    t.push_back(with(valueKey("batch", SettingType::Number,
                              [](ViewSettings& s, const std::string& v) { s.batch = wholeNumber("batch", v, 16, 1 << 20, true); },
                              [](const ViewSettings& s) { return std::to_string(s.batch); }),
                     "a cap on GL_MAX_VERTEX_UNIFORM_VECTORS, the plates a batch holds (128: the GLES 2 minimum); 0: the "
                     "context's", "--max-uniform-vectors", "Cap GL_MAX_VERTEX_UNIFORM_VECTORS (128 = the GLES2 minimum)",
                     kDrawing, kRenderers));
    t.push_back(with(valueKey("cam", SettingType::Text,
                              [](ViewSettings& s, const std::string& v) { s.camera = parseCamera(v); }, cameraText),
                     "eye, target, up: 9 numbers (and an optional vertical fov in degrees); none: fitted", "", "",
                     kDrawing, kCamera | kAnchor));
    // The web page's start options (PageStart), last: never written.
    const auto start = [](SettingKey k) {
        k.start = true;
        k.written = [](const ViewSettings&) { return false; };
        return k;
    };
    t.push_back(start(with(valueKey("canvas", SettingType::Text, parseCanvas,
                                    [](const ViewSettings& s) {
                                        const PageStart& p = s.page;
                                        return p.canvasWidth > 0 ? std::to_string(p.canvasWidth) + "x" +
                                                                       std::to_string(p.canvasHeight)
                                                                 : std::string();
                                    }),
                           "`WxH`: a drawing buffer of exactly this size (1..8192 each; the tests' and benchmarks' "
                           "fixed pictures); none: the canvas's CSS size times the pixel ratio",
                           "", "", kWeb, kRedraw)));
    t.push_back(start(with(choiceKey("webgl", {{"1", "WebGL 1"}, {"2", "WebGL 2"}},
                                     [](ViewSettings& s, const std::string& v) { s.page.webgl = v == "2" ? 2 : 1; },
                                     [](const ViewSettings& s) { return std::to_string(s.page.webgl); }),
                           "the WebGL version asked first (2: WebGL 1 where the browser has no 2)", "", "", kWeb,
                           kRedraw)));
    const auto links = demoKeyParts<&DemoParams::links>("links");
    t.push_back(start(with(valueKey("links", SettingType::Number, links.first, links.second),
                           "the demo chain's links (even, 50..20000, as `stripview demo --links`), shown until a "
                           "file opens", "", "", kWeb, kRedraw)));
    const auto across = demoKeyParts<&DemoParams::platesAcross>("across");
    t.push_back(start(with(valueKey("across", SettingType::Number, across.first, across.second),
                           "the demo chain's plates per link across (1..64, as `stripview demo --across`)", "", "",
                           kWeb, kRedraw)));
    return t;
}

void applyOne(ViewSettings& s, const std::string& key, const std::string& value) {
    const SettingKey* k = findSettingKey(key);
    if (!k) {
        std::vector<std::string> names;
        for (const SettingKey& n : settingKeys()) names.push_back(n.name);
        const std::string near = closestName(key, names);
        // The near name alone when there is one: the list of every key is a long line.
        std::string known;
        for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
        throw InputError(printable(key, 40) + ": unknown key" +
                         (near.empty() ? " (" + known + ")" : " (did you mean " + near + "?)"));
    }
    if (k->type == SettingType::Flag) return k->parse(s, onOff(flag(key, value)));
    if (k->type == SettingType::Choice) {
        std::string list;
        for (const SettingChoice& c : k->choices) {
            if (value == c.value) return k->parse(s, value);
            list += (list.empty() ? "" : " | ") + c.value;
        }
        throw InputError(key + ": expected " + list + ", got '" + printable(value, 40) + "'");
    }
    k->parse(s, value);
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
    static const ViewSettings defaults;
    std::string t;
    for (const SettingKey& k : settingKeys()) {
        const std::string value = k.text(s);
        const bool written = k.written ? k.written(s) : k.always ? !value.empty() : value != k.text(defaults);
        if (written) t += (t.empty() ? "" : "&") + k.name + "=" + value;
    }
    return t;
}

const char* settingTypeName(SettingType t) {
    switch (t) {
        case SettingType::Number: return "number";
        case SettingType::Flag: return "flag";
        case SettingType::Choice: return "choice";
        case SettingType::Text: return "text";
    }
    return "text";
}

const std::vector<SettingKey>& settingKeys() {
    static const std::vector<SettingKey> table = makeTable();
    return table;
}

const SettingKey* findSettingKey(std::string_view name) {
    for (const SettingKey& k : settingKeys())
        if (k.name == name) return &k;
    return nullptr;
}

std::string settingDefault(const SettingKey& k) {
    static const ViewSettings defaults;
    return k.text(defaults);
}

unsigned settingEffects(std::string_view name) {
    const SettingKey* k = findSettingKey(name);
    return k ? k->effects : kRedraw;
}

namespace {

const std::pair<unsigned, const char*> kFrontEndNames[] = {
    {kRender, "render"}, {kView, "view"}, {kVideo, "video"}, {kExport, "export"}, {kWeb, "web"}};
const std::pair<unsigned, const char*> kEffectNames[] = {{kExtent, "extent"}, {kRefit, "refit"},   {kCamera, "camera"},
                                                         {kAnchor, "anchor"}, {kRemesh, "remesh"}, {kRescan, "rescan"}};

// "`a` \| `b`" of a choice or flag key (every value, the page's menu or not).
std::string valuesMarkdown(const SettingKey& k) {
    std::string t;
    if (k.type == SettingType::Choice || k.type == SettingType::Flag)
        for (const SettingChoice& c : k.choices) t += (t.empty() ? "`" : " \\| `") + c.value + "`";
    return t;
}

}  // namespace

std::string frontEndNames(unsigned frontEnds) {
    std::string t;
    for (const auto& [bit, name] : kFrontEndNames)
        if (frontEnds & bit) t += (t.empty() ? "" : ", ") + std::string(name);
    return t;
}

std::string settingsMarkdown() {
    std::string t = "| key | values | default | CLI option | used by |\n| --- | --- | --- | --- | --- |\n";
    for (const SettingKey& k : settingKeys()) {
        const std::string values = valuesMarkdown(k);
        const std::string d = settingDefault(k);
        std::string cli;
        for (size_t at = 0; !k.cli.empty() && at != std::string::npos;) {
            const size_t comma = k.cli.find(',', at);
            cli += (cli.empty() ? "`" : ", `") + k.cli.substr(at, comma - at) +
                   (k.cliValue.empty() ? "" : "` (" + k.name + "=" + k.cliValue + ")") + (k.cliValue.empty() ? "`" : "");
            at = comma == std::string::npos ? comma : comma + 1;
        }
        t += "| `" + k.name + "` | " + values + (values.empty() ? "" : ": ") + k.about + " | " +
             (d.empty() ? "-" : "`" + d + "`") + " | " + (cli.empty() ? "-" : cli) + " | " + frontEndNames(k.frontEnds) +
             (k.start ? " (at start)" : "") + " |\n";
    }
    return t;
}

std::string settingsJson() {
    nlohmann::json keys = nlohmann::json::array();
    for (const SettingKey& k : settingKeys()) {
        nlohmann::json choices = nlohmann::json::array();
        for (const SettingChoice& c : k.choices) choices.push_back({{"value", c.value}, {"label", c.label}, {"menu", c.menu}});
        nlohmann::json frontEnds = nlohmann::json::array(), effects = nlohmann::json::array();
        for (const auto& [bit, name] : kFrontEndNames)
            if (k.frontEnds & bit) frontEnds.push_back(name);
        for (const auto& [bit, name] : kEffectNames)
            if (k.effects & bit) effects.push_back(name);
        keys.push_back({{"name", k.name}, {"type", settingTypeName(k.type)}, {"default", settingDefault(k)},
                        {"choices", choices}, {"about", k.about}, {"cli", k.cli}, {"frontEnds", frontEnds},
                        {"effects", effects}, {"start", k.start}});
        if (k.checkbox) keys.back()["checkbox"] = {{"on", k.checkbox->on}, {"off", k.checkbox->off}};
    }
    return keys.dump();
}

}  // namespace stripview
