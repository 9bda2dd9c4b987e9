// The one way stripview opens an input file: never blocking, regular files only, text read
// within a stated size.
//
//   InputFile in = InputFile::open("chain.svr");       // fd + size, or InputFileError
//   std::string text = readTextFile("scene.json", kMaxSceneBytes);
//   std::string doc = readTextStream(STDIN_FILENO, "stdin", kMaxDeformBytes);
//
// open() uses O_NONBLOCK, so a FIFO with no writer or a device cannot hang it, then fstat()s
// the descriptor it holds (no race with a rename) and refuses anything but a regular file in
// one line naming the file and what it is ("a FIFO", "a directory", "a character device").
// Text inputs are bounded (docs/limits.md): a larger file is refused before it is read, so
// /dev/zero or a runaway file can never exhaust memory.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace stripview {

// Bad input: the commands exit with 2 and print what() (one line, the file first).
struct InputFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The size bounds of the text inputs (docs/limits.md).
constexpr uint64_t kMaxCsvBytes = uint64_t(1) << 30;    // 1 GiB: larger results belong in .svr
constexpr uint64_t kMaxSceneBytes = uint64_t(16) << 20;  // 16 MiB of scene JSON
constexpr uint64_t kMaxDeformBytes = uint64_t(64) << 20;  // 64 MiB of `stripview deform` input

// "a directory", "a FIFO", "a character device", ... for a st_mode that is not a regular file.
const char* fileKindName(unsigned mode);

class InputFile {
public:
    static InputFile open(const std::string& path);
    InputFile(InputFile&& o) noexcept : fd_(o.fd_), size_(o.size_) { o.fd_ = -1; }
    InputFile& operator=(InputFile&&) = delete;
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    ~InputFile();

    int fd() const { return fd_; }
    uint64_t size() const { return size_; }
    // Gives the descriptor to the caller, who closes it.
    int release() {
        const int f = fd_;
        fd_ = -1;
        return f;
    }

private:
    InputFile(int fd, uint64_t size) : fd_(fd), size_(size) {}
    int fd_ = -1;
    uint64_t size_ = 0;
};

// The whole file; refused when larger than maxBytes.
std::string readTextFile(const std::string& path, uint64_t maxBytes);
// Everything up to end of file from an open descriptor (a pipe, a terminal); refused past
// maxBytes; `name` leads the messages. `expected` (a regular file's size) is reserved first,
// so that the text costs its size, not up to twice it while it grows.
std::string readTextStream(int fd, const std::string& name, uint64_t maxBytes, uint64_t expected = 0);

}  // namespace stripview
