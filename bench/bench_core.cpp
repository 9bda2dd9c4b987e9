// CPU path micro-benchmarks (Google Benchmark): deformed vertices per second of the core,
// float and double, single thread. Run: build/bench/stripview_bench_core
#include <benchmark/benchmark.h>

#include <vector>

#include "core/strip.hpp"
#include "../tests/support/random_states.hpp"

using namespace stripview;

namespace {

template <class T>
void deformVertices(benchmark::State& st, DeformOptions o) {
    stripview::test::StateGenerator g(42);
    const double l = 1.0;
    const StripFrame<double> fd = prepareStrip(g.state(l), l, 100.0);
    StripFrame<T> f;
    if constexpr (std::is_same_v<T, float>) f = toFloat(fd); else f = fd;
    std::vector<glm::vec<3, T>> pts, nrm;
    for (int i = 0; i < 4096; ++i) {
        pts.emplace_back(g.point(l));
        nrm.emplace_back(g.unitVector());
    }
    for (auto _ : st) {
        for (size_t i = 0; i < pts.size(); ++i) {
            DeformedVertex<T> v = deformVertex(f, T(l), pts[i], nrm[i], o);
            benchmark::DoNotOptimize(v);
        }
    }
    st.SetItemsProcessed(int64_t(st.iterations()) * int64_t(pts.size()));
    st.counters["vertices/s"] = benchmark::Counter(double(st.iterations()) * pts.size(), benchmark::Counter::kIsRate);
}

const DeformOptions kExact{KinematicsMode::Exact, true, NormalMode::Exact};
const DeformOptions kRotated{KinematicsMode::Exact, true, NormalMode::Rotated};

}  // namespace

void floatExact(benchmark::State& st) { deformVertices<float>(st, kExact); }
void doubleExact(benchmark::State& st) { deformVertices<double>(st, kExact); }
void floatRotated(benchmark::State& st) { deformVertices<float>(st, kRotated); }
void doubleRotated(benchmark::State& st) { deformVertices<double>(st, kRotated); }
BENCHMARK(floatExact);
BENCHMARK(doubleExact);
BENCHMARK(floatRotated);
BENCHMARK(doubleRotated);

BENCHMARK_MAIN();
