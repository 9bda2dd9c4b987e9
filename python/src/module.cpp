// The Python package's C++ half (stripview._stripview): the libraries' results files,
// analysis passes and still pictures over numpy arrays. python/stripview/__init__.py checks
// the arguments' shapes and types first and documents the API; this file converts.
//
// Array layouts (docs/python.md):
//   kinematics (frames, plates, 10): A.x A.y A.z B.x B.y B.z phi0 phi1 du0 du1 (core/strip.hpp)
//   a field    (frames, plates, 4):  f0 g0 f1 g1 (g: derivatives per unit p)
//   body poses (bodies, 8):          position x y z, orientation w x y z, field
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "analysis/chain_map.hpp"
#include "analysis/envelope.hpp"
#include "analysis/history.hpp"
#include "analysis/study.hpp"
#include "chain/csv_results.hpp"
#include "chain/memory_source.hpp"
#include "chain/plausibility.hpp"
#include "chain/quantity_spec.hpp"
#include "chain/results_appender.hpp"
#include "chain/results_file.hpp"
#include "image/image.hpp"
#include "io/json_input.hpp"
#include "io/output_file.hpp"
#include "viewer/chain_view.hpp"
#include "viewer/compare.hpp"
#include "viewer/settings.hpp"
#include "viewer/still.hpp"

namespace py = pybind11;
using namespace stripview;

namespace stripview_python {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr size_t kKinematics = 10, kFieldNumbers = 4, kPoseNumbers = 8;

// --- writing ----------------------------------------------------------------------------

PlateType plateTypeOf(const py::dict& d) {
    PlateType t;
    const auto number = [&](const char* key, double& into) {
        if (d.contains(key)) into = d[key].cast<double>();
    };
    if (d.contains("name")) t.name = d["name"].cast<std::string>();
    number("pitch", t.pitch);
    number("length", t.length);
    number("height", t.height);
    number("thickness", t.thickness);
    number("window_length", t.windowLength);
    number("window_height", t.windowHeight);
    return t;
}

py::dict plateTypeDict(const PlateType& t) {
    py::dict d;
    d["name"] = t.name;
    d["pitch"] = t.pitch;
    d["length"] = t.length;
    d["height"] = t.height;
    d["thickness"] = t.thickness;
    d["window_length"] = t.windowLength;
    d["window_height"] = t.windowHeight;
    return d;
}

BodyType bodyTypeOf(const py::dict& d) {
    BodyType t;
    const auto number = [&](const char* key, double& into) {
        if (d.contains(key)) into = d[key].cast<double>();
    };
    if (d.contains("name")) t.name = d["name"].cast<std::string>();
    const std::string kind = d["kind"].cast<std::string>();
    t.kind = kind == "pin" ? BodyKind::Pin : kind == "sheave" ? BodyKind::Sheave : BodyKind::Mesh;
    if (t.kind == BodyKind::Pin) {
        const Doubles o = d["outline"].cast<Doubles>();
        for (py::ssize_t i = 0; i < o.shape(0); ++i) t.outline.emplace_back(o.at(i, 0), o.at(i, 1));
        number("length", t.length);
    } else if (t.kind == BodyKind::Sheave) {
        number("cone_half_angle", t.coneHalfAngle);
        number("inner_radius", t.innerRadius);
        number("outer_radius", t.outerRadius);
        number("hub_radius", t.hubRadius);
        number("hub_length", t.hubLength);
    } else {
        const Doubles v = d["vertices"].cast<Doubles>();
        for (py::ssize_t i = 0; i < v.shape(0); ++i) t.vertices.emplace_back(v.at(i, 0), v.at(i, 1), v.at(i, 2));
        t.triangles = d["triangles"].cast<py::array_t<uint32_t, py::array::c_style | py::array::forcecast>>()
                          .cast<std::vector<uint32_t>>();
    }
    return t;
}

py::dict bodyTypeDict(const BodyType& t) {
    py::dict d;
    d["name"] = t.name;
    d["kind"] = bodyKindName(t.kind);
    if (t.kind == BodyKind::Pin) {
        py::array_t<double> o({t.outline.size(), size_t(2)});
        for (size_t i = 0; i < t.outline.size(); ++i) o.mutable_at(i, 0) = t.outline[i].x, o.mutable_at(i, 1) = t.outline[i].y;
        d["outline"] = o;
        d["length"] = t.length;
    } else if (t.kind == BodyKind::Sheave) {
        d["cone_half_angle"] = t.coneHalfAngle;
        d["inner_radius"] = t.innerRadius;
        d["outer_radius"] = t.outerRadius;
        d["hub_radius"] = t.hubRadius;
        d["hub_length"] = t.hubLength;
    } else {
        py::array_t<double> v({t.vertices.size(), size_t(3)});
        for (size_t i = 0; i < t.vertices.size(); ++i)
            for (int c = 0; c < 3; ++c) v.mutable_at(i, c) = t.vertices[i][c];
        d["vertices"] = v;
        d["triangles"] = py::array_t<uint32_t>({t.triangles.size() / 3, size_t(3)}, t.triangles.data());
    }
    return d;
}

// A plate's kinematics in the array layout above, and back (with a field's four numbers).
std::array<double, kKinematics> kinematicsOf(const StripState& p) {
    return {p.A.x, p.A.y, p.A.z, p.B.x, p.B.y, p.B.z, p.phi0, p.phi1, p.du0, p.du1};
}

StripState stateOf(const double* k, const double* f) {
    StripState s;
    s.A = {k[0], k[1], k[2]};
    s.B = {k[3], k[4], k[5]};
    s.phi0 = k[6], s.phi1 = k[7], s.du0 = k[8], s.du1 = k[9];
    s.f0 = f[0], s.g0 = f[1], s.f1 = f[2], s.g1 = f[3];
    return s;
}

std::vector<RunParameter> parametersOf(const py::list& parameters) {
    std::vector<RunParameter> out;
    for (const py::handle& p : parameters) {
        const py::tuple t = p.cast<py::tuple>();
        out.push_back({t[0].cast<std::string>(), t[1].cast<double>(), t[2].cast<std::string>()});
    }
    return out;
}

// The chain without its frames. `fields`: (name, unit, ...) each, at least one. `bodies`:
// None, or {"types": [dict], "type": [B] ints, "field": None or (name, unit, ...)}.
// `parameters`: (name, value, unit) each. Shapes and types checked by the caller.
ChainInfo headerOf(const py::list& types, const std::vector<uint32_t>& plateType, const py::list& fields,
                   const py::object& bodies, const py::list& parameters) {
    ChainInfo info;
    for (const py::handle& t : types) info.types.push_back(plateTypeOf(t.cast<py::dict>()));
    info.plateType = plateType;
    info.fields.clear();
    for (const py::handle& f : fields) {
        const py::tuple t = f.cast<py::tuple>();
        info.fields.push_back({t[0].cast<std::string>(), t[1].cast<std::string>()});
    }
    if (!bodies.is_none()) {
        const py::dict b = bodies.cast<py::dict>();
        for (const py::handle& t : b["types"].cast<py::list>()) info.bodyTypes.push_back(bodyTypeOf(t.cast<py::dict>()));
        info.bodyType = b["type"].cast<std::vector<uint32_t>>();
        if (!b["field"].is_none()) {
            const py::tuple f = b["field"].cast<py::tuple>();
            info.bodiesHaveField = true;
            info.bodyField = {f[0].cast<std::string>(), f[1].cast<std::string>()};
        }
    }
    info.parameters = parametersOf(parameters);
    return info;
}

// `count` body poses from (count, 7) rows x y z w qx qy qz, with the field's values or 0.
std::vector<BodyPose> posesOf(const double* rows, const double* field, size_t count) {
    std::vector<BodyPose> poses(count);
    for (size_t i = 0; i < count; ++i) {
        const double* v = rows + i * 7;
        poses[i].position = {v[0], v[1], v[2]};
        poses[i].orientation = glm::dquat(v[3], v[4], v[5], v[6]);
        poses[i].field = field ? field[i] : 0;
    }
    return poses;
}

// `count` plates' states from (count, 10) kinematics and field 0's (count, 4), and the other
// fields' (f0, g0, f1, g1) appended to `more` plate after plate, field after field.
void statesOf(const double* kinematics, const std::vector<const double*>& fields, size_t count,
              std::vector<StripState>& states, std::vector<glm::dvec4>& more) {
    for (size_t i = 0; i < count; ++i) {
        states.push_back(stateOf(kinematics + i * kKinematics, fields[0] + i * kFieldNumbers));
        for (size_t f = 1; f < fields.size(); ++f) {
            const double* v = fields[f] + i * kFieldNumbers;
            more.emplace_back(v[0], v[1], v[2], v[3]);
        }
    }
}

// The frames of stripview.write's arrays as a FrameSource, read in place: a frame's states are
// made when the writer asks for them, so writing a run never holds a second copy of it (the
// copy of every state first cost more than the writing; BENCHMARKS.md, "The Python package").
// The arrays are held, and only read (no reference counting) while the GIL is released.
class ArraySource final : public FrameSource {
public:
    ArraySource(ChainInfo info, Doubles kinematics, std::vector<Doubles> fields, std::vector<BodyPose> poses)
        : info_(std::move(info)), kinematics_(std::move(kinematics)), fields_(std::move(fields)), poses_(std::move(poses)) {
        kin_ = kinematics_.data();
        for (const Doubles& f : fields_) field_.push_back(f.data());
    }
    const ChainInfo& info() const override { return info_; }

protected:
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override {
        check(frame, field);
        const size_t plates = info_.plateCount();
        out.resize(plates);
        const double* k = kin_ + frame * plates * kKinematics;
        const double* f = field_[field] + frame * plates * kFieldNumbers;
        for (size_t i = 0; i < plates; ++i) out[i] = stateOf(k + i * kKinematics, f + i * kFieldNumbers);
    }
    void readBodies(size_t frame, std::vector<BodyPose>& out) override {
        check(frame, 0);
        const size_t n = info_.bodyCount();
        out.assign(poses_.begin() + long(frame * n), poses_.begin() + long((frame + 1) * n));
    }

private:
    void check(size_t frame, size_t field) const {
        if (frame >= info_.frameCount() || field >= info_.fieldCount())
            throw std::out_of_range("stripview.write: frame " + std::to_string(frame) + ", field " + std::to_string(field));
    }
    ChainInfo info_;
    Doubles kinematics_;
    std::vector<Doubles> fields_;
    std::vector<BodyPose> poses_;
    const double* kin_ = nullptr;
    std::vector<const double*> field_;
};

// `fields`: (name, unit, (frames, plates, 4)) each, at least one; shapes checked by the caller.
// `bodies`: None, or {"types": [dict], "type": [B] ints, "poses": (frames, B, 7) x y z w qx qy
// qz, "field": None or (name, unit, (frames, B))}, checked by the caller.
void writeRun(const std::string& path, const Doubles& times, const py::list& types, const std::vector<uint32_t>& plateType,
              const Doubles& kinematics, const py::list& fields, const py::object& bodies,
              const py::list& parameters) {
    ChainInfo info = headerOf(types, plateType, fields, bodies, parameters);
    info.frameTimes.assign(times.data(), times.data() + times.size());
    std::vector<Doubles> values;
    for (const py::handle& f : fields) values.push_back(f.cast<py::tuple>()[2].cast<Doubles>());
    std::vector<BodyPose> poses;
    if (!bodies.is_none()) {
        const py::dict b = bodies.cast<py::dict>();
        const Doubles p = b["poses"].cast<Doubles>();
        Doubles field;
        if (info.bodiesHaveField) field = b["field"].cast<py::tuple>()[2].cast<Doubles>();
        poses = posesOf(p.data(), info.bodiesHaveField ? field.data() : nullptr,
                        size_t(p.shape(0)) * size_t(p.shape(1)));
    }
    validateChainInfo(info, path);
    ArraySource source(std::move(info), kinematics, std::move(values), std::move(poses));
    py::gil_scoped_release unlocked;  // ends before the source lets go of the arrays
    writeResults(path, source);
}

// A file written frame by frame (chain/results_appender.hpp): stripview.Writer's C++ half.
class Appender {
public:
    Appender(const std::string& path, const py::list& types, const std::vector<uint32_t>& plateType,
             const py::list& fields, const py::object& bodies, const py::list& parameters, uint64_t capacity)
        : chain_(headerOf(types, plateType, fields, bodies, parameters)), out_(path, chain_, capacity) {}

    // One frame: kinematics (plates, 10), fields [(plates, 4)], poses (bodies, 7) or None,
    // the body field (bodies,) or None; checked by the caller.
    void append(double time, const Doubles& kinematics, const py::list& fields, const py::object& poses,
                const py::object& bodyField) {
        ChainInfo info = chain_;
        info.frameTimes = {time};
        std::vector<Doubles> values;
        for (const py::handle& f : fields) values.push_back(f.cast<Doubles>());
        std::vector<const double*> at;
        for (const Doubles& v : values) at.push_back(v.data());
        std::vector<StripState> states;
        std::vector<glm::dvec4> more;
        statesOf(kinematics.data(), at, info.plateCount(), states, more);
        std::vector<BodyPose> bodyPoses;
        if (!poses.is_none()) {
            const Doubles p = poses.cast<Doubles>();
            Doubles field;
            if (!bodyField.is_none()) field = bodyField.cast<Doubles>();
            bodyPoses = posesOf(p.data(), bodyField.is_none() ? nullptr : field.data(), size_t(p.shape(0)));
        }
        MemorySource frame(std::move(info), std::move(states), std::move(more), std::move(bodyPoses));
        py::gil_scoped_release unlocked;
        out_.append(frame, 0);
    }
    void finish() { out_.finish(); }
    size_t frames() const { return out_.frames(); }
    uint64_t capacity() const { return out_.capacity(); }

private:
    ChainInfo chain_;
    ResultsAppender out_;
};

// --- reading ----------------------------------------------------------------------------

// An open run: its header at once, each frame read when asked for.
class Run {
public:
    explicit Run(const std::string& path) : path_(path), source_(openResults(path)) {
        warnings_ = firstFrameFindings(*source_);
    }
    const ChainInfo& info() const { return source_->info(); }
    FrameSource& source() { return *source_; }
    const std::string& path() const { return path_; }
    const std::vector<std::string>& warnings() const { return warnings_; }
    // A file being written (format v3): whether its writer has not finished, and reading the
    // frames it published since (their count).
    bool beingWritten() const { return source_->growing(); }
    size_t refresh() { return source_->refresh(); }

    size_t checkedFrame(long frame) const {
        if (frame < 0 || size_t(frame) >= info().frameCount())
            throw py::index_error("frame " + std::to_string(frame) + " is out of range (" +
                                  std::to_string(info().frameCount()) + " frames)");
        return size_t(frame);
    }
    size_t checkedField(const py::object& field) const {
        if (py::isinstance<py::str>(field)) {
            const std::string name = field.cast<std::string>();
            const size_t i = info().fieldIndex(name);
            if (i == info().fieldCount()) throw py::key_error("no field '" + name + "'");
            return i;
        }
        const long i = field.cast<long>();
        if (i < 0 || size_t(i) >= info().fieldCount())
            throw py::index_error("field " + std::to_string(i) + " is out of range (" +
                                  std::to_string(info().fieldCount()) + " fields)");
        return size_t(i);
    }

    py::array_t<double> kinematics(long frame) {
        std::vector<StripState> s;
        source_->readFrame(checkedFrame(frame), s);
        py::array_t<double> out({s.size(), kKinematics});
        double* o = out.mutable_data();
        for (const StripState& p : s) {
            const std::array<double, kKinematics> v = kinematicsOf(p);
            o = std::copy(v.begin(), v.end(), o);
        }
        return out;
    }
    py::array_t<double> field(long frame, const py::object& which) {
        std::vector<StripState> s;
        source_->readFrame(checkedFrame(frame), s, checkedField(which));
        py::array_t<double> out({s.size(), kFieldNumbers});
        double* o = out.mutable_data();
        for (const StripState& p : s) {
            const double v[kFieldNumbers] = {p.f0, p.g0, p.f1, p.g1};
            o = std::copy(v, v + kFieldNumbers, o);
        }
        return out;
    }
    py::array_t<double> bodies(long frame) {
        std::vector<BodyPose> poses;
        source_->readBodyPoses(checkedFrame(frame), poses);
        py::array_t<double> out({poses.size(), kPoseNumbers});
        double* o = out.mutable_data();
        for (const BodyPose& b : poses) {
            const double v[kPoseNumbers] = {b.position.x,      b.position.y,      b.position.z,      b.orientation.w,
                                            b.orientation.x, b.orientation.y, b.orientation.z, b.field};
            o = std::copy(v, v + kPoseNumbers, o);
        }
        return out;
    }

private:
    std::string path_;
    std::unique_ptr<FrameSource> source_;
    std::vector<std::string> warnings_;
};

py::dict header(const Run& run) {
    const ChainInfo& info = run.info();
    py::dict d;
    d["version"] = info.version;
    d["times"] = py::array_t<double>(info.frameTimes.size(), info.frameTimes.data());
    py::list types;
    for (const PlateType& t : info.types) types.append(plateTypeDict(t));
    d["plate_types"] = types;
    d["plate_type"] = py::array_t<uint32_t>(info.plateType.size(), info.plateType.data());
    py::list fields;
    for (const FieldInfo& f : info.fields) fields.append(py::make_tuple(f.name, f.unit));
    d["fields"] = fields;
    py::list bodyTypes;
    for (const BodyType& t : info.bodyTypes) bodyTypes.append(bodyTypeDict(t));
    d["body_types"] = bodyTypes;
    d["body_count"] = info.bodyCount();
    d["body_type"] = py::array_t<uint32_t>(info.bodyType.size(), info.bodyType.data());
    d["body_field"] = info.bodiesHaveField ? py::object(py::make_tuple(info.bodyField.name, info.bodyField.unit))
                                           : py::object(py::none());
    py::list parameters;
    for (const RunParameter& p : info.parameters) parameters.append(py::make_tuple(p.name, p.value, p.unit));
    d["parameters"] = parameters;
    return d;
}

// --- analysis ---------------------------------------------------------------------------

QuantitySpec quantityOf(const Run& run, const std::string& text) {
    try {
        return parseQuantitySpec(run.info(), text);
    } catch (const InputError& e) {
        throw py::value_error(std::string("quantity: ") + e.what());
    }
}

py::dict history(Run& run, const std::vector<size_t>& plates, const std::vector<std::string>& quantities,
                 const std::optional<std::vector<double>>& probe) {
    HistoryRequest q;
    q.plates = plates;
    for (const std::string& t : quantities) q.quantities.push_back(quantityOf(run, t));
    if (probe) {
        q.hasProbe = true;
        q.probe = {(*probe)[0], (*probe)[1], (*probe)[2]};
    }
    History h;
    {
        py::gil_scoped_release unlocked;
        h = readHistory(run.source(), q);
    }
    py::dict d;
    d["time"] = py::array_t<double>(h.time.size(), h.time.data());
    py::list names;
    for (const HistoryColumn& c : h.columns) names.append(c.name);
    d["columns"] = names;
    py::array_t<double> values({h.time.size(), h.columns.size()});
    for (size_t c = 0; c < h.columns.size(); ++c)
        for (size_t r = 0; r < h.time.size(); ++r) values.mutable_at(r, c) = h.values[c][r];
    d["values"] = values;
    if (probe) d["probe_plate"] = py::array_t<long>(h.probePlate.size(), h.probePlate.data());
    return d;
}

py::dict chainMap(Run& run, const std::string& quantity, const std::string& by, size_t bins) {
    if (by != "plate" && by != "position") throw py::value_error("by: 'plate' or 'position', not '" + by + "'");
    const QuantitySpec q = quantityOf(run, quantity);
    ChainMap m;
    {
        py::gil_scoped_release unlocked;
        m = computeChainMap(run.source(), q, by == "plate" ? MapAxis::Plate : MapAxis::Position, bins);
    }
    py::dict d;
    d["values"] = py::array_t<double>({m.rows, m.columns}, m.values.data());
    d["time"] = py::array_t<double>(m.time.size(), m.time.data());
    d["bin_width"] = m.binWidth;
    d["loop_length"] = m.loopLength;
    d["title"] = quantityTitle(run.info(), q);
    return d;
}

py::dict envelope(Run& run, const std::string& quantity) {
    const QuantitySpec q = quantityOf(run, quantity);
    EnvelopeResult e;
    {
        py::gil_scoped_release unlocked;
        e = computeEnvelope(run.source(), q);
    }
    py::dict d;
    d["max"] = py::array_t<double>(e.max.size(), e.max.data());
    d["min"] = py::array_t<double>(e.min.size(), e.min.data());
    d["max_frame"] = py::array_t<uint32_t>(e.maxFrame.size(), e.maxFrame.data());
    d["min_frame"] = py::array_t<uint32_t>(e.minFrame.size(), e.minFrame.data());
    d["global_min"] = e.globalMin;
    d["global_max"] = e.globalMax;
    d["title"] = quantityTitle(run.info(), q);
    return d;
}

// --- pictures ---------------------------------------------------------------------------

// The picture `stripview render PATH --state STATE [--compare B]` writes, as (height, width,
// 4) uint8 RGBA, rows from the top.
py::array_t<uint8_t> render(const std::string& path, const std::string& state, int width, int height,
                            std::optional<double> time, const std::string& compare) {
    ViewSettings settings;
    applySettingsStrict(settings, state, "state");
    std::unique_ptr<FrameSource> a = openResults(path);
    const ChainInfo& info = a->info();
    const double t = time ? *time : std::isnan(settings.time) ? info.frameTimes.front() : settings.time;
    if (!(t >= info.frameTimes.front() && t <= info.frameTimes.back()))
        throw py::value_error("time: " + std::to_string(t) + " s is outside the run's times");
    colorQuantity(info, settings.view);
    std::unique_ptr<FrameSource> b;
    if (!compare.empty()) {
        b = openResults(compare);
        checkComparable(info, b->info(), path, compare);
        checkTimeInRun(b->info(), t, compare);
    }
    StillPicture p;
    {
        py::gil_scoped_release unlocked;
        p = renderStill(std::move(a), path, std::move(b), compare, settings, t, width, height, stillViewerOptions());
    }
    py::array_t<uint8_t> out({size_t(p.image.height), size_t(p.image.width), size_t(4)});
    std::copy(p.image.rgba.begin(), p.image.rgba.end(), out.mutable_data());
    return out;
}

using Pixels = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>;

Image imageOf(const Pixels& p) {
    if (p.ndim() != 3 || p.shape(2) != 4) throw py::value_error("image: expected shape (height, width, 4)");
    Image img;
    img.height = int(p.shape(0));
    img.width = int(p.shape(1));
    img.rgba.assign(p.data(), p.data() + p.size());
    return img;
}

py::bytes png(const Pixels& p) {
    const std::vector<uint8_t> bytes = encodePng(imageOf(p));
    return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

// PNG or JPEG by the extension, through the CLI's one write path (all or nothing).
void save(const Pixels& p, const std::string& path, int quality) {
    imageFormatOf(path);  // .png, .jpg or .jpeg, else InputError before anything is written
    writeImage(imageOf(p), path, quality);
}

// One run of a study (analysis/study.hpp): its numbers as JSON, what a Dask worker returns
// (a string pickles anywhere); a run that cannot be read is its error, not an exception.
std::string studyRunJson(const std::string& path) {
    py::gil_scoped_release free;  // the pass reads the whole run: other threads go on
    return runNumbersJson(studyRun(path));
}

// The table of the runs' JSON, as `stripview study -o study.json` writes it.
std::string studyTableJson(const std::vector<std::string>& runs, const std::string& numbers) {
    std::vector<RunNumbers> r;
    for (const std::string& j : runs) r.push_back(runNumbersFromJson(j));
    return studyJson(studyTable(r, parseStudyNumbers(numbers)));
}

}  // namespace stripview_python

PYBIND11_MODULE(_stripview, m) {
    using namespace stripview_python;
    m.doc() = "stripview's C++ libraries (use the stripview package, not this module)";
    // One line naming file, frame, plate or key, as the CLI prints: a Python ValueError (bad
    // input) or OSError (the output could not be written).
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const FormatError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const ImageError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const OutputError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });
    m.def("write", &writeRun);
    py::class_<Appender>(m, "Appender")
        .def(py::init<const std::string&, const py::list&, const std::vector<uint32_t>&, const py::list&,
                      const py::object&, const py::list&, uint64_t>())
        .def("append", &Appender::append)
        .def("finish", &Appender::finish)
        .def_property_readonly("frames", &Appender::frames)
        .def_property_readonly("capacity", &Appender::capacity);
    py::class_<Run>(m, "Run")
        .def(py::init<const std::string&>())
        .def_property_readonly("path", &Run::path)
        .def_property_readonly("warnings", &Run::warnings)
        .def_property_readonly("being_written", &Run::beingWritten)
        .def("refresh", &Run::refresh)
        .def("header", &header)
        .def("kinematics", &Run::kinematics)
        .def("field", &Run::field)
        .def("bodies", &Run::bodies);
    m.def("history", &history);
    m.def("chain_map", &chainMap);
    m.def("envelope", &envelope);
    m.def("render", &render);
    m.def("png", &png);
    m.def("save", &save);
    m.def("study_run", &studyRunJson);
    m.def("study_table", &studyTableJson);
}
