// The CSV form of version 2: several fields, body types, the body table; written and read
// back exactly, .svr -> .csv -> .svr the same bytes, and each bad case named by line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "chain/csv_results.hpp"
#include "chain/results_file.hpp"
#include "chain/demo_chain.hpp"
#include "chain/memory_source.hpp"
#include "support/random_states.hpp"
#include "support/small_demo.hpp"
#include "support/temp_dir.hpp"
#include "support/v2_chain.hpp"
#include "support/files.hpp"

using namespace stripview;
using stripview::test::readFile;
using stripview::test::replaced;

namespace {

const char* kV2Header =
    "# field,stress,MPa\n"
    "# field,contact,N\n"
    "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
    "# body_type,name,kind,...\n"
    "# body_type,pin,pin,0.025,0,0,0.003,0,0.0025,0.002,0.0005,0.002\n"
    "# body_type,fixed,sheave,0.19,0.03,0.1,0.02,0.03\n"
    "# body_type,tetra,mesh,4,0,0,0,0.01,0,0,0,0.01,0,0,0,0.01,0,2,1,0,1,3,0,3,2,1,2,3\n"
    "# body_field,force,N\n";
const char* kV2Columns =
    "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,stress.f0,stress.g0,stress.f1,stress.g1,"
    "contact.f0,contact.g0,contact.f1,contact.g1\n";
const char* kPlates =
    "0,0,0,-0.00435,0,0,0.00435,0,0,0,0,0,0,10,1,12,2,100,3,101,4\n"
    "0,1,0,0.00435,0,0,0.01305,0,0,0,0,0,0,20,1,22,2,200,3,201,4\n"
    "0.5,1,0,0.00435,0,0,0.01305,0,0,0,0,0,0,21,1,23,2,210,3,211,4\n"
    "0.5,0,0,-0.00435,0,0,0.00435,0,0,0,0,0,0,11,1,13,2,110,3,111,4\n";
const char* kBodyColumns = "frame_time,body,type,x,y,z,qw,qx,qy,qz,field\n";
const char* kBodies =
    "0,0,0,0,0,0,1,0,0,0,5\n"
    "0,1,1,0.1,0,0,0,0,0,1,0\n"
    "0,2,2,0,0.1,0,1,0,0,0,0\n"
    "0.5,2,2,0,0.1,0,1,0,0,0,0\n"
    "0.5,0,0,0.001,0,0,0.8,0,0,0.6,6\n"
    "0.5,1,1,0.1,0,0,0,0,0,1,0\n";

std::string goodV2Csv() { return kV2Header + std::string(kV2Columns) + kPlates + kBodyColumns + kBodies; }

void expectCsvV2Error(const std::string& text, std::initializer_list<std::string> parts) {
    try {
        parseCsvResults(text, "chain.csv");
        ADD_FAILURE() << "parsed without an error:\n" << text;
    } catch (const FormatError& e) {
        const std::string m = e.what();
        EXPECT_EQ(m.rfind("chain.csv: ", 0), 0u) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        for (const std::string& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' in: " << m;
    }
}

}  // namespace

TEST(CsvV2, ReadsFieldsBodyTypesAndTheBodyTable) {
    const auto src = parseCsvResults(goodV2Csv(), "chain.csv");
    const ChainInfo& info = src->info();
    ASSERT_EQ(info.fieldCount(), 2u);
    EXPECT_EQ(info.fields[1].name, "contact");
    EXPECT_EQ(info.fields[1].unit, "N");
    ASSERT_EQ(info.bodyTypes.size(), 3u);
    EXPECT_EQ(info.bodyTypes[0].kind, BodyKind::Pin);
    EXPECT_EQ(info.bodyTypes[0].length, 0.025);
    ASSERT_EQ(info.bodyTypes[0].outline.size(), 4u);
    EXPECT_EQ(info.bodyTypes[0].outline[2], glm::dvec2(0.0025, 0.002));
    EXPECT_EQ(info.bodyTypes[1].outerRadius, 0.1);
    EXPECT_EQ(info.bodyTypes[2].vertices[3], glm::vec3(0, 0, 0.01f));
    EXPECT_EQ(info.bodyTypes[2].triangles.size(), 12u);
    EXPECT_EQ(info.bodyType, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_TRUE(info.bodiesHaveField);
    EXPECT_EQ(info.bodyField.name, "force");
    std::vector<StripState> s;
    src->readFrame(1, s, 0);
    EXPECT_EQ(s[0].f0, 11);
    EXPECT_EQ(s[1].f1, 23);
    src->readFrame(1, s, 1);
    EXPECT_EQ(s[0].f0, 110);
    EXPECT_EQ(s[1].g1, 4);
    EXPECT_EQ(s[1].B.x, 0.01305);
    std::vector<BodyPose> p;
    src->readBodyPoses(1, p);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p[0].position.x, 0.001);
    EXPECT_EQ(p[0].orientation.z, 0.6);
    EXPECT_EQ(p[0].field, 6);
    EXPECT_EQ(p[1].orientation.w, 0);
}

TEST(CsvV2, OneFieldReadsInEitherColumnForm) {
    const std::string head = "# field,stress,MPa\n# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n";
    const std::string v1 = head + "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1\n"
                                  "0,0,0,-0.00435,0,0,0.00435,0,0,0,0,0,0,10,1,12,2\n";
    const std::string named = head + "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,stress.f1\n"
                                     "0,0,0,-0.00435,0,0,0.00435,0,0,0,0,0,0,12\n";
    std::vector<StripState> a, b;
    parseCsvResults(v1, "a.csv")->readFrame(0, a);
    parseCsvResults(named, "b.csv")->readFrame(0, b);
    EXPECT_EQ(a[0].f1, 12);
    EXPECT_EQ(b[0].f1, 12);
    expectCsvV2Error(head + "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,stress.f0\n",
                {"line 3: column stress.f0 appears twice (as f0)"});
    // With several fields the bare form is ambiguous.
    expectCsvV2Error(replaced(goodV2Csv(), "stress.f0,", "f0,"), {"line 9: unknown column 'f0'", "stress.f0,... for each field"});
}

TEST(CsvV2, WriteThenReadIsExactAndSvrThroughCsvKeepsTheBytes) {
    MemorySource src = test::v2Chain();
    const test::TempDir tmp;
    writeCsvResults(tmp.path + "/a.csv", src);
    const std::string text = readFile(tmp.path + "/a.csv");
    EXPECT_NE(text.find("\n# field,contact,N\n"), std::string::npos);
    EXPECT_NE(text.find("\n# body_type,fixed sheave,sheave,0.19,0.03,0.1,0.02,0.03\n"), std::string::npos);
    EXPECT_NE(text.find("\n# body_field,force,N\n"), std::string::npos);
    EXPECT_NE(text.find(",du1,stress.f0,stress.g0,stress.f1,stress.g1,contact.f0,"), std::string::npos);
    EXPECT_NE(text.find("\nframe_time,body,type,x,y,z,qw,qx,qy,qz,field\n"), std::string::npos);
    const auto back = readCsvResults(tmp.path + "/a.csv");
    EXPECT_EQ(back->info().bodyTypes[2].vertices, src.info().bodyTypes[2].vertices);
    EXPECT_EQ(back->info().bodyTypes[0].outline, src.info().bodyTypes[0].outline);
    std::vector<StripState> x, y;
    std::vector<BodyPose> p, q;
    for (size_t k = 0; k < 3; ++k) {
        for (size_t c = 0; c < 3; ++c) {
            src.readFrame(k, x, c);
            back->readFrame(k, y, c);
            for (size_t i = 0; i < 3; ++i) ASSERT_EQ(std::memcmp(&x[i], &y[i], sizeof x[i]), 0) << k << c << i;
        }
        src.readBodyPoses(k, p);
        back->readBodyPoses(k, q);
        for (size_t j = 0; j < 4; ++j) {
            EXPECT_EQ(p[j].position, q[j].position);
            EXPECT_EQ(p[j].orientation, q[j].orientation) << "the CSV keeps a quaternion as written";
            EXPECT_EQ(p[j].field, q[j].field);
        }
    }
    // .svr -> .csv -> .svr: the same bytes.
    writeResults(tmp.path + "/a.svr", src);
    const auto svr = ResultsFile::open(tmp.path + "/a.svr");
    writeCsvResults(tmp.path + "/b.csv", *svr);
    const auto csv = readCsvResults(tmp.path + "/b.csv");
    writeResults(tmp.path + "/b.svr", *csv);
    EXPECT_TRUE(readFile(tmp.path + "/a.svr") == readFile(tmp.path + "/b.svr"));
    // .csv -> .csv: the same text.
    writeCsvResults(tmp.path + "/c.csv", *csv);
    EXPECT_EQ(readFile(tmp.path + "/b.csv"), readFile(tmp.path + "/c.csv"));
}

namespace csv_v2_test {

// `source` written, read and written through CSV, twice: the .svr bytes each time.
std::vector<std::string> svrThroughCsv(FrameSource& source, const std::string& dir) {
    std::vector<std::string> bytes;
    writeResults(dir + "/0.svr", source);
    bytes.push_back(readFile(dir + "/0.svr"));
    for (int trip = 1; trip <= 2; ++trip) {
        const std::string from = dir + "/" + std::to_string(trip - 1) + ".svr", csv = dir + "/t.csv",
                          to = dir + "/" + std::to_string(trip) + ".svr";
        writeCsvResults(csv, *ResultsFile::open(from));
        writeResults(to, *readCsvResults(csv));
        bytes.push_back(readFile(to));
    }
    return bytes;
}

// Random plates where the record's steps are finest against its ends': midpoints near zero
// (or exactly zero) beside long chords, chord components down to 1e-15 of a midpoint far
// from the origin, twists down to 1e-12 rad of phi0 ~ 3.
StripState awkwardState(test::StateGenerator& g, double l) {
    StripState s = g.state(l);
    const glm::dvec3 M = (s.A + s.B) * 0.5;
    glm::dvec3 d = s.B - s.A, m = M * std::pow(10.0, g.uniform(-7, 0));
    for (int c = 0; c < 3; ++c) {
        const double u = g.uniform(0, 1);
        if (u < 0.1) m[c] = 0;
        else if (u < 0.2) d[c] = 0;
        else if (u < 0.4) d[c] *= std::pow(10.0, g.uniform(-15, -3));
    }
    s.A = m - 0.5 * d;
    s.B = m + 0.5 * d;
    if (g.uniform(0, 1) < 0.3) s.phi1 = s.phi0 + std::pow(10.0, g.uniform(-12, -3));
    return s;
}

}  // namespace csv_v2_test

// The promise of docs/results-format.md: .svr -> .csv -> .svr gives the same bytes, for the
// demo (354 midpoints moved by one ulp per trip before) and for random runs whose midpoints,
// chords and twists are far apart in magnitude (several records read as the same ends).
TEST(CsvV2, SvrThroughCsvGivesTheSameBytesForTheDemoAndRandomRuns) {
    test::TempDir tmp;
    DemoChain demo(test::smallDemo(6, true));
    const std::vector<std::string> d = csv_v2_test::svrThroughCsv(demo, tmp.path);
    EXPECT_TRUE(d[1] == d[0]) << "the demo's first trip";
    EXPECT_TRUE(d[2] == d[0]) << "the demo's second trip";

    const ChainInfo info = DemoChain(test::smallDemo(4, false)).info();
    for (uint64_t seed = 1; seed <= 8; ++seed) {
        test::StateGenerator g(seed);
        std::vector<StripState> states;
        for (size_t k = 0; k < info.frameCount(); ++k)
            for (size_t i = 0; i < info.plateCount(); ++i)
                states.push_back(csv_v2_test::awkwardState(g, info.types[info.plateType[i]].pitch));
        MemorySource run(info, states, std::vector<glm::dvec4>(states.size() * (info.fieldCount() - 1)), {});
        const std::vector<std::string> r = csv_v2_test::svrThroughCsv(run, tmp.path);
        EXPECT_TRUE(r[1] == r[0]) << "seed " << seed << ", first trip";
        EXPECT_TRUE(r[2] == r[0]) << "seed " << seed << ", second trip";
    }
}

TEST(CsvV2, BadBodyTypeLines) {
    const std::string plate = "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n";
    expectCsvV2Error(plate + "# body_type,p,pin,0.025,0,0,0.003,0\n",
                {"line 2: body type 0 (p): outline has 2 points, must have 3 .. 1024"});
    expectCsvV2Error(plate + "# body_type,p,pin,0.025,0,0,0.003\n", {"line 2: body_type pin: expected the length, then x,y pairs"});
    expectCsvV2Error(plate + "# body_type,p,pin,0.025,0,0,x,0,0,1\n", {"line 2, column outline x1: 'x' is not a number"});
    expectCsvV2Error(plate + "# body_type,s,sheave,0.19,0.03,0.02,0.02,0.03\n",
                {"line 2: body type 0 (s): outer radius 0.02 is not beyond the inner radius 0.03"});
    expectCsvV2Error(plate + "# body_type,s,sheave,0.19,0.03\n", {"line 2: body_type sheave: expected 5 numbers"});
    expectCsvV2Error(plate + "# body_type,m,mesh,3,0,0,0,1,0,0,0,1,0,0,1,3\n",
                {"line 2: body type 0 (m): triangle 0: index 3 out of range (3 vertices)"});
    expectCsvV2Error(plate + "# body_type,m,mesh,3,0,0,0,1,0,0,0,1,0,0,1\n", {"line 2: body_type mesh: 3 vertices need"});
    expectCsvV2Error(plate + "# body_type,c,cube,1\n", {"line 2, column kind: 'cube' is not a body kind (pin, sheave, mesh)"});
    expectCsvV2Error(plate + "# body_field,force,N\n# body_field,force,N\n", {"line 3: a second body_field line"});
}

TEST(CsvV2, BadBodyRowsNameLineAndColumn) {
    // Line numbers: 8 header lines, the column names on 9, plates 10..13, body columns on 14.
    expectCsvV2Error(replaced(goodV2Csv(), "0,1,1,0.1,0,0,0,0,0,1,0\n", "0,1,1,0.1,0,0,0,0,0,0,0\n"),
                {"line 16, column qw: the orientation (0, 0, 0, 0) has zero length"});
    expectCsvV2Error(replaced(goodV2Csv(), "0,1,1,0.1,0,0,0,0,0,1,0\n", "0,1,1,0.1,0,0,nan,0,0,1,0\n"),
                {"line 16, column qw: 'nan' is not finite"});
    expectCsvV2Error(replaced(goodV2Csv(), "0,1,1,0.1,0,0,0,0,0,1,0\n", "0,1,1,inf,0,0,0,0,0,1,0\n"),
                {"line 16, column x: 'inf' is not a finite position"});
    expectCsvV2Error(replaced(goodV2Csv(), "0,2,2,0,0.1,", "0,2,5,0,0.1,"),
                {"line 17, column type: unknown body type 5 (the body_type lines define 3)"});
    expectCsvV2Error(replaced(goodV2Csv(), "0.5,0,0,0.001", "0.5,0,1,0.001"),
                {"line 19, column type: body 0 has type 1 here but 0 in the first frame"});
    expectCsvV2Error(replaced(goodV2Csv(), "0.5,1,1,0.1,0,0,0,0,0,1,0\n", ""), {"line 18: the body rows at time 0.5 lack body 1"});
    expectCsvV2Error(replaced(goodV2Csv(), "0.5,2,2,", "0.25,2,2,"),
                {"line 18, column frame_time: time 0.25 is not frame 1's (0.5)"});
    expectCsvV2Error(std::string(kV2Header) + kV2Columns + kPlates + kBodyColumns + "0,0,0,0,0,0,1,0,0,0,5\n0,1,1,0.1,0,0,0,0,0,1,0\n0,2,2,0,0.1,0,1,0,0,0,0\n",
                {"the body rows end with frame 0 (time 0)", "frame 1 (time 0.5) and later lack their bodies"});
    expectCsvV2Error(replaced(goodV2Csv(), kBodyColumns, "frame_time,body,type,x,y,z,qw,qx,qy\n"),
                {"line 14: missing column qz in the body table"});
    expectCsvV2Error(replaced(goodV2Csv(), "# body_field,force,N\n", ""),
                {"line 13: unknown column 'field' in the body table", "only after a '# body_field' line"});
    expectCsvV2Error(replaced(goodV2Csv(), "0,2,2,0,0.1,0,1,0,0,0,0\n", "0,2,2,0,0.1,0,1,0,0,0\n"),
                {"line 17: expected 11 fields (the body table), got 10"});
}

TEST(CsvV2, RandomMutationsNeverCrash) {
    const std::string text = goodV2Csv();
    std::mt19937_64 rng(3);
    const char alphabet[] = "0123456789.,-+e\n#abnqxyz ";
    std::vector<StripState> s;
    std::vector<BodyPose> p;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string t = text;
        for (int i = 0; i < 1 + int(rng() % 4); ++i) t[rng() % t.size()] = alphabet[rng() % (sizeof alphabet - 1)];
        try {
            const auto src = parseCsvResults(t, "chain.csv");
            for (size_t k = 0; k < src->info().frameCount(); ++k) {
                for (size_t c = 0; c < src->info().fieldCount(); ++c) src->readFrame(k, s, c);
                src->readBodyPoses(k, p);
                for (const BodyPose& b : p) EXPECT_EQ(bodyPoseIssue(b, src->info().bodiesHaveField), "");
            }
        } catch (const FormatError& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        }
    }
}

TEST(CsvV2, TheV2ExampleOfTheFormatDocumentReads) {
    std::ifstream in(std::string(STRIPVIEW_TEST_DATA) + "/../../docs/results-format.md");
    const std::string doc(std::istreambuf_iterator<char>(in), {});
    const size_t first = doc.find("```csv\n");
    const size_t begin = doc.find("```csv\n", first + 1), end = doc.find("```", begin + 7);
    ASSERT_NE(begin, std::string::npos);
    const auto src = parseCsvResults(doc.substr(begin + 7, end - begin - 7), "results-format.md");
    const ChainInfo& info = src->info();
    EXPECT_EQ(info.fieldCount(), 2u);
    EXPECT_EQ(info.bodyCount(), 2u);
    EXPECT_EQ(info.bodyTypes[1].kind, BodyKind::Sheave);
    std::vector<StripState> s;
    src->readFrame(1, s, 1);
    EXPECT_EQ(s[0].f1, 111);
    std::vector<BodyPose> p;
    src->readBodyPoses(1, p);
    EXPECT_EQ(p[0].field, 251);
    EXPECT_EQ(p[0].orientation.z, 0.0044);
}
