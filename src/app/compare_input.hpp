// `history A --compare B` and `map A --compare B` open B alike: the same chain as A
// (viewer/compare.hpp checkComparable), the window clipped to B's run, B read at A's frame
// times in it (analysis/compare_runs.hpp). A note on stderr says how many of A's frames the
// clip left out.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "analysis/compare_runs.hpp"
#include "analysis/envelope.hpp"
#include "chain/chain.hpp"
#include "chain/quantity_spec.hpp"

namespace stripview::app {

struct CompareInput {
    std::unique_ptr<FrameSource> source;    // B as read
    std::unique_ptr<ResampledSource> atA;   // B at A's frame times inside `window`
    explicit operator bool() const { return bool(atA); }
};

// Nothing when nameB is empty; else B opened and `window` clipped. InputError (one line) when
// B is not the same chain or no frame of A is inside B's run.
CompareInput openCompare(const char* command, const ChainInfo& a, const std::string& nameA, const std::string& nameB,
                         TimeWindow& window);

// A's quantities as B is read for them: a field by its name and unit in B (B may store its
// fields in another order), the others as they are. InputError (one line, naming the field
// and B) when B has no such field or stores it in another unit.
std::vector<QuantitySpec> quantitiesOfB(const ChainInfo& a, const ChainInfo& b, const std::vector<QuantitySpec>& q,
                                        const std::string& nameB);

// diff:Q in `option`: history and map take A - B from --compare, never from the quantity.
// InputError naming the option.
void refuseDifference(const std::vector<QuantitySpec>& q, const ChainInfo& a, const std::string& option);

}  // namespace stripview::app
