// Runs the stripview binary like a user's shell would: stdin from a string, stdout and
// stderr captured, exit status returned.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace stripview::test {

struct ProcessResult {
    int status = -1;
    std::string out, err;
};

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
    std::set<std::string> names() const {
        std::set<std::string> r;
        for (const auto& e : std::filesystem::directory_iterator(path)) r.insert(e.path().filename().string());
        return r;
    }
};

inline std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// `args` is passed to the shell as is (quote what needs it with shellQuote).
inline ProcessResult runStripview(const std::string& args, const std::string& input = "") {
    char dir[] = "/tmp/stripview-test-XXXXXX";
    if (!mkdtemp(dir)) return {};
    const std::string d = dir;
    std::ofstream(d + "/in", std::ios::binary) << input;
    const std::string cmd = shellQuote(STRIPVIEW_BIN) + " " + args + " < " + d + "/in > " + d + "/out 2> " + d + "/err";
    const int raw = std::system(cmd.c_str());
    ProcessResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = readFile(d + "/out");
    r.err = readFile(d + "/err");
    std::system(("rm -rf " + d).c_str());
    return r;
}

}  // namespace stripview::test
