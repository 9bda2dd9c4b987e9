// The one way stripview writes a file: all of it under its final name, or nothing.
//
// How to use:
//   OutputFile out = OutputFile::create("chain.svr");    // a new unique temporary beside it
//   out.write(bytes);                                     // every write checked
//   out.commit();                                         // fsync, close, rename over the name
//   // an exception before commit(): the destructor removes the temporary
//
//   writeFileAtomically("strip.png", encodePng(image));  // the same for bytes in memory
//   writeStandardOutput(report);                          // stdout, flushed and checked
//
// The temporary is "<dir>/.<name>.<random>.tmp", created with O_CREAT | O_EXCL | O_NOFOLLOW
// (a planted file or symlink of that name is never opened, another name is tried), so two
// runs writing the same output never share a temporary and whichever renames last wins with
// a complete file. It is registered for interrupt cleanup (io/interrupt.hpp) while it exists.
//
// What an output name may be (docs/limits.md): a new name, or an existing regular file (a
// symlink, whatever it points at, is replaced, not followed); "-" is standard output where the
// caller allows it (OutputOptions::allowStdout). A directory, FIFO, device or socket is refused
// before anything is written. Every failure is an OutputError of one line naming the output
// ("out.png: cannot write: No space left on device"): the commands exit with 1 on it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/interrupt.hpp"

namespace stripview {

struct OutputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct OutputOptions {
    bool allowStdout = false;  // "-" writes to standard output
};

// True for "-" (standard output).
inline bool isStdoutName(const std::string& path) { return path == "-"; }

class OutputFile {
public:
    // Checks the name, then creates the temporary. Throws OutputError.
    static OutputFile create(const std::string& path, const OutputOptions& options = {});
    OutputFile(OutputFile&& o) noexcept;
    OutputFile& operator=(OutputFile&&) = delete;
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;
    ~OutputFile();  // not committed: closes and removes the temporary

    void write(const void* data, size_t n);
    void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
    // fsync, close and rename over the name (standard output: only checked). Throws OutputError.
    void commit();
    // As commit(), but exchanges the file with the one at the name in one atomic step
    // (renameat2 RENAME_EXCHANGE): returns the path where the previous file now is (the
    // temporary's name; the caller removes it), or "" where there was none. Two runs
    // committing to one name this way each get a different previous file, so each can clean
    // up what it displaced. Not for standard output.
    std::string commitExchanging();
    // As commit(), but keeps the file open for writing and returns its descriptor (the
    // caller closes it): a file published whole and then extended in place (an appended
    // results file, chain/results_appender.hpp). Not for standard output.
    int commitKeepingOpen();
    // Moves the write position (lseek(2) whence): a container whose header is filled in at
    // the end (MP4, WebM). Not for standard output. Returns the new offset; throws OutputError.
    int64_t seek(int64_t offset, int whence);

    const std::string& path() const { return path_; }
    const std::string& temporaryPath() const { return temp_; }  // empty for standard output

private:
    OutputFile() = default;
    void discard() noexcept;
    void syncAndClose();
    void published();
    [[noreturn]] void fail(const std::string& what, int error);
    std::string path_, temp_;
    int fd_ = -1;
    bool toStdout_ = false, committed_ = false;
    RegisteredTemporary registered_;
};

void writeFileAtomically(const std::string& path, const void* data, size_t n, const OutputOptions& options = {});
inline void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes,
                                const OutputOptions& options = {}) {
    writeFileAtomically(path, bytes.data(), bytes.size(), options);
}

// Writes to standard output, flushes it and checks both: OutputError
// "standard output: cannot write: No space left on device" (e.g. `>/dev/full`).
void writeStandardOutput(std::string_view bytes);
// Flushes what stdio and std::cout hold for standard output; OutputError as above.
void flushStandardOutput();

// Refuses an output that cannot be a regular file before any work is done (the same check
// create() makes): a directory, FIFO, device or socket, or "-" where not allowed.
void checkOutputName(const std::string& path, const OutputOptions& options = {});

// Refuses an output that is one of the inputs: the same file (device and inode, so "./b.svr",
// a hard link and a symlink either way are caught, not only the same string), which writing
// it would replace. Throws InputFileError (bad input, exit 2): "-o: b.svr is the input b.svr
// (it would be replaced; name another output)". "" and "-" in either place are no files.
void checkOutputIsNotInput(const std::string& output, const std::vector<std::string>& inputs);

// Free bytes for an unprivileged writer in the directory that would hold `path`;
// UINT64_MAX where the system cannot tell (the browser build).
uint64_t freeBytesFor(const std::string& path);
// Throws OutputError "<path>: needs N bytes, the file system has M free" when it will not fit.
void requireFreeSpace(const std::string& path, uint64_t bytes);

// 12 random hex digits, different in every call and process: unique names beside an output.
std::string randomNameSuffix();

// Tests only: the write(2) every OutputFile and writeStandardOutput call; nullptr restores it.
using WriteCall = long (*)(int fd, const void* data, size_t n);
void setWriteCallForTesting(WriteCall call);

}  // namespace stripview
