#include "app/compare_input.hpp"

#include <cstdio>

#include "chain/csv_results.hpp"
#include "io/text.hpp"
#include "viewer/compare.hpp"

namespace stripview::app {

CompareInput openCompare(const char* command, const ChainInfo& a, const std::string& nameA, const std::string& nameB,
                         TimeWindow& window) {
    CompareInput c;
    if (nameB.empty()) return c;
    c.source = openResults(nameB);
    const ChainInfo& b = c.source->info();
    checkComparable(a, b, nameA, nameB);
    const size_t asked = framesInWindow(a, window).size();
    window = commonWindow(a, b, window, nameA, nameB);
    const size_t kept = framesInWindow(a, window).size();
    if (kept < asked)
        std::fprintf(stderr, "stripview %s: note: %zu of %s's %zu frames are outside %s's run (%g .. %g s), left out\n",
                     command, asked - kept, printable(nameA, 80).c_str(), asked, printable(nameB, 80).c_str(),
                     b.frameTimes.front(), b.frameTimes.back());
    c.atA = std::make_unique<ResampledSource>(*c.source, frameTimesIn(a, window));
    return c;
}

}  // namespace stripview::app
