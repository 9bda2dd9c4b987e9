// Hardening, second round (issue 35), of the inputs and outputs themselves: JSON nested past
// its bound, an output that is one of the inputs, messages that carry the user's text, and a
// symlink named by -o.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support/run_process.hpp"

namespace t = stripview::test;
using t::readFile;
using t::runStripview;
using t::shellQuote;
using t::TempDir;

// A namespace of its own, whose names hide those of the other files of a unity batch.
namespace hardening_io {

const char* kCsv =
    "# field,stress,MPa\n"
    "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
    "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1\n"
    "0,0,0,-0.00435,0,0,0.00435087,0,0,0,0.0001,1e-4,-1e-4,10,0,12,0\n"
    "0,1,0,0.00435,0,0,0.01305,0,0,0.1,0.1,0,2e-4,5,0,6,0\n"
    "0.1,0,0,-0.00435,0,0,0.00435087,0,0,0,0.0001,1e-4,-1e-4,11,0,13,0\n"
    "0.1,1,0,0.00435,0,0,0.01305,0,0,0.1,0.1,0,2e-4,6,0,7,0\n";

const char* kSceneBody =
    R"("mesh": {"kind": "box", "segments": 4},
       "strips": [{"A": [-0.5, 0, 0], "B": [0.5, 0, 0], "phi0": 0, "phi1": 0, "du0": 0, "du1": 0}])";

const char* kDeformHead =
    R"({"l": 1, "state": {"A": [-0.5,0,0], "B": [0.5,0,0], "phi0": 0, "phi1": 0.1, "du0": 0, "du1": 0})";

std::string nested(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

// One line on stderr that holds `part`, no terminal control byte in it, and a short one.
void expectOneShortLine(const t::ProcessResult& r, int status, const std::string& part) {
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_LT(r.err.size(), 400u) << r.err.substr(0, 400);
    for (char c : r.err.substr(0, r.err.size() - 1))
        EXPECT_FALSE((unsigned char)c < 0x20 || c == 0x7f) << "control byte " << int(c) << " in: " << r.err;
}

// `stripview ARGS < input`, measured (runMeasured reads /dev/null).
t::Measured runMeasuredWithInput(const std::string& args, const std::string& input, int timeoutSeconds = 120) {
    t::Background b;
    b.dir = t::makeTempDir();  // t::finish removes it
    if (b.dir.empty()) return {};
    const std::string cmd = "exec " + shellQuote(STRIPVIEW_BIN) + " " + args + " < " + shellQuote(input) + " > " +
                            b.dir + "/out 2> " + b.dir + "/err";
    b.pid = fork();
    if (b.pid == 0) {
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    return t::finish(b, timeoutSeconds);
}

std::string demoSvr(const TempDir& d, const std::string& name) {
    const auto r = runStripview("demo -o " + shellQuote(d / name) + " --links 50 --across 2 --frames 3");
    EXPECT_EQ(r.status, 0) << r.err;
    return d / name;
}

// An environment variable set for one test, then put back.
struct ScopedEnv {
    std::string name, old;
    bool had = false;
    ScopedEnv(const char* n, const std::string& value) : name(n) {
        if (const char* v = std::getenv(n)) had = true, old = v;
        ::setenv(n, value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (had) ::setenv(name.c_str(), old.c_str(), 1);
        else ::unsetenv(name.c_str());
    }
};


// --- 1. JSON nested past its bound ------------------------------------------------------

TEST(HardeningIoCli, DeepJsonBesideAKnownKeyIsOneLineNotACrash) {
    TempDir d;
    // Each known key that made the scene reader copy the object (SIGSEGV 139 before).
    for (const char* known : {R"("mode": "exact")", R"("rigid_ends": false)", R"("normal": "rotated")",
                              R"("overlay": {"mode": "exact"})"}) {
        SCOPED_TRACE(known);
        const std::string scene =
            d.file("deep.json", std::string("{") + known + R"(, "about": )" + nested(200000) + ", " + kSceneBody + "}");
        const auto r = runStripview("render " + shellQuote(scene) + " -o " + shellQuote(d / "x.png"), "", 60);
        expectOneShortLine(r, 2, "deep.json: JSON nested deeper than 64 levels");
        EXPECT_FALSE(std::filesystem::exists(d / "x.png"));
    }
    const std::string deform = std::string(kDeformHead) + R"(, "mode": "exact", "points": )" + nested(200000) + "}";
    expectOneShortLine(runStripview("deform", deform, 60), 2, "stdin: JSON nested deeper than 64 levels");
    // 64 levels are still a document (refused for what it says, not for its depth).
    const std::string shallow = std::string(kDeformHead) + R"(, "points": )" + nested(63) + "}";
    expectOneShortLine(runStripview("deform", shallow, 60), 2, "points[0]: expected an array of 3 numbers");
}

// What the binary itself takes before it reads anything (the GL and video libraries).
long baselineRssKb() {
    static const long kb = t::runMeasured("info --no-such-option").maxRssKb;
    return kb;
}

TEST(HardeningIoCli, ManyValuesAreRefusedBeforeTheDocumentIsBuilt) {
    STRIPVIEW_NATIVE_RELEASE_ONLY();
    TempDir d;
    // 60 MiB of empty arrays, inside the depth bound: 20 M values (2.5 GB before).
    std::string big = std::string(kDeformHead) + R"(, "points": [)";
    big.reserve(60u << 20);
    while (big.size() < (60u << 20)) big += "[],";
    big += "[]]}";
    const std::string path = d.file("big.json", big);
    big.clear();
    const t::Measured m = runMeasuredWithInput("deform", path, 120);
    expectOneShortLine(m.result, 2, "stdin: more than 4194304 JSON values (docs/limits.md), the one at byte ");
    // The text alone, no document.
    EXPECT_LT(m.maxRssKb, baselineRssKb() + 60 * 1024 + 16 * 1024) << "max RSS " << m.maxRssKb << " kB";
    // A scene has its own, smaller bound: 300 000 empty objects in 1 MB of "about".
    std::string about;
    for (int i = 0; i < 300000; ++i) about += i ? ",{}" : "{}";
    const std::string scene = d.file("many.json", "{" + std::string(kSceneBody) + R"(, "about": [)" + about + "]}");
    expectOneShortLine(runStripview("render " + shellQuote(scene) + " -o " + shellQuote(d / "x.png")), 2,
                       "many.json: more than 262144 JSON values");
}

TEST(HardeningIoCli, DeformPeakMemoryAtTheBoundsIsTheDocumentedFigure) {
    STRIPVIEW_NATIVE_RELEASE_ONLY();
    TempDir d;
    // The costliest document the bounds allow: 64 MiB of input, the most values as empty objects
    // (~110 B each as a document), the rest one string.
    std::string doc = std::string(kDeformHead) + R"(, "points": [{})";
    const size_t values = (size_t(1) << 22) - 40;
    doc.reserve(64u << 20);
    for (size_t i = 1; i < values; ++i) doc += ",{}";
    doc += R"(], "about": ")";
    doc.append((64u << 20) - doc.size() - 2, 'a');
    doc += "\"}";
    ASSERT_EQ(doc.size(), size_t(64) << 20);
    const std::string worst = d.file("worst.json", doc);
    const t::Measured m = runMeasuredWithInput("deform", worst, 120);
    expectOneShortLine(m.result, 2, "about: unknown key");  // refused after the document was built
    // docs/limits.md, `deform`: the input and its document at most 0.7 GB (640 MB measured).
    EXPECT_LT(m.maxRssKb, 700 * 1024) << "max RSS " << m.maxRssKb << " kB";
    std::cerr << "deform of the costliest 64 MiB: max RSS " << m.maxRssKb << " kB, " << m.seconds << " s\n";

    // The most points the bound allows, a point [x,y,z] costing 4 values: 1 048 566 points.
    doc = std::string(kDeformHead) + R"(, "points": [)";
    const size_t points = (values - 30) / 4;
    for (size_t i = 0; i < points; ++i) doc += i ? ",[0.1,0.2,0.3]" : "[0.1,0.2,0.3]";
    doc += "]}";
    const t::Measured p = runMeasuredWithInput("deform", d.file("many.json", doc), 120);
    ASSERT_EQ(p.result.status, 0) << p.result.err;
    EXPECT_EQ(std::count(p.result.out.begin(), p.result.out.end(), '['), long(points) + 2);
    EXPECT_LT(p.maxRssKb, 700 * 1024) << "max RSS " << p.maxRssKb << " kB";
    std::cerr << "deform of " << points << " points (" << doc.size() << " bytes): max RSS " << p.maxRssKb
              << " kB, " << p.seconds << " s\n";
}

TEST(HardeningIoCli, ASceneAtItsJsonBoundsCostsTheDocumentedFigure) {
    STRIPVIEW_NATIVE_RELEASE_ONLY();
    TempDir d;
    // 16 MiB: the most values a scene may have as empty objects, the rest one string; a strip
    // refused once the document is built, so that the peak is the parse's, not the drawing's.
    std::string text = std::string("{") + kSceneBody + R"(, "about": [{})";
    text.replace(text.find(R"("phi0": 0)"), 9, R"("phi0":"")");
    const size_t values = (size_t(1) << 18) - 60;
    for (size_t i = 1; i < values; ++i) text += ",{}";
    text += R"(, ")";
    text.append((16u << 20) - text.size() - 3, 'a');
    text += "\"]}";
    ASSERT_EQ(text.size(), size_t(16) << 20);
    const std::string scene = d.file("worst.json", text);
    const t::Measured m = t::runMeasured("render " + shellQuote(scene) + " -o " + shellQuote(d / "x.png"), 60);
    expectOneShortLine(m.result, 2, "worst.json: strips[0].phi0: expected a number, got string");
    // docs/limits.md, `render` of a scene: at most 90 MB besides the binary's own (82 measured).
    EXPECT_LT(m.maxRssKb, baselineRssKb() + 90 * 1024) << "max RSS " << m.maxRssKb << " kB";
    std::cerr << "scene of 16 MiB at the value bound: max RSS " << m.maxRssKb << " kB, baseline "
              << baselineRssKb() << " kB\n";
}

// --- 3. an output that is one of the inputs -----------------------------------------------

TEST(HardeningIoCli, AnOutputThatIsTheInputIsRefusedAndTheInputKept) {
    TempDir d;
    const std::string svr = demoSvr(d, "b.svr");
    const std::string csv = d.file("h.csv", kCsv);
    const std::string other = d.file("o.csv", kCsv);
    const std::string svrBytes = readFile(svr);
    ASSERT_EQ(::link(svr.c_str(), (d / "hard.png").c_str()), 0);
    ASSERT_EQ(::symlink(svr.c_str(), (d / "soft.png").c_str()), 0);
    ASSERT_EQ(::symlink((d / "target.svr").c_str(), (d / "to-output.svr").c_str()), 0);
    struct Case {
        std::string args, input;
    };
    const std::vector<Case> cases = {
        {"render " + shellQuote(svr) + " -o " + shellQuote(svr), svr},
        {"render " + shellQuote(svr) + " -o " + shellQuote(d.path + "/./b.svr"), svr},  // not the same string
        {"render " + shellQuote(svr) + " -o " + shellQuote(d / "hard.png"), svr},         // a hard link
        {"render " + shellQuote(svr) + " -o " + shellQuote(d / "soft.png"), svr},         // a symlink to it
        {"export " + shellQuote(svr) + " -o " + shellQuote(svr) + " --format ply", svr},
        {"convert " + shellQuote(svr) + " -o " + shellQuote(svr), svr},
        {"history " + shellQuote(csv) + " --plates 0 -o " + shellQuote(csv), csv},
        {"map " + shellQuote(csv) + " -o " + shellQuote(csv), csv},
        {"history " + shellQuote(other) + " --plates 0 --compare " + shellQuote(csv) + " -o " + shellQuote(csv), csv},
        {"map " + shellQuote(other) + " --compare " + shellQuote(csv) + " -o " + shellQuote(csv), csv},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const std::string before = readFile(c.input);
        const auto r = runStripview(c.args, "", 60);
        expectOneShortLine(r, 2, " is the input ");
        EXPECT_EQ(r.err.rfind("stripview ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find("-o: "), std::string::npos) << r.err;
        EXPECT_EQ(readFile(c.input), before);
    }
    EXPECT_EQ(readFile(svr), svrBytes);
    // An input that is a symlink to the output is the same file too.
    const std::string target = demoSvr(d, "target.svr");
    const std::string targetBytes = readFile(target);
    expectOneShortLine(runStripview("convert " + shellQuote(d / "to-output.svr") + " -o " + shellQuote(target)), 2,
                       " is the input ");
    EXPECT_EQ(readFile(target), targetBytes);
    // A --state @FILE is an input as well.
    const std::string view = d.file("view.png", "zoom=2");
    expectOneShortLine(runStripview("render " + shellQuote(svr) + " --state @" + shellQuote(view) + " -o " +
                                    shellQuote(view)),
                       2, " is the input ");
    EXPECT_EQ(readFile(view), "zoom=2");
    // view's --screenshot is an output too (checked before any window or surface opens).
    expectOneShortLine(runStripview("view " + shellQuote(svr) + " --backend headless --frames 1 --screenshot " +
                                    shellQuote(d / "hard.png")),
                       2, " is the input ");
    EXPECT_EQ(readFile(svr), svrBytes);
    // A distinct output still works, and so does a new name.
    EXPECT_EQ(runStripview("convert " + shellQuote(svr) + " -o " + shellQuote(d / "c.csv")).status, 0);
}

TEST(HardeningIoCli, AVideoThatIsTheInputIsRefused) {
    TempDir d;
    const std::string csv = d.file("v.csv", kCsv);
    ASSERT_EQ(::link(csv.c_str(), (d / "v.gif").c_str()), 0);
    const auto r = runStripview("video " + shellQuote(csv) + " -o " + shellQuote(d / "v.gif"), "", 60);
    if (r.err.find("built without video") != std::string::npos) GTEST_SKIP() << r.err;
    expectOneShortLine(r, 2, " is the input ");
    EXPECT_EQ(readFile(csv), kCsv);
}

// --- 7. messages that carry the user's text -----------------------------------------------

TEST(HardeningIoCli, AJsonKeyWithControlBytesIsEscapedInTheSyntaxError) {
    TempDir d;
    for (const std::string& key : {std::string(R"(a\nb)"), std::string(R"(\u001b[2J)"), std::string(R"(x\ty)")}) {
        SCOPED_TRACE(key);
        const std::string scene = d.file("bad.json", R"({")" + key + R"(": [1, })");
        const auto r = runStripview("render " + shellQuote(scene) + " -o " + shellQuote(d / "x.png"));
        expectOneShortLine(r, 2, "bad.json: malformed JSON at byte ");
        EXPECT_NE(r.err.find("(in the value of \""), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("\\x"), std::string::npos) << r.err;  // the byte, shown as \xNN
        expectOneShortLine(runStripview("deform", R"({")" + key + R"(": [1, })"), 2, "stdin: malformed JSON");
    }
}

TEST(HardeningIoCli, ADisplayNameWithANewlineIsEscaped) {
    TempDir d;
    {
        const ScopedEnv display("DISPLAY", "nohost:99\nsecond line \x1b[2J");
        const ScopedEnv wayland("WAYLAND_DISPLAY", "");
        const auto r = runStripview("view --frames 1", "", 60);
        if (r.err.find("x11") == std::string::npos || r.err.find("built without it") != std::string::npos)
            GTEST_SKIP() << "no x11 backend in this build: " << r.err;
        expectOneShortLine(r, 1, "x11: cannot open display 'nohost:99\\x0Asecond line \\x1B[2J'");
    }
    const ScopedEnv runtime("XDG_RUNTIME_DIR", d.path);
    const ScopedEnv wayland("WAYLAND_DISPLAY", "nothing\nhere");
    const auto r = runStripview("view --backend wayland --frames 1", "", 60);
    if (r.err.find("wayland: cannot connect") == std::string::npos) GTEST_SKIP() << "wayland: " << r.err;
    expectOneShortLine(r, 1, "wayland: cannot connect to 'nothing\\x0Ahere'");
}

TEST(HardeningIoCli, NineThousandUnknownSettingsAreOneShortLine) {
    TempDir d;
    std::string state;
    for (int i = 0; i < 9000; ++i) state += (i ? "&k" : "k") + std::to_string(i) + "=1";
    const auto r = runStripview("render --state " + shellQuote(state) + " -o " + shellQuote(d / "x.png"));
    expectOneShortLine(r, 2, "k0: unknown key");
    // The problems shown and the count of the others make all 9000.
    size_t shown = 0;
    for (size_t at = r.err.find(": unknown key"); at != std::string::npos; at = r.err.find(": unknown key", at + 1))
        ++shown;
    const size_t more = r.err.find("; and ");
    ASSERT_NE(more, std::string::npos) << r.err.substr(0, 400);
    EXPECT_GE(shown, 1u);
    EXPECT_EQ(r.err.substr(more), "; and " + std::to_string(9000 - shown) + " more\n");
    EXPECT_FALSE(std::filesystem::exists(d / "x.png"));
}

// --- 8. a symlink named by -o is replaced, not followed -----------------------------------

TEST(HardeningIoCli, ASymlinkToADirectoryIsReplacedNotFollowed) {
    TempDir d;
    const std::string dir = d / "dir.svr";
    ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
    d.file("dir.svr/keep.txt", "kept");
    const std::string link = d / "link.svr";
    ASSERT_EQ(::symlink(dir.c_str(), link.c_str()), 0);
    const auto r = runStripview("demo -o " + shellQuote(link) + " --links 50 --across 2 --frames 2");
    ASSERT_EQ(r.status, 0) << r.err;
    struct stat st {};
    ASSERT_EQ(::lstat(link.c_str(), &st), 0);
    EXPECT_TRUE(S_ISREG(st.st_mode)) << "the link is now the file";
    EXPECT_EQ(runStripview("info " + shellQuote(link)).status, 0);
    EXPECT_EQ(t::TempDir::namesIn(dir), (std::set<std::string>{"keep.txt"}));
    EXPECT_EQ(readFile(dir + "/keep.txt"), "kept");
    // A directory itself is still refused.
    expectOneShortLine(runStripview("demo -o " + shellQuote(dir) + " --frames 2"), 1, "is a directory");
}

}  // namespace hardening_io
