// The binary results file (.svr): a chain's plate types, plates and frames of strip states,
// laid out so that frame k sits at a computable offset and is read on its own
// (byte layout: docs/results-format.md).
//
// How to use:
//   writeResults("chain.svr", source);                  // any FrameSource -> file
//   auto file = ResultsFile::open("chain.svr");          // reads and checks the header only
//   std::vector<StripState> states;
//   file->readFrame(k, states);                          // one seek + one read of frame k
//   for (const PlateIssue& p : findInvalidPlates(states))  // NaN/Inf plates: skip them
//       warn(describeIssue(file->name(), k, p));
//
// Invalid plates. A simulation may produce NaN for one plate in one frame; that must not stop
// the rest of the chain from rendering. So readFrame throws only for what makes the whole
// file unusable (bad header, truncation, I/O error) and returns non-finite numbers as they
// are stored; findInvalidPlates (any FrameSource, the CSV too) lists the plates to skip, and
// `stripview info` reports the first one as an error. Everything about the header is checked
// by open(): counts against the file size before anything is allocated, frame times, type
// indices, plate geometry.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "chain/chain.hpp"
#include "io/output_file.hpp"

namespace stripview {

// Bad input data. The message is one line that starts with the file name and names the
// frame, plate and field where they apply: "chain.svr: frame 12, plate 403: phi1 is NaN".
struct FormatError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

constexpr char kResultsMagic[8] = {'S', 'T', 'R', 'I', 'P', 'V', 'W', 'R'};
constexpr uint32_t kResultsVersion = 1;
constexpr uint64_t kStateBytes = 68;      // one plate in one frame
constexpr uint32_t kMaxStringBytes = 1024;  // type names, field name and unit

// The first number of one plate's state in a frame that is NaN, Inf, or past its bound
// (core/limits.hpp: |A|, |B| <= 1e6 m, angles and slopes <= 1e6, fields <= 1e30). Such a plate
// is not drawn, exported, fitted into the camera or counted by the auto zoom.
struct PlateIssue {
    uint32_t plate;
    const char* field;  // "A.x", "phi1", ... (a static string)
    double value;       // NaN, +-Inf, or a finite value past its bound
};

// True when every number of the state is finite and within its bound.
bool isDrawable(const StripState& state);

// Plates of `states` that are not drawable, in plate order, one entry per plate.
std::vector<PlateIssue> findInvalidPlates(const std::vector<StripState>& states);

// "chain.svr: frame 12, plate 403: phi1 is NaN", "...: A.x is 1e+308, beyond the bound of 1e+06".
std::string describeIssue(const std::string& source, size_t frame, const PlateIssue& issue);
// One line for many: the first described, the next few named, then "and N more plates".
std::string summarizeIssues(const std::string& source, size_t frame, const std::vector<PlateIssue>& issues,
                            size_t shown = 3);

// Checks what every source must satisfy and throws FormatError("<source>: ...") otherwise:
// at least one type, plate and frame; plate geometry (finite, pitch > 0, pitch <= length,
// height and thickness > 0, 0 <= window < contour); type indices in range; frame times
// finite and strictly increasing; strings at most kMaxStringBytes without control characters.
void validateChainInfo(const ChainInfo& info, const std::string& source);

// Reads n bytes at offset into dst and returns how many it read: fewer than n only past the
// end of the data. May throw (an I/O error). The browser implements it over File.slice.
using ReadAt = std::function<size_t(uint64_t offset, void* dst, size_t n)>;

// A results file opened for reading. Holds the header; frames are read on request.
class ResultsFile final : public FrameSource {
public:
    // Opens a file on disk. Throws FormatError (also when it cannot be opened).
    static std::unique_ptr<ResultsFile> open(const std::string& path);
    // Reads `size` bytes of data through readAt; `name` leads every message.
    static std::unique_ptr<ResultsFile> open(ReadAt readAt, uint64_t size, std::string name);

    const ChainInfo& info() const override { return info_; }
    // Exactly one readAt call of frameBytes() at frameOffset(frame). Throws std::out_of_range
    // for frame >= frameCount, FormatError when the data ends early; non-finite numbers are
    // returned as stored (see findInvalidPlates).
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override;

    const std::string& name() const { return name_; }
    uint64_t fileBytes() const { return size_; }
    uint64_t headerBytes() const { return headerBytes_; }
    uint64_t frameBytes() const { return kStateBytes * info_.plateCount(); }
    uint64_t frameOffset(size_t frame) const { return headerBytes_ + frame * frameBytes(); }

private:
    ResultsFile() = default;
    ReadAt readAt_;
    uint64_t size_ = 0, headerBytes_ = 0;
    std::string name_;
    ChainInfo info_;
    std::vector<unsigned char> buffer_;  // one frame, reused
};

// Reads frame k into `states` and checks it has one state per plate (a writer's source must
// be consistent); throws std::runtime_error naming `destination` and the frame otherwise.
void readFrameForWriting(FrameSource& source, size_t k, std::vector<StripState>& states,
                         const std::string& destination);

// The exact size writeResults gives `info` (header and every frame).
uint64_t resultsFileBytes(const ChainInfo& info);

// Writes every frame of `source` to `path` through writeAtomically, so a failure never leaves
// a partial file. Non-finite states are written as they are. Checks the output name and the
// free space (resultsFileBytes) before reading a frame. Throws FormatError when the source
// breaks validateChainInfo or a finite number does not fit a float32 field, OutputError naming
// the path on I/O errors. progress(done, total) is called after each frame.
void writeResults(const std::string& path, FrameSource& source,
                  const std::function<void(size_t done, size_t total)>& progress = {},
                  const OutputOptions& options = {});

// The all-or-nothing output every writer uses (io/output_file.hpp): produce(put) writes
// through put(bytes) into a unique temporary beside path, renamed over path when produce
// returns. If produce or any write throws, the temporary is removed and the exception passes
// on; I/O errors throw OutputError naming the path.
using PutBytes = std::function<void(const std::string& bytes)>;
void writeAtomically(const std::string& path, const std::function<void(const PutBytes& put)>& produce,
                     const OutputOptions& options = {});

}  // namespace stripview
