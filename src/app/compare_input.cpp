#include "app/compare_input.hpp"

#include "app/chain_input.hpp"

#include <cstdio>

#include "chain/csv_results.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/text.hpp"
#include "viewer/compare.hpp"

namespace stripview::app {

CompareInput openCompare(const char* command, const ChainInfo& a, const std::string& nameA, const std::string& nameB,
                         TimeWindow& window) {
    CompareInput c;
    if (nameB.empty()) return c;
    c.source = openRun(nameB);
    const ChainInfo& b = c.source->info();
    checkComparable(a, b, nameA, nameB);
    const size_t asked = framesInWindow(a, window).size();
    window = commonWindow(a, b, window, nameA, nameB);
    const size_t kept = framesInWindow(a, window).size();
    if (kept < asked)
        std::cerr << "stripview " << command << ": note: " << asked - kept << " of " << printable(nameA, 80) << "'s "
                  << asked << " frames are outside " << printable(nameB, 80) << "'s run ("
                  << formatValue(b.frameTimes.front(), 6) << " .. " << formatValue(b.frameTimes.back(), 6)
                  << " s), left out\n";
    c.atA = std::make_unique<ResampledSource>(*c.source, frameTimesIn(a, window));
    return c;
}

std::vector<QuantitySpec> quantitiesOfB(const ChainInfo& a, const ChainInfo& b, const std::vector<QuantitySpec>& q,
                                        const std::string& nameB) {
    std::vector<QuantitySpec> out = q;
    for (QuantitySpec& s : out) {
        if (s.quantity != Quantity::Field) continue;
        const FieldInfo& f = a.fields[s.field];
        s.field = b.fieldIndex(f.name);
        if (s.field == b.fieldCount())
            throw InputError("--compare: " + printable(nameB, 80) + " has no field '" + printable(f.name, 40) + "'");
        if (b.fields[s.field].unit != f.unit)
            throw InputError("--compare: field '" + printable(f.name, 40) + "' is in [" + printable(f.unit, 20) +
                             "] in A and in [" + printable(b.fields[s.field].unit, 20) + "] in " + printable(nameB, 80));
    }
    return out;
}

void refuseDifference(const std::vector<QuantitySpec>& q, const ChainInfo& a, const std::string& option) {
    for (const QuantitySpec& s : q)
        if (s.difference)
            throw InputError(option + ": " + printable(quantitySpecName(a, s), 40) +
                             ": give the quantity and --compare B (the columns A, B and A - B)");
}

}  // namespace stripview::app
