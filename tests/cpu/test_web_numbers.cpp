// One number formatter (io/number_format.hpp). The page formats no number in JavaScript:
// web/format.cpp's exports write its tick labels, readouts and the numbers it sets (reads
// web/*.js, not node_modules). The C++ writes no real number with a printf conversion or a
// stream's precision: its messages, reports, CSV and SVG text go through the same functions.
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

// A printf conversion of a real number ("%.6g", "%9.3f", "%e") in a string literal, or a
// stream's float format, anywhere in the library, the front ends and the platform layer but
// the formatter itself. Integers ("%zu", "%d") and comments are not numbers of this kind.
TEST(CppNumbers, OnlyTheFormatterWritesRealNumbers) {
    namespace fs = std::filesystem;
    const fs::path root = fs::path(STRIPVIEW_TEST_DATA) / ".." / "..";
    const std::regex banned(R"re("[^"]*%[-+ #0]*[0-9*]*(\.[0-9*]+)?[gGfFeEaA][^"]*"|std::setprecision|std::scientific|std::fixed\b)re");
    ASSERT_TRUE(std::regex_search(std::string(R"(snprintf(b, 9, "%.6g m", v))"), banned));  // the check can fail
    ASSERT_TRUE(std::regex_search(std::string(R"(printf("%9.3f\n", v))"), banned));
    ASSERT_FALSE(std::regex_search(std::string(R"(printf("%zu of %d, %s", n, k, s))"), banned));
    int files = 0;
    for (const char* dir : {"src", "web", "platform"}) {
        for (const fs::directory_entry& e : fs::recursive_directory_iterator(root / dir)) {
            const std::string ext = e.path().extension().string();
            if ((ext != ".cpp" && ext != ".hpp") || e.path().filename() == "number_format.cpp") continue;
            if (e.path().string().find("node_modules") != std::string::npos) continue;
            ++files;
            std::ifstream in(e.path());
            std::string line;
            for (int n = 1; std::getline(in, line); ++n) {
                const std::string code = line.substr(0, line.find("// "));
                EXPECT_FALSE(std::regex_search(code, banned)) << e.path().lexically_relative(root).string() << ":" << n << ": " << line;
            }
        }
    }
    EXPECT_GE(files, 100);
}

#endif
