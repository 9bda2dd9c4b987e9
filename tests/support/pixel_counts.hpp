// Pixel counts the picture tests assert on (RGBA8 images, image/image.hpp).
#pragma once

#include <cstdlib>

#include "image/image.hpp"

namespace stripview::test {

// Not the white background (any channel under 250): the chain and what is drawn over it.
inline int nonBackgroundPixels(const Image& img) {
    int n = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4)
        if (img.rgba[i] < 250 || img.rgba[i + 1] < 250 || img.rgba[i + 2] < 250) ++n;
    return n;
}

// Clearly red or blue (red and blue channels more than 40 apart): a coolwarm difference
// colouring away from its white zero.
inline int huedPixels(const Image& img) {
    int n = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4)
        if (std::abs(int(img.rgba[i]) - int(img.rgba[i + 2])) > 40) ++n;
    return n;
}

}  // namespace stripview::test
