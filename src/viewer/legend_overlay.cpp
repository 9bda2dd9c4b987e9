#include "viewer/legend_overlay.hpp"

namespace stripview {

void LegendOverlay::draw(const GlCaps& caps, const Legend& legend, const OverlayRect& area, int width, int height,
                         int k) {
    if (legend != legend_ || area.width != areaWidth_ || area.height != areaHeight_) {
        pieces_ = legendPieces(legend, area.width, area.height);
        legend_ = legend;
        areaWidth_ = area.width;
        areaHeight_ = area.height;
        uploaded_ = false;
    }
    if (!uploaded_) {
        while (overlays_.size() < pieces_.size()) overlays_.push_back(std::make_unique<ImageOverlay>(caps, ownsContext_));
        for (size_t i = 0; i < pieces_.size(); ++i) overlays_[i]->setImage(pieces_[i].image);
        uploaded_ = true;
    }
    for (size_t i = 0; i < pieces_.size(); ++i) {
        const LegendPiece& p = pieces_[i];
        const OverlayRect r{(area.x + p.x) * k, (area.y + p.y) * k, p.image.width * k, p.image.height * k};
        overlays_[i]->draw(r, width * k, height * k, {}, OverlayBlend::Premultiplied);
    }
}

}  // namespace stripview
