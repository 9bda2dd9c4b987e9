#include "app/chain_input.hpp"

#include <algorithm>

#include "chain/csv_results.hpp"
#include "chain/demo_chain.hpp"
#include "io/json_input.hpp"
#include "core/limits.hpp"
#include "io/text.hpp"

namespace stripview::app {

void addChainInputOptions(CLI::App* cmd, ChainInputArgs& a) {
    cmd->add_option("input", a.input, "Results file (.svr, .csv); none: the built-in demo chain");
    auto* frame = cmd->add_option("--frame", a.frame, "Frame index (default: the first)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--time", a.time, "Time in s, interpolated between frames")
        ->excludes(frame)
        ->each([&a](const std::string&) { a.timeGiven = true; });
    cmd->add_option("--zoom", a.zoom, "Deformation zoom factor, or 'auto' (default 100)");
    cmd->add_option("--auto-fraction", a.autoFraction,
                    "Auto zoom shows the largest deformation as this fraction of a pitch (0.1)");
    cmd->add_option("--mode", a.mode, "exact | simplified kinematics")->check(CLI::IsMember({"exact", "simplified"}));
    cmd->add_flag("--no-rigid-ends", a.noRigidEnds, "Ends follow the cubic instead of staying rigid");
    cmd->add_option("--normal", a.normal, "exact | rotated normals")->check(CLI::IsMember({"exact", "rotated"}));
    cmd->add_option("--tessellation", a.tessellation, "coarse | default | fine plate meshes")
        ->check(CLI::IsMember({"coarse", "default", "fine"}));
}

ZoomChoice parseZoom(const ChainInputArgs& a) {
    ZoomChoice z;
    if (a.zoom == "auto") {
        z.autoZoom = true;
    } else {
        char* end = nullptr;
        z.zoom = std::strtod(a.zoom.c_str(), &end);
        if (end == a.zoom.c_str() || *end != '\0' || !std::isfinite(z.zoom) || z.zoom < 0)
            throw InputError("--zoom: expected a factor >= 0 or 'auto', got '" + printable(a.zoom, 40) + "'");
        if (z.zoom > limits::kMaxZoom) throw InputError("--zoom: at most 1e6 (docs/limits.md)");
    }
    if (!(a.autoFraction > 0 && a.autoFraction <= 1)) throw InputError("--auto-fraction: must be in (0, 1]");
    return z;
}

DeformOptions kinematicsOf(const ChainInputArgs& a) {
    DeformOptions k;
    k.mode = a.mode == "exact" ? KinematicsMode::Exact : KinematicsMode::Simplified;
    k.rigidEnds = !a.noRigidEnds;
    k.normal = a.normal == "exact" ? NormalMode::Exact : NormalMode::Rotated;
    return k;
}

std::string chainInputName(const ChainInputArgs& a) { return a.input.empty() ? "demo" : a.input; }

std::unique_ptr<FrameSource> openChainInput(const ChainInputArgs& a) {
    if (a.input.empty()) return std::make_unique<DemoChain>(DemoParams{});
    return openResults(a.input);
}

double chainTime(const ChainInfo& info, const ChainInputArgs& a) {
    if (a.frame >= 0) {
        if (size_t(a.frame) >= info.frameCount())
            throw InputError("--frame: " + std::to_string(a.frame) + " is past the last frame " +
                             std::to_string(info.frameCount() - 1));
        return info.frameTimes[size_t(a.frame)];
    }
    if (a.timeGiven || !std::isnan(a.time)) {
        if (!std::isfinite(a.time)) throw InputError("--time: must be a finite number of seconds");
        return a.time;
    }
    return info.frameTimes.front();
}

size_t nearestFrame(const ChainInfo& info, double time) {
    const std::vector<double>& t = info.frameTimes;
    return std::min(size_t(std::lower_bound(t.begin(), t.end(), time) - t.begin()), t.size() - 1);
}

}  // namespace stripview::app
