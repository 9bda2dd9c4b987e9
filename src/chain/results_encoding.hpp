// The bytes of a version 3 results file, piece by piece: what writeResults and
// ResultsAppender put on disk (layout: docs/results-format.md). Internal to src/chain.
#pragma once

#include <cstdint>
#include <string>

#include "chain/chain.hpp"

namespace stripview {

// Where the state, the published frame count and its complement sit (u32, u64, u64): at a
// fixed offset, so that a follower polls 20 bytes at the front of the file.
constexpr uint64_t kPublishedOffset = 12;

// Bytes of one frame of `info`'s chain: its plates in every field and its bodies.
uint64_t frameBytesOf(const ChainInfo& info);

// The header for `info`, with room for `capacity` (>= frameCount()) frame times, of which
// info.frameCount() are published; `growing` marks a file being written. `timesOffset`, when
// given, receives where the time table starts.
std::string encodeHeader(const ChainInfo& info, uint64_t capacity, bool growing, uint64_t* timesOffset = nullptr);
// The 20 bytes at kPublishedOffset: state, frame count, its complement.
std::string encodePublished(uint64_t frames, bool growing);
// One entry of the time table.
std::string encodeTime(double t);

// Appends frame k of `source` (frameBytesOf(info) bytes) to b; the messages name the frame
// `frameIndex` and `path`. Throws FormatError for a number that does not fit the file (and
// what readFrameForWriting / readBodiesForWriting throw).
void encodeFrame(FrameSource& source, size_t k, const ChainInfo& info, size_t frameIndex, const std::string& path,
                 std::string& b);

}  // namespace stripview
