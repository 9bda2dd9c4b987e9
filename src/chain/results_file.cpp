#include "chain/results_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <algorithm>
#include <iterator>

#include "chain/plate_mesh.hpp"
#include "core/limits.hpp"
#include "io/input_file.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

constexpr uint64_t kMaxBytes = uint64_t(1) << 63;

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// Little-endian by shifts, so the file reads the same on any host.
void putU32(std::string& b, uint32_t v) {
    for (int i = 0; i < 4; ++i) b += char((v >> (8 * i)) & 0xff);
}
void putU64(std::string& b, uint64_t v) {
    for (int i = 0; i < 8; ++i) b += char((v >> (8 * i)) & 0xff);
}
void putF64(std::string& b, double v) {
    uint64_t u;
    std::memcpy(&u, &v, 8);
    putU64(b, u);
}
void putF32(std::string& b, float v) {
    uint32_t u;
    std::memcpy(&u, &v, 4);
    putU32(b, u);
}
void putString(std::string& b, const std::string& s) {
    putU32(b, uint32_t(s.size()));
    b += s;
}

uint32_t getU32(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
uint64_t getU64(const unsigned char* p) { return uint64_t(getU32(p)) | uint64_t(getU32(p + 4)) << 32; }
double getF64(const unsigned char* p) {
    const uint64_t u = getU64(p);
    double v;
    std::memcpy(&v, &u, 8);
    return v;
}
float getF32(const unsigned char* p) {
    const uint32_t u = getU32(p);
    float v;
    std::memcpy(&v, &u, 4);
    return v;
}

const char* const kStateFields[] = {"A.x", "A.y", "A.z", "B.x", "B.y", "B.z", "phi0",
                                    "phi1", "du0", "du1", "f0",  "g0",  "f1",  "g1"};

void stateValues(const StripState& s, double v[14]) {
    const double a[14] = {s.A.x, s.A.y, s.A.z, s.B.x, s.B.y, s.B.z, s.phi0,
                          s.phi1, s.du0, s.du1, s.f0,  s.g0,  s.f1,  s.g1};
    std::memcpy(v, a, sizeof a);
}

// Reads the header field by field; every length is checked against what is left of the file
// before anything is read or allocated.
struct HeaderReader {
    const ReadAt& readAt;
    uint64_t size;
    const std::string& name;
    uint64_t pos = 0;

    uint64_t left() const { return size - pos; }

    [[noreturn]] void truncated(const std::string& what, uint64_t n) const {
        throw FormatError(name + ": truncated header: " + what + " needs " + std::to_string(n) +
                          " bytes at offset " + std::to_string(pos) + ", the file has " +
                          std::to_string(size));
    }
    void read(void* dst, uint64_t n, const std::string& what) {
        if (n > left()) truncated(what, n);
        if (readAt(pos, dst, size_t(n)) != n) truncated(what, n);
        pos += n;
    }
    uint32_t u32(const std::string& what) {
        unsigned char b[4];
        read(b, 4, what);
        return getU32(b);
    }
    uint64_t u64(const std::string& what) {
        unsigned char b[8];
        read(b, 8, what);
        return getU64(b);
    }
    double f64(const std::string& what) {
        unsigned char b[8];
        read(b, 8, what);
        return getF64(b);
    }
    std::string str(const std::string& what) {
        const uint32_t n = u32(what + " length");
        if (n > kMaxStringBytes)
            throw FormatError(name + ": " + what + " is " + std::to_string(n) + " bytes long (at most " +
                              std::to_string(kMaxStringBytes) + ")");
        std::string s(n, '\0');
        read(s.data(), n, what);
        return s;
    }
};

void checkString(const std::string& s, const std::string& what, const std::string& source) {
    if (s.size() > kMaxStringBytes)
        throw FormatError(source + ": " + what + " is " + std::to_string(s.size()) +
                          " bytes long (at most " + std::to_string(kMaxStringBytes) + ")");
    for (unsigned char c : s)
        if (c < 0x20 || c == 0x7f)  // would break the one-line messages and the CSV form
            throw FormatError(source + ": " + what + " contains a control character");
    if (!isValidUtf8(s))  // the .vtp and the messages must stay well-formed text
        throw FormatError(source + ": " + what + " is not valid UTF-8 (" + printable(s, 40) + ")");
}

float toF32(double v, size_t frame, size_t plate, const char* field, const std::string& path) {
    if (std::isfinite(v) && std::fabs(v) > double(FLT_MAX))
        throw FormatError(path + ": frame " + std::to_string(frame) + ", plate " + std::to_string(plate) +
                          ": " + field + " = " + num(v) + " does not fit the file's float32");
    return float(v);
}

// Owns the descriptor shared by the ReadAt of a file-backed ResultsFile.
struct Fd {
    int fd = -1;
    explicit Fd(int f) : fd(f) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

namespace {

// The bound of state value k (kStateFields order): positions, then angles and slopes, then fields.
double boundOf(int k) {
    return k < 6 ? limits::kMaxCoordinate : k < 10 ? limits::kMaxAngle : limits::kMaxField;
}

}  // namespace

bool isDrawable(const StripState& s) {
    double v[14];
    stateValues(s, v);
    for (int k = 0; k < 14; ++k)
        if (!(std::fabs(v[k]) <= boundOf(k))) return false;  // NaN fails too
    return true;
}

std::vector<PlateIssue> findInvalidPlates(const std::vector<StripState>& states) {
    std::vector<PlateIssue> issues;
    for (size_t i = 0; i < states.size(); ++i) {
        double v[14];
        stateValues(states[i], v);
        for (int k = 0; k < 14; ++k)
            if (!(std::fabs(v[k]) <= boundOf(k))) {
                issues.push_back({uint32_t(i), kStateFields[k], v[k]});
                break;
            }
    }
    return issues;
}

std::string describeIssue(const std::string& source, size_t frame, const PlateIssue& issue) {
    std::string what = std::isnan(issue.value) ? "NaN" : std::isinf(issue.value) ? (issue.value > 0 ? "Inf" : "-Inf") : "";
    if (what.empty()) {  // finite but past its bound (core/limits.hpp)
        char buf[64];
        const int k = int(std::find_if(std::begin(kStateFields), std::end(kStateFields),
                                       [&](const char* f) { return f == issue.field; }) - std::begin(kStateFields));
        std::snprintf(buf, sizeof buf, "%.6g, beyond the bound of %g", issue.value, boundOf(k < 14 ? k : 13));
        what = buf;
    }
    return source + ": frame " + std::to_string(frame) + ", plate " + std::to_string(issue.plate) + ": " +
           issue.field + " is " + what;
}

std::string summarizeIssues(const std::string& source, size_t frame, const std::vector<PlateIssue>& issues,
                            size_t shown) {
    if (issues.empty()) return "";
    std::string line = describeIssue(source, frame, issues.front());
    for (size_t i = 1; i < issues.size() && i < shown; ++i)
        line += std::string("; plate ") + std::to_string(issues[i].plate) + ": " + issues[i].field;
    if (issues.size() > shown) line += " and " + std::to_string(issues.size() - shown) + " more plates";
    return line;
}

void validateChainInfo(const ChainInfo& info, const std::string& source) {
    if (info.types.empty()) throw FormatError(source + ": no plate types");
    if (info.plateType.empty()) throw FormatError(source + ": no plates");
    if (info.frameTimes.empty()) throw FormatError(source + ": no frames");
    for (size_t t = 0; t < info.types.size(); ++t) {
        const PlateType& p = info.types[t];
        const std::string what = "plate type " + std::to_string(t);
        checkString(p.name, what + " name", source);
        const std::string where = source + ": " + what + (p.name.empty() ? "" : " (" + printable(p.name) + ")") + ": ";
        try {
            validatePlateType(p);  // the mesh generator's rules: what reads also renders
        } catch (const std::invalid_argument& e) {
            throw FormatError(where + e.what());
        }
    }
    for (size_t i = 0; i < info.plateType.size(); ++i)
        if (info.plateType[i] >= info.types.size())
            throw FormatError(source + ": plate " + std::to_string(i) + ": type index " +
                              std::to_string(info.plateType[i]) + " out of range (" +
                              std::to_string(info.types.size()) + " types)");
    for (size_t k = 0; k < info.frameTimes.size(); ++k) {
        const double t = info.frameTimes[k];
        if (!std::isfinite(t))
            throw FormatError(source + ": frame " + std::to_string(k) + ": time is " + num(t));
        if (k > 0 && !(t > info.frameTimes[k - 1]))
            throw FormatError(source + ": frame " + std::to_string(k) + ": time " + num(t) +
                              " is not after frame " + std::to_string(k - 1) + "'s " +
                              num(info.frameTimes[k - 1]) + " (times must increase strictly)");
    }
    checkString(info.fields[0].name, "field name", source);
    checkString(info.fields[0].unit, "field unit", source);
}

std::unique_ptr<ResultsFile> ResultsFile::open(const std::string& path) {
    uint64_t size = 0;
    std::shared_ptr<Fd> owner;
    try {  // never blocks, regular files only (io/input_file.hpp)
        InputFile in = InputFile::open(path);
        size = in.size();
        owner = std::make_shared<Fd>(in.release());
    } catch (const InputFileError& e) {
        throw FormatError(e.what());
    }
    ReadAt readAt = [owner, path](uint64_t offset, void* dst, size_t n) -> size_t {
        size_t done = 0;
        while (done < n) {
            const ssize_t r = ::pread(owner->fd, static_cast<char*>(dst) + done, n - done,
                                      off_t(offset + done));
            if (r < 0 && errno == EINTR) continue;
            if (r < 0) throw std::runtime_error(path + ": read error: " + std::strerror(errno));
            if (r == 0) break;
            done += size_t(r);
        }
        return done;
    };
    return open(std::move(readAt), size, printable(path));
}

std::unique_ptr<ResultsFile> ResultsFile::open(ReadAt readAt, uint64_t size, std::string name) {
    std::unique_ptr<ResultsFile> file(new ResultsFile());
    file->readAt_ = std::move(readAt);
    file->size_ = size;
    file->name_ = std::move(name);
    const std::string& n = file->name_;
    if (size > kMaxBytes) throw FormatError(n + ": larger than 2^63 bytes");
    HeaderReader h{file->readAt_, size, n};
    ChainInfo& info = file->info_;

    char magic[8];
    h.read(magic, 8, "magic");
    if (std::memcmp(magic, kResultsMagic, 8) != 0)
        throw FormatError(n + ": not a stripview results file (wrong magic; expected \"STRIPVWR\"; a CSV must be named *.csv)");
    const uint32_t version = h.u32("version");
    if (version != kResultsVersion)
        throw FormatError(n + ": unknown version " + std::to_string(version) + " (this stripview reads version " +
                          std::to_string(kResultsVersion) + ")");

    const uint32_t typeCount = h.u32("plate type count");
    if (typeCount == 0) throw FormatError(n + ": no plate types");
    if (typeCount > h.left() / (4 + 48))
        throw FormatError(n + ": plate type count " + std::to_string(typeCount) + " does not fit the file (" +
                          std::to_string(size) + " bytes; truncated, or a corrupt count)");
    info.types.resize(typeCount);
    for (uint32_t t = 0; t < typeCount; ++t) {
        PlateType& p = info.types[t];
        const std::string what = "plate type " + std::to_string(t);
        p.name = h.str(what + " name");
        unsigned char g[48];
        h.read(g, 48, what + " geometry");
        double* fields[] = {&p.pitch, &p.length, &p.height, &p.thickness, &p.windowLength, &p.windowHeight};
        for (int i = 0; i < 6; ++i) *fields[i] = getF64(g + 8 * i);
    }

    const uint64_t plates = h.u64("plate count");
    if (plates == 0) throw FormatError(n + ": no plates");
    if (plates > h.left() / 4)
        throw FormatError(n + ": plate count " + std::to_string(plates) + " does not fit the file (" +
                          std::to_string(size) + " bytes; truncated, or a corrupt count)");
    std::vector<unsigned char> raw(size_t(plates) * 4);
    h.read(raw.data(), raw.size(), "plate type indices");
    info.plateType.resize(size_t(plates));
    for (size_t i = 0; i < plates; ++i) info.plateType[i] = getU32(raw.data() + 4 * i);

    const uint64_t frames = h.u64("frame count");
    if (frames == 0) throw FormatError(n + ": no frames");
    // 68 * plates * frames must not overflow before it is compared with the file size.
    if (plates > kMaxBytes / kStateBytes || frames > (kMaxBytes - h.pos) / (kStateBytes * plates))
        throw FormatError(n + ": counts overflow: " + std::to_string(plates) + " plates x " + std::to_string(frames) +
                          " frames exceed 2^63 bytes");
    if (frames > h.left() / 8)
        throw FormatError(n + ": frame count " + std::to_string(frames) + " does not fit the file (" +
                          std::to_string(size) + " bytes; truncated, or a corrupt count)");
    raw.resize(size_t(frames) * 8);
    h.read(raw.data(), raw.size(), "frame times");
    info.frameTimes.resize(size_t(frames));
    for (size_t k = 0; k < frames; ++k) info.frameTimes[k] = getF64(raw.data() + 8 * k);

    info.version = 1;
    info.fields = {FieldInfo{}};
    info.fields[0].name = h.str("field name");
    info.fields[0].unit = h.str("field unit");
    file->headerBytes_ = h.pos;
    validateChainInfo(info, n);

    const uint64_t frameBytes = file->frameBytes();
    const uint64_t need = frameBytes * frames;  // no overflow: checked above
    const uint64_t have = size - h.pos;
    if (have < need)
        throw FormatError(n + ": truncated: " + std::to_string(frames) + " frames of " + std::to_string(plates) +
                          " plates need " + std::to_string(need) + " bytes after the header, the file has " +
                          std::to_string(have) + " (frame " + std::to_string(have / frameBytes) +
                          " is incomplete)");
    if (have > need)
        throw FormatError(n + ": " + std::to_string(have - need) +
                          " bytes after the last frame (counts disagree with the file size)");
    return file;
}

void ResultsFile::readPlates(size_t frame, size_t field, std::vector<StripState>& out) {
    if (frame >= info_.frameCount())
        throw std::out_of_range(name_ + ": frame " + std::to_string(frame) + " of " +
                                std::to_string(info_.frameCount()));
    if (field >= info_.fieldCount())
        throw std::out_of_range(name_ + ": field " + std::to_string(field) + " of " +
                                std::to_string(info_.fieldCount()));
    const size_t n = size_t(frameBytes());
    buffer_.resize(n);
    if (readAt_(frameOffset(frame), buffer_.data(), n) != n)
        throw FormatError(name_ + ": frame " + std::to_string(frame) + ": truncated (the file shrank?)");
    out.resize(info_.plateCount());
    for (size_t i = 0; i < out.size(); ++i) {
        const unsigned char* p = buffer_.data() + kStateBytes * i;
        const glm::dvec3 M(getF64(p), getF64(p + 8), getF64(p + 16));
        const glm::dvec3 d(getF32(p + 24), getF32(p + 28), getF32(p + 32));
        StripState& s = out[i];
        s.A = M - 0.5 * d;
        s.B = M + 0.5 * d;
        s.phi0 = getF32(p + 36);
        s.phi1 = s.phi0 + double(getF32(p + 40));
        s.du0 = getF32(p + 44);
        s.du1 = getF32(p + 48);
        s.f0 = getF32(p + 52);
        s.g0 = getF32(p + 56);
        s.f1 = getF32(p + 60);
        s.g1 = getF32(p + 64);
    }
}

void readFrameForWriting(FrameSource& source, size_t k, std::vector<StripState>& states,
                         const std::string& destination) {
    source.readFrame(k, states);
    const size_t plates = source.info().plateCount();
    if (states.size() != plates)
        throw std::runtime_error(destination + ": the source gave " + std::to_string(states.size()) +
                                 " states for frame " + std::to_string(k) + ", expected " + std::to_string(plates));
}

uint64_t resultsFileBytes(const ChainInfo& info) {
    uint64_t b = 8 + 4 + 4 + 8 + 8 + 4 + info.fields[0].name.size() + 4 + info.fields[0].unit.size();
    for (const PlateType& p : info.types) b += 4 + p.name.size() + 6 * 8;
    b += 4 * uint64_t(info.plateCount()) + 8 * uint64_t(info.frameCount());
    return b + kStateBytes * uint64_t(info.plateCount()) * uint64_t(info.frameCount());
}

void writeResults(const std::string& path, FrameSource& source,
                  const std::function<void(size_t done, size_t total)>& progress, const OutputOptions& options) {
    const ChainInfo& info = source.info();
    validateChainInfo(info, path);

    std::string b(kResultsMagic, 8);
    putU32(b, kResultsVersion);
    putU32(b, uint32_t(info.types.size()));
    for (const PlateType& p : info.types) {
        putString(b, p.name);
        for (double v : {p.pitch, p.length, p.height, p.thickness, p.windowLength, p.windowHeight}) putF64(b, v);
    }
    putU64(b, info.plateCount());
    for (uint32_t t : info.plateType) putU32(b, t);
    putU64(b, info.frameCount());
    for (double t : info.frameTimes) putF64(b, t);
    putString(b, info.fields[0].name);
    putString(b, info.fields[0].unit);

    checkOutputName(path, options);
    requireFreeSpace(path, resultsFileBytes(info));  // a run of hours must not end at ENOSPC
    writeAtomically(path, [&](const PutBytes& put) {
        put(b);
        std::vector<StripState> states;
        for (size_t k = 0; k < info.frameCount(); ++k) {
            readFrameForWriting(source, k, states, path);
            b.clear();
            for (size_t i = 0; i < states.size(); ++i) {
                const StripState& s = states[i];
                const glm::dvec3 M = (s.A + s.B) * 0.5;
                const glm::dvec3 d = s.B - s.A;
                putF64(b, M.x);
                putF64(b, M.y);
                putF64(b, M.z);
                const std::pair<const char*, double> f32[] = {
                    {"B.x - A.x", d.x}, {"B.y - A.y", d.y}, {"B.z - A.z", d.z}, {"phi0", s.phi0},
                    {"phi1 - phi0", s.phi1 - s.phi0}, {"du0", s.du0}, {"du1", s.du1}, {"f0", s.f0},
                    {"g0", s.g0}, {"f1", s.f1}, {"g1", s.g1}};
                for (const auto& [name, v] : f32) putF32(b, toF32(v, k, i, name, path));
            }
            put(b);
            if (progress) progress(k + 1, info.frameCount());
        }
    }, options);
}

void writeAtomically(const std::string& path, const std::function<void(const PutBytes& put)>& produce,
                     const OutputOptions& options) {
    OutputFile out = OutputFile::create(path, options);  // removes its temporary if produce throws
    produce([&](const std::string& bytes) { out.write(bytes); });
    out.commit();
}

}  // namespace stripview
