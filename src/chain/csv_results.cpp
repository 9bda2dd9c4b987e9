#include "chain/csv_results.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include <fast_float/fast_float.h>

#include "chain/results_file.hpp"
#include "core/limits.hpp"
#include "io/http_file.hpp"
#include "io/input_file.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

using Sv = std::string_view;

// Column order of the state part of a row, as StripState holds it.
const char* const kStateColumns[] = {"Ax", "Ay", "Az", "Bx", "By", "Bz", "phi0",
                                     "phi1", "du0", "du1", "f0", "g0", "f1", "g1"};
constexpr int kStateCount = 14;
constexpr int kFirstOptional = 10;  // f0 g0 f1 g1 default to 0
const char* const kTypeFields[] = {"name", "pitch", "length", "height", "thickness", "window_length",
                                   "window_height"};

Sv trim(Sv s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

// The fields of a line: one more than its commas (counted without allocating anything).
size_t fieldCount(Sv line) { return size_t(std::count(line.begin(), line.end(), ',')) + 1; }

// Call with fieldCount(line) checked against the line's bound: every field costs a 16-byte view.
void split(Sv line, std::vector<Sv>& out) {
    out.clear();
    out.reserve(fieldCount(line));
    for (;;) {
        const size_t comma = line.find(',');
        out.push_back(trim(line.substr(0, comma)));
        if (comma == Sv::npos) return;
        line.remove_prefix(comma + 1);
    }
}

// Escaped (io/text.hpp): a field may hold terminal escapes or a NUL.
std::string quoted(Sv s) {
    constexpr size_t kMax = 40;  // a runaway field stays a short message
    return "'" + printable(s, kMax) + "'";
}

std::string shortest(double v) { return exactNumber(v); }

double get(const StripState& s, int k) {
    const double v[kStateCount] = {s.A.x, s.A.y, s.A.z, s.B.x, s.B.y, s.B.z, s.phi0,
                                   s.phi1, s.du0, s.du1, s.f0,  s.g0,  s.f1,  s.g1};
    return v[k];
}

void set(StripState& s, int k, double v) {
    double* p[kStateCount] = {&s.A.x, &s.A.y, &s.A.z, &s.B.x, &s.B.y, &s.B.z, &s.phi0,
                              &s.phi1, &s.du0, &s.du1, &s.f0,  &s.g0,  &s.f1,  &s.g1};
    *p[k] = v;
}

struct Parser {
    const std::string& name;
    size_t line = 0;

    std::string where() const { return name + ": line " + std::to_string(line); }
    [[noreturn]] void fail(const std::string& msg) const { throw FormatError(where() + ": " + msg); }
    [[noreturn]] void failAt(const std::string& column, const std::string& msg) const {
        throw FormatError(where() + ", column " + column + ": " + msg);
    }

    // Through fast_float (Debian libfast-float-dev): the field's own bytes, no locale, no hex.
    // strtod's leading '+' is still taken; an overflow to infinity is refused, "inf" is not.
    double number(Sv field, const std::string& column) const {
        if (field.empty()) failAt(column, "empty, expected a number");
        const char* first = field.data();
        const char* const last = first + field.size();
        if (*first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+') ++first;
        double v = 0;
        const auto r = fast_float::from_chars(first, last, v);
        if (r.ec != std::errc() || r.ptr != last) failAt(column, quoted(field) + " is not a number");
        if (std::isinf(v) && field.find_first_of("0123456789") != Sv::npos)
            failAt(column, quoted(field) + " is out of range");
        return v;  // an underflow to 0 or a denormal is fine
    }
    uint64_t index(Sv field, const std::string& column, const char* what) const {
        uint64_t v = 0;
        const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
        if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size())
            failAt(column, quoted(field) + " is not " + what + " (a non-negative integer)");
        return v;
    }
};

bool isLegend(const std::vector<Sv>& f, const char* const* names, size_t n) {
    if (f.size() != n + 1) return false;
    for (size_t i = 0; i < n; ++i)
        if (f[i + 1] != names[i]) return false;
    return true;
}

const char* const kFieldParts[] = {"f0", "g0", "f1", "g1"};
const char* const kBodyColumns[] = {"x", "y", "z", "qw", "qx", "qy", "qz", "field"};
constexpr int kBodyColumnCount = 8;  // the last, field, is optional

// The most fields a line of each kind can have, checked before it is split (a 100 MB line of
// commas would be 1.6 GB of views): the plate table's names (frame_time, plate, type, 10 state
// columns, 4 per field), the body table's, and the '#' lines'.
constexpr size_t kMaxPlateColumns = 3 + size_t(kFirstOptional) + 4 * limits::kMaxFields;
constexpr size_t kMaxBodyColumns = 3 + size_t(kBodyColumnCount);
constexpr size_t kMaxBodyTypeFields = 4 + 3 * limits::kMaxMeshVertices + 3 * limits::kMaxMeshTriangles;

// The reader's stages, one line at a time: the '#' lines (plate types, fields, body types,
// the body field), the plate table's column names, its rows, then optionally the body table's
// column names and rows. Rows of the first frame of a table are gathered until it ends (its
// row count is the plate or body count); later ones go straight into their place, lineOf
// tracking which plates (bodies) the current frame listed.
class CsvReader {
public:
    explicit CsvReader(const std::string& name) : P{name} {}

    // At most `rows` plate rows: their states reserved (address space, touched as rows come),
    // so that they cost 112 B each, not up to twice that while the vector doubles.
    void expectRows(size_t rows) { states_.reserve(rows); }

    void line(Sv text) {
        ++P.line;
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
        text = trim(text);
        if (text.empty()) return;
        if (text.front() == '#') return metaLine(text.substr(1));
        const size_t fields = fieldCount(text);
        if (!haveHeader_) {
            refuseBeyond(fields, kMaxPlateColumns, "the column names");
        } else if (inBodies_ && fields != bodyColumn_.size()) {
            P.fail("expected " + std::to_string(bodyColumn_.size()) + " fields (the body table), got " +
                   std::to_string(fields));
        } else if (!inBodies_ && fields != column_.size() && fields > kMaxBodyColumns) {  // not the body table's names
            P.fail("expected " + std::to_string(column_.size()) + " fields, got " + std::to_string(fields));
        }
        split(text, f_);
        if (!haveHeader_) return header();
        if (inBodies_) return bodyRow();
        // Plate rows are numbers only: a line with the column name "body" starts the body table.
        if (std::find(f_.begin(), f_.end(), Sv("body")) != f_.end()) return bodyHeader();
        row();
    }

    std::unique_ptr<MemorySource> finish() {
        if (!haveHeader_) throw FormatError(P.name + ": no column names and no data (see docs/results-format.md)");
        if (info_.frameTimes.empty()) throw FormatError(P.name + ": no data rows");
        closeFrame();
        if (inBodies_) {
            if (bodyFrame_ < 0) throw FormatError(P.name + ": line " + std::to_string(bodyHeaderLine_) +
                                                  ": the body table has no rows");
            closeBodyFrame();
            if (size_t(bodyFrame_) + 1 < info_.frameCount())
                throw FormatError(P.name + ": line " + std::to_string(P.line) + ": the body rows end with frame " +
                                  std::to_string(bodyFrame_) + " (time " + shortest(info_.frameTimes[bodyFrame_]) +
                                  "); frame " + std::to_string(bodyFrame_ + 1) + " (time " +
                                  shortest(info_.frameTimes[bodyFrame_ + 1]) +
                                  ") and later lack their bodies (every frame lists the bodies of the first)");
        }
        validateChainInfo(info_, P.name);
        return std::make_unique<MemorySource>(std::move(info_), std::move(states_), std::move(fields_),
                                              std::move(poses_));
    }

private:
    struct Row {
        uint64_t plate, type;
        StripState s;
        std::vector<glm::dvec4> extra;  // fields 1 ..
        size_t line;
    };
    struct BodyRow {
        uint64_t body, type;
        BodyPose pose;
        size_t line;
    };

    // "# plate_type,...", "# field,...", "# body_type,...", "# body_field,..." lines; any
    // other '#' line is a comment.
    void metaLine(Sv text) {
        const Sv kind = trim(text.substr(0, text.find(',')));
        if (kind != "plate_type" && kind != "field" && kind != "body_type" && kind != "body_field" && kind != "param")
            return;
        if (haveHeader_) P.fail(std::string(kind) + " lines must come before the column names");
        // Counted before the split: a line's fields are views of 16 bytes each.
        const size_t fields = fieldCount(text);
        if (kind == "plate_type" && fields != 8)
            P.fail("plate_type: expected 8 fields (plate_type,name,pitch,length,height,thickness,"
                   "window_length,window_height), got " + std::to_string(fields));
        if ((kind == "field" || kind == "body_field") && fields != 3)
            P.fail(std::string(kind) + ": expected 3 fields (" + std::string(kind) + ",name,unit), got " +
                   std::to_string(fields));
        if (kind == "param" && fields != 4)
            P.fail("param: expected 4 fields (param,name,value,unit), got " + std::to_string(fields));
        if (kind == "body_type") refuseBeyond(fields, kMaxBodyTypeFields, "a body_type line (the largest mesh)");
        split(text, f_);
        if (kind == "plate_type") return plateType();
        if (kind == "param") return parameter();
        if (kind == "body_type") return bodyType();
        const char* const legend[] = {"name", "unit"};
        if (isLegend(f_, legend, 2)) return;
        const FieldInfo field{std::string(f_[1]), std::string(f_[2])};
        if (kind == "body_field") {
            if (info_.bodiesHaveField) P.fail("a second body_field line");
            info_.bodiesHaveField = true;
            info_.bodyField = field;
            return;
        }
        if (fieldLines_.size() >= limits::kMaxFields)
            P.fail("more than " + std::to_string(limits::kMaxFields) + " field lines (docs/limits.md)");
        for (size_t c = 0; c < fieldLines_.size(); ++c)
            if (fieldLines_[c].name == field.name)
                P.fail("field " + quoted(field.name) + " is defined twice (field " + std::to_string(c) +
                       "): names pick a field, they must differ");
        fieldLines_.push_back(field);
    }

    // # param,NAME,VALUE,UNIT: a parameter the run was made with (format v3).
    void parameter() {
        const char* const legend[] = {"name", "value", "unit"};
        if (isLegend(f_, legend, 3)) return;
        if (info_.parameters.size() >= limits::kMaxParameters)
            P.fail("more than " + std::to_string(limits::kMaxParameters) + " param lines (docs/limits.md)");
        RunParameter r{std::string(f_[1]), P.number(f_[2], "param value"), std::string(f_[3])};
        info_.parameters.push_back(r);
        try {  // this line's rules (and a name given twice) with this line in the message
            validateParameters(info_.parameters, P.where());
        } catch (const FormatError& e) {
            std::string m = e.what();
            info_.parameters.pop_back();
            throw FormatError(m);
        }
    }

    void refuseBeyond(size_t fields, size_t most, const std::string& what) const {
        if (fields > most)
            P.fail(std::to_string(fields) + " fields, more than the " + std::to_string(most) + " " + what +
                   " may have (docs/limits.md)");
    }

    void plateType() {
        if (isLegend(f_, kTypeFields, 7)) return;
        if (info_.types.size() >= limits::kMaxPlateTypes)
            P.fail("more than " + std::to_string(limits::kMaxPlateTypes) + " plate_type lines (docs/limits.md)");
        PlateType t;
        t.name = std::string(f_[1]);
        double* g[] = {&t.pitch, &t.length, &t.height, &t.thickness, &t.windowLength, &t.windowHeight};
        for (int i = 0; i < 6; ++i) *g[i] = P.number(f_[i + 2], kTypeFields[i + 1]);
        // The geometry rules with this line in the message: this type alone, so that n type
        // lines cost n checks, not n^2 / 2.
        ChainInfo check;
        check.types = {t};
        check.plateType = {0};
        check.frameTimes = {0};
        try {
            validateChainInfo(check, P.where());
        } catch (const FormatError& e) {  // it says "plate type 0": this one's index
            std::string m = e.what();
            const std::string zero = "plate type 0";
            if (const size_t at = m.find(zero, P.where().size()); at != std::string::npos)
                m.replace(at, zero.size(), "plate type " + std::to_string(info_.types.size()));
            throw FormatError(m);
        }
        info_.types.push_back(std::move(t));
    }

    // # body_type,NAME,pin,LENGTH,X0,Y0,X1,Y1,...
    // # body_type,NAME,sheave,CONE_HALF_ANGLE,INNER_RADIUS,OUTER_RADIUS,HUB_RADIUS,HUB_LENGTH
    // # body_type,NAME,mesh,VERTEX_COUNT,X0,Y0,Z0,...,I0,J0,K0,...
    void bodyType() {
        if (f_.size() >= 3 && f_[1] == "name" && f_[2] == "kind") return;  // the legend
        if (f_.size() < 4) P.fail("body_type: expected body_type,NAME,KIND,... (KIND pin, sheave or mesh)");
        if (info_.bodyTypes.size() >= limits::kMaxBodyTypes)
            P.fail("more than " + std::to_string(limits::kMaxBodyTypes) + " body_type lines (docs/limits.md)");
        BodyType t;
        t.name = std::string(f_[1]);
        const size_t n = f_.size() - 3;  // numbers after the kind
        if (f_[2] == "pin") {
            t.kind = BodyKind::Pin;
            if (n % 2 != 1)
                P.fail("body_type pin: expected the length, then x,y pairs of the outline; got " + std::to_string(n) +
                       " numbers");
            t.length = P.number(f_[3], "length");
            for (size_t i = 0; i + 1 < n; i += 2)
                t.outline.push_back({P.number(f_[4 + i], "outline x" + std::to_string(i / 2)),
                                     P.number(f_[5 + i], "outline y" + std::to_string(i / 2))});
        } else if (f_[2] == "sheave") {
            t.kind = BodyKind::Sheave;
            if (n != 5)
                P.fail("body_type sheave: expected 5 numbers (cone_half_angle,inner_radius,outer_radius,hub_radius,"
                       "hub_length), got " + std::to_string(n));
            const char* names[] = {"cone_half_angle", "inner_radius", "outer_radius", "hub_radius", "hub_length"};
            double* g[] = {&t.coneHalfAngle, &t.innerRadius, &t.outerRadius, &t.hubRadius, &t.hubLength};
            for (int i = 0; i < 5; ++i) *g[i] = P.number(f_[3 + i], names[i]);
        } else if (f_[2] == "mesh") {
            t.kind = BodyKind::Mesh;
            const uint64_t v = P.index(f_[3], "vertex_count", "a vertex count");
            if (v > limits::kMaxMeshVertices || 3 * v > n - 1 || (n - 1 - 3 * v) % 3 != 0)
                P.fail("body_type mesh: " + std::to_string(v) + " vertices need 3 numbers each, then 3 indices per "
                       "triangle; got " + std::to_string(n - 1) + " numbers after the count");
            for (size_t i = 0; i < v; ++i) {
                glm::vec3 p;
                for (int c = 0; c < 3; ++c)
                    p[c] = float(P.number(f_[4 + 3 * i + c], "vertex " + std::to_string(i) + " " + "xyz"[c]));
                t.vertices.push_back(p);
            }
            for (size_t i = 4 + 3 * v; i < f_.size(); ++i) {
                const uint64_t index = P.index(f_[i], "index " + std::to_string(i - 4 - 3 * v), "a vertex index");
                t.triangles.push_back(uint32_t(std::min<uint64_t>(index, UINT32_MAX)));
            }
        } else {
            P.failAt("kind", quoted(f_[2]) + " is not a body kind (pin, sheave, mesh)");
        }
        if (t.kind == BodyKind::Pin) outlinePoints_ += t.outline.size();
        if (outlinePoints_ > limits::kMaxOutlinePointsTotal)
            P.fail("the pin outlines have " + std::to_string(outlinePoints_) + " points together, beyond the bound of " +
                   std::to_string(limits::kMaxOutlinePointsTotal) + " (docs/limits.md)");
        try {
            validateBodyType(t);
        } catch (const std::invalid_argument& e) {
            P.fail("body type " + std::to_string(info_.bodyTypes.size()) +
                   (t.name.empty() ? "" : " (" + printable(t.name) + ")") + ": " + e.what());
        }
        info_.bodyTypes.push_back(std::move(t));
    }

    void header() {
        haveHeader_ = true;
        if (info_.types.empty()) P.fail("no '# plate_type,...' line before the column names (see docs/results-format.md)");
        if (!fieldLines_.empty()) info_.fields = fieldLines_;
        extra_ = info_.fieldCount() - 1;
        // Field columns: NAME.f0 .. NAME.g1 for every field, and f0 .. g1 for a single one.
        std::vector<std::pair<std::string, int>> fieldColumns;
        for (size_t c = 0; c < info_.fieldCount(); ++c)
            for (int n = 0; n < 4; ++n)
                fieldColumns.push_back({info_.fields[c].name + "." + kFieldParts[n],
                                        c == 0 ? kFirstOptional + n : 100 + int(4 * (c - 1)) + n});
        column_.assign(f_.size(), 0);
        header_.clear();
        for (Sv name : f_) header_.push_back(printable(name, 60));
        std::vector<int> slotOf(size_t(kStateCount) + 4 * extra_, -1);  // per code: its column
        int fixed[3] = {-1, -1, -1};
        const char* const fixedNames[3] = {"frame_time", "plate", "type"};
        for (size_t i = 0; i < f_.size(); ++i) {
            int* slot = nullptr;
            for (int k = 0; k < 3; ++k)
                if (f_[i] == fixedNames[k]) slot = &fixed[k], column_[i] = k - 3;
            for (int k = 0; k < kStateCount; ++k)
                if (f_[i] == kStateColumns[k] && (k < kFirstOptional || extra_ == 0))
                    slot = &slotOf[k], column_[i] = k;
            for (const auto& [name, code] : fieldColumns)
                if (f_[i] == name) {
                    column_[i] = code;
                    slot = &slotOf[code < 100 ? code : kStateCount + (code - 100)];
                }
            if (!slot) {
                std::string known = "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1, optional ";
                known += extra_ == 0 ? "f0,g0,f1,g1 or " : "";
                known += printable(info_.fields[0].name, 40) + ".f0,...";
                if (extra_ > 0) known += " for each field";
                P.fail("unknown column " + quoted(f_[i]) + " (columns: " + known + ")");
            }
            if (*slot >= 0)
                P.fail("column " + printable(f_[i]) + " appears twice" +
                       (f_[*slot] != f_[i] ? " (as " + printable(f_[*slot]) + ")" : ""));
            *slot = int(i);
        }
        for (int k = 0; k < 3; ++k)
            if (fixed[k] < 0) P.fail(std::string("missing column ") + fixedNames[k]);
        for (int k = 0; k < kFirstOptional; ++k)
            if (slotOf[k] < 0) P.fail(std::string("missing column ") + kStateColumns[k]);
    }

    // One data row: its fields parsed, then placed in its frame.
    void row() {
        if (f_.size() != column_.size())
            P.fail("expected " + std::to_string(column_.size()) + " fields, got " + std::to_string(f_.size()));
        double time = 0;
        uint64_t plate = 0, type = 0;
        StripState s;
        s.A = s.B = glm::dvec3(0);
        extraRow_.assign(extra_, glm::dvec4(0));
        for (size_t i = 0; i < f_.size(); ++i) {
            const int c = column_[i];
            if (c == -3) {
                time = P.number(f_[i], "frame_time");
                if (!std::isfinite(time)) P.failAt("frame_time", quoted(f_[i]) + " is not a finite time");
            } else if (c == -2) {
                plate = P.index(f_[i], "plate", "a plate index");
            } else if (c == -1) {
                type = P.index(f_[i], "type", "a plate type index");
                if (type >= info_.types.size())
                    P.failAt("type", "unknown plate type " + std::to_string(type) + " (the plate_type lines define " +
                                         std::to_string(info_.types.size()) + ")");
            } else if (c >= 100) {
                extraRow_[size_t(c - 100) / 4][(c - 100) % 4] = P.number(f_[i], header_[i]);
            } else {
                set(s, c, P.number(f_[i], kStateColumns[c]));
            }
        }
        place(time, plate, type, s);
    }

    void place(double time, uint64_t plate, uint64_t type, const StripState& s) {
        std::vector<double>& times = info_.frameTimes;
        if (times.empty() || time > times.back()) {
            closeFrame();
            times.push_back(time);
            frameLine_ = P.line;
            if (times.size() > 1) {
                std::fill(lineOf_.begin(), lineOf_.end(), 0);
                states_.resize(states_.size() + lineOf_.size());
                fields_.resize(fields_.size() + lineOf_.size() * extra_);
            }
        } else if (time < times.back()) {
            P.failAt("frame_time", "time " + shortest(time) + " is before the previous frame's " + shortest(times.back()) +
                                       " (rows are grouped by frame, times increasing)");
        }
        if (times.size() == 1) {
            first_.push_back({plate, type, s, extraRow_, P.line});
            return;
        }
        const size_t n = lineOf_.size();
        if (plate >= n)
            P.failAt("plate", "plate " + std::to_string(plate) + " is not in the first frame (plates 0.." +
                                  std::to_string(n - 1) + ")");
        if (lineOf_[plate])
            P.failAt("plate", "plate " + std::to_string(plate) + " appears twice in the frame at time " +
                                  shortest(time) + " (also on line " + std::to_string(lineOf_[plate]) + ")");
        if (type != info_.plateType[plate])
            P.failAt("type", "plate " + std::to_string(plate) + " has type " + std::to_string(type) + " here but " +
                                 std::to_string(info_.plateType[plate]) + " in the first frame");
        lineOf_[plate] = P.line;
        states_[states_.size() - n + plate] = s;
        std::copy(extraRow_.begin(), extraRow_.end(), fields_.end() - (n - plate) * extra_);
    }

    void closeFrame() {
        if (info_.frameTimes.empty() || platesClosed_) return;
        if (info_.frameTimes.size() == 1) return closeFirstFrame();
        for (size_t i = 0; i < lineOf_.size(); ++i)
            if (!lineOf_[i])
                throw FormatError(P.name + ": line " + std::to_string(frameLine_) + ": the frame at time " +
                                  shortest(info_.frameTimes.back()) + " lacks plate " + std::to_string(i) +
                                  " (every frame must list the plates of the first)");
    }

    // The first frame's rows fix the plate count and every plate's type.
    void closeFirstFrame() {
        const double t = info_.frameTimes.back();
        const size_t n = first_.size();
        info_.plateType.assign(n, 0);
        lineOf_.assign(n, 0);
        states_.resize(n);
        fields_.resize(n * extra_);
        const size_t now = P.line;  // messages below name the row's own line
        for (const Row& r : first_) {
            P.line = r.line;
            if (r.plate >= n)
                P.failAt("plate", "plate " + std::to_string(r.plate) + " out of range: the first frame (time " +
                                      shortest(t) + ") has " + std::to_string(n) + " rows, so plates are numbered 0.." +
                                      std::to_string(n - 1));
            if (lineOf_[r.plate])
                P.failAt("plate", "plate " + std::to_string(r.plate) + " appears twice in the frame at time " +
                                      shortest(t) + " (also on line " + std::to_string(lineOf_[r.plate]) + ")");
            lineOf_[r.plate] = r.line;
            info_.plateType[r.plate] = uint32_t(r.type);
            states_[r.plate] = r.s;
            std::copy(r.extra.begin(), r.extra.end(), fields_.begin() + r.plate * extra_);
        }
        first_.clear();
        P.line = now;
    }

    // The body table's column names: frame_time,body,type,x,y,z,qw,qx,qy,qz and, when a
    // body_field line named one, optionally field.
    void bodyHeader() {
        if (info_.frameTimes.empty()) P.fail("the body table comes after the plate rows, and there are none");
        closeFrame();
        platesClosed_ = true;
        inBodies_ = true;
        bodyHeaderLine_ = P.line;
        bodyColumn_.assign(f_.size(), 0);
        int slot[3 + kBodyColumnCount];
        std::fill(std::begin(slot), std::end(slot), -1);
        const char* const fixedNames[3] = {"frame_time", "body", "type"};
        for (size_t i = 0; i < f_.size(); ++i) {
            int code = -100;
            for (int k = 0; k < 3; ++k)
                if (f_[i] == fixedNames[k]) code = k - 3;
            for (int k = 0; k < kBodyColumnCount; ++k)
                if (f_[i] == kBodyColumns[k] && (k < 7 || info_.bodiesHaveField)) code = k;
            if (code == -100)
                P.fail("unknown column " + quoted(f_[i]) + " in the body table (columns: frame_time,body,type,x,y,z,"
                       "qw,qx,qy,qz" + (info_.bodiesHaveField ? ", optional field)" : "; field only after a '# body_field' line)"));
            int& s = slot[code + 3];
            if (s >= 0) P.fail("column " + printable(f_[i]) + " appears twice");
            s = int(i);
            bodyColumn_[i] = code;
        }
        for (int k = 0; k < 3 + 7; ++k)
            if (slot[k] < 0)
                P.fail(std::string("missing column ") + (k < 3 ? fixedNames[k] : kBodyColumns[k - 3]) + " in the body table");
    }

    void bodyRow() {
        if (f_.size() != bodyColumn_.size())
            P.fail("expected " + std::to_string(bodyColumn_.size()) + " fields (the body table), got " +
                   std::to_string(f_.size()));
        double time = 0;
        uint64_t body = 0, type = 0;
        BodyPose p;
        double q[4] = {0, 0, 0, 0};
        for (size_t i = 0; i < f_.size(); ++i) {
            const int c = bodyColumn_[i];
            if (c == -3) {
                time = P.number(f_[i], "frame_time");
                if (!std::isfinite(time)) P.failAt("frame_time", quoted(f_[i]) + " is not a finite time");
            } else if (c == -2) {
                body = P.index(f_[i], "body", "a body index");
            } else if (c == -1) {
                type = P.index(f_[i], "type", "a body type index");
                if (type >= info_.bodyTypes.size())
                    P.failAt("type", "unknown body type " + std::to_string(type) + " (the body_type lines define " +
                                         std::to_string(info_.bodyTypes.size()) + ")");
            } else {
                const double v = P.number(f_[i], kBodyColumns[c]);
                if (c < 3) {
                    if (!(std::fabs(v) <= limits::kMaxCoordinate))
                        P.failAt(kBodyColumns[c], quoted(f_[i]) + " is not a finite position within 1e+06 m");
                    p.position[c] = v;
                } else if (c < 7) {
                    if (!std::isfinite(v)) P.failAt(kBodyColumns[c], quoted(f_[i]) + " is not finite");
                    q[c - 3] = v;
                } else {
                    if (!(std::fabs(v) <= limits::kMaxField))
                        P.failAt("field", quoted(f_[i]) + " is not finite or beyond the bound of 1e+30");
                    p.field = v;
                }
            }
        }
        if (q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0)
            P.failAt("qw", "the orientation (0, 0, 0, 0) has zero length (a unit quaternion: w,x,y,z)");
        p.orientation = glm::dquat(q[0], q[1], q[2], q[3]);
        placeBody(time, body, type, p);
    }

    void placeBody(double time, uint64_t body, uint64_t type, const BodyPose& p) {
        const std::vector<double>& times = info_.frameTimes;
        if (bodyFrame_ < 0 || time > times[size_t(bodyFrame_)]) {
            closeBodyFrame();
            ++bodyFrame_;
            if (size_t(bodyFrame_) >= times.size())
                P.failAt("frame_time", "time " + shortest(time) + " is after the last frame of the plate rows (" +
                                           shortest(times.back()) + ")");
            if (time != times[size_t(bodyFrame_)])
                P.failAt("frame_time", "time " + shortest(time) + " is not frame " + std::to_string(bodyFrame_) +
                                           "'s (" + shortest(times[size_t(bodyFrame_)]) +
                                           "): the body rows list every frame of the plate rows, in order");
            bodyFrameLine_ = P.line;
            if (bodyFrame_ > 0) {
                std::fill(bodyLineOf_.begin(), bodyLineOf_.end(), 0);
                poses_.resize(poses_.size() + bodyLineOf_.size());
            }
        } else if (time < times[size_t(bodyFrame_)]) {
            P.failAt("frame_time", "time " + shortest(time) + " is before the previous frame's " +
                                       shortest(times[size_t(bodyFrame_)]) + " (rows are grouped by frame, times increasing)");
        }
        if (bodyFrame_ == 0) {
            bodyFirst_.push_back({body, type, p, P.line});
            return;
        }
        const size_t n = bodyLineOf_.size();
        if (body >= n)
            P.failAt("body", "body " + std::to_string(body) + " is not in the first frame (bodies 0.." +
                                 std::to_string(n - 1) + ")");
        if (bodyLineOf_[body])
            P.failAt("body", "body " + std::to_string(body) + " appears twice in the frame at time " + shortest(time) +
                                 " (also on line " + std::to_string(bodyLineOf_[body]) + ")");
        if (type != info_.bodyType[body])
            P.failAt("type", "body " + std::to_string(body) + " has type " + std::to_string(type) + " here but " +
                                 std::to_string(info_.bodyType[body]) + " in the first frame");
        bodyLineOf_[body] = P.line;
        poses_[poses_.size() - n + body] = p;
    }

    void closeBodyFrame() {
        if (bodyFrame_ < 0) return;
        if (bodyFrame_ == 0 && !bodyFirst_.empty()) return closeFirstBodyFrame();
        for (size_t i = 0; i < bodyLineOf_.size(); ++i)
            if (!bodyLineOf_[i])
                throw FormatError(P.name + ": line " + std::to_string(bodyFrameLine_) + ": the body rows at time " +
                                  shortest(info_.frameTimes[size_t(bodyFrame_)]) + " lack body " + std::to_string(i) +
                                  " (every frame must list the bodies of the first)");
    }

    void closeFirstBodyFrame() {
        const size_t n = bodyFirst_.size();
        if (n > limits::kMaxBodies)
            throw FormatError(P.name + ": " + std::to_string(n) + " bodies, beyond the bound of " +
                              std::to_string(limits::kMaxBodies) + " (docs/limits.md)");
        info_.bodyType.assign(n, 0);
        bodyLineOf_.assign(n, 0);
        poses_.resize(n);
        const size_t now = P.line;
        for (const BodyRow& r : bodyFirst_) {
            P.line = r.line;
            if (r.body >= n)
                P.failAt("body", "body " + std::to_string(r.body) + " out of range: the first frame's body rows are " +
                                     std::to_string(n) + ", so bodies are numbered 0.." + std::to_string(n - 1));
            if (bodyLineOf_[r.body])
                P.failAt("body", "body " + std::to_string(r.body) + " appears twice in the first frame (also on line " +
                                     std::to_string(bodyLineOf_[r.body]) + ")");
            bodyLineOf_[r.body] = r.line;
            info_.bodyType[r.body] = uint32_t(r.type);
            poses_[r.body] = r.pose;
        }
        bodyFirst_.clear();
        P.line = now;
    }

    Parser P;
    ChainInfo info_;
    std::vector<FieldInfo> fieldLines_;
    bool haveHeader_ = false, inBodies_ = false, platesClosed_ = false;
    size_t extra_ = 0;         // fields after the first
    size_t outlinePoints_ = 0;  // of every pin type so far
    std::vector<int> column_;  // per field of a row: -3 frame_time, -2 plate, -1 type, < 100 state
                               // index, 100 + 4 (c - 1) + n part n of field c
    std::vector<Sv> f_;
    std::vector<std::string> header_;  // the plate table's column names, for messages
    std::vector<glm::dvec4> extraRow_;
    std::vector<Row> first_;
    std::vector<StripState> states_;
    std::vector<glm::dvec4> fields_;  // frame, plate, field (MemorySource's order)
    std::vector<size_t> lineOf_;
    size_t frameLine_ = 0;  // first line of the current frame
    // The body table.
    std::vector<int> bodyColumn_;  // -3 frame_time, -2 body, -1 type, else kBodyColumns index
    std::vector<BodyRow> bodyFirst_;
    std::vector<BodyPose> poses_;
    std::vector<size_t> bodyLineOf_;
    long bodyFrame_ = -1;
    size_t bodyFrameLine_ = 0, bodyHeaderLine_ = 0;
};

}  // namespace

std::unique_ptr<MemorySource> readCsvResults(const std::string& path) {
    std::string text;
    try {  // never blocks, regular files only, at most kMaxCsvBytes (io/input_file.hpp)
        text = readTextFile(path, kMaxCsvBytes);
    } catch (const InputFileError& e) {
        throw FormatError(e.what());
    }
    return parseCsvResults(text, printable(path));
}

std::unique_ptr<MemorySource> parseCsvResults(const std::string& text, const std::string& name) {
    CsvReader reader(name);
    reader.expectRows(size_t(std::count(text.begin(), text.end(), '\n')) + 1);
    size_t pos = 0;
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;  // the UTF-8 mark spreadsheets write
    while (pos < text.size()) {
        size_t eol = text.find('\n', pos);
        if (eol == std::string::npos) eol = text.size();
        reader.line(Sv(text.data() + pos, eol - pos));
        pos = eol + 1;
    }
    return reader.finish();
}

namespace {

// A results file at an http(s) URL (io/http_file.hpp): a .svr by range requests, a .csv read
// whole. HttpError becomes FormatError (exit 2) for a URL that names nothing readable, and
// stays a failure (exit 1) for the network's or the server's.
std::unique_ptr<FrameSource> openUrl(const std::string& url) {
#if STRIPVIEW_WITH_CURL
    try {
        std::shared_ptr<HttpFile> http = HttpFile::open(url);
        const std::string path = url.substr(0, url.find_first_of("?#"));
        if (hasExtension(path, "csv")) {
            if (http->size() > kMaxCsvBytes)
                throw FormatError(printable(url) + ": " + std::to_string(http->size()) + " bytes, more than the " +
                                  std::to_string(kMaxCsvBytes) + " a CSV may have (docs/limits.md)");
            std::string text(size_t(http->size()), '\0');
            http->readAt(0, text.data(), text.size());
            return parseCsvResults(text, printable(url));
        }
        const uint64_t size = http->size();
        return ResultsFile::open([http](uint64_t offset, void* dst, size_t n) { return http->readAt(offset, dst, n); },
                                 size, printable(url));
    } catch (const HttpError& e) {
        if (e.badInput) throw FormatError(e.what());
        throw;
    }
#else
    throw FormatError(printable(url) + ": this build of stripview reads no URLs (built without libcurl)");
#endif
}

}  // namespace

std::unique_ptr<FrameSource> openResults(const std::string& path) {
    if (isUrl(path)) return openUrl(path);
    if (hasExtension(path, "csv")) return readCsvResults(path);
    return ResultsFile::open(path);
}

void writeCsvResults(const std::string& path, FrameSource& source,
                     const std::function<void(size_t done, size_t total)>& progress, const OutputOptions& options) {
    const ChainInfo& info = source.info();
    validateChainInfo(info, path);
    auto writable = [&](const std::string& s, const std::string& what) {
        if (s.find(',') != std::string::npos || trim(s).size() != s.size())
            throw FormatError(printable(path) + ": " + what + " '" + printable(s) +
                              "' cannot be written to CSV (a comma or surrounding spaces)");
    };
    const bool oneField = info.fieldCount() == 1;
    for (size_t c = 0; c < info.fieldCount(); ++c) {
        const std::string what = oneField ? "field" : "field " + std::to_string(c);
        writable(info.fields[c].name, what + " name");
        writable(info.fields[c].unit, what + " unit");
    }
    for (size_t t = 0; t < info.types.size(); ++t) writable(info.types[t].name, "plate type " + std::to_string(t) + " name");
    for (size_t t = 0; t < info.bodyTypes.size(); ++t)
        writable(info.bodyTypes[t].name, "body type " + std::to_string(t) + " name");
    if (info.bodiesHaveField) {
        writable(info.bodyField.name, "body field name");
        writable(info.bodyField.unit, "body field unit");
    }
    for (size_t i = 0; i < info.parameters.size(); ++i) {
        writable(info.parameters[i].name, "parameter " + std::to_string(i) + " name");
        writable(info.parameters[i].unit, "parameter " + std::to_string(i) + " unit");
    }

    std::string b = "# stripview results, CSV form (docs/results-format.md)\n# field,name,unit\n";
    for (const FieldInfo& f : info.fields) b += "# field," + f.name + "," + f.unit + "\n";
    b += "# plate_type,name,pitch,length,height,thickness,window_length,window_height\n";
    for (const PlateType& p : info.types) {
        b += "# plate_type," + p.name;
        for (double v : {p.pitch, p.length, p.height, p.thickness, p.windowLength, p.windowHeight})
            b += "," + shortest(v);
        b += "\n";
    }
    if (!info.bodyTypes.empty()) {
        b += "# body_type,name,kind,... (pin: length,x0,y0,x1,y1,...; sheave: cone_half_angle,inner_radius,"
             "outer_radius,hub_radius,hub_length; mesh: vertex_count,x0,y0,z0,...,i0,j0,k0,...)\n";
        for (const BodyType& t : info.bodyTypes) {
            b += "# body_type," + t.name + "," + bodyKindName(t.kind);
            if (t.kind == BodyKind::Pin) {
                b += "," + shortest(t.length);
                for (const glm::dvec2& p : t.outline) b += "," + shortest(p.x) + "," + shortest(p.y);
            } else if (t.kind == BodyKind::Sheave) {
                for (double v : {t.coneHalfAngle, t.innerRadius, t.outerRadius, t.hubRadius, t.hubLength})
                    b += "," + shortest(v);
            } else {
                b += "," + std::to_string(t.vertices.size());
                for (const glm::vec3& v : t.vertices)
                    for (int c = 0; c < 3; ++c) b += "," + shortest(double(v[c]));  // exact: float -> double
                for (uint32_t i : t.triangles) b += "," + std::to_string(i);
            }
            b += "\n";
        }
    }
    if (info.bodiesHaveField) b += "# body_field,name,unit\n# body_field," + info.bodyField.name + "," + info.bodyField.unit + "\n";
    if (!info.parameters.empty()) {
        b += "# param,name,value,unit\n";
        for (const RunParameter& r : info.parameters) b += "# param," + r.name + "," + shortest(r.value) + "," + r.unit + "\n";
    }
    b += "frame_time,plate,type";
    for (int c = 0; c < kFirstOptional; ++c) b += std::string(",") + kStateColumns[c];
    for (const FieldInfo& f : info.fields)
        for (const char* part : kFieldParts) b += "," + (oneField ? std::string() : f.name + ".") + part;
    b += "\n";

    const size_t frames = info.frameCount(), bodies = info.bodyCount();
    const size_t steps = bodies ? 2 * frames : frames;  // the plate table, then the body table
    writeAtomically(path, [&](const PutBytes& put) {
        put(b);
        std::vector<StripState> states;
        std::vector<std::string> rows(info.plateCount());
        for (size_t k = 0; k < frames; ++k) {
            readFrameForWriting(source, k, states, path);
            const std::string time = shortest(info.frameTimes[k]);
            for (size_t i = 0; i < states.size(); ++i) {
                std::string& r = rows[i];
                r = time + "," + std::to_string(i) + "," + std::to_string(info.plateType[i]);
                for (int c = 0; c < kStateCount; ++c) r += "," + shortest(get(states[i], c));
            }
            for (size_t f = 1; f < info.fieldCount(); ++f) {
                readFrameForWriting(source, k, states, path, f);
                for (size_t i = 0; i < states.size(); ++i)
                    for (double v : {states[i].f0, states[i].g0, states[i].f1, states[i].g1}) rows[i] += "," + shortest(v);
            }
            b.clear();
            for (const std::string& r : rows) b += r + "\n";
            put(b);
            if (progress) progress(k + 1, steps);
        }
        if (!bodies) return;
        b = "frame_time,body,type,x,y,z,qw,qx,qy,qz";
        b += info.bodiesHaveField ? ",field\n" : "\n";
        put(b);
        std::vector<BodyPose> poses;
        for (size_t k = 0; k < frames; ++k) {
            readBodiesForWriting(source, k, poses, path);
            const std::string time = shortest(info.frameTimes[k]);
            b.clear();
            for (size_t j = 0; j < poses.size(); ++j) {
                const BodyPose& p = poses[j];
                b += time + "," + std::to_string(j) + "," + std::to_string(info.bodyType[j]);
                for (double v : {p.position.x, p.position.y, p.position.z, p.orientation.w, p.orientation.x,
                                 p.orientation.y, p.orientation.z})
                    b += "," + shortest(v);
                if (info.bodiesHaveField) b += "," + shortest(p.field);
                b += "\n";
            }
            put(b);
            if (progress) progress(frames + k + 1, steps);
        }
    }, options);
}

}  // namespace stripview
