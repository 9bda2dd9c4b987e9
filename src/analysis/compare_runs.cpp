#include "analysis/compare_runs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "chain/interpolate.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/ticks.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

std::string seconds(double t) { return formatValue(t, 6); }

}  // namespace

ResampledSource::ResampledSource(FrameSource& b, std::vector<double> times) : b_(b), info_(b.info()) {
    const std::vector<double>& own = b.info().frameTimes;
    for (size_t i = 0; i < times.size(); ++i)
        if (own.empty() || !(times[i] >= own.front() && times[i] <= own.back()) || (i > 0 && !(times[i] > times[i - 1])))
            throw std::invalid_argument("ResampledSource: time " + seconds(times[i]) +
                                        " is outside the run or not after the one before");
    info_.frameTimes = std::move(times);
}

ResampledSource::Bracket ResampledSource::bracket(size_t frame) const {
    const double t = info_.frameTimes.at(frame);
    const std::vector<double>& own = b_.info().frameTimes;
    Bracket r;
    r.k = size_t(std::upper_bound(own.begin(), own.end(), t) - own.begin()) - 1;  // own[k] <= t
    if (own[r.k] != t) r.w = (t - own[r.k]) / (own[r.k + 1] - own[r.k]);
    return r;
}

bool ResampledSource::frameReady(size_t frame) const {
    return frame >= info_.frameCount() || framesReadyAt(b_, info_.frameTimes[frame]);
}

void ResampledSource::requestFrame(size_t frame) {
    if (frame < info_.frameCount()) requestFramesAt(b_, info_.frameTimes[frame]);
}

void ResampledSource::readPlates(size_t frame, size_t field, std::vector<StripState>& out) {
    const Bracket r = bracket(frame);
    b_.readFrame(r.k, out, field);
    if (r.w == 0) return;
    b_.readFrame(r.k + 1, s1_, field);
    for (size_t i = 0; i < out.size(); ++i) out[i] = lerp(out[i], s1_[i], r.w);
}

void ResampledSource::readSelected(size_t frame, size_t field, const std::vector<size_t>& plates,
                                   std::vector<StripState>& out) {
    const Bracket r = bracket(frame);
    b_.readPlateStates(r.k, plates, out, field);
    if (r.w == 0) return;
    b_.readPlateStates(r.k + 1, plates, s1_, field);
    for (size_t i = 0; i < out.size(); ++i) out[i] = lerp(out[i], s1_[i], r.w);
}

void ResampledSource::readBodies(size_t frame, std::vector<BodyPose>& out) {
    const Bracket r = bracket(frame);
    b_.readBodyPoses(r.k, out);
    if (r.w == 0) return;
    std::vector<BodyPose> next;
    b_.readBodyPoses(r.k + 1, next);
    for (size_t i = 0; i < out.size() && i < next.size(); ++i) out[i] = lerp(out[i], next[i], r.w);
}

TimeWindow commonWindow(const ChainInfo& a, const ChainInfo& b, const TimeWindow& window, const std::string& nameA,
                        const std::string& nameB) {
    if (b.frameTimes.empty()) throw InputError(printable(nameB, 80) + ": no frames");
    TimeWindow w{std::max(window.from, b.frameTimes.front()), std::min(window.to, b.frameTimes.back())};
    if (framesInWindow(a, w).empty())
        throw InputError("compare: no frame of " + printable(nameA, 80) + " in " + printable(nameB, 80) + "'s run (" +
                         seconds(b.frameTimes.front()) + " .. " + seconds(b.frameTimes.back()) + " s)" +
                         (std::isinf(window.from) && std::isinf(window.to) ? "" : " and --from/--to"));
    return w;
}

std::vector<double> frameTimesIn(const ChainInfo& info, const TimeWindow& window) {
    std::vector<double> t;
    for (size_t k : framesInWindow(info, window)) t.push_back(info.frameTimes[k]);
    return t;
}

History compareHistories(const History& a, const History& b) {
    if (a.time != b.time || a.columns.size() != b.columns.size())
        throw std::invalid_argument("compareHistories: the two histories have different rows or columns");
    History h;
    h.time = a.time;
    h.frame = a.frame;
    h.probePlate = a.probePlate;
    for (size_t c = 0; c < a.columns.size(); ++c) {
        HistoryColumn ca = a.columns[c], cb = b.columns[c];
        ca.name = "A " + ca.name;
        cb.name = "B " + cb.name;
        h.columns.push_back(ca);
        h.values.push_back(a.values[c]);
        h.columns.push_back(cb);
        h.values.push_back(b.values[c]);
        if (a.columns[c].quantity == "plate") continue;  // a probe's plate index: no difference
        HistoryColumn d = a.columns[c];
        d.name = "A - B " + d.name;
        d.quantity = "diff:" + d.quantity;
        std::vector<double> v(a.time.size());
        for (size_t r = 0; r < v.size(); ++r) v[r] = a.values[c][r] - b.values[c][r];  // NaN stays NaN
        h.columns.push_back(d);
        h.values.push_back(std::move(v));
    }
    return h;
}

LinePlot compareHistoryPlot(const History& h, const std::string& title) {
    LinePlot plot;
    plot.title = title;
    plot.xLabel = "time [s]";
    // The runs' panels, then the differences'.
    std::vector<std::string> order = historyQuantities(h);
    std::stable_partition(order.begin(), order.end(), [](const std::string& q) { return q.rfind("diff:", 0) != 0; });
    for (const std::string& q : order) {
        PlotPanel panel;
        const bool diff = q.rfind("diff:", 0) == 0;
        for (size_t i = 0; i < h.columns.size(); ++i) {
            const HistoryColumn& c = h.columns[i];
            if (c.quantity != q) continue;
            // "A plate 560 stress [MPa]" -> who "A plate 560", what "stress [MPa]".
            const std::string run = diff ? "" : c.name.substr(0, 2);
            const std::string rest = c.name.substr(diff ? 6 : 2);
            const size_t at = c.plate < 0 ? 6 : rest.find(' ', 6) + 1;
            if (panel.yLabel.empty()) panel.yLabel = (diff ? "A - B " : "") + rest.substr(at);
            panel.series.push_back({run + (c.plate < 0 ? "probe" : "plate " + std::to_string(c.plate)), h.time, h.values[i]});
        }
        plot.panels.push_back(std::move(panel));
    }
    return plot;
}

std::string compareHistoryJson(const History& compared, const std::string& nameA, const std::string& nameB) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(historyJson(compared, nameA));
    nlohmann::ordered_json out;
    out["source"] = j["source"];
    out["a"] = printable(nameA);
    out["b"] = printable(nameB);
    for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "source") out[it.key()] = it.value();
    return out.dump(1) + "\n";
}

ChainMap differenceMap(const ChainMap& a, const ChainMap& b) {
    if (a.rows != b.rows || a.columns != b.columns || a.by != b.by || a.time != b.time)
        throw std::invalid_argument("differenceMap: the two maps have different rows or columns");
    ChainMap d = a;
    d.quantity.difference = true;
    for (size_t i = 0; i < d.values.size(); ++i) d.values[i] = a.values[i] - b.values[i];
    return d;
}

namespace {

// Where the header line of RFC 4180 text ends (its line break outside quotes).
size_t headerEnd(const std::string& text) {
    bool quoted = false;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '"') quoted = !quoted;
        else if (text[i] == '\n' && !quoted) return i;
    }
    return text.size();
}

// The cells of one RFC 4180 line, unquoted.
std::vector<std::string> csvHeaderCells(const std::string& line) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') cells.back() += c, ++i;
        else if (c == '"') quoted = !quoted;
        else if (c == ',' && !quoted) cells.emplace_back();
        else cells.back() += c;
    }
    return cells;
}

}  // namespace

std::string differenceMapCsv(const ChainMap& d, const ChainInfo& info) {
    ChainMap plain = d;  // "strain, A - B" has a comma: the columns say "A - B strain" instead
    plain.quantity.difference = false;
    const std::string text = chainMapCsv(plain, info);
    const size_t eol = headerEnd(text);
    const std::vector<std::string> cells = csvHeaderCells(text.substr(0, eol));
    std::string header = csvCell(cells.front());
    for (size_t i = 1; i < cells.size(); ++i) header += "," + csvCell("A - B " + cells[i]);
    return header + text.substr(eol);
}

HeatmapPlot differenceMapPlot(const ChainMap& d, const ChainInfo& info, MapRange range, double fixedMin,
                              double fixedMax) {
    HeatmapPlot p = chainMapPlot(d, info, range, ColorMap::CoolWarm, fixedMin, fixedMax);
    auto centre = [](const double* v, size_t n, double& lo, double& hi) {
        double largest = 0;
        for (size_t i = 0; i < n; ++i)
            if (std::isfinite(v[i])) largest = std::max(largest, std::abs(v[i]));
        if (!(largest > 0)) largest = 1;  // all zero: zero in the middle of the map
        lo = -largest, hi = largest;
    };
    if (range == MapRange::Fixed) return p;
    centre(d.values.data(), d.values.size(), p.min, p.max);
    const AxisTicks t = widenedTicks(p.min, p.max);  // symmetric still, zero the middle tick
    p.min = t.lo, p.max = t.hi;
    for (size_t r = 0; r < p.rowMin.size(); ++r) centre(&d.values[r * d.columns], d.columns, p.rowMin[r], p.rowMax[r]);
    return p;
}

}  // namespace stripview
