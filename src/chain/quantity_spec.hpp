// A quantity as the user names it, resolved against a chain: what `--color-by`, `history
// --quantity`, `map --quantity` and the viewers' menus take.
//
//   stress | field:stress   a stored field (a bare name works when it is no quantity's name)
//   strain | twist | twist_rate | curvature | slope    what the strip state says (core/quantity.hpp)
//   max:Q | min:Q | range:Q  the envelope of Q over the run, per plate (Q one of the above)
//   diff:Q                   Q of run A minus Q of run B (comparing two runs, viewer/compare.hpp)
//
// How to use:
//   QuantitySpec q = parseQuantitySpec(info, "max:curvature");   // throws InputError
//   source.readFrame(k, states, q.field);         // the field the quantity needs read
//   double v = plateQuantity(info, i, states[i], q);   // plate i's number (envelopes: of this frame)
//   legend.title = quantityTitle(info, q);        // "max curvature [1/m]"
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "chain/chain.hpp"
#include "core/quantity.hpp"

namespace stripview {

enum class Envelope { None, Max, Min, Range };

struct QuantitySpec {
    Quantity quantity = Quantity::Field;
    size_t field = 0;  // the field read with the states (the shown one for Field, else 0)
    Envelope envelope = Envelope::None;
    bool difference = false;  // diff:Q
    bool operator==(const QuantitySpec& o) const {
        return quantity == o.quantity && field == o.field && envelope == o.envelope && difference == o.difference;
    }
};

// Throws InputError("no field or quantity 'x' (fields: stress, tension; quantities: strain, ...)").
// "" is the first field.
QuantitySpec parseQuantitySpec(const ChainInfo& info, const std::string& text);
// The canonical name: "field:stress", "strain", "max:field:stress".
std::string quantitySpecName(const ChainInfo& info, const QuantitySpec& q);
// The unit ("" when dimensionless) and the legend's title: "stress [MPa]", "max strain".
std::string quantityUnit(const ChainInfo& info, const QuantitySpec& q);
std::string quantityTitle(const ChainInfo& info, const QuantitySpec& q);
// The bodies' field as a title: "contact force [N]" (the name alone without a unit, "body
// field" without a name).
std::string bodyFieldTitle(const ChainInfo& info);

// A quantity whose sign is a direction, centred at zero on a diverging map: a signed kinematic
// quantity (QuantityInfo::signedValue), its max:Q or min:Q, and every diff:Q; not a stored
// field (its sign says nothing the file declares) nor range:Q (never negative).
bool quantitySigned(const QuantitySpec& q);

// Every instantaneous choice as {name, title}: the fields first, then the kinematic quantities;
// with `envelopes`, then max:Q, min:Q and range:Q of each of them (a viewer's colour menu).
std::vector<std::pair<std::string, std::string>> quantityChoices(const ChainInfo& info, bool envelopes = false);

// The instantaneous quantity of plate `plate` in state `s` (read with field q.field), in the
// Hermite form the renderer draws; the envelope is ignored.
HermiteValues plateHermite(const ChainInfo& info, size_t plate, const StripState& s, const QuantitySpec& q);
// Writes every state's field numbers with the quantity, so that what draws, ranges and picks
// the field shows the quantity instead (Field: leaves them as read).
void showQuantity(const ChainInfo& info, const QuantitySpec& q, std::vector<StripState>& states);
// Its one number per plate (the signed peak along the plate, core/quantity.hpp).
inline double plateQuantity(const ChainInfo& info, size_t plate, const StripState& s, const QuantitySpec& q) {
    return plateValue(plateHermite(info, plate, s, q));
}

}  // namespace stripview
