#include "app/chain_input.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "chain/csv_results.hpp"
#include "chain/demo_chain.hpp"
#include "chain/plausibility.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"
#include "io/input_file.hpp"
#include "io/http_file.hpp"
#include "io/json_input.hpp"
#include "viewer/playback.hpp"

namespace stripview::app {

CLI::Option* addSettingOption(CLI::App* cmd, ChainInputArgs& a, const std::string& names, const std::string& key,
                              const std::string& help) {
    CLI::Option* o = cmd->add_option(names, help)->type_name("VALUE");
    const std::string option = o->get_name();
    o->each([&a, option, key](const std::string& v) { a.given.push_back({option, key, v}); });
    return o;
}

namespace {

// "key: problem" -> "--option: problem".
InputError renamed(const InputError& e, const std::string& key, const std::string& option) {
    const std::string m = e.what();
    if (m.compare(0, key.size() + 1, key + ":") == 0) return InputError(option + m.substr(key.size()));
    return InputError(option + ": " + m);
}

std::string stateText(const std::string& state) {
    if (state.empty() || state[0] != '@') return state;
    try {
        return readTextFile(state.substr(1), kMaxViewFileBytes);
    } catch (const std::exception& e) {
        throw InputError(std::string("--state: ") + e.what());
    }
}

// The option that gave settings key `key` last ("--time"), else "--state".
std::string optionOf(const ChainInputArgs& a, const std::string& key) {
    for (auto g = a.given.rbegin(); g != a.given.rend(); ++g)
        if (g->key == key) return g->option;
    return "--state " + key;
}

// A fixed colour range has both bounds given (no default 0 or 1 standing in for one), and
// bounds come with --range fixed only (as `map` has them): never silently unused.
void checkFixedRange(const ViewSettings& s, const std::vector<std::string>& keys) {
    const bool min = std::find(keys.begin(), keys.end(), "min") != keys.end();
    const bool max = std::find(keys.begin(), keys.end(), "max") != keys.end();
    if (s.view.range == RangeMode::Fixed && !(min && max && s.view.fixedMax > s.view.fixedMin))
        throw InputError("--range fixed: needs --range-min < --range-max, both given");
    if (s.view.range != RangeMode::Fixed && (min || max))
        throw InputError(std::string(min ? "--range-min" : "--range-max") + ": only with --range fixed (add it)");
}

}  // namespace

CLI::Option* addKeyOption(CLI::App* cmd, ChainInputArgs& a, const std::string& key) {
    const SettingKey* k = findSettingKey(key);
    if (!k || k->cli.empty()) throw std::logic_error("settings key " + key + " has no CLI option");
    if (k->cliValue.empty()) return addSettingOption(cmd, a, k->cli, key, k->help);
    const std::string name = k->cli, value = k->cliValue;
    return cmd->add_flag_callback(name, [&a, name, key, value] { a.given.push_back({name, key, value}); }, k->help);
}

void addChainInputOptions(CLI::App* cmd, ChainInputArgs& a) {
    cmd->add_option("input", a.input, "Results file (.svr, .csv); none: the built-in demo chain");
    // A range, not CLI::NonNegativeNumber: its message prints DBL_MAX in 309 digits.
    auto* frame = cmd->add_option("--frame", a.frame, "Frame index (default: the first)")
                      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
    addKeyOption(cmd, a, "time")->excludes(frame);
    for (const char* key : {"zoom", "fraction", "mode", "rigid", "normal", "tess"}) addKeyOption(cmd, a, key);
    cmd->add_option("--state", a.state,
                    "View settings 'zoom=250&mode=simplified&cam=...' (a web viewer link's #hash), @FILE "
                    "(a saved view), or the web viewer's whole link 'https://host/?src=run.svr#zoom=...' "
                    "(its run unless an input is given); options given beside it win");
    cmd->parse_complete_callback([&a] { resolveLink(a); });
}

std::string percentDecoded(const std::string& text, bool query) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        const auto hex = [&](size_t k) { return std::isxdigit(static_cast<unsigned char>(text[k])) != 0; };
        if (text[i] == '%' && i + 2 < text.size() && hex(i + 1) && hex(i + 2)) {
            out += char(std::stoi(text.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += query && text[i] == '+' ? ' ' : text[i];
        }
    }
    return out;
}

namespace {

// `ref` (the link's src) against the link `base`: absolute as it is, "/path" on base's origin,
// anything else beside base's last "/" (as the page's new URL(src, location) does for them).
std::string resolvedAgainst(const std::string& base, const std::string& ref) {
    if (ref.find("://") != std::string::npos || base.find("://") == std::string::npos) return ref;
    const size_t origin = base.find('/', base.find("://") + 3);
    if (!ref.empty() && ref[0] == '/') return base.substr(0, origin) + ref;
    const size_t dir = base.rfind('/');
    return (origin == std::string::npos ? base + "/" : base.substr(0, dir + 1)) + ref;
}

// The page's start options (the settings table's start keys, and its follow=1 beside the
// view key follow=frame|position): they set up the page, not the picture.
bool isPageStart(const std::string& key, const std::string& value) {
    if (key == "follow") return value == "1";
    const SettingKey* k = findSettingKey(key);
    return k && k->start;
}

}  // namespace

void resolveLink(ChainInputArgs& a) {
    const std::string& link = a.state;
    if (!(isUrl(link) || (!link.empty() && link[0] == '?'))) return;
    const size_t hash = link.find('#'), query = link.find('?');
    const std::string base = link.substr(0, std::min(query, hash));
    std::string state, src;
    if (query != std::string::npos && query < hash) {
        const std::string q = link.substr(query + 1, hash == std::string::npos ? std::string::npos : hash - query - 1);
        for (size_t at = 0; at <= q.size();) {
            const size_t end = std::min(q.find('&', at), q.size());
            const std::string pair = q.substr(at, end - at);
            at = end + 1;
            const size_t eq = pair.find('=');
            const std::string key = percentDecoded(pair.substr(0, eq), true);
            const std::string value = eq == std::string::npos ? "" : percentDecoded(pair.substr(eq + 1), true);
            if (key.empty()) continue;
            if (key == "src") src = value;
            else if (key == "compare") a.linkCompare = resolvedAgainst(base, value);
            else if (isPageStart(key, value))
                continue;  // render's are --width and --height
            else state += (state.empty() ? "" : "&") + key + "=" + value;
        }
    }
    if (hash != std::string::npos) {
        const std::string view = percentDecoded(link.substr(hash + 1), false);
        if (!view.empty()) state += (state.empty() ? "" : "&") + view;
    }
    a.state = state;
    if (a.input.empty() && !src.empty()) a.input = resolvedAgainst(base, src);
}

void addBodyOptions(CLI::App* cmd, ChainInputArgs& a) {
    for (const char* key : {"colorby", "pins", "pulleys"}) addKeyOption(cmd, a, key);
}

void addChainDisplayOptions(CLI::App* cmd, ChainInputArgs& a) {
    for (const char* key : {"overlay", "field", "bodyfield", "range", "min", "max", "map", "ticks", "notation"})
        addKeyOption(cmd, a, key);
    addBodyOptions(cmd, a);
    for (const char* key : {"view", "focus", "lod", "track", "follow"}) addKeyOption(cmd, a, key);
    addKeyOption(cmd, a, "fontScale");
}

ViewSettings chainSettings(const ChainInputArgs& a) {
    ViewSettings s;
    std::vector<std::string> keys;
    const std::string errors = applySettings(s, stateText(a.state), &keys);
    if (!errors.empty()) throw InputError("--state: " + errors);
    for (const ChainInputArgs::Given& g : a.given) {
        try {
            applySetting(s, g.key, g.value);
        } catch (const InputError& e) {
            throw renamed(e, g.key, g.option);
        }
        keys.push_back(g.key);
    }
    checkFixedRange(s, keys);
    return s;
}

void checkPlatesOfView(const ChainInfo& info, const ViewSettings& s) {
    const size_t last = info.plateCount() - 1;
    if (s.track >= 0 && size_t(s.track) > last)
        throw InputError("--track: plate " + std::to_string(s.track) + " is past the last plate " + std::to_string(last));
    const ChainView& v = s.view;
    if (v.focusCount > 0 && v.focusFirst + v.focusCount - 1 > last)
        throw InputError("--focus: plates " + std::to_string(v.focusFirst) + ":" +
                         std::to_string(v.focusFirst + v.focusCount - 1) + " are past the last plate " +
                         std::to_string(last));
}

std::string chainInputName(const ChainInputArgs& a) { return a.input.empty() ? "demo" : a.input; }

std::vector<std::string> chainInputFiles(const ChainInputArgs& a, const std::string& compare) {
    return {a.input, a.state.empty() || a.state[0] != '@' ? std::string() : a.state.substr(1), compare};
}

std::unique_ptr<FrameSource> openRun(const std::string& path) {
    std::unique_ptr<FrameSource> source = openResults(path);
    for (const std::string& line : firstFrameFindings(*source))
        std::fprintf(stderr, "stripview: warning: %s: %s\n", printable(path).c_str(), line.c_str());
    return source;
}

std::unique_ptr<FrameSource> openChainInput(const ChainInputArgs& a) {
    if (a.input.empty()) return std::make_unique<DemoChain>(DemoParams{});
    return openRun(a.input);
}

double chainTime(const ChainInfo& info, const ChainInputArgs& a, const ViewSettings& s) {
    if (a.frame >= 0) {
        if (size_t(a.frame) >= info.frameCount())
            throw InputError("--frame: " + std::to_string(a.frame) + " is past the last frame " +
                             std::to_string(info.frameCount() - 1));
        return info.frameTimes[size_t(a.frame)];
    }
    if (std::isnan(s.time)) return info.frameTimes.front();
    const double t0 = info.frameTimes.front(), t1 = info.frameTimes.back();
    if (!(s.time >= t0 && s.time <= t1))
        throw InputError(optionOf(a, "time") + ": " + exactNumber(s.time) + " s is outside the run's times " +
                         exactNumber(t0) + " .. " + exactNumber(t1) + " s");
    return s.time;
}

size_t nearestFrame(const ChainInfo& info, double time) { return frameAtOrAfter(info.frameTimes, time); }

}  // namespace stripview::app
