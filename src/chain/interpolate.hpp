// States between frames, for playback at any time.
//
//   FrameCache cache;                                   // one per source, kept by the caller
//   statesAtTime(source, t, states, cache);             // t anywhere; clamped to the frames
//   statesAtTime(source, t, states, cache, 2);          // the same with field 2
//   BodyCache bodies;
//   bodiesAtTime(source, t, poses, bodies);             // pins, sheaves: rigid poses at t
//   if (!framesReadyAt(source, t)) requestFramesAt(source, t);   // a streamed source: ask first
//
// Linear in time. Frames of a chain simulation are dense (a plate moves a small part of its
// pitch between frames) and twist and bending are small (1e-4), so a higher-order curve
// would change nothing visible while reading more frames per time.
//
// The chord is the exception to "every number linearly": A and B interpolated on their own
// shorten the chord of a plate that turns, by a factor cos(theta/2) at the midpoint for a
// turn theta between the two frames. On a pulley of radius 50 mm a plate moving a tenth of
// its 8.7 mm pitch per frame turns 0.017 rad, a false strain of theta^2/8 = 4e-5: 40 % of a
// 1e-4 strain, and the renderer zooms strain 100x. So lerp interpolates the chord midpoint
// and the chord length linearly and the chord direction by normalized linear interpolation;
// the strain L/l - 1 between two frames is then exactly the linear blend of theirs. (Where
// the direction is undefined, L = 0 or a turn of more than 120 degrees between frames, it
// falls back to A and B on their own.) The twist angles of the second frame are shifted by
// the multiple of 2 pi that brings their mean next to the first's, so a simulation that wraps
// angles to (-pi, pi] does not spin a plate once around between two frames; the shift does
// not change the shape.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "chain/chain.hpp"

namespace stripview {

// The state a fraction t (0..1) of the way from a to b; t = 0 returns a and t = 1 returns b
// exactly. NaN or Inf in either state gives NaN or Inf in the result (findInvalidPlates).
StripState lerp(const StripState& a, const StripState& b, double t);

// The two frames last read, so continuous playback reads each frame once. Bound to the
// first source (and field) it is used with and reset by statesAtTime when used with another;
// reset it (cache = {}) yourself when a new source may reuse the old one's address.
template <class T>
struct TwoFrameCache {
    static constexpr size_t kNone = std::numeric_limits<size_t>::max();
    const FrameSource* source = nullptr;
    size_t field = 0;  // plates: the field read into f0 g0 f1 g1
    size_t frame[2] = {kNone, kNone};
    std::vector<T> states[2];
    size_t reads = 0;  // frame reads made so far
};
using FrameCache = TwoFrameCache<StripState>;
using BodyCache = TwoFrameCache<BodyPose>;

// The states at `time` (seconds), field number `field` in f0 g0 f1 g1: frame k exactly at its
// time, lerp between the two frames that bracket it, the first or last frame before or after
// the range. Throws std::invalid_argument for a NaN time or a source without frames.
void statesAtTime(FrameSource& source, double time, std::vector<StripState>& out, FrameCache& cache,
                  size_t field = 0);
// The same without a cache: reads one or two frames per call.
void statesAtTime(FrameSource& source, double time, std::vector<StripState>& out, size_t field = 0);

// Whether the one or two frames statesAtTime and bodiesAtTime read at `time` are ready
// (FrameSource::frameReady); a source that is not must not be read at that time yet.
// Throws std::invalid_argument as statesAtTime.
bool framesReadyAt(const FrameSource& source, double time);
// Asks for those of them that are not ready (FrameSource::requestFrame).
void requestFramesAt(FrameSource& source, double time);

// A rigid body between two frames: position and field linearly, orientation by spherical
// interpolation along the shorter arc (q and -q are the same turn). t = 0, 1 give a, b exactly.
BodyPose lerp(const BodyPose& a, const BodyPose& b, double t);

// The rigid bodies' poses at `time`, as statesAtTime (nothing for a chain without bodies).
void bodiesAtTime(FrameSource& source, double time, std::vector<BodyPose>& out, BodyCache& cache);

}  // namespace stripview
