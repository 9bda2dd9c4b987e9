// Chain data: plate types (mesh geometry and middle length l), which type each plate is,
// and frames of strip states over time. Where frames come from (a results file streamed
// from disk, a CSV, the built-in demo generator) hides behind FrameSource, so the renderer,
// the CLI and the web viewer read any of them the same way.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/strip.hpp"

namespace stripview {

// Geometry of one plate type of a rocker-pin CVT chain, in metres, in the plate's object
// frame: axis along x, the middle part (between the two pin contact lines) is
// -pitch/2 <= x <= pitch/2, height along y, thickness along z.
struct PlateType {
    std::string name;
    double pitch = 0.0087;         // l: distance between the two pin contact lines
    double length = 0.0137;        // overall length of the outer contour (> pitch)
    double height = 0.0060;        // outer contour height (y)
    double thickness = 0.0014;     // plate thickness (z)
    double windowLength = 0.0104;  // inner window (where the rocker pins sit), along x
    double windowHeight = 0.0030;  // inner window, along y
};

// Everything about a chain that does not change over time.
struct ChainInfo {
    std::vector<PlateType> types;
    std::vector<uint32_t> plateType;  // per plate: index into types
    std::vector<double> frameTimes;   // seconds, strictly increasing
    std::string fieldName = "stress";
    std::string fieldUnit = "MPa";

    size_t plateCount() const { return plateType.size(); }
    size_t frameCount() const { return frameTimes.size(); }
};

// A source of frames. readFrame fills `out` with plateCount() states of frame `frame`.
// Implementations throw FormatError (see results_file.hpp) on bad data.
class FrameSource {
public:
    virtual ~FrameSource() = default;
    virtual const ChainInfo& info() const = 0;
    virtual void readFrame(size_t frame, std::vector<StripState>& out) = 0;
};

}  // namespace stripview
