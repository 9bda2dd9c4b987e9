// Chain data: plate types (mesh geometry and middle length l), which type each plate is, the
// plates' fields, rigid bodies (rocker pins, pulley sheaves, meshes) and frames of states over
// time. Where frames come from (a results file streamed from disk, a CSV, the built-in demo
// generator) hides behind FrameSource, so the renderer, the CLI and the web viewer read any of
// them the same way.
//
// How to use a source whose frames arrive later (a results file streamed from the browser's
// File by slices; a run read by URL or still being written):
//   if (!source.frameReady(k)) {      // its bytes are not here yet
//       source.requestFrame(k);       // fetch them; the front end says when they arrived
//       return;                       // (Viewer::dataArrived): ask again then
//   }                                 // (both in one: if (!source.readyOrRequest(k)) return;)
//   source.readFrame(k, states);      // never waits and never fails for "not yet"
// A source in memory or on disk is always ready. Reading a frame that is not ready is a
// programming error (std::logic_error), not a way to find out: every consumer asks first
// (framesReadyAt in chain/interpolate.hpp for the frames of a time).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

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

// One scalar field the plates carry: per plate and frame its Hermite numbers f0 g0 f1 g1
// (the StripState's), in `unit`. A chain has at least one; the first is the default.
struct FieldInfo {
    std::string name = "stress";
    std::string unit = "MPa";
};

// The shapes of rigid bodies (format v2), in metres, in the body's object frame.
enum class BodyKind : uint32_t {
    Pin = 1,     // a rocker pin: `outline` (x, y, counter-clockwise) extruded along z,
                 // -length/2 <= z <= length/2
    Sheave = 2,  // a pulley sheave, axis along z: a conical working face facing +z from
                 // innerRadius (at z = 0) to outerRadius, receding by tan(coneHalfAngle) per
                 // metre of radius (the V of the groove opens outward), a rim and a flat back
                 // (chain/body_mesh.hpp), and a hub: the shaft, a cylinder of hubRadius from
                 // z = 0 to z = +hubLength, across the groove
    Mesh = 3,    // any rigid part: a triangle mesh given inline (counter-clockwise outside)
};

// "pin", "sheave", "mesh" (the CSV form's and `info --json`'s names), nullptr for any other value.
const char* bodyKindName(BodyKind kind);

struct BodyType {
    std::string name;
    BodyKind kind = BodyKind::Pin;
    // Pin
    std::vector<glm::dvec2> outline;  // >= 3 points, a simple polygon
    double length = 0;                // > 0
    // Sheave
    double coneHalfAngle = 0;   // rad, 0 < a < pi/2 (about 0.19, 11 degrees, in a CVT)
    double innerRadius = 0;     // >= 0, where the working face starts
    double outerRadius = 0;     // > innerRadius
    double hubRadius = 0;       // 0 <= hubRadius <= innerRadius (0: no hub)
    double hubLength = 0;       // >= 0
    // Mesh
    std::vector<glm::vec3> vertices;
    std::vector<uint32_t> triangles;  // 3 indices per triangle, < vertices.size()
};

// Where a rigid body is at one frame: its object frame moved by `orientation` (a unit
// quaternion) then `position`, and its field value (0 when the chain's bodies have none).
struct BodyPose {
    glm::dvec3 position{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // w, x, y, z
    double field = 0;
};

// A named number a run was made with (format v3): {"tension", 1200, "N"}. A study compares
// runs by them (`stripview study --x tension`).
struct RunParameter {
    std::string name;   // distinct within a run; not empty
    double value = 0;   // finite
    std::string unit;   // may be empty
};

// Everything about a chain that does not change over time.
struct ChainInfo {
    uint32_t version = 3;  // of the file format it came from (1 .. 3; 3 for generated sources)
    std::vector<PlateType> types;
    std::vector<uint32_t> plateType;  // per plate: index into types
    std::vector<double> frameTimes;   // seconds, strictly increasing
    std::vector<FieldInfo> fields{FieldInfo{}};  // the plates' fields, at least one
    std::vector<BodyType> bodyTypes;  // rigid body types (may be empty)
    std::vector<uint32_t> bodyType;   // per body: index into bodyTypes
    bool bodiesHaveField = false;     // whether BodyPose::field carries a value
    FieldInfo bodyField{"", ""};      // its name and unit when it does
    std::vector<RunParameter> parameters;  // what the run was made with (may be empty)

    size_t plateCount() const { return plateType.size(); }
    size_t frameCount() const { return frameTimes.size(); }
    size_t fieldCount() const { return fields.size(); }
    size_t bodyCount() const { return bodyType.size(); }
    // Index of the field called `name`, or fieldCount() when there is none.
    size_t fieldIndex(const std::string& name) const {
        for (size_t i = 0; i < fields.size(); ++i)
            if (fields[i].name == name) return i;
        return fields.size();
    }
    // The parameter called `name`, or nullptr.
    const RunParameter* parameter(const std::string& name) const {
        for (const RunParameter& p : parameters)
            if (p.name == name) return &p;
        return nullptr;
    }
};

// The same chain with its first field only and no rigid bodies: what a copy of its plate
// states alone (a MemorySource of readFrame's states) describes.
ChainInfo platesOnly(ChainInfo info);

// A source of frames. Implementations throw FormatError (see results_file.hpp) on bad data.
class FrameSource {
public:
    virtual ~FrameSource() = default;
    virtual const ChainInfo& info() const = 0;

    // Whether frame `frame` (its plates in every field and its bodies) can be read now. A
    // streamed source's frame becomes ready when its bytes have arrived (and may stop being
    // ready when they are dropped again); anything else is always ready.
    virtual bool frameReady(size_t /*frame*/) const { return true; }
    // Asks for a frame that is not ready to be fetched; nothing for a source always ready.
    // Cheap to repeat: a frame asked for already is not fetched twice.
    virtual void requestFrame(size_t /*frame*/) {}
    // A source still being written (an appended .svr, format v3): whether its writer has not
    // finished, and reading the frames it published since, which extend info().frameTimes;
    // returns how many. A source that cannot grow: false and 0.
    virtual bool growing() const { return false; }
    virtual size_t refresh() { return 0; }
    // Frames the source has room for: frameCount(), more for a file still being appended.
    virtual uint64_t frameCapacity() const { return info().frameCount(); }
    // frameReady, and when not, requestFrame: what a consumer that waits does.
    bool readyOrRequest(size_t frame) {
        if (frameReady(frame)) return true;
        requestFrame(frame);
        return false;
    }

    // Fills `out` with plateCount() states of `frame`, field number `field` (< fieldCount())
    // in their f0 g0 f1 g1. Throws std::out_of_range for a frame or field out of range.
    // Every read throws std::logic_error for a frame that is not ready (frameReady).
    void readFrame(size_t frame, std::vector<StripState>& out, size_t field = 0) {
        requireReady(frame);
        readPlates(frame, field, out);
    }
    // Fills `out` with the states of the plates listed in `plates` (each < plateCount(), in
    // that order), field `field`: what a time history reads. The default reads the whole
    // frame; a results file reads only those plates' records (ResultsFile::readSelected).
    // Throws std::out_of_range for a frame, field or plate out of range.
    void readPlateStates(size_t frame, const std::vector<size_t>& plates, std::vector<StripState>& out,
                         size_t field = 0) {
        requireReady(frame);
        readSelected(frame, field, plates, out);
    }
    StripState readPlate(size_t frame, size_t plate, size_t field = 0) {
        requireReady(frame);
        std::vector<StripState> one;
        readSelected(frame, field, {plate}, one);
        return one.front();
    }
    // Fills `out` with bodyCount() poses of `frame` (nothing for a chain without bodies).
    void readBodyPoses(size_t frame, std::vector<BodyPose>& out) {
        requireReady(frame);
        readBodies(frame, out);
    }

protected:
    virtual void readPlates(size_t frame, size_t field, std::vector<StripState>& out) = 0;
    virtual void readSelected(size_t frame, size_t field, const std::vector<size_t>& plates,
                              std::vector<StripState>& out);
    virtual void readBodies(size_t frame, std::vector<BodyPose>& out);

private:
    // A frame out of range is left to the reader (std::out_of_range).
    void requireReady(size_t frame) const {
        if (frame < info().frameCount() && !frameReady(frame)) notReady(frame);
    }
    [[noreturn]] void notReady(size_t frame) const;
};

}  // namespace stripview
