#include "image/image.hpp"

#include "io/json_input.hpp"  // InputError
#include "io/output_file.hpp"
#include "io/text.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

// stb's declarations; its implementations are compiled in image/stb_implementation.cpp.
#include <stb_image.h>
#include <stb_image_write.h>

namespace stripview {

namespace {

void checkImage(const Image& img, const char* what) {
    if (img.width <= 0 || img.height <= 0 ||
        img.rgba.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4) {
        throw ImageError(std::string(what) + ": invalid image " + std::to_string(img.width) +
                         "x" + std::to_string(img.height) + " with " +
                         std::to_string(img.rgba.size()) + " bytes");
    }
}

}  // namespace

Image makeImage(int width, int height, uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
    if (width <= 0 || height <= 0) {
        throw ImageError("makeImage: size must be > 0, got " + std::to_string(width) + "x" +
                         std::to_string(height));
    }
    Image img;
    img.width = width;
    img.height = height;
    img.rgba.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        img.rgba[i] = r;
        img.rgba[i + 1] = g;
        img.rgba[i + 2] = b;
        img.rgba[i + 3] = a;
    }
    return img;
}

std::vector<uint8_t> encodePng(const Image& image) {
    checkImage(image, "encodePng");
    std::vector<uint8_t> bytes;
    const auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        const auto* p = static_cast<const uint8_t*>(data);
        out->insert(out->end(), p, p + size);
    };
    if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(), image.width * 4))
        throw ImageError("encodePng: stb could not encode a " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " image");
    return bytes;
}

ImageFormat imageFormatOf(const std::string& path, const char* option) {
    if (path == "-" || hasExtension(path, "png")) return ImageFormat::Png;
    if (hasExtension(path, "jpg") || hasExtension(path, "jpeg")) return ImageFormat::Jpeg;
    throw InputError(std::string(option) + ": " + printable(path, 200) +
                     ": stripview writes pictures as PNG or JPEG: end the name in .png, .jpg or .jpeg");
}

std::vector<uint8_t> encodeJpeg(const Image& image, int quality) {
    checkImage(image, "encodeJpeg");
    if (quality < 1 || quality > 100)
        throw std::invalid_argument("encodeJpeg: quality " + std::to_string(quality) + " is not 1 .. 100");
    std::vector<uint8_t> bytes;
    const auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        const auto* p = static_cast<const uint8_t*>(data);
        out->insert(out->end(), p, p + size);
    };
    if (!stbi_write_jpg_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(), quality))
        throw ImageError("encodeJpeg: stb could not encode a " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " image");
    return bytes;
}

void writeImage(const Image& image, const std::string& path, int jpegQuality, const OutputOptions& options) {
    if (imageFormatOf(path) == ImageFormat::Png) return writePng(image, path, options);
    checkImage(image, ("writeImage " + path).c_str());
    try {
        writeFileAtomically(path, encodeJpeg(image, jpegQuality), options);
    } catch (const OutputError& e) {
        throw ImageError(e.what());
    }
}

void writePng(const Image& image, const std::string& path, const OutputOptions& options) {
    checkImage(image, ("writePng " + path).c_str());
    try {
        writeFileAtomically(path, encodePng(image), options);
    } catch (const OutputError& e) {
        throw ImageError(e.what());
    }
}

Image readPng(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data) {
        throw ImageError("readPng: cannot read " + path + ": " + stbi_failure_reason());
    }
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.assign(data, data + static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
    stbi_image_free(data);
    return img;
}

ImageDiff compareImages(const Image& a, const Image& b, int perPixelThreshold) {
    checkImage(a, "compareImages (first)");
    checkImage(b, "compareImages (second)");
    if (a.width != b.width || a.height != b.height) {
        throw ImageError("compareImages: size mismatch " + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                         std::to_string(b.height));
    }
    ImageDiff d;
    d.diffImage = makeImage(a.width, a.height);
    uint64_t sum = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        int maxDiff = 0;
        for (size_t c = 0; c < 4; ++c) {
            const int diff = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
            sum += static_cast<uint64_t>(diff);
            maxDiff = std::max(maxDiff, diff);
        }
        d.maxChannelDiff = std::max(d.maxChannelDiff, maxDiff);
        uint8_t* out = &d.diffImage.rgba[i];
        const auto bright = static_cast<uint8_t>(128 + maxDiff / 2);
        if (maxDiff == 0) {
            // Rec. 601 luma, integer weights summing to 1000.
            const int luma = (299 * a.rgba[i] + 587 * a.rgba[i + 1] + 114 * a.rgba[i + 2]) / 1000;
            out[0] = out[1] = out[2] = static_cast<uint8_t>(luma / 4);
        } else if (maxDiff <= perPixelThreshold) {
            out[0] = out[1] = bright;
            out[2] = 0;
        } else {
            out[0] = bright;
            out[1] = out[2] = 0;
            ++d.differingPixels;
        }
        out[3] = 255;
    }
    d.meanChannelDiff = static_cast<double>(sum) / static_cast<double>(a.rgba.size());
    return d;
}

}  // namespace stripview
