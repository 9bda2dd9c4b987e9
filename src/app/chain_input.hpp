// The options every chain command shares (render, export, view): which input (a results
// file, a CSV, or the built-in demo), which time, and the view settings. Each option is a word
// of the settings vocabulary (viewer/settings.hpp): `--zoom 250` is `zoom=250`, `--state`
// takes many at once, so the commands, the viewers and a shared link accept the same words
// and give the same messages.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "chain/chain.hpp"
#include "viewer/settings.hpp"

namespace stripview::app {

struct ChainInputArgs {
    std::string input;  // empty: the demo chain
    int frame = -1;     // --frame: a stored frame, in place of the settings' time
    std::string state;  // --state: "k=v&k=v", @FILE for a saved view, or the page's link
    std::string linkCompare;  // --state LINK's ?compare= run (render takes it when --compare is not given)
    struct Given {
        std::string option, key, value;  // "--zoom", "zoom", "250"
    };
    std::vector<Given> given;  // the options given (by option, then in command-line order)
};

// input, --frame, --time, --zoom, --auto-fraction, --mode, --no-rigid-ends, --normal,
// --tessellation, --state. --state also takes the web page's link (Copy link:
// 'https://host/index.html?src=runs/a.svr#zoom=250&...'): its ?src= (resolved against the
// link) is the input unless one is given (a local copy), its other query keys and then its
// hash the state (as the page applies them), ?compare= the second run (resolveLink).
// The page's own start keys (canvas, webgl, links, across, follow=1) are left out: the
// picture's size is --width and --height.
void addChainInputOptions(CLI::App* cmd, ChainInputArgs& a);
// The display options of the pictures (render, view): --overlay, --no-field, --range,
// --range-min, --range-max, --colormap, --view, --focus, --lod, --track, --track-position,
// --field, --no-pins, --pulleys.
void addChainDisplayOptions(CLI::App* cmd, ChainInputArgs& a);
// --field/--color-by, --no-pins, --pulleys: which field, which rigid bodies (part of the above;
// `export` takes these alone).
void addBodyOptions(CLI::App* cmd, ChainInputArgs& a);

// An option of another command that is the settings key `key` (e.g. view's --speed).
CLI::Option* addSettingOption(CLI::App* cmd, ChainInputArgs& a, const std::string& names, const std::string& key,
                              const std::string& help);

// The option of settings key `key` as the settings table has it (viewer/settings.hpp: its names
// and help; a flag that sets the key's cliValue where it has one), e.g. view's --speed.
CLI::Option* addKeyOption(CLI::App* cmd, ChainInputArgs& a, const std::string& key);

// A --state that is a link ("http(s)://...?...#..." or "?src=...#..."): a.state made its view
// state, a.input its src when no input is given, a.linkCompare its compare. Called once the
// command line is parsed (addChainInputOptions does).
void resolveLink(ChainInputArgs& a);
// "%2F" and "+" (a query's space) decoded; a bad escape stays as it is.
std::string percentDecoded(const std::string& text, bool query);

// The settings the options say: the defaults, then --state, then every option given. Throws InputError naming the option (or --state) and the problem.
ViewSettings chainSettings(const ChainInputArgs& a);

// --track or --focus past the chain's last plate: InputError naming the option.
void checkPlatesOfView(const ChainInfo& info, const ViewSettings& s);

// "demo" or the file name, for messages.
std::string chainInputName(const ChainInputArgs& a);
// The files the options read (the input, --state @FILE, a --compare run; "" for none): no
// output may be one of them (checkOutputIsNotInput).
std::vector<std::string> chainInputFiles(const ChainInputArgs& a, const std::string& compare = "");
// The demo chain, or the file by its extension (openRun); throws FormatError.
std::unique_ptr<FrameSource> openChainInput(const ChainInputArgs& a);
// The results file `path` (openResults), with a line on stderr for each plausibility finding
// of its first frame (chain/plausibility.hpp): "stripview: warning: FILE: ...".
std::unique_ptr<FrameSource> openRun(const std::string& path);
// The time --frame or the settings ask for (the first frame by default); throws InputError
// naming --frame or --time (or --state) when it is outside the run: no picture labelled with
// a time it does not show.
double chainTime(const ChainInfo& info, const ChainInputArgs& a, const ViewSettings& s);
// The frame at or after `time` (the last one past the end), for messages.
size_t nearestFrame(const ChainInfo& info, double time);

}  // namespace stripview::app
