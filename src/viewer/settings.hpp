// The one vocabulary of view settings: what a URL hash of the web viewer, `stripview render
// --state`, `stripview view --state`, a saved view file and the tests all speak. Parsed and
// written here only, so a view made in one front end opens the same in another.
//
//   zoom=250&time=0.07&mode=simplified&rigid=1&overlay=0&normal=exact&field=1&map=viridis
//   &range=global&view=iso&speed=1&loop=1&cam=EX,EY,EZ,TX,TY,TZ,UX,UY,UZ
//
// How to use:
//   ViewSettings s;                                    // the defaults of every front end
//   applySetting(s, "zoom", "auto");                  // one key; throws InputError("zoom: ...")
//   std::string problems = applySettings(s, text);    // "k=v&k=v" (or one per line); "" when fine
//   std::string text = formatSettings(s);             // reads back to the same s, exactly
//
// The keys, their values, defaults, CLI options, front ends and effects are one table,
// settingKeys() below; the parser, the formatter, the unknown-key message, the CLI options of
// src/app/chain_input.cpp, the key cycles of viewer/keys.cpp, docs/settings.md's table
// (settingsMarkdown(), checked by tests/cpu/test_settings.cpp) and the web page's controls
// (settingsJson(), web/main.cpp sv_settings_table) are made from it. formatSettings writes the
// keys in the table's order: zoom..loop always (time, min and max when they apply), the rest
// only when not at their defaults, cam last; the page's start options (canvas, webgl, links,
// across: PageStart) never. Booleans also take true/false/on/off.
//
//   for (const SettingKey& k : settingKeys()) std::cout << k.name << " " << settingDefault(k);
//   const unsigned e = settingEffects("tess");        // kRemesh | kExtent: what a viewer redoes
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "chain/demo_chain.hpp"  // DemoParams: the web page's demo chain
#include "render/camera.hpp"
#include "viewer/viewer_types.hpp"  // ChainView

namespace stripview {

// A saved view file is a few hundred bytes; this bounds what --state @FILE reads.
constexpr uint64_t kMaxViewFileBytes = 64 << 10;

// The viewers' antialiasing of a surface that has no multisampling of its own (a canvas made
// without it, an EGL window with no samples): auto antialiases the picture at rest on a
// software rasterizer (frames while it moves at one sample) and never on a GPU; on every
// frame; off never.
enum class Antialias { Auto, On, Off };
const char* antialiasName(Antialias a);  // "auto", "on", "off"

// How two compared runs are drawn: side by side (two views, one camera, one colour range),
// B as a translucent ghost over A, or A alone (colorby=diff:Q: A's plates coloured by A - B).
// Auto: Single for diff:Q, else Side.
enum class CompareLayout { Auto, Side, Overlay, Single };
const char* compareLayoutName(CompareLayout l);  // "auto", "side", "overlay", "single"

// Instanced draws of the plates' meshes, or the meshes replicated per slot of a batch (the
// same picture; render/strip_renderer.hpp). Auto: what the front end's ViewerOptions::instancing
// says (the viewers: replicated on software GL, where SwiftShader draws every instance as a
// draw of its own; render: instanced where the context has them, for memory).
enum class Instancing { Auto, On, Off };

// The web page's start options: read from its URL (query, then hash) once, when it starts,
// before its WebGL context is made, so a later change does nothing; not a view, so
// formatSettings never writes them (a link keeps them in its query).
struct PageStart {
    int canvasWidth = 0, canvasHeight = 0;  // canvas=WxH: a fixed drawing buffer; 0: CSS size x pixel ratio
    int webgl = 1;                          // 2: WebGL 2 where the browser has it, else 1
    DemoParams demo;                        // links, across: the chain shown before a file opens
};

struct ViewSettings {
    ChainView view;               // zoom, kinematics, colours, camera preset, focus (its size unused)
    double time = NAN;            // s; NaN: the first frame
    double speed = 1;             // simulation seconds per second
    bool loop = true;             // past the last frame: back to the first, else stop there
    std::optional<Camera> camera; // eye, target, up, fov; none: fitted from view.view
    int picked = -1;              // plate, -1 none
    // The tracking camera: the camera (as given, or fitted) is the view at the time it was set;
    // from there it moves with this plate's chord frame (trackPosition: its midpoint only).
    int track = -1;               // plate, -1 none
    bool trackPosition = false;
    bool chainMap = false;        // the chain map overlay (viewers only)
    Antialias antialias = Antialias::Auto;  // viewers only
    CompareLayout layout = CompareLayout::Auto;  // while comparing two runs
    bool legend = true;           // the legend and text over the view, in every picture
    // How pictures are drawn (the same picture either way, up to the antialiasing):
    int samples = 4;              // of a still picture (render, screenshots, video frames), 1..16
    DeformPath deform = DeformPath::Gpu;  // cpu: the C++ core and a pass-through shader
    Instancing instancing = Instancing::Auto;
    int batch = 0;                // a cap on GL_MAX_VERTEX_UNIFORM_VECTORS (128: GLES 2's minimum); 0 none
    PageStart page;               // the web page's start (canvas, webgl, links, across)
};

// One key. Throws InputError "<key>: <problem>" for an unknown key or a bad value; `s` is
// unchanged then. Checks between keys are checkSettings'.
void applySetting(ViewSettings& s, const std::string& key, const std::string& value);
// Checks between keys (range=fixed needs min < max); throws InputError "range: ...".
void checkSettings(const ViewSettings& s);

// Many keys, "k=v&k=v" (a URL hash, percent-decoded) or one "k=v" per line (a saved view file;
// lines starting with # are comments). Every good key is applied; the problems of the others
// are returned joined by "; " ("" when there are none; past about 300 characters of them,
// "; and N more"). Cross-key checks (range=fixed needs min < max) are made once all keys are
// in. `applied`, when given, gets the keys applied, in order (a front end reacts to some: view
// refits the camera, tess rebuilds the meshes).
std::string applySettings(ViewSettings& s, const std::string& text, std::vector<std::string>* applied = nullptr);

// The same, all or nothing: throws InputError "<what>: <problems>" and leaves `s` unchanged.
void applySettingsStrict(ViewSettings& s, const std::string& text, const std::string& what);

// Every key, in the order above; numbers as the shortest text that reads back exactly.
std::string formatSettings(const ViewSettings& s);

// ---- The vocabulary as one table ----------------------------------------------------------

enum class SettingType { Number, Flag, Choice, Text };
const char* settingTypeName(SettingType t);  // "number", "flag", "choice", "text"

// What a change of a key makes a viewer redo besides drawing again (Viewer::adopt).
enum SettingEffect : unsigned {
    kRedraw = 0,        // the picture only
    kExtent = 1u << 0,  // the chain's extent: the near and far planes follow it
    kRefit = 1u << 1,   // the camera fitted again (a preset view, a close-up)
    kCamera = 1u << 2,  // the camera as given
    kAnchor = 1u << 3,  // the tracking camera starts again from the view drawn
    kRemesh = 1u << 4,  // the plate meshes made again
    kRescan = 1u << 5,  // the run-wide colour range found again
    kRenderers = 1u << 6,  // the renderers made again (their capabilities: instancing, the uniform cap)
};

// The front ends that use a key (all of them parse every key).
enum SettingFrontEnd : unsigned {
    kRender = 1u << 0,
    kView = 1u << 1,
    kVideo = 1u << 2,
    kExport = 1u << 3,
    kWeb = 1u << 4,
    kDrawing = kRender | kView | kVideo | kWeb,
    kEveryFrontEnd = kDrawing | kExport,
};

struct SettingChoice {
    std::string value;  // as written
    std::string label;  // the web page's menu text
    bool menu = true;   // offered by the page's menu (range=fixed needs min and max it has no fields for)
};

struct SettingKey {
    std::string name;
    SettingType type = SettingType::Text;
    // Choice: the values taken, in the order of the error message and of a key's cycle;
    // Number: the page's presets (speed), else none.
    std::vector<SettingChoice> choices;
    std::string about;    // what it means (docs/settings.md); a choice's or flag's values are put before it
    std::string cli;      // CLI11 names ("--field,--color-by"), "" none
    std::string cliValue; // a flag's value ("--no-pins": "0"), "" an option with a VALUE
    std::string help;     // the CLI option's help
    unsigned frontEnds = 0;  // SettingFrontEnd bits
    unsigned effects = 0;    // SettingEffect bits
    // Takes a value already checked as the type says (a flag as "1" or "0", one of the
    // choices); throws InputError "<name>: ..." for a number or text it refuses.
    std::function<void(ViewSettings&, const std::string&)> parse;
    // The value as formatSettings writes it; "" when it has none (time, cam).
    std::function<std::string(const ViewSettings&)> text;
    // Written by formatSettings: always (when text is not ""), else when text differs from the
    // default; `written` decides instead where set (min, max: with range=fixed).
    bool always = false;
    std::function<bool(const ViewSettings&)> written;
    // A start option (PageStart): read when the front end starts, never written.
    bool start = false;
    // The web page's checkbox of this key, when it has one: the value it sets checked and
    // unchecked ("" for unchecked: the page's number box beside it gives the value).
    struct Checkbox {
        std::string on, off;
    };
    std::optional<Checkbox> checkbox;
};

// Every key, in the order formatSettings writes them.
const std::vector<SettingKey>& settingKeys();
// The key named `name`, or nullptr.
const SettingKey* findSettingKey(std::string_view name);
// A key's default as written ("" none: time is the first frame, cam fitted, colorby the first field).
std::string settingDefault(const SettingKey& k);
// The effects of a key (kRedraw for an unknown one).
unsigned settingEffects(std::string_view name);
// "render, view, video, web".
std::string frontEndNames(unsigned frontEnds);

// docs/settings.md's settings table (markdown), between its markers <!-- settings-table --> and
// <!-- /settings-table -->; tests/cpu/test_settings.cpp compares the two.
std::string settingsMarkdown();
// The table as JSON for the web page's controls: [{"name", "type", "default", "choices":
// [{"value", "label", "menu"}], "cli", "about", "frontEnds": [...], "effects": [...], "start"}].
std::string settingsJson();

}  // namespace stripview
