// `stripview study ... -o study.html`: the page's table, read back from the file, is the CSV
// output's (every run's row, every number exactly, shown as io/number_format writes it), the
// corrupt run's error line is in its row, each run links to itself from the report, and the
// trend plot and a small chain map per run read are in it, with no element id twice. A run
// at a URL (a real nginx) is linked by its URL, with the numbers of the file on disk.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/number_format.hpp"
#include "support/nginx.hpp"
#include "support/raw_results.hpp"
#include "support/run_process.hpp"

using stripview::test::readCsv;
using stripview::test::readFile;
using stripview::test::runShell;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;

namespace study_html_cli_test {

struct HtmlCell {
    bool hasValue = false;
    std::string value, text;  // data-v and the shown text, entities decoded, tags dropped
};
struct HtmlRow {
    std::string run, cls;
    std::vector<HtmlCell> cells;
};

std::string decode(std::string s) {
    s = std::regex_replace(s, std::regex("<[^>]*>"), "");
    const std::pair<const char*, const char*> entities[] = {{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
    for (const auto& [from, to] : entities)
        for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += std::string(to).size()) s.replace(at, std::string(from).size(), to);
    return s;
}

// The columns' names, and their kinds (file, parameter, number, error).
std::vector<std::string> headers(const std::string& html, std::vector<std::string>* kinds = nullptr) {
    std::vector<std::string> out;
    const std::regex th("<th data-kind=\"([a-z]+)\" data-sort=\"[a-z]+\"[^>]*>([^<]*)</th>");
    for (std::sregex_iterator i(html.begin(), html.end(), th), end; i != end; ++i) {
        out.push_back(decode((*i)[2]));
        if (kinds) kinds->push_back((*i)[1]);
    }
    return out;
}

std::vector<HtmlRow> rows(const std::string& html) {
    std::vector<HtmlRow> out;
    const std::regex tr("<tr data-run=\"([^\"]*)\" data-i=\"[0-9]+\"( class=\"([a-z]+)\")?>(.*)</tr>");
    const std::regex td("<td( data-v=\"([^\"]*)\")?[^>]*>(.*?)</td>");
    for (std::sregex_iterator i(html.begin(), html.end(), tr), end; i != end; ++i) {
        HtmlRow r{decode((*i)[1]), (*i)[3], {}};
        const std::string cells = (*i)[4];
        for (std::sregex_iterator j(cells.begin(), cells.end(), td); j != end; ++j)
            r.cells.push_back({(*j)[1].matched, decode((*j)[2]), decode((*j)[3])});
        out.push_back(r);
    }
    return out;
}

size_t count(const std::string& s, const std::string& what) {
    size_t n = 0;
    for (size_t at = 0; (at = s.find(what, at)) != std::string::npos; at += what.size()) ++n;
    return n;
}

}  // namespace study_html_cli_test

using namespace study_html_cli_test;

TEST(StudyHtmlCli, TableEqualsTheCsvAndACorruptRunIsItsLine) {
    TempDir d;
    runShell("mkdir -p " + shellQuote(d / "runs"));
    std::string script;
    for (const char* v : {"--tension 600", "--tension 1500", "--tension 600 --misalignment 1e-3", "--tension 1500 --misalignment 1e-3"})
        script += "$STRIPVIEW demo --links 50 --across 2 --frames 12 --no-pins --no-pulleys " + std::string(v) + " -o " +
                  shellQuote(d / ("runs/" + std::to_string(script.size()) + " run.svr")) + " || exit 1\n";
    ASSERT_EQ(runShell(script), 0);
    const auto csvRun = runStripview("study " + shellQuote(d / "runs") + " -o " + shellQuote(d / "s.csv"));
    ASSERT_EQ(csvRun.status, 0) << csvRun.err;
    d.file("runs/bad.svr", readFile(d / "runs/0 run.svr").substr(0, 300));  // cut short
    const auto html = runStripview("study " + shellQuote(d / "runs") + " --viewer http://example.org/viewer/ -o " +
                                   shellQuote(d / "runs/study.html"), "", 60);
    EXPECT_EQ(html.status, 2) << html.err;  // the corrupt run
    EXPECT_EQ(std::count(html.err.begin(), html.err.end(), '\n'), 1) << html.err;
    const auto json = runStripview("study " + shellQuote(d / "runs") + " -o " + shellQuote(d / "s.json"), "", 60);
    const nlohmann::json j = nlohmann::json::parse(readFile(d / "s.json"));
    const auto csv = readCsv(readFile(d / "s.csv"));  // the four runs read, before the corrupt one
    ASSERT_EQ(csv.size(), 5u);

    const std::string page = readFile(d / "runs/study.html");
    std::printf("study.html: %zu bytes for 5 runs\n", page.size());
    EXPECT_LT(page.size(), 400000u) << "small multiples small in bytes";
    EXPECT_NE(page.find("data-viewer=\"http://example.org/viewer/\""), std::string::npos);
    std::vector<std::string> kind;
    EXPECT_EQ(headers(page, &kind), csv[0]);
    ASSERT_EQ(kind.size(), csv[0].size());
    EXPECT_EQ(kind.front(), "file");
    EXPECT_EQ(kind.back(), "error");
    EXPECT_GE(std::count(kind.begin(), kind.end(), "parameter"), 2);
    const std::vector<HtmlRow> table = rows(page);
    ASSERT_EQ(table.size(), 5u);
    std::map<std::string, const HtmlRow*> byFile;
    for (const HtmlRow& r : table) byFile[r.cells.at(0).value] = &r;
    size_t kinds = 0;
    for (size_t i = 1; i < csv.size(); ++i) {
        SCOPED_TRACE(csv[i][0]);
        ASSERT_EQ(byFile.count(csv[i][0]), 1u);
        const HtmlRow& r = *byFile[csv[i][0]];
        EXPECT_EQ(r.cells[0].text, " " + csv[i][0]);  // after the compare checkbox
        // its link: its path from the report's folder (beside it), URL-encoded
        EXPECT_EQ(r.run, std::regex_replace(csv[i][0].substr(csv[i][0].rfind('/') + 1), std::regex(" "), "%20"));
        EXPECT_EQ(r.cls, "");
        ASSERT_EQ(r.cells.size(), csv[i].size());
        for (size_t c = 1; c < csv[i].size(); ++c) {
            SCOPED_TRACE(csv[0][c]);
            const HtmlCell& h = r.cells[c];
            if (csv[i][c].empty()) {
                EXPECT_FALSE(h.hasValue);
                EXPECT_EQ(h.text, "");
                continue;
            }
            ASSERT_TRUE(h.hasValue);
            const double v = std::stod(csv[i][c]);
            EXPECT_EQ(std::stod(h.value), v);  // exactly the CSV's number
            const bool integer = csv[i][c].find_first_not_of("0123456789") == std::string::npos;
            const bool parameter = kind[c] == "parameter";
            EXPECT_EQ(h.text, integer ? csv[i][c] : parameter ? stripview::exactNumber(v) : stripview::formatValue(v));
            kinds += !integer && !parameter;
        }
    }
    EXPECT_GT(kinds, 20u) << "real numbers shown by formatValue";
    // The corrupt run: its row, its error line as the JSON's, no numbers, no compare.
    ASSERT_EQ(byFile.count(d / "runs/bad.svr"), 1u);
    const HtmlRow& bad = *byFile[d / "runs/bad.svr"];
    EXPECT_EQ(bad.cls, "failed");
    EXPECT_EQ(bad.run, "bad.svr");
    std::string error;
    for (const auto& row : j["rows"])
        if (row["file"] == d / "runs/bad.svr") error = row["error"];
    ASSERT_FALSE(error.empty());
    EXPECT_EQ(bad.cells.back().text, error);
    for (size_t c = 1; c + 1 < bad.cells.size(); ++c) EXPECT_FALSE(bad.cells[c].hasValue) << c;
    EXPECT_EQ(count(page, "class=\"pick\" aria-label=\"compare " + d / "runs/bad.svr" + "\" disabled>"), 1u);

    // The trends (one per parameter that varies: tension, misalignment) and a map per run read.
    EXPECT_EQ(count(page, "<figure class=\"trend\">"), 2u);
    if (STRIPVIEW_WITH_CAIRO) {
        EXPECT_EQ(count(page, "<svg"), 2u);
        EXPECT_EQ(page.find("<?xml"), std::string::npos);
    }
    EXPECT_EQ(count(page, "<img src=\"data:image/png;base64,"), 4u + (STRIPVIEW_WITH_CAIRO ? 0 : 2));
    EXPECT_EQ(count(page, "no map: "), 1u);
    std::set<std::string> ids;
    const std::regex id(" id=\"([^\"]*)\"");
    for (std::sregex_iterator i(page.begin(), page.end(), id), end; i != end; ++i)
        EXPECT_TRUE(ids.insert((*i)[1]).second) << "id twice: " << (*i)[1];
    // The page's own ids, and with Cairo the trend SVGs' glyph and clip ids, prefixed per plot.
    EXPECT_GT(ids.size(), STRIPVIEW_WITH_CAIRO ? 10u : 1u);
}

TEST(StudyHtmlCli, MapAndViewerAreTheHtmlsOptions) {
    TempDir d;
    const std::string a = d / "a.svr";
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 3 --no-pins --no-pulleys -o " + shellQuote(a)).status, 0);
    stripview::test::expectRefusedRun("study " + shellQuote(a) + " --map strain -o " + shellQuote(d / "s.csv"), "--map", d);
    stripview::test::expectRefusedRun("study " + shellQuote(a) + " --viewer '' -o " + shellQuote(d / "s.html"), "--viewer", d);
    stripview::test::expectRefusedRun("study " + shellQuote(a) + " --viewer v.html -o " + shellQuote(d / "s.csv"),
                                      "--viewer: only the .html output", d);
    // A quantity the run lacks: no map, the numbers all the same (exit 0).
    const auto r = runStripview("study " + shellQuote(a) + " --map field:bogus -o " + shellQuote(d / "s.html"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string page = readFile(d / "s.html");
    EXPECT_EQ(count(page, "no map: "), 1u);
    EXPECT_NE(page.find("bogus"), std::string::npos);
    EXPECT_EQ(rows(page).size(), 1u);
}

TEST(StudyHtmlCli, ARunAtAUrlIsLinkedByItsUrl) {
    if (!STRIPVIEW_WITH_CURL) GTEST_SKIP() << "built without libcurl: URLs refused";
    TempDir d;
    ASSERT_EQ(runStripview("demo --links 50 --across 2 --frames 4 --no-pins --no-pulleys -o " + shellQuote(d / "a.svr")).status, 0);
    stripview::test::Nginx web(d.path);
    if (!web.skip.empty()) GTEST_SKIP() << web.skip;
    const auto r = runStripview("study " + web.url("a.svr") + " " + shellQuote(d / "a.svr") + " -o " + shellQuote(d / "s.html"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<HtmlRow> t = rows(readFile(d / "s.html"));
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[0].run, web.url("a.svr"));
    EXPECT_EQ(t[1].run, "a.svr");
    ASSERT_EQ(t[0].cells.size(), t[1].cells.size());
    for (size_t c = 1; c < t[0].cells.size(); ++c) EXPECT_EQ(t[0].cells[c].value, t[1].cells[c].value) << c;
}
