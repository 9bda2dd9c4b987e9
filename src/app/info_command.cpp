// `stripview info FILE`: reads every frame of a results file (.svr or .csv), checks it and
// prints what a person wants to know before rendering it.
#include <unistd.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "chain/csv_results.hpp"
#include "chain/results_file.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview::app {

namespace {

// Files above this take long enough to read that a terminal user wants to see progress.
constexpr uintmax_t kProgressBytes = 16u << 20;

// Minimum and maximum of one quantity and where they are.
struct Range {
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    size_t loFrame = 0, loPlate = 0, hiFrame = 0, hiPlate = 0;
    void add(double v, size_t frame, size_t plate) {
        if (v < lo) lo = v, loFrame = frame, loPlate = plate;
        if (v > hi) hi = v, hiFrame = frame, hiPlate = plate;
    }
};

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
    char buf[512];
    va_list ap;
    va_start(ap, f);
    std::vsnprintf(buf, sizeof buf, f, ap);
    va_end(ap);
    return buf;
}

std::string report(const std::string& path, FrameSource& source, bool progress) {
    const ChainInfo& info = source.info();
    const bool csv = hasExtension(path, "csv");
    std::error_code ec;
    const uintmax_t bytes = std::filesystem::file_size(path, ec);

    Range box[3], strain, twist, du0, du1, f0, f1;
    std::vector<StripState> states;
    int shown = -1;
    for (size_t k = 0; k < info.frameCount(); ++k) {
        source.readFrame(k, states);
        const std::vector<PlateIssue> bad = findInvalidPlates(states);
        if (!bad.empty()) {
            if (progress) std::fprintf(stderr, "\r%*s\r", 30, "");
            throw FormatError(describeIssue(printable(path), k, bad.front()));
        }
        for (size_t i = 0; i < states.size(); ++i) {
            const StripState& s = states[i];
            for (int c = 0; c < 3; ++c) {
                box[c].add(s.A[c], k, i);
                box[c].add(s.B[c], k, i);
            }
            strain.add(glm::length(s.B - s.A) / info.types[info.plateType[i]].pitch - 1, k, i);
            twist.add(s.phi1 - s.phi0, k, i);
            du0.add(s.du0, k, i);
            du1.add(s.du1, k, i);
            f0.add(s.f0, k, i);
            f1.add(s.f1, k, i);
        }
        const int percent = int(100 * (k + 1) / info.frameCount());
        if (progress && percent != shown) {
            std::fprintf(stderr, "\rstripview info: %d%%", percent);
            std::fflush(stderr);
            shown = percent;
        }
    }
    if (progress) std::fprintf(stderr, "\r%*s\r", 30, "");

    std::string out = printable(path) + ": " + (csv ? "stripview results, CSV form" : "stripview results, version 1");
    if (!ec) out += fmt(", %ju bytes", bytes);
    out += "\n";
    out += fmt("plates        %zu\n", info.plateCount());
    out += fmt("frames        %zu, time %.9g .. %.9g s\n", info.frameCount(), info.frameTimes.front(),
               info.frameTimes.back());
    out += "field         " + printable(info.fields[0].name) + " [" + printable(info.fields[0].unit) + "]\n";
    out += fmt("plate types   %zu (lengths in m)\n", info.types.size());
    out += fmt("  %-4s %-12s %10s %10s %10s %10s %10s %10s %8s\n", "#", "name", "pitch", "length", "height",
               "thickness", "window_l", "window_h", "plates");
    std::vector<size_t> count(info.types.size());
    for (uint32_t t : info.plateType) ++count[t];
    for (size_t t = 0; t < info.types.size(); ++t) {
        const PlateType& p = info.types[t];
        out += fmt("  %-4zu %-12s %10.6g %10.6g %10.6g %10.6g %10.6g %10.6g %8zu\n", t,
                   p.name.empty() ? "-" : printable(p.name, 40).c_str(), p.pitch, p.length, p.height, p.thickness,
                   p.windowLength, p.windowHeight, count[t]);
    }
    out += "bounding box of A and B (m)\n";
    const char* axis[] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) out += fmt("  %s  %.9g .. %.9g\n", axis[c], box[c].lo, box[c].hi);
    out += fmt("over all frames and plates  %14s %-16s %14s %s\n", "min", "(frame, plate)", "max",
               "(frame, plate)");
    const std::pair<const char*, const Range*> rows[] = {
        {"strain L/pitch - 1", &strain}, {"twist phi1 - phi0", &twist}, {"slope du0", &du0},
        {"slope du1", &du1},             {"field f0", &f0},             {"field f1", &f1}};
    for (const auto& [name, r] : rows)
        out += fmt("  %-25s %14.6g %-16s %14.6g %s\n", name, r->lo, fmt("(%zu, %zu)", r->loFrame, r->loPlate).c_str(),
                   r->hi, fmt("(%zu, %zu)", r->hiFrame, r->hiPlate).c_str());
    return out;
}

int runInfo(const std::string& path) {
    try {
        std::unique_ptr<FrameSource> source = openResults(path);
        std::error_code ec;
        const bool big = std::filesystem::file_size(path, ec) > kProgressBytes && !ec;
        const std::string out = report(path, *source, big && ::isatty(STDERR_FILENO));
        writeStandardOutput(out);  // `>/dev/full` is a failure, not a silent success
        return kExitOk;
    } catch (const FormatError& e) {
        std::cerr << "stripview info: " << e.what() << "\n";
        return kExitBadInput;

    } catch (const std::exception& e) {
        std::cerr << "stripview info: " << e.what() << "\n";
        return kExitFailure;
    }
}

}  // namespace

CommandRun addInfoCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("info", "Check every frame of a results file (.svr or .csv) and summarize it");
    auto path = std::make_shared<std::string>();
    cmd->add_option("FILE", *path, "results file: .svr, or .csv (docs/results-format.md)")->required();
    return [path] { return runInfo(*path); };
}

}  // namespace stripview::app
