// A picture's legend and text drawn over the 3D view with GL (image/legend.hpp lays them
// out): what the viewer draws after the scenes in every picture, the window's frames, its
// screenshots, `render`, video frames, so that all show the same legend for the same state.
// The pieces are made and uploaded again only when the legend or the area changes.
//
//   LegendOverlay o(ownsContext);
//   o.draw(caps, legend, {0, 0, width / 2, height}, width, height, 1);   // in the left half
//   // GL state as it was afterwards (ImageOverlay)
#pragma once

#include <memory>
#include <vector>

#include "render/image_overlay.hpp"
#include "image/legend.hpp"

namespace stripview {

class LegendOverlay {
public:
    explicit LegendOverlay(bool ownsContext = false) : ownsContext_(ownsContext) {}
    // `legend` laid out in `area` (pixels from the picture's top left) of a picture of
    // width x height, into the bound framebuffer whose viewport is that picture k times
    // larger (a k x k supersampled target; each legend pixel then covers k x k).
    void draw(const GlCaps& caps, const Legend& legend, const OverlayRect& area, int width, int height, int k);
    void contextLost() { overlays_.clear(); uploaded_ = false; }

private:
    bool ownsContext_;
    Legend legend_;
    int areaWidth_ = -1, areaHeight_ = -1;
    std::vector<LegendPiece> pieces_;
    std::vector<std::unique_ptr<ImageOverlay>> overlays_;  // one per piece
    bool uploaded_ = false;
};

}  // namespace stripview
