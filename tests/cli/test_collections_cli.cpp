// Outputs of many files, and runs that a signal ends (issue 35, classes 2 and 6): an
// `export --all-frames` collection is published whole or the previous one stays whole, also
// with two runs at once or Ctrl-C at any moment; every ending signal removes what the run
// wrote; `gallery` writes all its pictures or none.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "chain/results_file.hpp"
#include "support/mesh_readers.hpp"
#include "support/run_process.hpp"
#include "support/v2_chain.hpp"

using namespace stripview;
namespace t = stripview::test;
using t::runStripview;
using t::shellQuote;
using t::TempDir;

namespace collections_cli {  // named: the unity build puts test files together

std::string demoRun(const TempDir& d, const std::string& name, int frames, int links = 50) {
    const std::string svr = d / name;
    const auto r = runStripview("demo -o " + shellQuote(svr) + " --links " + std::to_string(links) +
                                " --across 2 --no-pins --no-pulleys --frames " + std::to_string(frames));
    EXPECT_EQ(r.status, 0) << r.err;
    return svr;
}

std::string exportArgs(const std::string& svr, const std::string& pvd) {
    return "export " + shellQuote(svr) + " --all-frames --zoom 100 --tessellation coarse -o " + shellQuote(pvd);
}

// What a .pvd names, read with the tests' own XML reader: the files, relative to the .pvd.
std::vector<std::string> listedFiles(const std::string& pvd) {
    t::XmlElement root;
    EXPECT_EQ(t::parseXml(t::readFile(pvd), root), "") << pvd;
    std::vector<std::string> files;
    if (const t::XmlElement* c = root.child("Collection"))
        for (const t::XmlElement* set : c->all("DataSet")) files.push_back(set->attr("file"));
    return files;
}

// The source named in a .vtm's (.vtp's) header comment ("x.svr, t = ... s, zoom ..."): which run wrote it.
std::string sourceOf(const std::string& vtp) {
    const std::string text = t::readFile(vtp);
    for (const char* run : {"a.svr", "b.svr"})
        if (text.find(run) != std::string::npos) return run;
    return "?";
}

// The .pvd in `dir` names `frames` files that all exist and all come from one run, which is
// returned; the folder beside it is the only one, and no temporary is left.
std::string expectWholeCollection(const TempDir& d, const std::string& pvd, size_t framesA, size_t framesB) {
    const std::vector<std::string> files = listedFiles(pvd);
    std::set<std::string> runs, folders;
    for (const std::string& f : files) {
        EXPECT_TRUE(std::filesystem::is_regular_file(d / f)) << f;
        runs.insert(sourceOf(d / f));
        folders.insert(f.substr(0, f.find('/')));
    }
    EXPECT_EQ(runs.size(), 1u) << "frames of both runs in one collection";
    EXPECT_EQ(folders.size(), 1u);
    const std::string run = runs.empty() ? "" : *runs.begin();
    EXPECT_EQ(files.size(), run == "a.svr" ? framesA : framesB) << run;
    for (const std::string& n : d.names()) {
        EXPECT_EQ(n.find(".tmp"), std::string::npos) << n;
        if (std::filesystem::is_directory(d / n)) {
            EXPECT_EQ(folders.count(n), 1u) << "a folder left over: " << n;
            EXPECT_EQ(TempDir::namesIn(d / n).size(), 2 * files.size()) << n;  // a .vtm and its plates' .vtp
        }
    }
    return run;
}

bool appears(const std::string& dir, const char* part, int ms) {
    for (int i = 0; i < ms / 5; ++i) {
        for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
            if (e.path().filename().string().find(part) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

}  // namespace collections_cli

using namespace collections_cli;

// --- export --all-frames ----------------------------------------------------------------

// Two exports of different runs to one .pvd, three times over: the .pvd always names the whole
// set of one run's frames (the staging names were fixed, so frames of both runs mixed).
TEST(CollectionsCli, ConcurrentExportsToOnePvdNeverMix) {
    TempDir d;
    const std::string a = demoRun(d, "a.svr", 6), b = demoRun(d, "b.svr", 9), pvd = d / "run.pvd";
    std::set<std::string> winners;
    for (int round = 0; round < 3; ++round) {
        SCOPED_TRACE(round);
        const t::Background ra = t::startStripview(exportArgs(a, pvd)), rb = t::startStripview(exportArgs(b, pvd));
        const t::Measured ma = t::finish(ra), mb = t::finish(rb);
        EXPECT_EQ(ma.result.status, 0) << ma.result.err;
        EXPECT_EQ(mb.result.status, 0) << mb.result.err;
        winners.insert(expectWholeCollection(d, pvd, 6, 9));
    }
    EXPECT_FALSE(winners.count("?"));
}

// Ctrl-C at any moment of an export that replaces a complete collection: either the old one
// stays whole (exit 130) or the new one is in place whole (exit 0). The old layout deleted
// frames of the previous collection while its .pvd still named them.
TEST(CollectionsCli, InterruptedExportLeavesTheOldOrTheNewCollectionWhole) {
    TempDir d;
    const std::string a = demoRun(d, "a.svr", 10), b = demoRun(d, "b.svr", 30), pvd = d / "run.pvd";
    int interrupted = 0;
    for (int delayMs : {30, 400, 1500, 3000}) {  // b takes 1 to 5 s here (a fsync per frame)
        SCOPED_TRACE(delayMs);
        ASSERT_EQ(runStripview(exportArgs(a, pvd)).status, 0);
        const t::Background rb = t::startStripview(exportArgs(b, pvd));
        std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
        ::kill(rb.pid, SIGINT);
        const t::Measured m = t::finish(rb);
        ASSERT_TRUE(m.result.status == 130 || m.result.status == 0) << m.result.status << m.result.err;
        const std::string run = expectWholeCollection(d, pvd, 10, 30);
        EXPECT_EQ(run, m.result.status == 130 ? "a.svr" : "b.svr");
        interrupted += m.result.status == 130;
    }
    EXPECT_GT(interrupted, 0) << "no run was caught before it finished";
}

// A name with a backslash, tab or newline: the .pvd names files that exist (ParaView reads a
// backslash as a separator, and XML turns a raw tab or newline in an attribute into a space).
TEST(CollectionsCli, OddNamesStillNameFilesThatExist) {
    TempDir d;
    const std::string a = demoRun(d, "a.svr", 3);
    for (const char* name : {"a\\b.pvd", "t\tab.pvd", "new\nline.pvd", "sp ace&<amp>.pvd", ".hidden.pvd"}) {
        SCOPED_TRACE(name);
        const std::string pvd = d / name;
        const auto r = runStripview(exportArgs(a, pvd));
        ASSERT_EQ(r.status, 0) << r.err;
        const std::vector<std::string> files = listedFiles(pvd);
        EXPECT_EQ(files.size(), 3u);
        for (const std::string& f : files) {
            EXPECT_TRUE(std::filesystem::is_regular_file(d / f)) << f;
            for (char c : f) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || std::strchr("._-+/", c)) << f;
        }
    }
}

// A failure part way (a body pose refused in the last frame) leaves nothing of the run: no
// frame, no folder, no temporary, and the old .pvd as it was.
TEST(CollectionsCli, FailedExportLeavesNothingOfTheRunAndTheOldPvd) {
    TempDir d;
    const std::string svr = d / "v2.svr";
    MemorySource source = t::v2Chain();
    writeResults(svr, source);
    // Frame 2, body 0's position.x (docs/results-format.md: 476 bytes a frame, the 4 bodies of
    // 44 bytes after the 3 plates' 100) becomes NaN.
    std::string bytes = t::readFile(svr);
    const size_t frame2 = bytes.size() - 476, body0 = frame2 + 300;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    bytes.replace(body0, sizeof nan, reinterpret_cast<const char*>(&nan), sizeof nan);
    d.file("v2.svr", bytes);
    d.file("run.pvd", "old collection");
    const auto r = runStripview(exportArgs(svr, d / "run.pvd"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("frame 2, body 0"), std::string::npos) << r.err;
    EXPECT_EQ(d.names(), (std::set<std::string>{"v2.svr", "run.pvd"}));
    EXPECT_EQ(t::readFile(d / "run.pvd"), "old collection");
}

// A .pvd of other making names files beside it: a new export replaces the .pvd and deletes
// none of them (only a folder of the export's own naming is ever removed).
TEST(CollectionsCli, AForeignPvdLosesNoFileItNames) {
    TempDir d;
    const std::string a = demoRun(d, "a.svr", 3);
    d.file("mine.vtp", "precious");
    d.file("run.pvd", "<VTKFile><Collection><DataSet file=\"mine.vtp\"/></Collection></VTKFile>\n");
    ASSERT_EQ(runStripview(exportArgs(a, d / "run.pvd")).status, 0);
    EXPECT_EQ(t::readFile(d / "mine.vtp"), "precious");
    EXPECT_EQ(listedFiles(d / "run.pvd").size(), 3u);
}

// --- signals ------------------------------------------------------------------------------

// SIGHUP (the terminal closed) and SIGQUIT (Ctrl-\) end a run as SIGINT does: its temporary
// is removed and the exit status is 128 + the signal. They left video's temporary behind.
TEST(CollectionsCli, HangupAndQuitRemoveTheTemporaries) {
    for (int sig : {SIGHUP, SIGQUIT}) {
        for (const char* command : {"video", "demo"}) {
            SCOPED_TRACE(std::string(command) + " " + strsignal(sig));
            if (std::string(command) == "video" && !STRIPVIEW_WITH_VIDEO) continue;  // the board builds
            TempDir d;
            const std::string args =
                std::string(command) == "video"
                    ? "video -o " + shellQuote(d / "v.mp4") + " --width 320 --height 240 --speed 0.05"
                    : "demo -o " + shellQuote(d / "big.svr") + " --links 2000 --across 20 --frames 400";
            const t::Background b = t::startStripview(args);
            ASSERT_TRUE(appears(d.path, ".tmp", 30000)) << "the temporary never appeared";
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            ::kill(b.pid, sig);
            const t::Measured m = t::finish(b, 60);
            EXPECT_EQ(m.result.status, 128 + sig) << m.result.err;
            EXPECT_NE(m.result.err.find("stripview: interrupted"), std::string::npos) << m.result.err;
            EXPECT_TRUE(d.names().empty()) << *d.names().begin();
        }
    }
}

// --- gallery ------------------------------------------------------------------------------

// Ctrl-C part way through the gallery: the folder it made is gone, and in a folder that was
// there, the pictures of an earlier gallery are as they were (every picture is published
// only when all are drawn).
TEST(CollectionsCli, InterruptedGalleryLeavesNothingOfItself) {
    STRIPVIEW_NATIVE_RELEASE_ONLY();
    for (bool existing : {false, true}) {
        SCOPED_TRACE(existing);
        TempDir d;
        const std::string out = d / "gallery";
        if (existing) {
            std::filesystem::create_directory(out);
            std::ofstream(out + "/fig5-exact-vs-simplified.png") << "old picture";
        }
        const t::Background b = t::startStripview("gallery --samples 16 -o " + shellQuote(out));
        ASSERT_TRUE(appears(d.path, ".tmp", 60000)) << "no picture was being written";
        ::kill(b.pid, SIGINT);
        const t::Measured m = t::finish(b, 60);
        EXPECT_EQ(m.result.status, 130) << m.result.err;
        if (existing)
            EXPECT_EQ(TempDir::namesIn(out), std::set<std::string>{"fig5-exact-vs-simplified.png"});
        else
            EXPECT_FALSE(std::filesystem::exists(out));
        if (existing) EXPECT_EQ(t::readFile(out + "/fig5-exact-vs-simplified.png"), "old picture");
    }
}

TEST(CollectionsCli, GalleryRefusesStandardOutput) {
    TempDir d;
    const auto r = t::runShell("cd " + shellQuote(d.path) + " && $STRIPVIEW gallery -o - 2> err");
    EXPECT_EQ(r, 2);
    EXPECT_NE(t::readFile(d / "err").find("-o: gallery writes a folder of pictures"), std::string::npos)
        << t::readFile(d / "err");
    EXPECT_EQ(d.names(), std::set<std::string>{"err"});
}
