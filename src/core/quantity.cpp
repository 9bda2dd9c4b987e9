#include "core/quantity.hpp"

#include <algorithm>
#include <cmath>

namespace stripview {

namespace {

const QuantityInfo kKinematic[] = {
    {Quantity::Strain, "strain", "", "stretch of the chord, L/l - 1", true},
    {Quantity::Twist, "twist", "rad", "twist of one pin line against the other, phi1 - phi0", true},
    {Quantity::TwistRate, "twist_rate", "rad/m", "twist per length, (phi1 - phi0) / l", true},
    {Quantity::Curvature, "curvature", "1/m", "bending curvature of the axis, d2u/ds2 (varies along the plate)", true},
    {Quantity::Slope, "slope", "", "bending slope of the axis, du/ds (varies along the plate)", true},
};
const QuantityInfo kField{Quantity::Field, "field", "", "a stored field of the plates"};

}  // namespace

const QuantityInfo* kinematicQuantities(size_t& count) {
    count = sizeof kKinematic / sizeof kKinematic[0];
    return kKinematic;
}

const QuantityInfo& quantityInfo(Quantity q) {
    for (const QuantityInfo& i : kKinematic)
        if (i.quantity == q) return i;
    return kField;
}

bool quantityFromName(const std::string& name, Quantity& out) {
    for (const QuantityInfo& i : kKinematic)
        if (name == i.name) {
            out = i.quantity;
            return true;
        }
    return false;
}

HermiteValues fieldHermite(const StripState& s) { return {s.f0, s.g0, s.f1, s.g1}; }

HermiteValues quantityHermite(const StripState& s, double l, Quantity q) {
    const double L = glm::length(s.B - s.A);
    switch (q) {
        case Quantity::Field: return fieldHermite(s);
        case Quantity::Strain: return constantHermite(L / l - 1);
        case Quantity::Twist: return constantHermite(s.phi1 - s.phi0);
        case Quantity::TwistRate: return constantHermite((s.phi1 - s.phi0) / l);
        case Quantity::Curvature: {
            // u = L (du0 H1 + du1 H3), s = L p: d2u/ds2 = (du0 H1'' + du1 H3'') / L with
            // H1'' = 6p - 4, H3'' = 6p - 2. A chord of zero length takes l (no division by 0).
            const double len = L > 0 ? L : l;
            const double k0 = (-4 * s.du0 - 2 * s.du1) / len, k1 = (2 * s.du0 + 4 * s.du1) / len;
            return {k0, k1 - k0, k1, k1 - k0};
        }
        case Quantity::Slope:
            // du/ds = du0 H1' + du1 H3'; its p-derivative is du0 H1'' + du1 H3''.
            return {s.du0, -4 * s.du0 - 2 * s.du1, s.du1, 2 * s.du0 + 4 * s.du1};
    }
    return {};
}

double hermiteAt(const HermiteValues& h, double p) {
    const double p2 = p * p, p3 = p2 * p;
    return h.f0 * (1 - 3 * p2 + 2 * p3) + h.g0 * (p - 2 * p2 + p3) + h.f1 * (3 * p2 - 2 * p3) + h.g1 * (p3 - p2);
}

namespace {

// The ends and the interior stationary points of the cubic: where its extremes over [0, 1] are.
template <class F>
void forEachCandidate(const HermiteValues& h, F visit) {
    visit(0.0);
    visit(1.0);
    // d/dp = a p^2 + b p + c, from the basis derivatives.
    const double a = 6 * h.f0 + 3 * h.g0 - 6 * h.f1 + 3 * h.g1;
    const double b = -6 * h.f0 - 4 * h.g0 + 6 * h.f1 - 2 * h.g1;
    const double c = h.g0;
    const double scale = std::abs(a) + std::abs(b) + std::abs(c);
    if (!(scale > 0)) return;
    if (std::abs(a) <= 1e-12 * scale) {
        if (b != 0) visit(-c / b);
        return;
    }
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return;
    const double r = std::sqrt(disc);
    visit((-b - r) / (2 * a));
    visit((-b + r) / (2 * a));
}

}  // namespace

double plateValue(const HermiteValues& h) {
    double best = h.f0;
    forEachCandidate(h, [&](double p) {
        if (!(p >= 0 && p <= 1)) return;
        const double v = hermiteAt(h, p);
        if (std::abs(v) > std::abs(best)) best = v;
    });
    return best;
}

void hermiteRange(const HermiteValues& h, double& lo, double& hi) {
    lo = hi = h.f0;
    forEachCandidate(h, [&](double p) {
        if (!(p >= 0 && p <= 1)) return;
        const double v = hermiteAt(h, p);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    });
}

void setField(StripState& s, const HermiteValues& h) {
    s.f0 = h.f0;
    s.g0 = h.g0;
    s.f1 = h.f1;
    s.g1 = h.g1;
}

}  // namespace stripview
