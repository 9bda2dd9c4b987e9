// `history` and `map` plots as PDF and SVG (Cairo, analysis/plot_cairo.cpp) against their PNG:
// the PDF rasterised by poppler's pdftoppm at the PNG's size, the PNG decoded by ffmpeg (not by
// stripview's stb), compared pixel by pixel within a tolerance that a different plot exceeds;
// the SVG parsed by Python's xml.etree and its words read back. Without Cairo
// (STRIPVIEW_WITH_CAIRO=OFF) .pdf and .svg are refused before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "support/run_process.hpp"

using stripview::test::readFile;
using stripview::test::runShell;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;

namespace plot_files_test {

struct Rgb {
    int width = 0, height = 0;
    std::vector<unsigned char> bytes;  // 3 per pixel
};

// A binary PPM (P6, maxval 255), as pdftoppm and ffmpeg write it.
Rgb readPpm(const std::string& path) {
    const std::string b = readFile(path);
    Rgb r;
    size_t at = 0;
    std::vector<int> header;
    if (b.compare(0, 2, "P6") != 0) return r;
    at = 2;
    while (header.size() < 3 && at < b.size()) {
        while (at < b.size() && (std::isspace((unsigned char)b[at]) || b[at] == '#')) {
            if (b[at] == '#') at = b.find('\n', at);
            ++at;
        }
        size_t end = at;
        while (end < b.size() && std::isdigit((unsigned char)b[end])) ++end;
        header.push_back(std::atoi(b.substr(at, end - at).c_str()));
        at = end;
    }
    ++at;  // the one whitespace after maxval
    if (header.size() != 3 || header[2] != 255) return r;
    r.width = header[0], r.height = header[1];
    r.bytes.assign(b.begin() + long(at), b.end());
    if (r.bytes.size() != size_t(r.width) * size_t(r.height) * 3) r = {};
    return r;
}

Rgb pngByFfmpeg(const std::string& png, const std::string& ppm) {
    EXPECT_EQ(runShell("ffmpeg -loglevel error -y -i " + shellQuote(png) + " -f image2 -c:v ppm " + shellQuote(ppm)), 0);
    return readPpm(ppm);
}

Rgb pdfByPoppler(const std::string& pdf, int width, int height, const std::string& base) {
    EXPECT_EQ(runShell("pdftoppm -r 72 -scale-to-x " + std::to_string(width) + " -scale-to-y " + std::to_string(height) +
                       " -singlefile " + shellQuote(pdf) + " " + shellQuote(base)),
              0);
    return readPpm(base + ".ppm");
}

// The share of pixels whose largest channel difference is above 64 (antialiased edges drawn
// by two rasterisers differ by less, or in few pixels).
double differingShare(const Rgb& a, const Rgb& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    if (a.bytes.size() != b.bytes.size() || a.bytes.empty()) return 1;
    size_t n = 0;
    for (size_t p = 0; p < a.bytes.size(); p += 3) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.bytes[p + c]) - int(b.bytes[p + c])));
        n += d > 64;
    }
    return double(n) / double(a.bytes.size() / 3);
}

constexpr double kTolerance = 0.015;  // measured: 0.5 % for both plots

std::string demoFile(const TempDir& d) {
    const std::string path = d / "demo.svr";
    const auto r = runStripview("demo --links 60 --across 2 --frames 40 --duration 2 --no-pins --no-pulleys -o " + shellQuote(path));
    EXPECT_EQ(r.status, 0) << r.err;
    return path;
}

#define SKIP_WITHOUT_CAIRO() \
    if (!STRIPVIEW_WITH_CAIRO) GTEST_SKIP() << "built without Cairo: no PDF or SVG plots"

TEST(PlotFilesCli, HistoryPdfMatchesItsPng) {
    SKIP_WITHOUT_CAIRO();
    TempDir d;
    const std::string svr = shellQuote(demoFile(d));
    const std::string args = " --quantity strain,field:stress --width 700 --height 500 -o ";
    for (const char* out : {"h.png", "h.pdf"}) {
        const auto r = runStripview("history " + svr + " --plates 3,4" + args + shellQuote(d / out));
        ASSERT_EQ(r.status, 0) << r.err;
    }
    ASSERT_EQ(runStripview("history " + svr + " --plates 30,100" + args + shellQuote(d / "other.png")).status, 0);
    EXPECT_EQ(readFile(d / "h.pdf").rfind("%PDF-", 0), 0u);
    const Rgb pdf = pdfByPoppler(d / "h.pdf", 700, 500, d / "h-pdf");
    const double same = differingShare(pdf, pngByFfmpeg(d / "h.png", d / "h-png.ppm"));
    const double other = differingShare(pdf, pngByFfmpeg(d / "other.png", d / "other.ppm"));
    EXPECT_LT(same, kTolerance);
    EXPECT_GT(other, kTolerance) << "the tolerance tells another plot apart";
    // The PDF's text is text (the embedded font's subset), not outlines only.
    EXPECT_EQ(runShell("pdftotext " + shellQuote(d / "h.pdf") + " " + shellQuote(d / "h.txt")), 0);
    const std::string words = readFile(d / "h.txt");
    EXPECT_NE(words.find("stress [MPa]"), std::string::npos) << words;
    EXPECT_NE(words.find("plate 4"), std::string::npos) << words;
}

TEST(PlotFilesCli, MapPdfMatchesItsPng) {
    SKIP_WITHOUT_CAIRO();
    TempDir d;
    const std::string svr = shellQuote(demoFile(d));
    const std::string args = " --width 640 --height 400 -o ";
    for (const char* out : {"m.png", "m.pdf"}) {
        const auto r = runStripview("map " + svr + " --quantity field:stress" + args + shellQuote(d / out));
        ASSERT_EQ(r.status, 0) << r.err;
    }
    ASSERT_EQ(runStripview("map " + svr + " --quantity strain" + args + shellQuote(d / "other.png")).status, 0);
    const Rgb pdf = pdfByPoppler(d / "m.pdf", 640, 400, d / "m-pdf");
    EXPECT_LT(differingShare(pdf, pngByFfmpeg(d / "m.png", d / "m-png.ppm")), kTolerance);
    EXPECT_GT(differingShare(pdf, pngByFfmpeg(d / "other.png", d / "other.ppm")), kTolerance);
}

// Every <text> of an SVG, one a line, read by Python's XML parser (which fails on a malformed file).
std::string svgWords(const std::string& svg, const std::string& out) {
    const std::string script =
        "import sys, xml.etree.ElementTree as E\n"
        "root = E.parse(sys.argv[1]).getroot()\n"
        "ns = '{http://www.w3.org/2000/svg}'\n"
        "assert root.tag == ns + 'svg', root.tag\n"
        "for t in root.iter(ns + 'text'): print(t.text)\n"
        "for t in root.iter(ns + 'title'): print('title:', t.text)\n";
    EXPECT_EQ(runShell("/usr/bin/python3 -c " + shellQuote(script) + " " + shellQuote(svg) + " > " + shellQuote(out)), 0);
    return readFile(out);
}

TEST(PlotFilesCli, SvgParsesAndHoldsTheTitleAndTicks) {
    SKIP_WITHOUT_CAIRO();
    TempDir d;
    const std::string svr = shellQuote(demoFile(d));
    ASSERT_EQ(runStripview("history " + svr + " --plates 3,4 --quantity field:stress -o " + shellQuote(d / "h.svg")).status, 0);
    const std::string h = svgWords(d / "h.svg", d / "h.txt");
    for (const char* w : {"title: demo.svr", "demo.svr", "stress [MPa]", "time [s]", "plate 3", "0.0", "1.0"})
        EXPECT_NE(h.find(std::string(w) + "\n"), std::string::npos) << w << " in\n" << h;
    ASSERT_EQ(runStripview("map " + svr + " --quantity field:stress -o " + shellQuote(d / "m.svg")).status, 0);
    const std::string m = svgWords(d / "m.svg", d / "m.txt");
    for (const char* w : {"time [s]", "plate", "stress [MPa]", "0", "100"})
        EXPECT_NE(m.find(std::string(w) + "\n"), std::string::npos) << w << " in\n" << m;
}

TEST(PlotFilesCli, OtherExtensionsAreRefusedBeforeAnyWork) {
    TempDir d;
    const std::string svr = shellQuote(demoFile(d));
    std::vector<std::string> refused = {"h.tiff", "h.eps", "h"};
    if (!STRIPVIEW_WITH_CAIRO) refused.insert(refused.end(), {"h.pdf", "h.svg"});
    for (const std::string& out : refused) {
        stripview::test::expectRefusedRun("history " + svr + " --plates 3 -o " + shellQuote(d / out), "end the name in", d);
        stripview::test::expectRefusedRun("map " + svr + " -o " + shellQuote(d / out), "end the name in", d);
    }
}

}  // namespace plot_files_test
