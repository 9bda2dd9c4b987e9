// `stripview export [INPUT] -o run.glb [--every N]`: the run as an animated glTF 2.0 binary
// (chain/gltf_export.hpp), with the zoom, kinematics, colours and bodies of render. Called by
// export_command.cpp for an output ending in .glb.
#pragma once

#include <string>

#include "app/chain_input.hpp"

namespace stripview::app {

struct GlbExportArgs {
    std::string format;          // --format: empty or "glb"
    bool allFrames = false;      // --all-frames: refused (a .glb holds every frame)
    bool ascii = false, noColor = false;
    int every = 1;               // --every N: frames 0, N, 2N, ...
    bool verbose = false;
};

// Checks the options (InputError naming the option), writes the file all or nothing, and
// prints one line with its size and the largest deviation from the CPU kinematics.
int exportGlb(const ChainInputArgs& chain, const std::string& output, const GlbExportArgs& args);

}  // namespace stripview::app
