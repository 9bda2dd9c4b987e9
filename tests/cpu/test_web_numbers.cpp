// The page formats no number in JavaScript: web/format.cpp's exports (io/number_format.hpp)
// write its tick labels, readouts and the numbers it sets. Reads web/*.js (not node_modules).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#ifndef __EMSCRIPTEN__  // the same files: once, natively, is enough

// A line that must run before the module exists (the module's own download progress) says so
// with "number-format: before the module"; a comment may name the calls.
TEST(WebNumbers, WebScriptsFormatNoNumber) {
    namespace fs = std::filesystem;
    const fs::path web = fs::path(STRIPVIEW_TEST_DATA) / ".." / ".." / "web";
    const std::regex banned(R"(\.(toFixed|toPrecision|toExponential|toLocaleString)\s*\(|Intl\s*\.\s*NumberFormat|\bString\s*\(|\.toString\s*\()");
    int scripts = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(web)) {
        if (e.path().extension() != ".js") continue;
        ++scripts;
        std::ifstream in(e.path());
        std::string line;
        for (int n = 1; std::getline(in, line); ++n) {
            const std::string code = line.substr(0, line.find("// "));  // comments may name them
            if (line.find("number-format: before the module") != std::string::npos) continue;
            EXPECT_FALSE(std::regex_search(code, banned)) << e.path().filename().string() << ":" << n << ": " << line;
        }
    }
    EXPECT_GE(scripts, 4);  // viewer.js, plots.js, chain-map.js, compare.js at least
}

#endif
