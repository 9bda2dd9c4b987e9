#include "analysis/chain_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "chain/results_file.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/ticks.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

glm::dvec3 midpoint(const StripState& s) { return 0.5 * (s.A + s.B); }

glm::dvec3 project(const glm::dvec3& p, const PathFrame& f) {
    return p - glm::dot(p - f.centroid, f.normal) * f.normal;
}

// The signed value of larger magnitude (NaN loses).
double peak(double a, double b) {
    if (std::isnan(a)) return b;
    if (std::isnan(b)) return a;
    return std::abs(b) > std::abs(a) ? b : a;
}

// Empty bins of a row take the nearer filled bin's value (the left one on a tie), round the loop.
void fillHoles(double* row, size_t n) {
    std::vector<size_t> filled;
    for (size_t i = 0; i < n; ++i)
        if (!std::isnan(row[i])) filled.push_back(i);
    if (filled.empty() || filled.size() == n) return;
    std::vector<double> out(row, row + n);
    for (size_t i = 0; i < n; ++i) {
        if (!std::isnan(row[i])) continue;
        size_t best = filled.front(), bestD = n;
        for (size_t f : filled) {
            const size_t d = std::min((i + n - f) % n, (f + n - i) % n);
            if (d < bestD) bestD = d, best = f;
        }
        out[i] = row[best];
    }
    std::copy(out.begin(), out.end(), row);
}

}  // namespace

PathFrame pathFrame(const std::vector<StripState>& frame0) {
    PathFrame f;
    std::vector<glm::dvec3> m;
    for (const StripState& s : frame0)
        if (isDrawable(s)) m.push_back(midpoint(s));
    if (m.empty()) return f;
    for (const glm::dvec3& p : m) f.centroid += p;
    f.centroid /= double(m.size());
    // Newell's normal of the closed polygon: its area vector, whatever the plane.
    glm::dvec3 n(0.0);
    for (size_t i = 0; i < m.size(); ++i) n += glm::cross(m[i] - f.centroid, m[(i + 1) % m.size()] - f.centroid);
    if (glm::length(n) > 0) f.normal = glm::normalize(n);
    size_t right = 0;
    for (size_t i = 1; i < m.size(); ++i)
        if (m[i].x > m[right].x) right = i;
    f.reference = project(m[right], f);
    return f;
}

std::vector<double> pathPositions(const std::vector<StripState>& states, const PathFrame& path, double& loopLength) {
    const size_t n = states.size();
    std::vector<double> pos(n, kNaN);
    std::vector<size_t> valid;
    for (size_t i = 0; i < n; ++i)
        if (isDrawable(states[i])) valid.push_back(i);
    loopLength = 0;
    if (valid.empty()) return pos;
    std::vector<glm::dvec3> p;
    for (size_t i : valid) p.push_back(project(midpoint(states[i]), path));
    const size_t m = p.size();
    std::vector<double> cum(m + 1, 0.0);
    for (size_t j = 0; j < m; ++j) cum[j + 1] = cum[j] + glm::length(p[(j + 1) % m] - p[j]);
    loopLength = cum[m];
    // The point of the loop nearest the reference: over every segment, the closest point.
    double best = INFINITY, origin = 0;
    for (size_t j = 0; j < m; ++j) {
        const glm::dvec3 a = p[j], d = p[(j + 1) % m] - a;
        const double len2 = glm::dot(d, d);
        const double t = len2 > 0 ? std::clamp(glm::dot(path.reference - a, d) / len2, 0.0, 1.0) : 0.0;
        const glm::dvec3 q = a + t * d;
        const double dist = glm::length(path.reference - q);
        if (dist < best) best = dist, origin = cum[j] + t * std::sqrt(len2);
    }
    for (size_t j = 0; j < m; ++j) {
        double s = cum[j] - origin;
        if (loopLength > 0) {
            s = std::fmod(s, loopLength);
            if (s < 0) s += loopLength;
            if (s >= loopLength) s = 0;
        }
        pos[valid[j]] = s;
    }
    return pos;
}

ChainMapReader::ChainMapReader(const ChainInfo& info, const QuantitySpec& quantity, MapAxis by, size_t bins,
                               const TimeWindow& window, size_t maxRows)
    : info_(info), by_(by), bins_(bins) {
    if (quantity.envelope != Envelope::None)
        throw InputError(quantitySpecName(info, quantity) + ": an envelope has one value per plate, not a map over time");
    if (by == MapAxis::Position && (bins < 1 || bins > 100000))
        throw InputError("bins: " + std::to_string(bins) + " out of range (1 .. 100000)");
    if (by == MapAxis::Body && (!info.bodiesHaveField || info.bodyCount() == 0))
        throw InputError(info.bodyCount() == 0 ? "body-field: the run has no bodies" : "body-field: the run's bodies carry no field");
    m_.by = by;
    m_.quantity = quantity;
    m_.columns = by == MapAxis::Plate ? info.plateCount() : by == MapAxis::Body ? info.bodyCount() : bins;
    frames_ = framesInWindow(info, window);
    group_ = maxRows > 0 && frames_.size() > maxRows ? (frames_.size() + maxRows - 1) / maxRows : 1;
    const size_t rows = (frames_.size() + group_ - 1) / group_;
    if (double(rows) * double(m_.columns) > double(kMaxMapCells))
        throw InputError("map: " + std::to_string(rows) + " rows x " + std::to_string(m_.columns) + " columns, more than " +
                         std::to_string(kMaxMapCells) + " cells (fewer --bins, --by position, --from/--to, or a PNG)");
    m_.values.reserve(rows * m_.columns);  // sized once: no doubling leaves half of it unused
    m_.time.reserve(rows);
    m_.frame.reserve(rows);
    row_.resize(m_.columns);
}

void ChainMapReader::setPath(const std::vector<StripState>& frame0, const PathFrame* fixed) {
    path_ = fixed ? *fixed : pathFrame(frame0);
    pathPositions(frame0, path_, m_.loopLength);
    if (path_.loopLength > 0) m_.loopLength = path_.loopLength;
    m_.reference = path_.reference;
    m_.binWidth = m_.loopLength > 0 ? m_.loopLength / double(bins_) : 1;
    havePath_ = true;
}

namespace {

// Starts a row of `m` at frame k when `first` (the first frame of a group of rows taken together).
void startRow(ChainMap& m, size_t k, double time, bool first) {
    if (!first) return;
    m.time.push_back(time);
    m.frame.push_back(k);
    m.values.resize(m.values.size() + m.columns, kNaN);
    ++m.rows;
}

}  // namespace

void ChainMapReader::addBodies(const std::vector<BodyPose>& poses) {
    const size_t k = frames_[next_];
    startRow(m_, k, info_.frameTimes[k], next_ % group_ == 0);
    double* r = &m_.values[(m_.rows - 1) * m_.columns];
    for (size_t i = 0; i < poses.size() && i < m_.columns; ++i)
        if (std::isfinite(poses[i].field)) r[i] = peak(r[i], double(poses[i].field));
    ++next_;
}

void ChainMapReader::add(const std::vector<StripState>& states) {
    const size_t k = frames_[next_];
    startRow(m_, k, info_.frameTimes[k], next_ % group_ == 0);
    std::fill(row_.begin(), row_.end(), kNaN);
    std::vector<double> pos;
    double loop = 0;
    if (by_ == MapAxis::Position) pos = pathPositions(states, path_, loop);
    for (size_t i = 0; i < states.size() && i < info_.plateCount(); ++i) {
        if (!isDrawable(states[i])) continue;
        const double v = plateQuantity(info_, i, states[i], m_.quantity);
        const size_t c = by_ == MapAxis::Plate ? i : std::min(bins_ - 1, size_t(pos[i] / m_.binWidth));
        row_[c] = peak(row_[c], v);
    }
    if (by_ == MapAxis::Position) fillHoles(row_.data(), m_.columns);
    double* r = &m_.values[(m_.rows - 1) * m_.columns];
    for (size_t c = 0; c < m_.columns; ++c) r[c] = peak(r[c], row_[c]);
    ++next_;
}


void ChainMapReader::step(FrameSource& source, size_t frames) {
    if (needsPath()) {
        if (!source.readyOrRequest(0)) return;
        source.readFrame(0, states_, 0);
        setPath(states_);
    }
    for (size_t n = 0; n < frames && !done(); ++n) {
        if (!source.readyOrRequest(nextFrame())) return;
        if (by_ == MapAxis::Body) {
            source.readBodyPoses(nextFrame(), poses_);
            addBodies(poses_);
            continue;
        }
        source.readFrame(nextFrame(), states_, m_.quantity.field);
        add(states_);
    }
}

ChainMap computeChainMap(FrameSource& source, const QuantitySpec& quantity, MapAxis by, size_t bins,
                         const TimeWindow& window, const PassProgress& progress, size_t maxRows,
                         const PathFrame* fixedPath) {
    ChainMapReader r(source.info(), quantity, by, bins, window, maxRows);
    if (r.needsPath()) {
        std::vector<StripState> frame0;
        source.readFrame(0, frame0, 0);
        r.setPath(frame0, fixedPath);
    }
    while (!r.done()) {
        r.step(source, 1);
        if (progress && !progress(r.framesDone(), r.framesTotal())) break;
    }
    return r.take();
}

PathFrame sourcePathFrame(FrameSource& source) {
    std::vector<StripState> states;
    source.readFrame(0, states, 0);
    PathFrame path = pathFrame(states);
    pathPositions(states, path, path.loopLength);
    return path;
}

MapRange effectiveMapRange(MapRange range, const QuantitySpec& q, ColorMap map) {
    if (range != MapRange::Auto) return range;
    return isDiverging(map) && quantitySigned(q) ? MapRange::Symmetric : MapRange::Global;
}

HeatmapPlot chainMapPlot(const ChainMap& m, const ChainInfo& info, MapRange range, ColorMap map, double fixedMin,
                         double fixedMax) {
    // The bodies' field: a plain field (Auto is Global), by body.
    range = m.by == MapAxis::Body && range == MapRange::Auto ? MapRange::Global : effectiveMapRange(range, m.quantity, map);
    const std::string what = m.by == MapAxis::Body ? bodyFieldTitle(info) : quantityTitle(info, m.quantity);
    HeatmapPlot p;
    p.title = what + (m.by == MapAxis::Plate ? ", by plate" : m.by == MapAxis::Body ? ", by body" : ", by position") +
              (range == MapRange::Frame       ? " (range per frame)"
               : range == MapRange::Fixed     ? " (fixed range)"
               : range == MapRange::Symmetric ? " (centred at 0)"
                                              : "");
    p.barLabel = what;
    p.yLabel = "time [s]";
    p.xLabel = m.by == MapAxis::Plate ? "plate" : m.by == MapAxis::Body ? "body" : "position along the chain [m]";
    p.rows = m.rows;
    p.columns = m.columns;
    p.values = m.values;
    p.map = map;
    if (m.by != MapAxis::Position) p.xMin = -0.5, p.xMax = double(m.columns) - 0.5;
    else p.xMin = 0, p.xMax = m.binWidth * double(m.columns);
    if (!m.time.empty()) {
        // Rows are frames: row r covers its time +- half a step to the neighbours.
        const double first = m.time.front(), last = m.time.back();
        const double step = m.rows > 1 ? (last - first) / double(m.rows - 1) : 1;
        p.yMin = first - step / 2;
        p.yMax = last + step / 2;
    }
    auto rangeOf = [](const double* v, size_t n, double& lo, double& hi) {
        lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < n; ++i)
            if (std::isfinite(v[i])) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
        if (!(lo <= hi)) lo = 0, hi = 1;
        if (hi <= lo) hi = lo + (lo == 0 ? 1 : std::abs(lo) * 1e-6);
    };
    switch (range) {
        case MapRange::Global: {  // widened to the colour bar's enclosing round ticks, as legends are
            rangeOf(m.values.data(), m.values.size(), p.min, p.max);
            const AxisTicks t = widenedTicks(p.min, p.max);
            p.min = t.lo, p.max = t.hi;
            break;
        }
        case MapRange::Symmetric: {  // -m..m widened to round ticks: zero the middle one
            rangeOf(m.values.data(), m.values.size(), p.min, p.max);
            const double largest = std::max(std::abs(p.min), std::abs(p.max));
            const AxisTicks t = widenedTicks(-largest, largest);
            p.max = std::max(std::abs(t.lo), std::abs(t.hi));
            p.min = -p.max;
            break;
        }
        case MapRange::Auto:  // resolved above
        case MapRange::Fixed: p.min = fixedMin, p.max = fixedMax; break;
        case MapRange::Frame:
            p.rowMin.resize(m.rows);
            p.rowMax.resize(m.rows);
            for (size_t r = 0; r < m.rows; ++r) rangeOf(&m.values[r * m.columns], m.columns, p.rowMin[r], p.rowMax[r]);
            rangeOf(m.values.data(), m.values.size(), p.min, p.max);
            break;
    }
    return p;
}

std::string chainMapCsv(const ChainMap& m, const ChainInfo& info) {
    const std::string q = m.by == MapAxis::Body ? bodyFieldTitle(info) : quantityTitle(info, m.quantity);
    std::string out = "time [s]";
    for (size_t c = 0; c < m.columns; ++c) {
        const std::string at = m.by == MapAxis::Plate  ? " @ plate " + std::to_string(c)
                               : m.by == MapAxis::Body ? " @ body " + std::to_string(c)
                                                       : " @ s " + formatValue((double(c) + 0.5) * m.binWidth, 9) + " m";
        out += "," + csvCell(q + at);  // RFC 4180: a name may hold a comma
    }
    out += "\n";
    for (size_t r = 0; r < m.rows; ++r) {
        appendExact(out, m.time[r]);
        for (size_t c = 0; c < m.columns; ++c) {
            const double v = m.at(r, c);
            out += ",";
            if (std::isfinite(v)) appendExact(out, v);
        }
        out += "\n";
    }
    return out;
}

}  // namespace stripview
