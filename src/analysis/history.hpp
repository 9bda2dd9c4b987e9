// Time histories: per frame the quantities of chosen plates, and of a probe fixed in space
// (at each frame the plate whose chord midpoint (A + B) / 2 is nearest a point), as a table
// with CSV and JSON forms and a plot (analysis/plot.hpp).
//
// How to use:
//   HistoryRequest q;
//   q.plates = {560, 561};
//   q.quantities = {parseQuantitySpec(info, "strain"), parseQuantitySpec(info, "field:stress")};
//   q.probe = glm::dvec3(0.1, 0.05, 0);  q.hasProbe = true;     // optional
//   History h = readHistory(source, q);       // throws InputError for a plate out of range
//   std::string csv = historyCsv(h);          // time, then one column per plate x quantity
//   writePng(plotImage(historyPlot(h), 900, 600), "h.png");
//
// A streamed source (frames that arrive later: FrameSource::frameReady) reads it step by step:
//   HistoryReader r(source.info(), q);         // InputError as readHistory
//   while (!r.done()) r.step(source, 16);      // stops at a frame not ready; call again later
//   const History& h = r.history();
//
// Only the asked plates are read per frame (FrameSource::readPlateStates: a results file reads
// their records alone); a probe needs every plate's midpoint, so with one the frame's
// kinematics are read whole (field 0's read), and the probe plate's other fields by plate.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "analysis/envelope.hpp"
#include "analysis/plot.hpp"
#include "chain/chain.hpp"
#include "chain/quantity_spec.hpp"

namespace stripview {

struct HistoryRequest {
    std::vector<size_t> plates;
    std::vector<QuantitySpec> quantities;  // instantaneous (an envelope is refused)
    bool hasProbe = false;
    glm::dvec3 probe{0.0};
    // The bodies' field (ChainInfo::bodiesHaveField) of these bodies: a column each, after
    // the plates' and the probe's ("body 3 contact force [N]", quantity "body_field").
    std::vector<size_t> bodies;
    TimeWindow window;
};

struct HistoryColumn {
    std::string name;      // "plate 560 stress [MPa]", "probe plate", "probe strain"
    std::string quantity;  // quantitySpecName: "field:stress", "strain"; "plate" for the probe's index
    std::string unit;
    long plate = -1;       // -1: the probe's (or a body's)
    long body = -1;        // a body's field column: the body
};

struct History {
    std::vector<double> time;
    std::vector<size_t> frame;
    std::vector<HistoryColumn> columns;
    std::vector<std::vector<double>> values;  // per column, per row (NaN: the plate not drawable then)
    std::vector<long> probePlate;             // per row (-1: no drawable plate), with a probe
};

// Every row is kept until the end: frames x columns values at most this many (8 B each,
// 400 MB, as a map's cells; each row's time and frame are 16 B more).
constexpr size_t kMaxHistoryValues = 50000000;

// Throws InputError naming the plate ("plate 5000 out of range (1000 plates)"), the body
// ("body 5000 out of range (2002 bodies, 0 .. 2001)", "bodies: the run's bodies carry no field"), the
// quantity ("max:strain: an envelope has no time history"), or rows past kMaxHistoryValues.
History readHistory(FrameSource& source, const HistoryRequest& request, const PassProgress& progress = {});

// readHistory frame by frame: step() reads up to `frames` more frames, and stops early at a
// frame that is not ready (asking for it: FrameSource::requestFrame); a frame whose read
// throws adds no row (it is read again from its start by the next step).
class HistoryReader {
public:
    HistoryReader(const ChainInfo& info, HistoryRequest request);  // throws InputError as readHistory
    void step(FrameSource& source, size_t frames);
    bool done() const { return next_ >= frames_.size(); }
    size_t framesDone() const { return next_; }
    size_t framesTotal() const { return frames_.size(); }
    const History& history() const { return h_; }
    History take() { return std::move(h_); }  // when done: the rows without a copy

private:
    const ChainInfo& info_;
    HistoryRequest q_;
    std::vector<size_t> frames_, fields_;
    size_t next_ = 0;
    History h_;
    std::vector<std::vector<StripState>> byField_;
    std::vector<StripState> all_;
    std::vector<BodyPose> poses_;
};

// The nearest drawable plate's index to `point` among `states` (chord midpoints), -1 if none;
// ties go to the lower index.
long nearestPlate(const std::vector<StripState>& states, const glm::dvec3& point);

// "time [s]" then the columns' names; numbers exactly (exactNumber; NaN: empty).
std::string historyCsv(const History& h);
// {"columns": [{"name", "quantity", "unit", "plate"}...], "time": [...], "frame": [...],
//  (a body's column has "body" too, its "plate" null)
//  "values": [[column 0 per row], ...]} (NaN: null).
std::string historyJson(const History& h, const std::string& source);
// One panel per quantity, one curve per plate (the probe's as "probe", a body's "body 3").
LinePlot historyPlot(const History& h, const std::string& title);
// The quantities of the columns (not "plate"), in the order the columns first name them:
// one plot panel each.
std::vector<std::string> historyQuantities(const History& h);

}  // namespace stripview
