#include "chain/demo_chain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "io/number_format.hpp"

namespace stripview {

namespace {

constexpr double kLongPitch = 0.0095;       // m, the second plate type
constexpr double kPlateClearance = 1e-4;    // m between neighbouring plates across the width
constexpr double kEdgeBendingRelief = 0.3;  // edge plates bend this much less than middle ones
constexpr int kMinLinks = 50;
constexpr int kMaxLinks = 20000;
constexpr int kMaxAcross = 64;
constexpr int kMaxFrames = 1000000;
constexpr double kMaxStrain = 4e-3;         // linear-elastic: below the yield of plate steel (~1500 MPa)
constexpr double kMinRadiusPitches = 2;     // smaller radii make a polygon, not a wrap
constexpr double kConeHalfAngle = 11 * M_PI / 180;  // of the pulley sheaves
constexpr double kPinThickness = 0.8e-3, kPinHeight = 2.8e-3;  // m, each pin of a pair
constexpr double kPinOverhang = 1e-3;       // m beyond the outermost plates, each side

// A rocker pin's cross-section in its frame (x along the chain, y across, from the joint at
// x = 0 back to x = kPinThickness): the rolling face a flat arc bulging to x = 0, the back
// corners rounded.
std::vector<glm::dvec2> rockerPinOutline() {
    std::vector<glm::dvec2> o;
    const double h = 0.5 * kPinHeight, t = kPinThickness, r = 0.3e-3, bulge = 0.12e-3;
    constexpr int kFace = 10, kCorner = 4;
    for (int i = 0; i <= kFace; ++i) {  // rolling face, from the bottom to the top
        const double y = -h + kPinHeight * i / kFace;
        o.emplace_back(bulge * (y / h) * (y / h), y);
    }
    for (int i = 0; i <= kCorner; ++i) {  // top back corner
        const double a = 0.5 * M_PI * i / kCorner;
        o.emplace_back(t - r + r * std::sin(a), h - r + r * std::cos(a));
    }
    for (int i = 0; i <= kCorner; ++i) {  // bottom back corner
        const double a = 0.5 * M_PI * i / kCorner;
        o.emplace_back(t - r + r * std::cos(a), -h + r - r * std::sin(a));
    }
    std::reverse(o.begin(), o.end());  // counter-clockwise
    return o;
}

// The turn taking the body frame's z to the pulley axis (z), its x to angle `turn`, and for
// the moving sheave (facing -z) z to -z.
glm::dquat sheaveOrientation(double turn, bool facingMinusZ) {
    const glm::dquat spin = glm::angleAxis(turn, glm::dvec3(0, 0, 1));
    return facingMinusZ ? spin * glm::angleAxis(M_PI, glm::dvec3(1, 0, 0)) : spin;
}

[[noreturn]] void fail(const std::string& name, const std::string& why) {
    throw std::invalid_argument(name + ": " + why);
}

std::string num(double v) { return formatValue(v, 6); }

// Written so that NaN fails too.
void requireRange(const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
        fail(name, "must be in [" + num(lo) + ", " + num(hi) + "] (got " + num(v) + ")");
}

// SplitMix64: a fixed, platform-independent sequence (std distributions are not).
uint64_t splitMix(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}
// Uniform in [0, 1) for item i of stream `stream` of the seed.
double unitRandom(uint64_t seed, uint64_t stream, uint64_t i) {
    const uint64_t h = splitMix(splitMix(seed ^ (stream * 0xD1B54A32D192ED03ull)) + i);
    return double(h >> 11) * 0x1.0p-53;
}

// The pitch line for given radii: segments in DemoSegment order, counter-clockwise.
struct Path {
    DemoGeometry g;
    glm::dvec2 spanDir[4];   // for the spans (0, 2)
    double arcAngle[4];      // start angle of the arcs (1, 3)
    glm::dvec2 centre[4];
    double radius[4];
};

bool isSpan(int seg) { return seg == 0 || seg == 2; }

Path makePath(double C, double r1, double r2) {
    Path p;
    DemoGeometry& g = p.g;
    g.driverCentre = {0, 0};
    g.drivenCentre = {C, 0};
    g.driverRadius = r1;
    g.drivenRadius = r2;
    g.centreDistance = C;
    // Open-belt common tangents: both touch the circles where the outward normal is n.
    const double sb = (r2 - r1) / C, beta = std::asin(sb), cb = std::cos(beta);
    g.spanLength = C * cb;
    g.driverWrap = M_PI - 2 * beta;
    g.drivenWrap = M_PI + 2 * beta;
    const glm::dvec2 nTop(-sb, cb), nBottom(-sb, -cb);
    g.segmentStart[0] = r1 * nBottom;
    g.segmentStart[1] = g.drivenCentre + r2 * nBottom;
    g.segmentStart[2] = g.drivenCentre + r2 * nTop;
    g.segmentStart[3] = r1 * nTop;
    p.spanDir[0] = {cb, -sb};
    p.spanDir[2] = {-cb, -sb};
    p.arcAngle[1] = -M_PI / 2 - beta;
    p.arcAngle[3] = M_PI / 2 + beta;
    p.centre[1] = g.drivenCentre;
    p.centre[3] = g.driverCentre;
    p.radius[1] = r2;
    p.radius[3] = r1;
    g.segmentStartS[0] = 0;
    g.segmentStartS[1] = g.spanLength;
    g.segmentStartS[2] = g.spanLength + r2 * g.drivenWrap;
    g.segmentStartS[3] = 2 * g.spanLength + r2 * g.drivenWrap;
    g.segmentStartS[4] = g.segmentStartS[3] + r1 * g.driverWrap;
    g.pathLength = g.segmentStartS[4];
    return p;
}

// A path coordinate reduced to one lap: segment, distance into it, and the lap's start.
struct Located {
    int seg;
    double local;  // s - segmentStartS[seg]
    double lapStart;
};

Located locate(const Path& p, double s) {
    const double L = p.g.pathLength;
    double lap = std::floor(s / L);
    double u = s - lap * L;
    if (u >= L) {
        u -= L;
        lap += 1;
    }
    u = std::max(u, 0.0);
    int seg = 3;
    while (seg > 0 && u < p.g.segmentStartS[seg]) --seg;
    return {seg, u - p.g.segmentStartS[seg], lap * L};
}

glm::dvec2 pointOn(const Path& p, int seg, double local) {
    if (isSpan(seg)) return p.g.segmentStart[seg] + local * p.spanDir[seg];
    const double a = p.arcAngle[seg] + local / p.radius[seg];
    return p.centre[seg] + p.radius[seg] * glm::dvec2(std::cos(a), std::sin(a));
}

double segmentLength(const Path& p, int seg) {
    return p.g.segmentStartS[seg + 1] - p.g.segmentStartS[seg];
}

// The first s' > s whose point is `dist` from the point at s (in the plane). On a convex
// path the distance grows with s' over far more than a link, so the segment where it first
// reaches dist holds the answer, found in closed form (line or circle intersection).
double advance(const Path& p, double s, double dist) {
    const Located at = locate(p, s);
    const glm::dvec2 Q = pointOn(p, at.seg, at.local);
    for (int step = 0; step < 4; ++step) {
        const int seg = (at.seg + step) % 4;
        const double base = at.lapStart + (at.seg + step >= 4 ? p.g.pathLength : 0.0) +
                            p.g.segmentStartS[seg];
        const double len = segmentLength(p, seg);
        if (step == 0) {  // on its own segment: exact shortcuts
            const double d = isSpan(seg) ? dist
                             : 2 * p.radius[seg] * std::asin(std::min(1.0, dist / (2 * p.radius[seg])));
            if (at.local + d <= len) return base + at.local + d;
            continue;
        }
        if (glm::length(pointOn(p, seg, len) - Q) < dist) continue;
        double local;
        if (isSpan(seg)) {
            const glm::dvec2 SQ = p.g.segmentStart[seg] - Q;
            const double b = glm::dot(p.spanDir[seg], SQ), c = glm::dot(SQ, SQ) - dist * dist;
            local = -b + std::sqrt(std::max(b * b - c, 0.0));  // the forward root
        } else {
            const double r = p.radius[seg];
            const glm::dvec2 q = Q - p.centre[seg];
            const double rq = glm::length(q);
            const double cv = std::clamp((r * r + rq * rq - dist * dist) / (2 * r * rq), -1.0, 1.0);
            double da = std::atan2(q.y, q.x) + std::acos(cv) - p.arcAngle[seg];  // CCW root
            da -= 2 * M_PI * std::floor((da + M_PI / 2) / (2 * M_PI));
            local = r * da;
        }
        return base + std::clamp(local, 0.0, len);
    }
    throw std::logic_error("demo chain: a link does not fit on the pitch line");
}

// Lateral offset w(s) of the pitch line and dw/ds: clamped-clamped elastic line across each
// span between the groove planes z = 0 (driver) and z = misalignment (driven).
struct Lateral {
    double w, dwds;
};
Lateral lateralAt(const Path& p, double s, double offset) {
    const Located at = locate(p, s);
    const double Ls = p.g.spanLength, x = at.local / Ls;
    const double shape = x * x * (3 - 2 * x), dshape = 6 * x * (1 - x) / Ls;
    switch (at.seg) {
        case 0: return {offset * shape, offset * dshape};
        case 1: return {offset, 0};
        case 2: return {offset * (1 - shape), -offset * dshape};
        default: return {0, 0};
    }
}

// Tension per plate: constant in the spans, exponential along the wraps (capstan-like).
double tensionAt(const Path& p, double s, double tight, double slack) {
    const Located at = locate(p, s);
    const double f = at.local / segmentLength(p, at.seg);
    switch (at.seg) {
        case 0: return slack;
        case 1: return slack * std::pow(tight / slack, f);
        case 2: return tight;
        default: return tight * std::pow(slack / tight, f);
    }
}

// Pin tilt from the sheaves spreading: zero at the tangent points, peak mid-wrap.
double wrapTiltAt(const Path& p, double s, double peak) {
    const Located at = locate(p, s);
    if (isSpan(at.seg)) return 0;
    const double sn = std::sin(M_PI * at.local / segmentLength(p, at.seg));
    return (at.seg == 3 ? peak : -peak) * sn * sn;
}

struct LinkModel {
    const DemoParams& params;
    const std::vector<double>& pitch;
    const std::vector<double>& netArea;
};

double tightTensionAt(const DemoParams& q, double time) {
    return q.tightTension * (1 + q.torqueRipple * std::sin(2 * M_PI * q.rippleFrequency * time));
}

// Lays the loaded links along the pitch line from pin 0 at s0 and returns the path
// coordinate where the last link ends (pin `links`); the chain closes when that is one lap
// after s0. Fills pins and strains when asked.
double layLinks(const Path& p, const LinkModel& m, double s0, double time, std::vector<DemoPin>* pins,
                std::vector<double>* strains) {
    const double tight = tightTensionAt(m.params, time), slack = m.params.slackTension;
    double s = s0;
    for (size_t k = 0; k < m.pitch.size(); ++k) {
        const double pitch = m.pitch[k];
        // The link's tension is taken at its middle as laid unloaded (a two-force member).
        const double sRest = advance(p, s, pitch);
        const double strain = tensionAt(p, 0.5 * (s + sRest), tight, slack) / (m.params.youngModulus * m.netArea[k]);
        const double length = pitch * (1 + strain);
        // Pins have a lateral offset w(s): the in-plane distance is what is left of the link.
        const double w0 = lateralAt(p, s, m.params.misalignment).w;
        double planar = length, next = advance(p, s, planar);
        for (int it = 0; it < 2; ++it) {
            const double dz = lateralAt(p, next, m.params.misalignment).w - w0;
            planar = std::sqrt(length * length - dz * dz);
            next = advance(p, s, planar);
        }
        if (pins) {
            const Located at = locate(p, s);
            const Lateral lat = lateralAt(p, s, m.params.misalignment);
            DemoPin pin;
            pin.position = glm::dvec3(pointOn(p, at.seg, at.local), lat.w);
            pin.s = s;
            pin.segment = DemoSegment(at.seg);
            pin.lateralSlope = lat.dwds;
            pin.tilt = wrapTiltAt(p, s, m.params.pinTilt);
            pin.tension = tensionAt(p, s, tight, slack);
            pins->push_back(pin);
        }
        if (strains) strains->push_back(strain);
        s = next;
    }
    return s;
}

double startOfPinZero(const Path& p, const DemoParams& q, double time) {
    const double s = q.speed * time, L = p.g.pathLength;
    return s - L * std::floor(s / L);
}

// Closure error (m) of the chain on the pitch line with radii r1, r2 at `time`.
double closure(double C, double r1, double r2, const LinkModel& m, double time) {
    const Path p = makePath(C, r1, r2);
    const double s0 = startOfPinZero(p, m.params, time);
    return layLinks(p, m, s0, time, nullptr, nullptr) - s0 - p.g.pathLength;
}

// Secant iteration from two fixed starting points, so the root depends on nothing but the
// inputs. The closure error is close to linear in a radius (slope ~ -wrap angle).
template <class F>
double solveSecant(F h, double x0, double x1) {
    double h0 = h(x0), h1 = h(x1);
    for (int i = 0; i < 60 && std::abs(h1) > 1e-13 && h1 != h0; ++i) {
        const double x2 = x1 - h1 * (x1 - x0) / (h1 - h0);
        x0 = x1;
        h0 = h1;
        x1 = x2;
        h1 = h(x1);
    }
    if (!(std::abs(h1) <= 1e-9)) throw std::logic_error("demo chain: the chain does not close");
    return x1;
}

// Smooth pitch-line length of an open belt, to start the closure solve near its root.
double beltLength(double C, double r1, double r2) {
    const double beta = std::asin((r2 - r1) / C);
    return 2 * C * std::cos(beta) + r1 * (M_PI - 2 * beta) + r2 * (M_PI + 2 * beta);
}

}  // namespace

int demoLinkCount(const DemoParams& p) {
    if (p.plates <= 0) return p.links;
    if (p.platesAcross < 1) return 0;
    return 2 * int(std::lround(double(p.plates) / (2.0 * p.platesAcross)));
}

void validateDemoParams(const DemoParams& p) {
    if (p.platesAcross < 1 || p.platesAcross > kMaxAcross)
        fail("platesAcross", "must be in [1, " + std::to_string(kMaxAcross) + "] (got " +
                                 std::to_string(p.platesAcross) + ")");
    if (p.plates < 0) fail("plates", "must be >= 0 (0: use links; got " + std::to_string(p.plates) + ")");
    const int links = demoLinkCount(p);
    const char* linksName = p.plates > 0 ? "plates" : "links";
    if (links < kMinLinks || links > kMaxLinks)
        fail(linksName, "gives " + std::to_string(links) + " links; must give " +
                            std::to_string(kMinLinks) + ".." + std::to_string(kMaxLinks));
    if (links % 2 != 0)
        fail("links", "must be even: the two lacing patterns alternate around the closed chain (got " +
                          std::to_string(links) + ")");
    if (p.frames < 1 || p.frames > kMaxFrames)
        fail("frames", "must be in [1, " + std::to_string(kMaxFrames) + "] (got " + std::to_string(p.frames) + ")");
    if (!(p.duration > 0 && p.duration <= 1e6)) fail("duration", "must be in (0, 1e6] s (got " + num(p.duration) + ")");
    requireRange("ratio", p.ratio, 0.4, 2.5);
    if (!(p.centreDistance == 0 || (p.centreDistance > 0 && p.centreDistance <= 1e3)))
        fail("centreDistance", "must be 0 (automatic) or in (0, 1000] m (got " + num(p.centreDistance) + ")");
    requireRange("speed", p.speed, 0, 100);
    requireRange("torqueRipple", p.torqueRipple, 0, 0.5);
    requireRange("rippleFrequency", p.rippleFrequency, 0, 1e3);
    const PlateType plate;
    requireRange("youngModulus", p.youngModulus, 50e9, 500e9);
    const double maxTension = kMaxStrain * p.youngModulus * (plate.height - plate.windowHeight) * plate.thickness;
    requireRange("tightTension", p.tightTension, 0, maxTension);
    if (!(p.slackTension > 0 && p.slackTension <= p.tightTension * (1 - p.torqueRipple)))
        fail("slackTension", "must be in (0, tightTension * (1 - torqueRipple)] = (0, " +
                                 num(p.tightTension * (1 - p.torqueRipple)) + "] N (got " + num(p.slackTension) + ")");
    requireRange("misalignment", p.misalignment, -5e-3, 5e-3);
    requireRange("pinTilt", p.pinTilt, -1e-2, 1e-2);
    requireRange("pinTiltScatter", p.pinTiltScatter, 0, 1e-2);
    requireRange("longFraction", p.longFraction, 0, 1);
}

DemoChain::DemoChain(const DemoParams& params) : params_(params) {
    validateDemoParams(params);
    params_.links = demoLinkCount(params);
    const size_t links = size_t(params_.links), across = size_t(params_.platesAcross);

    PlateType shortPlate;
    shortPlate.name = "pitch 8.7 mm";
    info_.types.push_back(shortPlate);
    if (params_.mixedPitch) {
        // The longer plate keeps the pin-to-end distances: length and window grow with it.
        PlateType longPlate = shortPlate;
        const double extra = kLongPitch - shortPlate.pitch;
        longPlate.name = "pitch 9.5 mm";
        longPlate.pitch = kLongPitch;
        longPlate.length += extra;
        longPlate.windowLength += extra;
        info_.types.push_back(longPlate);
    }

    std::vector<uint32_t> linkType(links, 0);
    for (size_t k = 0; k < links; ++k) {
        if (params_.mixedPitch && unitRandom(params_.seed, 1, k) < params_.longFraction) linkType[k] = 1;
        const PlateType& t = info_.types[linkType[k]];
        pitch_.push_back(t.pitch);
        netArea_.push_back((t.height - t.windowHeight) * t.thickness);  // the two ligaments
        pinScatter_.push_back(params_.pinTiltScatter * (2 * unitRandom(params_.seed, 2, k) - 1));
        chainLength_ += t.pitch;
    }

    // Lacing: 2 * across slots; even links take the even slots, odd links the odd ones.
    const double slotPitch = shortPlate.thickness + kPlateClearance;
    const double zMax = 0.5 * double(2 * across - 1) * slotPitch;
    for (size_t k = 0; k < links; ++k)
        for (size_t j = 0; j < across; ++j) {
            const int slot = int(2 * j + k % 2);
            const double z = (slot - 0.5 * double(2 * across - 1)) * slotPitch;
            const double zeta = z / zMax;
            info_.plateType.push_back(linkType[k]);
            slot_.push_back(slot);
            z_.push_back(z);
            widthFactor_.push_back(1 - kEdgeBendingRelief * zeta * zeta);
        }
    for (int f = 0; f < params_.frames; ++f)
        info_.frameTimes.push_back(params_.duration * f / params_.frames);
    info_.fields = {FieldInfo{"stress", "MPa"}, FieldInfo{"stress_minus_z", "MPa"}, FieldInfo{"tension", "N"}};
    // What a study compares demo runs by: the options of `stripview demo` that vary the run.
    info_.parameters = {{"links", double(links), ""},
                        {"plates_across", double(params_.platesAcross), ""},
                        {"ratio", params_.ratio, ""},
                        {"misalignment", params_.misalignment, "m"},
                        {"tension", params_.tightTension, "N"},
                        {"slack_tension", params_.slackTension, "N"},
                        {"stiffness", params_.youngModulus, "Pa"},
                        {"seed", double(params_.seed), ""}};
    pinLength_ = 2 * (zMax + 0.5 * shortPlate.thickness + kPinOverhang);

    // Radii: R2 = ratio R1 and the loaded chain closes at t = 0. The smooth belt length
    // (bisection) gives the starting point; the polygon (chords) is a little shorter.
    const char* geometryName = params_.centreDistance > 0 ? "centreDistance" : "links";
    const double C = params_.centreDistance > 0 ? params_.centreDistance : 0.25 * chainLength_;
    const double ratio = params_.ratio;
    const double r1Max = C / (1 + ratio);  // pitch circles touching
    if (beltLength(C, r1Max, ratio * r1Max) <= chainLength_)
        fail(geometryName, "the chain (" + num(chainLength_) + " m) is too long for a centre distance of " +
                               num(C) + " m: the pulleys would overlap");
    if (2 * C >= chainLength_)
        fail(geometryName, "the chain (" + num(chainLength_) + " m) is too short for a centre distance of " + num(C) + " m");
    double lo = 0, hi = r1Max;
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        const double mid = 0.5 * (lo + hi);
        (beltLength(C, mid, ratio * mid) < chainLength_ ? lo : hi) = mid;
    }
    const double maxPitch = *std::max_element(pitch_.begin(), pitch_.end());
    const LinkModel model{params_, pitch_, netArea_};
    if (std::min(lo, ratio * lo) < kMinRadiusPitches * maxPitch)
        fail(geometryName, "the smaller pulley radius (" + num(std::min(lo, ratio * lo) * 1e3) +
                               " mm) must be at least " + num(kMinRadiusPitches) + " pitches (" +
                               num(kMinRadiusPitches * maxPitch * 1e3) + " mm): use more links or a ratio nearer 1");
    const double r1 = solveSecant([&](double r) { return closure(C, r, ratio * r, model, 0.0); }, lo, lo * (1 + 1e-6));
    if ((1 + ratio) * r1 + shortPlate.height >= C)
        fail(geometryName, "the pulleys would touch: radii " + num(r1) + " and " + num(ratio * r1) +
                               " m at a centre distance of " + num(C) + " m");
    driverRadius_ = r1;
    drivenRadius_ = ratio * r1;
    centreDistance_ = C;
    nominal_ = makePath(C, driverRadius_, drivenRadius_).g;
    addBodyTypes();
}

void DemoChain::addBodyTypes() {
    if (params_.pulleys) {
        const double rMin = std::min(driverRadius_, drivenRadius_), rMax = std::max(driverRadius_, drivenRadius_);
        for (double R : {driverRadius_, drivenRadius_}) {
            BodyType t;
            t.name = R == driverRadius_ ? "driver sheave" : "driven sheave";
            t.kind = BodyKind::Sheave;
            t.coneHalfAngle = kConeHalfAngle;
            t.innerRadius = 0.55 * rMin;
            t.outerRadius = rMax + 0.6 * info_.types[0].height;
            t.hubRadius = 0.8 * t.innerRadius;
            // The shaft crosses the groove to the other sheave: the groove's width at innerRadius.
            t.hubLength = std::max(0.0, pinLength_ - 2 * (R - t.innerRadius) * std::tan(kConeHalfAngle));
            const uint32_t type = uint32_t(info_.bodyTypes.size());
            info_.bodyTypes.push_back(t);
            info_.bodyType.insert(info_.bodyType.end(), {type, type});  // fixed and moving sheave
        }
    }
    if (params_.pins) {
        BodyType pin;
        pin.name = "rocker pin";
        pin.kind = BodyKind::Pin;
        pin.outline = rockerPinOutline();
        pin.length = pinLength_;
        pinType_ = uint32_t(info_.bodyTypes.size());
        info_.bodyTypes.push_back(pin);
        info_.bodyType.insert(info_.bodyType.end(), 2 * size_t(params_.links), pinType_);
        if (params_.pinForces) {
            info_.bodiesHaveField = true;
            info_.bodyField = FieldInfo{"contact force", "N"};
        }
    }
}

DemoPose DemoChain::poseAt(double time) const {
    if (!std::isfinite(time)) fail("time", "must be finite");
    const LinkModel model{params_, pitch_, netArea_};
    // The driven running radius floats to close the chain (chordal action).
    const double r2 = solveSecant(
        [&](double r) { return closure(centreDistance_, driverRadius_, r, model, time); }, drivenRadius_,
        drivenRadius_ * (1 + 1e-6));
    const Path p = makePath(centreDistance_, driverRadius_, r2);
    DemoPose pose;
    pose.time = time;
    pose.geometry = p.g;
    pose.pins.reserve(pitch_.size());
    pose.strain.reserve(pitch_.size());
    layLinks(p, model, startOfPinZero(p, params_, time), time, &pose.pins, &pose.strain);
    for (size_t k = 0; k < pose.pins.size(); ++k) pose.pins[k].tilt += pinScatter_[k];
    return pose;
}

void DemoChain::statesFromPose(const DemoPose& pose, std::vector<StripState>& out, size_t field) const {
    if (field >= info_.fieldCount())
        throw std::out_of_range("demo chain: field " + std::to_string(field) + " of " +
                                std::to_string(info_.fieldCount()));
    const size_t links = pose.pins.size(), across = size_t(params_.platesAcross);
    const double thickness = info_.types[0].thickness;
    out.resize(links * across);
    for (size_t k = 0; k < links; ++k) {
        const DemoPin& a = pose.pins[k];
        const DemoPin& b = pose.pins[(k + 1) % links];
        const double sb = k + 1 < links ? b.s : b.s + pose.geometry.pathLength;
        // Plate slopes relative to its chord, from the elastic line through its two pins.
        const double chordSlope = (b.position.z - a.position.z) / (sb - a.s);
        const double youngMPa = params_.youngModulus * 1e-6;  // the stress fields' unit
        const double strainStress = youngMPa * pose.strain[k];
        for (size_t j = 0; j < across; ++j) {
            const size_t i = k * across + j;
            StripState& s = out[i];
            s.A = a.position + glm::dvec3(0, 0, z_[i]);
            s.B = b.position + glm::dvec3(0, 0, z_[i]);
            s.phi0 = a.tilt;
            s.phi1 = b.tilt;
            s.du0 = (a.lateralSlope - chordSlope) * widthFactor_[i];
            s.du1 = (b.lateralSlope - chordSlope) * widthFactor_[i];
            if (field == 2) {  // tension, N
                s.f0 = s.f1 = params_.youngModulus * netArea_[k] * pose.strain[k];
                s.g0 = s.g1 = 0;
                continue;
            }
            // +z face: sigma = E (strain - (t/2) u''), u'' = (du0 H1'' + du1 H3'') / L; the
            // -z face (field 1) has the bending term's opposite sign.
            const double c = (field == 1 ? -1 : 1) * youngMPa * thickness / (2 * glm::length(s.B - s.A));
            s.f0 = strainStress + c * (4 * s.du0 + 2 * s.du1);
            s.f1 = strainStress - c * (2 * s.du0 + 4 * s.du1);
            s.g0 = s.g1 = s.f1 - s.f0;
        }
    }
}

void DemoChain::statesAt(double time, std::vector<StripState>& out, size_t field) const {
    statesFromPose(poseAt(time), out, field);
}

void DemoChain::bodiesFromPose(const DemoPose& pose, std::vector<BodyPose>& out) const {
    out.clear();
    out.reserve(info_.bodyCount());
    if (params_.pulleys) {
        const DemoGeometry& g = pose.geometry;
        const double travel = params_.speed * pose.time;  // along the pitch line
        const glm::dvec2 centres[2] = {g.driverCentre, g.drivenCentre};
        const double radii[2] = {driverRadius_, drivenRadius_}, planes[2] = {0, params_.misalignment};
        for (int p = 0; p < 2; ++p) {
            const BodyType& t = info_.bodyTypes[info_.bodyType[out.size()]];
            // The face at the running radius is at half the pins' length from the groove plane.
            const double offset = 0.5 * pinLength_ - (radii[p] - t.innerRadius) * std::tan(kConeHalfAngle);
            const double turn = travel / radii[p];  // both turn counter-clockwise with the chain
            for (int side = 0; side < 2; ++side) {
                BodyPose b;
                b.position = glm::dvec3(centres[p], planes[p] + (side == 0 ? -offset : offset));
                b.orientation = sheaveOrientation(turn, side == 1);
                out.push_back(b);
            }
        }
    }
    if (!params_.pins) return;
    const size_t links = pose.pins.size();
    for (size_t k = 0; k < links; ++k) {
        const DemoPin& pin = pose.pins[k];
        const glm::dvec3 d = pose.pins[(k + 1) % links].position - pose.pins[(k + links - 1) % links].position;
        const double along = std::atan2(d.y, d.x);  // the chain's direction at the joint
        const glm::dquat frame = glm::angleAxis(along, glm::dvec3(0, 0, 1)) * glm::angleAxis(pin.tilt, glm::dvec3(1, 0, 0));
        for (int side = 0; side < 2; ++side) {  // the pair back to back across the joint
            BodyPose b;
            if (info_.bodiesHaveField) b.field = float(pin.tension * params_.platesAcross);
            b.position = pin.position;
            b.orientation = side == 0 ? frame : frame * glm::angleAxis(M_PI, glm::dvec3(0, 1, 0));
            out.push_back(b);
        }
    }
}

void DemoChain::bodiesAt(double time, std::vector<BodyPose>& out) const { bodiesFromPose(poseAt(time), out); }

void DemoChain::readBodies(size_t frame, std::vector<BodyPose>& out) {
    if (frame >= info_.frameCount())
        throw std::out_of_range("demo chain: frame " + std::to_string(frame) + " of " +
                                std::to_string(info_.frameCount()));
    bodiesAt(info_.frameTimes[frame], out);
}

void DemoChain::readPlates(size_t frame, size_t field, std::vector<StripState>& out) {
    if (frame >= info_.frameCount())
        throw std::out_of_range("demo chain: frame " + std::to_string(frame) + " of " +
                                std::to_string(info_.frameCount()));
    statesAt(info_.frameTimes[frame], out, field);
}

}  // namespace stripview
