#include "analysis/history.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include <nlohmann/json.hpp>

#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();  // a cell without a number

std::string columnName(const std::string& who, const ChainInfo& info, const QuantitySpec& q) {
    return who + " " + quantityTitle(info, q);
}

std::string number(double v) { return std::isfinite(v) ? exactNumber(v) : ""; }

}  // namespace

long nearestPlate(const std::vector<StripState>& states, const glm::dvec3& point) {
    long best = -1;
    double bestD = INFINITY;
    for (size_t i = 0; i < states.size(); ++i) {
        if (!isDrawable(states[i])) continue;
        const glm::dvec3 d = 0.5 * (states[i].A + states[i].B) - point;
        const double d2 = glm::dot(d, d);
        if (d2 < bestD) bestD = d2, best = long(i);
    }
    return best;
}

HistoryReader::HistoryReader(const ChainInfo& info, HistoryRequest request) : info_(info), q_(std::move(request)) {
    for (size_t p : q_.plates)
        if (p >= info.plateCount())
            throw InputError("plate " + std::to_string(p) + " out of range (" + std::to_string(info.plateCount()) +
                             " plates, 0 .. " + std::to_string(info.plateCount() - 1) + ")");
    for (const QuantitySpec& q : q_.quantities)
        if (q.envelope != Envelope::None)
            throw InputError(quantitySpecName(info, q) + ": an envelope has no time history (use the quantity itself)");
    for (size_t b : q_.bodies)
        if (b >= info.bodyCount())
            throw InputError("body " + std::to_string(b) + " out of range (" + std::to_string(info.bodyCount()) +
                             " bodies" + (info.bodyCount() ? ", 0 .. " + std::to_string(info.bodyCount() - 1) : "") + ")");
    if (!q_.bodies.empty() && !info.bodiesHaveField)
        throw InputError("bodies: the run's bodies carry no field (info: \"bodies ..., no field\")");
    if (q_.quantities.empty() && (!q_.plates.empty() || q_.hasProbe)) throw InputError("no quantity asked");
    if (q_.plates.empty() && !q_.hasProbe && q_.bodies.empty()) throw InputError("no plate, no probe and no body asked");

    for (size_t p : q_.plates)
        for (const QuantitySpec& q : q_.quantities)
            h_.columns.push_back({columnName("plate " + std::to_string(p), info, q), quantitySpecName(info, q),
                                  quantityUnit(info, q), long(p)});
    if (q_.hasProbe) {
        h_.columns.push_back({"probe plate", "plate", "", -1});
        for (const QuantitySpec& q : q_.quantities)
            h_.columns.push_back({columnName("probe", info, q), quantitySpecName(info, q), quantityUnit(info, q), -1});
    }
    for (size_t b : q_.bodies)
        h_.columns.push_back({"body " + std::to_string(b) + " " + bodyFieldTitle(info), "body_field",
                              printable(info.bodyField.unit), -1, long(b)});
    h_.values.resize(h_.columns.size());
    for (const QuantitySpec& q : q_.quantities)
        if (std::find(fields_.begin(), fields_.end(), q.field) == fields_.end()) fields_.push_back(q.field);
    frames_ = framesInWindow(info, q_.window);
    // Every row is kept (written at the end): refused past the bound, and each vector sized
    // once, so that no doubling leaves half of it unused.
    const size_t rows = frames_.size();
    if (double(rows) * double(h_.columns.size()) > double(kMaxHistoryValues))
        throw InputError("history: " + std::to_string(rows) + " frames x " + std::to_string(h_.columns.size()) +
                         " columns, more than " + std::to_string(kMaxHistoryValues) +
                         " values (fewer plates or quantities, or --from/--to)");
    h_.time.reserve(rows);
    h_.frame.reserve(rows);
    for (std::vector<double>& v : h_.values) v.reserve(rows);
    if (q_.hasProbe) h_.probePlate.reserve(rows);
    byField_.resize(info.fieldCount());
}

void HistoryReader::step(FrameSource& source, size_t frames) {
    for (size_t stop = std::min(frames_.size(), next_ + frames); next_ < stop; ++next_) {
        const size_t k = frames_[next_];
        if (!source.readyOrRequest(k)) return;  // streamed: the next step reads it once it arrived
        // Every read first, then the row: a read that throws leaves the history as it was.
        std::vector<double> row;
        row.reserve(h_.columns.size());
        if (!q_.plates.empty())
            for (size_t f : fields_) source.readPlateStates(k, q_.plates, byField_[f], f);
        for (size_t j = 0; j < q_.plates.size(); ++j)
            for (const QuantitySpec& q : q_.quantities) {
                const StripState& s = byField_[q.field][j];
                row.push_back(isDrawable(s) ? plateQuantity(info_, q_.plates[j], s, q) : kNoValue);
            }
        long probe = -1;
        if (q_.hasProbe) {
            source.readFrame(k, all_, 0);
            probe = nearestPlate(all_, q_.probe);
            row.push_back(probe < 0 ? kNoValue : double(probe));
            for (const QuantitySpec& q : q_.quantities) {
                double v = kNoValue;
                if (probe >= 0) {
                    const StripState s = q.field == 0 ? all_[size_t(probe)] : source.readPlate(k, size_t(probe), q.field);
                    if (isDrawable(s)) v = plateQuantity(info_, size_t(probe), s, q);
                }
                row.push_back(v);
            }
        }
        if (!q_.bodies.empty()) {
            source.readBodyPoses(k, poses_);
            for (size_t b : q_.bodies) row.push_back(b < poses_.size() ? double(poses_[b].field) : std::numeric_limits<double>::quiet_NaN());
        }
        h_.time.push_back(info_.frameTimes[k]);
        h_.frame.push_back(k);
        for (size_t c = 0; c < row.size(); ++c) h_.values[c].push_back(row[c]);
        if (q_.hasProbe) h_.probePlate.push_back(probe);
    }
}

History readHistory(FrameSource& source, const HistoryRequest& request, const PassProgress& progress) {
    HistoryReader r(source.info(), request);
    while (!r.done()) {
        r.step(source, 1);
        if (progress && !progress(r.framesDone(), r.framesTotal())) break;
    }
    return r.take();
}

std::string historyCsv(const History& h) {
    std::string out = "time [s]";
    for (const HistoryColumn& c : h.columns) out += "," + csvCell(c.name);  // RFC 4180
    out += "\n";
    for (size_t r = 0; r < h.time.size(); ++r) {
        out += number(h.time[r]);
        for (const std::vector<double>& v : h.values) out += "," + number(v[r]);
        out += "\n";
    }
    return out;
}

namespace {

// `v` as nlohmann's dump(1) writes an array at `depth`: an item a line, one space deeper.
template <class T, class Item>
void appendArray(std::string& out, const std::vector<T>& v, size_t depth, const Item& item) {
    if (v.empty()) {
        out += "[]";
        return;
    }
    const std::string in(depth + 1, ' ');
    out += "[\n";
    for (size_t i = 0; i < v.size(); ++i) {
        out += in;
        item(out, v[i]);
        out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += std::string(depth, ' ') + "]";
}

void appendNumber(std::string& out, double x) { out += std::isfinite(x) ? nlohmann::json(x).dump() : "null"; }

}  // namespace

std::string historyJson(const History& h, const std::string& source) {
    // The head as a document, the rows written straight (a document of them is 16 B a value
    // more, and 2^24 frames are 2^24 rows); the bytes are dump(1)'s of the whole.
    using json = nlohmann::ordered_json;
    json j;
    j["source"] = printable(source);
    json columns = json::array();
    for (const HistoryColumn& c : h.columns) {
        columns.push_back({{"name", printable(c.name)}, {"quantity", printable(c.quantity)}, {"unit", printable(c.unit)},
                           {"plate", c.plate < 0 ? json() : json(c.plate)}});
        if (c.body >= 0) columns.back()["body"] = c.body;
    }
    j["columns"] = columns;
    std::string out = j.dump(1);
    out.resize(out.size() - 2);  // "\n}"
    out += ",\n \"time\": ";
    appendArray(out, h.time, 1, appendNumber);
    out += ",\n \"frame\": ";
    appendArray(out, h.frame, 1, [](std::string& o, size_t k) { o += std::to_string(k); });
    out += ",\n \"values\": ";
    appendArray(out, h.values, 1, [](std::string& o, const std::vector<double>& v) { appendArray(o, v, 2, appendNumber); });
    out += "\n}\n";
    return out;
}

std::vector<std::string> historyQuantities(const History& h) {
    std::vector<std::string> order;
    for (const HistoryColumn& c : h.columns)
        if (c.quantity != "plate" && std::find(order.begin(), order.end(), c.quantity) == order.end())
            order.push_back(c.quantity);
    return order;
}

LinePlot historyPlot(const History& h, const std::string& title) {
    LinePlot plot;
    plot.title = title;
    plot.xLabel = "time [s]";
    const std::vector<std::string> order = historyQuantities(h);  // a panel each
    for (const std::string& q : order) {
        PlotPanel panel;
        for (size_t i = 0; i < h.columns.size(); ++i) {
            const HistoryColumn& c = h.columns[i];
            if (c.quantity != q) continue;
            if (panel.yLabel.empty()) {
                // "plate 560 stress [MPa]" -> "stress [MPa]": the part after the plate's (body's) name.
                const size_t name = c.name.find(' ') + 1;  // "probe ", or "plate 560 " and "body 3 "
                const size_t at = c.plate < 0 && c.body < 0 ? name : c.name.find(' ', name) + 1;
                panel.yLabel = c.name.substr(at);
            }
            const std::string who = c.body >= 0    ? "body " + std::to_string(c.body)
                                    : c.plate < 0 ? "probe"
                                                  : "plate " + std::to_string(c.plate);
            panel.series.push_back({who, h.time, h.values[i]});
        }
        plot.panels.push_back(std::move(panel));
    }
    return plot;
}

}  // namespace stripview
