// A results file written frame by frame, for a solver's output loop, that readers can follow
// while it grows (format version 3; the ordering: docs/results-format.md, "Appending").
//
// How to use:
//   ChainInfo chain = ...;                          // plate types, plates, fields, bodies,
//                                                   // parameters; frameTimes is ignored
//   ResultsAppender out("run.svr", chain, 10000);   // room for 10000 frames
//   for (step ...) {
//       MemorySource frame(oneFrameInfo, states, fields, poses);  // any FrameSource
//       out.append(frame, 0);                       // its frame 0, at its time
//   }
//   out.finish();                                   // marks the file complete
//
// Nothing is at the path until the first frame is appended: then the header and that frame
// appear together (a temporary renamed over the name), so a reader never finds a file
// without a frame. Every later frame is written in place, then its time, then the new frame
// count: a reader that sees the count finds every byte of those frames. An appender that
// stops (an exception, Ctrl-C, a crash) leaves a file that opens with the frames it
// published; `info` says its writer did not finish. A second appender on the same path is
// refused while the first holds it (flock).
#pragma once

#include <cstdint>
#include <string>

#include "chain/chain.hpp"
#include "io/output_file.hpp"

namespace stripview {

class ResultsAppender {
public:
    // Checks the chain (validateChainInfo, with a stand-in frame time) and the name; throws
    // FormatError or OutputError. capacity: 1 .. limits::kMaxFrameCapacity frames.
    ResultsAppender(std::string path, ChainInfo chain, uint64_t capacity, const OutputOptions& options = {});
    ~ResultsAppender();  // closes; the file stays as it is
    ResultsAppender(const ResultsAppender&) = delete;
    ResultsAppender& operator=(const ResultsAppender&) = delete;

    // Appends frame k of `source` at its time (source.info().frameTimes[k]), which must be
    // after the last frame's. The source must have the chain's plate, field and body counts.
    // Throws FormatError (bad data, no room left: nothing of the frame is published),
    // OutputError (I/O: the frames before it stay readable).
    void append(FrameSource& source, size_t k);
    // Marks the file complete: readers stop waiting for frames. Further appends are refused.
    void finish();

    size_t frames() const { return frames_; }
    uint64_t capacity() const { return capacity_; }
    const std::string& path() const { return path_; }

private:
    void publishFirst(FrameSource& source, size_t k, double t);
    void writeAt(uint64_t offset, const std::string& bytes);
    std::string path_;
    ChainInfo chain_;
    uint64_t capacity_ = 0, headerBytes_ = 0, timesOffset_ = 0, frameBytes_ = 0;
    OutputOptions options_;
    int fd_ = -1;
    size_t frames_ = 0;
    double lastTime_ = 0;
    bool finished_ = false;
};

}  // namespace stripview
