// The GL tests' context: headless EGL (Mesa llvmpipe here), RGBA8 + depth, w x h.
#pragma once

#include "platform/surface.hpp"

namespace stripview::test {

inline platform::Surface headlessContext(int w = 64, int h = 64) {
    platform::SurfaceOptions o;
    o.width = w;
    o.height = h;
    return platform::Surface::create(o);
}

}  // namespace stripview::test
