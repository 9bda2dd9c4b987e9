// The built-in demo chain: a synthetic rocker-pin CVT chain running around the two pulleys of
// a variator, with deformations of realistic size (strain ~1e-4, slopes and twist ~1e-3), so
// zoom 1 shows a rigid chain and zoom 100 shows the stretch, bending and twist clearly. It is
// the scene the renderer shows when no results file is given.
//
// How to use:
//   DemoParams p;                      // 100 links x 10 plates, 120 frames over 2 s
//   p.ratio = 2.0;
//   DemoChain chain(p);                // throws std::invalid_argument naming a bad parameter
//   chain.readFrame(k, states);        // FrameSource: the time info().frameTimes[k]
//   chain.statesAt(0.37, states);      // any time (continuous playback)
//   DemoPose pose = chain.poseAt(t);   // pins, strains and pulley geometry at time t
//
// The model (SI units; the field in MPa). Everything is a pure function of (params, time): no
// state carries over between calls, so readFrame(k) equals statesAt(frameTimes[k]) bit for bit.
//
// * Geometry. Driver pulley (radius R1) centred at the origin, driven pulley (R2 = ratio R1)
//   at (C, 0); the chain runs counter-clockwise in the XY plane: the bottom span (driver ->
//   driven) is the slack span, the top span (driven -> driver) the tight one, as for a pulled
//   chain. C is a parameter (default: a quarter of the chain length); R1 is solved so the
//   chain closes. Pins lie on the pitch line (two arcs, two common tangents), consecutive
//   pins at exactly the loaded link length, so on the arcs a link is a chord of the circle.
//   A polygon of fixed links cannot close on a fixed pitch line at every phase (chordal
//   action), so at each time the driven running radius is re-solved to close it: it breathes
//   by a few micrometres, as the chain's radial play in the driven sheaves lets it.
// * Links. Link k spans pin k -> pin k+1 (pin `links` is pin 0). Its pitch is 8.7 mm, or
//   9.5 mm for a seeded random share of links when mixedPitch (real chains mix pitches to
//   spread the meshing noise). Plates are laced in two alternating patterns: even links use
//   the even z slots, odd links the odd ones, so neighbouring links interleave on their
//   shared pin (the link count is therefore even).
// * Motion. Pin 0 moves along the pitch line at `speed` from the driver's bottom tangent
//   point at t = 0; the others follow at link-length distances.
// * Extension. Tension per plate: slackTension in the slack span, tightTension (with a
//   sinusoidal torque ripple) in the tight one, exponential between them along each wrap
//   (capstan-like). Strain = tension / (E A) with A the plate's net section beside the
//   window, E = 210 GPa; the links are stretched by it before the chain is closed.
// * Out-of-plane bending. The driven pulley's groove plane sits `misalignment` along z from
//   the driver's; each span follows the clamped-clamped elastic line between the two planes
//   (w = d (3x^2 - 2x^3), an S over the span), which gives each plate a rigid tilt and
//   slopes du0 ~ -du1 (the local curvature) up to ~1e-3 near the span ends, zero on the
//   wraps (the sheaves hold the chain in their plane). Edge plates bend 30% less than
//   the middle ones (the pins' retained ends hold them square).
// * Twist. Plates are perpendicular to their pins, so a pin's tilt about the chain direction
//   twists its plates: the sheaves spreading under the clamping force tilt the pins by up to
//   pinTilt in the wraps (sin^2 over the wrap, opposite signs on the two pulleys), plus a
//   fixed per-pin scatter. phi0, phi1 are the tilts of the plate's two pins. The contact
//   points are placed on the untilted pin (the tilt moves them by at most z * tilt ~ 15 um).
// * Fields: `stress`, the axial stress on the plate's +z face, sigma(p) = E (strain -
//   (t/2) u''), with u'' from the Hermite bending (linear in p), so f0, f1 are its end values
//   and g0 = g1 = f1 - f0; `stress_minus_z`, the same on the -z face (E (strain + (t/2) u''));
//   `tension`, the plate's axial force E A strain in N (constant along it).
// * Rigid bodies (pins, pulleys; each can be left out). Sheaves first: the driver's fixed and
//   moving sheave, then the driven's; a cone of 11 degrees each, placed so that the groove is
//   the pins' length wide at the pulley's running radius (the moving sheave's axial position
//   is what sets a CVT's ratio) and turning at speed / radius. Then per joint k (pin k) a
//   rocker pin pair: two D-shaped pins, 0.8 mm x 2.8 mm, 2 mm longer than the chain is wide,
//   back to back across the joint, their axes along z tilted by the pin's tilt, x along the
//   chain at the joint.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "chain/chain.hpp"

namespace stripview {

struct DemoParams {
    int links = 100;            // links around the chain: even, 50..20000
    int plates = 0;             // > 0: a plate-count target that sets links (demoLinkCount)
    int platesAcross = 10;      // plates per link across the width, 1..64
    int frames = 120;           // frames of the recording, >= 1
    double duration = 2.0;      // s: frame k is at k * duration / frames (60 fps by default)
    double ratio = 1.6;         // R_driven / R_driver, 0.4..2.5 (> 1 underdrive)
    double centreDistance = 0;  // m between the pulley axes; 0: a quarter of the chain length
    double speed = 0.2;         // m/s along the pitch line, 0..100: slow motion (a real chain
                                // runs at 5..30 m/s, several pitches per frame)
    double tightTension = 1500; // N per plate in the tight span (chain tension / platesAcross:
                                // the transmitted torque scales with the chain width); 1500 N
                                // is ~360 MPa on the net section, a working chain's load
    double slackTension = 150;  // N per plate in the slack span, 0 < slack <= tight (1 - ripple)
    double torqueRipple = 0.1;  // relative amplitude of the tight tension's ripple, 0..0.5
    double rippleFrequency = 1.5;  // Hz, >= 0
    double misalignment = 1.5e-3;  // m: the driven groove plane's z offset, |.| <= 5 mm (a CVT's
                                   // movable sheaves sit on opposite sides, so some is inherent)
    double youngModulus = 210e9;   // Pa, 50e9..500e9: the plates' stiffness (steel); a stiffer
                                   // plate stretches and bends less under the same loads
    double pinTilt = 1e-3;         // rad: peak pin tilt in the wraps, |.| <= 0.01
    double pinTiltScatter = 3e-4;  // rad: per-pin tilt scatter (uniform +-), 0..0.01
    uint64_t seed = 1;             // of the pitch sequence and the pin scatter
    bool mixedPitch = true;        // mix 9.5 mm links into the 8.7 mm ones
    double longFraction = 0.4;     // share of 9.5 mm links when mixedPitch, 0..1
    bool pins = true;              // rigid bodies: a rocker pin pair in every joint
    bool pulleys = true;           // rigid bodies: the fixed and moving sheave of both pulleys
    // The bodies carry a field (ChainInfo::bodyField "contact force" [N]): each pin of a pair
    // the force it carries across its joint, the chain tension there (the tension of one
    // plate at the pin's place on the pitch line times platesAcross); a sheave 0. Off by
    // default: the demo's files and pictures stay those without it (`demo --pin-forces`).
    bool pinForces = false;
};

// Throws std::invalid_argument whose message starts with the parameter's name ("ratio: ...")
// for the first parameter out of its range. Geometry that cannot be built (too few links for
// the ratio, a centre distance that does not fit the chain) is found by DemoChain's
// constructor, which throws the same way.
void validateDemoParams(const DemoParams& p);

// The link count the parameters ask for: links, or with a plates target the even number
// nearest plates / platesAcross (2 * round(plates / (2 platesAcross))).
int demoLinkCount(const DemoParams& p);

// The four pieces of the pitch line in the order the chain runs through them.
enum class DemoSegment : uint8_t { SlackSpan, DrivenArc, TightSpan, DriverArc };

// The pitch line at one instant (z = 0 is the driver's groove plane).
struct DemoGeometry {
    glm::dvec2 driverCentre{0.0}, drivenCentre{0.0};
    double driverRadius = 0, drivenRadius = 0;
    double centreDistance = 0;
    double spanLength = 0;                  // each straight span, tangent point to tangent point
    double driverWrap = 0, drivenWrap = 0;  // wrap angles, rad
    double pathLength = 0;                  // of the smooth pitch line (arcs, not chords)
    glm::dvec2 segmentStart[4];             // where each DemoSegment begins (tangent points)
    double segmentStartS[5] = {0, 0, 0, 0, 0};  // path coordinate s of each; [4] = pathLength
};

struct DemoPin {
    glm::dvec3 position{0.0};  // on the pitch line; z = the elastic line's lateral offset
    double s = 0;              // path coordinate, unwrapped: increases with the pin index
    DemoSegment segment = DemoSegment::SlackSpan;
    double lateralSlope = 0;   // dz/ds of the elastic line at the pin
    double tilt = 0;           // rad about the chain direction: the twist of its plates
    double tension = 0;        // N per plate at the pin (the pitch line's tension there)
};

struct DemoPose {
    double time = 0;
    DemoGeometry geometry;        // the driven radius is the one that closes the chain now
    std::vector<DemoPin> pins;    // one per link: link k spans pin k -> pin (k + 1) % links
    std::vector<double> strain;   // per link: its plates' |B - A| / pitch - 1
};

class DemoChain : public FrameSource {
public:
    explicit DemoChain(const DemoParams& params);

    const ChainInfo& info() const override { return info_; }
    // The states at any finite time (throws std::invalid_argument otherwise), field number
    // `field` of info().fields in f0 g0 f1 g1.
    void statesAt(double time, std::vector<StripState>& out, size_t field = 0) const;
    DemoPose poseAt(double time) const;
    void statesFromPose(const DemoPose& pose, std::vector<StripState>& out, size_t field = 0) const;
    // The rigid bodies (info().bodyType order) at a time or pose.
    void bodiesAt(double time, std::vector<BodyPose>& out) const;
    void bodiesFromPose(const DemoPose& pose, std::vector<BodyPose>& out) const;

    const DemoParams& params() const { return params_; }  // links resolved from plates
    int links() const { return params_.links; }
    int platesAcross() const { return params_.platesAcross; }
    const DemoGeometry& nominalGeometry() const { return nominal_; }  // at t = 0
    double chainLength() const { return chainLength_; }  // sum of unloaded pitches
    double linkPitch(size_t link) const { return pitch_[link]; }
    // Plate i belongs to link i / platesAcross; its z slot and offset from the pin centre.
    int plateSlot(size_t plate) const { return slot_[plate]; }
    double plateZ(size_t plate) const { return z_[plate]; }

protected:
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override;
    void readBodies(size_t frame, std::vector<BodyPose>& out) override;

private:
    void addBodyTypes();
    DemoParams params_;
    ChainInfo info_;
    std::vector<double> pitch_, netArea_;  // per link
    std::vector<double> pinScatter_;       // per pin
    std::vector<int> slot_;                // per plate
    std::vector<double> z_, widthFactor_;  // per plate
    double driverRadius_ = 0, drivenRadius_ = 0, centreDistance_ = 0;
    DemoGeometry nominal_;
    double chainLength_ = 0;
    double pinLength_ = 0;        // m, along z
    uint32_t pinType_ = 0;        // index into info_.bodyTypes
};

}  // namespace stripview
