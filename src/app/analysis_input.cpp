#include "app/analysis_input.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "chain/csv_results.hpp"
#include "io/json_input.hpp"
#include "io/text.hpp"

namespace stripview::app {

namespace {

std::vector<std::string> splitCommas(const std::string& text) {
    std::vector<std::string> parts;
    size_t at = 0;
    while (true) {
        const size_t comma = text.find(',', at);
        parts.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    return parts;
}

bool parseIndex(const std::string& s, unsigned long long& out) {
    if (s.empty() || s.size() > 12 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::strtoull(s.c_str(), nullptr, 10);
    return true;
}

}  // namespace

namespace {

// "560,561,600:603" of `what` ("plate", "body") below n, for option `option`.
std::vector<size_t> parseIndexList(const std::string& option, const char* what, size_t n, const std::string& text) {
    std::vector<size_t> out;
    const std::string many = std::string(what) == "body" ? "bodies" : std::string(what) + "s";
    for (const std::string& part : splitCommas(text)) {
        const size_t colon = part.find(':');
        unsigned long long a = 0, b = 0;
        const bool ok = colon == std::string::npos ? parseIndex(part, a) && (b = a, true)
                                                   : parseIndex(part.substr(0, colon), a) &&
                                                         parseIndex(part.substr(colon + 1), b) && a <= b;
        if (!ok)
            throw InputError(option + ": '" + printable(part, 40) + "' is not a " + what +
                             " index or FIRST:LAST (e.g. " + (std::string(what) == "body" ? "3,7,10:12" : "560,561,600:603") + ")");
        if (b >= n)
            throw InputError(option + ": " + what + " " + std::to_string(b) + " out of range (" + std::to_string(n) +
                             " " + many + (n ? ", 0 .. " + std::to_string(n - 1) : std::string()) + ")");
        if (b - a + out.size() >= 10000) throw InputError(option + ": more than 10000 " + many);
        for (unsigned long long i = a; i <= b; ++i) out.push_back(size_t(i));
    }
    return out;
}

}  // namespace

std::vector<size_t> parsePlateList(const ChainInfo& info, const std::string& text) {
    return parseIndexList("--plates", "plate", info.plateCount(), text);
}

std::vector<size_t> parseBodyList(const ChainInfo& info, const std::string& text) {
    if (info.bodyCount() == 0) throw InputError("--bodies: the run has no bodies");
    return parseIndexList("--bodies", "body", info.bodyCount(), text);
}

std::vector<QuantitySpec> parseQuantityList(const ChainInfo& info, const std::string& option, const std::string& text) {
    // Counted before the split: every quantity is a column per plate asked (docs/limits.md).
    const size_t count = size_t(std::count(text.begin(), text.end(), ',')) + 1;
    if (count > kMaxQuantities)
        throw InputError(option + ": " + std::to_string(count) + " quantities, more than " +
                         std::to_string(kMaxQuantities));
    std::vector<QuantitySpec> out;
    for (const std::string& part : splitCommas(text)) {
        if (part.empty()) throw InputError(option + ": an empty quantity in '" + printable(text, 60) + "'");
        try {
            out.push_back(parseQuantitySpec(info, part));
        } catch (const InputError& e) {
            throw InputError(option + ": " + e.what());
        }
    }
    return out;
}

glm::dvec3 parsePoint(const std::string& option, const std::string& text) {
    const std::vector<std::string> parts = splitCommas(text);
    glm::dvec3 p(0.0);
    bool ok = parts.size() == 3;
    for (size_t i = 0; ok && i < 3; ++i) {
        const char* s = parts[i].c_str();
        char* end = nullptr;
        errno = 0;
        p[int(i)] = std::strtod(s, &end);
        ok = !parts[i].empty() && end && *end == 0 && errno == 0 && std::isfinite(p[int(i)]) && std::abs(p[int(i)]) <= 1e6;
    }
    if (!ok) throw InputError(option + ": expected X,Y,Z in metres (3 finite numbers, |x| <= 1e6), got '" + printable(text, 60) + "'");
    return p;
}

TimeWindow timeWindow(double from, double to) {
    if (std::isnan(from) || std::isnan(to) || from > to)
        throw InputError("--from/--to: expected from <= to, got " + std::to_string(from) + " .. " + std::to_string(to));
    return {from, to};
}

std::string outputKind(const std::string& path, const std::vector<std::string>& allowed) {
    for (const std::string& e : allowed)
        if (hasExtension(path, e)) return e;
    std::string list;
    for (size_t i = 0; i < allowed.size(); ++i)
        list += (i == 0 ? "." : i + 1 == allowed.size() ? " or ." : ", .") + allowed[i];
    throw InputError("-o: " + printable(path, 200) + ": end the name in " + list);
}

ProgressLine::ProgressLine(const char* command, bool enabled) : command_(command), enabled_(enabled && ::isatty(STDERR_FILENO)) {}
ProgressLine::~ProgressLine() { clear(); }

bool ProgressLine::operator()(size_t done, size_t total) {
    const int percent = total ? int(100 * done / total) : 100;
    if (enabled_ && percent != shown_) {
        std::fprintf(stderr, "\rstripview %s: %d%%", command_, percent);
        std::fflush(stderr);
        shown_ = percent;
    }
    return true;
}

void ProgressLine::clear() {
    if (enabled_ && shown_ >= 0) std::fprintf(stderr, "\r%*s\r", 40, "");
    shown_ = -1;
}

}  // namespace stripview::app
