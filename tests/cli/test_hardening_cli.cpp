// Hostile and careless use of the real binary (issue 16): outputs that are never half-written or
// misplaced, inputs that cannot hang or exhaust the machine, one line per problem.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "chain/memory_source.hpp"
#include "chain/results_file.hpp"
#include "support/run_process.hpp"

using namespace stripview;
namespace t = stripview::test;
using t::readFile;
using t::runStripview;
using t::shellQuote;
using t::TempDir;
using stripview::test::exists;

namespace {

const char* kHardeningCsv =
    "# field,stress,MPa\n"
    "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
    "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1\n"
    "0,0,0,-0.00435,0,0,0.00435087,0,0,0,0.0001,1e-4,-1e-4,10,0,12,0\n"
    "0,1,0,0.00435,0,0,0.01305,0,0,0.1,0.1,0,2e-4,5,0,6,0\n";

const char* kScene =
    R"({"mesh": {"kind": "box", "segments": 16},
        "strips": [{"A": [-0.5, 0, 0], "B": [0.5, 0, 0], "phi0": 0, "phi1": 0, "du0": 0, "du1": 0}]})";

size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

void expectOneLine(const t::ProcessResult& r, int status, const std::string& part) {
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
}

std::string demoSvr(const TempDir& d, const std::string& name = "x.svr", const std::string& extra = "") {
    const std::string svr = d / name;
    const auto r = runStripview("demo -o " + shellQuote(svr) + " --links 50 --across 2 --frames 3 " + extra);
    EXPECT_EQ(r.status, 0) << r.err;
    return svr;
}

// A tmpfs of `size` mounted on a new directory, unmounted with it; empty path where this
// machine does not allow mounting (not root, a container without CAP_SYS_ADMIN).
struct SmallDisk {
    std::string path;
    explicit SmallDisk(const TempDir& d, const char* size) {
        const std::string p = d / "disk";
        ::mkdir(p.c_str(), 0755);
        const std::string options = std::string("size=") + size;
        if (::mount("tmpfs", p.c_str(), "tmpfs", 0, options.c_str()) == 0) path = p;
    }
    ~SmallDisk() {
        if (!path.empty()) ::umount2(path.c_str(), MNT_DETACH);
    }
};

}  // namespace

// --- outputs ---------------------------------------------------------------------------

TEST(HardeningCli, FullDiskFailsWithOneLineAndLeavesNothing) {
    TempDir d;
    const std::string csv = d.file("c.csv", kHardeningCsv);
    SmallDisk disk(d, "64k");
    if (disk.path.empty()) GTEST_SKIP() << "cannot mount a 64k tmpfs here (needs root / CAP_SYS_ADMIN)";
    // The free-space check refuses up front; a file that passes it and then meets ENOSPC
    // (another writer filled the disk) is the OutputFile unit test's fake write.
    auto r = runStripview("demo -o " + shellQuote(disk.path + "/big.svr"));
    expectOneLine(r, 1, "big.svr: needs ");
    // Fill the disk, then a small write that the free-space check cannot catch meets ENOSPC.
    ASSERT_EQ(t::runShell("head -c 1M /dev/zero > " + shellQuote(disk.path + "/filler") + " 2>/dev/null; true"), 0);
    r = runStripview("export " + shellQuote(csv) + " --tessellation coarse -o " + shellQuote(disk.path + "/c.ply"));
    expectOneLine(r, 1, "c.ply: cannot write: ");
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    std::set<std::string> left;
    for (const auto& e : std::filesystem::directory_iterator(disk.path)) left.insert(e.path().filename().string());
    EXPECT_EQ(left, (std::set<std::string>{"filler"}));
}

TEST(HardeningCli, StandardOutputThatCannotBeWrittenIsAFailure) {
    TempDir d;
    const std::string csv = d.file("c.csv", kHardeningCsv);
    EXPECT_EQ(t::runShell("$STRIPVIEW info " + shellQuote(csv) + " > /dev/full 2>/dev/null"), 1);
    const std::string doc = d.file("in.json", R"({"l": 1, "state": {"A": [-0.5,0,0], "B": [0.5,0,0], "phi0": 0,
        "phi1": 0, "du0": 0, "du1": 0}, "points": [[0,0,0]]})");
    EXPECT_EQ(t::runShell("$STRIPVIEW deform < " + shellQuote(doc) + " > /dev/full 2>/dev/null"), 1);
    EXPECT_EQ(t::runShell("$STRIPVIEW deform < " + shellQuote(doc) + " > /dev/null"), 0);
}

TEST(HardeningCli, APlantedSymlinkIsNeverFollowed) {
    TempDir d;
    const std::string victim = d.file("victim", "precious");
    const std::string out = d / "x.svr";
    // The old fixed temporary name and guessable ones: none of them is opened.
    for (const std::string& name : {std::string("x.svr.tmp"), std::string(".x.svr.tmp"), std::string(".x.svr.0.tmp")})
        ASSERT_EQ(::symlink(victim.c_str(), (d / name).c_str()), 0);
    auto r = runStripview("demo -o " + shellQuote(out) + " --links 50 --across 2 --frames 3");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(victim), "precious");
    EXPECT_EQ(runStripview("info " + shellQuote(out)).status, 0);
    // -o itself a symlink: the name is replaced, what it pointed to is not written through.
    const std::string link = d / "link.svr";
    ASSERT_EQ(::symlink(victim.c_str(), link.c_str()), 0);
    r = runStripview("demo -o " + shellQuote(link) + " --links 50 --across 2 --frames 3");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(victim), "precious");
    EXPECT_EQ(runStripview("info " + shellQuote(link)).status, 0);
    // A user's own x.svr.tmp is not clobbered either (it is the victim symlink, still there).
    EXPECT_TRUE(exists(d / "x.svr.tmp"));
}

TEST(HardeningCli, TwoRunsWritingTheSameOutputBothSucceedWithAWholeFile) {
    TempDir d;
    const std::string out = d / "same.svr";
    const std::string demo = "demo -o " + shellQuote(out) + " --links 200 --across 4 --frames 40";
    const t::Background a = t::startStripview(demo + " --seed 1"), b = t::startStripview(demo + " --seed 2");
    const t::Measured ra = t::finish(a), rb = t::finish(b);
    EXPECT_EQ(ra.result.status, 0) << ra.result.err;
    EXPECT_EQ(rb.result.status, 0) << rb.result.err;
    const auto info = runStripview("info " + shellQuote(out));
    EXPECT_EQ(info.status, 0) << info.err;  // whole: info reads and checks every frame
    EXPECT_EQ(d.names(), (std::set<std::string>{"same.svr"}));
}

TEST(HardeningCli, AnOutputThatIsNotARegularFileIsRefused) {
    TempDir d;
    const std::string fifo = d / "fifo.svr";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    ::mkdir((d / "dir.svr").c_str(), 0755);
    // A private null device, never the system's /dev/null: a binary with the bug, run as root,
    // would replace whatever device it is given by a regular file.
    std::vector<std::string> outputs = {fifo, d / "dir.svr"};
    const std::string null = d / "null";
    const bool device = ::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0;
    if (device) outputs.push_back(null);
    for (const std::string& out : outputs) {
        SCOPED_TRACE(out);
        const auto r = runStripview("demo -o " + shellQuote(out) + " --links 50 --across 2 --frames 3", "", 30);
        expectOneLine(r, 1, "the output must be a regular file");
    }
    struct stat st {};
    if (device) {
        ASSERT_EQ(::stat(null.c_str(), &st), 0);
        EXPECT_TRUE(S_ISCHR(st.st_mode));
    }
    // convert has no standard-output form (the form is the name's extension).
    expectOneLine(runStripview("convert " + shellQuote(d.file("c.csv", kHardeningCsv)) + " -o -"), 2, "unknown form");
    // demo writes to standard output on request.
    const auto r = runStripview("demo -o - --links 50 --across 2 --frames 3");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.substr(0, 8), "STRIPVWR");
}

// A directory that is missing is found before the work: before even the input is read (a
// missing input would otherwise be the first complaint).
TEST(HardeningCli, AnOutputDirectoryThatCannotTakeTheFileIsRefusedFirst) {
    TempDir d;
    const std::string missing = d / "no-such-dir", input = shellQuote(d / "no-such-input.svr");
    for (const std::string& args : {"render " + input + " -o " + shellQuote(missing + "/x.png"),
                                     "export " + input + " -o " + shellQuote(missing + "/x.ply")}) {
        SCOPED_TRACE(args);
        expectOneLine(runStripview(args), 1, "no-such-dir: No such file or directory");
    }
    EXPECT_EQ(d.names(), std::set<std::string>{});
}

TEST(HardeningCli, InterruptsRemoveTheTemporaryFilesAndExit130Or143) {
    for (int sig : {SIGINT, SIGTERM}) {
        SCOPED_TRACE(sig);
        TempDir d;
        // About 2 GB at full size: long enough to be caught writing.
        const t::Background b =
            t::startStripview("demo -o " + shellQuote(d / "big.svr") + " --links 2000 --across 20 --frames 400");
        bool started = false;
        for (int i = 0; i < 3000 && !started; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            started = !d.names().empty();
        }
        ASSERT_TRUE(started) << "the temporary never appeared";
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        ::kill(b.pid, sig);
        const t::Measured m = t::finish(b, 60);
        EXPECT_EQ(m.result.status, 128 + sig) << m.result.err;
        EXPECT_TRUE(d.names().empty()) << *d.names().begin();
    }
}

TEST(HardeningCli, InterruptedAllFramesExportLeavesNoFrames) {
    TempDir d;
    const std::string svr = d / "x.svr";
    ASSERT_EQ(runStripview("demo -o " + shellQuote(svr) + " --links 200 --across 4 --frames 60").status, 0);
    // 2.1 GB in all, past the default --max-size: this run is interrupted after its first frame.
    const t::Background b = t::startStripview("export " + shellQuote(svr) +
                                              " --all-frames --max-size 0 --tessellation coarse -o " + shellQuote(d / "x.pvd"));
    bool frames = false;  // a frame written in the run's folder (x_frames.<hex>/x_00_plates.vtp)
    for (int i = 0; i < 6000 && !frames; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        for (const std::string& n : d.names())
            if (n.rfind("x_frames.", 0) == 0) frames = frames || std::filesystem::exists(d / n + "/x_00_plates.vtp");
    }
    ASSERT_TRUE(frames) << "no frame appeared";
    ::kill(b.pid, SIGINT);
    const t::Measured m = t::finish(b, 60);
    EXPECT_EQ(m.result.status, 130) << m.result.err;
    EXPECT_EQ(d.names(), (std::set<std::string>{"x.svr"}));
}

TEST(HardeningCli, GalleryWithAnUnknownNameMakesNoDirectory) {
    TempDir d;
    const auto r = runStripview("gallery --only bogus -o " + shellQuote(d / "out"));
    expectOneLine(r, 2, "no scene named 'bogus'");
    EXPECT_FALSE(exists(d / "out"));
}

TEST(HardeningCli, DemoOfManyTerabytesIsRefusedBeforeWriting) {
    TempDir d;
    const t::Measured m = t::runMeasured(
        "demo -o " + shellQuote(d / "huge.svr") + " --links 20000 --across 64 --frames 1000000", 60);
    expectOneLine(m.result, 1, "huge.svr: needs ");
    EXPECT_TRUE(d.names().empty());
}

// --- inputs ----------------------------------------------------------------------------

TEST(HardeningCli, AFifoInputIsRefusedWithoutHanging) {
    TempDir d;
    for (const char* name : {"in.svr", "in.csv", "in.json"}) {
        const std::string fifo = d / name;
        ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
        SCOPED_TRACE(name);
        const std::string cmd = std::string(name) == "in.json" ? "render " : "info ";
        const auto r = runStripview(cmd + shellQuote(fifo) + (cmd == "render " ? " -o " + shellQuote(d / "x.png") : ""),
                                    "", 30);
        expectOneLine(r, 2, std::string(name) + ": is a FIFO, not a regular file");
    }
    const auto r = runStripview("export " + shellQuote(d / "in.svr") + " -o " + shellQuote(d / "x.ply"), "", 30);
    expectOneLine(r, 2, "a FIFO");
}

TEST(HardeningCli, DevZeroAsTextInputIsOneLineNotBadAlloc) {
    TempDir d;
    for (const char* name : {"zero.csv", "zero.json", "zero.svr"}) {
        ASSERT_EQ(::symlink("/dev/zero", (d / name).c_str()), 0);
        SCOPED_TRACE(name);
        const std::string n = name;
        const std::string cmd = n == "zero.json" ? "render " + shellQuote(d / name) + " -o " + shellQuote(d / "x.png")
                                                 : "info " + shellQuote(d / name);
        expectOneLine(runStripview(cmd, "", 30), 2, "is a character device, not a regular file");
    }
    // A regular text input past its bound is refused before it is read (a sparse 1 GiB + 1).
    const std::string big = d / "big.csv";
    const int fd = ::open(big.c_str(), O_CREAT | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, (off_t(1) << 30) + 1), 0);
    ::close(fd);
    const t::Measured m = t::runMeasured("info " + shellQuote(big), 30);
    expectOneLine(m.result, 2, "more than the 1024 MiB this input may have");
    // Against the process's own start (a sanitizer build's is about 245 MB, Release's 10 MB):
    // reading the file would add its 1 GiB.
    const t::Measured idle = t::runMeasured("--help", 30);
    EXPECT_LT(m.maxRssKb, idle.maxRssKb + 64 * 1024) << "at start: " << idle.maxRssKb << " KB";
}

TEST(HardeningCli, UnusedPlateTypesCostNoMeshes) {
    TempDir d;
    // 20 000 plate types of which two plates use one (a 1 MB file): 4.6 GB and 25 s before.
    ChainInfo info;
    PlateType used;
    used.name = "used";
    info.types.assign(20000, used);
    for (size_t i = 1; i < info.types.size(); ++i) info.types[i].name = "t" + std::to_string(i);
    info.plateType = {0, 0};
    info.frameTimes = {0};
    StripState a, b;
    a.A = {-0.00435, 0, 0};
    a.B = {0.00435, 0, 0};
    b.A = {0.00435, 0, 0};
    b.B = {0.01305, 0, 0};
    MemorySource source(info, {a, b});
    const std::string svr = d / "types.svr";
    writeResults(svr, source);
    const t::Measured m = t::runMeasured("export " + shellQuote(svr) + " -o " + shellQuote(d / "x.ply"), 120);
    EXPECT_EQ(m.result.status, 0) << m.result.err;
    EXPECT_LT(m.maxRssKb, 400 * 1024) << "max RSS " << m.maxRssKb << " kB";
    EXPECT_LT(m.seconds, 60);
}

TEST(HardeningCli, AbsurdAndNonFiniteValuesAreRefusedOrSkipped) {
    TempDir d;
    // An Inf and a 1e308 plate are skipped with one summarised warning; the rest exports.
    std::string csv = kHardeningCsv;
    csv += "0,2,0,1e308,0,0,1e308,0,0,0,0,0,0,0,0,0,0\n";
    csv += "0,3,0,inf,0,0,0.02,0,0,0,0,0,0,0,0,0,0\n";
    const std::string path = d.file("absurd.csv", csv);
    auto r = runStripview("export " + shellQuote(path) + " --tessellation coarse -o " + shellQuote(d / "x.ply"));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("plate 2: A.x is 1e+308, beyond the bound of 1e+06"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2 plates skipped"), std::string::npos) << r.err;
    expectOneLine(runStripview("info " + shellQuote(path)), 2, "beyond the bound");
    // --time nan is not "no --time".
    expectOneLine(runStripview("export " + shellQuote(path) + " --time nan -o " + shellQuote(d / "y.ply")), 2,
                  "--time: expected a number, got 'nan'");
    // deform never prints inf or nan: it refuses what would give them.
    const std::string state = R"("state": {"A": [-0.5,0,0], "B": [0.5,0,0], "phi0": 0, "phi1": 0, "du0": 0.1, "du1": 0})";
    for (const auto& [doc, part] : std::initializer_list<std::pair<std::string, std::string>>{
             {R"({"l": 1e-320, )" + state + R"(, "points": [[0,0,0]]})", "l: must be in"},
             {R"({"l": 1, "state": {"A": [-1e308,0,0], "B": [0.5,0,0], "phi0": 0, "phi1": 0, "du0": 0, "du1": 0},
                 "points": [[0,0,0]]})", "state.A[0]: -1e+308 is beyond the bound"},
             {R"({"l": 1, "state": {"A": [1e308,0,0], "B": [0.5,0,0], "phi0": 0, "phi1": 0, "du0": 0, "du1": 0},
                 "points": [[0,0,0]]})", "state.A[0]"}}) {
        r = runStripview("deform", doc);
        expectOneLine(r, 2, part);
        EXPECT_EQ(r.out, "");
    }
}

TEST(HardeningCli, SceneAndDeformKeysAreValidatedOnce) {
    TempDir d;
    auto render = [&](const std::string& json) {
        return runStripview("render " + shellQuote(d.file("s.json", json)) + " -o " + shellQuote(d / "s.png"), "", 60);
    };
    std::string scene = kScene;
    auto with = [&](const std::string& from, const std::string& to) {
        std::string s = scene;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    expectOneLine(render(with("\"segments\": 16", "\"segmnts\": 16")), 2,
                  "mesh.segmnts: unknown key (did you mean mesh.segments?)");
    expectOneLine(render(with("\"segments\": 16", "\"segments\": 100000")), 2, "mesh.segments: must be a whole number");
    expectOneLine(render(with("\"strips\"", "\"zooom\": 2, \"strips\"")), 2, "zooom: unknown key (did you mean zoom?)");
    const std::string strips = R"("strips": [)";
    expectOneLine(render(with(strips, R"("camera": {"direction": [0, 0, 1], "up": [0, 0, 2]}, )" + strips)), 2,
                  "camera.up: must not be parallel to the view direction");
    expectOneLine(render(with(strips, R"("camera": {"direction": [0, -1, 1], "up": [0, 0, 0]}, )" + strips)), 2,
                  "camera.up: must not be zero");
    expectOneLine(render(with(strips, R"("camera": {"eye": [0, -3, 1], "target": [0, 0, 0], "near": 0}, )" + strips)), 2,
                  "camera.near: must be > 0");
    expectOneLine(render(with(strips, R"("camera": {"eye": [0, -3, 1], "target": [0, 0, 0], "near": 2, "far": 1}, )" +
                              strips)), 2, "camera.far: must be > near");
    std::string many = R"({"mesh": {"kind": "box"}, "strips": [)";
    for (int i = 0; i < 5000; ++i)
        many += std::string(i ? "," : "") + R"({"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0})";
    expectOneLine(render(many + "]}"), 2, "strips: 5000 states, more than the 4096");
    // 4096 strips of a 2048-segment box took 214 s and 2.4 GB: what is drawn is bounded too.
    many = R"({"mesh": {"kind": "box", "segments": 2048}, "strips": [)";
    for (int i = 0; i < 4096; ++i)
        many += std::string(i ? "," : "") + R"({"A":[0,0,0],"B":[1,0,0],"phi0":0,"phi1":0,"du0":0,"du1":0})";
    expectOneLine(render(many + "]}"), 2, "vertices to draw, more than the 8000000 a scene may have");

    const auto r = runStripview("deform", R"({"l": 1, "zooom": 2, "state": {"A": [-0.5,0,0], "B": [0.5,0,0],
        "phi0": 0, "phi1": 0, "du0": 0, "du1": 0}, "points": [[0,0,0]]})");
    expectOneLine(r, 2, "zooom: unknown key (did you mean zoom?)");
}

TEST(HardeningCli, InfoRefusesPlateGeometryThatRenderWouldRefuse) {
    TempDir d;
    // Valid by the old reader's rules (window inside the plate), but the pins cannot bear on
    // this window (pitch below window_length - window_height): the mesh generator refuses it.
    std::string csv = kHardeningCsv;
    csv.replace(csv.find("0.0087,0.0137,0.006,0.0014,0.0104,0.003"), 39, "0.0050,0.0137,0.006,0.0014,0.0104,0.003");
    const std::string path = d.file("geom.csv", csv);
    expectOneLine(runStripview("info " + shellQuote(path)), 2, "line 2: plate type 0 (outer): pitch 0.005 must lie within");
}

// --- messages --------------------------------------------------------------------------

TEST(HardeningCli, ParseErrorsAreOneLine) {
    const auto r = runStripview("render --bogus");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("stripview render: "), std::string::npos) << r.err;
    EXPECT_EQ(runStripview("render --help").status, 0);
}

TEST(HardeningCli, FieldsAndNamesAreEchoedEscaped) {
    TempDir d;
    std::string csv = kHardeningCsv;
    csv.replace(csv.find("10,0,12,0"), 2, std::string("\x1b[2J\x07", 5) + std::string(1, '\0') + "x");
    const auto r = runStripview("info " + shellQuote(d.file("esc.csv", csv)));
    expectOneLine(r, 2, "'\\x1B[2J\\x07\\x00x' is not a number");
    for (char c : r.err) EXPECT_TRUE(c == '\n' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f)) << int(c);
}

TEST(HardeningCli, ThousandNaNPlatesAreOneWarning) {
    TempDir d;
    std::string csv = "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
                      "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1\n";
    for (int i = 0; i < 1001; ++i)
        csv += "0," + std::to_string(i) + ",0," + (i ? "nan" : "0") + ",0,0,0.0087,0,0,0,0,0,0\n";
    const auto r = runStripview("export " + shellQuote(d.file("nan.csv", csv)) + " --tessellation coarse -o " +
                                shellQuote(d / "x.ply"));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err.substr(0, 400);
    EXPECT_NE(r.err.find("and 997 more plates (1000 plates skipped)"), std::string::npos) << r.err;
}

TEST(HardeningCli, InvalidUtf8NamesAreRefusedOnRead) {
    TempDir d;
    std::string bytes = readFile(demoSvr(d));
    // The first type's name follows magic (8), version (4), state and frame count (20), type
    // count (4), its length (4).
    ASSERT_GT(bytes.size(), 41u);
    bytes[40] = char(0xff);
    const auto r = runStripview("info " + shellQuote(d.file("bad.svr", bytes)));
    expectOneLine(r, 2, "plate type 0 name is not valid UTF-8 (\\xFF");
}
