// The CSV form: what a user's simulator writes, read back exactly, and each bad case named.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "chain/csv_results.hpp"
#include "chain/results_file.hpp"
#include "support/temp_dir.hpp"
#include "support/files.hpp"

using namespace stripview;
using stripview::test::replaced;

namespace {

const char* kHeader =
    "# a simulation of two plates\n"
    "# field,stress,MPa\n"
    "# plate_type,name,pitch,length,height,thickness,window_length,window_height\n"
    "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
    "# plate_type,inner,0.0081,0.0129,0.006,0.0014,0.0098,0.003\n";
const char* kColumns = "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1\n";

std::string row(double t, int plate, int type, double ax = -0.004, const std::string& phi1 = "0.0001") {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%g,%d,%d,%g,0.01,0,0.0047,0.01,0,0,%s,1e-4,-2e-4,10,1,20,-1\n", t, plate,
                  type, ax, phi1.c_str());
    return buf;
}

std::string good() { return kHeader + std::string(kColumns) + row(0, 0, 0) + row(0, 1, 1) + row(0.5, 0, 0) + row(0.5, 1, 1); }

// Parsing `text` fails with one line that contains every one of `parts`.
void expectError(const std::string& text, std::initializer_list<std::string> parts) {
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

std::string readDoc() {
    std::ifstream in(std::string(STRIPVIEW_TEST_DATA) + "/../../docs/results-format.md");
    return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(CsvResults, ReadsTheDocumentedForm) {
    const auto src = parseCsvResults(good(), "chain.csv");
    const ChainInfo& info = src->info();
    ASSERT_EQ(info.types.size(), 2u);
    EXPECT_EQ(info.types[1].name, "inner");
    EXPECT_EQ(info.types[1].pitch, 0.0081);
    EXPECT_EQ(info.types[0].windowHeight, 0.003);
    EXPECT_EQ(info.plateType, (std::vector<uint32_t>{0, 1}));
    EXPECT_EQ(info.frameTimes, (std::vector<double>{0, 0.5}));
    EXPECT_EQ(info.fields[0].name, "stress");
    EXPECT_EQ(info.fields[0].unit, "MPa");
    std::vector<StripState> s;
    src->readFrame(1, s);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[1].A, glm::dvec3(-0.004, 0.01, 0));
    EXPECT_EQ(s[1].B, glm::dvec3(0.0047, 0.01, 0));
    EXPECT_EQ(s[1].phi1, 0.0001);
    EXPECT_EQ(s[1].du1, -2e-4);
    EXPECT_EQ(s[1].f1, 20);
    EXPECT_EQ(s[1].g1, -1);
}

TEST(CsvResults, TheExampleOfTheFormatDocumentReads) {
    const std::string doc = readDoc();
    const size_t begin = doc.find("```csv\n"), end = doc.find("```", begin + 7);
    ASSERT_NE(begin, std::string::npos);
    const auto src = parseCsvResults(doc.substr(begin + 7, end - begin - 7), "results-format.md");
    EXPECT_EQ(src->info().plateCount(), 2u);
    EXPECT_EQ(src->info().frameCount(), 2u);
    EXPECT_EQ(src->info().types[1].name, "inner");
    std::vector<StripState> s;
    src->readFrame(1, s);
    EXPECT_NEAR(glm::length(s[1].B - s[1].A) / 0.0081 - 1, -1e-4, 1e-12);
}

TEST(CsvResults, ToleratesOrderSpacesCrlfBomAndOptionalFieldColumns) {
    std::string text = "\xEF\xBB\xBF# plate_type, outer ,0.0087,0.0137,0.006,0.0014,0.0104,0.003\r\n\r\n"
                       "plate, frame_time,type,Bx,By,Bz,Ax,Ay,Az,du1,du0,phi1,phi0\r\n"
                       "1,0,0,1,2,3,4,5,6,7,8,9,10\r\n"
                       "# a comment between rows\n"
                       "0,0,0,11,12,13,14,15,16,17,18,19,20\n"
                       "\n"
                       "0, 2.5 ,0,21,22,23,24,25,26,27,28,29,30\n"
                       "1,2.5,0,31,32,33,34,35,36,37,38,39,40";  // no final newline
    const auto src = parseCsvResults(text, "x.csv");
    EXPECT_EQ(src->info().types[0].name, "outer");
    EXPECT_EQ(src->info().fields[0].name, "stress") << "the default when there is no field line";
    std::vector<StripState> s;
    src->readFrame(0, s);
    EXPECT_EQ(s[1].B, glm::dvec3(1, 2, 3));
    EXPECT_EQ(s[1].A, glm::dvec3(4, 5, 6));
    EXPECT_EQ(s[1].du1, 7);
    EXPECT_EQ(s[1].phi0, 10);
    EXPECT_EQ(s[0].A.x, 14);
    EXPECT_EQ(s[0].f0, 0);
    EXPECT_EQ(s[0].g1, 0);
    src->readFrame(1, s);
    EXPECT_EQ(s[1].phi0, 40);
    EXPECT_EQ(s[0].B.x, 21);
}

TEST(CsvResults, NonFiniteStateNumbersAreKeptForTheRendererToSkip) {
    const auto src = parseCsvResults(kHeader + std::string(kColumns) + row(0, 0, 0) + row(0, 1, 1, -0.004, "nan"),
                                     "chain.csv");
    std::vector<StripState> s;
    src->readFrame(0, s);
    const auto bad = findInvalidPlates(s);
    ASSERT_EQ(bad.size(), 1u);
    EXPECT_EQ(describeIssue("chain.csv", 0, bad[0]), "chain.csv: frame 0, plate 1: phi1 is NaN");
}

TEST(CsvResults, WriteThenReadIsExact) {
    ChainInfo info;
    PlateType t;
    t.name = "outer";
    info.types = {t, t};
    info.types[1].name = "";
    info.plateType = {0, 1, 1, 0, 0};
    info.frameTimes = {0, 1e-3, 2e-3};
    info.fields[0].name = "strain energy";
    info.fields[0].unit = "J/m^3";
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    std::vector<StripState> states(15);
    for (StripState& s : states) {
        s.A = {u(rng), u(rng), u(rng)};
        s.B = s.A + glm::dvec3(0.0087 * (1 + 1e-4 * u(rng)), 1e-7 * u(rng), 0);
        s.phi0 = u(rng);
        s.phi1 = s.phi0 + 1e-5 * u(rng);
        s.du0 = 1e-4 * u(rng);
        s.du1 = 1e-300 * u(rng);
        s.f0 = 1e6 * u(rng);
        s.g0 = u(rng);
        s.f1 = u(rng);
        s.g1 = u(rng);
    }
    states[7].f1 = INFINITY;
    MemorySource src(info, states);
    const test::TempDir dir;
    const std::string path = dir / "out.csv";
    size_t calls = 0;
    writeCsvResults(path, src, [&](size_t, size_t) { ++calls; });
    EXPECT_EQ(calls, 3u);
    struct stat st {};
    EXPECT_NE(::stat((path + ".tmp").c_str(), &st), 0);
    const auto back = readCsvResults(path);
    EXPECT_EQ(back->info().plateType, info.plateType);
    EXPECT_EQ(back->info().frameTimes, info.frameTimes);
    EXPECT_EQ(back->info().fields[0].name, "strain energy");
    EXPECT_EQ(back->info().fields[0].unit, "J/m^3");
    EXPECT_EQ(back->info().types[1].name, "");
    EXPECT_EQ(back->info().types[1].windowLength, t.windowLength);
    for (size_t k = 0; k < 3; ++k)
        for (size_t i = 0; i < 5; ++i)
            ASSERT_EQ(std::memcmp(back->frame(k) + i, src.frame(k) + i, sizeof(StripState)), 0) << k << " " << i;
    std::remove(path.c_str());

    info.types[0].name = "a,b";
    MemorySource comma(info, states);
    EXPECT_THROW(writeCsvResults(path, comma), FormatError);
    EXPECT_NE(::stat(path.c_str(), &st), 0);
}

TEST(CsvResults, MissingUnknownAndRepeatedColumns) {
    for (const char* c : {"frame_time", "plate", "type", "Ax", "By", "phi0", "phi1", "du0", "du1"}) {
        SCOPED_TRACE(c);
        std::string cols = kColumns;
        const size_t at = cols.find(std::string(c) + ",");
        cols.erase(at, std::strlen(c) + 1);
        expectError(kHeader + cols, {"line 6", std::string("missing column ") + c});
    }
    expectError(kHeader + replaced(kColumns, "phi1", "phi_1"), {"line 6", "unknown column 'phi_1'"});
    expectError(kHeader + replaced(kColumns, "phi1", "phi0"), {"line 6", "column phi0 appears twice"});
}

TEST(CsvResults, GarbageNumbersNameLineAndColumn) {
    const std::string base = kHeader + std::string(kColumns) + row(0, 0, 0);
    expectError(base + row(0, 1, 1, -0.004, "abc"), {"line 8, column phi1: 'abc' is not a number"});
    expectError(base + row(0, 1, 1, -0.004, "1.5x"), {"line 8, column phi1: '1.5x' is not a number"});
    expectError(base + row(0, 1, 1, -0.004, "1e999"), {"line 8, column phi1: '1e999' is out of range"});
    expectError(base + row(0, 1, 1, -0.004, ""), {"line 8, column phi1: empty"});
    expectError(base + row(0, 1, 1, -0.004, "1 2"), {"line 8, column phi1: '1 2' is not a number"});
    expectError(base + replaced(row(0, 1, 1), "0,1,1,", "0,1.5,1,"), {"line 8, column plate: '1.5' is not a plate index"});
    expectError(base + replaced(row(0, 1, 1), "0,1,1,", "0,-1,1,"), {"line 8, column plate: '-1'"});
    expectError(base + replaced(row(0, 1, 1), "0,1,1,", "x,1,1,"), {"line 8, column frame_time: 'x' is not a number"});
    expectError(base + replaced(row(0, 1, 1), "0,1,1,", "nan,1,1,"), {"line 8, column frame_time: 'nan' is not a finite time"});
    expectError(base + "0,1,1,2\n", {"line 8: expected 17 fields, got 4"});
    // A tiny number underflows to a denormal: that is a number.
    EXPECT_NO_THROW(parseCsvResults(base + row(0, 1, 1, -0.004, "1e-310"), "chain.csv"));
    // Decimal text only (fast_float): no hex; strtod's leading '+' is still a sign.
    expectError(base + row(0, 1, 1, -0.004, "0x1p3"), {"line 8, column phi1: '0x1p3' is not a number"});
    expectError(base + row(0, 1, 1, -0.004, "-1e999"), {"line 8, column phi1: '-1e999' is out of range"});
    expectError(base + row(0, 1, 1, -0.004, "++1"), {"line 8, column phi1: '++1' is not a number"});
    std::vector<StripState> plus;
    parseCsvResults(base + row(0, 1, 1, -0.004, "+1.5e-4"), "chain.csv")->readFrame(0, plus);
    ASSERT_EQ(plus.size(), 2u);
    EXPECT_EQ(plus[1].phi1, 1.5e-4);
}

TEST(CsvResults, TypesAndPlateSets) {
    const std::string base = kHeader + std::string(kColumns);
    expectError(base + row(0, 0, 0) + row(0, 1, 2), {"line 8, column type: unknown plate type 2", "define 2"});
    expectError(base + row(0, 0, 0) + row(0, 1, 1) + row(1, 0, 0), {"the frame at time 1 lacks plate 1", "line 9"});
    expectError(base + row(0, 0, 0) + row(0, 1, 1) + row(1, 0, 0) + row(1, 1, 1) + row(1, 2, 0),
                {"line 11, column plate: plate 2 is not in the first frame (plates 0..1)"});
    expectError(base + row(0, 0, 0) + row(0, 1, 1) + row(1, 1, 1) + row(1, 1, 1),
                {"line 10, column plate: plate 1 appears twice in the frame at time 1 (also on line 9)"});
    expectError(base + row(0, 0, 0) + row(0, 0, 1), {"line 8, column plate: plate 0 appears twice", "also on line 7"});
    expectError(base + row(0, 0, 0) + row(0, 2, 1), {"line 8, column plate: plate 2 out of range", "numbered 0..1"});
    expectError(base + row(0, 0, 0) + row(0, 1, 1) + row(1, 0, 0) + row(1, 1, 0),
                {"line 10, column type: plate 1 has type 0 here but 1 in the first frame"});
    expectError(base + row(1, 0, 0) + row(1, 1, 1) + row(0.5, 0, 0),
                {"line 9, column frame_time: time 0.5 is before the previous frame's 1"});
    expectError(base + row(0, 0, 0) + row(1, 0, 0) + row(0, 1, 1), {"line 9, column frame_time: time 0 is before"});
}

TEST(CsvResults, HeaderLines) {
    expectError(std::string(kColumns) + row(0, 0, 0), {"line 1: no '# plate_type,...' line"});
    expectError(kHeader + std::string(kColumns) + "# plate_type,x,1,2,1,1,0,0\n" + row(0, 0, 0),
                {"line 7: plate_type lines must come before the column names"});
    expectError("# plate_type,outer,0.0087,0.0137\n", {"line 1: plate_type: expected 8 fields", "got 4"});
    expectError("# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,zero\n",
                {"line 1, column window_height: 'zero' is not a number"});
    expectError("#\n# plate_type,outer,-0.0087,0.0137,0.006,0.0014,0.0104,0.003\n",
                {"line 2: plate type 0 (outer): pitch is -0.0087, must be > 0"});
    expectError("# field,stress,MPa\n# field,stress,MPa\n", {"line 2: field 'stress' is defined twice (field 0)"});
    expectError("# field,stress\n", {"line 1: field: expected 3 fields"});
    expectError(kHeader + std::string(kColumns), {"no data rows"});
    expectError("", {"no column names"});
    expectError("# only comments\n\n", {"no column names"});
}

TEST(CsvResults, FileErrors) {
    try {
        readCsvResults("/nonexistent/chain.csv");
        ADD_FAILURE();
    } catch (const FormatError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/chain.csv: cannot open", 0), 0u) << e.what();
    }
    EXPECT_TRUE(hasExtension("a/b.CSV", "csv"));
    EXPECT_FALSE(hasExtension("a/bcsv", "csv"));
    EXPECT_FALSE(hasExtension("csv", "csv"));
}

TEST(CsvResults, RandomMutationsNeverCrash) {
    const std::string base = good();
    std::mt19937_64 rng(3);
    const char alphabet[] = "0123456789.,-+eE#\n\r nanifx";
    size_t parsed = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string t = base;
        for (int i = 0, n = 1 + int(rng() % 3); i < n; ++i) {
            const size_t at = rng() % t.size();
            switch (rng() % 3) {
                case 0: t[at] = alphabet[rng() % (sizeof alphabet - 1)]; break;
                case 1: t.erase(at, 1 + rng() % 5); break;
                default: t.insert(at, 1, alphabet[rng() % (sizeof alphabet - 1)]);
            }
        }
        try {
            parseCsvResults(t, "chain.csv");
            ++parsed;
        } catch (const FormatError& e) {
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        }
    }
    EXPECT_GT(parsed, 0u);
}
