// The video layer of a build without FFmpeg (cmake -DSTRIPVIEW_WITH_VIDEO=OFF, for boards
// whose distribution has no FFmpeg for their architecture or no room for it): the same
// interface as video_encoder.cpp, every call refused with one line that says why, so the
// command line and the viewer link and run unchanged. CMake builds this file or
// video_encoder.cpp, never both.
#include "io/json_input.hpp"
#include "video/video_encoder.hpp"

namespace stripview {

namespace {

[[noreturn]] void refuse() { throw InputError(noVideoMessage()); }

}  // namespace

bool videoBuilt() { return false; }
const char* noVideoMessage() {
    return "this stripview was built without video (cmake -DSTRIPVIEW_WITH_VIDEO=OFF: no FFmpeg)";
}

VideoFormat videoFormatOf(const std::string&) { refuse(); }
const char* videoCodecName(VideoFormat) { refuse(); }
void checkVideoParams(VideoFormat, const VideoParams&) { refuse(); }

struct VideoEncoder::State {};
VideoEncoder::VideoEncoder(const std::string&, const VideoParams&) { refuse(); }
VideoEncoder::~VideoEncoder() = default;
void VideoEncoder::addFrame(const Image&) { refuse(); }
void VideoEncoder::finish() { refuse(); }
int VideoEncoder::framesAdded() const { return 0; }
VideoFormat VideoEncoder::format() const { return VideoFormat::Mp4; }

}  // namespace stripview
