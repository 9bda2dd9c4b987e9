// `stripview history FILE --plates 560,561 --quantity strain,field:stress -o h.csv`: per frame
// the quantities of the plates (and of a probe's nearest plate, and with `--body-field
// --bodies 3,7` the bodies' field of those bodies), as CSV, JSON, or a plot
// (PNG, JPEG, SVG, PDF). Reads only the asked plates' bytes per frame from a .svr (analysis/history.hpp).
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "analysis/compare_runs.hpp"
#include "analysis/history.hpp"
#include "analysis/plot.hpp"
#include "analysis/plot_file.hpp"
#include "app/analysis_input.hpp"
#include "app/chain_input.hpp"
#include "app/commands.hpp"
#include "app/compare_input.hpp"
#include "chain/csv_results.hpp"
#include "io/json_input.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "image/image.hpp"
#include "image/legend.hpp"

namespace stripview::app {

namespace {

struct HistoryArgs {
    std::string input, output, plates, quantity = "strain", probe, compare, bodies;
    bool bodyField = false;
    double from = -std::numeric_limits<double>::infinity(), to = std::numeric_limits<double>::infinity();
    int width = 1000, height = 640;
};

int runHistory(const HistoryArgs& a) {
    return reportFailures("history", printable(a.input), [&] {
        std::vector<std::string> kinds = {"csv", "json"};
        for (const std::string& k : plotFileKinds()) kinds.push_back(k);
        const std::string kind = outputKind(a.output, kinds);
        checkOutputName(a.output);  // before any work
        checkOutputIsNotInput(a.output, {a.input, a.compare});
        if (a.bodyField && a.bodies.empty()) throw InputError("--body-field: give --bodies (e.g. --bodies 3,7)");
        if (a.plates.empty() && a.probe.empty() && a.bodies.empty())
            throw InputError("give --plates, --probe or both (or --bodies with --body-field)");
        std::unique_ptr<FrameSource> source = openRun(a.input);
        const ChainInfo& info = source->info();
        HistoryRequest q;
        if (!a.plates.empty()) q.plates = parsePlateList(info, a.plates);
        if (!a.bodies.empty()) {
            q.bodies = parseBodyList(info, a.bodies);
            if (!info.bodiesHaveField) throw InputError("--bodies: the run's bodies carry no field");
        }
        q.quantities = parseQuantityList(info, "--quantity", a.quantity);
        refuseDifference(q.quantities, info, "--quantity");
        if (!a.probe.empty()) q.probe = parsePoint("--probe", a.probe), q.hasProbe = true;
        q.window = timeWindow(a.from, a.to);
        if (framesInWindow(info, q.window).empty())
            throw InputError("--from/--to: no frame in " + formatValue(a.from) + " .. " + formatValue(a.to) + " s");
        // --compare: B read at A's frame times inside B's run (analysis/compare_runs.hpp).
        const CompareInput b = openCompare("history", info, a.input, a.compare, q.window);
        HistoryRequest qb = q;  // B's fields by name, not by A's index
        if (b) qb.quantities = quantitiesOfB(info, b.atA->info(), q.quantities, a.compare);
        ProgressLine progress("history", q.hasProbe && isBigInput(a.input));
        History h = readHistory(*source, q, [&](size_t d, size_t t) { return progress(d, t); });
        if (b) h = compareHistories(h, readHistory(*b.atA, qb, [&](size_t d, size_t t) { return progress(d, t); }));
        progress.clear();
        std::string title = std::filesystem::path(a.input).filename().string();
        if (b) title = "A: " + title + ", B: " + std::filesystem::path(a.compare).filename().string();
        const LinePlot plot = b ? compareHistoryPlot(h, printable(title)) : historyPlot(h, printable(title));
        if (kind == "csv" || kind == "json") {
            const std::string text = kind == "csv" ? historyCsv(h)
                                                   : (b ? compareHistoryJson(h, a.input, a.compare) : historyJson(h, a.input));
            writeFileAtomically(a.output, text.data(), text.size());
        } else {
            writePlot(linePlotLayout(plot, a.width, a.height), a.output);
        }
        return kExitOk;
    });
}

}  // namespace

CommandRun addHistoryCommand(CLI::App& app) {
    auto a = std::make_shared<HistoryArgs>();
    CLI::App* cmd = app.add_subcommand("history", "Time histories of plates' quantities (and of a probe fixed in space): CSV, JSON, or a plot (PNG, JPEG, SVG, PDF)");
    cmd->add_option("FILE", a->input, "results file: .svr or .csv")->required();
    cmd->add_option("-o,--output", a->output, "output: .csv, .json, or a plot: .png, .jpg, .svg or .pdf; written whole or not at all")->required();
    cmd->add_option("--plates", a->plates, "plates, e.g. 560,561 or 600:603");
    cmd->add_option("--quantity", a->quantity, "quantities, comma separated: strain, twist, twist_rate, curvature, slope, field:NAME")
        ->capture_default_str();
    cmd->add_option("--probe", a->probe, "X,Y,Z in m: at each frame the plate whose chord midpoint is nearest");
    cmd->add_option("--bodies", a->bodies, "bodies (pins, sheaves), e.g. 3,7 or 10:12: a column each of the bodies' field");
    cmd->add_flag("--body-field", a->bodyField,
                  "the bodies' own field (the results' body field, e.g. the demo pins' contact force in N) of --bodies");
    cmd->add_option("--compare", a->compare,
                    "B: a second run of the same chain; columns A, B and A - B, B interpolated at A's frame times "
                    "(rows: A's frames inside B's run)");
    cmd->add_option("--from", a->from, "first time, s (default: the first frame)");
    cmd->add_option("--to", a->to, "last time, s (default: the last frame)");
    cmd->add_option("--width", a->width, "plot width, pixels (PDF: points)")->capture_default_str()->check(CLI::Range(160, 8192));
    cmd->add_option("--height", a->height, "plot height, pixels (PDF: points)")->capture_default_str()->check(CLI::Range(120, 8192));
    return [a] { return runHistory(*a); };
}

}  // namespace stripview::app
