// Runs the stripview binary like a user's shell would: stdin from a string, stdout and
// stderr captured, exit status returned.
#pragma once

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace stripview::test {

// The runs a CLI test may judge only in the native Release build: a run drawn with GL to the
// end (under the sanitizers Mesa's own allocations are reported as leaks: exit 1) and peak
// memory (ASan's, or in the board builds qemu's). tests/CMakeLists.txt defines the macros.
#if defined(STRIPVIEW_SANITIZED) || defined(__SANITIZE_ADDRESS__) || defined(STRIPVIEW_EMULATED)
inline constexpr bool kNativeRelease = false;
#else
inline constexpr bool kNativeRelease = true;
#endif
#define STRIPVIEW_NATIVE_RELEASE_ONLY()    \
    if (!::stripview::test::kNativeRelease) \
    GTEST_SKIP() << "a GL run to the end or a peak of memory: judged in the native Release build"

struct ProcessResult {
    int status = -1;
    std::string out, err;
};

inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// `args` is passed to the shell as is (quote what needs it with shellQuote). A run longer than
// timeoutSeconds is killed (status 137), so a test of something that could hang never does.
inline ProcessResult runStripview(const std::string& args, const std::string& input = "", int timeoutSeconds = 120) {
    const TempDir dir;
    if (dir.path.empty()) return {};
    const std::string& d = dir.path;
    std::ofstream(d + "/in", std::ios::binary) << input;
    const std::string cmd = "timeout -s KILL " + std::to_string(timeoutSeconds) + " " + shellQuote(STRIPVIEW_BIN) +
                            " " + args + " < " + d + "/in > " + d + "/out 2> " + d + "/err";
    const int raw = std::system(cmd.c_str());
    ProcessResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = readFile(d + "/out");
    r.err = readFile(d + "/err");
    return r;
}

// A refusal: exit status 2, nothing on stdout, and one line on stderr that contains `part`.
inline void expectOneLineError(const ProcessResult& r, const std::string& part) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// A refused run that writes nothing: expectOneLineError, and no new file in the test's folder.
inline void expectRefusedRun(const std::string& args, const std::string& part, const TempDir& d) {
    SCOPED_TRACE(args);
    const size_t before = d.names().size();
    expectOneLineError(runStripview(args), part);
    EXPECT_EQ(d.names().size(), before) << "left a file";
}

// A stripview started in the background: `sh -c 'exec stripview ARGS'`, stdout and stderr
// into files of its own directory, so the test can signal it while it runs.
struct Background {
    pid_t pid = -1;
    std::string dir;
};

inline Background startStripview(const std::string& args) {
    Background b;
    b.dir = makeTempDir();  // finish removes it
    if (b.dir.empty()) return b;
    const std::string cmd = "exec " + shellQuote(STRIPVIEW_BIN) + " " + args + " < /dev/null > " + b.dir + "/out 2> " +
                            b.dir + "/err";
    b.pid = fork();
    if (b.pid == 0) {
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return b;
}

// What the process of a measured run used: its own rusage (wait4), not the test's.
struct Measured {
    ProcessResult result;
    long maxRssKb = 0;
    double seconds = 0;
};

// Waits for b (killing it after timeoutSeconds) and collects its output and rusage.
inline Measured finish(const Background& b, int timeoutSeconds = 120) {
    Measured m;
    if (b.pid <= 0) return m;
    const auto start = std::chrono::steady_clock::now();
    int raw = 0;
    rusage ru {};
    for (;;) {
        const pid_t done = wait4(b.pid, &raw, WNOHANG, &ru);
        if (done == b.pid) break;
        if (std::chrono::steady_clock::now() - start > std::chrono::seconds(timeoutSeconds)) {
            kill(b.pid, SIGKILL);
            wait4(b.pid, &raw, 0, &ru);
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m.maxRssKb = ru.ru_maxrss;
    m.result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    m.result.out = readFile(b.dir + "/out");
    m.result.err = readFile(b.dir + "/err");
    std::filesystem::remove_all(b.dir);
    return m;
}

inline Measured runMeasured(const std::string& args, int timeoutSeconds = 120) {
    return finish(startStripview(args), timeoutSeconds);
}

// The shell's exit status of `cmd` with stripview as STRIPVIEW in it (e.g. "$STRIPVIEW info x >/dev/full").
inline int runShell(const std::string& cmd) {
    const std::string full = "STRIPVIEW=" + shellQuote(STRIPVIEW_BIN) + "; " + cmd;
    const int raw = std::system(full.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

}  // namespace stripview::test
