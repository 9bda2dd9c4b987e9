// Envelopes against a brute-force pass over the frames; the pass's window and cancellation;
// the worst plate; and FrameSource::readPlateStates (a results file reads only those plates'
// bytes, and they equal the whole frame's).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "analysis/envelope.hpp"
#include "chain/demo_chain.hpp"
#include "chain/quantity_spec.hpp"
#include "chain/results_file.hpp"
#include "support/temp_dir.hpp"
#include "support/small_demo.hpp"

using namespace stripview;

namespace {

DemoParams envelopeDemo() { return test::smallDemo(24, false); }

struct Brute {
    std::vector<double> max, min;
    std::vector<uint32_t> maxFrame, minFrame;
    double lo = INFINITY, hi = -INFINITY;
};

Brute bruteForce(FrameSource& src, const QuantitySpec& q, const std::vector<size_t>& frames) {
    const ChainInfo& info = src.info();
    Brute b;
    b.max.assign(info.plateCount(), -INFINITY);
    b.min.assign(info.plateCount(), INFINITY);
    b.maxFrame.assign(info.plateCount(), 0);
    b.minFrame.assign(info.plateCount(), 0);
    std::vector<StripState> s;
    for (size_t k : frames) {
        src.readFrame(k, s, q.field);
        for (size_t i = 0; i < s.size(); ++i) {
            const HermiteValues h = plateHermite(info, i, s[i], q);
            const double v = plateValue(h);
            if (v > b.max[i]) b.max[i] = v, b.maxFrame[i] = uint32_t(k);
            if (v < b.min[i]) b.min[i] = v, b.minFrame[i] = uint32_t(k);
            double lo, hi;
            hermiteRange(h, lo, hi);
            b.lo = std::min(b.lo, lo), b.hi = std::max(b.hi, hi);
        }
    }
    return b;
}

void expectEqual(const EnvelopeResult& e, const Brute& b) {
    ASSERT_EQ(e.max.size(), b.max.size());
    for (size_t i = 0; i < b.max.size(); ++i) {
        EXPECT_EQ(e.max[i], b.max[i]) << "plate " << i;
        EXPECT_EQ(e.min[i], b.min[i]) << "plate " << i;
        EXPECT_EQ(e.maxFrame[i], b.maxFrame[i]) << "plate " << i;
        EXPECT_EQ(e.minFrame[i], b.minFrame[i]) << "plate " << i;
        EXPECT_EQ(e.value(i, Envelope::Range), b.max[i] - b.min[i]);
    }
    EXPECT_EQ(e.globalMin, b.lo);
    EXPECT_EQ(e.globalMax, b.hi);
}

std::vector<size_t> allFrames(const ChainInfo& info) {
    std::vector<size_t> f(info.frameCount());
    for (size_t k = 0; k < f.size(); ++k) f[k] = k;
    return f;
}

}  // namespace

TEST(Envelope, EqualsABruteForceMaxOverFrames) {
    DemoChain demo(envelopeDemo());
    const ChainInfo& info = demo.info();
    const std::vector<QuantitySpec> q = {parseQuantitySpec(info, "strain"), parseQuantitySpec(info, "curvature"),
                                         parseQuantitySpec(info, "field:stress_minus_z"), parseQuantitySpec(info, "twist")};
    const std::vector<EnvelopeResult> e = computeEnvelopes(demo, q);
    ASSERT_EQ(e.size(), q.size());
    for (size_t j = 0; j < q.size(); ++j) {
        SCOPED_TRACE(quantitySpecName(info, q[j]));
        EXPECT_TRUE(e[j].complete);
        EXPECT_EQ(e[j].frames, info.frameCount());
        expectEqual(e[j], bruteForce(demo, q[j], allFrames(info)));
    }
    // The worst plate: the largest |value| of any plate in any frame.
    const Brute b = bruteForce(demo, q[2], allFrames(info));
    double worst = 0;
    for (size_t i = 0; i < b.max.size(); ++i) worst = std::max({worst, std::abs(b.max[i]), std::abs(b.min[i])});
    const WorstPlate w = worstPlate(e[2], info);
    ASSERT_TRUE(w.found);
    EXPECT_EQ(std::abs(w.value), worst);
    std::vector<StripState> s;
    demo.readFrame(w.frame, s, q[2].field);
    EXPECT_EQ(plateQuantity(info, w.plate, s[w.plate], q[2]), w.value);
    EXPECT_EQ(w.time, info.frameTimes[w.frame]);
}

TEST(Envelope, ColouringByAnEnvelopeIsOneColourPerPlate) {
    DemoChain demo(envelopeDemo());
    const ChainInfo& info = demo.info();
    const QuantitySpec q = parseQuantitySpec(info, "field:stress");
    const EnvelopeResult e = computeEnvelope(demo, q);
    std::vector<StripState> s;
    demo.readFrame(3, s, 0);
    const std::vector<StripState> before = s;
    applyEnvelope(s, e, Envelope::Range);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < s.size(); ++i) {
        const double r = e.max[i] - e.min[i];
        EXPECT_EQ(s[i].f0, r);
        EXPECT_EQ(s[i].f1, r);
        EXPECT_EQ(s[i].g0, 0);
        EXPECT_EQ(s[i].g1, 0);
        EXPECT_EQ(s[i].A, before[i].A);  // the kinematics untouched
        lo = std::min(lo, r), hi = std::max(hi, r);
    }
    double a = 0, b = 0;
    ASSERT_TRUE(envelopeRange(e, Envelope::Range, a, b));
    EXPECT_EQ(a, lo);
    EXPECT_EQ(b, hi);
    EXPECT_GT(b, a);
}

TEST(Envelope, TimeWindowAndCancellation) {
    DemoChain demo(envelopeDemo());
    const ChainInfo& info = demo.info();
    const QuantitySpec strain = parseQuantitySpec(info, "strain");
    const TimeWindow window{info.frameTimes[5], info.frameTimes[11]};
    const std::vector<size_t> frames = framesInWindow(info, window);
    ASSERT_EQ(frames, (std::vector<size_t>{5, 6, 7, 8, 9, 10, 11}));
    const EnvelopeResult e = computeEnvelope(demo, strain, window);
    EXPECT_EQ(e.frames, 7u);
    expectEqual(e, bruteForce(demo, strain, frames));

    size_t calls = 0;
    const EnvelopeResult stopped = computeEnvelope(demo, strain, {}, [&](size_t done, size_t total) {
        EXPECT_EQ(done, ++calls);
        EXPECT_EQ(total, info.frameCount());
        return done < 3;
    });
    EXPECT_FALSE(stopped.complete);
    EXPECT_EQ(calls, 3u);
    EXPECT_EQ(stopped.frames, 3u);
    expectEqual(stopped, bruteForce(demo, strain, {0, 1, 2}));
}

TEST(Envelope, NonDrawablePlatesAreLeftOut) {
    DemoChain demo(envelopeDemo());
    ChainInfo info = platesOnly(demo.info());
    info.frameTimes.resize(2);
    std::vector<std::vector<StripState>> frames(2);
    demo.readFrame(0, frames[0]);
    demo.readFrame(1, frames[1]);
    frames[1][3].phi1 = NAN;  // plate 3 diverged in frame 1
    for (auto& s : frames[0]) s.du0 = 0;
    EnvelopePass pass(info, {parseQuantitySpec(info, "twist")});
    pass.add(0, 0, frames[0]);
    pass.add(1, 0, frames[1]);
    const EnvelopeResult e = pass.results().front();
    EXPECT_EQ(e.max[3], frames[0][3].phi1 - frames[0][3].phi0);
    EXPECT_EQ(e.maxFrame[3], 0u);
    EXPECT_TRUE(std::isfinite(e.globalMax));
}

namespace {

// A results file in memory, opened through a ReadAt that counts the bytes asked for.
struct CountedFile {
    std::string bytes;
    uint64_t read = 0;
    std::unique_ptr<ResultsFile> file;
    explicit CountedFile(const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        bytes = ss.str();
        file = ResultsFile::open(
            [this](uint64_t offset, void* dst, size_t n) {
                read += n;
                if (offset >= bytes.size()) return size_t(0);
                const size_t m = std::min<size_t>(n, bytes.size() - offset);
                std::memcpy(dst, bytes.data() + offset, m);
                return m;
            },
            bytes.size(), path);
    }
};

void expectSameStates(const StripState& a, const StripState& b) {
    EXPECT_EQ(a.A, b.A);
    EXPECT_EQ(a.B, b.B);
    EXPECT_EQ(a.phi0, b.phi0);
    EXPECT_EQ(a.phi1, b.phi1);
    EXPECT_EQ(a.du0, b.du0);
    EXPECT_EQ(a.du1, b.du1);
    EXPECT_EQ(a.f0, b.f0);
    EXPECT_EQ(a.g0, b.g0);
    EXPECT_EQ(a.f1, b.f1);
    EXPECT_EQ(a.g1, b.g1);
}

void checkSelectedReads(const std::string& path) {
    CountedFile f(path);
    const ChainInfo& info = f.file->info();
    const std::vector<size_t> plates = {info.plateCount() - 1, 0, 3};
    std::vector<StripState> all, some;
    for (size_t c = 0; c < info.fieldCount(); ++c)
        for (size_t k : {size_t(0), info.frameCount() - 1}) {
            f.file->readFrame(k, all, c);
            f.read = 0;
            f.file->readPlateStates(k, plates, some, c);
            EXPECT_EQ(f.read, 68u * plates.size()) << "only the plates' records";
            ASSERT_EQ(some.size(), plates.size());
            for (size_t j = 0; j < plates.size(); ++j) expectSameStates(some[j], all[plates[j]]);
            expectSameStates(f.file->readPlate(k, 3, c), all[3]);
        }
    EXPECT_THROW(f.file->readPlate(0, info.plateCount(), 0), std::out_of_range);
    EXPECT_THROW(f.file->readPlate(info.frameCount(), 0, 0), std::out_of_range);
    EXPECT_THROW(f.file->readPlate(0, 0, info.fieldCount()), std::out_of_range);
}

}  // namespace

TEST(ReadPlateStates, ResultsFileReadsOnlyThosePlates) {
    test::TempDir d;
    DemoParams p = envelopeDemo();
    p.frames = 4;
    DemoChain demo(p);
    writeResults(d / "demo.svr", demo);
    checkSelectedReads(d / "demo.svr");                        // version 2, three fields
    checkSelectedReads(STRIPVIEW_TEST_DATA "/v1-demo.svr");    // version 1
}

TEST(ReadPlateStates, DefaultReadsTheWholeFrame) {
    DemoChain demo(envelopeDemo());
    std::vector<StripState> all, some;
    demo.readFrame(5, all, 2);
    demo.readPlateStates(5, {9, 1}, some, 2);
    ASSERT_EQ(some.size(), 2u);
    expectSameStates(some[0], all[9]);
    expectSameStates(some[1], all[1]);
    EXPECT_THROW(demo.readPlate(5, all.size(), 0), std::out_of_range);
}
