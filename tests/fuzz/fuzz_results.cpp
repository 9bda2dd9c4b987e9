// libFuzzer target over both results readers (scripts/fuzz.sh builds and runs it): any bytes
// opened as a .svr through the offset reader, and as CSV text, then every frame read (every
// field, the body poses) and a few interpolated times. Bad input must end in a FormatError; anything else (another
// exception, a sanitizer report, a huge allocation) is a bug.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "chain/csv_results.hpp"
#include "chain/interpolate.hpp"
#include "chain/results_file.hpp"

using namespace stripview;

namespace {

void readAll(FrameSource& source) {
    std::vector<StripState> states;
    std::vector<BodyPose> poses;
    const ChainInfo& info = source.info();
    for (size_t k = 0; k < info.frameCount(); ++k) {
        for (size_t c = 0; c < info.fieldCount(); ++c) {
            source.readFrame(k, states, c);
            if (states.size() != info.plateCount()) __builtin_trap();
            for (const PlateIssue& p : findInvalidPlates(states)) (void)describeIssue("fuzz", k, p);
        }
        try {
            source.readBodyPoses(k, poses);  // a bad pose is a FormatError of this frame only
        } catch (const FormatError&) {
            continue;
        }
        if (poses.size() != info.bodyCount()) __builtin_trap();
        for (const BodyPose& p : poses)
            if (!bodyPoseIssue(p, info.bodiesHaveField).empty()) __builtin_trap();  // readers refuse those
    }
    const double t0 = info.frameTimes.front(), t1 = info.frameTimes.back();
    FrameCache cache;
    for (double t : {t0 - 1, t0, 0.3 * t0 + 0.7 * t1, 0.5 * (t0 + t1), t1, t1 + 1}) statesAtTime(source, t, states, cache);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const ReadAt readAt = [data, size](uint64_t offset, void* dst, size_t n) -> size_t {
        if (offset >= size) return 0;
        const size_t k = size_t(std::min<uint64_t>(n, size - offset));
        std::memcpy(dst, data + offset, k);
        return k;
    };
    try {
        const auto file = ResultsFile::open(readAt, size, "fuzz.svr");
        readAll(*file);
    } catch (const FormatError&) {
    }
    try {
        const auto csv = parseCsvResults(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
        readAll(*csv);
    } catch (const FormatError&) {
    }
    return 0;
}
