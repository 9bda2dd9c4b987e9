#include "analysis/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>

#include "chain/csv_results.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/ticks.hpp"
#include "io/text.hpp"

namespace stripview {

RunNumbers runNumbers(const std::string& file, const ChainInfo& info, const RunSummary& m) {
    RunNumbers r;
    r.file = file;
    r.parameters = info.parameters;
    r.frames = info.frameCount();
    r.plates = info.plateCount();
    r.warnings = m.findings.size();
    r.ranges.push_back({"strain", "", m.strain.lo, m.strain.hi});
    for (size_t c = 0; c < info.fieldCount(); ++c)  // as `info --json`'s fields: over f0 and f1
        r.ranges.push_back({"field:" + info.fields[c].name, info.fields[c].unit, std::min(m.f0[c].lo, m.f1[c].lo),
                            std::max(m.f0[c].hi, m.f1[c].hi)});
    for (const EnvelopeResult& e : m.envelopes) {
        const WorstPlate w = worstPlate(e, info);
        r.worst.push_back({quantitySpecName(info, e.quantity), quantityUnit(info, e.quantity), w.found, w.plate, w.frame,
                           w.value, w.time});
    }
    return r;
}

namespace {

// The table's first column (its runs' files): what a study's CSV starts with.
constexpr const char* kFileColumn = "file";

RunNumbers unread(const std::string& path, const std::exception& e) {
    RunNumbers r;
    r.file = path;
    r.error = e.what();
    if (r.error.empty()) r.error = "cannot be read";
    return r;
}

// The last part of a path or URL: a map's title.
std::string fileName(const std::string& path) {
    const size_t slash = path.find_last_of("/\\");
    return printable(slash == std::string::npos ? path : path.substr(slash + 1), 80);
}

}  // namespace

RunNumbers studyRun(const std::string& path, const PassProgress& progress) {
    try {
        std::unique_ptr<FrameSource> source = openResults(path);
        return runNumbers(path, source->info(), summarizeRun(path, *source, progress));
    } catch (const std::exception& e) {
        return unread(path, e);
    }
}

RunNumbers studyRun(const std::string& path, const StudyMapSpec& spec, RunMap& map, const PassProgress& progress) {
    map = {};
    try {
        std::unique_ptr<FrameSource> source = openResults(path);
        const ChainInfo& info = source->info();
        std::optional<ChainMapReader> reader;
        QuantitySpec q;
        try {
            q = parseQuantitySpec(info, spec.quantity);
            reader.emplace(info, q, spec.by, spec.bins, TimeWindow{}, spec.rows);
        } catch (const InputError& e) {
            map.error = e.what();
        }
        // The pass reads frames in order, every field of each: frame 0 first gives the path.
        const auto feed = [&](size_t k, size_t field, const std::vector<StripState>& states) {
            if (!reader || field != q.field || reader->done()) return;
            if (reader->needsPath()) reader->setPath(states);
            if (reader->nextFrame() == k) reader->add(states);
        };
        RunNumbers r = runNumbers(path, info, summarizeRun(path, *source, progress, feed));
        if (reader && reader->map().rows > 0) {
            map.plot = chainMapPlot(reader->map(), info, MapRange::Auto, spec.colormap);
            map.plot.title = fileName(path);
            map.symmetric = effectiveMapRange(MapRange::Auto, q, spec.colormap) == MapRange::Symmetric;
        } else if (reader) {
            map.error = "no frames";
        }
        return r;
    } catch (const std::exception& e) {
        map = {};
        map.error = e.what();
        return unread(path, e);
    }
}

void shareMapRange(std::vector<RunMap>& maps) {
    double lo = INFINITY, hi = -INFINITY;
    bool symmetric = true, any = false;
    for (const RunMap& m : maps) {
        if (m.plot.rows == 0) continue;
        any = true;
        symmetric = symmetric && m.symmetric;
        for (double v : m.plot.values)
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (!any) return;
    AxisTicks t;
    if (symmetric) {
        const double largest = std::isfinite(lo) ? std::max(std::abs(lo), std::abs(hi)) : 1;
        t = widenedTicks(-largest, largest);
        t.hi = std::max(std::abs(t.lo), std::abs(t.hi));
        t.lo = -t.hi;
    } else {
        t = widenedTicks(lo, hi);
    }
    for (RunMap& m : maps) {
        if (m.plot.rows == 0) continue;
        m.plot.min = t.lo, m.plot.max = t.hi;
        m.plot.rowMin.clear(), m.plot.rowMax.clear();
    }
}

namespace {

using json = nlohmann::ordered_json;

json finiteOrNull(double v) { return std::isfinite(v) ? json(v) : json(); }
double numberOrNan(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

}  // namespace

std::string runNumbersJson(const RunNumbers& r) {
    json j;
    j["file"] = r.file;
    j["error"] = r.error;
    json p = json::array();
    for (const RunParameter& x : r.parameters) p.push_back({{"name", x.name}, {"value", x.value}, {"unit", x.unit}});
    j["parameters"] = p;
    j["frames"] = r.frames;
    j["plates"] = r.plates;
    j["warnings"] = r.warnings;
    json ranges = json::array();
    for (const RunNumbers::Range& x : r.ranges)
        ranges.push_back({{"quantity", x.quantity}, {"unit", x.unit}, {"min", finiteOrNull(x.min)}, {"max", finiteOrNull(x.max)}});
    j["ranges"] = ranges;
    json worst = json::array();
    for (const RunNumbers::Worst& x : r.worst)
        worst.push_back({{"quantity", x.quantity}, {"unit", x.unit}, {"found", x.found}, {"plate", x.plate},
                         {"frame", x.frame}, {"value", x.value}, {"time", x.time}});
    j["worst"] = worst;
    return j.dump();
}

RunNumbers runNumbersFromJson(const std::string& text) {
    const json j = json::parse(text);
    RunNumbers r;
    r.file = j.at("file").get<std::string>();
    r.error = j.at("error").get<std::string>();
    for (const json& x : j.at("parameters"))
        r.parameters.push_back({x.at("name").get<std::string>(), x.at("value").get<double>(), x.at("unit").get<std::string>()});
    r.frames = j.at("frames").get<size_t>();
    r.plates = j.at("plates").get<size_t>();
    r.warnings = j.at("warnings").get<size_t>();
    for (const json& x : j.at("ranges"))
        r.ranges.push_back({x.at("quantity").get<std::string>(), x.at("unit").get<std::string>(), numberOrNan(x.at("min")),
                            numberOrNan(x.at("max"))});
    for (const json& x : j.at("worst"))
        r.worst.push_back({x.at("quantity").get<std::string>(), x.at("unit").get<std::string>(), x.at("found").get<bool>(),
                           x.at("plate").get<size_t>(), x.at("frame").get<size_t>(), x.at("value").get<double>(),
                           x.at("time").get<double>()});
    return r;
}

std::vector<StudyNumber> parseStudyNumbers(const std::string& text) {
    std::vector<StudyNumber> out;
    if (text.empty()) return out;
    size_t at = 0;
    for (;;) {
        const size_t comma = text.find(',', at);
        const std::string item = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        const auto quantity = [&](size_t skip) {
            const std::string q = item.substr(skip);
            return q == "strain" || (q.rfind("field:", 0) == 0 && q.size() > 6) ? q : std::string();
        };
        StudyNumber n;
        if (item == "frames") n.kind = StudyNumber::Frames;
        else if (item == "plates") n.kind = StudyNumber::Plates;
        else if (item == "warnings") n.kind = StudyNumber::Warnings;
        else if (item.rfind("range:", 0) == 0 && !quantity(6).empty()) n = {StudyNumber::Range, quantity(6)};
        else if (item.rfind("worst:", 0) == 0 && !quantity(6).empty()) n = {StudyNumber::Worst, quantity(6)};
        else
            throw InputError("--numbers: '" + printable(item, 80) +
                             "' is no number of a study (frames, plates, warnings, range:Q, worst:Q; Q: strain or field:NAME)");
        out.push_back(n);
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    return out;
}

namespace {

// "strain", "field:stress" -> "strain", "stress"
std::string shownName(const std::string& quantity) {
    return quantity.rfind("field:", 0) == 0 ? quantity.substr(6) : quantity;
}
std::string withUnit(const std::string& name, const std::string& unit) { return unit.empty() ? name : name + " [" + unit + "]"; }

template <class T>
const T* find(const std::vector<T>& v, const std::string& quantity) {
    for (const T& x : v)
        if (x.quantity == quantity) return &x;
    return nullptr;
}

// The default list, against the fields the runs have.
std::vector<StudyNumber> defaultNumbers(const std::vector<RunNumbers>& runs) {
    std::vector<StudyNumber> n = {{StudyNumber::Frames, ""}, {StudyNumber::Plates, ""}, {StudyNumber::Range, "strain"},
                                  {StudyNumber::Worst, "strain"}};
    std::vector<std::string> fields;
    for (const RunNumbers& r : runs)
        for (const RunNumbers::Range& x : r.ranges)
            if (x.quantity != "strain" && std::find(fields.begin(), fields.end(), x.quantity) == fields.end())
                fields.push_back(x.quantity);
    for (const std::string& f : fields) {
        n.push_back({StudyNumber::Range, f});
        n.push_back({StudyNumber::Worst, f});
    }
    n.push_back({StudyNumber::Warnings, ""});
    return n;
}

// The unit of a quantity in the first run that has it.
std::string unitOf(const std::vector<RunNumbers>& runs, const std::string& quantity) {
    for (const RunNumbers& r : runs)
        if (const RunNumbers::Range* x = find(r.ranges, quantity)) return x->unit;
    return "";
}

}  // namespace

StudyTable studyTable(const std::vector<RunNumbers>& runs, const std::vector<StudyNumber>& asked) {
    const std::vector<StudyNumber> numbers = asked.empty() ? defaultNumbers(runs) : asked;
    StudyTable t;
    t.columns.push_back({kFileColumn, "file", "", ""});
    std::vector<RunParameter> params;  // the union, first appearance (its unit)
    for (const RunNumbers& r : runs)
        for (const RunParameter& p : r.parameters)
            if (std::none_of(params.begin(), params.end(), [&](const RunParameter& q) { return q.name == p.name; }))
                params.push_back(p);
    for (const RunParameter& p : params) t.columns.push_back({withUnit(p.name, p.unit), "parameter", p.name, p.unit});
    // Per number its columns and how a run fills them.
    using Fill = std::function<json(const RunNumbers&)>;
    std::vector<Fill> fills;
    const auto add = [&](const std::string& name, const std::string& key, const std::string& unit, Fill f,
                         bool trend = false) {
        t.columns.push_back({name, "number", key, unit, trend});
        fills.push_back(std::move(f));
    };
    for (const StudyNumber& n : numbers) {
        const std::string q = n.quantity, shown = shownName(q), unit = unitOf(runs, q);
        switch (n.kind) {
            case StudyNumber::Frames: add("frames", "frames", "", [](const RunNumbers& r) { return json(r.frames); }); break;
            case StudyNumber::Plates: add("plates", "plates", "", [](const RunNumbers& r) { return json(r.plates); }); break;
            case StudyNumber::Warnings:
                add("warnings", "warnings", "", [](const RunNumbers& r) { return json(r.warnings); });
                break;
            case StudyNumber::Range:
                add(withUnit(shown + " min", unit), "range:" + q, unit, [q](const RunNumbers& r) {
                    const RunNumbers::Range* x = find(r.ranges, q);
                    return x ? finiteOrNull(x->min) : json();
                }, true);
                add(withUnit(shown + " max", unit), "range:" + q, unit, [q](const RunNumbers& r) {
                    const RunNumbers::Range* x = find(r.ranges, q);
                    return x ? finiteOrNull(x->max) : json();
                }, true);
                break;
            case StudyNumber::Worst: {
                const auto worst = [q](const RunNumbers& r) {
                    const RunNumbers::Worst* x = find(r.worst, q);
                    return x && x->found ? x : nullptr;
                };
                add(withUnit("worst " + shown, unit), "worst:" + q, unit, [worst](const RunNumbers& r) {
                    const auto* x = worst(r);
                    return x ? json(x->value) : json();
                }, true);
                add("worst " + shown + " plate", "worst:" + q, "", [worst](const RunNumbers& r) {
                    const auto* x = worst(r);
                    return x ? json(x->plate) : json();
                });
                add("worst " + shown + " frame", "worst:" + q, "", [worst](const RunNumbers& r) {
                    const auto* x = worst(r);
                    return x ? json(x->frame) : json();
                });
                add("worst " + shown + " time [s]", "worst:" + q, "s", [worst](const RunNumbers& r) {
                    const auto* x = worst(r);
                    return x ? json(x->time) : json();
                });
                break;
            }
        }
    }
    t.columns.push_back({"error", "error", "", ""});
    // A parameter named as a number's column ("frames") or file/error: "parameter frames",
    // so that no JSON row has a key twice.
    for (StudyColumn& p : t.columns) {
        if (p.kind != "parameter") continue;
        for (const StudyColumn& c : t.columns)
            if (c.kind != "parameter" && c.name == p.name) {
                p.name = "parameter " + p.name;
                break;
            }
    }
    for (const RunNumbers& r : runs) {
        std::vector<json> row;
        row.push_back(r.file);
        for (const RunParameter& p : params) {
            const auto it = std::find_if(r.parameters.begin(), r.parameters.end(),
                                         [&](const RunParameter& x) { return x.name == p.name; });
            row.push_back(it == r.parameters.end() ? json() : json(it->value));
        }
        for (const Fill& f : fills) row.push_back(r.error.empty() ? f(r) : json());
        row.push_back(r.error.empty() ? json() : json(r.error));
        t.rows.push_back(std::move(row));
    }
    return t;
}

namespace {

std::string csvNumber(const json& c) {
    if (c.is_number_unsigned()) return std::to_string(c.get<uint64_t>());
    if (c.is_number_integer()) return std::to_string(c.get<int64_t>());
    if (c.is_number()) {
        const double v = c.get<double>();
        return std::isfinite(v) ? exactNumber(v) : "";
    }
    return c.is_string() ? csvCell(printable(c.get<std::string>())) : "";
}

}  // namespace

bool isStudyCsvHeader(const std::string& firstLine) { return firstLine.rfind(std::string(kFileColumn) + ",", 0) == 0; }

std::string studyCsv(const StudyTable& t) {
    std::string out;
    for (size_t i = 0; i < t.columns.size(); ++i) out += (i ? "," : "") + csvCell(printable(t.columns[i].name));
    out += "\n";
    for (const std::vector<json>& row : t.rows) {
        for (size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + csvNumber(row[i]);
        out += "\n";
    }
    return out;
}

std::string studyJson(const StudyTable& t) {
    json j;
    json columns = json::array();
    for (const StudyColumn& c : t.columns)
        columns.push_back({{"name", printable(c.name)}, {"kind", c.kind}, {"quantity", printable(c.quantity)},
                           {"unit", printable(c.unit)}});
    j["columns"] = columns;
    json rows = json::array();
    for (const std::vector<json>& row : t.rows) {
        json r = json::object();
        for (size_t i = 0; i < row.size(); ++i)
            r[printable(t.columns[i].name)] = row[i].is_string() ? json(printable(row[i].get<std::string>())) : row[i];
        rows.push_back(r);
    }
    j["rows"] = rows;
    return j.dump(1) + "\n";
}

LinePlot studyTrendPlot(const StudyTable& t, const std::string& x, bool worstOnly, const std::string& title) {
    size_t xc = t.columns.size();
    for (size_t c = 0; c < t.columns.size(); ++c)
        if (t.columns[c].kind == "parameter" && t.columns[c].quantity == x) xc = c;
    if (xc == t.columns.size()) {
        std::string names;
        for (const StudyColumn& c : t.columns)
            if (c.kind == "parameter") names += (names.empty() ? "" : ", ") + c.quantity;
        throw InputError("--x: no run has the parameter '" + printable(x, 80) + "' (parameters: " +
                         (names.empty() ? "none" : printable(names)) + ")");
    }
    // The runs read that have x, in the order of x.
    std::vector<size_t> order;
    for (size_t r = 0; r < t.rows.size(); ++r)
        if (t.rows[r][xc].is_number() && t.rows[r].back().is_null()) order.push_back(r);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return t.rows[a][xc].get<double>() < t.rows[b][xc].get<double>(); });
    std::vector<size_t> others;  // the other parameters that vary among them: a curve per combination
    for (size_t c = 0; c < t.columns.size(); ++c) {
        if (t.columns[c].kind != "parameter" || c == xc) continue;
        std::vector<json> seen;
        for (size_t r : order)
            if (std::find(seen.begin(), seen.end(), t.rows[r][c]) == seen.end()) seen.push_back(t.rows[r][c]);
        if (seen.size() > 1) others.push_back(c);
    }
    std::vector<std::string> labels;
    std::vector<size_t> curveOf(t.rows.size());
    for (size_t r : order) {
        std::string label;
        for (size_t c : others) {
            const json& v = t.rows[r][c];
            label += (label.empty() ? "" : ", ") + t.columns[c].quantity + " " +
                     (v.is_number() ? formatValue(v.get<double>()) : std::string("-")) +
                     (t.columns[c].unit.empty() ? "" : " " + t.columns[c].unit);
        }
        const auto it = std::find(labels.begin(), labels.end(), label);
        curveOf[r] = size_t(it - labels.begin());
        if (it == labels.end()) labels.push_back(label);
    }
    LinePlot plot;
    plot.title = title;
    plot.xLabel = printable(t.columns[xc].name);
    for (size_t c = 0; c < t.columns.size(); ++c) {
        const StudyColumn& col = t.columns[c];
        if (!col.trend || (worstOnly && col.quantity.rfind("worst:", 0) != 0)) continue;
        PlotPanel panel;
        panel.yLabel = printable(col.name);
        for (const std::string& l : labels) panel.series.push_back({printable(l.empty() ? "runs" : l), {}, {}});
        for (size_t r : order) {
            PlotSeries& s = panel.series[curveOf[r]];
            s.x.push_back(t.rows[r][xc].get<double>());
            s.y.push_back(t.rows[r][c].is_number() ? t.rows[r][c].get<double>() : std::nan(""));
        }
        plot.panels.push_back(std::move(panel));
    }
    return plot;
}

}  // namespace stripview
