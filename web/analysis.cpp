// The analysis panel's C functions (web/plots.js, web/chain-map.js call them through ccall):
// the picked plates' time histories and the chain map, computed by viewer/analysis_jobs.hpp
// (the code of `stripview history` and `stripview map`) a slice per call, so the page keeps
// drawing and a streamed file's bytes arrive in between. While the viewer compares two runs
// (Viewer::compareSource), the histories are A, B and A - B and the map is A - B, as
// `stripview history/map A --compare B` compute them.
//
// Strings returned live until the next call of this file that returns one.
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <emscripten.h>
#include <nlohmann/json.hpp>

#include "io/json_input.hpp"
#include "image/colormap.hpp"
#include "viewer/analysis_jobs.hpp"
#include "viewer/viewer.hpp"

stripview::Viewer* webViewer();  // web/main.cpp

namespace {

constexpr double kSliceMs = 8;  // per step: the page's frame goes on

struct Analysis {
    std::unique_ptr<stripview::HistoryJob> history;
    std::unique_ptr<stripview::ChainMapJob> map;
    // The viewer's sources they read (Viewer::opens, Viewer::compares): either changed, stale.
    size_t historyOpens = 0, mapOpens = 0, historyCompares = 0, mapCompares = 0;
    std::string text, message;
    stripview::Image image;
};

Analysis& analysis() {
    static Analysis a;
    return a;
}

const char* keep(std::string s) {
    analysis().text = std::move(s);
    return analysis().text.c_str();
}

std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> out;
    size_t at = 0;
    while (at <= list.size()) {
        const size_t end = std::min(list.find(',', at), list.size());
        if (end > at) out.push_back(list.substr(at, end - at));
        at = end + 1;
    }
    return out;
}

// -1: failed (sv_analysis_message), 0: more to read, 1: complete; a job of an earlier source fails.
template <class Job>
int step(std::unique_ptr<Job>& job, size_t opens, size_t compares) {
    stripview::Viewer* v = webViewer();
    if (!job || !v || v->opens() != opens || v->compares() != compares) {
        job.reset();
        analysis().message = "no analysis running for the open results";
        return -1;
    }
    try {
        return job->step(kSliceMs) ? 1 : 0;
    } catch (const std::exception& e) {
        analysis().message = e.what();
        job.reset();
        return -1;
    }
}

}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE const char* sv_analysis_message() { return analysis().message.c_str(); }

// The instantaneous quantities of the open chain: [{"value": "strain", "label": "strain"}, ...].
EMSCRIPTEN_KEEPALIVE const char* sv_quantities() {
    nlohmann::json j = nlohmann::json::array();
    if (stripview::Viewer* v = webViewer(); v && v->hasSource())
        for (const auto& [name, title] : stripview::quantityChoices(v->info())) j.push_back({{"value", name}, {"label", title}});
    return keep(j.dump());
}

// Starts the histories of `plates` ("12,560") in `quantities` ("strain,field:stress");
// 0, or 1 with sv_analysis_message() (a plate out of range, an unknown quantity).
// `bodies`: the bodies whose field is shown too (a picked pin's: `history --body-field --bodies`).
EMSCRIPTEN_KEEPALIVE int sv_history_start(const char* plates, const char* quantities, const char* bodies) {
    Analysis& a = analysis();
    a.history.reset();
    stripview::Viewer* v = webViewer();
    try {
        if (!v || !v->hasSource()) throw stripview::InputError("no results open");
        const auto indices = [](const char* text) {
            std::vector<size_t> list;
            for (const std::string& p : split(text)) list.push_back(size_t(std::strtoull(p.c_str(), nullptr, 10)));
            return list;
        };
        // Plates alone: the quantities are theirs (a body's field needs none).
        const std::vector<size_t> list = indices(plates);
        a.history = std::make_unique<stripview::HistoryJob>(v->frameSource(), list,
                                                            list.empty() ? std::vector<std::string>{"strain"} : split(quantities),
                                                            v->compareSource(), indices(bodies));
        a.historyOpens = v->opens();
        a.historyCompares = v->compares();
        return 0;
    } catch (const std::exception& e) {
        a.message = e.what();
        return 1;
    }
}

EMSCRIPTEN_KEEPALIVE int sv_history_step() { return step(analysis().history, analysis().historyOpens, analysis().historyCompares); }
EMSCRIPTEN_KEEPALIVE double sv_history_progress() {
    const auto& h = analysis().history;
    return h && h->framesTotal() ? double(h->framesDone()) / double(h->framesTotal()) : 0;
}
// historyJson / historyCsv of the history (what `stripview history -o h.json / h.csv` writes).
EMSCRIPTEN_KEEPALIVE const char* sv_history_json() {
    const auto& h = analysis().history;
    return keep(h ? h->json(webViewer()->status().source) : "");
}
EMSCRIPTEN_KEEPALIVE const char* sv_history_csv() {
    const auto& h = analysis().history;
    return keep(h ? h->csv() : "");
}

// Starts the chain map of `quantity` by "plate" or "position" (bins columns), at most maxRows rows.
EMSCRIPTEN_KEEPALIVE int sv_map_start(const char* quantity, const char* by, int bins, int maxRows) {
    Analysis& a = analysis();
    a.map.reset();
    stripview::Viewer* v = webViewer();
    try {
        if (!v || !v->hasSource()) throw stripview::InputError("no results open");
        const std::string axis = by;
        if (axis != "plate" && axis != "position") throw stripview::InputError("by: plate or position, not '" + axis + "'");
        a.map = std::make_unique<stripview::ChainMapJob>(v->frameSource(), quantity,
                                                         axis == "plate" ? stripview::MapAxis::Plate : stripview::MapAxis::Position,
                                                         size_t(std::max(1, bins)), size_t(std::max(0, maxRows)),
                                                         v->compareSource());
        a.mapOpens = v->opens();
        a.mapCompares = v->compares();
        return 0;
    } catch (const std::exception& e) {
        a.message = e.what();
        return 1;
    }
}

EMSCRIPTEN_KEEPALIVE int sv_map_step() { return step(analysis().map, analysis().mapOpens, analysis().mapCompares); }
EMSCRIPTEN_KEEPALIVE double sv_map_progress() {
    const auto& m = analysis().map;
    return m && m->framesTotal() ? double(m->framesDone()) / double(m->framesTotal()) : 0;
}

// What the page needs to draw and read the map: its rows' times and frames, the cells' area
// in a width x height picture, the colour range, the axis, and the worst plate.
EMSCRIPTEN_KEEPALIVE const char* sv_map_info(int width, int height) {
    const auto& job = analysis().map;
    if (!job) return keep("null");
    const stripview::ChainMap& m = job->map();
    const stripview::HeatmapPlot p = job->plot(stripview::ColorMap::Viridis);
    const stripview::PlotArea area = job->area(width, height);
    const stripview::WorstPlate w = job->worst();
    nlohmann::json j = {{"rows", m.rows}, {"columns", m.columns}, {"time", m.time}, {"frame", m.frame},
                        {"by", m.by == stripview::MapAxis::Plate ? "plate" : "position"}, {"binWidth", m.binWidth},
                        {"title", p.title}, {"min", p.min}, {"max", p.max}, {"done", job->done()},
                        {"area", {{"x0", area.x0}, {"y0", area.y0}, {"x1", area.x1}, {"y1", area.y1}}},
                        {"unit", stripview::quantityUnit(webViewer()->info(), m.quantity)}};
    j["worst"] = w.found ? nlohmann::json{{"plate", w.plate}, {"frame", w.frame}, {"time", w.time}, {"value", w.value}}
                         : nlohmann::json(nullptr);
    return keep(j.dump());
}

// A cell's value (NaN: no plate there then, or no map).
EMSCRIPTEN_KEEPALIVE double sv_map_value(int row, int column) {
    const auto& job = analysis().map;
    if (!job) return NAN;
    const stripview::ChainMap& m = job->map();
    if (row < 0 || column < 0 || size_t(row) >= m.rows || size_t(column) >= m.columns) return NAN;
    return m.at(size_t(row), size_t(column));
}

// The map as `stripview map` draws it (axes, legend), width x height top-down RGBA; its
// address (0: sv_analysis_message()).
EMSCRIPTEN_KEEPALIVE const uint8_t* sv_map_image(int width, int height, const char* colors) {
    Analysis& a = analysis();
    try {
        if (!a.map) throw stripview::InputError("no chain map");
        a.image = a.map->image(width, height, stripview::parseColorMap(colors));
        return a.image.rgba.data();
    } catch (const std::exception& e) {
        a.message = e.what();
        return nullptr;
    }
}

}  // extern "C"
