// Results format version 2: several fields, rigid bodies, the byte layout read back at the
// documented offsets, one field read in at most two reads, and bad v2 input as one line
// naming file, frame, body or field. And the version 1 file of the last v1 release
// (tests/data/v1-demo.svr) still reads as it did.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "chain/csv_results.hpp"
#include "chain/memory_source.hpp"
#include "chain/results_file.hpp"
#include "support/temp_dir.hpp"
#include "support/v2_chain.hpp"
#include "support/files.hpp"

using namespace stripview;
using stripview::test::readFile;

namespace {

template <class T>
T at(const std::string& b, size_t offset) {
    T v;
    std::memcpy(&v, &b[offset], sizeof v);  // the tests run on little-endian hosts, as the file is
    return v;
}

template <class T>
void pokeV2(std::string& b, size_t offset, T v) {
    std::memcpy(&b[offset], &v, sizeof v);
}

// Offsets in the file of test::v2Chain(), worked out by hand from docs/results-format.md.
struct V2 {
    static constexpr size_t times = 158, fieldCount = 182, field1Name = 203, bodyTypeCount = 237,
                            pin = 241, pinPoints = 259, pinOutline = 263, pinLength = 327, sheave = 335,
                            sheaveGeometry = 355, mesh = 395, meshKind = 404, meshVertices = 408,
                            meshTriangles = 460, meshIndices = 464, bodyCount = 512, bodyIndices = 520,
                            bodyFieldFlag = 536, bodyFieldName = 540, header = 554;
    static constexpr size_t N = 3, C = 3, Nb = 4, frameBytes = (52 + 16 * C) * N + 44 * Nb;  // 476
    static size_t frame(size_t k) { return header + frameBytes * k; }
    static size_t kinematics(size_t k, size_t i) { return frame(k) + 52 * i; }
    static size_t field(size_t k, size_t c, size_t i) { return frame(k) + 52 * N + 16 * N * c + 16 * i; }
    static size_t body(size_t k, size_t j) { return frame(k) + (52 + 16 * C) * N + 44 * j; }
};

// The chain as a version 2 file: what writeResults writes (version 3) less what version 3
// added (docs/results-format.md): the state and published count (bytes 12 .. 31) and the
// parameter count at the end of the header; version 2's frame count stands where version 3's
// capacity is, which is the frame count in a file written whole.
std::string v2Bytes(const MemorySource& src) {
    const test::TempDir tmp;
    const std::string path = tmp.path + "/chain.svr";
    MemorySource copy = src;
    writeResults(path, copy);
    const std::string v3 = readFile(path);
    const uint64_t header = ResultsFile::open(path)->headerBytes();
    EXPECT_EQ(at<uint32_t>(v3, 8), 3u);
    EXPECT_EQ(at<uint32_t>(v3, header - 4), 0u) << "no parameters";
    std::string v2 = v3.substr(0, 12) + v3.substr(32, header - 4 - 32) + v3.substr(header);
    pokeV2(v2, 8, uint32_t(2));
    return v2;
}

std::string v2Bytes() { return v2Bytes(test::v2Chain()); }

ReadAt recordingReader(const std::string& bytes, std::vector<std::pair<uint64_t, size_t>>* reads = nullptr) {
    return [&bytes, reads](uint64_t offset, void* dst, size_t n) -> size_t {
        // An empty list (no bodies) must not reach readAt with the null data() of an empty
        // vector: the browser's and the fuzzer's readers memcpy into dst.
        EXPECT_NE(dst, nullptr) << "readAt(" << offset << ", nullptr, " << n << ")";
        if (reads) reads->push_back({offset, n});
        if (offset >= bytes.size()) return 0;
        const size_t k = std::min<uint64_t>(n, bytes.size() - offset);
        std::memcpy(dst, bytes.data() + offset, k);
        return k;
    };
}

std::unique_ptr<ResultsFile> openV2(const std::string& bytes) {
    return ResultsFile::open(recordingReader(bytes), bytes.size(), "chain.svr");
}

// `what` fails with one line that starts with "chain.svr: " and contains every one of `parts`.
template <class F>
void expectThrowsFormatError(F&& what, std::initializer_list<std::string> parts) {
    try {
        what();
        ADD_FAILURE() << "no error";
    } catch (const FormatError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("chain.svr: ", 0), 0u) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        for (const std::string& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' in: " << m;
    }
}

void expectOpenError(const std::string& bytes, std::initializer_list<std::string> parts) {
    expectThrowsFormatError([&] { openV2(bytes); }, parts);
}

}  // namespace

TEST(ResultsV2, HeaderBytesAreAsDocumented) {
    const std::string b = v2Bytes();
    EXPECT_EQ(b.size(), V2::header + 3 * V2::frameBytes);
    EXPECT_EQ(b.size() + 24, resultsFileBytes(test::v2ChainInfo())) << "version 3 adds 24 bytes";
    EXPECT_EQ(at<uint32_t>(b, 8), 2u);
    EXPECT_EQ(at<uint64_t>(b, 150), 3u) << "frame count";
    EXPECT_EQ(at<double>(b, V2::times + 16), 0.252);
    EXPECT_EQ(at<uint32_t>(b, V2::fieldCount), 3u);
    EXPECT_EQ(at<uint32_t>(b, V2::field1Name), 7u);
    EXPECT_EQ(b.substr(V2::field1Name + 4, 7), "contact");
    EXPECT_EQ(b.substr(V2::field1Name + 15, 1), "N");
    EXPECT_EQ(at<uint32_t>(b, V2::bodyTypeCount), 3u);
    EXPECT_EQ(b.substr(V2::pin + 4, 10), "rocker pin");
    EXPECT_EQ(at<uint32_t>(b, V2::pin + 14), 1u) << "kind pin";
    EXPECT_EQ(at<uint32_t>(b, V2::pinPoints), 4u);
    EXPECT_EQ(at<double>(b, V2::pinOutline + 16 * 2), 0.0025);
    EXPECT_EQ(at<double>(b, V2::pinOutline + 16 * 2 + 8), 0.002);
    EXPECT_EQ(at<double>(b, V2::pinLength), 0.025);
    EXPECT_EQ(b.substr(V2::sheave + 4, 12), "fixed sheave");
    EXPECT_EQ(at<uint32_t>(b, V2::sheave + 16), 2u) << "kind sheave";
    const double sheave[5] = {0.19, 0.03, 0.1, 0.02, 0.03};
    for (int i = 0; i < 5; ++i) EXPECT_EQ(at<double>(b, V2::sheaveGeometry + 8 * i), sheave[i]) << i;
    EXPECT_EQ(at<uint32_t>(b, V2::meshKind), 3u);
    EXPECT_EQ(at<uint32_t>(b, V2::meshVertices), 4u);
    EXPECT_EQ(at<float>(b, V2::meshVertices + 4 + 12 * 3 + 8), 0.01f) << "vertex 3, z";
    EXPECT_EQ(at<uint32_t>(b, V2::meshTriangles), 4u);
    EXPECT_EQ(at<uint32_t>(b, V2::meshIndices + 4 * 11), 3u) << "last index";
    EXPECT_EQ(at<uint64_t>(b, V2::bodyCount), 4u);
    const uint32_t types[4] = {0, 0, 1, 2};
    for (int j = 0; j < 4; ++j) EXPECT_EQ(at<uint32_t>(b, V2::bodyIndices + 4 * j), types[j]);
    EXPECT_EQ(at<uint32_t>(b, V2::bodyFieldFlag), 1u);
    EXPECT_EQ(b.substr(V2::bodyFieldName + 4, 5), "force");
}

TEST(ResultsV2, FrameBlocksAreAsDocumented) {
    const std::string b = v2Bytes();
    for (size_t k = 0; k < 3; ++k)
        for (size_t i = 0; i < 3; ++i) {
            const StripState s = test::v2State(k, i, i == 0 ? 0.0081 : 0.0087);
            EXPECT_EQ(at<double>(b, V2::kinematics(k, i)), (s.A.x + s.B.x) / 2);
            EXPECT_EQ(at<float>(b, V2::kinematics(k, i) + 24), float(s.B.x - s.A.x));
            EXPECT_EQ(at<float>(b, V2::kinematics(k, i) + 40), float(s.phi1 - s.phi0));
            EXPECT_EQ(at<float>(b, V2::kinematics(k, i) + 48), float(s.du1));
            EXPECT_EQ(at<float>(b, V2::field(k, 0, i)), float(s.f0));
            EXPECT_EQ(at<float>(b, V2::field(k, 0, i) + 12), float(s.g1));
            for (size_t c = 1; c < 3; ++c) {
                const glm::dvec4 f = test::v2Field(c, k, i);
                for (int n = 0; n < 4; ++n) EXPECT_EQ(at<float>(b, V2::field(k, c, i) + 4 * n), float(f[n]));
            }
        }
    for (size_t k = 0; k < 3; ++k)
        for (size_t j = 0; j < 4; ++j) {
            const BodyPose p = test::v2Pose(k, j);
            const size_t o = V2::body(k, j);
            EXPECT_EQ(at<double>(b, o), p.position.x);
            EXPECT_EQ(at<double>(b, o + 16), p.position.z);
            // Stored normalised: the poses have length 2.5.
            EXPECT_EQ(at<float>(b, o + 24), float(p.orientation.w / 2.5));
            EXPECT_EQ(at<float>(b, o + 28), 0.0f);
            EXPECT_EQ(at<float>(b, o + 36), float(p.orientation.z / 2.5));
            EXPECT_EQ(at<float>(b, o + 40), float(p.field));
        }
}

TEST(ResultsV2, RoundTripOfEveryFieldAndBody) {
    MemorySource src = test::v2Chain();
    const std::string bytes = v2Bytes(src);
    const auto f = openV2(bytes);
    const ChainInfo& a = src.info();
    const ChainInfo& r = f->info();
    EXPECT_EQ(r.version, 2u);
    ASSERT_EQ(r.fieldCount(), 3u);
    for (size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(r.fields[c].name, a.fields[c].name);
        EXPECT_EQ(r.fields[c].unit, a.fields[c].unit);
    }
    EXPECT_EQ(r.fieldIndex("bending"), 2u);
    ASSERT_EQ(r.bodyTypes.size(), 3u);
    EXPECT_EQ(r.bodyTypes[0].outline, a.bodyTypes[0].outline);
    EXPECT_EQ(r.bodyTypes[0].length, a.bodyTypes[0].length);
    EXPECT_EQ(r.bodyTypes[1].kind, BodyKind::Sheave);
    EXPECT_EQ(r.bodyTypes[1].hubRadius, 0.02);
    EXPECT_EQ(r.bodyTypes[2].vertices, a.bodyTypes[2].vertices);
    EXPECT_EQ(r.bodyTypes[2].triangles, a.bodyTypes[2].triangles);
    EXPECT_EQ(r.bodyTypes[2].name, "block");
    EXPECT_EQ(r.bodyType, a.bodyType);
    EXPECT_TRUE(r.bodiesHaveField);
    EXPECT_EQ(r.bodyField.name, "force");

    std::vector<StripState> in, out;
    for (size_t k : {2u, 0u, 1u})
        for (size_t c : {1u, 0u, 2u}) {
            src.readFrame(k, in, c);
            f->readFrame(k, out, c);
            ASSERT_EQ(out.size(), 3u);
            for (size_t i = 0; i < 3; ++i) {
                EXPECT_NEAR(out[i].A.x, in[i].A.x, 1e-9);
                EXPECT_NEAR(out[i].phi1, in[i].phi1, 1e-7);
                EXPECT_EQ(out[i].f0, double(float(in[i].f0))) << k << " " << c << " " << i;
                EXPECT_EQ(out[i].g1, double(float(in[i].g1)));
            }
        }
    std::vector<BodyPose> poses;
    for (size_t k = 0; k < 3; ++k) {
        f->readBodyPoses(k, poses);
        ASSERT_EQ(poses.size(), 4u);
        for (size_t j = 0; j < 4; ++j) {
            const BodyPose p = test::v2Pose(k, j);
            EXPECT_EQ(poses[j].position, p.position);
            const glm::dquat q = poses[j].orientation, e = p.orientation / 2.5;
            EXPECT_NEAR(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z), 1.0, kUnitQuaternionTolerance);
            EXPECT_NEAR(q.w, e.w, 1e-7);
            EXPECT_NEAR(q.z, e.z, 1e-7);
            EXPECT_EQ(poses[j].field, p.field);  // multiples of 1/8: exact in float32
        }
    }
    // Read and written again: the same bytes (the quaternions stay as stored), as version 3.
    const test::TempDir tmp;
    writeResults(tmp.path + "/again.svr", *f);
    MemorySource copy = src;
    writeResults(tmp.path + "/direct.svr", copy);
    EXPECT_TRUE(readFile(tmp.path + "/again.svr") == readFile(tmp.path + "/direct.svr"));
    EXPECT_THROW(f->readFrame(0, out, 3), std::out_of_range);
    EXPECT_THROW(f->readBodyPoses(3, poses), std::out_of_range);
}

TEST(ResultsV2, OneFieldIsAtMostTwoReadsAndTheBodiesOne) {
    const std::string bytes = v2Bytes();
    std::vector<std::pair<uint64_t, size_t>> reads;
    const auto f = ResultsFile::open(recordingReader(bytes, &reads), bytes.size(), "chain.svr");
    EXPECT_EQ(f->frameBytes(), V2::frameBytes);
    EXPECT_EQ(f->frameOffset(2), V2::frame(2));
    EXPECT_EQ(f->fieldOffset(1, 2), V2::field(1, 2, 0));
    EXPECT_EQ(f->bodiesOffset(1), V2::body(1, 0));
    std::vector<StripState> states;
    reads.clear();
    f->readFrame(1, states);
    ASSERT_EQ(reads.size(), 1u);
    EXPECT_EQ(reads[0], std::make_pair(uint64_t(V2::frame(1)), size_t(68 * 3)));
    reads.clear();
    f->readFrame(2, states, 2);
    ASSERT_EQ(reads.size(), 2u);
    EXPECT_EQ(reads[0], std::make_pair(uint64_t(V2::frame(2)), size_t(52 * 3)));
    EXPECT_EQ(reads[1], std::make_pair(uint64_t(V2::field(2, 2, 0)), size_t(16 * 3)));
    reads.clear();
    std::vector<BodyPose> poses;
    f->readBodyPoses(0, poses);
    ASSERT_EQ(reads.size(), 1u);
    EXPECT_EQ(reads[0], std::make_pair(uint64_t(V2::body(0, 0)), size_t(44 * 4)));
}

TEST(ResultsV2, OneFieldWithoutBodiesReadsAsVersion1) {
    ChainInfo info = test::v2ChainInfo();
    info.fields.resize(1);
    info.bodyTypes.clear();
    info.bodyType.clear();
    info.bodiesHaveField = false;
    MemorySource src = test::v2Chain(info);
    const auto f = openV2(v2Bytes(src));
    EXPECT_EQ(f->frameBytes(), 68u * 3);
    std::vector<BodyPose> poses(3);
    f->readBodyPoses(1, poses);
    EXPECT_TRUE(poses.empty());
}

TEST(ResultsV2, WriterRefusesBadPosesAndNamesFrameAndBody) {
    const test::TempDir tmp;
    const std::string path = tmp.path + "/chain.svr";
    struct Case {
        size_t frame, body;
        BodyPose pose;
        std::string message;
    };
    BodyPose zero;
    zero.orientation = glm::dquat(0, 0, 0, 0);
    BodyPose nanQ;
    nanQ.orientation = glm::dquat(1, std::nan(""), 0, 0);
    BodyPose farAway;
    farAway.position.y = 2e6;
    BodyPose infField;
    infField.field = INFINITY;
    const Case cases[] = {
        {1, 2, zero, path + ": frame 1, body 2: orientation (0, 0, 0, 0) has zero length"},
        {2, 0, nanQ, path + ": frame 2, body 0: orientation (1, nan, 0, 0) is not finite"},
        {0, 3, farAway, path + ": frame 0, body 3: position.y is 2e+06, beyond the bound of 1e+06"},
        {2, 1, infField, path + ": frame 2, body 1: field is inf"},
    };
    for (const Case& c : cases) {
        ChainInfo info = test::v2ChainInfo();
        MemorySource good = test::v2Chain(info);
        std::vector<glm::dvec4> fields;
        std::vector<BodyPose> poses;
        for (size_t k = 0; k < 3; ++k) {
            std::vector<BodyPose> p;
            good.readBodyPoses(k, p);
            if (k == c.frame) p[c.body] = c.pose;
            poses.insert(poses.end(), p.begin(), p.end());
        }
        std::vector<StripState> all;
        for (size_t k = 0; k < 3; ++k) all.insert(all.end(), good.frame(k), good.frame(k) + 3);
        for (size_t k = 0; k < 3; ++k)
            for (size_t i = 0; i < 3; ++i)
                for (size_t cc = 1; cc < 3; ++cc) fields.push_back(test::v2Field(cc, k, i));
        MemorySource bad(info, all, fields, poses);
        try {
            writeResults(path, bad);
            ADD_FAILURE() << c.message;
        } catch (const FormatError& e) {
            EXPECT_EQ(std::string(e.what()), c.message);
        }
        EXPECT_FALSE(std::ifstream(path).good()) << "nothing written";
    }
}

TEST(ResultsV2, WriterChecksTheChain) {
    const test::TempDir tmp;
    const std::string path = tmp.path + "/chain.svr";
    auto refuses = [&](ChainInfo info, const std::string& part) {
        try {
            MemorySource src = test::v2Chain(info);
            writeResults(path, src);
            ADD_FAILURE() << part;
        } catch (const FormatError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    ChainInfo info = test::v2ChainInfo();
    info.bodyType[3] = 3;
    refuses(info, ": body 3: type index 3 out of range (3 body types)");
    info = test::v2ChainInfo();
    info.fields[2].name = "stress";
    refuses(info, ": field 2: name 'stress' is field 0's too");
    info = test::v2ChainInfo();
    info.fields.resize(300, FieldInfo{"x", ""});
    refuses(info, ": 300 fields, beyond the bound of 256");
    info = test::v2ChainInfo();
    info.bodyTypes[0].outline.resize(2);
    refuses(info, ": body type 0 (rocker pin): outline has 2 points, must have 3 .. 1024");
    info = test::v2ChainInfo();
    std::reverse(info.bodyTypes[0].outline.begin(), info.bodyTypes[0].outline.end());
    refuses(info, ": body type 0 (rocker pin): outline is not counter-clockwise");
    info = test::v2ChainInfo();
    info.bodyTypes[0].outline = {{0, 0}, {4e-3, 0}, {4e-3, 4e-3}, {0, 4e-3}, {2e-3, -2e-3}};  // crosses edge 0
    refuses(info, "outline is not a simple polygon");
    info = test::v2ChainInfo();
    BodyType round = info.bodyTypes[0];
    round.outline.clear();
    for (int i = 0; i < 1024; ++i)
        round.outline.push_back({1e-3 * std::cos(2 * M_PI * i / 1024), 1e-3 * std::sin(2 * M_PI * i / 1024)});
    info.bodyTypes.assign(64, round);
    {
        MemorySource within = test::v2Chain(info);  // 64 x 1024 = 65536 points: the bound itself
        EXPECT_NO_THROW(writeResults(path, within));
    }
    info.bodyTypes.push_back(round);
    refuses(info, ": the pin outlines have 66560 points together, beyond the bound of 65536");
    info = test::v2ChainInfo();
    info.bodyTypes[1].coneHalfAngle = 1.6;
    refuses(info, ": body type 1 (fixed sheave): cone half angle is 1.6 rad, must be in (0, pi/2)");
    info = test::v2ChainInfo();
    info.bodyTypes[1].hubRadius = 0.05;
    refuses(info, "hub radius 0.05 is beyond the inner radius 0.03");
    info = test::v2ChainInfo();
    info.bodyTypes[2].triangles[4] = 4;
    refuses(info, ": body type 2 (block): triangle 1: index 4 out of range (4 vertices)");
    info = test::v2ChainInfo();
    info.bodyTypes[2].kind = BodyKind(7);
    refuses(info, ": body type 2 (block): unknown kind 7 (1 pin, 2 sheave, 3 mesh)");
}

TEST(ResultsV2, BadHeadersNameTheBodyOrField) {
    const std::string good = v2Bytes();
    std::string b = good;
    pokeV2(b, V2::bodyIndices + 4 * 3, uint32_t(7));
    expectOpenError(b, {"chain.svr: body 3: type index 7 out of range (3 body types)"});
    b = good;
    pokeV2(b, V2::meshKind, uint32_t(9));
    expectOpenError(b, {"chain.svr: body type 2 (block): unknown kind 9 (1 pin, 2 sheave, 3 mesh)"});
    b = good;
    pokeV2(b, V2::meshIndices + 4 * 7, uint32_t(99));
    expectOpenError(b, {"chain.svr: body type 2 (block): triangle 2: index 99 out of range (4 vertices)"});
    b = good;
    pokeV2(b, V2::sheaveGeometry + 16, 0.01);  // outer radius below the inner one
    expectOpenError(b, {"chain.svr: body type 1 (fixed sheave): outer radius 0.01 is not beyond the inner radius 0.03"});
    b = good;
    pokeV2(b, V2::pinLength, -1.0);
    expectOpenError(b, {"chain.svr: body type 0 (rocker pin): length is -1, must be > 0"});
    // An outline of 2 points: drop point 3 from the bytes and say 2 (everything after stays aligned).
    b = good;
    pokeV2(b, V2::pinPoints, uint32_t(2));
    b.erase(V2::pinOutline + 32, 32);
    expectOpenError(b, {"chain.svr: body type 0 (rocker pin): outline has 2 points, must have 3 .. 1024"});
    b = good;
    pokeV2(b, V2::pinPoints, uint32_t(100000));
    expectOpenError(b, {"chain.svr: body type 0 outline point count 100000 is beyond the bound of 1024"});
    b = good;
    pokeV2(b, V2::bodyFieldFlag, uint32_t(2));
    expectOpenError(b, {"chain.svr: body field flag is 2, must be 0 or 1"});
    b = good;
    pokeV2(b, V2::fieldCount, uint32_t(0));
    expectOpenError(b, {"chain.svr: no fields"});
    b = good;
    pokeV2(b, V2::fieldCount, uint32_t(100000));
    expectOpenError(b, {"chain.svr: field count 100000 is beyond the bound of 256"});
    b = good;
    pokeV2(b, V2::fieldCount, uint32_t(250));
    expectOpenError(b, {"chain.svr: field count 250 does not fit the file (1982 bytes"});
    b = good;
    pokeV2(b, V2::bodyCount, uint64_t(1) << 40);
    expectOpenError(b, {"chain.svr: body count 1099511627776 is beyond the bound of 16777216"});
    b = good;
    pokeV2(b, V2::bodyTypeCount, uint32_t(60000));
    expectOpenError(b, {"chain.svr: body type count 60000 does not fit the file"});
    // A fourth field in the header, named right: the frames are now too short for it.
    b = good;
    pokeV2(b, V2::fieldCount, uint32_t(4));
    b.insert(V2::bodyTypeCount, std::string("\x01\0\0\0x\0\0\0\0", 9));
    expectOpenError(b, {"chain.svr: truncated: 3 frames of 3 plates, 4 fields, 4 bodies need 1572 bytes after the "
                        "header, the file has 1428 (frame 2 is incomplete)"});
}

TEST(ResultsV2, BadPosesAreFoundOnReadNamingFrameAndBody) {
    std::string b = v2Bytes();
    for (int n = 0; n < 4; ++n) pokeV2(b, V2::body(1, 2) + 24 + 4 * n, 0.0f);
    pokeV2(b, V2::body(2, 0) + 28, std::nanf(""));
    pokeV2(b, V2::body(2, 3) + 8, INFINITY * 1.0);
    const auto f = openV2(b);  // the header is fine
    std::vector<BodyPose> poses;
    f->readBodyPoses(0, poses);
    expectThrowsFormatError([&] { f->readBodyPoses(1, poses); },
                {"chain.svr: frame 1, body 2: orientation (0, 0, 0, 0) has zero length"});
    expectThrowsFormatError([&] { f->readBodyPoses(2, poses); }, {"chain.svr: frame 2, body 0: orientation (", "is not finite"});
    std::vector<StripState> states;
    f->readFrame(2, states, 1);  // the plates of that frame still read
    EXPECT_EQ(states.size(), 3u);
}

TEST(ResultsV2, EveryTruncationIsAFormatError) {
    const std::string good = v2Bytes();
    for (size_t n = 0; n < good.size(); ++n) {
        SCOPED_TRACE(n);
        expectOpenError(good.substr(0, n), {});
    }
    expectOpenError(good + "1", {"1 bytes after the last frame"});
}

TEST(ResultsV2, RandomCorruptionNeverCrashes) {
    const std::string good = v2Bytes();
    std::mt19937_64 rng(5);
    std::vector<StripState> out;
    std::vector<BodyPose> poses;
    size_t opened = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string b = good;
        const int flips = 1 + int(rng() % 4);
        for (int i = 0; i < flips; ++i) b[rng() % b.size()] ^= char(1u << (rng() % 8));
        try {
            const auto f = openV2(b);
            ++opened;
            for (size_t k = 0; k < f->info().frameCount(); ++k) {
                for (size_t c = 0; c < f->info().fieldCount(); ++c) f->readFrame(k, out, c);
                f->readBodyPoses(k, poses);
                for (const BodyPose& p : poses) EXPECT_EQ(bodyPoseIssue(p, f->info().bodiesHaveField), "");
            }
        } catch (const FormatError& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        }
    }
    EXPECT_GT(opened, 0u);
    EXPECT_LT(opened, 3000u);
}

// tests/data/v1-demo.svr was written by the version 1 writer (stripview at 8fba96d: `demo
// --links 50 --across 2 --frames 4 --duration 0.1`), v1-demo.csv by that binary's `convert` of
// it: the states its v1 reader gave, in the shortest decimal form that reads back exactly.
TEST(ResultsV1, AFileOfTheLastVersion1ReleaseReadsAsItDid) {
    const std::string data = STRIPVIEW_TEST_DATA;
    const auto f = ResultsFile::open(data + "/v1-demo.svr");
    const ChainInfo& info = f->info();
    EXPECT_EQ(info.version, 1u);
    EXPECT_EQ(info.plateCount(), 100u);
    EXPECT_EQ(info.frameCount(), 4u);
    ASSERT_EQ(info.fieldCount(), 1u);
    EXPECT_EQ(info.fields[0].name, "stress");
    EXPECT_EQ(info.fields[0].unit, "MPa");
    EXPECT_EQ(info.bodyCount(), 0u);
    EXPECT_EQ(info.types[1].name, "pitch 9.5 mm");
    EXPECT_EQ(f->frameBytes(), 6800u);
    std::vector<StripState> states;
    f->readFrame(0, states);
    EXPECT_EQ(states[0].A.x, -0.004000027364154507);
    EXPECT_EQ(states[0].f0, -67.02420043945312);
    EXPECT_EQ(states[0].g1, 11.54916763305664);
    f->readFrame(3, states);
    EXPECT_EQ(states[99].B.x, 0.010839752490852042);
    EXPECT_EQ(states[99].phi1, 0.0002788647689158097);
    EXPECT_EQ(states[99].f1, -47.11137771606445);
    std::vector<BodyPose> poses(2);
    f->readBodyPoses(3, poses);
    EXPECT_TRUE(poses.empty());

    const auto csv = readCsvResults(data + "/v1-demo.csv");
    std::vector<StripState> expected;
    for (size_t k = 0; k < 4; ++k) {
        f->readFrame(k, states);
        csv->readFrame(k, expected);
        ASSERT_EQ(states.size(), expected.size());
        for (size_t i = 0; i < states.size(); ++i)
            ASSERT_EQ(std::memcmp(&states[i], &expected[i], sizeof states[i]), 0) << "frame " << k << ", plate " << i;
    }

    // Rewritten (as version 3), the states stay (float32 parts exactly, doubles to an ulp or two).
    const test::TempDir tmp;
    writeResults(tmp.path + "/v2.svr", *f);
    const auto v2 = ResultsFile::open(tmp.path + "/v2.svr");
    EXPECT_EQ(v2->info().version, 3u);
    std::vector<StripState> again;
    for (size_t k = 0; k < 4; ++k) {
        f->readFrame(k, states);
        v2->readFrame(k, again);
        for (size_t i = 0; i < states.size(); ++i) {
            EXPECT_NEAR(again[i].A.x, states[i].A.x, 1e-16);
            EXPECT_NEAR(again[i].B.z, states[i].B.z, 1e-16);
            EXPECT_EQ(again[i].du0, states[i].du0);
            EXPECT_EQ(again[i].f1, states[i].f1);
        }
    }
}
