// The memory rows of docs/limits.md, measured: each test runs one command on an input sized
// to make its per-item cost show, and checks the peak (the process's own max RSS, wait4)
// against the figure the doc states. Skipped under the sanitizers, which inflate RSS.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "chain/body_mesh.hpp"
#include "support/run_process.hpp"

// Everything in a namespace of its own, tests too: in a unity build the next file of the
// batch sees nothing of this one's.
namespace limits_memory {

namespace t = stripview::test;
using t::shellQuote;
using t::TempDir;
using stripview::BodyKind;
using stripview::BodyType;
using stripview::makeBodyMesh;

#define SKIP_UNDER_SANITIZERS() STRIPVIEW_NATIVE_RELEASE_ONLY()

// A .svr (version 2, docs/results-format.md) written byte by byte, so that a test can make
// 2^20 types or frames in a moment: frames of plates only are left as a hole (zero states,
// sparse), frames with bodies are written (a zero orientation is refused). `plausible`: each
// plate a chord of its pitch with a field (zero states warn, chain/plausibility.hpp), for a
// test that counts the lines on stderr.
struct Svr {
    size_t plateTypes = 1;
    std::vector<uint32_t> plateType{0};
    size_t frames = 1;
    size_t sheaveTypes = 0;
    std::vector<uint32_t> bodyType;
    bool plausible = false;

    std::string bytes;
    template <class T>
    void put(T v) {
        bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    void str(const std::string& s) {
        put(uint32_t(s.size()));
        bytes += s;
    }

    void write(const std::string& path) {
        bytes = "STRIPVWR";
        put(uint32_t(2));
        put(uint32_t(plateTypes));
        for (size_t t = 0; t < plateTypes; ++t) {
            str("");
            for (double v : {0.0087, 0.0137, 0.0060, 0.0014, 0.0104, 0.0030}) put(v);
        }
        put(uint64_t(plateType.size()));
        for (uint32_t t : plateType) put(t);
        put(uint64_t(frames));
        for (size_t k = 0; k < frames; ++k) put(1e-3 * double(k));
        put(uint32_t(1));
        str("stress");
        str("MPa");
        put(uint32_t(sheaveTypes));
        for (size_t y = 0; y < sheaveTypes; ++y) {
            str("");
            put(uint32_t(2));
            for (double v : {0.19, 0.03, 0.1, 0.02, 0.03}) put(v);
        }
        put(uint64_t(bodyType.size()));
        for (uint32_t y : bodyType) put(y);
        put(uint32_t(0));
        const uint64_t frameBytes = 68 * plateType.size() + 40 * bodyType.size();
        if (!bodyType.empty() || plausible) {
            for (size_t k = 0; k < frames; ++k) {
                for (size_t i = 0; i < plateType.size(); ++i) {
                    if (!plausible) {
                        bytes.append(68, '\0');
                        continue;
                    }
                    for (double v : {0.0087 * double(i), 0.0, 0.0}) put(v);  // M
                    for (float v : {0.0087f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f}) put(v);  // d, angles, slopes
                    for (float v : {1.0f, 0.0f, 1.0f, 0.0f}) put(v);  // the field
                }
                for (size_t j = 0; j < bodyType.size(); ++j) {
                    for (double v : {0.3 * double(j), 0.0, 0.0}) put(v);
                    for (float v : {1.0f, 0.0f, 0.0f, 0.0f}) put(v);
                }
            }
        }
        const int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), ssize_t(bytes.size()));
        const uint64_t header = bytes.size() - (bodyType.empty() && !plausible ? 0 : frameBytes * frames);
        ASSERT_EQ(::ftruncate(fd, off_t(header + frameBytes * frames)), 0);  // the hole: zero states
        ::close(fd);
        std::string().swap(bytes);  // not counted in the runs' peaks (see baselineKb)
    }
};

// The peak of a run that does next to nothing (a refused option): what every figure sits on.
// ru_maxrss counts the test process as it was when forked (exec keeps the high-water mark), so
// a test measures with nothing large of its own alive, and takes the baseline the same way.
long baselineKb() { return t::runMeasured("info --no-such-option").maxRssKb; }

std::string csvHead() {
    return "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n";
}
const char* const kColumns = "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,f0,g0,f1,g1\n";
const char* const kRow = "0,0,0,-0.00435,0,0,0.00435,0,0,0,0,0,0,0,0,0,0\n";


// A CSV line was split into a 16-byte view per comma before any check: a 100 MB line of
// commas took 2.2 GB, and as the column names std::bad_alloc. Now the commas are counted
// first against the most fields a line of its kind can have. 16 MiB of commas: about 400 MB
// before (the views and their vector's growth), the text alone after.
TEST(LimitsMemoryCli, ACsvLineOfCommasIsCountedBeforeItIsSplit) {
    SKIP_UNDER_SANITIZERS();
    TempDir d;
    const long base = baselineKb();
    const size_t commas = 16 << 20;
    const long textKb = 16 << 10;
    struct Case {
        const char* name;
        std::string before, after;  // the text around the commas
        std::string error;          // empty: read
    };
    const Case cases[] = {
        {"names.csv", csvHead(), std::string("\n") + kRow, "names.csv: line 2: 16777217 fields, more than the 1037"},
        {"row.csv", csvHead() + kColumns + kRow, "\n", "row.csv: line 4: expected 17 fields, got 16777217"},
        {"type.csv", csvHead() + "# body_type,b,mesh", std::string("\n") + kColumns + kRow,
         "type.csv: line 2: 16777219 fields, more than the 983041 a body_type line"},
        {"plate_type.csv", csvHead() + "# plate_type", std::string("\n") + kColumns + kRow,
         "plate_type.csv: line 2: plate_type: expected 8 fields"},
        {"comment.csv", csvHead() + "# a comment", std::string("\n") + kColumns + kRow, ""},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string path = d / c.name;
        {
            std::ofstream out(path, std::ios::binary);
            out << c.before;
            for (size_t i = 0; i < commas; i += 4096) out << std::string(4096, ',');
            out << c.after;
        }
        const t::Measured m = t::runMeasured("info " + shellQuote(path), 60);
        if (c.error.empty()) {
            EXPECT_EQ(m.result.status, 0) << m.result.err;
        } else {
            t::expectOneLineError(m.result, c.error);
        }
        // The text is read whole (<= 1 GiB, docs/limits.md); nothing in proportion to it besides
        // (before: 16 B a comma, 400 MB here).
        EXPECT_LT(m.maxRssKb, base + textKb + 8 * 1024) << "max RSS " << m.maxRssKb << " kB, baseline " << base;
    }
}

// Body types no body uses cost their header bytes only, as plate types do: 65 536 unused
// sheave types in a 3.5 MB file took 3.2 GB and 11.6 s (a mesh each, about 49 kB); 16 384
// here took 820 MB and 14 s to export.
TEST(LimitsMemoryCli, UnusedBodyTypesCostNoMeshes) {
    SKIP_UNDER_SANITIZERS();
    TempDir d;
    Svr f;
    f.sheaveTypes = 16384;
    f.bodyType = {0};
    f.write(d / "bodies.svr");
    const long base = baselineKb();
    for (const std::string cmd : {"export", "info"}) {
        SCOPED_TRACE(cmd);
        const t::Measured m =
            t::runMeasured(cmd + " " + shellQuote(d / "bodies.svr") + (cmd == "export" ? " -o " + shellQuote(d / "x.ply") : ""), 60);
        EXPECT_EQ(m.result.status, 0) << m.result.err;
        // The header: ~100 B a type in memory (1.6 MB); the one used sheave's mesh.
        EXPECT_LT(m.maxRssKb, base + 8 * 1024) << "max RSS " << m.maxRssKb << " kB, baseline " << base;
        EXPECT_LT(m.seconds, 10);
    }
}

// 2^20 plate types of which one is used took 8.3 GB (a mesh, a GL buffer set and a JSON
// object each). Now plate types are at most 65536, and at that bound the peak is their
// header records (~80 B each) and an empty mesh slot (~130 B): not a mesh, not a document.
TEST(LimitsMemoryCli, PlateTypesAreBoundedAndUnusedOnesCostTheirHeader) {
    SKIP_UNDER_SANITIZERS();
    TempDir d;
    Svr f;
    f.plateTypes = 65536;
    f.plateType = {0, 0};
    f.write(d / "types.svr");
    const long base = baselineKb();
    for (const std::string cmd : {"export", "info", "info --json"}) {
        SCOPED_TRACE(cmd);
        const std::string out = cmd == "export" ? " -o " + shellQuote(d / "x.ply") : "";
        const t::Measured m = t::runMeasured(cmd + " " + shellQuote(d / "types.svr") + out + " >/dev/null", 60);
        EXPECT_EQ(m.result.status, 0) << m.result.err;
        const double perType = double(m.maxRssKb - base) * 1024.0 / double(f.plateTypes);
        std::printf("%s: %ld kB (baseline %ld), %.0f B per plate type\n", cmd.c_str(), m.maxRssKb, base, perType);
        EXPECT_LT(perType, 400);  // before: 450 B (export), 1.7 kB (info --json)
    }
    f.plateTypes = 65537;
    f.write(d / "more.svr");
    t::expectOneLineError(t::runStripview("info " + shellQuote(d / "more.svr")),
                          "more.svr: plate type count 65537 is beyond the bound of 65536 (docs/limits.md)");
}

// history and map keep their rows in memory (written at the end); per frame what
// docs/limits.md says, measured over 2^18 frames of one plate.
TEST(LimitsMemoryCli, HistoryAndMapCostWhatTheDocSaysPerFrame) {
    SKIP_UNDER_SANITIZERS();
    TempDir d;
    Svr f;
    f.frames = size_t(1) << 18;
    f.write(d / "long.svr");
    const long base = baselineKb();
    const std::string in = shellQuote(d / "long.svr");
    struct Case {
        std::string args;
        double bytesPerFrame;  // docs/limits.md
    };
    const Case cases[] = {
        // One column: CSV 60 + 24 B, JSON 75 + 40 B, PNG 45 + 23 B (measured 85, 115, 67; before
        // 103, 211, 74); map to a CSV 70 B (before 93), to a PNG 25 B. A plot drawn by Cairo
        // adds some 2 MB whatever the frames (its libraries' pages, the glyph cache, the
        // picture's surface): 8 B a frame of these 2^18 (measured: history PNG 75, map PNG 32).
        {"history " + in + " --plates 0 -o " + shellQuote(d / "h.csv"), 100},
        {"history " + in + " --plates 0 -o " + shellQuote(d / "h.json"), 130},
        {"history " + in + " --plates 0 -o " + shellQuote(d / "h.png"), 80},
        {"map " + in + " -o " + shellQuote(d / "m.csv"), 80},
        {"map " + in + " -o " + shellQuote(d / "m.png"), 40},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const t::Measured m = t::runMeasured(c.args, 120);
        EXPECT_EQ(m.result.status, 0) << m.result.err;
        const double perFrame = double(m.maxRssKb - base) * 1024.0 / double(f.frames);
        std::printf("%s: %ld kB (baseline %ld), %.1f B per frame, %.1f s\n", c.args.substr(0, 7).c_str(), m.maxRssKb, base,
                    perFrame, m.seconds);
        EXPECT_LT(perFrame, c.bytesPerFrame);
    }
}

// A --quantity list is a column per plate asked: at most 256 quantities, counted before the
// list is split.
TEST(LimitsMemoryCli, AQuantityListIsBounded) {
    TempDir d;
    Svr f;
    f.plausible = true;
    f.write(d / "one.svr");
    std::string many = "strain";
    for (int i = 1; i < 257; ++i) many += ",strain";
    t::expectOneLineError(t::runStripview("history " + shellQuote(d / "one.svr") + " --plates 0 --quantity " + many +
                                          " -o " + shellQuote(d / "h.csv")),
                          "--quantity: 257 quantities, more than 256");
    t::expectOneLineError(
        t::runStripview("map " + shellQuote(d / "one.svr") + " --quantity " + many + " -o " + shellQuote(d / "m.csv")),
        "--quantity: 257 quantities, more than 256");
    EXPECT_EQ(d.names().size(), 1u);  // nothing written
}

// The bound of one picture, 256 M drawn vertices, counts the bodies' as well as the plates'
// (2^20 bodies were drawn for 30 s while the bound counted plates only): refused before any
// GL work, naming what it costs.
TEST(LimitsMemoryCli, DrawnBodiesCountInTheVertexBound) {
    TempDir d;
    BodyType sheave;
    sheave.kind = BodyKind::Sheave;
    sheave.coneHalfAngle = 0.19;
    sheave.innerRadius = 0.03;
    sheave.outerRadius = 0.1;
    sheave.hubRadius = 0.02;
    sheave.hubLength = 0.03;
    const size_t perSheave = makeBodyMesh(sheave).vertexCount();
    ASSERT_GT(perSheave, 100u);
    Svr f;
    f.sheaveTypes = 1;
    f.bodyType.assign(256000000 / perSheave + 1, 0);
    f.plausible = true;
    f.write(d / "bodies.svr");
    const auto r = t::runStripview("render " + shellQuote(d / "bodies.svr") + " -o " + shellQuote(d / "x.png"), "", 120);
    t::expectOneLineError(r, "vertices to draw, more than the 256000000 one image may have");
    EXPECT_NE(r.err.find("--pulleys off"), std::string::npos) << r.err;
    EXPECT_EQ(d.names().size(), 1u);
}

// demo holds one frame of the chain at a time (180 B x P in the doc's first figure; 230 B
// measured with the demo's own state); export the deformed mesh (44 B per vertex + 12 B per
// triangle); info of a .csv the text and every frame's states.
TEST(LimitsMemoryCli, DemoExportAndCsvInfoCostWhatTheDocSays) {
    SKIP_UNDER_SANITIZERS();
    TempDir d;
    const long base = baselineKb();
    const t::Measured demo =
        t::runMeasured("demo --plates 200000 --frames 2 --no-pins --no-pulleys -o " + shellQuote(d / "big.svr"), 60);
    ASSERT_EQ(demo.result.status, 0) << demo.result.err;
    const double perPlate = double(demo.maxRssKb - base) * 1024.0 / 200000;
    std::printf("demo: %.0f B per plate\n", perPlate);
    EXPECT_LT(perPlate, 260);

    ASSERT_EQ(t::runStripview("demo --plates 1000 --frames 2 --no-pins --no-pulleys -o " + shellQuote(d / "e.svr")).status, 0);
    const t::Measured e = t::runMeasured("export " + shellQuote(d / "e.svr") + " -o " + shellQuote(d / "e.ply"), 60);
    ASSERT_EQ(e.result.status, 0) << e.result.err;
    const double perVertex = double(e.maxRssKb - base) * 1024.0 / (1000.0 * 1848);  // the default tessellation
    std::printf("export: %.0f B per drawn vertex (triangles with them)\n", perVertex);
    EXPECT_LT(perVertex, 44 + 2 * 12 + 4);  // about two triangles a vertex

    ASSERT_EQ(t::runStripview("demo --plates 10000 --frames 20 --no-pins --no-pulleys -o " + shellQuote(d / "d.csv")).status,
              0);
    const double textBytes = double(std::filesystem::file_size(d / "d.csv"));
    const t::Measured c = t::runMeasured("info " + shellQuote(d / "d.csv"), 60);
    ASSERT_EQ(c.result.status, 0) << c.result.err;
    const double perState = (double(c.maxRssKb - base) * 1024.0 - textBytes) / (10000.0 * 20);
    std::printf("info of a .csv: the text + %.0f B per plate and frame\n", perState);
    EXPECT_LT(perState, 250);
}

// The picture commands' rows: render of the demo chain (the row's 280 MB), view as render
// plus its target, video as render plus a frame and the encoder's lookahead, gallery as the
// render of a scene, and export --all-frames one frame at a time: its peak does not grow
// with the frames (4 or 16), and stays near one frame's export (the allocator's reuse of the
// freed meshes is not perfect).
TEST(LimitsMemoryCli, PicturesCostWhatTheDocSays) {
    SKIP_UNDER_SANITIZERS();
    TempDir d;
    const auto peakMb = [](const std::string& args) {
        const t::Measured m = t::runMeasured(args, 120);
        EXPECT_EQ(m.result.status, 0) << args << ": " << m.result.err;
        std::printf("%s: %ld MB\n", args.substr(0, args.find(" -o")).c_str(), m.maxRssKb >> 10);
        return double(m.maxRssKb) / 1024;
    };
    const double render = peakMb("render -o " + shellQuote(d / "a.png"));
    EXPECT_LT(render, 280);
    EXPECT_LT(peakMb("view --backend headless --frames 3"), render + 80);  // the 1280 x 720 target
    EXPECT_LT(peakMb("video -o " + shellQuote(d / "v.mp4") + " --to 0.1"), render + 160);  // libx264 at 720p
    EXPECT_LT(peakMb("gallery -o " + shellQuote(d / "g")), 200);

    for (int frames : {4, 16})
        ASSERT_EQ(t::runStripview("demo -o " + shellQuote(d / ("x" + std::to_string(frames) + ".svr")) +
                                  " --links 100 --frames " + std::to_string(frames))
                      .status,
                  0);
    const auto exportOf = [&](int frames, const std::string& out) {
        return "export " + shellQuote(d / ("x" + std::to_string(frames) + ".svr")) +
               " --zoom 100 --tessellation coarse -o " + shellQuote(d / out);
    };
    const double one = peakMb(exportOf(4, "one.vtp"));
    const double four = peakMb(exportOf(4, "four.pvd") + " --all-frames");
    const double sixteen = peakMb(exportOf(16, "sixteen.pvd") + " --all-frames");
    EXPECT_LT(sixteen, four + 8) << "the frames of an --all-frames export are not one at a time";
    EXPECT_LT(four, one * 1.5);
}

// bench holds each plate count's chain (the static config: its vertex buffers in llvmpipe):
// the row's 4.6 GB at 200 000 plates is about 23 KB a plate, the slope measured here.
TEST(LimitsMemoryCli, BenchCostsWhatTheDocSaysPerPlate) {
    SKIP_UNDER_SANITIZERS();
    // The least of three runs: alone each gives 22 KB a plate to the kilobyte, but beside
    // other tests llvmpipe's rasterizer threads peak higher now and then (16 to 28.6 KB seen;
    // 28.6 beside this stop's heavier GL tests, 22.3 alone right after): 30 still catches a
    // chain that costs half as much again.
    const auto peakKb = [](int plates) {
        double least = 1e300;
        for (int run = 0; run < 3; ++run) {
            const t::Measured m = t::runMeasured("bench --plates " + std::to_string(plates) +
                                                     " --frames 1 --warmup 0 --min-frames 1 --configs static"
                                                     " --tessellation coarse --budget 0",
                                                 120);
            EXPECT_EQ(m.result.status, 0) << m.result.err;
            least = std::min(least, double(m.maxRssKb));
        }
        return least;
    };
    const double perPlateKb = (peakKb(8000) - peakKb(2000)) / 6000;
    std::printf("bench: %.1f KB a plate\n", perPlateKb);
    EXPECT_LT(perPlateKb, 30);
    EXPECT_GT(perPlateKb, 10);  // the figure is what the chain costs, not noise
}

#undef SKIP_UNDER_SANITIZERS

}  // namespace limits_memory
