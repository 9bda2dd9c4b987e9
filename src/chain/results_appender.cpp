#include "chain/results_appender.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "chain/results_encoding.hpp"
#include "chain/results_file.hpp"
#include "core/limits.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

// Refuses a path another appender holds (its flock), before this one replaces it.
void checkNotBeingAppended(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return;  // nothing there (or not ours to read: create() will say)
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);
    if (held) throw OutputError(printable(path) + ": another writer is appending to it");
}

}  // namespace

ResultsAppender::ResultsAppender(std::string path, ChainInfo chain, uint64_t capacity, const OutputOptions& options)
    : path_(std::move(path)), chain_(std::move(chain)), capacity_(capacity), options_(options) {
    if (capacity_ == 0 || capacity_ > limits::kMaxFrameCapacity)
        throw FormatError(printable(path_) + ": capacity " + std::to_string(capacity_) + " frames, must be 1 .. " +
                          std::to_string(limits::kMaxFrameCapacity));
    chain_.version = kResultsVersion;
    chain_.frameTimes = {0.0};  // a stand-in: validateChainInfo wants a frame
    validateChainInfo(chain_, printable(path_));
    checkOutputName(path_, options_);
    frameBytes_ = frameBytesOf(chain_);
}

ResultsAppender::~ResultsAppender() {
    if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::append(FrameSource& source, size_t k) {
    const std::string name = printable(path_);
    if (finished_) throw FormatError(name + ": finished: no frame can be appended");
    const ChainInfo& in = source.info();
    if (in.plateCount() != chain_.plateCount() || in.fieldCount() != chain_.fieldCount() ||
        in.bodyCount() != chain_.bodyCount() || in.bodiesHaveField != chain_.bodiesHaveField)
        throw FormatError(name + ": frame " + std::to_string(frames_) + ": the source has " +
                          std::to_string(in.plateCount()) + " plates, " + std::to_string(in.fieldCount()) +
                          " fields, " + std::to_string(in.bodyCount()) + " bodies; the file " +
                          std::to_string(chain_.plateCount()) + ", " + std::to_string(chain_.fieldCount()) + ", " +
                          std::to_string(chain_.bodyCount()));
    if (k >= in.frameCount()) throw std::out_of_range(name + ": the source has no frame " + std::to_string(k));
    const double t = in.frameTimes[k];
    if (!std::isfinite(t))
        throw FormatError(name + ": frame " + std::to_string(frames_) + ": time is " + exactNumber(t));
    if (frames_ > 0 && !(t > lastTime_))
        throw FormatError(name + ": frame " + std::to_string(frames_) + ": time " + exactNumber(t) + " is not after frame " +
                          std::to_string(frames_ - 1) + "'s " + exactNumber(lastTime_) + " (times must increase strictly)");
    if (frames_ >= capacity_)
        throw FormatError(name + ": frame " + std::to_string(frames_) + ": the file has room for " +
                          std::to_string(capacity_) + " frames (the capacity it was made with)");
    if (frames_ == 0) return publishFirst(source, k, t);

    std::string bytes;
    bytes.reserve(size_t(frameBytes_));
    encodeFrame(source, k, chain_, frames_, name, bytes);
    // The order a follower relies on: the frame, its time, then the count that publishes them.
    writeAt(headerBytes_ + frameBytes_ * frames_, bytes);
    writeAt(timesOffset_ + 8 * frames_, encodeTime(t));
    writeAt(kPublishedOffset, encodePublished(frames_ + 1, true));
    ++frames_;
    lastTime_ = t;
}

void ResultsAppender::publishFirst(FrameSource& source, size_t k, double t) {
    const std::string name = printable(path_);
    chain_.frameTimes = {t};
    std::string bytes = encodeHeader(chain_, capacity_, true, &timesOffset_);
    headerBytes_ = bytes.size();
    encodeFrame(source, k, chain_, 0, name, bytes);
    checkNotBeingAppended(path_);
    OutputFile out = OutputFile::create(path_, options_);
    out.write(bytes);
    fd_ = out.commitKeepingOpen();
    (void)::flock(fd_, LOCK_EX | LOCK_NB);  // tells a second appender this file is taken
    frames_ = 1;
    lastTime_ = t;
}

void ResultsAppender::finish() {
    if (finished_) return;
    if (fd_ < 0)
        throw FormatError(printable(path_) + ": no frame was appended (a results file has at least one)");
    writeAt(kPublishedOffset, encodePublished(frames_, false));
    if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS)
        throw OutputError(printable(path_) + ": cannot write: " + std::strerror(errno));
    finished_ = true;
}

void ResultsAppender::writeAt(uint64_t offset, const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t w = ::pwrite(fd_, bytes.data() + done, bytes.size() - done, off_t(offset + done));
        if (w < 0 && errno == EINTR) continue;
        if (w < 0) throw OutputError(printable(path_) + ": cannot write: " + std::strerror(errno));
        done += size_t(w);
    }
}

}  // namespace stripview
