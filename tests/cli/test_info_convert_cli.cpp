// `stripview info` and `stripview convert` as a user runs them: exit status, one-line
// messages, and no output file left behind by a failure.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstring>
#include <fstream>

#include "support/run_process.hpp"

using stripview::test::readFile;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;
using stripview::test::exists;
using stripview::test::expectOneLineError;

namespace {

const char* kInfoCsv =
    "# field,stress,MPa\n"
    "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
    "# plate_type,inner,0.0081,0.0129,0.006,0.0014,0.0098,0.003\n"
    "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1\n"
    "0,0,0,-0.00435,0,0,0.00435087,0,0,0,0.0001,1e-4,-1e-4,10,0,12,0\n"
    "0,1,1,0.00435,0,0,0.012450405,0,0,0.1,0.1,0,2e-4,5,0,6,0\n"
    "0.001,0,0,-0.00435,0.0001,0,0.004350435,0.0001,0,0,0.0002,1e-4,-1e-4,11,0,13,0\n"
    "0.001,1,1,0.00435,0.0001,0,0.01244919,0.0001,0,0,-0.0001,0,0,5,0,6,0\n";

}  // namespace

TEST(InfoCli, SummarizesACsvFile) {
    TempDir d;
    const std::string csv = d.file("chain.csv", kInfoCsv);
    const auto r = runStripview("info " + shellQuote(csv));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    for (const char* part : {"CSV form", "plates        2", "frames        2, time 0 .. 0.001 s", "stress [MPa]",
                             "outer", "inner", "0.0081", "x  -0.00435 .. 0.012450405", "y  0 .. 1e-04"})
        EXPECT_NE(r.out.find(part), std::string::npos) << part << " in\n" << r.out;
    // Numbers as every readout writes them (io/number_format.hpp): 1e-4 is "1e-04".
    // strain: +1e-4 at frame 0 plate 0, +5e-5 at (0, 1) and (1, 0), -1e-4 at (1, 1).
    const size_t strain = r.out.find("strain L/pitch - 1");
    ASSERT_NE(strain, std::string::npos) << r.out;
    const std::string line = r.out.substr(strain, r.out.find('\n', strain) - strain);
    EXPECT_NE(line.find("-1e-04 (1, 1)"), std::string::npos) << line;
    EXPECT_NE(line.find(" 1e-04 (0, 0)"), std::string::npos) << line;
    const size_t twist = r.out.find("twist phi1 - phi0");
    EXPECT_NE(r.out.substr(twist, 80).find("-1e-04 (1, 1)"), std::string::npos) << r.out;
    const size_t du1 = r.out.find("slope du1");
    EXPECT_NE(r.out.substr(du1, 80).find(" 2e-04 (0, 1)"), std::string::npos) << r.out;
}

TEST(ConvertCli, CsvToSvrToCsvRoundTrip) {
    TempDir d;
    const std::string csv = d.file("chain.csv", kInfoCsv), svr = d / "chain.svr", back = d / "back.csv";
    auto r = runStripview("convert " + shellQuote(csv) + " -o " + shellQuote(svr));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(readFile(svr).substr(0, 8), "STRIPVWR");
    EXPECT_FALSE(exists(svr + ".tmp"));
    r = runStripview("convert " + shellQuote(svr) + " --output " + shellQuote(back));
    ASSERT_EQ(r.status, 0) << r.err;

    // The same chain, to float32 precision of the chord and angles.
    r = runStripview("info " + shellQuote(svr));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("version 3"), std::string::npos);
    const auto a = runStripview("info " + shellQuote(csv)), b = runStripview("info " + shellQuote(back));
    ASSERT_EQ(b.status, 0) << b.err;
    auto body = [](const std::string& s) { return s.substr(s.find("\nplates")); };
    const std::string ba = body(a.out), bb = body(b.out);
    EXPECT_EQ(ba.substr(0, ba.find("bounding")), bb.substr(0, bb.find("bounding")));
    EXPECT_NE(bb.find("x  -0.00435"), std::string::npos) << bb;

    // svr -> csv -> svr is stable: the second csv reads back to the same states.
    const std::string svr2 = d / "again.svr", back2 = d / "again.csv";
    ASSERT_EQ(runStripview("convert " + shellQuote(back) + " -o " + shellQuote(svr2)).status, 0);
    ASSERT_EQ(runStripview("convert " + shellQuote(svr2) + " -o " + shellQuote(back2)).status, 0);
    const std::string t1 = readFile(back), t2 = readFile(back2);
    EXPECT_EQ(t1.substr(0, t1.find("frame_time")), t2.substr(0, t2.find("frame_time")));
    EXPECT_EQ(std::count(t1.begin(), t1.end(), '\n'), std::count(t2.begin(), t2.end(), '\n'));
}

TEST(InfoCli, BadFilesExitWithTwoAndOneLine) {
    TempDir d;
    expectOneLineError(runStripview("info " + shellQuote(d / "missing.svr")), "missing.svr: cannot open");
    expectOneLineError(runStripview("info " + shellQuote(d.file("x.svr", "not a results file at all"))),
                       "x.svr: not a stripview results file");
    std::string bad = kInfoCsv;
    bad.replace(bad.find("0.0002"), 6, "2x");
    expectOneLineError(runStripview("info " + shellQuote(d.file("bad.csv", bad))),
                       "bad.csv: line 7, column phi1: '2x' is not a number");

    // A NaN plate: info is an error naming frame, plate and field; convert keeps it with a warning.
    std::string nan = kInfoCsv;
    nan.replace(nan.find("-0.0001,0,0,5"), 7, "nan");
    const std::string nanCsv = d.file("nan.csv", nan), nanSvr = d / "nan.svr";
    expectOneLineError(runStripview("info " + shellQuote(nanCsv)), "nan.csv: frame 1, plate 1: phi1 is NaN");
    const auto c = runStripview("convert " + shellQuote(nanCsv) + " -o " + shellQuote(nanSvr));
    EXPECT_EQ(c.status, 0) << c.err;
    EXPECT_NE(c.err.find("warning: 1 plate states are not finite"), std::string::npos) << c.err;
    EXPECT_NE(c.err.find("frame 1, plate 1: phi1 is NaN"), std::string::npos) << c.err;
    expectOneLineError(runStripview("info " + shellQuote(nanSvr)), "nan.svr: frame 1, plate 1: phi1 is NaN");

    // A truncated .svr.
    const std::string svr = d / "chain.svr";
    ASSERT_EQ(runStripview("convert " + shellQuote(d.file("chain.csv", kInfoCsv)) + " -o " + shellQuote(svr)).status, 0);
    const std::string bytes = readFile(svr);
    const std::string cut = d.file("cut.svr", bytes.substr(0, bytes.size() - 30));
    expectOneLineError(runStripview("info " + shellQuote(cut)), "cut.svr: truncated");
    const auto u = runStripview("info");
    EXPECT_EQ(u.status, 2);
    EXPECT_EQ(u.out, "");
}

TEST(ConvertCli, ErrorsLeaveNoOutput) {
    TempDir d;
    const std::string csv = d.file("chain.csv", kInfoCsv);
    expectOneLineError(runStripview("convert " + shellQuote(csv) + " -o " + shellQuote(d / "out.txt")),
                       "out.txt: unknown form (the name must end in .svr or .csv)");
    EXPECT_FALSE(exists(d / "out.txt"));
    expectOneLineError(runStripview("convert " + shellQuote(d.file("in.dat", "x")) + " -o " + shellQuote(d / "o.svr")),
                       "in.dat: unknown form");

    std::string bad = kInfoCsv;
    bad.replace(bad.find("0.001,1,1"), 9, "0.001,2,1");  // plate 2 is not in the first frame
    for (const char* out : {"out.svr", "out.csv"}) {
        SCOPED_TRACE(out);
        expectOneLineError(runStripview("convert " + shellQuote(d.file("bad.csv", bad)) + " -o " + shellQuote(d / out)),
                           "bad.csv: line 8, column plate: plate 2 is not in the first frame");
        EXPECT_FALSE(exists(d / out));
        EXPECT_FALSE(exists(d / out + ".tmp"));
    }
    // A number beyond float32 fails while writing: the old output stays as it was.
    std::string huge = kInfoCsv;
    huge.replace(huge.find("1e-4,-1e-4,11"), 4, "1e39");
    const std::string old = d.file("old.svr", "previous contents");
    expectOneLineError(runStripview("convert " + shellQuote(d.file("huge.csv", huge)) + " -o " + shellQuote(old)),
                       "frame 1, plate 0: du0 = 1e+39 does not fit");
    EXPECT_EQ(readFile(old), "previous contents");
    EXPECT_FALSE(exists(old + ".tmp"));

    const auto missingOutput = runStripview("convert " + shellQuote(csv));
    EXPECT_EQ(missingOutput.status, 2);
    const auto unwritable = runStripview("convert " + shellQuote(csv) + " -o /nonexistent-dir/out.svr");
    EXPECT_EQ(unwritable.status, 1) << unwritable.err;
    EXPECT_NE(unwritable.err.find("/nonexistent-dir/out.svr"), std::string::npos) << unwritable.err;
}
