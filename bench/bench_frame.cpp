// The CPU side of one frame of the demo chain at 1000 plates (100 links x 10), Google
// Benchmark, single thread: what `stripview bench` times as "interp" and "pack", taken apart.
//   interpolate   statesAtTime on a MemorySource recording of the demo (60 frames/s), the
//                 time advancing 1/144 s per iteration, as in `stripview bench`
//   prepareStrip  zoom (K = 100) + chord frame of every plate, double
//   zoomPack      prepareStrip + packStrip: the uniform rows of every plate (the GPU path)
//   cpuDeform     the CPU path for one plate mesh: prepareStrip, toFloat, deformVertex of every
//                 vertex into the 10-float rows the renderer uploads (coarse/default/fine)
// Run: build/bench/stripview_bench_frame
#include <benchmark/benchmark.h>

#include <cmath>
#include <iterator>
#include <memory>
#include <vector>

#include "chain/demo_chain.hpp"
#include "chain/interpolate.hpp"
#include "chain/memory_source.hpp"
#include "chain/plate_mesh.hpp"
#include "core/strip.hpp"
#include "render/packing.hpp"

using namespace stripview;

namespace {

constexpr double kZoom = 100, kStep = 1.0 / 144;
constexpr int kRecordedFrames = 30;

// Built once: the recording and the first frame's states.
struct Demo {
    std::unique_ptr<MemorySource> source;
    std::vector<StripState> states;
    std::vector<double> l;  // per plate: its type's pitch
    double duration = 0;

    Demo() {
        DemoParams p;
        p.plates = 1000;
        p.frames = kRecordedFrames;
        p.duration = kRecordedFrames / 60.0;
        DemoChain chain(p);
        std::vector<StripState> all, frame;
        for (size_t k = 0; k < chain.info().frameCount(); ++k) {
            chain.readFrame(k, frame);
            all.insert(all.end(), frame.begin(), frame.end());
        }
        duration = chain.info().frameTimes.back();
        for (uint32_t t : chain.info().plateType) l.push_back(chain.info().types[t].pitch);
        source = std::make_unique<MemorySource>(platesOnly(chain.info()), std::move(all));
        source->readFrame(0, states);
    }
};

const Demo& demo() {
    static const Demo d;
    return d;
}

void perFrame(benchmark::State& st, size_t plates) {
    st.counters["plates/s"] = benchmark::Counter(double(st.iterations()) * double(plates), benchmark::Counter::kIsRate);
}

void interpolate(benchmark::State& st) {
    const Demo& d = demo();
    FrameCache cache;
    std::vector<StripState> out;
    int k = 0;
    for (auto _ : st) {
        statesAtTime(*d.source, std::fmod(k++ * kStep, d.duration), out, cache);
        benchmark::DoNotOptimize(out.data());
    }
    perFrame(st, d.states.size());
}

void prepare(benchmark::State& st) {
    const Demo& d = demo();
    for (auto _ : st)
        for (size_t i = 0; i < d.states.size(); ++i) {
            StripFrame<double> f = prepareStrip(d.states[i], d.l[i], kZoom);
            benchmark::DoNotOptimize(f);
        }
    perFrame(st, d.states.size());
}

void zoomPack(benchmark::State& st) {
    const Demo& d = demo();
    std::vector<float> packed(d.states.size() * kFloatsPerStrip);
    const glm::dvec3 origin(0.05, 0.02, 0);
    for (auto _ : st) {
        for (size_t i = 0; i < d.states.size(); ++i)
            packStrip(prepareStrip(d.states[i], d.l[i], kZoom), origin, uint32_t(i + 1), &packed[i * kFloatsPerStrip]);
        benchmark::DoNotOptimize(packed.data());
        benchmark::ClobberMemory();
    }
    perFrame(st, d.states.size());
}

void cpuDeform(benchmark::State& st, const char* tessellation) {
    const Demo& d = demo();
    const ChainInfo& info = d.source->info();
    const PlateType& type = info.types[info.plateType[0]];
    const Mesh mesh = makePlateMesh(type, stripview::tessellation(tessellation));
    const DeformOptions o;
    std::vector<float> rows(mesh.vertexCount() * 10);
    const float l = float(type.pitch);
    for (auto _ : st) {
        StripFrame<double> fd = prepareStrip(d.states[0], type.pitch, kZoom);
        fd.M -= glm::dvec3(0.05, 0.02, 0);
        const StripFrame<float> f = toFloat(fd);
        float* out = rows.data();
        for (size_t i = 0; i < mesh.vertexCount(); ++i) {
            const DeformedVertex<float> v = deformVertex(f, l, mesh.positions[i], mesh.normals[i], o);
            const glm::vec2 t = mesh.texcoords[i];
            const float row[10] = {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y,
                                   v.normal.z,   v.field,      1.0f,         t.x,        t.y};
            out = std::copy(std::begin(row), std::end(row), out);
        }
        benchmark::DoNotOptimize(rows.data());
        benchmark::ClobberMemory();
    }
    st.counters["vertices"] = double(mesh.vertexCount());
    st.counters["vertices/s"] =
        benchmark::Counter(double(st.iterations()) * double(mesh.vertexCount()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(interpolate)->Name("interpolate/1000plates")->Unit(benchmark::kMicrosecond);
BENCHMARK(prepare)->Name("prepareStrip/1000plates")->Unit(benchmark::kMicrosecond);
BENCHMARK(zoomPack)->Name("zoomPack/1000plates")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(cpuDeform, coarse, "coarse")->Name("cpuDeform/plate/coarse")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(cpuDeform, default, "default")->Name("cpuDeform/plate/default")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(cpuDeform, fine, "fine")->Name("cpuDeform/plate/fine")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
