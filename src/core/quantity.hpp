// Scalar quantities of a plate: what colouring, time histories, chain maps and envelopes show.
// Besides the stored fields, the strip state itself says how the plate deforms (spec sections
// 2-5), so these need no extra data:
//
//   strain      L/l - 1                                  (-)      constant along the plate
//   twist       phi1 - phi0                              (rad)    constant
//   twist_rate  (phi1 - phi0) / l                        (rad/m)  constant
//   curvature   d2u/ds2 = (du0 H1'' + du1 H3'') / L      (1/m)    linear in p
//   slope       du/ds   =  du0 H1'  + du1 H3'            (-)      quadratic in p
//
// All of them are of the physical (unzoomed) state. Each is written in the form the fields
// already have, a cubic Hermite f0 g0 f1 g1 over the axial coordinate p (g: d/dp), which
// reproduces a constant, linear or quadratic quantity exactly. The renderer draws a quantity by
// sending these four numbers in the field's place: the shader's per-vertex field evaluation
// then gives the quantity at every vertex, with no extra uniform and the same packing.
//
// How to use:
//   Quantity q;
//   if (!quantityFromName("curvature", q)) ...;         // "field" is not a name: fields have theirs
//   HermiteValues h = quantityHermite(state, type.pitch, q);   // what is drawn per vertex
//   double v = plateValue(h);                           // one number per plate: the peak
#pragma once

#include <string>

#include "core/strip.hpp"

namespace stripview {

enum class Quantity { Field, Strain, Twist, TwistRate, Curvature, Slope };

struct QuantityInfo {
    Quantity quantity;
    const char* name;         // as typed: "strain", "twist_rate", ...
    const char* unit;         // "" when dimensionless
    const char* description;  // for --help and the web viewer's menu
    // Its sign is a direction (stretched or compressed, bent or twisted either way): zero is
    // its natural middle, where a diverging colour map centres it (range=auto).
    bool signedValue = false;
};

// The kinematic quantities (every Quantity but Field), in menu order.
const QuantityInfo* kinematicQuantities(size_t& count);
const QuantityInfo& quantityInfo(Quantity q);  // Field: name "field", unit ""
// False when `name` is not a kinematic quantity's name.
bool quantityFromName(const std::string& name, Quantity& out);

// A cubic Hermite over p in [0, 1]: value and p-derivative at both ends (the field's form).
struct HermiteValues {
    double f0 = 0, g0 = 0, f1 = 0, g1 = 0;
};

HermiteValues fieldHermite(const StripState& s);
// The quantity of state `s` of a plate of pitch `l` (Field: the state's own field numbers).
HermiteValues quantityHermite(const StripState& s, double l, Quantity q);
double hermiteAt(const HermiteValues& h, double p);
// The value of largest magnitude over p in [0, 1], with its sign: the peak stress, the peak
// curvature. This is a plate's one number in histories, maps and envelopes.
double plateValue(const HermiteValues& h);
// The smallest and largest value over p in [0, 1] (for a colour range that holds every vertex).
void hermiteRange(const HermiteValues& h, double& lo, double& hi);

// A plate drawn in one colour (an envelope, a difference): the constant v in Hermite form.
inline HermiteValues constantHermite(double v) { return {v, 0, v, 0}; }
// Writes h into the state's field numbers (what the renderer packs and the shader evaluates).
void setField(StripState& s, const HermiteValues& h);

}  // namespace stripview
