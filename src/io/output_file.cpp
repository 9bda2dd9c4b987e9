#include "io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#ifndef __EMSCRIPTEN__
#include <sys/statvfs.h>
#endif

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>

#include "io/input_file.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

long systemWrite(int fd, const void* data, size_t n) { return long(::write(fd, data, n)); }
WriteCall gWrite = systemWrite;

std::string parentOf(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

std::string baseOf(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::string randomNameSuffix() {
    static std::mt19937_64 rng = [] {
        std::random_device rd;
        const uint64_t t = uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
        return std::mt19937_64((uint64_t(rd()) << 32) ^ rd() ^ t ^ (uint64_t(::getpid()) << 16));
    }();
    char buf[20];
    std::snprintf(buf, sizeof buf, "%012llx", static_cast<unsigned long long>(rng() & 0xffffffffffffULL));
    return buf;
}

namespace {

// Every byte of data to fd, retrying short writes and EINTR; false with errno set otherwise.
bool writeAll(int fd, const void* data, size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const long w = gWrite(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        if (w == 0) {
            errno = EIO;
            return false;
        }
        p += w;
        n -= size_t(w);
    }
    return true;
}

}  // namespace

void setWriteCallForTesting(WriteCall call) { gWrite = call ? call : systemWrite; }

void checkOutputName(const std::string& path, const OutputOptions& options) {
    if (path.empty()) throw OutputError("output: the name is empty");
    if (isStdoutName(path)) {
        if (!options.allowStdout)
            throw OutputError("-: this output cannot go to standard output (name a file)");
        return;
    }
    const std::string shown = printable(path);
    if (path.back() == '/') throw OutputError(shown + ": names a directory, not a file");
    struct stat st {};  // lstat: a symlink is replaced by the rename, whatever it points at
    if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
        throw OutputError(shown + ": is " + fileKindName(st.st_mode) + "; the output must be a regular file" +
                          (options.allowStdout ? " (or - for standard output)" : ""));
#ifndef __EMSCRIPTEN__
    // The directory that will hold it, found and writable now rather than after the work.
    const std::string dir = parentOf(path);
    if (::access(dir.c_str(), W_OK | X_OK) != 0) {
        const int e = errno;
        throw OutputError(shown + ": cannot create a file in " + printable(dir) + ": " + std::strerror(e));
    }
#endif
}

void checkOutputIsNotInput(const std::string& output, const std::vector<std::string>& inputs) {
    struct stat out {};
    if (output.empty() || isStdoutName(output) || ::stat(output.c_str(), &out) != 0) return;  // a new name
    for (const std::string& input : inputs) {
        struct stat in {};
        if (input.empty() || isStdoutName(input) || ::stat(input.c_str(), &in) != 0) continue;
        if (in.st_dev == out.st_dev && in.st_ino == out.st_ino)
            throw InputFileError("-o: " + printable(output, 100) + " is the input " + printable(input, 100) +
                                 " (it would be replaced; name another output)");
    }
}

OutputFile OutputFile::create(const std::string& path, const OutputOptions& options) {
    checkOutputName(path, options);
    OutputFile f;
    f.path_ = path;
    if (isStdoutName(path)) {
        f.toStdout_ = true;
        f.fd_ = STDOUT_FILENO;
        std::fflush(stdout);  // what stdio holds goes first
        return f;
    }
    const std::string dir = parentOf(path);
    // Long names are cut so the temporary's name stays within NAME_MAX (255).
    const std::string base = baseOf(path).substr(0, 200);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string temp = dir + "/." + base + "." + randomNameSuffix() + ".tmp";
        const InterruptsHeld held;  // created and registered as one step for Ctrl-C
        const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) {
            f.registered_ = RegisteredTemporary(temp);
            f.temp_ = temp;
            f.fd_ = fd;
            return f;
        }
        if (errno != EEXIST) {
            const int e = errno;
            throw OutputError(printable(path) + ": cannot create a file in " + printable(dir) + ": " +
                              std::strerror(e));
        }
    }
    throw OutputError(printable(path) + ": cannot create a unique temporary file in " + printable(dir));
}

OutputFile::OutputFile(OutputFile&& o) noexcept
    : path_(std::move(o.path_)), temp_(std::move(o.temp_)), fd_(o.fd_), toStdout_(o.toStdout_),
      committed_(o.committed_), registered_(std::move(o.registered_)) {
    o.fd_ = -1;
    o.temp_.clear();
    o.committed_ = true;
}

OutputFile::~OutputFile() {
    if (!committed_) discard();
}

void OutputFile::discard() noexcept {
    if (toStdout_) return;
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!temp_.empty()) ::unlink(temp_.c_str());
    temp_.clear();
    registered_.release();
}

void OutputFile::fail(const std::string& what, int error) {
    discard();
    committed_ = true;  // nothing left to clean
    throw OutputError((toStdout_ ? std::string("standard output") : printable(path_)) + ": " + what + ": " +
                      std::strerror(error));
}

void OutputFile::write(const void* data, size_t n) {
    if (committed_ || fd_ < 0) throw OutputError(printable(path_) + ": write after commit");
    if (!writeAll(fd_, data, n)) fail("cannot write", errno);
}

int64_t OutputFile::seek(int64_t offset, int whence) {
    if (committed_ || fd_ < 0) throw OutputError(printable(path_) + ": seek after commit");
    if (toStdout_) throw OutputError("standard output: cannot seek");
    const off_t at = ::lseek(fd_, off_t(offset), whence);
    if (at < 0) fail("cannot seek", errno);
    return int64_t(at);
}

void OutputFile::commit() {
    if (committed_) throw OutputError(printable(path_) + ": committed twice");
    if (toStdout_) {
        committed_ = true;
        return;
    }
    syncAndClose();
    if (::rename(temp_.c_str(), path_.c_str()) != 0) fail("cannot rename the temporary file onto it", errno);
    published();
}

int OutputFile::commitKeepingOpen() {
    if (committed_) throw OutputError(printable(path_) + ": committed twice");
    if (toStdout_) throw OutputError("standard output: cannot be kept open");
    if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) fail("cannot write", errno);
    if (::rename(temp_.c_str(), path_.c_str()) != 0) fail("cannot rename the temporary file onto it", errno);
    published();
    const int fd = fd_;
    fd_ = -1;
    return fd;
}

std::string OutputFile::commitExchanging() {
    if (committed_) throw OutputError(printable(path_) + ": committed twice");
    if (toStdout_) throw OutputError("standard output: cannot exchange");
    syncAndClose();
    for (;;) {
#if defined(RENAME_EXCHANGE) && !defined(__EMSCRIPTEN__)
        // A link to what is there first: qemu's armhf renameat2 ignores the flag and renames.
        const std::string snapshot = temp_ + ".previous";
        const bool linked = ::link(path_.c_str(), snapshot.c_str()) == 0;
        if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) == 0) {
            const bool exchanged = ::access(temp_.c_str(), F_OK) == 0;  // it holds what was at the name
            std::string previous = exchanged ? temp_ : linked ? snapshot : "";
            if (exchanged && linked) ::unlink(snapshot.c_str());
            published();
            return previous;
        }
        if (linked) ::unlink(snapshot.c_str());
        if (errno == ENOENT) {  // nothing there yet: take the name unless another run just did
            if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, path_.c_str(), RENAME_NOREPLACE) == 0) {
                published();
                return "";
            }
            if (errno == EEXIST) continue;
        }
        if (errno != EINVAL && errno != ENOSYS) fail("cannot rename the temporary file onto it", errno);
#endif
        break;
    }
    // A file system (or an emulator: qemu's armhf) without renameat2's flags: the previous
    // file kept by a hard link under a name of this run's, then a plain rename. Not one step:
    // a run publishing in between leaves its file unclaimed (never a mixed one).
    std::string previous = temp_ + ".previous";
    if (::link(path_.c_str(), previous.c_str()) != 0) previous.clear();
    if (::rename(temp_.c_str(), path_.c_str()) != 0) {
        const int e = errno;
        if (!previous.empty()) ::unlink(previous.c_str());
        fail("cannot rename the temporary file onto it", e);
    }
    published();
    return previous;
}

// The data must be on disk before the name points at it, or a crash could leave an empty
// file under the final name (ext4 with delayed allocation).
void OutputFile::syncAndClose() {
    if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) fail("cannot write", errno);
    const int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0) fail("cannot write", errno);
}

// After the rename: nothing left to clean up, and the rename itself made durable (best
// effort: some file systems refuse a directory fsync).
void OutputFile::published() {
    temp_.clear();
    registered_.release();
    committed_ = true;
    const int dirFd = ::open(parentOf(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        (void)::fsync(dirFd);
        ::close(dirFd);
    }
}

void writeFileAtomically(const std::string& path, const void* data, size_t n, const OutputOptions& options) {
    OutputFile out = OutputFile::create(path, options);
    out.write(data, n);
    out.commit();
}

void flushStandardOutput() {
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout))
        throw OutputError(std::string("standard output: cannot write: ") + std::strerror(errno ? errno : EIO));
}

void writeStandardOutput(std::string_view bytes) {
    flushStandardOutput();
    if (!writeAll(STDOUT_FILENO, bytes.data(), bytes.size()))
        throw OutputError(std::string("standard output: cannot write: ") + std::strerror(errno));
}

uint64_t freeBytesFor(const std::string& path) {
#ifdef __EMSCRIPTEN__
    (void)path;
    return UINT64_MAX;
#else
    struct statvfs vfs {};
    if (::statvfs(parentOf(path).c_str(), &vfs) != 0) return UINT64_MAX;
    const uint64_t unit = vfs.f_frsize ? vfs.f_frsize : vfs.f_bsize;
    if (unit && uint64_t(vfs.f_bavail) > UINT64_MAX / unit) return UINT64_MAX;
    return uint64_t(vfs.f_bavail) * unit;
#endif
}

void requireFreeSpace(const std::string& path, uint64_t bytes) {
    if (isStdoutName(path)) return;
    const uint64_t free = freeBytesFor(path);
    if (free != UINT64_MAX && bytes > free)
        throw OutputError(printable(path) + ": needs " + std::to_string(bytes) + " bytes, the file system has " +
                          std::to_string(free) + " free");
}

}  // namespace stripview
