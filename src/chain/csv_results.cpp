#include "chain/csv_results.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "chain/results_file.hpp"
#include "io/input_file.hpp"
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

void split(Sv line, std::vector<Sv>& out) {
    out.clear();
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

std::string shortest(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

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

    // The field is a view into a NUL-terminated text and is followed by ',', a space, a line
    // end or the NUL, none of which continues a number, so strtod stops at its end.
    double number(Sv field, const std::string& column) const {
        if (field.empty()) failAt(column, "empty, expected a number");
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(field.data(), &end);
        if (end != field.data() + field.size()) failAt(column, quoted(field) + " is not a number");
        if (errno == ERANGE && std::isinf(v)) failAt(column, quoted(field) + " is out of range");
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

// The reader's stages, one line at a time: the '#' lines (plate types and the field), the
// column names, then the rows. Rows of the first frame are gathered until it ends (its row
// count is the plate count); later ones go straight into `states`, lineOf tracking which
// plates the current frame listed.
class CsvReader {
public:
    explicit CsvReader(const std::string& name) : P{name} {}

    void line(Sv text) {
        ++P.line;
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
        text = trim(text);
        if (text.empty()) return;
        if (text.front() == '#') return metaLine(text.substr(1));
        split(text, f_);
        if (!haveHeader_) return header();
        row();
    }

    std::unique_ptr<MemorySource> finish() {
        if (!haveHeader_) throw FormatError(P.name + ": no column names and no data (see docs/results-format.md)");
        if (info_.frameTimes.empty()) throw FormatError(P.name + ": no data rows");
        closeFrame();
        validateChainInfo(info_, P.name);
        return std::make_unique<MemorySource>(std::move(info_), std::move(states_));
    }

private:
    struct Row {
        uint64_t plate, type;
        StripState s;
        size_t line;
    };

    // "# plate_type,..." and "# field,..." lines; any other '#' line is a comment.
    void metaLine(Sv text) {
        split(text, f_);
        const bool isType = f_[0] == "plate_type", isField = f_[0] == "field";
        if (!isType && !isField) return;
        if (haveHeader_) P.fail(std::string(f_[0]) + " lines must come before the column names");
        if (isType) return plateType();
        const char* const legend[] = {"name", "unit"};
        if (isLegend(f_, legend, 2)) return;
        if (f_.size() != 3) P.fail("field: expected 3 fields (field,name,unit), got " + std::to_string(f_.size()));
        if (haveField_) P.fail("a second field line");
        haveField_ = true;
        info_.fields[0].name = std::string(f_[1]);
        info_.fields[0].unit = std::string(f_[2]);
    }

    void plateType() {
        if (isLegend(f_, kTypeFields, 7)) return;
        if (f_.size() != 8)
            P.fail("plate_type: expected 8 fields (plate_type,name,pitch,length,height,thickness,"
                   "window_length,window_height), got " + std::to_string(f_.size()));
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

    void header() {
        haveHeader_ = true;
        if (info_.types.empty()) P.fail("no '# plate_type,...' line before the column names (see docs/results-format.md)");
        column_.assign(f_.size(), 0);
        int stateColumn[kStateCount];
        std::fill(std::begin(stateColumn), std::end(stateColumn), -1);
        int fixed[3] = {-1, -1, -1};
        const char* const fixedNames[3] = {"frame_time", "plate", "type"};
        for (size_t i = 0; i < f_.size(); ++i) {
            int* slot = nullptr;
            for (int k = 0; k < 3; ++k)
                if (f_[i] == fixedNames[k]) slot = &fixed[k], column_[i] = k - 3;
            for (int k = 0; k < kStateCount; ++k)
                if (f_[i] == kStateColumns[k]) slot = &stateColumn[k], column_[i] = k;
            if (!slot)
                P.fail("unknown column " + quoted(f_[i]) +
                       " (columns: frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1, optional f0,g0,f1,g1)");
            if (*slot >= 0) P.fail("column " + printable(f_[i]) + " appears twice");
            *slot = int(i);
        }
        for (int k = 0; k < 3; ++k)
            if (fixed[k] < 0) P.fail(std::string("missing column ") + fixedNames[k]);
        for (int k = 0; k < kFirstOptional; ++k)
            if (stateColumn[k] < 0) P.fail(std::string("missing column ") + kStateColumns[k]);
    }

    // One data row: its fields parsed, then placed in its frame.
    void row() {
        if (f_.size() != column_.size())
            P.fail("expected " + std::to_string(column_.size()) + " fields, got " + std::to_string(f_.size()));
        double time = 0;
        uint64_t plate = 0, type = 0;
        StripState s;
        s.A = s.B = glm::dvec3(0);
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
            }
        } else if (time < times.back()) {
            P.failAt("frame_time", "time " + shortest(time) + " is before the previous frame's " + shortest(times.back()) +
                                       " (rows are grouped by frame, times increasing)");
        }
        if (times.size() == 1) {
            first_.push_back({plate, type, s, P.line});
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
    }

    void closeFrame() {
        if (info_.frameTimes.empty()) return;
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
        }
        first_.clear();
        P.line = now;
    }

    Parser P;
    ChainInfo info_;
    bool haveField_ = false, haveHeader_ = false;
    std::vector<int> column_;  // per field of a row: -3 frame_time, -2 plate, -1 type, else state index
    std::vector<Sv> f_;
    std::vector<Row> first_;
    std::vector<StripState> states_;
    std::vector<size_t> lineOf_;
    size_t frameLine_ = 0;  // first line of the current frame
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

bool hasExtension(const std::string& path, const std::string& ext) {
    if (path.size() < ext.size() + 1 || path[path.size() - ext.size() - 1] != '.') return false;
    for (size_t i = 0; i < ext.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(path[path.size() - ext.size() + i])) != ext[i]) return false;
    return true;
}

std::unique_ptr<FrameSource> openResults(const std::string& path) {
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
    writable(info.fields[0].name, "field name");
    writable(info.fields[0].unit, "field unit");
    for (size_t t = 0; t < info.types.size(); ++t) writable(info.types[t].name, "plate type " + std::to_string(t) + " name");

    std::string b = "# stripview results, CSV form (docs/results-format.md)\n# field,name,unit\n";
    b += "# field," + info.fields[0].name + "," + info.fields[0].unit + "\n";
    b += "# plate_type,name,pitch,length,height,thickness,window_length,window_height\n";
    for (const PlateType& p : info.types) {
        b += "# plate_type," + p.name;
        for (double v : {p.pitch, p.length, p.height, p.thickness, p.windowLength, p.windowHeight})
            b += "," + shortest(v);
        b += "\n";
    }
    b += "frame_time,plate,type";
    for (const char* c : kStateColumns) b += std::string(",") + c;
    b += "\n";

    writeAtomically(path, [&](const PutBytes& put) {
        put(b);
        std::vector<StripState> states;
        for (size_t k = 0; k < info.frameCount(); ++k) {
            readFrameForWriting(source, k, states, path);
            b.clear();
            const std::string time = shortest(info.frameTimes[k]);
            for (size_t i = 0; i < states.size(); ++i) {
                b += time + "," + std::to_string(i) + "," + std::to_string(info.plateType[i]);
                for (int c = 0; c < kStateCount; ++c) b += "," + shortest(get(states[i], c));
                b += "\n";
            }
            put(b);
            if (progress) progress(k + 1, info.frameCount());
        }
    }, options);
}

}  // namespace stripview
