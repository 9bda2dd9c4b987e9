// A video file from RGBA frames, encoded with Debian's FFmpeg libraries: H.264 (libx264) in
// MP4, VP9 (libvpx-vp9) in WebM, or an animated GIF (a palette per frame, from libavfilter's
// palettegen/paletteuse). Native only: the browser records with WebCodecs instead.
//
// How to use:
//   VideoEncoder enc("run.mp4", {1280, 720, 30});   // format from the extension; a temporary
//   for (...) enc.addFrame(image);                  // top-down RGBA, width x height
//   enc.finish();                                   // flush, trailer, rename onto run.mp4
//   // destroyed without finish() (an exception, Ctrl-C): nothing is left on disk
//
// Every byte goes through io/output_file.hpp's OutputFile (unique temporary beside the name,
// registered for interrupt cleanup, every write checked, renamed at the end), so a full disk
// or a failing write is an OutputError naming the output and the temporary is removed.
// Bad parameters (unknown extension, odd size for H.264/VP9) are InputError; an FFmpeg
// failure is VideoError, one line with FFmpeg's reason.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "image/image.hpp"

namespace stripview {

struct VideoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// False in a build without the video layer (cmake -DSTRIPVIEW_WITH_VIDEO=OFF: no FFmpeg, as
// board builds have it; src/video/no_video.cpp): every function below then throws
// InputError(noVideoMessage()), so `stripview video` and the viewer's record key say so.
bool videoBuilt();
// "this stripview was built without video (STRIPVIEW_WITH_VIDEO=OFF: no FFmpeg)".
const char* noVideoMessage();

enum class VideoFormat { Mp4, Webm, Gif };

// By the output's extension (.mp4, .webm, .gif, any case); throws InputError naming them.
VideoFormat videoFormatOf(const std::string& path);
// "h264", "vp9", "gif": the codec name ffprobe reports.
const char* videoCodecName(VideoFormat f);

struct VideoParams {
    int width = 1280, height = 720;
    int fps = 30;
    // Quality: libx264's and libvpx's constant rate factor (lower is better; -1 the default of
    // each: 18 for H.264, 30 for VP9). GIF ignores it.
    int crf = -1;
};

// A GIF's frames last whole hundredths of a second, so it plays at most 100 frames a second.
constexpr int kMaxGifFps = 100;

// Throws InputError when `p` cannot be encoded in `f` (H.264 and VP9 in 4:2:0 need an even
// width and height; sizes 16..16384; fps 1..240, a GIF's 1..kMaxGifFps).
void checkVideoParams(VideoFormat f, const VideoParams& p);

class VideoEncoder {
public:
    // Checks the name and the parameters, creates the temporary, opens the codec.
    VideoEncoder(const std::string& path, const VideoParams& params);
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    // One frame, shown for 1 / fps seconds. Throws ImageError for a wrong size.
    void addFrame(const Image& rgba);
    // Flushes the codec, writes the trailer and renames the file into place.
    void finish();

    int framesAdded() const;
    VideoFormat format() const;

private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace stripview
