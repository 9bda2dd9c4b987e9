#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "io/text.hpp"

namespace stripview {

namespace {

std::string sizeText(uint64_t bytes) {
    if (bytes >= (uint64_t(1) << 20) && bytes % (uint64_t(1) << 20) == 0)
        return std::to_string(bytes >> 20) + " MiB";
    return std::to_string(bytes) + " bytes";
}

}  // namespace

const char* fileKindName(unsigned mode) {
    const mode_t m = mode_t(mode);
    if (S_ISDIR(m)) return "a directory";
    if (S_ISFIFO(m)) return "a FIFO";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

InputFile InputFile::open(const std::string& path) {
    const std::string shown = printable(path);
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
        const int e = errno;
        throw InputFileError(shown + ": cannot open: " + std::strerror(e));
    }
    InputFile f(fd, 0);
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int e = errno;
        throw InputFileError(shown + ": cannot stat: " + std::strerror(e));
    }
    if (!S_ISREG(st.st_mode))
        throw InputFileError(shown + ": is " + fileKindName(st.st_mode) + ", not a regular file");
    // Regular files never block; reads after this are plain blocking reads.
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags >= 0) (void)::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    f.size_ = uint64_t(st.st_size);
    return f;
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

std::string readTextFile(const std::string& path, uint64_t maxBytes) {
    InputFile in = InputFile::open(path);
    if (in.size() > maxBytes)
        throw InputFileError(printable(path) + ": " + std::to_string(in.size()) + " bytes, more than the " +
                             sizeText(maxBytes) + " this input may have (docs/limits.md)");
    return readTextStream(in.fd(), path, maxBytes, in.size());
}

std::string readTextStream(int fd, const std::string& name, uint64_t maxBytes, uint64_t expected) {
    std::string text;
    text.reserve(size_t(std::min(expected, maxBytes)));
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int e = errno;
            throw InputFileError(printable(name) + ": read error: " + std::strerror(e));
        }
        if (n == 0) return text;
        if (text.size() + size_t(n) > maxBytes)
            throw InputFileError(printable(name) + ": more than the " + sizeText(maxBytes) +
                                 " this input may have (docs/limits.md)");
        text.append(buf, size_t(n));
    }
}

}  // namespace stripview
