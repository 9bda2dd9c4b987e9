#include "chain/interpolate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stripview {

namespace {

double mix(double a, double b, double t) { return (1 - t) * a + t * b; }  // exact at t = 0, 1

void readInto(FrameSource& source, size_t k, size_t field, std::vector<StripState>& out) {
    source.readFrame(k, out, field);
}
void readInto(FrameSource& source, size_t k, size_t, std::vector<BodyPose>& out) { source.readBodyPoses(k, out); }

template <class T>
const std::vector<T>& cached(FrameSource& source, TwoFrameCache<T>& c, size_t k, size_t keep) {
    for (int i = 0; i < 2; ++i)
        if (c.frame[i] == k) return c.states[i];
    const int slot = c.frame[0] == keep ? 1 : 0;  // never evict the other frame of the pair
    c.frame[slot] = TwoFrameCache<T>::kNone;      // a failed read leaves no stale slot
    readInto(source, k, c.field, c.states[slot]);
    ++c.reads;
    c.frame[slot] = k;
    return c.states[slot];
}

// Frames k and k + 1 around `time` and the weight w of k + 1; w = 0 where time is at or
// outside a frame (then only frame k is read).
struct Bracket {
    size_t k = 0;
    double w = 0;
};

Bracket bracket(const std::vector<double>& times, double time) {
    if (times.empty()) throw std::invalid_argument("statesAtTime: the source has no frames");
    if (std::isnan(time)) throw std::invalid_argument("statesAtTime: time is NaN");
    Bracket b;
    if (time >= times.back()) {
        b.k = times.size() - 1;
    } else if (time > times.front()) {
        b.k = size_t(std::upper_bound(times.begin(), times.end(), time) - times.begin()) - 1;
    }
    if (time <= times.front() || time >= times.back() || time == times[b.k]) return b;
    b.w = (time - times[b.k]) / (times[b.k + 1] - times[b.k]);
    return b;
}

template <class T>
void atTime(FrameSource& source, double time, std::vector<T>& out, TwoFrameCache<T>& cache, size_t field) {
    if (cache.source != &source || cache.field != field) {
        cache = TwoFrameCache<T>();
        cache.source = &source;
        cache.field = field;
    }
    const Bracket b = bracket(source.info().frameTimes, time);
    if (b.w == 0) {
        out = cached(source, cache, b.k, b.k + 1);  // playback goes on with k + 1
        return;
    }
    const std::vector<T>& s0 = cached(source, cache, b.k, b.k + 1);
    const std::vector<T>& s1 = cached(source, cache, b.k + 1, b.k);
    out.resize(s0.size());
    for (size_t i = 0; i < s0.size(); ++i) out[i] = lerp(s0[i], s1[i], b.w);
}

}  // namespace

StripState lerp(const StripState& a, const StripState& b, double t) {
    if (t == 0) return a;
    if (t == 1) return b;
    StripState s;
    const glm::dvec3 da = a.B - a.A, db = b.B - b.A;
    const double La = glm::length(da), Lb = glm::length(db);
    bool chordDone = false;
    if (La > 0 && Lb > 0) {
        const glm::dvec3 u = (1 - t) * (da / La) + t * (db / Lb);
        const double n = glm::length(u);
        if (n > 0.5) {  // the two directions are less than 120 degrees apart
            const glm::dvec3 M = (1 - t) * (a.A + a.B) * 0.5 + t * (b.A + b.B) * 0.5;
            const glm::dvec3 h = (0.5 * mix(La, Lb, t) / n) * u;
            s.A = M - h;
            s.B = M + h;
            chordDone = true;
        }
    }
    if (!chordDone) {
        s.A = (1 - t) * a.A + t * b.A;
        s.B = (1 - t) * a.B + t * b.B;
    }
    const double twoPi = 2 * M_PI;
    const double shift = twoPi * std::round(((b.phi0 + b.phi1) - (a.phi0 + a.phi1)) / (2 * twoPi));
    s.phi0 = mix(a.phi0, b.phi0 - shift, t);
    s.phi1 = mix(a.phi1, b.phi1 - shift, t);
    s.du0 = mix(a.du0, b.du0, t);
    s.du1 = mix(a.du1, b.du1, t);
    s.f0 = mix(a.f0, b.f0, t);
    s.g0 = mix(a.g0, b.g0, t);
    s.f1 = mix(a.f1, b.f1, t);
    s.g1 = mix(a.g1, b.g1, t);
    return s;
}

void statesAtTime(FrameSource& source, double time, std::vector<StripState>& out, FrameCache& cache,
                  size_t field) {
    atTime(source, time, out, cache, field);
}

bool framesReadyAt(const FrameSource& source, double time) {
    const Bracket b = bracket(source.info().frameTimes, time);
    return source.frameReady(b.k) && (b.w == 0 || source.frameReady(b.k + 1));
}

void requestFramesAt(FrameSource& source, double time) {
    const Bracket b = bracket(source.info().frameTimes, time);
    for (size_t k = b.k; k <= b.k + (b.w == 0 ? 0 : 1); ++k)
        if (!source.frameReady(k)) source.requestFrame(k);
}

void statesAtTime(FrameSource& source, double time, std::vector<StripState>& out, size_t field) {
    FrameCache cache;
    statesAtTime(source, time, out, cache, field);
}

BodyPose lerp(const BodyPose& a, const BodyPose& b, double t) {
    if (t == 0) return a;
    if (t == 1) return b;
    BodyPose p;
    p.position = (1 - t) * a.position + t * b.position;
    const glm::dquat qb = glm::dot(a.orientation, b.orientation) < 0 ? -b.orientation : b.orientation;
    p.orientation = glm::normalize(glm::slerp(a.orientation, qb, t));
    p.field = mix(a.field, b.field, t);
    return p;
}

void bodiesAtTime(FrameSource& source, double time, std::vector<BodyPose>& out, BodyCache& cache) {
    atTime(source, time, out, cache, 0);
}

}  // namespace stripview
