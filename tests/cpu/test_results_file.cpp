// The .svr results file: round trip precision, reading one frame at a time, and every kind
// of bad input giving one FormatError that names the file, frame, plate and field.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "chain/memory_source.hpp"
#include "chain/results_file.hpp"
#include "support/temp_dir.hpp"
#include "support/files.hpp"

using namespace stripview;
using stripview::test::exists;
using stripview::test::readFile;

namespace {

ChainInfo twoTypes(size_t plates, size_t frames) {
    ChainInfo info;
    PlateType outer;
    outer.name = "outer";
    PlateType inner = outer;
    inner.name = "inner";
    inner.pitch = 0.0081;
    inner.length = 0.0129;
    info.types = {outer, inner};
    for (size_t i = 0; i < plates; ++i) info.plateType.push_back(uint32_t(i % 3 == 0));
    for (size_t k = 0; k < frames; ++k) info.frameTimes.push_back(0.25 + 1e-3 * double(k));
    return info;
}

// A plate of the chain: chord anywhere within 0.2 m of the origin, strain of +-(0.5..1.5)e-4,
// twist and slopes of simulation size, and a field in MPa.
StripState randomState(std::mt19937_64& rng, double pitch, double* strain = nullptr) {
    std::uniform_real_distribution<double> u(-1, 1);
    const glm::dvec3 M(0.2 * u(rng), 0.2 * u(rng), 0.02 * u(rng));
    const double a = M_PI * u(rng), tilt = 0.05 * u(rng);
    const glm::dvec3 tau = glm::normalize(glm::dvec3(std::cos(a), std::sin(a), tilt));
    const double e = (u(rng) < 0 ? -1 : 1) * (1e-4 + 0.5e-4 * u(rng));
    if (strain) *strain = e;
    const double L = pitch * (1 + e);
    StripState s;
    s.A = M - 0.5 * L * tau;
    s.B = M + 0.5 * L * tau;
    const double phim = M_PI * u(rng);
    s.phi0 = phim + 1e-4 * u(rng);
    s.phi1 = phim + 1e-4 * u(rng);
    s.du0 = 1e-4 * u(rng);
    s.du1 = 1e-4 * u(rng);
    s.f0 = 300 * u(rng);
    s.g0 = 50 * u(rng);
    s.f1 = 300 * u(rng);
    s.g1 = 50 * u(rng);
    return s;
}

MemorySource randomChain(size_t plates, size_t frames, uint64_t seed, std::vector<double>* strains = nullptr) {
    ChainInfo info = twoTypes(plates, frames);
    std::mt19937_64 rng(seed);
    std::vector<StripState> states;
    for (size_t k = 0; k < frames; ++k)
        for (size_t i = 0; i < plates; ++i) {
            double e = 0;
            states.push_back(randomState(rng, info.types[info.plateType[i]].pitch, &e));
            if (strains) strains->push_back(e);
        }
    return MemorySource(info, states);
}

// A valid version 3 file of 3 plates, 4 frames, 2 types ("outer", "inner"), one field, no
// bodies and no parameters, as bytes, and where each header field starts (computed from the
// layout in docs/results-format.md: magic, version, state, the published frame count and its
// complement, version 1's header up to the frame times with the capacity where the frame
// count was, then the field count, the field "stress" [MPa], 0 body types, 0 bodies, the body
// field flag 0, the parameter count 0).
struct Small {
    std::string bytes;
    size_t version = 8, stateFlag = 12, published = 16, complement = 24, typeCount = 32, type0Name = 36,
           type0Pitch = 45, type1Name = 93, type1Pitch = 102, type1Thickness = 102 + 24, plateCount = 150,
           indices = 158, frameCount = 170 /* the capacity */, times = 178, fieldCount = 210, fieldName = 214,
           fieldUnit = 224, bodyTypeCount = 231, bodyCount = 235, bodyFieldFlag = 243, parameterCount = 247,
           header = 251;
    size_t frameBytes = 3 * 68;
    // A plate's kinematics record (52 bytes) and its field 0 record (16 bytes) in a frame.
    size_t state(size_t frame, size_t plate) const { return header + frame * frameBytes + plate * 52; }
    size_t field(size_t frame, size_t plate) const { return header + frame * frameBytes + 3 * 52 + plate * 16; }
};

Small smallFile() {
    MemorySource src = randomChain(3, 4, 7);
    const test::TempDir tmp;
    const std::string dir = tmp.path;
    writeResults(dir + "/small.svr", src);
    Small s;
    s.bytes = readFile(dir + "/small.svr");
    return s;
}

template <class T>
void poke(std::string& b, size_t at, T v) {
    std::memcpy(&b[at], &v, sizeof v);  // the tests run on little-endian hosts, as the file is
}
// The published frame count and its complement (they must agree).
void publish(std::string& b, uint64_t frames) {
    poke(b, 16, frames);
    poke(b, 24, ~frames);
}

ReadAt memoryReader(const std::string& bytes, size_t* bytesRead = nullptr, size_t* calls = nullptr,
                    uint64_t* lastOffset = nullptr) {
    return [&bytes, bytesRead, calls, lastOffset](uint64_t offset, void* dst, size_t n) -> size_t {
        if (offset >= bytes.size()) return 0;
        const size_t k = std::min<uint64_t>(n, bytes.size() - offset);
        std::memcpy(dst, bytes.data() + offset, k);
        if (bytesRead) *bytesRead += k;
        if (calls) ++*calls;
        if (lastOffset) *lastOffset = offset;
        return k;
    };
}

std::unique_ptr<ResultsFile> openBytes(const std::string& bytes) {
    return ResultsFile::open(memoryReader(bytes), bytes.size(), "chain.svr");
}

// Opening `bytes` fails with one line that contains every one of `parts`.
void expectFormatError(const std::string& bytes, std::initializer_list<std::string> parts) {
    try {
        openBytes(bytes);
        ADD_FAILURE() << "opened without an error";
    } catch (const FormatError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("chain.svr: ", 0), 0u) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        for (const std::string& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' in: " << m;
    }
}

}  // namespace

TEST(ResultsFile, SmallFileLayoutIsAsDocumented) {
    const Small s = smallFile();
    const auto f = openBytes(s.bytes);
    EXPECT_EQ(f->headerBytes(), s.header);
    EXPECT_EQ(f->frameBytes(), s.frameBytes);
    EXPECT_EQ(s.bytes.size(), s.header + 4 * s.frameBytes);
    EXPECT_EQ(s.bytes.substr(0, 8), "STRIPVWR");
    EXPECT_EQ(s.bytes.substr(s.type0Name + 4, 5), "outer");
    EXPECT_EQ(s.bytes.substr(s.type1Name + 4, 5), "inner");
    double pitch;
    std::memcpy(&pitch, &s.bytes[s.type1Pitch], 8);
    EXPECT_EQ(pitch, 0.0081);
    uint32_t version = 0, fieldCount = 0, bodyTypes = 9, flag = 9, state = 9, parameters = 9;
    uint64_t bodies = 9, published = 0, complement = 0, capacity = 0;
    std::memcpy(&state, &s.bytes[s.stateFlag], 4);
    std::memcpy(&published, &s.bytes[s.published], 8);
    std::memcpy(&complement, &s.bytes[s.complement], 8);
    std::memcpy(&capacity, &s.bytes[s.frameCount], 8);
    std::memcpy(&parameters, &s.bytes[s.parameterCount], 4);
    EXPECT_EQ(state, 0u);
    EXPECT_EQ(published, 4u);
    EXPECT_EQ(complement, ~uint64_t(4));
    EXPECT_EQ(capacity, 4u);
    EXPECT_EQ(parameters, 0u);
    std::memcpy(&version, &s.bytes[s.version], 4);
    std::memcpy(&fieldCount, &s.bytes[s.fieldCount], 4);
    std::memcpy(&bodyTypes, &s.bytes[s.bodyTypeCount], 4);
    std::memcpy(&bodies, &s.bytes[s.bodyCount], 8);
    std::memcpy(&flag, &s.bytes[s.bodyFieldFlag], 4);
    EXPECT_EQ(version, 3u);
    EXPECT_EQ(fieldCount, 1u);
    EXPECT_EQ(bodyTypes, 0u);
    EXPECT_EQ(bodies, 0u);
    EXPECT_EQ(flag, 0u);
    EXPECT_EQ(s.bytes.substr(s.fieldName + 4, 6), "stress");
    EXPECT_EQ(s.bytes.substr(s.fieldUnit + 4, 3), "MPa");
    EXPECT_EQ(f->info().fields[0].unit, "MPa");
    EXPECT_EQ(f->info().version, 3u);
    EXPECT_FALSE(f->growing());
    EXPECT_EQ(resultsFileBytes(f->info()), s.bytes.size());
    // Frame 2, plate 1 at its documented offsets: midpoint x (f64) and f1 of field 0 (f32).
    std::vector<StripState> states;
    f->readFrame(2, states);
    double mx;
    float f1;
    std::memcpy(&mx, &s.bytes[s.state(2, 1)], 8);
    std::memcpy(&f1, &s.bytes[s.field(2, 1) + 8], 4);
    EXPECT_EQ(mx, (states[1].A.x + states[1].B.x) / 2);
    EXPECT_EQ(double(f1), states[1].f1);
}

TEST(ResultsFile, RoundTripKeepsAStrainOf1e4ToOnePercentAtChainPositions) {
    std::vector<double> strains;
    MemorySource src = randomChain(400, 30, 1, &strains);
    const test::TempDir tmp;
    const std::string dir = tmp.path, path = dir + "/chain.svr";
    size_t progressCalls = 0;
    writeResults(path, src, [&](size_t done, size_t total) {
        EXPECT_EQ(total, 30u);
        EXPECT_EQ(done, ++progressCalls);
    });
    EXPECT_EQ(progressCalls, 30u);
    EXPECT_FALSE(exists(path + ".tmp"));

    const auto f = ResultsFile::open(path);
    const ChainInfo& a = src.info();
    const ChainInfo& b = f->info();
    ASSERT_EQ(b.types.size(), 2u);
    for (size_t t = 0; t < 2; ++t) {
        EXPECT_EQ(b.types[t].name, a.types[t].name);
        EXPECT_EQ(b.types[t].pitch, a.types[t].pitch);
        EXPECT_EQ(b.types[t].length, a.types[t].length);
        EXPECT_EQ(b.types[t].height, a.types[t].height);
        EXPECT_EQ(b.types[t].thickness, a.types[t].thickness);
        EXPECT_EQ(b.types[t].windowLength, a.types[t].windowLength);
        EXPECT_EQ(b.types[t].windowHeight, a.types[t].windowHeight);
    }
    EXPECT_EQ(b.plateType, a.plateType);
    EXPECT_EQ(b.frameTimes, a.frameTimes);
    EXPECT_EQ(b.fields[0].name, a.fields[0].name);

    std::vector<StripState> in, out;
    double worst = 0;
    for (size_t k : {29u, 0u, 17u, 3u}) {  // any order: each read is on its own
        src.readFrame(k, in);
        f->readFrame(k, out);
        ASSERT_EQ(out.size(), 400u);
        EXPECT_TRUE(findInvalidPlates(out).empty());
        for (size_t i = 0; i < 400; ++i) {
            const StripState &s = in[i], &r = out[i];
            const double l = a.types[a.plateType[i]].pitch;
            const double e = strains[k * 400 + i];
            const double eStored = glm::length(s.B - s.A) / l - 1;
            const double eRead = glm::length(r.B - r.A) / l - 1;
            ASSERT_NEAR(eStored, e, 1e-10);
            ASSERT_NEAR(eRead, eStored, 0.01 * std::fabs(eStored)) << "frame " << k << " plate " << i;
            worst = std::max(worst, std::fabs(eRead / eStored - 1));
            // Zoom 100 (the renderer's) of the read state against the stored one.
            const StripFrame<double> zs = prepareStrip(s, l, 100), zr = prepareStrip(r, l, 100);
            ASSERT_NEAR(zr.chord.L / l - 1, zs.chord.L / l - 1, 0.01 * std::fabs(zs.chord.L / l - 1));
            ASSERT_NEAR(zr.dphi, zs.dphi, 0.01 * std::fabs(zs.dphi) + 1e-12);
            EXPECT_LT(glm::length(zr.M - zs.M), 1e-15);
            EXPECT_NEAR(r.du0, s.du0, 1e-7 * std::fabs(s.du0));
            EXPECT_NEAR(r.du1, s.du1, 1e-7 * std::fabs(s.du1));
            EXPECT_NEAR(r.f0, s.f0, 1e-7 * std::fabs(s.f0));
            EXPECT_NEAR(r.g1, s.g1, 1e-7 * std::fabs(s.g1));
        }
    }
    // float32 chord components: about 1e-3 of the strain, far inside the 1 %.
    EXPECT_LT(worst, 2e-3);
}

TEST(ResultsFile, ReadingFrameKReadsOnlyThatFrame) {
    MemorySource src = randomChain(1000, 50, 2);
    const test::TempDir tmp;
    const std::string dir = tmp.path, path = dir + "/chain.svr";
    writeResults(path, src);
    const std::string bytes = readFile(path);
    size_t read = 0, calls = 0;
    uint64_t last = 0;
    const auto f = ResultsFile::open(memoryReader(bytes, &read, &calls, &last), bytes.size(), "chain.svr");
    EXPECT_EQ(read, f->headerBytes()) << "open reads the header, no frame";
    EXPECT_EQ(f->frameBytes(), 1000u * 68);
    const auto onDisk = ResultsFile::open(path);
    std::vector<StripState> a, b;
    for (size_t k : {37u, 0u, 49u}) {
        read = calls = 0;
        f->readFrame(k, a);
        EXPECT_EQ(calls, 1u);
        EXPECT_EQ(read, f->frameBytes());
        EXPECT_EQ(last, f->frameOffset(k));
        onDisk->readFrame(k, b);
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof a[i]), 0);
    }
    EXPECT_THROW(f->readFrame(50, a), std::out_of_range);
}

TEST(ResultsFile, AFailedWriteLeavesNoFileAndKeepsTheOldOne) {
    // A source whose frame 3 fails to read, as a broken input would.
    struct Failing : FrameSource {
        MemorySource inner = randomChain(5, 6, 3);
        const ChainInfo& info() const override { return inner.info(); }
        void readPlates(size_t k, size_t, std::vector<StripState>& out) override {
            if (k == 3) throw FormatError("in.csv: line 40: broken");
            inner.readFrame(k, out);
        }
    } failing;
    const test::TempDir tmp;
    const std::string dir = tmp.path, path = dir + "/out.svr";
    EXPECT_THROW(writeResults(path, failing), FormatError);
    EXPECT_FALSE(exists(path));
    EXPECT_FALSE(exists(path + ".tmp"));

    std::ofstream(path) << "old";
    EXPECT_THROW(writeResults(path, failing), FormatError);
    EXPECT_EQ(readFile(path), "old");
    EXPECT_FALSE(exists(path + ".tmp"));
}

TEST(ResultsFile, WriteErrorsNameThePath) {
    MemorySource src = randomChain(2, 2, 4);
    try {
        writeResults("/nonexistent-dir/x.svr", src);
        ADD_FAILURE();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.svr"), std::string::npos) << e.what();
    }
}

TEST(ResultsFile, WriterRejectsNumbersBeyondFloat32AndInvalidChains) {
    ChainInfo info = twoTypes(3, 2);
    std::vector<StripState> states(6, restState(0.0087));
    states[4].du0 = 1e39;  // frame 1, plate 1
    MemorySource big(info, states);
    const test::TempDir tmp;
    const std::string dir = tmp.path, path = dir + "/out.svr";
    try {
        writeResults(path, big);
        ADD_FAILURE();
    } catch (const FormatError& e) {
        EXPECT_NE(std::string(e.what()).find("frame 1, plate 1: du0"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(exists(path));
    info.types[1].pitch = 0;
    MemorySource bad(info, std::vector<StripState>(6));
    try {
        writeResults(path, bad);
        ADD_FAILURE();
    } catch (const FormatError& e) {
        EXPECT_NE(std::string(e.what()).find("plate type 1 (inner): pitch is 0, must be > 0"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(exists(path));
}

TEST(ResultsFile, NonFiniteStatesAreWrittenAndReportedPerPlate) {
    ChainInfo info = twoTypes(4, 3);
    std::vector<StripState> states(12, restState(0.0087));
    states[4 * 2 + 3].phi1 = std::nan("");  // frame 2, plate 3
    states[4 * 1 + 0].g1 = -INFINITY;       // frame 1, plate 0
    states[4 * 1 + 2].B.y = INFINITY;       // frame 1, plate 2
    MemorySource src(info, states);
    const test::TempDir tmp;
    const std::string dir = tmp.path, path = dir + "/chain.svr";
    writeResults(path, src);
    const auto f = ResultsFile::open(path);
    std::vector<StripState> out;
    f->readFrame(0, out);
    EXPECT_TRUE(findInvalidPlates(out).empty());
    f->readFrame(2, out);
    auto bad = findInvalidPlates(out);
    ASSERT_EQ(bad.size(), 1u);
    EXPECT_EQ(describeIssue(f->name(), 2, bad[0]), path + ": frame 2, plate 3: phi1 is NaN");
    EXPECT_EQ(out[3].phi0, 0.0) << "the rest of the plate is as stored";
    f->readFrame(1, out);
    bad = findInvalidPlates(out);
    ASSERT_EQ(bad.size(), 2u);
    EXPECT_EQ(describeIssue("x", 1, bad[0]), "x: frame 1, plate 0: g1 is -Inf");
    EXPECT_EQ(bad[1].plate, 2u);  // B.y = Inf is stored as midpoint and chord: A.y reads as NaN
    EXPECT_LT(glm::length(out[1].A - states[5].A), 1e-9) << "other plates of the frame read normally";
}

TEST(ResultsFile, CorruptStateValuesNameFramePlateAndField) {
    Small s = smallFile();
    poke(s.bytes, s.state(2, 1) + 40, std::nanf(""));  // the phi1 - phi0 float
    poke(s.bytes, s.state(3, 2) + 0, INFINITY * 1.0);   // midpoint x
    poke(s.bytes, s.field(0, 0) + 4, -INFINITY);        // g0
    const auto f = openBytes(s.bytes);
    std::vector<StripState> out;
    const std::pair<size_t, std::string> expected[] = {{0, "chain.svr: frame 0, plate 0: g0 is -Inf"},
                                                       {1, ""},
                                                       {2, "chain.svr: frame 2, plate 1: phi1 is NaN"},
                                                       {3, "chain.svr: frame 3, plate 2: A.x is Inf"}};
    for (const auto& [k, message] : expected) {
        f->readFrame(k, out);
        const auto bad = findInvalidPlates(out);
        ASSERT_EQ(bad.size(), message.empty() ? 0u : 1u) << k;
        if (!message.empty()) {
            EXPECT_EQ(describeIssue(f->name(), k, bad[0]), message);
        }
    }
}

TEST(ResultsFile, WrongMagicAndVersion) {
    Small s = smallFile();
    std::string b = s.bytes;
    b[3] = 'X';
    expectFormatError(b, {"not a stripview results file", "magic"});
    b = s.bytes;
    poke(b, s.version, uint32_t(4));
    expectFormatError(b, {"unknown version 4", "reads versions 1 to 3"});
    expectFormatError("a,b,c\n1,2,3\n", {"magic"});
}

TEST(ResultsFile, EveryTruncationIsAFormatError) {
    const Small s = smallFile();
    for (size_t n = 0; n < s.bytes.size(); ++n) {
        SCOPED_TRACE(n);
        try {
            openBytes(s.bytes.substr(0, n));
            ADD_FAILURE() << "opened a file truncated to " << n << " bytes";
        } catch (const FormatError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("chain.svr: "), std::string::npos);
            EXPECT_NE(m.find("truncated"), std::string::npos) << m;
        }
    }
    expectFormatError(s.bytes.substr(0, 100), {"plate type count 2 does not fit the file (100 bytes; truncated"});
    expectFormatError(s.bytes.substr(0, 20), {"truncated header: frame count needs 20 bytes at offset 12"});
    expectFormatError(s.bytes.substr(0, 210), {"truncated header: field count needs 4 bytes at offset 210"});
    expectFormatError(s.bytes.substr(0, 214), {"field count 1 does not fit the file (214 bytes; truncated"});
    expectFormatError(s.bytes.substr(0, s.header + 2 * s.frameBytes + 10),
                      {"truncated", "frame 2 is incomplete"});
    expectFormatError(s.bytes + "12345", {"5 bytes after the last frame", "counts disagree with the file size"});
}

TEST(ResultsFile, CountsThatDoNotFitOrOverflow) {
    const Small s = smallFile();
    std::string b = s.bytes;
    poke(b, s.plateCount, uint64_t(1) << 40);
    expectFormatError(b, {"plate count 1099511627776 does not fit the file"});
    b = s.bytes;
    poke(b, s.plateCount, uint64_t(0));
    expectFormatError(b, {"no plates"});
    b = s.bytes;
    poke(b, s.frameCount, uint64_t(1) << 62);
    publish(b, uint64_t(1) << 62);
    expectFormatError(b, {"counts overflow", "exceed 2^63"});
    b = s.bytes;
    poke(b, s.frameCount, uint64_t(1) << 55);
    publish(b, uint64_t(1) << 55);
    expectFormatError(b, {"frame capacity 36028797018963968 does not fit the file"});
    b = s.bytes;
    publish(b, 0);
    expectFormatError(b, {"no frames"});
    b = s.bytes;
    publish(b, 5);  // more than the time table has room for
    expectFormatError(b, {"frame count 5 is beyond the frame capacity 4"});
    b = s.bytes;
    poke(b, s.complement, uint64_t(3));
    expectFormatError(b, {"the frame count and its check disagree"});
    b = s.bytes;
    poke(b, s.stateFlag, uint32_t(2));
    expectFormatError(b, {"state 2, must be 0 (complete) or 1 (being written)"});
    b = s.bytes;
    poke(b, s.parameterCount, uint32_t(5000));
    expectFormatError(b, {"parameter count 5000 is beyond the bound of 1024"});
    b = s.bytes;
    poke(b, s.parameterCount, uint32_t(1000));
    expectFormatError(b, {"parameter count 1000 does not fit the file"});
    b = s.bytes;
    poke(b, s.typeCount, uint32_t(0xffffffff));
    expectFormatError(b, {"plate type count 4294967295 does not fit"});
    b = s.bytes;
    poke(b, s.typeCount, uint32_t(0));
    expectFormatError(b, {"no plate types"});
    b = s.bytes;
    poke(b, s.fieldName, uint32_t(5000));
    expectFormatError(b, {"field 0 name is 5000 bytes long"});
    b = s.bytes;
    poke(b, s.type0Name, uint32_t(0x7fffffff));
    expectFormatError(b, {"plate type 0 name is 2147483647 bytes long"});
    // A size beyond what a ReadAt can describe safely.
    EXPECT_THROW(ResultsFile::open(memoryReader(s.bytes), ~uint64_t(0), "chain.svr"), FormatError);
}

TEST(ResultsFile, FrameTimesMustBeFiniteAndIncreasing) {
    const Small s = smallFile();
    std::string b = s.bytes;
    double t1;
    std::memcpy(&t1, &b[s.times + 8], 8);
    poke(b, s.times + 16, t1);
    expectFormatError(b, {"frame 2: time", "is not after frame 1", "increase strictly"});
    b = s.bytes;
    poke(b, s.times + 8, std::nan(""));
    expectFormatError(b, {"frame 1: time is nan"});
    b = s.bytes;
    poke(b, s.times + 24, INFINITY * 1.0);
    expectFormatError(b, {"frame 3: time is inf"});
}

TEST(ResultsFile, TypeIndexAndGeometryAreChecked) {
    const Small s = smallFile();
    std::string b = s.bytes;
    poke(b, s.indices + 8, uint32_t(7));
    expectFormatError(b, {"plate 2: type index 7 out of range (2 types)"});
    b = s.bytes;
    poke(b, s.type1Pitch, -1.0);
    expectFormatError(b, {"plate type 1 (inner): pitch is -1, must be > 0"});
    b = s.bytes;
    poke(b, s.type1Thickness, std::nan(""));
    expectFormatError(b, {"plate type 1 (inner): thickness is nan"});
    b = s.bytes;
    poke(b, s.type0Pitch + 8, 0.001);  // length < pitch
    expectFormatError(b, {"plate type 0 (outer): length 0.001 is shorter than the pitch"});
    b = s.bytes;
    poke(b, s.type0Pitch + 32, 0.5);  // window longer than the plate
    expectFormatError(b, {"plate type 0 (outer): window_length 0.5"});
    b = s.bytes;
    b[s.type0Name + 6] = '\n';
    expectFormatError(b, {"plate type 0 name contains a control character"});
}

TEST(ResultsFile, RandomCorruptionNeverCrashes) {
    const Small s = smallFile();
    std::mt19937_64 rng(11);
    std::vector<StripState> out;
    size_t opened = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string b = s.bytes;
        const int flips = 1 + int(rng() % 4);
        for (int i = 0; i < flips; ++i) b[rng() % b.size()] ^= char(1u << (rng() % 8));
        try {
            const auto f = openBytes(b);
            for (size_t k = 0; k < f->info().frameCount(); ++k) {
                f->readFrame(k, out);
                findInvalidPlates(out);
            }
            ++opened;
        } catch (const FormatError& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        }
    }
    EXPECT_GT(opened, 0u) << "flips inside the frames still open";
    EXPECT_LT(opened, 3000u);
}

TEST(ResultsFile, OpenErrors) {
    try {
        ResultsFile::open("/nonexistent/chain.svr");
        ADD_FAILURE();
    } catch (const FormatError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/chain.svr: cannot open", 0), 0u) << e.what();
    }
    const test::TempDir folder;
    EXPECT_THROW(ResultsFile::open(folder.path), FormatError);  // a directory
}

TEST(ResultsFile, AFileThatShrinksAfterOpenIsAFormatError) {
    const Small s = smallFile();
    std::string bytes = s.bytes;
    const auto f = ResultsFile::open(memoryReader(bytes), bytes.size(), "chain.svr");
    bytes.resize(s.header + s.frameBytes + 5);
    std::vector<StripState> out;
    f->readFrame(0, out);
    try {
        f->readFrame(1, out);
        ADD_FAILURE();
    } catch (const FormatError& e) {
        EXPECT_NE(std::string(e.what()).find("chain.svr: frame 1: truncated"), std::string::npos) << e.what();
    }
}
