// Temporary directories for tests: the one way the tests make them. Each is a fresh directory
// of its own (mkdtemp) under the system's temporary folder (TMPDIR, else /tmp), removed when
// the test (TempDir) or the test process (scratch) ends, also when an assertion fails: the
// destructors run either way.
//
// How to use:
//   const test::TempDir d;                     // one test's folder
//   const std::string out = d / "out.svr";     // a path in it
//   d.file("in.csv", "time,plate\n");          // a file written, its path returned
//   test::scratch("big.svr");                  // a path in this process's folder (shared by its tests)
//   const std::string dir = test::makeTempDir();  // a folder the caller removes (a child's files)
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace stripview::test {

// Makes a new directory PREFIX-XXXXXX under the temporary folder; "" where it cannot.
// ctest runs tests (and the GL tests of both contexts) at the same time, so names must not be
// chosen by hand.
inline std::string makeTempDir(const std::string& prefix = "stripview-test") {
    std::error_code ec;
    std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    if (ec || base.empty()) base = "/tmp";
    std::string pattern = (base / (prefix + "-XXXXXX")).string();
    return mkdtemp(pattern.data()) ? pattern : std::string();
}

// A path NAME in a directory of this test process's own (made once), removed when the
// process ends.
inline std::string scratch(const std::string& name) {
    struct Dir {
        std::string path = makeTempDir("stripview-scratch");
        ~Dir() {
            if (!path.empty()) std::filesystem::remove_all(path);
        }
    };
    static const Dir dir;
    return (dir.path.empty() ? std::string("/tmp") : dir.path) + "/" + name;
}

// A temporary directory for one test, removed with it.
struct TempDir {
    std::string path;
    TempDir() : path(makeTempDir()) {}
    ~TempDir() {
        std::error_code ec;
        if (!path.empty()) std::filesystem::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    // Writes `content` to NAME in the directory and returns its path.
    std::string file(const std::string& name, const std::string& content) const {
        std::ofstream(path + "/" + name, std::ios::binary) << content;
        return path + "/" + name;
    }
    std::string operator/(const std::string& name) const { return path + "/" + name; }
    // The names of the files in it.
    std::set<std::string> names() const { return namesIn(path); }
    // The names of the files in any folder.
    static std::set<std::string> namesIn(const std::string& dir) {
        std::set<std::string> r;
        for (const auto& e : std::filesystem::directory_iterator(dir)) r.insert(e.path().filename().string());
        return r;
    }
};

}  // namespace stripview::test
