// Temporary directories for tests, removed when the test (TempDir) or the test process
// (scratch) ends, also when an assertion fails: the destructors run either way.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace stripview::test {

// A directory of this test process's own (created once, under /tmp): ctest runs the GL
// tests of both contexts at the same time, so files they write must not share a name.
// Removed when the process ends.
inline std::string scratch(const std::string& name) {
    struct Dir {
        std::string path;
        Dir() {
            char d[] = "/tmp/stripview-scratch-XXXXXX";
            path = mkdtemp(d) ? d : "/tmp";
        }
        ~Dir() {
            if (path != "/tmp") std::filesystem::remove_all(path);
        }
    };
    static const Dir dir;
    return dir.path + "/" + name;
}

// A temporary directory for one test, removed with it.
struct TempDir {
    std::string path;
    TempDir() {
        char d[] = "/tmp/stripview-test-XXXXXX";
        path = mkdtemp(d) ? d : "";
    }
    ~TempDir() {
        if (!path.empty()) std::filesystem::remove_all(path);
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
