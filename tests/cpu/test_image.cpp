// Images without GL: PNG round trip, failure leaves no file, compareImages counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include <unistd.h>

#include "image/image.hpp"
#include "io/json_input.hpp"
#include "support/temp_dir.hpp"

using namespace stripview;
namespace fs = std::filesystem;

namespace {

Image gradient(int w, int h) {
    Image img = makeImage(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            uint8_t* p = pixelAt(img, x, y);
            p[0] = static_cast<uint8_t>(x * 255 / (w - 1));
            p[1] = static_cast<uint8_t>(y * 255 / (h - 1));
            p[2] = static_cast<uint8_t>((x * 7 + y * 13) & 255);
            p[3] = static_cast<uint8_t>(255 - x);  // alpha must survive too
        }
    }
    return img;
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const ImageError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(Image, MakeImageFillsEveryPixel) {
    const Image img = makeImage(3, 2, 10, 20, 30, 40);
    ASSERT_EQ(img.rgba.size(), 3u * 2u * 4u);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            const uint8_t* p = pixelAt(img, x, y);
            EXPECT_EQ(p[0], 10);
            EXPECT_EQ(p[1], 20);
            EXPECT_EQ(p[2], 30);
            EXPECT_EQ(p[3], 40);
        }
}

TEST(Image, PngRoundTripIsExactAndLeavesNoTmp) {
    const test::TempDir dir;
    const Image img = gradient(37, 21);  // odd width: no row padding may creep in
    const std::string path = dir / "g.png";
    writePng(img, path);
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    const Image back = readPng(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 21);
    EXPECT_EQ(back.rgba, img.rgba);
}

TEST(Image, WritePngReplacesAnExistingFile) {
    const test::TempDir dir;
    const std::string path = dir / "r.png";
    writePng(makeImage(2, 2, 1, 2, 3), path);
    writePng(makeImage(4, 3, 9, 8, 7), path);
    const Image back = readPng(path);
    EXPECT_EQ(back.width, 4);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.rgba[0], 9);
}

TEST(Image, WritePngIntoAMissingDirectoryThrowsAndLeavesNothing) {
    const test::TempDir dir;
    const fs::path missing = dir / "no_such_dir";
    const std::string path = (missing / "x.png").string();
    const std::string e = errorOf([&] { writePng(makeImage(2, 2), path); });
    EXPECT_NE(e.find(path), std::string::npos) << e;
    EXPECT_FALSE(fs::exists(missing));
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(Image, WritePngRejectsAnInconsistentImage) {
    const test::TempDir dir;
    Image bad = makeImage(2, 2);
    bad.rgba.pop_back();
    const std::string path = dir / "bad.png";
    EXPECT_NE(errorOf([&] { writePng(bad, path); }).find("invalid image"), std::string::npos);
    EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(Image, ReadPngNamesThePathOnFailure) {
    const test::TempDir dir;
    const std::string missing = dir / "absent.png";
    EXPECT_NE(errorOf([&] { readPng(missing); }).find(missing), std::string::npos);
    const std::string notPng = dir / "text.png";
    FILE* f = std::fopen(notPng.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("not a png", f);
    std::fclose(f);
    EXPECT_NE(errorOf([&] { readPng(notPng); }).find(notPng), std::string::npos);
}

TEST(Image, CompareIdenticalImages) {
    const Image a = gradient(8, 8);
    const ImageDiff d = compareImages(a, a, 0);
    EXPECT_EQ(d.differingPixels, 0);
    EXPECT_EQ(d.maxChannelDiff, 0);
    EXPECT_EQ(d.meanChannelDiff, 0.0);
    ASSERT_EQ(d.diffImage.width, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const uint8_t* p = pixelAt(d.diffImage, x, y);
            EXPECT_EQ(p[0], p[1]);
            EXPECT_EQ(p[1], p[2]);
            EXPECT_EQ(p[3], 255);
        }
}

TEST(Image, CompareCountsOutliersAboveTheThreshold) {
    const Image a = makeImage(10, 5, 100, 100, 100, 255);
    Image b = a;
    pixelAt(b, 1, 1)[0] = 102;  // d = 2: within threshold 3
    pixelAt(b, 2, 1)[1] = 103;  // d = 3: within (threshold is inclusive)
    pixelAt(b, 3, 4)[2] = 104;  // d = 4: outlier
    pixelAt(b, 9, 0)[3] = 0;    // d = 255 in alpha: outlier
    const ImageDiff d = compareImages(a, b, 3);
    EXPECT_EQ(d.differingPixels, 2);
    EXPECT_EQ(d.maxChannelDiff, 255);
    EXPECT_DOUBLE_EQ(d.meanChannelDiff, (2.0 + 3.0 + 4.0 + 255.0) / (10 * 5 * 4));

    const uint8_t* same = pixelAt(d.diffImage, 0, 0);
    EXPECT_EQ(same[0], 100 / 4);
    EXPECT_EQ(same[1], 100 / 4);
    EXPECT_EQ(same[2], 100 / 4);
    const uint8_t* within = pixelAt(d.diffImage, 1, 1);
    EXPECT_EQ(within[0], 129);
    EXPECT_EQ(within[1], 129);
    EXPECT_EQ(within[2], 0);
    const uint8_t* outlier = pixelAt(d.diffImage, 3, 4);
    EXPECT_EQ(outlier[0], 130);
    EXPECT_EQ(outlier[1], 0);
    EXPECT_EQ(outlier[2], 0);
    const uint8_t* alphaOutlier = pixelAt(d.diffImage, 9, 0);
    EXPECT_EQ(alphaOutlier[0], 255);
    EXPECT_EQ(alphaOutlier[3], 255);

    // A threshold of 0 makes every difference an outlier.
    EXPECT_EQ(compareImages(a, b, 0).differingPixels, 4);
}

TEST(Image, CompareThrowsOnSizeMismatch) {
    const std::string e =
        errorOf([] { compareImages(makeImage(4, 4), makeImage(4, 5), 0); });
    EXPECT_NE(e.find("4x4 vs 4x5"), std::string::npos) << e;
}

TEST(Image, TheFormatIsTheExtensionsAndOthersAreRefused) {
    EXPECT_EQ(imageFormatOf("a.png"), ImageFormat::Png);
    EXPECT_EQ(imageFormatOf("-"), ImageFormat::Png);
    EXPECT_EQ(imageFormatOf("dir.v2/A.JPG"), ImageFormat::Jpeg);
    EXPECT_EQ(imageFormatOf("a.jpeg"), ImageFormat::Jpeg);
    for (const char* bad : {"a.tiff", "a.png.gz", "jpg", "a.", "a.pdf"}) {
        try {
            imageFormatOf(bad, "--screenshot");
            ADD_FAILURE() << bad << " was taken";
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(std::string("--screenshot: ") + bad + ": ", 0), 0u) << e.what();
        }
    }
}

TEST(Image, JpegBytesAreAJpegOfTheImagesSize) {
    Image img = makeImage(37, 21, 200, 30, 10, 255);
    const std::vector<uint8_t> j = encodeJpeg(img, 90);
    ASSERT_GT(j.size(), 20u);
    EXPECT_EQ(j[0], 0xFF);
    EXPECT_EQ(j[1], 0xD8);
    EXPECT_EQ(j[j.size() - 2], 0xFF);
    EXPECT_EQ(j[j.size() - 1], 0xD9) << "end of image";
    // The baseline frame header (SOF0): height then width, big-endian, after its length and precision.
    size_t sof = 2;
    while (sof + 9 < j.size() && !(j[sof] == 0xFF && j[sof + 1] == 0xC0)) ++sof;
    ASSERT_LT(sof + 9, j.size());
    EXPECT_EQ(j[sof + 5] * 256 + j[sof + 6], 21);
    EXPECT_EQ(j[sof + 7] * 256 + j[sof + 8], 37);
    EXPECT_THROW(encodeJpeg(img, 0), std::invalid_argument);
    EXPECT_THROW(encodeJpeg(img, 101), std::invalid_argument);
}
