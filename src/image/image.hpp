// RGBA8 images, PNG files, and the comparison golden-image tests use. No GL here.
//
// How to use:
//   Image img = target.readPixels();            // top-down rows, 4 bytes per pixel
//   std::vector<uint8_t> png = encodePng(img);  // the PNG bytes, in memory
//   writePng(img, "out/strip.png");             // encodePng + writeFileAtomically
//   Image expected = readPng("tests/golden/strip.png");
//   ImageDiff d = compareImages(expected, img, 2);   // a pixel differs if a channel is off by > 2
//   EXPECT_LE(d.differingPixels, 10);            // outlier budget
//   if (d.differingPixels > 10) writePng(d.diffImage, "strip.diff.png");
//
// Errors (unreadable file, a directory that does not exist, mismatched sizes, an Image whose
// rgba size is not width * height * 4) throw ImageError naming the path or the sizes.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/output_file.hpp"

namespace stripview {

struct ImageError : std::runtime_error {
    using runtime_error::runtime_error;
};

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // top-down rows, width * height * 4 bytes, no padding
};

// width x height filled with one colour.
Image makeImage(int width, int height, uint8_t r = 0, uint8_t g = 0, uint8_t b = 0,
                uint8_t a = 255);

// The 4 bytes of pixel (x, y), y = 0 the top row. No bounds check.
inline uint8_t* pixelAt(Image& img, int x, int y) {
    return img.rgba.data() + (static_cast<size_t>(y) * static_cast<size_t>(img.width) +
                              static_cast<size_t>(x)) * 4;
}
inline const uint8_t* pixelAt(const Image& img, int x, int y) {
    return img.rgba.data() + (static_cast<size_t>(y) * static_cast<size_t>(img.width) +
                              static_cast<size_t>(x)) * 4;
}

// The image as PNG file bytes. Throws ImageError for an invalid Image.
std::vector<uint8_t> encodePng(const Image& image);
// encodePng through the one write path (io/output_file.hpp): a unique temporary beside path,
// every write checked, renamed over path; "-" is standard output when options allow it.
// Throws ImageError for an invalid Image, or naming the path when it cannot be written.
void writePng(const Image& image, const std::string& path, const OutputOptions& options = {});
// The picture formats stripview writes, chosen by the output's extension (any case): .png,
// .jpg and .jpeg (JPEG, baseline, 4:2:0 at quality < 90 else 4:4:4 as stb writes it; alpha
// is dropped: a picture with a transparent background is composited over black).
enum class ImageFormat { Png, Jpeg };
// The format of `path` ("-", standard output, is PNG). Any other extension throws InputError
// "<option>: <path>: ... end the name in .png, .jpg or .jpeg" (before any work is done).
ImageFormat imageFormatOf(const std::string& path, const char* option = "-o");
constexpr int kDefaultJpegQuality = 92;
// The image as JPEG file bytes at quality 1..100 (std::invalid_argument otherwise).
std::vector<uint8_t> encodeJpeg(const Image& image, int quality = kDefaultJpegQuality);
// The image in the format of path's extension, through the one write path (as writePng).
void writeImage(const Image& image, const std::string& path, int jpegQuality = kDefaultJpegQuality,
                const OutputOptions& options = {});
// Any PNG, converted to RGBA8. Throws ImageError with the path and stb's reason.
Image readPng(const std::string& path);

struct ImageDiff {
    int differingPixels = 0;      // pixels whose largest channel difference > threshold
    int maxChannelDiff = 0;       // over all pixels and channels (alpha included)
    double meanChannelDiff = 0;   // mean |a - b| over all pixels and channels
    // Same size as the inputs, opaque. With d = the pixel's largest channel difference:
    // d == 0 grey (a's luminance / 4, r = g = b); 0 < d <= threshold yellow
    // (r = g = 128 + d / 2, b = 0); d > threshold red (r = 128 + d / 2, g = b = 0).
    Image diffImage;
};

// Throws ImageError when the sizes differ.
ImageDiff compareImages(const Image& a, const Image& b, int perPixelThreshold);

}  // namespace stripview
