// The analysis passes over a large results file (BENCHMARKS.md, "Analysis"): a one-plate time
// history (reads only that plate's bytes per frame) against a full envelope pass (every frame),
// both against plain sequential reads of the whole file (the disk's or page cache's speed).
//
//   stripview_bench_analysis chain.svr [plate]
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/envelope.hpp"
#include "analysis/history.hpp"
#include "chain/quantity_spec.hpp"
#include "chain/results_file.hpp"

using namespace stripview;

namespace {

double seconds(const std::chrono::steady_clock::time_point& t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// read(2) of the whole file in 1 MiB pieces: what the disk or the page cache gives.
double readWhole(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) return -1;
    std::vector<char> buf(1 << 20);
    const auto t0 = std::chrono::steady_clock::now();
    while (::read(fd, buf.data(), buf.size()) > 0) {
    }
    ::close(fd);
    return seconds(t0);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE.svr [plate]\n", argv[0]);
        return 2;
    }
    const std::string path = argv[1];
    auto file = ResultsFile::open(path);
    const ChainInfo& info = file->info();
    const size_t plate = argc > 2 ? std::stoul(argv[2]) : info.plateCount() / 2;
    const double mb = double(file->fileBytes()) / 1e6;
    std::printf("%s: %zu plates, %zu frames, %zu fields, %.1f MB\n", path.c_str(), info.plateCount(),
                info.frameCount(), info.fieldCount(), mb);
    const double raw = readWhole(path);
    std::printf("read(2) of the whole file        %8.3f s  %8.0f MB/s\n", raw, mb / raw);

    const QuantitySpec strain = parseQuantitySpec(info, "strain"), stress = parseQuantitySpec(info, "");
    for (int round = 0; round < 2; ++round) {
        HistoryRequest q;
        q.plates = {plate};
        q.quantities = {strain};
        auto t0 = std::chrono::steady_clock::now();
        History h = readHistory(*file, q);
        const double hist = seconds(t0);
        q.quantities = {strain, stress};
        t0 = std::chrono::steady_clock::now();
        h = readHistory(*file, q);
        const double hist2 = seconds(t0);
        t0 = std::chrono::steady_clock::now();
        std::vector<StripState> states;
        for (size_t k = 0; k < info.frameCount(); ++k) file->readFrame(k, states, 0);
        const double decode = seconds(t0);
        t0 = std::chrono::steady_clock::now();
        const EnvelopeResult e = computeEnvelope(*file, strain);
        const double env = seconds(t0);
        // Field 0 follows the kinematics: one read of 68 N bytes per frame.
        const double envBytes = double(info.frameCount()) * 68.0 * double(info.plateCount()) / 1e6;
        t0 = std::chrono::steady_clock::now();
        std::vector<QuantitySpec> all = {strain};
        for (size_t c = 0; c < info.fieldCount(); ++c) {
            QuantitySpec f;
            f.field = c;
            all.push_back(f);
        }
        const std::vector<EnvelopeResult> es = computeEnvelopes(*file, all);
        const double envAll = seconds(t0);
        // Each field's read is the kinematics and that field (readFrame): 68 N bytes per field.
        const double allBytes = double(info.frameCount()) * double(info.plateCount()) * 68.0 * double(info.fieldCount()) / 1e6;
        std::printf("round %d\n", round + 1);
        std::printf("  history, plate %zu, strain         %8.3f s  (%zu rows, %.2f MB read)\n", plate, hist, h.time.size(),
                    double(info.frameCount()) * 68.0 / 1e6);
        std::printf("  history, plate %zu, strain+stress  %8.3f s\n", plate, hist2);
        std::printf("  readFrame of every frame, field 0  %8.3f s  %8.0f MB/s (read + decode, no envelope)\n", decode,
                    envBytes / decode);
        std::printf("  envelope, strain (+ field 0 read)  %8.3f s  %8.0f MB/s of %.1f MB read\n", env, envBytes / env, envBytes);
        std::printf("  envelopes, strain + %zu fields      %8.3f s  %8.0f MB/s of %.1f MB read\n", info.fieldCount(), envAll,
                    allBytes / envAll, allBytes);
        std::printf("  worst strain: plate %zu, %.6g\n", worstPlate(e, info).plate, worstPlate(e, info).value);
        std::printf("  ratio envelope / history           %8.0fx\n", env / hist);
    }
    return 0;
}
