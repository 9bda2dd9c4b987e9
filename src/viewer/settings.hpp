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
// Keys (values as written by formatSettings):
//   zoom      a factor 0..1e6, or auto         fraction  auto zoom: largest deformation / pitch, (0, 1]
//   time      s (finite), between frames ok    mode      exact | simplified
//   rigid     1 | 0 (rigid plate ends)         normal    exact | rotated
//   overlay   1 | 0 (undeformed, translucent)  field     1 | 0 (field colours)
//   map       viridis | coolwarm               range     global | frame | fixed (with min, max)
//   min, max  the fixed colour range           view      iso | top | front | side (fits the camera)
//   focus     FIRST:LAST plates framed, or ""  tess      coarse | default | fine
//   lod       auto | fine | off (level of detail; fine: no coarser frames while moving)
//   speed     playback, 0 < s <= 100
//   loop      1 | 0
//   cam       eye, target, up (9 numbers, and optionally the vertical field of view in degrees)
//   pick      the picked plate, or -1
//   colorby   what the colours show: a field's name (or field:NAME); default the first field
//   pins      1 | 0 (rigid bodies other than pulleys)
//   pulleys   off | translucent | opaque | cut (the half behind the chain's mid-plane)
//   track     the plate the camera moves with (its chord frame: it stays put on screen), or -1
//   follow    frame | position (with track: turn with the plate, or follow its midpoint only)
//   chainmap  1 | 0 (the viewers' chain map overlay, viewer/map_overlay.hpp; `render` draws none)
//   aa        auto | on | off: the viewers' own antialiasing where their surface has none
//             (viewer/viewer.hpp; `render`, `gallery`, `export` always draw 4 samples)
//   layout    auto | side | overlay | single: how two compared runs are drawn (viewer/compare.hpp;
//             auto: single for colorby=diff:Q, else side); ignored without a second run
// Booleans also take true/false/on/off. formatSettings writes zoom..loop (and cam when set)
// always, the rest only when not at their defaults.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/number_format.hpp"  // exactNumber: the numbers of a state
#include "render/camera.hpp"
#include "viewer/chain_view.hpp"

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

}  // namespace stripview
