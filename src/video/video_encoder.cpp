#include "video/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>

#include "io/json_input.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview {

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string averror(int code) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
    av_strerror(code, buf, sizeof buf);
    return buf;
}

// RAII for the FFmpeg objects, each freed by its own function.
struct FreeCodec { void operator()(AVCodecContext* c) const { avcodec_free_context(&c); } };
struct FreeFrame { void operator()(AVFrame* f) const { av_frame_free(&f); } };
struct FreePacket { void operator()(AVPacket* p) const { av_packet_free(&p); } };
struct FreeSws { void operator()(SwsContext* s) const { sws_freeContext(s); } };
struct FreeGraph { void operator()(AVFilterGraph* g) const { avfilter_graph_free(&g); } };
struct FreeFormat { void operator()(AVFormatContext* f) const { avformat_free_context(f); } };
struct FreeIo {
    void operator()(AVIOContext* io) const {
        av_freep(&io->buffer);
        avio_context_free(&io);
    }
};
struct FreeInOut { void operator()(AVFilterInOut* io) const { avfilter_inout_free(&io); } };

constexpr int kIoBufferBytes = 1 << 16;

}  // namespace

bool videoBuilt() { return true; }
const char* noVideoMessage() { return ""; }

VideoFormat videoFormatOf(const std::string& path) {
    const size_t dot = path.find_last_of('.');
    const std::string ext = dot == std::string::npos ? "" : lower(path.substr(dot));
    if (ext == ".mp4") return VideoFormat::Mp4;
    if (ext == ".webm") return VideoFormat::Webm;
    if (ext == ".gif") return VideoFormat::Gif;
    throw InputError(printable(path) + ": expected a .mp4 (H.264), .webm (VP9) or .gif output");
}

const char* videoCodecName(VideoFormat f) {
    return f == VideoFormat::Mp4 ? "h264" : f == VideoFormat::Webm ? "vp9" : "gif";
}

void checkVideoParams(VideoFormat f, const VideoParams& p) {
    if (p.width < 16 || p.width > 16384 || p.height < 16 || p.height > 16384)
        throw InputError("--width/--height: a video is 16..16384 pixels each way, got " + std::to_string(p.width) +
                         "x" + std::to_string(p.height));
    if (f != VideoFormat::Gif && (p.width % 2 || p.height % 2))
        throw InputError(std::string("--width/--height: ") + videoCodecName(f) +
                         " (4:2:0) needs an even width and height, got " + std::to_string(p.width) + "x" +
                         std::to_string(p.height));
    if (p.fps < 1 || p.fps > 240) throw InputError("--fps: expected 1..240, got " + std::to_string(p.fps));
    // A GIF's frame delay is whole hundredths of a second: above 100 fps it would be 0.
    if (f == VideoFormat::Gif && p.fps > kMaxGifFps)
        throw InputError("--fps: a .gif is 1.." + std::to_string(kMaxGifFps) +
                         " frames per second (its frame delays are hundredths of a second), got " + std::to_string(p.fps));
    if (p.crf != -1 && (p.crf < 0 || p.crf > 63)) throw InputError("--crf: expected 0..63, got " + std::to_string(p.crf));
}

struct VideoEncoder::State {
    VideoFormat format = VideoFormat::Mp4;
    VideoParams params;
    std::string path;
    std::optional<OutputFile> out;
    std::string ioError;  // what the OutputFile threw inside an FFmpeg callback
    std::unique_ptr<AVIOContext, FreeIo> io;
    std::unique_ptr<AVFormatContext, FreeFormat> fmt;
    std::unique_ptr<AVCodecContext, FreeCodec> codec;
    AVStream* stream = nullptr;  // owned by fmt
    std::unique_ptr<AVFrame, FreeFrame> frame;     // what the codec takes (YUV 4:2:0)
    std::unique_ptr<AVFrame, FreeFrame> filtered;  // GIF: a palette frame out of the graph
    std::unique_ptr<AVPacket, FreePacket> packet;
    std::unique_ptr<SwsContext, FreeSws> sws;
    std::unique_ptr<AVFilterGraph, FreeGraph> graph;
    AVFilterContext* source = nullptr;  // owned by graph
    AVFilterContext* sink = nullptr;
    int frames = 0;
    bool finished = false;

    [[noreturn]] void fail(const std::string& what, int code) {
        if (!ioError.empty()) throw OutputError(ioError);
        throw VideoError(printable(path) + ": " + what + ": " + averror(code));
    }
    void check(int code, const char* what) {
        if (code < 0) fail(what, code);
    }

    static int writePacket(void* opaque, uint8_t* data, int size) {
        State& s = *static_cast<State*>(opaque);
        try {
            s.out->write(data, size_t(size));
            return size;
        } catch (const std::exception& e) {
            if (s.ioError.empty()) s.ioError = e.what();
            return AVERROR(EIO);
        }
    }
    static int64_t seekTo(void* opaque, int64_t offset, int whence) {
        State& s = *static_cast<State*>(opaque);
        if (whence & AVSEEK_SIZE) return AVERROR(ENOSYS);
        try {
            return s.out->seek(offset, whence & ~AVSEEK_FORCE);
        } catch (const std::exception& e) {
            if (s.ioError.empty()) s.ioError = e.what();
            return AVERROR(EIO);
        }
    }

    void openOutput() {
        const char* muxer = format == VideoFormat::Mp4 ? "mp4" : format == VideoFormat::Webm ? "webm" : "gif";
        AVFormatContext* f = nullptr;
        check(avformat_alloc_output_context2(&f, nullptr, muxer, nullptr), "no muxer");
        fmt.reset(f);
        auto* buffer = static_cast<unsigned char*>(av_malloc(kIoBufferBytes));
        if (!buffer) throw std::bad_alloc();
        io.reset(avio_alloc_context(buffer, kIoBufferBytes, 1, this, nullptr, writePacket, seekTo));
        if (!io) {
            av_free(buffer);
            throw std::bad_alloc();
        }
        fmt->pb = io.get();
        fmt->flags |= AVFMT_FLAG_CUSTOM_IO;
    }

    void openCodec() {
        const char* name = format == VideoFormat::Mp4 ? "libx264" : format == VideoFormat::Webm ? "libvpx-vp9" : "gif";
        const AVCodec* c = avcodec_find_encoder_by_name(name);
        if (!c) throw VideoError(std::string("this FFmpeg has no ") + name + " encoder (Debian's libavcodec59 has)");
        codec.reset(avcodec_alloc_context3(c));
        if (!codec) throw std::bad_alloc();
        codec->width = params.width;
        codec->height = params.height;
        codec->time_base = {1, params.fps};
        codec->framerate = {params.fps, 1};
        codec->sample_aspect_ratio = {1, 1};
        AVDictionary* opts = nullptr;
        if (format == VideoFormat::Gif) {
            codec->pix_fmt = AV_PIX_FMT_PAL8;
        } else {
            codec->pix_fmt = AV_PIX_FMT_YUV420P;
            codec->gop_size = 2 * params.fps;  // a key frame every 2 s: players can seek
            // BT.709, limited range, said in the stream so a decoder converts back the same way.
            codec->colorspace = AVCOL_SPC_BT709;
            codec->color_primaries = AVCOL_PRI_BT709;
            codec->color_trc = AVCOL_TRC_BT709;
            codec->color_range = AVCOL_RANGE_MPEG;
            const int crf = params.crf >= 0 ? params.crf : format == VideoFormat::Mp4 ? 18 : 30;
            av_dict_set_int(&opts, "crf", crf, 0);
            if (format == VideoFormat::Webm) {
                codec->bit_rate = 0;  // constant quality: crf alone
                av_dict_set(&opts, "deadline", "good", 0);
                av_dict_set(&opts, "cpu-used", "4", 0);
                av_dict_set(&opts, "row-mt", "1", 0);
            }
        }
        if (fmt->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        const int rc = avcodec_open2(codec.get(), c, &opts);
        av_dict_free(&opts);
        check(rc, "cannot open the encoder");
        stream = avformat_new_stream(fmt.get(), nullptr);
        if (!stream) throw std::bad_alloc();
        stream->time_base = codec->time_base;
        stream->avg_frame_rate = codec->framerate;
        check(avcodec_parameters_from_context(stream->codecpar, codec.get()), "codec parameters");
    }

    void openConversion() {
        frame.reset(av_frame_alloc());
        filtered.reset(av_frame_alloc());
        packet.reset(av_packet_alloc());
        if (!frame || !filtered || !packet) throw std::bad_alloc();
        if (format == VideoFormat::Gif) return openPaletteGraph();
        frame->format = AV_PIX_FMT_YUV420P;
        frame->width = params.width;
        frame->height = params.height;
        check(av_frame_get_buffer(frame.get(), 0), "frame buffer");
        sws.reset(sws_getContext(params.width, params.height, AV_PIX_FMT_RGBA, params.width, params.height,
                                 AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP,
                                 nullptr, nullptr, nullptr));
        if (!sws) throw VideoError("swscale: cannot convert RGBA to YUV 4:2:0");
        const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
        sws_setColorspaceDetails(sws.get(), bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    }

    // GIF: 256 colours a frame, each frame's palette its own (palettegen stats_mode=single,
    // paletteuse new=1), so colour maps and the legend keep their colours.
    void openPaletteGraph() {
        graph.reset(avfilter_graph_alloc());
        if (!graph) throw std::bad_alloc();
        char args[256];
        std::snprintf(args, sizeof args, "video_size=%dx%d:pix_fmt=%d:time_base=1/%d:pixel_aspect=1/1", params.width,
                      params.height, int(AV_PIX_FMT_RGBA), params.fps);
        check(avfilter_graph_create_filter(&source, avfilter_get_by_name("buffer"), "in", args, nullptr, graph.get()),
              "filter source");
        check(avfilter_graph_create_filter(&sink, avfilter_get_by_name("buffersink"), "out", nullptr, nullptr,
                                           graph.get()),
              "filter sink");
        const AVPixelFormat pal8[] = {AV_PIX_FMT_PAL8, AV_PIX_FMT_NONE};
        check(av_opt_set_int_list(sink, "pix_fmts", pal8, AV_PIX_FMT_NONE, AV_OPT_SEARCH_CHILDREN), "filter format");
        std::unique_ptr<AVFilterInOut, FreeInOut> outputs(avfilter_inout_alloc()), inputs(avfilter_inout_alloc());
        if (!outputs || !inputs) throw std::bad_alloc();
        outputs->name = av_strdup("in");
        outputs->filter_ctx = source;
        inputs->name = av_strdup("out");
        inputs->filter_ctx = sink;
        AVFilterInOut* in = inputs.release();
        AVFilterInOut* out = outputs.release();
        const int rc = avfilter_graph_parse_ptr(
            graph.get(), "split[a][b];[a]palettegen=stats_mode=single:reserve_transparent=0[p];[b][p]paletteuse=new=1",
            &in, &out, nullptr);
        avfilter_inout_free(&in);
        avfilter_inout_free(&out);
        check(rc, "palette filters");
        check(avfilter_graph_config(graph.get(), nullptr), "palette filters");
    }

    void writePackets() {
        for (;;) {
            const int rc = avcodec_receive_packet(codec.get(), packet.get());
            if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
            check(rc, "cannot encode");
            av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            check(av_interleaved_write_frame(fmt.get(), packet.get()), "cannot write");
        }
    }

    void encode(AVFrame* f) {
        check(avcodec_send_frame(codec.get(), f), "cannot encode");
        writePackets();
    }

    // GIF: what the palette graph has ready goes to the codec.
    void drainGraph() {
        for (;;) {
            const int rc = av_buffersink_get_frame(sink, filtered.get());
            if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
            check(rc, "palette filters");
            filtered->pts = av_rescale_q(filtered->pts, av_buffersink_get_time_base(sink), codec->time_base);
            encode(filtered.get());
            av_frame_unref(filtered.get());
        }
    }
};

VideoEncoder::VideoEncoder(const std::string& path, const VideoParams& params) : s_(std::make_unique<State>()) {
    State& s = *s_;
    av_log_set_level(AV_LOG_QUIET);  // failures come back as codes, reported in one line
    s.format = videoFormatOf(path);
    s.params = params;
    s.path = path;
    checkVideoParams(s.format, params);
    s.out.emplace(OutputFile::create(path));
    s.openOutput();
    s.openCodec();
    s.openConversion();
    s.check(avformat_write_header(s.fmt.get(), nullptr), "cannot write the header");
}

VideoEncoder::~VideoEncoder() = default;  // unfinished: the OutputFile removes the temporary

int VideoEncoder::framesAdded() const { return s_->frames; }
VideoFormat VideoEncoder::format() const { return s_->format; }

void VideoEncoder::addFrame(const Image& image) {
    State& s = *s_;
    if (s.finished) throw VideoError(printable(s.path) + ": frame after finish");
    if (image.width != s.params.width || image.height != s.params.height ||
        image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
        throw ImageError("video frame: " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         ", the video is " + std::to_string(s.params.width) + "x" + std::to_string(s.params.height));
    const uint8_t* rows[1] = {image.rgba.data()};
    const int stride[1] = {image.width * 4};
    if (s.format == VideoFormat::Gif) {
        std::unique_ptr<AVFrame, FreeFrame> in(av_frame_alloc());
        if (!in) throw std::bad_alloc();
        in->format = AV_PIX_FMT_RGBA;
        in->width = image.width;
        in->height = image.height;
        in->pts = s.frames;
        s.check(av_frame_get_buffer(in.get(), 0), "frame buffer");
        av_image_copy(in->data, in->linesize, rows, stride, AV_PIX_FMT_RGBA, image.width, image.height);
        s.check(av_buffersrc_add_frame_flags(s.source, in.get(), AV_BUFFERSRC_FLAG_KEEP_REF), "palette filters");
        s.drainGraph();
    } else {
        s.check(av_frame_make_writable(s.frame.get()), "frame buffer");
        sws_scale(s.sws.get(), rows, stride, 0, image.height, s.frame->data, s.frame->linesize);
        s.frame->pts = s.frames;
        s.encode(s.frame.get());
    }
    ++s.frames;
}

void VideoEncoder::finish() {
    State& s = *s_;
    if (s.finished) throw VideoError(printable(s.path) + ": finished twice");
    if (s.frames == 0) throw VideoError(printable(s.path) + ": no frames");
    if (s.format == VideoFormat::Gif) {
        s.check(av_buffersrc_add_frame_flags(s.source, nullptr, 0), "palette filters");
        s.drainGraph();
    }
    s.encode(nullptr);
    s.check(av_write_trailer(s.fmt.get()), "cannot write the trailer");
    avio_flush(s.io.get());
    if (s.io->error < 0) s.fail("cannot write", s.io->error);
    s.out->commit();
    s.finished = true;
}

}  // namespace stripview
