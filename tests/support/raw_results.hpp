// A .svr (version 3) read by docs/results-format.md's layout alone, not through the reader,
// for tests that check the commands' numbers against the file's bytes; CSV split by commas.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "support/run_process.hpp"

namespace stripview::test {

// A .svr (version 3, complete, without bodies) parsed by the documented layout alone.
struct RawFile {
    std::string bytes;
    std::vector<double> pitch;     // per type
    std::vector<uint32_t> type;    // per plate
    std::vector<double> times;
    std::vector<std::string> fields;
    std::vector<std::pair<std::string, double>> parameters;  // name, value
    uint64_t header = 0, frameBytes = 0, plates = 0, bodies = 0;

    template <class T>
    T get(uint64_t at) const {
        T v;
        std::memcpy(&v, bytes.data() + at, sizeof v);
        return v;
    }
    std::string str(uint64_t& at) const {
        const uint32_t n = get<uint32_t>(at);
        std::string s = bytes.substr(at + 4, n);
        at += 4 + n;
        return s;
    }
    // Plate i of frame k: midpoint, chord vector, and field c's f0 g0 f1 g1.
    glm::dvec3 midpoint(size_t k, size_t i) const {
        const uint64_t at = header + frameBytes * k + 52 * i;
        return {get<double>(at), get<double>(at + 8), get<double>(at + 16)};
    }
    glm::dvec3 chord(size_t k, size_t i) const {
        const uint64_t at = header + frameBytes * k + 52 * i + 24;
        return {get<float>(at), get<float>(at + 4), get<float>(at + 8)};
    }
    std::array<double, 4> field(size_t k, size_t i, size_t c) const {
        const uint64_t at = header + frameBytes * k + 52 * plates + 16 * plates * c + 16 * i;
        return {get<float>(at), get<float>(at + 4), get<float>(at + 8), get<float>(at + 12)};
    }
};

inline RawFile parseRaw(const std::string& path) {
    RawFile f;
    f.bytes = readFile(path);
    EXPECT_EQ(f.bytes.substr(0, 8), "STRIPVWR");
    EXPECT_EQ(f.get<uint32_t>(8), 3u);
    EXPECT_EQ(f.get<uint32_t>(12), 0u) << "complete, not being written";
    const uint64_t published = f.get<uint64_t>(16);
    EXPECT_EQ(f.get<uint64_t>(24), ~published) << "the frame count's check";
    uint64_t at = 32;
    const uint32_t types = f.get<uint32_t>(at);
    at += 4;
    for (uint32_t t = 0; t < types; ++t) {
        f.str(at);
        f.pitch.push_back(f.get<double>(at));
        at += 48;
    }
    f.plates = f.get<uint64_t>(at);
    at += 8;
    for (uint64_t i = 0; i < f.plates; ++i, at += 4) f.type.push_back(f.get<uint32_t>(at));
    const uint64_t frames = f.get<uint64_t>(at);  // the capacity: as many as published, written whole
    EXPECT_EQ(frames, published);
    at += 8;
    for (uint64_t k = 0; k < frames; ++k, at += 8) f.times.push_back(f.get<double>(at));
    const uint32_t fields = f.get<uint32_t>(at);
    at += 4;
    for (uint32_t c = 0; c < fields; ++c) {
        f.fields.push_back(f.str(at));
        f.str(at);  // unit
    }
    EXPECT_EQ(f.get<uint32_t>(at), 0u) << "the test files have no body types";
    at += 4;
    f.bodies = f.get<uint64_t>(at);
    at += 8 + 4 * f.bodies;
    EXPECT_EQ(f.get<uint32_t>(at), 0u);  // no body field
    at += 4;
    const uint32_t parameters = f.get<uint32_t>(at);
    at += 4;
    for (uint32_t i = 0; i < parameters; ++i) {
        std::string name = f.str(at);
        const double value = f.get<double>(at);
        at += 8;
        f.str(at);  // unit
        f.parameters.emplace_back(name, value);
    }
    f.header = at;
    f.frameBytes = (52 + 16 * fields) * f.plates + 40 * f.bodies;
    EXPECT_EQ(f.bytes.size(), f.header + f.frameBytes * frames);
    return f;
}

// The signed peak of a Hermite cubic over p in [0, 1], by sampling (independent of the core's
// closed form; the ends are samples, the demo's fields are linear).
inline double hermitePeak(const std::array<double, 4>& h) {
    double best = 0;
    for (int j = 0; j <= 4000; ++j) {
        const double p = j / 4000.0, p2 = p * p, p3 = p2 * p;
        const double v = (2 * p3 - 3 * p2 + 1) * h[0] + (p3 - 2 * p2 + p) * h[1] + (-2 * p3 + 3 * p2) * h[2] +
                         (p3 - p2) * h[3];
        if (std::abs(v) > std::abs(best)) best = v;
    }
    return best;
}

inline std::vector<std::vector<std::string>> readCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream l(line);
        while (std::getline(l, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        rows.push_back(cells);
    }
    return rows;
}

}  // namespace stripview::test
