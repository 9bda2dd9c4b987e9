// The binary results file (.svr): a chain's plate types, plates, fields, rigid bodies and
// frames, laid out so that frame k sits at a computable offset and is read on its own
// (byte layout: docs/results-format.md). Version 3 is written; versions 1 to 3 are read.
//
// How to use:
//   writeResults("chain.svr", source);                  // any FrameSource -> file (version 3)
//   auto file = ResultsFile::open("chain.svr");          // reads and checks the header only
//   std::vector<StripState> states;
//   file->readFrame(k, states);                          // field 0: one read of frame k
//   file->readFrame(k, states, 2);                       // field 2: two reads (kinematics, field)
//   std::vector<BodyPose> poses;
//   file->readBodyPoses(k, poses);                       // one read; throws on a bad pose
//   for (const PlateIssue& p : findInvalidPlates(states))  // NaN/Inf plates: skip them
//       warn(describeIssue(file->name(), k, p));
//
// Streamed (the browser's File read by slices; bytes that arrive later):
//   auto file = ResultsFile::open(readAt, arrival, size, name);  // nullptr: header bytes asked for
//   if (!file) return;                                   // call again when they have arrived
//   if (!file->frameReady(k)) file->requestFrame(k);     // then read frame k once it is ready
//
// Invalid plates. A simulation may produce NaN for one plate in one frame; that must not stop
// the rest of the chain from rendering. So readFrame throws only for what makes the whole
// file unusable (bad header, truncation, I/O error) and returns non-finite numbers as they
// are stored; findInvalidPlates (any FrameSource, the CSV too) lists the plates to skip, and
// `stripview info` reports the first one as an error. Everything about the header is checked
// by open(): counts against the file size before anything is allocated, frame times, type
// indices, plate and body geometry.
//
// Bad body poses. A body pose is frame data, but unlike a plate a body has no partial form
// to skip to: a quaternion of zero length (or a non-finite number) is a writer's bug, not a
// diverged plate. readBodyPoses throws FormatError naming file, frame and body for it
// (bodyPoseIssue), `info` and `convert` stop on it with exit 2, and writeResults refuses to
// write one.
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
constexpr uint32_t kResultsVersion = 3;       // what writeResults writes; 1 to 3 are read
constexpr uint64_t kStateBytes = 68;          // version 1: one plate in one frame
constexpr uint64_t kKinematicsBytes = 52;     // version 2: one plate's kinematics in a frame
constexpr uint64_t kFieldBytes = 16;          // version 2: one plate's f0 g0 f1 g1 of one field
constexpr uint64_t kBodyPoseBytes = 40;       // version 2: one body's position and orientation
constexpr uint64_t kBodyFieldBytes = 4;       // ... and its field value, when bodies carry one
constexpr uint32_t kMaxStringBytes = 1024;    // type names, field names and units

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
// finite and strictly increasing; strings at most kMaxStringBytes without control characters;
// 1 .. kMaxFields fields with distinct names; body types (validateBodyType), at most
// kMaxBodyTypes of them and kMaxBodies bodies, every body's type index in range.
void validateChainInfo(const ChainInfo& info, const std::string& source);

// A run's parameters: at most kMaxParameters, each with a name that is not empty, distinct,
// without ',' or '"' (a CSV column, a `--x` choice), a finite value, strings as above.
void validateParameters(const std::vector<RunParameter>& parameters, const std::string& source);

// The rules of chain.hpp's BodyType, per kind, with the bounds of core/limits.hpp; throws
// std::invalid_argument with the broken rule ("outline has 2 points, at least 3").
// Pin: 3 .. kMaxOutlinePoints (1024) finite points (|x| <= 1e6 m) of a simple counter-clockwise
// polygon, 0 < length <= 1e6 m. Sheave: 0 < coneHalfAngle < pi/2, 0 <= innerRadius <
// outerRadius <= 1e6 m, 0 <= hubRadius <= innerRadius, 0 <= hubLength <= 1e6 m. Mesh: 1 ..
// kMaxMeshVertices finite vertices (|x| <= 1e6 m), 1 .. kMaxMeshTriangles triangles whose
// indices are < the vertex count. A kind that is none of these is refused.
void validateBodyType(const BodyType& type);

// What is wrong with a body pose, or "" when it is good: a position component not finite or
// past kMaxCoordinate, an orientation that is not finite or of zero length, a field (when
// `hasField`) not finite or past kMaxField. "orientation (0, 0, 0, 0) has zero length".
std::string bodyPoseIssue(const BodyPose& pose, bool hasField);
// The unit quaternion of q (q / |q|, without overflow for huge components); q must have
// passed bodyPoseIssue.
glm::dquat normalizedOrientation(const glm::dquat& q);
// q itself when its length is within kUnitQuaternionTolerance of 1 (a unit quaternion rounded
// to float32 is), else normalizedOrientation(q): what readers return and writers store, so
// that reading and writing again gives the same bytes.
constexpr double kUnitQuaternionTolerance = 1.0 / (1 << 22);  // 2.4e-7, 2 float32 steps at 1
glm::dquat unitOrientation(const glm::dquat& q);

// Reads n bytes at offset into dst and returns how many it read: fewer than n only past the
// end of the data. May throw (an I/O error). The browser implements it over File.slice.
using ReadAt = std::function<size_t(uint64_t offset, void* dst, size_t n)>;

// Where the bytes of a streamed file stand: whether n bytes at offset have arrived (so that
// ReadAt may be called for them), and a request to fetch them. That they arrived is told by
// the front end (Viewer::dataArrived), not here.
struct ByteArrival {
    std::function<bool(uint64_t offset, uint64_t n)> arrived;
    std::function<void(uint64_t offset, uint64_t n)> request;
    // A file that may grow (at a URL, followed): its size now, as the last response told it,
    // for refresh(). Empty: refresh() of a streamed file is refused.
    std::function<uint64_t()> size;
};

// A results file opened for reading. Holds the header; frames are read on request.
class ResultsFile final : public FrameSource {
public:
    // Opens a file on disk. Throws FormatError (also when it cannot be opened).
    static std::unique_ptr<ResultsFile> open(const std::string& path);
    // Reads `size` bytes of data through readAt; `name` leads every message.
    static std::unique_ptr<ResultsFile> open(ReadAt readAt, uint64_t size, std::string name);
    // A streamed file: nullptr while bytes of the header have not arrived (those asked for:
    // call again once they have), FormatError as above; readAt is only called for bytes that
    // have arrived. Its frames are ready (frameReady) once all their bytes have.
    static std::unique_ptr<ResultsFile> open(ReadAt readAt, ByteArrival arrival, uint64_t size, std::string name);

    const ChainInfo& info() const override { return info_; }
    // The whole frame (every field and the bodies) arrived; always, but for a streamed file.
    bool frameReady(size_t frame) const override;
    void requestFrame(size_t frame) override;
    // Field 0 (and any field of a version 1 file): one readAt call at frameOffset(frame) of
    // the kinematics and field 0, which are contiguous. Field c > 0: two, the kinematics and
    // field c's block at fieldOffset. Throws std::out_of_range for a frame or field out of
    // range, FormatError when the data ends early; non-finite numbers are returned as stored
    // (see findInvalidPlates).
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override;
    // Only the listed plates' bytes: per plate one readAt of its 68-byte record (version 1),
    // or two (version 2: its 52 kinematics bytes and its 16 bytes of field `field`). A time
    // history of one plate over a 1 GB file reads 68 bytes per frame.
    void readSelected(size_t frame, size_t field, const std::vector<size_t>& plates,
                      std::vector<StripState>& out) override;
    // One readAt call of bodyCount() poses at bodiesOffset(frame), none without bodies.
    // Orientations come back through unitOrientation (unit to 2.4e-7). Throws FormatError naming file, frame and
    // body for a pose bodyPoseIssue refuses.
    void readBodies(size_t frame, std::vector<BodyPose>& out) override;

    // Where the frame time table starts (version 3: a follower fetches its new entries).
    uint64_t timesOffset() const { return timesOffset_; }
    // Version 3, appended (ResultsAppender): the writer has not marked the file complete, so
    // frames may still be added (or its writer stopped: the frames published are whole).
    bool growing() const override { return growing_; }
    // Frames the file's time table has room for (frameCount() where it is complete and
    // written whole, more for an appended file).
    uint64_t frameCapacity() const override { return capacity_; }
    // A growing file: reads the published frame count again and the times of the frames
    // added since; returns how many were added (0 for a complete file, or none new). Notices
    // the writer finishing (growing() turns false). Frames count as added when their last
    // byte reads (the size told may trail the count). A file on disk (open(path)) or a streamed
    // one whose ByteArrival tells its size; the other overload is told the data's size now. Throws FormatError when the file no longer
    // agrees with its header (the count went down, a time not after the last).
    size_t refresh() override;
    size_t refresh(uint64_t sizeNow);

    const std::string& name() const { return name_; }
    uint64_t fileBytes() const { return size_; }
    uint64_t headerBytes() const { return headerBytes_; }
    // The whole of one frame (every field and the bodies): what a prefetch should fetch.
    uint64_t frameBytes() const { return frameBytes_; }
    uint64_t frameOffset(size_t frame) const { return headerBytes_ + frame * frameBytes_; }
    // Version 2: where field `field`'s block (16 bytes per plate) and the bodies' block start.
    uint64_t fieldOffset(size_t frame, size_t field) const;
    uint64_t bodiesOffset(size_t frame) const;
    uint64_t bodyPoseBytes() const { return kBodyPoseBytes + (info_.bodiesHaveField ? kBodyFieldBytes : 0); }

private:
    // std::out_of_range naming the file for a frame or field past the last.
    void checkFrameAndField(size_t frame, size_t field) const;
    ResultsFile() = default;
    ReadAt readAt_;
    ByteArrival arrival_;  // empty: every byte is there (a file on disk, memory)
    std::function<uint64_t()> sizeNow_;  // a file on disk: its size now (fstat)
    uint64_t size_ = 0, headerBytes_ = 0, frameBytes_ = 0;
    uint64_t timesOffset_ = 0, capacity_ = 0;
    bool growing_ = false;
    std::string name_;
    ChainInfo info_;
    std::vector<unsigned char> buffer_;  // one frame, reused
};

// Reads field `field` of frame k into `states` and checks it has one state per plate (a
// writer's source must be consistent); throws std::runtime_error naming `destination` and the
// frame otherwise.
void readFrameForWriting(FrameSource& source, size_t k, std::vector<StripState>& states,
                         const std::string& destination, size_t field = 0);
// The same for the body poses of frame k: bodyCount() of them, each passing bodyPoseIssue
// (FormatError "<destination>: frame 3, body 7: orientation ... has zero length" otherwise).
void readBodiesForWriting(FrameSource& source, size_t k, std::vector<BodyPose>& poses,
                          const std::string& destination);

// The exact size writeResults gives `info` (header and every frame, version 3).
uint64_t resultsFileBytes(const ChainInfo& info);

// Writes every frame of `source` to `path` (version 3: every field, the bodies from
// readBodyPoses) through writeAtomically, so a failure never leaves a partial file.
// Non-finite plate states are written as they are. Orientations are stored as a unit
// quaternion (unitOrientation; a nonzero quaternion of any length is accepted). Checks the output name and the free space
// (resultsFileBytes) before reading a frame. Throws FormatError when the source breaks
// validateChainInfo, a body pose breaks bodyPoseIssue, or a finite number does not fit a
// float32 field, OutputError naming the path on I/O errors. progress(done, total) is called
// after each frame.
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
