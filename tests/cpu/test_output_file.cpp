// The one write path, the one input-opening path and the text helpers of src/io (issue 16).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#ifndef __EMSCRIPTEN__
#include <sys/sysmacros.h>
#endif
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "chain/csv_results.hpp"
#include "chain/results_file.hpp"
#include "io/input_file.hpp"
#include "io/interrupt.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "support/temp_dir.hpp"

using namespace stripview;
namespace fs = std::filesystem;

namespace {

// A fresh folder per test (support/temp_dir.hpp), with a count of what is in it.
struct Dir : test::TempDir {
    size_t entries() const { return names().size(); }
};

std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A disk that fills after `room` bytes.
size_t gRoom = 0;
long fullDisk(int fd, const void* data, size_t n) {
    if (gRoom == 0) {
        errno = ENOSPC;
        return -1;
    }
    const size_t k = std::min(n, gRoom);
    gRoom -= k;
    return long(::write(fd, data, k));
}

struct FakeWrite {
    explicit FakeWrite(size_t room) {
        gRoom = room;
        setWriteCallForTesting(fullDisk);
    }
    ~FakeWrite() { setWriteCallForTesting(nullptr); }
};

std::string outputErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(OutputFile, CommitReplacesTheFileWhole) {
    Dir d;
    const std::string path = d / "out.bin";
    std::ofstream(path) << "old";
    OutputFile f = OutputFile::create(path);
    EXPECT_NE(f.temporaryPath().find("/.out.bin."), std::string::npos) << f.temporaryPath();
    EXPECT_EQ(registeredTemporaryCount(), 1u);
    f.write(std::string("new bytes"));
    EXPECT_EQ(slurp(path), "old");  // nothing under the name until commit
    f.commit();
    EXPECT_EQ(slurp(path), "new bytes");
    EXPECT_EQ(d.entries(), 1u);
    EXPECT_EQ(registeredTemporaryCount(), 0u);
}

TEST(OutputFile, AFullDiskThrowsNamingTheFileAndLeavesNothing) {
    Dir d;
    const std::string path = d / "x.png";
    std::ofstream(path) << "old";
    {
        FakeWrite full(10);
        const std::string e = outputErrorOf([&] { writeFileAtomically(path, std::vector<uint8_t>(100000, 7)); });
        EXPECT_EQ(e, path + ": cannot write: " + std::strerror(ENOSPC));
    }
    EXPECT_EQ(slurp(path), "old");
    EXPECT_EQ(d.entries(), 1u);
    EXPECT_EQ(registeredTemporaryCount(), 0u);
    // The same through writeAtomically, the writers' path, when the producer throws.
    EXPECT_EQ(outputErrorOf([&] {
                  writeAtomically(d / "y.svr", [](const PutBytes& put) {
                      put("part");
                      throw std::runtime_error("producer failed");
                  });
              }),
              "producer failed");
    EXPECT_EQ(d.entries(), 1u);
}

TEST(OutputFile, EachRunHasItsOwnTemporary) {
    Dir d;
    OutputFile a = OutputFile::create(d / "same"), b = OutputFile::create(d / "same");
    EXPECT_NE(a.temporaryPath(), b.temporaryPath());
    a.write(std::string("aaaa"));
    b.write(std::string("bb"));
    a.commit();
    b.commit();
    EXPECT_EQ(slurp(d / "same"), "bb");
    EXPECT_EQ(d.entries(), 1u);
}

#ifndef __EMSCRIPTEN__
TEST(OutputFile, NonRegularOutputsAreRefused) {
    Dir d;
    fs::create_directory(d / "sub");
    EXPECT_NE(outputErrorOf([&] { OutputFile::create(d / "sub"); }).find("sub: is a directory"), std::string::npos);
    // A private null device (never the system's: a regression would replace it with a file).
    if (::mknod((d / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
        EXPECT_NE(outputErrorOf([&] { OutputFile::create(d / "null"); }).find("null: is a character device"),
                  std::string::npos);
    }
    ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0644), 0);
    EXPECT_NE(outputErrorOf([&] { OutputFile::create(d / "fifo"); }).find("is a FIFO"), std::string::npos);
    EXPECT_NE(outputErrorOf([&] { OutputFile::create("-"); }).find("standard output"), std::string::npos);
    EXPECT_NE(outputErrorOf([&] { OutputFile::create(d / "missing/x"); }).find("No such file or directory"),
              std::string::npos);
    EXPECT_EQ(outputErrorOf([&] { checkOutputName("-", OutputOptions{true}); }), "");
}

TEST(InputFile, RefusesWhatIsNotARegularFileWithoutBlocking) {
    Dir d;
    ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0644), 0);
    // No writer: a blocking open would never return.
    EXPECT_EQ(outputErrorOf([&] { InputFile::open(d / "fifo"); }), d / "fifo" + ": is a FIFO, not a regular file");
    EXPECT_EQ(outputErrorOf([&] { readTextFile("/dev/zero", 100); }), "/dev/zero: is a character device, not a regular file");
    EXPECT_EQ(outputErrorOf([&] { InputFile::open(d.path); }), d.path + ": is a directory, not a regular file");
    EXPECT_NE(outputErrorOf([&] { readCsvResults(d / "fifo"); }).find("is a FIFO"), std::string::npos);
    EXPECT_NE(outputErrorOf([&] { ResultsFile::open(d / "fifo"); }).find("is a FIFO"), std::string::npos);
}
#endif

TEST(InputFile, TextInputsAreBounded) {
    Dir d;
    std::ofstream(d / "t.txt") << std::string(101, 'x');
    EXPECT_EQ(readTextFile(d / "t.txt", 101).size(), 101u);
    EXPECT_NE(outputErrorOf([&] { readTextFile(d / "t.txt", 100); }).find("101 bytes, more than the 100 bytes"),
              std::string::npos);
}

TEST(Text, PrintableEscapesWhatATerminalWouldAct) {
    EXPECT_EQ(printable("plain name"), "plain name");
    EXPECT_EQ(printable(std::string("a\x1b[2Jb\0c", 8)), "a\\x1B[2Jb\\x00c");
    EXPECT_EQ(printable("caf\xc3\xa9"), "caf\xc3\xa9");        // valid UTF-8 stays
    EXPECT_EQ(printable("\xff\xc3"), "\\xFF\\xC3");           // invalid bytes do not
    EXPECT_EQ(printable("\xc2\x9b"), "\\xC2\\x9B");           // C1 CSI, as UTF-8
    EXPECT_EQ(printable("back\\slash"), "back\\\\slash");
    EXPECT_EQ(printable(std::string(300, 'a'), 10), std::string(10, 'a') + "...");
}

TEST(Text, Utf8Validation) {
    EXPECT_TRUE(isValidUtf8(""));
    EXPECT_TRUE(isValidUtf8("\xe2\x82\xac \xf0\x9f\x98\x80"));
    for (const char* bad : {"\xff", "\xc0\x80", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"})
        EXPECT_FALSE(isValidUtf8(bad)) << printable(bad);
}

TEST(Text, ClosestNameIsOnlyAPlausibleTypo) {
    EXPECT_EQ(closestName("zooom", {"zoom", "mode", "points"}), "zoom");
    EXPECT_EQ(closestName("segmnts", {"kind", "segments", "l"}), "segments");
    EXPECT_EQ(closestName("xyzzy", {"zoom", "mode"}), "");
}

TEST(Interrupt, RegistrationsAreCountedAndReleased) {
    const size_t before = registeredTemporaryCount();
    {
        std::vector<RegisteredTemporary> many;
        for (int i = 0; i < 300; ++i) many.emplace_back("/nonexistent/" + std::to_string(i));  // past one chunk
        EXPECT_EQ(registeredTemporaryCount(), before + 300);
    }
    EXPECT_EQ(registeredTemporaryCount(), before);
}

TEST(CsvResults, ManyPlateTypeLinesAreReadInLinearTime) {
    // 4 000 type lines took 23 s when each line re-checked every type before it.
    std::string csv;
    for (int i = 0; i < 20000; ++i) csv += "# plate_type,t" + std::to_string(i) + ",0.0087,0.0137,0.006,0.0014,0.0104,0.003\n";
    csv += "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1\n0,0,0,0,0,0,0.0087,0,0,0,0,0,0\n";
    const auto start = std::chrono::steady_clock::now();
    const auto source = parseCsvResults(csv, "types.csv");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(source->info().types.size(), 20000u);
    EXPECT_LT(s, 20.0) << "a generous bound: linear is well under a second";
}

TEST(ResultsFile, AbsurdValuesAreReportedLikeNaN) {
    StripState s;
    s.A = {-0.5, 0, 0};
    s.B = {0.5, 0, 0};
    EXPECT_TRUE(isDrawable(s));
    std::vector<StripState> states(5, s);
    states[1].A.y = 1e308;
    states[2].phi1 = std::numeric_limits<double>::infinity();
    states[3].f0 = 1e31;
    EXPECT_FALSE(isDrawable(states[1]));
    const std::vector<PlateIssue> issues = findInvalidPlates(states);
    ASSERT_EQ(issues.size(), 3u);
    EXPECT_EQ(describeIssue("c.svr", 4, issues[0]), "c.svr: frame 4, plate 1: A.y is 1e+308, beyond the bound of 1e+06");
    EXPECT_EQ(describeIssue("c.svr", 4, issues[1]), "c.svr: frame 4, plate 2: phi1 is Inf");
    EXPECT_EQ(summarizeIssues("c.svr", 4, issues, 2),
              "c.svr: frame 4, plate 1: A.y is 1e+308, beyond the bound of 1e+06; plate 2: phi1 and 1 more plates");
}
