// States between frames: exact at frame times, linear between, clamped outside, a chord
// that keeps its strain while the plate turns, and each frame read once in playback.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "chain/interpolate.hpp"
#include "chain/memory_source.hpp"

using namespace stripview;

namespace {

// Counts readFrame calls, to see the cache at work.
struct Counting : FrameSource {
    MemorySource inner;
    std::vector<size_t> reads;
    explicit Counting(MemorySource m) : inner(std::move(m)), reads(inner.info().frameCount()) {}
    const ChainInfo& info() const override { return inner.info(); }
    void readPlates(size_t k, size_t, std::vector<StripState>& out) override {
        ++reads.at(k);
        inner.readFrame(k, out);
    }
};

StripState randomPlateState(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    StripState s;
    const glm::dvec3 M(0.1 * u(rng), 0.1 * u(rng), 0.01 * u(rng));
    const double a = M_PI * u(rng);
    const glm::dvec3 half = 0.5 * 0.0087 * (1 + 1e-4 * u(rng)) * glm::dvec3(std::cos(a), std::sin(a), 0);
    s.A = M - half;
    s.B = M + half;
    s.phi0 = u(rng);
    s.phi1 = s.phi0 + 1e-4 * u(rng);
    s.du0 = 1e-4 * u(rng);
    s.du1 = 1e-4 * u(rng);
    s.f0 = 100 * u(rng);
    s.g0 = u(rng);
    s.f1 = 100 * u(rng);
    s.g1 = u(rng);
    return s;
}

MemorySource chain(size_t plates, const std::vector<double>& times, uint64_t seed) {
    ChainInfo info;
    info.types = {PlateType{}};
    info.plateType.assign(plates, 0);
    info.frameTimes = times;
    std::mt19937_64 rng(seed);
    std::vector<StripState> states;
    for (size_t i = 0; i < plates * times.size(); ++i) states.push_back(randomPlateState(rng));
    return MemorySource(info, states);
}

bool sameBits(const StripState& a, const StripState& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double length(const StripState& s) { return glm::length(s.B - s.A); }

}  // namespace

TEST(Lerp, EndpointsAreExactAndTheMidpointIsTheAverage) {
    std::mt19937_64 rng(1);
    for (int i = 0; i < 200; ++i) {
        const StripState a = randomPlateState(rng), b = randomPlateState(rng);
        EXPECT_TRUE(sameBits(lerp(a, b, 0), a));
        EXPECT_TRUE(sameBits(lerp(a, b, 1), b));
        const StripState m = lerp(a, b, 0.5);
        const double tol = 1e-15;
        EXPECT_NEAR(m.du0, (a.du0 + b.du0) / 2, tol);
        EXPECT_NEAR(m.du1, (a.du1 + b.du1) / 2, tol);
        EXPECT_NEAR(m.f0, (a.f0 + b.f0) / 2, 1e-12);
        EXPECT_NEAR(m.g1, (a.g1 + b.g1) / 2, tol);
        EXPECT_NEAR(m.phi0, (a.phi0 + b.phi0) / 2, tol);  // |phi| < 1: no 2 pi shift
        EXPECT_NEAR(m.phi1 - m.phi0, ((a.phi1 - a.phi0) + (b.phi1 - b.phi0)) / 2, 1e-15);
        const glm::dvec3 M = (m.A + m.B) * 0.5, Ma = (a.A + a.B) * 0.5, Mb = (b.A + b.B) * 0.5;
        EXPECT_LT(glm::length(M - (Ma + Mb) * 0.5), 1e-16);
    }
}

TEST(Lerp, ATurningChordKeepsTheBlendOfTheStrains) {
    // A plate on a pulley turning 0.02 rad between frames, strains 1e-4 and 2e-4.
    const double l = 0.0087;
    auto plate = [&](double angle, double strain) {
        const glm::dvec3 c(0.05 * std::sin(angle), 0.05 * (1 - std::cos(angle)), 0);
        const glm::dvec3 tau(std::cos(angle), std::sin(angle), 0);
        StripState s;
        s.A = c - 0.5 * l * (1 + strain) * tau;
        s.B = c + 0.5 * l * (1 + strain) * tau;
        return s;
    };
    const StripState a = plate(0.3, 1e-4), b = plate(0.32, 2e-4);
    for (double t : {0.25, 0.5, 0.75}) {
        const StripState m = lerp(a, b, t);
        const double strain = length(m) / l - 1;
        EXPECT_NEAR(strain, 1e-4 + t * 1e-4, 1e-12) << t;
        // A and B on their own would have lost theta^2/8 = 5e-5 at the midpoint.
        const glm::dvec3 A = (1 - t) * a.A + t * b.A, B = (1 - t) * a.B + t * b.B;
        if (t == 0.5) {
            EXPECT_NEAR(glm::length(B - A) / l - 1, 1.5e-4 - 0.02 * 0.02 / 8 * (1 + 1.5e-4), 1e-8);
        }
    }
}

TEST(Lerp, WrappedTwistAnglesDoNotSpin) {
    StripState a = restState(0.0087), b = a;
    a.phi0 = M_PI - 0.01;
    a.phi1 = M_PI - 0.0099;
    b.phi0 = -M_PI + 0.01;  // the simulation wrapped the angle: 0.02 rad further
    b.phi1 = -M_PI + 0.0101;
    const StripState m = lerp(a, b, 0.5);
    EXPECT_NEAR(m.phi0, M_PI, 1e-12);
    EXPECT_NEAR(m.phi1 - m.phi0, 1e-4, 1e-12);
}

TEST(Lerp, DegenerateChordsAndNonFiniteStates) {
    StripState a = restState(1), b = restState(1);
    b.A = b.B = glm::dvec3(2, 0, 0);  // L = 0: A and B on their own
    const StripState m = lerp(a, b, 0.5);
    EXPECT_EQ(m.A, glm::dvec3(0.75, 0, 0));
    EXPECT_EQ(m.B, glm::dvec3(1.25, 0, 0));
    b = restState(1);
    std::swap(b.A, b.B);  // a half turn: no direction in between
    EXPECT_EQ(lerp(a, b, 0.5).A, glm::dvec3(0, 0, 0));
    b = restState(1);
    b.phi1 = std::nan("");
    EXPECT_TRUE(std::isnan(lerp(a, b, 0.5).phi1));
    EXPECT_TRUE(sameBits(lerp(a, b, 0), a)) << "a NaN in b does not reach t = 0";
}

TEST(StatesAtTime, ExactAtFrameTimesLinearBetweenClampedOutside) {
    MemorySource src = chain(20, {0.0, 0.1, 0.25, 0.3}, 2);
    std::vector<StripState> out;
    FrameCache cache;
    for (size_t k = 0; k < 4; ++k) {
        statesAtTime(src, src.info().frameTimes[k], out, cache);
        ASSERT_EQ(out.size(), 20u);
        for (size_t i = 0; i < 20; ++i) EXPECT_TRUE(sameBits(out[i], src.frame(k)[i])) << k << " " << i;
    }
    statesAtTime(src, 0.175, out, cache);
    for (size_t i = 0; i < 20; ++i) {
        const StripState e = lerp(src.frame(1)[i], src.frame(2)[i], 0.5);
        EXPECT_NEAR(out[i].f0, e.f0, 1e-12);
        EXPECT_NEAR(out[i].f0, (src.frame(1)[i].f0 + src.frame(2)[i].f0) / 2, 1e-12);
        EXPECT_LT(glm::length(out[i].A - e.A), 1e-15);
    }
    statesAtTime(src, 0.28, out);  // no cache
    for (size_t i = 0; i < 20; ++i) {
        const StripState e = lerp(src.frame(2)[i], src.frame(3)[i], 0.6);
        EXPECT_NEAR(out[i].du0, e.du0, 1e-15);
        EXPECT_NEAR(out[i].du0, 0.4 * src.frame(2)[i].du0 + 0.6 * src.frame(3)[i].du0, 1e-15);
    }
    for (double t : {-5.0, -HUGE_VAL}) {
        statesAtTime(src, t, out, cache);
        EXPECT_TRUE(sameBits(out[7], src.frame(0)[7]));
    }
    for (double t : {0.31, 1e9, HUGE_VAL}) {
        statesAtTime(src, t, out, cache);
        EXPECT_TRUE(sameBits(out[7], src.frame(3)[7]));
    }
    EXPECT_THROW(statesAtTime(src, std::nan(""), out, cache), std::invalid_argument);
}

TEST(StatesAtTime, PlaybackReadsEachFrameOnce) {
    std::vector<double> times;
    for (int k = 0; k < 40; ++k) times.push_back(0.01 * k);
    Counting src(chain(5, times, 3));
    FrameCache cache;
    std::vector<StripState> out;
    for (double t = -0.05; t < 0.45; t += 0.0013) statesAtTime(src, t, out, cache);
    for (size_t k = 0; k < 40; ++k) EXPECT_EQ(src.reads[k], 1u) << k;
    EXPECT_EQ(cache.reads, 40u);
    // Scrubbing back and forth inside one interval reads nothing more.
    for (double t : {0.205, 0.201, 0.209, 0.2001, 0.2099}) statesAtTime(src, t, out, cache);
    EXPECT_EQ(src.reads[20], 2u);
    EXPECT_EQ(src.reads[21], 2u);
    const size_t before = cache.reads;
    for (double t : {0.205, 0.201, 0.209}) statesAtTime(src, t, out, cache);
    EXPECT_EQ(cache.reads, before);

    // Another source resets the cache instead of answering from the old one.
    MemorySource other = chain(5, times, 4);
    statesAtTime(other, 0.205, out, cache);
    EXPECT_TRUE(sameBits(out[0], lerp(other.frame(20)[0], other.frame(21)[0], (0.205 - times[20]) / (times[21] - times[20]))));
}

TEST(StatesAtTime, AFailedReadLeavesNoStaleFrame) {
    struct Flaky : FrameSource {
        MemorySource inner = chain(3, {0, 1, 2}, 5);
        bool fail = true;
        const ChainInfo& info() const override { return inner.info(); }
        void readPlates(size_t k, size_t, std::vector<StripState>& out) override {
            if (fail && k == 1) throw std::runtime_error("read error");
            inner.readFrame(k, out);
        }
    } src;
    FrameCache cache;
    std::vector<StripState> out;
    EXPECT_THROW(statesAtTime(src, 0.5, out, cache), std::runtime_error);
    src.fail = false;
    statesAtTime(src, 1.0, out, cache);
    EXPECT_TRUE(sameBits(out[2], src.inner.frame(1)[2]));
}
