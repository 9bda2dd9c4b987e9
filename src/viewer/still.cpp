#include "viewer/still.hpp"

#include "io/number_format.hpp"
#include "platform/surface.hpp"
#include "render/strip_renderer.hpp"  // kLowMemoryFlushStrips
#include "viewer/viewer.hpp"

namespace stripview {

ViewerOptions stillViewerOptions(bool frustumCulling, bool lowMemory) {
    ViewerOptions o;
    o.ownsContext = true;  // nobody else draws in its context
    // instancing=auto: instanced where the context has them, as render always drew (a
    // replicated batch costs its strips' copies of the mesh: 73 MB more for the demo chain).
    o.instancing = 1;
    o.frustumCulling = frustumCulling;
    o.flushEveryStrips = lowMemory ? kLowMemoryFlushStrips : 0;
    return o;
}

StillPicture renderStill(std::unique_ptr<FrameSource> a, const std::string& nameA, std::unique_ptr<FrameSource> b,
                         const std::string& nameB, const ViewSettings& settings, double time, int width, int height,
                         const ViewerOptions& options) {
    platform::SurfaceOptions so;
    so.width = width;
    so.height = height;
    platform::Surface context = platform::Surface::create(so);
    Viewer viewer(context.procAddress(), options);
    viewer.setState(formatSettings(settings));  // checked already: nothing is skipped
    viewer.open(std::move(a), nameA);
    if (b) viewer.openCompare(std::move(b), nameB);
    viewer.set("time", exactNumber(time));
    // The global field range and the run's zoom at once, where the picture uses them: a fixed
    // zoom and range read only the frames at the time (a run at a URL: a few blocks of it).
    if (viewer.pictureUsesScan()) viewer.finishScan();
    StillPicture p;
    p.image = viewer.screenshot(width, height, false, true);
    p.status = viewer.status();
    p.deform = viewer.settings().deform;
    return p;
}

}  // namespace stripview
