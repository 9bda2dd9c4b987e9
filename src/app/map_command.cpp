// `stripview map FILE --quantity strain --by plate|position -o map.png`: a chain map, time
// down and plates (or positions along the chain's path) across, as a PNG heatmap with axes and
// colour bar (PNG, JPEG, SVG, PDF), or as CSV (analysis/chain_map.hpp). `--body-field`: the
// bodies' own field, a column per body.
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "analysis/chain_map.hpp"
#include "analysis/compare_runs.hpp"
#include "analysis/plot.hpp"
#include "analysis/plot_file.hpp"
#include "app/analysis_input.hpp"
#include "app/chain_input.hpp"
#include "app/commands.hpp"
#include "app/compare_input.hpp"
#include "chain/csv_results.hpp"
#include "io/json_input.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "image/image.hpp"

namespace stripview::app {

namespace {

struct MapArgs {
    std::string input, output, quantity = "strain", by = "plate", range = "auto", colormap = "viridis", compare;
    double rangeMin = std::numeric_limits<double>::quiet_NaN(), rangeMax = std::numeric_limits<double>::quiet_NaN();
    double from = -std::numeric_limits<double>::infinity(), to = std::numeric_limits<double>::infinity();
    int width = 1000, height = 700;
    size_t bins = 400;
    bool bodyField = false;
};

int runMap(const MapArgs& a) {
    return reportFailures("map", printable(a.input), [&] {
        std::vector<std::string> kinds = plotFileKinds();
        kinds.push_back("csv");
        const std::string kind = outputKind(a.output, kinds);
        const MapRange range = a.range == "frame"       ? MapRange::Frame
                               : a.range == "fixed"     ? MapRange::Fixed
                               : a.range == "symmetric" ? MapRange::Symmetric
                               : a.range == "auto"      ? MapRange::Auto
                                                        : MapRange::Global;
        const bool given = !std::isnan(a.rangeMin) || !std::isnan(a.rangeMax);
        if (range == MapRange::Fixed && !(a.rangeMin < a.rangeMax))
            throw InputError("--range fixed: needs --range-min < --range-max");
        if (range != MapRange::Fixed && given) throw InputError("--range-min/--range-max: only with --range fixed");
        if (a.bodyField && a.by != "plate") throw InputError("--body-field: a column per body, not with --by " + a.by);
        if (a.bodyField && !a.compare.empty()) throw InputError("--body-field: not with --compare");
        checkOutputName(a.output);  // before any work
        checkOutputIsNotInput(a.output, {a.input, a.compare});
        std::unique_ptr<FrameSource> source = openRun(a.input);
        const ChainInfo& info = source->info();
        const std::vector<QuantitySpec> q = parseQuantityList(info, "--quantity", a.quantity);
        if (q.size() != 1) throw InputError("--quantity: a map shows one quantity, got '" + printable(a.quantity, 60) + "'");
        refuseDifference(q, info, "--quantity");
        TimeWindow window = timeWindow(a.from, a.to);
        if (framesInWindow(info, window).empty()) throw InputError("--from/--to: no frame in the window");
        // --compare: B read at A's frame times inside B's run (analysis/compare_runs.hpp).
        const CompareInput b = openCompare("map", info, a.input, a.compare, window);
        const QuantitySpec qb = b ? quantitiesOfB(info, b.atA->info(), q, a.compare).front() : q.front();  // by name
        std::error_code ec;
        ProgressLine progress("map", std::filesystem::file_size(a.input, ec) > (16u << 20) && !ec);
        const MapAxis by = a.bodyField ? MapAxis::Body : a.by == "position" ? MapAxis::Position : MapAxis::Plate;
        const size_t maxRows = kind != "csv" ? size_t(a.height) : 0;  // a picture: no more rows than pixels
        ChainMap m = computeChainMap(*source, q.front(), by, a.bins, window,
                                     [&](size_t d, size_t t) { return progress(d, t); }, maxRows);
        if (b) {
            const PathFrame path = sourcePathFrame(*source);  // B's bins at A's places
            m = differenceMap(m, computeChainMap(*b.atA, qb, by, a.bins, window,
                                                 [&](size_t d, size_t t) { return progress(d, t); }, maxRows, &path));
        }
        progress.clear();
        if (kind == "csv") {
            const std::string text = b ? differenceMapCsv(m, info) : chainMapCsv(m, info);
            writeFileAtomically(a.output, text.data(), text.size());
        } else {
            const HeatmapPlot plot = b ? differenceMapPlot(m, info, range, a.rangeMin, a.rangeMax)
                                          : chainMapPlot(m, info, range, parseColorMap(a.colormap), a.rangeMin, a.rangeMax);
            writePlot(heatmapLayout(plot, a.width, a.height), a.output);
        }
        return kExitOk;
    });
}

}  // namespace

CommandRun addMapCommand(CLI::App& app) {
    auto a = std::make_shared<MapArgs>();
    CLI::App* cmd = app.add_subcommand("map", "A chain map: a quantity over time (down) and plates or positions along the chain (across): PNG, JPEG, SVG, PDF or CSV");
    cmd->add_option("FILE", a->input, "results file: .svr or .csv")->required();
    cmd->add_option("-o,--output", a->output, "output: .png, .jpg, .svg or .pdf (heatmap with axes and colour bar) or .csv")->required();
    cmd->add_option("--quantity", a->quantity, "strain, twist, twist_rate, curvature, slope or field:NAME")->capture_default_str();
    cmd->add_option("--by", a->by, "plate: a column per plate; position: bins along the chain path, fixed in space")
        ->check(CLI::IsMember({"plate", "position"}))->capture_default_str();
    cmd->add_flag("--body-field", a->bodyField,
                  "the bodies' own field instead (the results' body field, e.g. the demo pins' contact force in N): "
                  "a column per body (pins, sheaves)");
    cmd->add_option("--bins", a->bins, "--by position: bins along the path")->capture_default_str()->check(CLI::Range(1, 100000));
    cmd->add_option("--range", a->range,
                    "colour range: global (all frames), frame (per row), fixed, symmetric (centred at zero), auto "
                    "(symmetric for a signed quantity on a diverging map, else global)")
        ->check(CLI::IsMember({"auto", "global", "frame", "fixed", "symmetric"}))->capture_default_str();
    cmd->add_option("--range-min", a->rangeMin, "--range fixed: the low end");
    cmd->add_option("--range-max", a->rangeMax, "--range fixed: the high end");
    cmd->add_option("--colormap", a->colormap, "viridis | cividis | batlow | coolwarm | vik | roma (--compare: always coolwarm, centred at zero)")->check(CLI::IsMember(colorMapList()))->capture_default_str();
    cmd->add_option("--compare", a->compare,
                    "B: a second run of the same chain; the map of A - B (coolwarm, centred at zero), B interpolated "
                    "at A's frame times (rows: A's frames inside B's run)");
    cmd->add_option("--from", a->from, "first time, s");
    cmd->add_option("--to", a->to, "last time, s");
    cmd->add_option("--width", a->width, "image width, pixels (PDF: points)")->capture_default_str()->check(CLI::Range(160, 8192));
    cmd->add_option("--height", a->height, "image height, pixels (PDF: points)")->capture_default_str()->check(CLI::Range(120, 8192));
    return [a] { return runMap(*a); };
}

}  // namespace stripview::app
