// `stripview info FILE [--json] [--strict]`: reads every frame of a results file (.svr or
// .csv), every field and the body poses, checks them and prints what a person wants to know
// before rendering it, as text or as a JSON summary (the keys: docs/results-format.md). What
// is valid but implausible (chain/plausibility.hpp) is a warning line each, errors with
// --strict.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/envelope.hpp"
#include "analysis/run_summary.hpp"
#include "app/analysis_input.hpp"
#include "app/commands.hpp"
#include "chain/quantity_spec.hpp"
#include "chain/csv_results.hpp"
#include "chain/plausibility.hpp"
#include "chain/results_file.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview::app {

namespace {

// The report's columns are laid out by {fmt}; each number is written by io/number_format as
// everywhere else (g6: 6 significant digits, a readout; g9: 9, a time or a coordinate).
std::string g6(double v) { return formatValue(v, 6); }
std::string g9(double v) { return formatValue(v, 9); }

using Range = ValueRange;
using Summary = RunSummary;

std::string unitOf(const FieldInfo& f) { return printable(f.name) + " [" + printable(f.unit) + "]"; }

std::string bodyGeometry(const BodyType& t) {
    switch (t.kind) {
        case BodyKind::Pin: return fmt::format("outline of {} points, length {}", t.outline.size(), g6(t.length));
        case BodyKind::Sheave:
            return fmt::format("cone half angle {} rad, radii {} .. {}, hub {} x {}", g6(t.coneHalfAngle), g6(t.innerRadius),
                              g6(t.outerRadius), g6(t.hubRadius), g6(t.hubLength));
        case BodyKind::Mesh: return fmt::format("{} vertices, {} triangles", t.vertices.size(), t.triangles.size() / 3);
    }
    return "";
}

std::string rangeRow(const std::string& name, const Range& r) {
    return fmt::format("  {:<25} {:>14} {:<16} {:>14} ({}, {})\n", printable(name, 25), g6(r.lo),
                       fmt::format("({}, {})", r.loFrame, r.loPlate), g6(r.hi), r.hiFrame, r.hiPlate);
}

// What a report writes to: standard output in pieces of about 1 MiB, so that a file of 2^20
// plate types is not a 200 MB string (nor a JSON document of them) before the first byte.
class Sink {
public:
    Sink& operator+=(const std::string& s) {
        buffer_ += s;
        if (buffer_.size() >= kPiece) flush();
        return *this;
    }
    void flush() {
        writeStandardOutput(buffer_);  // `>/dev/full` is a failure, not a silent success
        buffer_.clear();
    }

private:
    static constexpr size_t kPiece = size_t(1) << 20;
    std::string buffer_;
};

// What the file says of its writer (format v3): still appending, and the room it has.
struct Writing {
    bool growing = false;
    uint64_t capacity = 0;
};

std::string parameterText(const RunParameter& p) {
    return printable(p.name, 40) + " = " + g9(p.value) + (p.unit.empty() ? "" : " " + printable(p.unit, 40));
}

void textReport(Sink& out, const std::string& path, const ChainInfo& info, const Summary& m, const Writing& w) {
    const bool csv = hasExtension(path, "csv");
    std::error_code ec;
    const uintmax_t bytes = std::filesystem::file_size(path, ec);
    out += printable(path) + ": " +
           (csv ? std::string("stripview results, CSV form") : "stripview results, version " + std::to_string(info.version));
    if (!ec) out += ", " + std::to_string(bytes) + " bytes";
    out += "\n";
    out += fmt::format("plates        {}\n", info.plateCount());
    out += fmt::format("frames        {}, time {} .. {} s\n", info.frameCount(), g9(info.frameTimes.front()),
                       g9(info.frameTimes.back()));
    if (w.growing)
        out += fmt::format("being written {} frames so far, room for {}: its writer has not marked it complete "
                           "(still running, or stopped)\n", info.frameCount(), w.capacity);
    if (!info.parameters.empty()) {
        out += fmt::format("parameters    {}:", info.parameters.size());
        for (size_t i = 0; i < info.parameters.size(); ++i) out += (i ? ", " : " ") + parameterText(info.parameters[i]);
        out += "\n";
    }
    if (info.fieldCount() == 1) {
        out += "field         " + unitOf(info.fields[0]) + "\n";
    } else {
        out += fmt::format("fields        {}:", info.fieldCount());
        for (size_t c = 0; c < info.fieldCount(); ++c) out += (c ? ", " : " ") + unitOf(info.fields[c]);
        out += "\n";
    }
    out += fmt::format("plate types   {} (lengths in m)\n", info.types.size());
    out += fmt::format("  {:<4} {:<12} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>8}\n", "#", "name", "pitch", "length",
                       "height", "thickness", "window_l", "window_h", "plates");
    std::vector<size_t> count(info.types.size());
    for (uint32_t t : info.plateType) ++count[t];
    for (size_t t = 0; t < info.types.size(); ++t) {
        const PlateType& p = info.types[t];
        out += fmt::format("  {:<4} {:<12} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>8}\n", t,
                           p.name.empty() ? "-" : printable(p.name, 40), g6(p.pitch), g6(p.length), g6(p.height),
                           g6(p.thickness), g6(p.windowLength), g6(p.windowHeight), count[t]);
    }
    if (info.bodyTypes.empty() && info.bodyType.empty()) {
        out += "bodies        none\n";
    } else {
        out += fmt::format("bodies        {} of {} types", info.bodyCount(), info.bodyTypes.size());
        out += info.bodiesHaveField ? ", field " + unitOf(info.bodyField) + "\n" : ", no field\n";
        out += fmt::format("  {:<4} {:<12} {:<7} {:>8}  {}\n", "#", "name", "kind", "bodies", "geometry (m, rad)");
        std::vector<size_t> n(info.bodyTypes.size());
        for (uint32_t t : info.bodyType) ++n[t];
        for (size_t t = 0; t < info.bodyTypes.size(); ++t) {
            const BodyType& b = info.bodyTypes[t];
            out += fmt::format("  {:<4} {:<12} {:<7} {:>8}  {}\n", t, b.name.empty() ? "-" : printable(b.name, 40),
                               bodyKindName(b.kind), n[t], bodyGeometry(b));
        }
    }
    out += "bounding box of A and B (m)\n";
    const char* axis[] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) out += fmt::format("  {}  {} .. {}\n", axis[c], g9(m.box[c].lo), g9(m.box[c].hi));
    if (info.bodyCount()) {
        out += "bounding box of the body positions (m)\n";
        for (int c = 0; c < 3; ++c) out += fmt::format("  {}  {} .. {}\n", axis[c], g9(m.bodyBox[c].lo), g9(m.bodyBox[c].hi));
    }
    out += fmt::format("over all frames and plates  {:>14} {:<16} {:>14} {}\n", "min", "(frame, plate)", "max", "(frame, plate)");
    out += rangeRow("strain L/pitch - 1", m.strain) + rangeRow("twist phi1 - phi0", m.twist) +
           rangeRow("slope du0", m.du0) + rangeRow("slope du1", m.du1);
    for (size_t c = 0; c < info.fieldCount(); ++c) {
        const std::string name = info.fieldCount() == 1 ? "field" : info.fields[c].name;
        out += rangeRow(name + " f0", m.f0[c]) + rangeRow(name + " f1", m.f1[c]);
    }
    for (const EnvelopeResult& e : m.envelopes) {
        const WorstPlate w = worstPlate(e, info);
        const std::string unit = printable(quantityUnit(info, e.quantity));
        const std::string name = e.quantity.quantity == Quantity::Field ? printable(info.fields[e.quantity.field].name)
                                                                        : "strain";
        if (w.found)
            out += fmt::format("worst {}: plate {}, {}{}{} at t = {} s (frame {})\n", name, w.plate, g6(w.value),
                               unit.empty() ? "" : " ", unit, g6(w.time), w.frame);
        else
            out += "worst " + name + ": no valid plate\n";
    }
    if (info.bodiesHaveField && info.bodyCount()) {
        out += fmt::format("over all frames and bodies  {:>14} {:<16} {:>14} {}\n", "min", "(frame, body)", "max", "(frame, body)");
        out += rangeRow(info.bodyField.name.empty() ? "body field" : info.bodyField.name, m.bodyField);
    }
}

// The members of a JSON object as dump(2) writes them inside it: without its braces.
std::string members(const nlohmann::ordered_json& j) {
    const std::string d = j.dump(2);
    return d.substr(2, d.size() - 4);  // "{\n" ... "\n}"
}

// `"key": [ items ]` as dump(2) writes it at the top level, one item at a time (a file's
// 2^20 plate types are not a document of them: about 1 kB each).
void jsonArray(Sink& out, const char* key, size_t n, const std::function<nlohmann::ordered_json(size_t)>& item) {
    out += std::string("  \"") + key + "\": [";
    for (size_t i = 0; i < n; ++i) {
        std::string d = item(i).dump(2);
        for (size_t at = d.find('\n'); at != std::string::npos; at = d.find('\n', at + 5)) d.replace(at, 1, "\n    ");
        out += (i ? ",\n    " : "\n    ") + d;
    }
    out += n ? "\n  ]" : "]";
}

// The JSON summary: the keys are documented in docs/results-format.md ("stripview info"),
// written as nlohmann's dump(2) of the whole would be.
void jsonReport(Sink& out, const std::string& path, const ChainInfo& info, const Summary& m, const Writing& w) {
    using json = nlohmann::ordered_json;  // the keys in the order a person reads them
    std::error_code ec;
    const uintmax_t bytes = std::filesystem::file_size(path, ec);
    json j;
    j["file"] = printable(path);
    j["form"] = hasExtension(path, "csv") ? "csv" : "svr";
    j["version"] = info.version;
    j["bytes"] = ec ? json() : json(bytes);
    j["plates"] = info.plateCount();
    j["frames"] = info.frameCount();
    j["time_range"] = {info.frameTimes.front(), info.frameTimes.back()};
    j["being_written"] = w.growing;
    j["frame_capacity"] = w.growing ? json(w.capacity) : json();
    json parameters = json::object();
    for (const RunParameter& p : info.parameters)
        parameters[printable(p.name)] = {{"value", p.value}, {"unit", printable(p.unit)}};
    j["parameters"] = parameters;
    out += "{\n" + members(j) + ",\n";
    std::vector<size_t> plates(info.types.size());
    for (uint32_t t : info.plateType) ++plates[t];
    jsonArray(out, "plate_types", info.types.size(), [&](size_t t) {
        const PlateType& p = info.types[t];
        return json{{"name", printable(p.name)}, {"pitch", p.pitch}, {"length", p.length}, {"height", p.height},
                    {"thickness", p.thickness}, {"window_length", p.windowLength},
                    {"window_height", p.windowHeight}, {"count", plates[t]}};
    });
    j = json();
    json fields = json::array();
    for (size_t c = 0; c < info.fieldCount(); ++c)  // min and max of f0 and f1 (the values at the ends)
        fields.push_back({{"name", printable(info.fields[c].name)}, {"unit", printable(info.fields[c].unit)},
                          {"min", std::min(m.f0[c].lo, m.f1[c].lo)}, {"max", std::max(m.f0[c].hi, m.f1[c].hi)}});
    j["fields"] = fields;
    out += ",\n" + members(j) + ",\n";
    std::vector<size_t> bodies(info.bodyTypes.size());
    for (uint32_t t : info.bodyType) ++bodies[t];
    jsonArray(out, "bodies", info.bodyTypes.size(), [&](size_t t) {
        return json{{"type", printable(info.bodyTypes[t].name)}, {"kind", bodyKindName(info.bodyTypes[t].kind)},
                    {"index", t}, {"count", bodies[t]}};
    });
    j = json();
    j["body_count"] = info.bodyCount();
    if (info.bodiesHaveField && info.bodyCount())
        j["body_field"] = {{"name", printable(info.bodyField.name)}, {"unit", printable(info.bodyField.unit)},
                           {"min", m.bodyField.lo}, {"max", m.bodyField.hi}};
    else if (info.bodiesHaveField)
        j["body_field"] = {{"name", printable(info.bodyField.name)}, {"unit", printable(info.bodyField.unit)},
                           {"min", nullptr}, {"max", nullptr}};
    else
        j["body_field"] = nullptr;
    j["bounding_box"] = {{"min", {m.box[0].lo, m.box[1].lo, m.box[2].lo}},
                         {"max", {m.box[0].hi, m.box[1].hi, m.box[2].hi}}};
    j["strain"] = {{"min", m.strain.lo}, {"max", m.strain.hi}};
    // The plate of largest |value| of strain and of each field (the signed peak along the
    // plate, analysis/envelope.hpp), with its frame and time.
    json worst = json::array();
    for (const EnvelopeResult& e : m.envelopes) {
        const WorstPlate w = worstPlate(e, info);
        json item = {{"quantity", printable(quantitySpecName(info, e.quantity))},
                     {"unit", printable(quantityUnit(info, e.quantity))}};
        if (w.found) item.update({{"plate", w.plate}, {"value", w.value}, {"frame", w.frame}, {"time", w.time}});
        else item.update({{"plate", nullptr}, {"value", nullptr}, {"frame", nullptr}, {"time", nullptr}});
        worst.push_back(item);
    }
    j["worst"] = worst;
    j["warnings"] = m.findings;  // the plausibility findings (docs/limits.md), one line each
    out += ",\n" + members(j) + "\n}\n";
}

int runInfo(const std::string& path, bool asJson, bool strict) {
    try {
        std::unique_ptr<FrameSource> source = openResults(path);
        Summary m;
        {
            ProgressLine progress("info", isBigInput(path));  // cleared before any message
            m = summarizeRun(path, *source, [&](size_t d, size_t t) { return progress(d, t); });
        }
        for (const std::string& line : m.findings)  // before the report: --strict prints none
            std::cerr << "stripview info: " << (strict ? "" : "warning: ") << printable(path) << ": " << line << "\n";
        if (strict && !m.findings.empty()) return kExitBadInput;
        const Writing w{source->growing(), source->frameCapacity()};
        Sink out;
        if (asJson) jsonReport(out, path, source->info(), m, w);
        else textReport(out, path, source->info(), m, w);
        out.flush();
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
    auto json = std::make_shared<bool>(false), strict = std::make_shared<bool>(false);
    cmd->add_option("FILE", *path, "results file: .svr, or .csv (docs/results-format.md)")->required();
    cmd->add_flag("--json", *json, "print a JSON summary (version, plates, frames, time_range, fields, bodies, ...)");
    cmd->add_flag("--strict", *strict,
                  "exit 2 when the run is implausible (a strain beyond 5 %, an empty field or body table: "
                  "docs/limits.md); otherwise each finding is a warning");
    return [path, json, strict] { return runInfo(*path, *json, *strict); };
}

}  // namespace stripview::app
