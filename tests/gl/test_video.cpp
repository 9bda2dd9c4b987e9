// `stripview video` checked from the outside: ffprobe reads codec, size and the frame count,
// the ffmpeg command line (another decoder than ours) gives back frames that must match
// `stripview render` of the same view, the sweep starts at zoom 0, the tracked plate stays put
// on screen (its midpoint from the CPU core, projected with each frame's camera), and an
// interrupt or a failing write leaves nothing.
#include <gtest/gtest.h>

#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <map>
#include <sstream>
#include <thread>

#include "chain/demo_chain.hpp"
#include "core/strip.hpp"
#include "io/output_file.hpp"
#include "render/camera.hpp"
#include "image/image.hpp"
#include "support/run_process.hpp"
#include "video/video_encoder.hpp"
#include "viewer/chain_view.hpp"

namespace t = stripview::test;
using stripview::test::runStripview;
using stripview::test::shellQuote;
using stripview::test::TempDir;

namespace {

// The demo chain seen from the iso fit of its first frame, given explicitly so that a video
// frame at any time and `render --time` of it share the camera.
const std::string kCam = "cam=0.298,-0.362,0.484,0.129,0,0.00075,0,0,1";

// A decoded frame matches a render when the mean channel difference is at most this and at
// most this share of pixels differs by more than 24 in a channel (H.264 4:2:0 at crf 18: the
// chroma of sharp edges, the legend's text). Measured: mean 0.62, 0.84% at 640x360; the
// frame 0.1 s off: mean 1.53, 3.9%.
constexpr double kMaxMeanDiff = 1.0;
constexpr double kMaxShareOver24 = 0.02;

std::map<std::string, std::string> probe(const std::string& video) {
    const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=codec_name,width,height,nb_read_frames -show_entries format=duration "
                            "-of default=noprint_wrappers=1 " + shellQuote(video) + " 2>&1";
    std::map<std::string, std::string> r;
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    char line[512];
    while (std::fgets(line, sizeof line, p)) {
        std::string s = line;
        while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
        const size_t eq = s.find('=');
        if (eq != std::string::npos) r[s.substr(0, eq)] = s.substr(eq + 1);
    }
    pclose(p);
    return r;
}

// Frame n of the video as ffmpeg decodes it.
stripview::Image decodeFrame(const std::string& video, int n, const std::string& png) {
    const std::string cmd = "ffmpeg -v error -y -i " + shellQuote(video) + " -vf 'select=eq(n\\," + std::to_string(n) +
                            ")' -frames:v 1 -vsync 0 " + shellQuote(png);
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return stripview::readPng(png);
}

struct Match {
    double mean = 0, share = 0;
};
Match compare(const stripview::Image& a, const stripview::Image& b) {
    const stripview::ImageDiff d = stripview::compareImages(a, b, 24);
    return {d.meanChannelDiff, double(d.differingPixels) / (double(a.width) * a.height)};
}

void expectVideoRefused(const t::ProcessResult& r, const std::string& part) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// "frame 3: time 0.3, zoom -, cam ex,ey,ez,tx,ty,tz,ux,uy,uz,fov" lines of --verbose.
struct FrameCamera {
    double time = 0;
    stripview::Camera camera;
};
std::vector<FrameCamera> frameCameras(const std::string& err) {
    std::vector<FrameCamera> r;
    std::istringstream in(err);
    std::string line;
    while (std::getline(in, line)) {
        FrameCamera f;
        double c[10];
        int n = 0;
        char zoom[32];
        if (std::sscanf(line.c_str(), "frame %d: time %lf, zoom %31[^,], cam %lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &n,
                        &f.time, zoom, &c[0], &c[1], &c[2], &c[3], &c[4], &c[5], &c[6], &c[7], &c[8], &c[9]) != 13)
            continue;
        f.camera.eye = {c[0], c[1], c[2]};
        f.camera.target = {c[3], c[4], c[5]};
        f.camera.up = {c[6], c[7], c[8]};
        f.camera.fovY = c[9];
        r.push_back(f);
    }
    return r;
}

// Where plate `p`'s chord midpoint (the CPU core, at zoom 100 as drawn) lands in pixels.
glm::dvec2 projectedMidpoint(const stripview::Camera& cam, double time, size_t p, int width, int height) {
    using namespace stripview;
    static DemoChain chain{DemoParams{}};
    static const std::vector<SceneMesh> meshes = plateMeshes(chain.info(), "default");
    std::vector<StripState> states;
    chain.statesAt(time, states);
    const StripFrame<double> f = prepareStrip(states[p], meshes[chain.info().plateType[p]].l, 100);
    const glm::mat4 vp = projectionMatrix(cam, double(width) / height) * viewMatrix(cam, cam.target);
    const glm::vec4 clip = vp * glm::vec4(glm::vec3(f.M - cam.target), 1.0f);
    return {(clip.x / clip.w + 1) * 0.5 * width, (1 - clip.y / clip.w) * 0.5 * height};
}

}  // namespace

TEST(VideoCli, EachFormatHasItsCodecSizeAndFpsTimesDurationFrames) {
    TempDir d;
    // 0.5 s of simulation at speed 0.5 is 1 s of video: 12 frames at 12 fps.
    const std::pair<const char*, const char*> formats[] = {{"a.mp4", "h264"}, {"a.webm", "vp9"}, {"a.gif", "gif"}};
    for (const auto& [name, codec] : formats) {
        SCOPED_TRACE(name);
        const auto r = runStripview("video -o " + shellQuote(d / name) +
                                    " --width 240 --height 136 --fps 12 --from 0.25 --to 0.75 --speed 0.5", "", 300);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
        std::map<std::string, std::string> p = probe(d / name);
        EXPECT_EQ(p["codec_name"], codec);
        EXPECT_EQ(p["width"], "240");
        EXPECT_EQ(p["height"], "136");
        EXPECT_EQ(p["nb_read_frames"], "12");
        // GIF delays are whole hundredths of a second: 1/12 s frames end within one of them.
        EXPECT_NEAR(std::atof(p["duration"].c_str()), 1.0, std::string(codec) == "gif" ? 0.0101 : 1e-3) << p["duration"];
    }
    EXPECT_EQ(d.names(), (std::set<std::string>{"a.gif", "a.mp4", "a.webm"}));  // no temporaries left
}

TEST(VideoCli, AFrameDecodedAtTimeTMatchesRenderAtT) {
    TempDir d;
    const std::string mp4 = d / "m.mp4";
    // Frames at t = 0, 0.1, 0.2.
    auto r = runStripview("video -o " + shellQuote(mp4) + " --width 640 --height 360 --fps 10 --from 0 --to 0.3 --state " +
                          shellQuote(kCam), "", 300);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* time : {"0.1", "0.2"}) {
        r = runStripview(std::string("render --time ") + time + " --width 640 --height 360 --state " + shellQuote(kCam) +
                         " -o " + shellQuote(d / (std::string(time) + ".png")));
        ASSERT_EQ(r.status, 0) << r.err;
    }
    const stripview::Image frame1 = decodeFrame(mp4, 1, d / "f1.png");
    const Match same = compare(stripview::readPng(d / "0.1.png"), frame1);
    EXPECT_LE(same.mean, kMaxMeanDiff);
    EXPECT_LE(same.share, kMaxShareOver24);
    // The control: the same frame against the render 0.1 s later is out of the threshold.
    const Match other = compare(stripview::readPng(d / "0.2.png"), frame1);
    EXPECT_TRUE(other.mean > kMaxMeanDiff || other.share > kMaxShareOver24) << other.mean << " " << other.share;
    const Match last = compare(stripview::readPng(d / "0.2.png"), decodeFrame(mp4, 2, d / "f2.png"));
    EXPECT_LE(last.mean, kMaxMeanDiff);
    EXPECT_LE(last.share, kMaxShareOver24);
}

TEST(VideoCli, TheZoomSweepStartsAtZoomZeroAndReachesK) {
    TempDir d;
    const std::string mp4 = d / "s.mp4";
    // 4 frames: zoom 0, 150, 300, 150 at t = 0.5.
    auto r = runStripview("video --sweep-zoom 0:300 --time 0.5 --duration 1 --fps 4 --width 480 --height 270 -v --state " +
                          shellQuote(kCam) + " -o " + shellQuote(mp4), "", 300);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("frame 0: time 0.5, zoom 0,"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("frame 2: time 0.5, zoom 300,"), std::string::npos) << r.err;
    EXPECT_EQ(probe(mp4)["nb_read_frames"], "4");
    for (const char* zoom : {"0", "300"}) {
        r = runStripview(std::string("render --time 0.5 --zoom ") + zoom + " --width 480 --height 270 --state " +
                         shellQuote(kCam) + " -o " + shellQuote(d / (std::string("z") + zoom + ".png")));
        ASSERT_EQ(r.status, 0) << r.err;
    }
    const stripview::Image zero = stripview::readPng(d / "z0.png"), k = stripview::readPng(d / "z300.png");
    const stripview::Image first = decodeFrame(mp4, 0, d / "f0.png"), middle = decodeFrame(mp4, 2, d / "f2.png");
    const Match atZero = compare(zero, first), atK = compare(k, middle), control = compare(k, first);
    EXPECT_LE(atZero.mean, kMaxMeanDiff);
    EXPECT_LE(atZero.share, kMaxShareOver24);
    EXPECT_LE(atK.mean, kMaxMeanDiff);
    EXPECT_LE(atK.share, kMaxShareOver24);
    EXPECT_TRUE(control.mean > kMaxMeanDiff || control.share > kMaxShareOver24) << control.mean << " " << control.share;
}

TEST(VideoCli, ATrackedPlateStaysWithinAPixel) {
    TempDir d;
    constexpr int kW = 320, kH = 180;
    constexpr size_t kPlate = 5;
    for (const char* follow : {"", " --track-position"}) {
        SCOPED_TRACE(follow);
        const auto r = runStripview("video -v --track 5" + std::string(follow) + " --width 320 --height 180 --fps 10 -o " +
                                    shellQuote(d / "t.webm"), "", 300);
        ASSERT_EQ(r.status, 0) << r.err;
        const std::vector<FrameCamera> cams = frameCameras(r.err);
        ASSERT_EQ(cams.size(), 20u) << r.err;  // the demo's 0 .. 1.983 s at speed 1, 10 fps
        const glm::dvec2 first = projectedMidpoint(cams[0].camera, cams[0].time, kPlate, kW, kH);
        double worst = 0, untracked = 0, turned = 0;
        const glm::dvec3 view0 = glm::normalize(cams[0].camera.target - cams[0].camera.eye);
        for (const FrameCamera& f : cams) {
            worst = std::max(worst, glm::length(projectedMidpoint(f.camera, f.time, kPlate, kW, kH) - first));
            // The control: the camera of frame 0 held, the plate runs through the picture.
            untracked = std::max(untracked, glm::length(projectedMidpoint(cams[0].camera, f.time, kPlate, kW, kH) - first));
            turned = std::max(turned, glm::length(glm::normalize(f.camera.target - f.camera.eye) - view0));
        }
        EXPECT_LT(worst, 1.0);
        std::printf("tracked midpoint: within %.3g px; untracked it moves %.1f px\n", worst, untracked);
        EXPECT_GT(untracked, 50.0);
        if (*follow) {
            EXPECT_LT(turned, 1e-9);  // the midpoint only: the view direction never turns
        }
        else EXPECT_GT(turned, 0.1);           // the chord frame: it turns round the pulleys
    }
}

TEST(VideoCli, BadOptionsAreOneLineAndWriteNothing) {
    TempDir d;
    const std::string mp4 = shellQuote(d / "x.mp4");
    const std::pair<std::string, const char*> cases[] = {
        {"-o " + shellQuote(d / "x.avi"), "expected a .mp4 (H.264), .webm (VP9) or .gif"},
        {"--width 321 -o " + mp4, "needs an even width and height"},
        {"--sweep-zoom 2:5 -o " + mp4, "--sweep-zoom: expected 0:K"},
        {"--sweep-zoom 0:10 --from 0.5 -o " + mp4, "--sweep-zoom: holds one time"},
        {"--from 5 -o " + mp4, "--from: 5 s is outside the chain's times 0 .. 1.98"},
        {"--from 1 --to 0.5 -o " + mp4, "--to: must be after --from"},
        {"--time 0.3 -o " + mp4, "--time: a video runs over --from .. --to"},
        {"--track 99999 -o " + mp4, "--track: plate 99999 is past the last plate 999"},
        {"--zoom big -o " + mp4, "--zoom: expected a factor"},
        {"--speed 0 -o " + mp4, "--speed: expected 0 < speed"},
    };
    for (const auto& [args, message] : cases) {
        SCOPED_TRACE(args);
        expectVideoRefused(runStripview("video " + args), message);
    }
    EXPECT_TRUE(d.names().empty());
}

TEST(VideoCli, AnInterruptLeavesNothing) {
    TempDir d;
    const t::Background b = t::startStripview("video -o " + shellQuote(d / "big.mp4"));  // minutes at 1280x720
    bool started = false;
    for (int i = 0; i < 6000 && !started; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        started = !d.names().empty();
    }
    ASSERT_TRUE(started) << "the temporary never appeared";
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ::kill(b.pid, SIGINT);
    const t::Measured m = t::finish(b, 60);
    EXPECT_EQ(m.result.status, 130) << m.result.err;
    EXPECT_TRUE(d.names().empty()) << *d.names().begin();
}

namespace {

long gWritten = 0;
long failAfter64k(int fd, const void* data, size_t n) {
    if (gWritten + long(n) > 65536) {
        errno = ENOSPC;
        return -1;
    }
    gWritten += long(n);
    return long(::write(fd, data, n));
}

}  // namespace

TEST(VideoEncoder, AFailingWriteIsOneErrorAndLeavesNothing) {
    using namespace stripview;
    for (const char* name : {"w.mp4", "w.webm", "w.gif"}) {
        SCOPED_TRACE(name);
        TempDir d;
        gWritten = 0;
        setWriteCallForTesting(failAfter64k);
        std::string error;
        try {
            VideoEncoder enc(d / name, {256, 256, 10, 0});
            Image img = makeImage(256, 256);
            uint32_t x = 1;
            for (int f = 0; f < 30; ++f) {  // noise: incompressible, far more than 64 KiB
                for (uint8_t& c : img.rgba) c = uint8_t((x = x * 1664525u + 1013904223u) >> 24);
                enc.addFrame(img);
            }
            enc.finish();
        } catch (const OutputError& e) {
            error = e.what();
        }
        setWriteCallForTesting(nullptr);
        EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos);
        EXPECT_TRUE(d.names().empty()) << *d.names().begin();
    }
}

TEST(VideoEncoder, FramesOfTheWrongSizeAreRefused) {
    using namespace stripview;
    TempDir d;
    VideoEncoder enc(d / "x.mp4", {64, 64, 10, -1});
    EXPECT_THROW(enc.addFrame(makeImage(32, 64)), ImageError);
    EXPECT_THROW(enc.finish(), VideoError);  // no frames
}
