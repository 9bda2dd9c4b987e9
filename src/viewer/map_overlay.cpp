#include "viewer/map_overlay.hpp"

#include <algorithm>

#include "viewer/picture_layout.hpp"

namespace stripview {

namespace {

// Frames read between pictures while the map fills (a picture costs a few milliseconds).
constexpr size_t kFramesPerPicture = 32;

}  // namespace

OverlayRect MapOverlay::placement(int width, int height) {
    const LegendBox b = chainMapBox(width, height);  // the picture layout's (it leaves the box free)
    return {b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0};
}

bool MapOverlay::update(FrameSource& source, size_t opens, const std::string& quantity, ColorMap colors, int width,
                        int height, double ms) {
    const OverlayRect r = placement(width, height);
    if (r.width == 0) return false;
    const bool resized = r.width != rect_.width || r.height != rect_.height;
    if (!job_ || opens != opens_ || quantity != quantity_ || resized) {
        job_ = std::make_unique<ChainMapJob>(source, quantity, MapAxis::Plate, 400, size_t(r.height));
        opens_ = opens;
        quantity_ = quantity;
        image_ = {};
        imageFrames_ = 0;
    }
    rect_ = r;
    if (!job_->done()) job_->step(ms);
    const size_t frames = job_->framesDone();
    const bool picture = frames > 0 && (image_.width == 0 || (job_->done() && frames != imageFrames_) ||
                                        frames >= imageFrames_ + kFramesPerPicture || colors != colors_);
    if (!picture) return false;
    image_ = job_->image(r.width, r.height, colors);
    colors_ = colors;
    area_ = job_->area(r.width, r.height);
    imageFrames_ = frames;
    uploaded_ = false;
    return true;
}

void MapOverlay::draw(const GlCaps& caps, int width, int height, double time, int k) {
    if (image_.width == 0 || rect_.width == 0) return;
    if (!gl_) gl_ = std::make_unique<ImageOverlay>(caps, ownsContext_);
    if (!uploaded_) gl_->setImage(image_), uploaded_ = true;
    std::vector<OverlayMark> marks;
    const ChainMap& m = job_->map();
    const PlotArea& a = area_;
    if (m.rows > 0) {
        const double t0 = m.time.front(), step = m.rows > 1 ? (m.time.back() - t0) / double(m.rows - 1) : 1;
        const double f = (time - (t0 - step / 2)) / (step * double(m.rows));
        if (f >= 0 && f <= 1) {
            const int y = a.y0 + int(f * (a.y1 - a.y0));
            marks.push_back({{rect_.x + a.x0, rect_.y + y - 1, a.x1 - a.x0, 2}, {1, 0, 1, 1}});
        }
    }
    const auto scaled = [k](OverlayRect r) { return OverlayRect{r.x * k, r.y * k, r.width * k, r.height * k}; };
    for (OverlayMark& mark : marks) mark.rect = scaled(mark.rect);
    gl_->draw(scaled(rect_), width * k, height * k, marks);
}

}  // namespace stripview
