#include "viewer/keys.hpp"

#include <algorithm>

#include "io/number_format.hpp"
#include "render/colormap.hpp"
#include "viewer/viewer.hpp"

namespace stripview {

namespace {

struct KeyAction {
    std::string_view key;           // KeyboardEvent.key
    std::string (*act)(Viewer& v);  // the line --verbose prints
};

// Sets `key` to the name after names[current] (the setting's enum order), wrapping; returns it.
template <size_t N>
const char* cycle(Viewer& v, const char* key, const char* const (&names)[N], int current) {
    const char* next = names[size_t(current + 1) % N];
    v.set(key, next);
    return next;
}

// cut -> off -> translucent -> opaque -> cut (PulleyDisplay's order, wrapping).
std::string cyclePulleys(Viewer& v) {
    static const char* const names[] = {"off", "translucent", "opaque", "cut"};
    return std::string("pulleys ") + cycle(v, "pulleys", names, int(v.settings().view.pulleys));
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

// auto -> on -> off -> auto (settings `aa`, the viewer's own antialiasing).
std::string cycleAntialias(Viewer& v) {
    static const char* const names[] = {"auto", "on", "off"};
    const char* next = cycle(v, "aa", names, int(v.settings().antialias));
    return std::string("antialias ") + next + ": " + v.status().antialias;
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
    {"e", [](Viewer& v) {
         const bool exact = v.settings().view.kinematics.mode == KinematicsMode::Exact;
         v.set("mode", exact ? "simplified" : "exact");
         return std::string(exact ? "simplified" : "exact");
     }},
    {"r", [](Viewer& v) { return toggle(v, "rigid", v.settings().view.kinematics.rigidEnds, "rigid ends", "no rigid ends"); }},
    {"o", [](Viewer& v) { return toggle(v, "overlay", v.settings().view.undeformedOverlay, "overlay", "no overlay"); }},
    {"n", [](Viewer& v) {
         const bool exact = v.settings().view.kinematics.normal == NormalMode::Exact;
         v.set("normal", exact ? "rotated" : "exact");
         return std::string(exact ? "rotated normals" : "exact normals");
     }},
    {"c", [](Viewer& v) { return toggle(v, "field", v.settings().view.fieldColors, "field colours", "no field colours"); }},
    {"m", [](Viewer& v) {
         v.set("map", v.settings().view.map == ColorMap::Viridis ? "coolwarm" : "viridis");
         return std::string(colorMapName(v.settings().view.map));
     }},
    {"d", [](Viewer& v) {
         const bool lod = v.settings().view.lod != LodMode::Off;
         v.set("lod", lod ? "off" : "auto");
         return std::string(lod ? "level of detail off" : "level of detail auto");
     }},
    {"a", [](Viewer& v) { return cycleAntialias(v); }},
    {"i", [](Viewer& v) { return toggle(v, "pins", v.settings().view.pins, "pins", "no pins"); }},
    {"h", [](Viewer& v) { return toggle(v, "chainmap", v.settings().chainMap, "chain map", "no chain map"); }},
    {"p", [](Viewer& v) { return cyclePulleys(v); }},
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
