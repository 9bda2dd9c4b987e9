#include "analysis/history.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string columnName(const std::string& who, const ChainInfo& info, const QuantitySpec& q) {
    return who + " " + quantityTitle(info, q);
}

std::string number(double v) {
    if (!std::isfinite(v)) return "";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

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

History readHistory(FrameSource& source, const HistoryRequest& request, const PassProgress& progress) {
    const ChainInfo& info = source.info();
    for (size_t p : request.plates)
        if (p >= info.plateCount())
            throw InputError("plate " + std::to_string(p) + " out of range (" + std::to_string(info.plateCount()) +
                             " plates, 0 .. " + std::to_string(info.plateCount() - 1) + ")");
    for (const QuantitySpec& q : request.quantities)
        if (q.envelope != Envelope::None)
            throw InputError(quantitySpecName(info, q) + ": an envelope has no time history (use the quantity itself)");
    if (request.quantities.empty()) throw InputError("no quantity asked");
    if (request.plates.empty() && !request.hasProbe) throw InputError("no plate and no probe asked");

    History h;
    for (size_t p : request.plates)
        for (const QuantitySpec& q : request.quantities)
            h.columns.push_back({columnName("plate " + std::to_string(p), info, q), quantitySpecName(info, q),
                                 quantityUnit(info, q), long(p)});
    if (request.hasProbe) {
        h.columns.push_back({"probe plate", "plate", "", -1});
        for (const QuantitySpec& q : request.quantities)
            h.columns.push_back({columnName("probe", info, q), quantitySpecName(info, q), quantityUnit(info, q), -1});
    }
    h.values.resize(h.columns.size());
    std::vector<size_t> fields;
    for (const QuantitySpec& q : request.quantities)
        if (std::find(fields.begin(), fields.end(), q.field) == fields.end()) fields.push_back(q.field);

    const std::vector<size_t> frames = framesInWindow(info, request.window);
    std::vector<StripState> selected, all;
    std::vector<std::vector<StripState>> byField(info.fieldCount());
    for (size_t n = 0; n < frames.size(); ++n) {
        const size_t k = frames[n];
        h.time.push_back(info.frameTimes[k]);
        h.frame.push_back(k);
        if (!request.plates.empty())
            for (size_t f : fields) source.readPlateStates(k, request.plates, byField[f], f);
        size_t col = 0;
        for (size_t j = 0; j < request.plates.size(); ++j)
            for (const QuantitySpec& q : request.quantities) {
                const StripState& s = byField[q.field][j];
                h.values[col++].push_back(isDrawable(s) ? plateQuantity(info, request.plates[j], s, q) : kNaN);
            }
        if (request.hasProbe) {
            source.readFrame(k, all, 0);
            const long p = nearestPlate(all, request.probe);
            h.probePlate.push_back(p);
            h.values[col++].push_back(p < 0 ? kNaN : double(p));
            for (const QuantitySpec& q : request.quantities) {
                double v = kNaN;
                if (p >= 0) {
                    const StripState s = q.field == 0 ? all[size_t(p)] : source.readPlate(k, size_t(p), q.field);
                    if (isDrawable(s)) v = plateQuantity(info, size_t(p), s, q);
                }
                h.values[col++].push_back(v);
            }
        }
        if (progress && !progress(n + 1, frames.size())) break;
    }
    return h;
}

std::string historyCsv(const History& h) {
    std::string out = "time [s]";
    for (const HistoryColumn& c : h.columns) out += "," + c.name;
    out += "\n";
    for (size_t r = 0; r < h.time.size(); ++r) {
        out += number(h.time[r]);
        for (const std::vector<double>& v : h.values) out += "," + number(v[r]);
        out += "\n";
    }
    return out;
}

std::string historyJson(const History& h, const std::string& source) {
    using json = nlohmann::ordered_json;
    json j;
    j["source"] = printable(source);
    json columns = json::array();
    for (const HistoryColumn& c : h.columns)
        columns.push_back({{"name", printable(c.name)}, {"quantity", printable(c.quantity)}, {"unit", printable(c.unit)},
                           {"plate", c.plate < 0 ? json() : json(c.plate)}});
    j["columns"] = columns;
    j["time"] = h.time;
    j["frame"] = h.frame;
    json values = json::array();
    for (const std::vector<double>& v : h.values) {
        json col = json::array();
        for (double x : v) col.push_back(std::isfinite(x) ? json(x) : json());
        values.push_back(col);
    }
    j["values"] = values;
    return j.dump(1) + "\n";
}

LinePlot historyPlot(const History& h, const std::string& title) {
    LinePlot plot;
    plot.title = title;
    plot.xLabel = "time [s]";
    // One panel per quantity, in the order the columns first name them.
    std::vector<std::string> order;
    for (const HistoryColumn& c : h.columns)
        if (c.quantity != "plate" && std::find(order.begin(), order.end(), c.quantity) == order.end())
            order.push_back(c.quantity);
    for (const std::string& q : order) {
        PlotPanel panel;
        for (size_t i = 0; i < h.columns.size(); ++i) {
            const HistoryColumn& c = h.columns[i];
            if (c.quantity != q) continue;
            if (panel.yLabel.empty()) {
                // "plate 560 stress [MPa]" -> "stress [MPa]": the part after the plate's name.
                const size_t at = c.plate < 0 ? 6 : c.name.find(' ', 6) + 1;
                panel.yLabel = c.name.substr(at);
            }
            panel.series.push_back({c.plate < 0 ? "probe" : "plate " + std::to_string(c.plate), h.time, h.values[i]});
        }
        plot.panels.push_back(std::move(panel));
    }
    return plot;
}

}  // namespace stripview
