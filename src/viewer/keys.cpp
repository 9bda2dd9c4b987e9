#include "viewer/keys.hpp"

#include <algorithm>

#include "io/number_format.hpp"
#include "image/colormap.hpp"
#include "image/legend.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer.hpp"

namespace stripview {

namespace {

struct KeyAction {
    std::string_view key;           // KeyboardEvent.key
    std::string (*act)(Viewer& v);  // the line --verbose prints
};

// Sets `key` to the choice after its current one in the settings table's order (viewer/
// settings.hpp: pulleys off -> translucent -> opaque -> cut, aa auto -> on -> off), wrapping;
// returns it.
std::string cycle(Viewer& v, const char* key) {
    const SettingKey& k = *findSettingKey(key);
    const std::string now = k.text(v.settings());
    size_t i = 0;
    while (i < k.choices.size() && k.choices[i].value != now) ++i;
    const std::string next = k.choices[(i + 1) % k.choices.size()].value;
    v.set(key, next);
    return next;
}

std::string toggle(Viewer& v, const char* key, bool on, const char* ifOn, const char* ifOff) {
    v.set(key, on ? "0" : "1");
    return on ? ifOff : ifOn;
}

std::string zoomBy(Viewer& v, double factor) {
    const double z = std::clamp(v.status().zoom * factor, 0.0, 1e6);  // from the factor drawn (auto too)
    v.set("zoom", exactNumber(z));
    return "zoom " + formatValue(z);
}

std::string preset(Viewer& v, const char* view) {
    v.set("view", view);
    return std::string("view ") + view;
}

std::string cycleAntialias(Viewer& v) {
    const std::string next = cycle(v, "aa");
    return "antialias " + next + ": " + v.status().antialias;
}

// Off -> the picked plate's chord frame -> its midpoint only -> off.
std::string cycleTrack(Viewer& v) {
    const ViewSettings& s = v.settings();
    if (s.track >= 0 && !s.trackPosition) {
        v.set("follow", "position");
        return "tracking plate " + std::to_string(s.track) + ", midpoint only";
    }
    if (s.track >= 0) {
        v.setState("track=-1&follow=frame");
        return "tracking off";
    }
    if (s.picked < 0) return "tracking: pick a plate first";
    v.setState("track=" + std::to_string(s.picked) + "&follow=frame");
    return "tracking plate " + std::to_string(v.settings().track);
}

const KeyAction kKeys[] = {
    {" ", [](Viewer& v) { v.command(Command::Toggle); return std::string(v.status().playing ? "play" : "pause"); }},
    {"ArrowRight", [](Viewer& v) { v.command(Command::Next); return std::string("next frame"); }},
    {"ArrowLeft", [](Viewer& v) { v.command(Command::Previous); return std::string("previous frame"); }},
    {"Home", [](Viewer& v) { v.command(Command::First); return std::string("first frame"); }},
    {"End", [](Viewer& v) { v.command(Command::Last); return std::string("last frame"); }},
    {"l", [](Viewer& v) { return toggle(v, "loop", v.settings().loop, "loop on", "loop off"); }},
    {"+", [](Viewer& v) { return zoomBy(v, 2); }},
    {"=", [](Viewer& v) { return zoomBy(v, 2); }},
    {"-", [](Viewer& v) { return zoomBy(v, 0.5); }},
    {"e", [](Viewer& v) { return cycle(v, "mode"); }},
    {"r", [](Viewer& v) { return toggle(v, "rigid", v.settings().view.kinematics.rigidEnds, "rigid ends", "no rigid ends"); }},
    {"o", [](Viewer& v) { return toggle(v, "overlay", v.settings().view.undeformedOverlay, "overlay", "no overlay"); }},
    {"n", [](Viewer& v) { return cycle(v, "normal") + " normals"; }},
    {"c", [](Viewer& v) { return toggle(v, "field", v.settings().view.fieldColors, "field colours", "no field colours"); }},
    {"b", [](Viewer& v) {
         return toggle(v, "bodyfield", v.settings().view.bodyField, "bodies by their field", "plain bodies");
     }},
    {"m", [](Viewer& v) { return cycle(v, "map"); }},
    {"d", [](Viewer& v) {
         const bool lod = v.settings().view.lod != LodMode::Off;
         v.set("lod", lod ? "off" : "auto");
         return std::string(lod ? "level of detail off" : "level of detail auto");
     }},
    {"a", [](Viewer& v) { return cycleAntialias(v); }},
    {"i", [](Viewer& v) { return toggle(v, "pins", v.settings().view.pins, "pins", "no pins"); }},
    {"h", [](Viewer& v) { return toggle(v, "chainmap", v.settings().chainMap, "chain map", "no chain map"); }},
    {"p", [](Viewer& v) { return "pulleys " + cycle(v, "pulleys"); }},
    {"f", [](Viewer& v) { v.command(Command::Fit); return std::string("fit"); }},
    {"t", [](Viewer& v) { return cycleTrack(v); }},
    {"1", [](Viewer& v) { return preset(v, "iso"); }},
    {"2", [](Viewer& v) { return preset(v, "top"); }},
    {"3", [](Viewer& v) { return preset(v, "front"); }},
    {"4", [](Viewer& v) { return preset(v, "side"); }},
};

}  // namespace

std::optional<std::string> pressKey(Viewer& v, std::string_view key) {
    for (const KeyAction& k : kKeys)
        if (k.key == key) return k.act(v);
    return std::nullopt;
}

}  // namespace stripview
