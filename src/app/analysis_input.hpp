// What the analysis commands (`history`, `map`, `info`'s worst plates) parse alike: plate
// lists, quantity lists, a probe point, a time window, the output's form. Bad text throws
// InputError naming the option and the value.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "analysis/envelope.hpp"
#include "chain/chain.hpp"
#include "chain/quantity_spec.hpp"

namespace stripview::app {

// "560,561,600:603" -> {560, 561, 600, 601, 602, 603}; each < the chain's plate count.
std::vector<size_t> parsePlateList(const ChainInfo& info, const std::string& text);
// The same for --bodies: each < the chain's body count (InputError for a run without bodies).
std::vector<size_t> parseBodyList(const ChainInfo& info, const std::string& text);
// "strain,field:stress" -> the specs (chain/quantity_spec.hpp), in that order; at most
// kMaxQuantities (as many as a chain has fields), or InputError naming the option.
constexpr size_t kMaxQuantities = 256;
std::vector<QuantitySpec> parseQuantityList(const ChainInfo& info, const std::string& option, const std::string& text);
// "X,Y,Z" (m, finite, |x| <= 1e6) -> the point.
glm::dvec3 parsePoint(const std::string& option, const std::string& text);
// --from / --to as a window; from <= to.
TimeWindow timeWindow(double from, double to);
// The output's extension among `allowed` (lower case, without the dot), or InputError
// "-o: h.txt: end the name in .csv, .json, .png or .svg".
std::string outputKind(const std::string& path, const std::vector<std::string>& allowed);

// A progress line on a terminal ("stripview map: 42%") while a pass runs; clear() removes it.
class ProgressLine {
public:
    ProgressLine(const char* command, bool enabled);
    ~ProgressLine();
    bool operator()(size_t done, size_t total);
    void clear();

private:
    const char* command_;
    bool enabled_;
    int shown_ = -1;
};

}  // namespace stripview::app
