// A still picture of a run, as `stripview render` draws it: a headless EGL context of its
// own, a Viewer with the settings, the run (and a second one to compare) opened, the scan
// finished (the run's colour range and zoom), the model drawn at rest. The CLI's `render` and
// the Python package's render() both draw through this, so they give the same picture.
//
// How to use:
//   StillPicture p = renderStill(openResults("chain.svr"), "chain.svr", nullptr, "", settings,
//                                0.25, 1280, 720, stillViewerOptions());
//   writeImage(p.image, "chain.png");   for (auto& w : p.status.warnings) warn(w);
#pragma once

#include <memory>
#include <string>

#include "chain/chain.hpp"
#include "image/image.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer_types.hpp"

namespace stripview {

// A still picture's viewer: it owns its context; instanced where the context has it.
ViewerOptions stillViewerOptions(bool frustumCulling = true, bool lowMemory = false);

struct StillPicture {
    Image image;
    ViewerStatus status;  // warnings, zoom, field range, what was drawn
    DeformPath deform = DeformPath::Gpu;
};

// `settings` checked by the caller (applySettingsStrict); `time` within A's run (and B's,
// checkTimeInRun). Throws what Viewer::open and openCompare throw, and platform errors when
// no headless context can be made.
StillPicture renderStill(std::unique_ptr<FrameSource> a, const std::string& nameA, std::unique_ptr<FrameSource> b,
                         const std::string& nameB, const ViewSettings& settings, double time, int width, int height,
                         const ViewerOptions& options);

}  // namespace stripview
