// `stripview study`: 20 small demo variants and a corrupt run give a table whose numbers are
// each run's own `info --json`, whose parameters are those the variants were made with, whose
// peak stress rises with the tension, and whose corrupt run is one row with its error while
// the other 20 are there; the same table serial and on 2 jobs, in CSV and JSON; bad options
// one line, exit 2, no file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/image.hpp"
#include "support/raw_results.hpp"
#include "support/run_process.hpp"

using stripview::test::expectRefusedRun;
using stripview::test::readCsv;
using stripview::test::readFile;
using stripview::test::runShell;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;

namespace study_cli_test {

struct Variant {
    double tension, misalignment;
    std::string file;
};

// 10 tensions x 2 misalignments, tiny (50 links x 2 plates, 12 frames), in d/runs/.
std::vector<Variant> makeVariants(const TempDir& d) {
    std::vector<Variant> v;
    runShell("mkdir -p " + shellQuote(d / "runs"));
    std::string script;
    for (int m = 0; m < 2; ++m)
        for (int t = 0; t < 10; ++t) {
            Variant x{600.0 + 300.0 * t, m * 1e-3, d / ("runs/run_" + std::to_string(m) + std::to_string(t) + ".svr")};
            char args[160];
            std::snprintf(args, sizeof args, " --tension %.17g --misalignment %.17g -o ", x.tension, x.misalignment);
            script += "$STRIPVIEW demo --links 50 --across 2 --frames 12 --no-pins --no-pulleys" + std::string(args) +
                      shellQuote(x.file) + " || exit 1\n";
            v.push_back(x);
        }
    EXPECT_EQ(runShell(script), 0);
    return v;
}

// The row of `file` (a copy: a missing column reads as null), or null.
nlohmann::json rowOf(const nlohmann::json& table, const std::string& file) {
    for (const nlohmann::json& r : table["rows"])
        if (r["file"] == file) return r;
    return nullptr;
}

}  // namespace study_cli_test

using namespace study_cli_test;

TEST(StudyCli, TableEqualsEachRunsInfoAndACorruptRunIsOneRow) {
    TempDir d;
    const std::vector<Variant> variants = makeVariants(d);
    const std::string bad = d.file("runs/bad.svr", readFile(variants[3].file).substr(0, 300));  // cut short
    auto r = runStripview("study " + shellQuote(d / "runs") + " -o " + shellQuote(d / "s.json") + " --jobs 2", "", 60);
    // The corrupt run: exit 2, its one line, the table written all the same.
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("bad.svr"), std::string::npos) << r.err;
    const nlohmann::json t = nlohmann::json::parse(readFile(d / "s.json"));
    ASSERT_EQ(t["rows"].size(), 21u);
    nlohmann::json badRow = rowOf(t, bad);
    ASSERT_TRUE(badRow.is_object());
    EXPECT_TRUE(badRow["error"].is_string());
    EXPECT_TRUE(badRow.contains("frames") && badRow["frames"].is_null());
    EXPECT_TRUE(badRow.contains("worst stress [MPa]") && badRow["worst stress [MPa]"].is_null());

    std::map<double, double> peakAtTension;  // misalignment 0
    for (const Variant& v : variants) {
        SCOPED_TRACE(v.file);
        nlohmann::json r0 = rowOf(t, v.file), *row = &r0;
        ASSERT_TRUE(row->is_object());
        EXPECT_TRUE((*row)["error"].is_null());
        EXPECT_EQ((*row)["tension [N]"].get<double>(), v.tension);
        EXPECT_EQ((*row)["misalignment [m]"].get<double>(), v.misalignment);
        const auto info = runStripview("info --json " + shellQuote(v.file));
        ASSERT_EQ(info.status, 0) << info.err;
        const nlohmann::json j = nlohmann::json::parse(info.out);
        for (const auto& [name, p] : j["parameters"].items())  // every parameter of the run, by its unit
            EXPECT_EQ((*row)[name + (p["unit"] == "" ? "" : " [" + p["unit"].get<std::string>() + "]")], p["value"]) << name;
        EXPECT_EQ((*row)["frames"], j["frames"]);
        EXPECT_EQ((*row)["plates"], j["plates"]);
        EXPECT_EQ((*row)["strain min"], j["strain"]["min"]);
        EXPECT_EQ((*row)["strain max"], j["strain"]["max"]);
        EXPECT_EQ((*row)["warnings"], j["warnings"].size());
        ASSERT_EQ(j["fields"].size(), 3u);
        for (const nlohmann::json& f : j["fields"]) {
            const std::string u = " [" + f["unit"].get<std::string>() + "]", n = f["name"];
            EXPECT_EQ((*row)[n + " min" + u], f["min"]) << n;
            EXPECT_EQ((*row)[n + " max" + u], f["max"]) << n;
        }
        ASSERT_EQ(j["worst"].size(), 4u);
        for (const nlohmann::json& w : j["worst"]) {
            std::string n = w["quantity"];
            if (n.rfind("field:", 0) == 0) n = n.substr(6);
            const std::string u = w["unit"] == "" ? "" : " [" + w["unit"].get<std::string>() + "]";
            EXPECT_EQ((*row)["worst " + n + u], w["value"]) << n;
            EXPECT_EQ((*row)["worst " + n + " plate"], w["plate"]) << n;
            EXPECT_EQ((*row)["worst " + n + " frame"], w["frame"]) << n;
            EXPECT_EQ((*row)["worst " + n + " time [s]"], w["time"]) << n;
        }
        if (v.misalignment == 0) peakAtTension[v.tension] = std::abs((*row)["worst stress [MPa]"].get<double>());
    }
    // The demo's stress grows with the tension it carries: the peak rises at every step.
    ASSERT_EQ(peakAtTension.size(), 10u);
    for (auto a = peakAtTension.begin(), b = std::next(a); b != peakAtTension.end(); ++a, ++b)
        EXPECT_GT(b->second, a->second) << "tension " << a->first << " -> " << b->first;

    // The trend over the tension: a panel per worst value, a curve per misalignment (SVG's
    // <text> read by Python's XML parser); a PNG of the asked size where there is no Cairo.
    const std::string trend = STRIPVIEW_WITH_CAIRO ? "trend.svg" : "trend.png";
    r = runStripview("study " + shellQuote(d / "runs") + " --x tension --width 900 -o " + shellQuote(d / trend), "", 60);
    EXPECT_EQ(r.status, 2) << r.err;  // the corrupt run, again
    if (STRIPVIEW_WITH_CAIRO) {
        const std::string script =
            "import sys, xml.etree.ElementTree as E\n"
            "for t in E.parse(sys.argv[1]).getroot().iter('{http://www.w3.org/2000/svg}text'): print(t.text)\n";
        ASSERT_EQ(runShell("/usr/bin/python3 -c " + shellQuote(script) + " " + shellQuote(d / trend) + " > " +
                           shellQuote(d / "words.txt")), 0);
        const std::string words = readFile(d / "words.txt");
        for (const char* w : {"tension [N]", "worst stress [MPa]", "worst strain", "misalignment 0 m",
                              "misalignment 0.001 m", "study of 21 runs"})
            EXPECT_NE(words.find(std::string(w) + "\n"), std::string::npos) << w << " in\n" << words;
        EXPECT_EQ(words.find("worst stress plate"), std::string::npos);  // a plate's index is no trend
    } else {
        EXPECT_EQ(stripview::readPng(d / trend).width, 900);
    }

    // The same table serial and as CSV: the rows in the folder's order, the same numbers.
    r = runStripview("study " + shellQuote(d / "runs") + " -o " + shellQuote(d / "s1.json") + " --jobs 1", "", 60);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(readFile(d / "s1.json"), readFile(d / "s.json"));
    r = runStripview("study " + shellQuote(d / "runs") + " -o " + shellQuote(d / "s.csv"), "", 60);
    EXPECT_EQ(r.status, 2) << r.err;
    const auto csv = readCsv(readFile(d / "s.csv"));
    ASSERT_EQ(csv.size(), 22u);
    ASSERT_EQ(csv[0].size(), t["columns"].size());
    for (size_t c = 0; c < csv[0].size(); ++c) EXPECT_EQ(csv[0][c], t["columns"][c]["name"]);
    EXPECT_EQ(csv[0].back(), "error");
    for (size_t i = 0; i < 21; ++i) {
        const nlohmann::json& row = t["rows"][i];
        EXPECT_EQ(csv[i + 1][0], row["file"]);
        if (row["file"] == bad) continue;  // its error may hold a comma: readCsv splits it
        ASSERT_EQ(csv[i + 1].size(), csv[0].size()) << i;
        for (size_t c = 1; c + 1 < csv[0].size(); ++c)
            EXPECT_EQ(std::stod(csv[i + 1][c]), row[csv[0][c]].get<double>()) << csv[0][c];
        EXPECT_EQ(csv[i + 1].back(), "");
    }
}

TEST(StudyCli, NumbersPicksTheColumnsAndAllReadIsExitZero) {
    TempDir d;
    const std::string a = d / "a.svr", b = d / "b.csv";
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 4 --no-pins --no-pulleys --tension 900 -o " + shellQuote(a)).status, 0);
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 4 --no-pins --no-pulleys --ratio 1.5 -o " + shellQuote(b)).status, 0);
    const auto r = runStripview("study " + shellQuote(a) + " " + shellQuote(b) + " --numbers frames,worst:field:stress -o " +
                                shellQuote(d / "s.csv"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto csv = readCsv(readFile(d / "s.csv"));
    ASSERT_EQ(csv.size(), 3u);
    const std::vector<std::string> head(csv[0].begin(), csv[0].end());
    // file, the parameters of both (the union), the asked numbers, error
    EXPECT_EQ(head.front(), "file");
    EXPECT_NE(std::find(head.begin(), head.end(), "tension [N]"), head.end());
    EXPECT_NE(std::find(head.begin(), head.end(), "ratio"), head.end());
    const auto at = std::find(head.begin(), head.end(), "frames");
    ASSERT_NE(at, head.end());
    EXPECT_EQ(std::vector<std::string>(at, head.end()),
              (std::vector<std::string>{"frames", "worst stress [MPa]", "worst stress plate", "worst stress frame",
                                        "worst stress time [s]", "error"}));
    EXPECT_EQ(csv[1][at - head.begin()], "4");
}

// A study's table left in the runs' folder is no run of the next study of that folder: it is
// left out with a note, and the runs are read as before. A CSV run beside it stays a run.
TEST(StudyCli, AnEarlierStudysTableInTheFolderIsNoRun) {
    TempDir d;
    runShell("mkdir -p " + shellQuote(d / "runs"));
    const std::string a = d / "runs/a.svr", b = d / "runs/b.csv";
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 3 --no-pins --no-pulleys -o " + shellQuote(a)).status, 0);
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 3 --no-pins --no-pulleys --tension 900 -o " + shellQuote(b)).status, 0);
    const std::string first = d / "runs/study.csv";
    const auto r1 = runStripview("study " + shellQuote(d / "runs") + " -o " + shellQuote(first));
    ASSERT_EQ(r1.status, 0) << r1.err;
    const auto r2 = runStripview("study " + shellQuote(d / "runs") + " -o " + shellQuote(d / "runs/again.json"));
    ASSERT_EQ(r2.status, 0) << r2.err;
    EXPECT_EQ(r2.err, "stripview study: note: " + first + ": left out, a study's table, not a run\n");
    const auto table = nlohmann::json::parse(readFile(d / "runs/again.json"));
    ASSERT_EQ(table["rows"].size(), 2u);
    EXPECT_EQ(table["rows"][0]["file"], a);
    EXPECT_EQ(table["rows"][1]["file"], b);
    EXPECT_EQ(readCsv(readFile(first)).size(), 3u) << "the earlier table is left as it was";
}

TEST(StudyCli, BadOptionsAreOneLineAndNoFile) {
    TempDir d;
    const std::string a = d / "a.svr";
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 2 --no-pins --no-pulleys -o " + shellQuote(a)).status, 0);
    const std::string in = shellQuote(a) + " -o " + shellQuote(d / "s.csv");
    expectRefusedRun("study " + in + " --numbers worst:bogus", "--numbers", d);
    expectRefusedRun("study " + in + " --jobs 0", "--jobs", d);
    expectRefusedRun("study " + shellQuote(a) + " -o " + shellQuote(d / "s.txt"), "-o", d);
    runShell("mkdir " + shellQuote(d / "empty"));
    expectRefusedRun("study " + shellQuote(d / "empty") + " -o " + shellQuote(d / "s.csv"), "no .svr or .csv", d);
    expectRefusedRun("study " + shellQuote(a) + " -o " + shellQuote(d / "t.png"), "--x", d);
    expectRefusedRun("study " + in + " --x tension", "--x", d);
    expectRefusedRun("study " + shellQuote(a) + " --x bogus -o " + shellQuote(d / "t.png"), "no run has the parameter 'bogus'", d);
    expectRefusedRun("study " + shellQuote(a) + " --x tension --numbers frames -o " + shellQuote(d / "t.png"), "no number to plot", d);
}
