// The options every chain command shares (render, export, view): which input (a results
// file, a CSV, or the built-in demo), which time, which zoom and kinematics. One definition,
// so the commands accept the same words and give the same messages.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "chain/chain.hpp"
#include "core/strip.hpp"

namespace stripview::app {

struct ChainInputArgs {
    std::string input;  // empty: the demo chain
    int frame = -1;
    double time = NAN;
    bool timeGiven = false;  // --time was on the command line (so "--time nan" is refused)
    std::string zoom = "100";
    double autoFraction = 0.1;
    std::string mode = "exact", normal = "exact", tessellation = "default";
    bool noRigidEnds = false;
};

// input, --frame, --time, --zoom, --auto-fraction, --mode, --no-rigid-ends, --normal,
// --tessellation.
void addChainInputOptions(CLI::App* cmd, ChainInputArgs& a);

struct ZoomChoice {
    bool autoZoom = false;
    double zoom = 100;
};
// Throws InputError naming --zoom or --auto-fraction.
ZoomChoice parseZoom(const ChainInputArgs& a);
DeformOptions kinematicsOf(const ChainInputArgs& a);

// "demo" or the file name, for messages.
std::string chainInputName(const ChainInputArgs& a);
// The demo chain, or the file by its extension; throws FormatError.
std::unique_ptr<FrameSource> openChainInput(const ChainInputArgs& a);
// The time --frame or --time asks for (the first frame by default); throws InputError.
double chainTime(const ChainInfo& info, const ChainInputArgs& a);
// The frame at or after `time` (the last one past the end), for messages.
size_t nearestFrame(const ChainInfo& info, double time);

}  // namespace stripview::app
