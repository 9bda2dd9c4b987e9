// The chain map as an overlay over the 3D view (settings `chainmap=1`, key h in every front
// end): the picture `stripview map` draws of the quantity the colours show (its instantaneous
// form: max:strain maps strain), by plate, in the view's bottom left corner, with the
// viewer's time as a magenta line. The Viewer owns one and drives it; its map is read a slice
// per tick (viewer/analysis_jobs.hpp), so playing and a streamed file go on meanwhile.
//
//   MapOverlay o;
//   if (o.update(source, viewer.opens(), "strain", width, height, 8)) redraw();
//   o.draw(caps, width, height, time);   // after the scene; GL state as it was (ImageOverlay)
#pragma once

#include <memory>
#include <string>

#include "render/gl_caps.hpp"
#include "render/image_overlay.hpp"
#include "viewer/analysis_jobs.hpp"

namespace stripview {

class MapOverlay {
public:
    // ownsContext: as RendererOptions::ownsContext.
    explicit MapOverlay(bool ownsContext = false) : ownsContext_(ownsContext) {}
    // Where the overlay goes in a view of width x height (nothing below 200 x 150: empty).
    static OverlayRect placement(int width, int height);
    // Reads the map for about `ms` (a new job for another source, quantity or size); true when
    // the picture changed and the view needs drawing again.
    // `colors`: the view's colour map (settings `map`), as the chain's own colours.
    bool update(FrameSource& source, size_t opens, const std::string& quantity, ColorMap colors, int width, int height,
                double ms);
    bool done() const { return job_ && job_->done(); }
    size_t framesDone() const { return job_ ? job_->framesDone() : 0; }
    // Into the bound framebuffer, whose viewport is the view of width x height drawn k times
    // larger (a supersampled target).
    void draw(const GlCaps& caps, int width, int height, double time, int k = 1);
    void contextLost() { gl_.reset(); uploaded_ = false; }

private:
    std::unique_ptr<ChainMapJob> job_;
    size_t opens_ = 0;
    std::string quantity_;
    ColorMap colors_ = ColorMap::Viridis;  // of image_
    OverlayRect rect_;
    Image image_;
    PlotArea area_{0, 0, 0, 0};  // the cells in image_
    size_t imageFrames_ = 0;  // frames read when image_ was made
    bool uploaded_ = false;
    bool ownsContext_;
    std::unique_ptr<ImageOverlay> gl_;
};

}  // namespace stripview
