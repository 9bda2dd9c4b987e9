// A parameter study: many runs, each read in one streamed pass (run_summary.hpp), as one table
// of run against its parameters and key numbers (`stripview study`, docs/study.md).
//
// How to use:
//   std::vector<RunNumbers> runs;
//   for (const std::string& p : paths) runs.push_back(studyRun(p));   // never throws: error
//   StudyTable t = studyTable(runs, parseStudyNumbers(""));           // the default numbers
//   std::string csv = studyCsv(t), json = studyJson(t);
//   LinePlot p = studyTrendPlot(t, "tension", true, "study");      // --x tension -o trend.svg
//   // a run as JSON and back (what a worker of a cluster hands back):
//   RunNumbers again = runNumbersFromJson(runNumbersJson(runs[0]));
//   // the small multiples: each run's chain map from the same pass, on one colour range
//   std::vector<RunMap> maps(paths.size());
//   runs[i] = studyRun(paths[i], StudyMapSpec{}, maps[i]);
//   shareMapRange(maps);                   // then heatmapLayout(maps[i].plot, w, h): study_html.hpp
//
// The numbers (--numbers, comma separated; Q is strain or field:NAME):
//   frames, plates, warnings (plausibility findings), range:Q (min and max: of strain over
//   every frame and plate, of a field over the plates' end values, as `info --json`'s
//   strain and fields), worst:Q (the plate of largest |value|: value, plate, frame, time, as
//   `info --json`'s worst). The default: frames, plates, range:strain, worst:strain, then for
//   every field of the runs (in the order they first appear) range:field:NAME and
//   worst:field:NAME, then warnings.
// Columns: file, the parameters (the union over the runs, in the order they first appear,
// empty where a run lacks one), the numbers, error (empty when the run was read). A run that
// could not be read has only its file and its error.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/chain_map.hpp"
#include "analysis/envelope.hpp"
#include "analysis/plot.hpp"
#include "analysis/run_summary.hpp"
#include "chain/chain.hpp"

namespace stripview {

// What a study keeps of one run: its key numbers, not its per-plate envelopes.
struct RunNumbers {
    std::string file, error;  // error: why it could not be read ("" when it was)
    std::vector<RunParameter> parameters;
    size_t frames = 0, plates = 0, warnings = 0;
    struct Range {  // of a quantity over the run
        std::string quantity, unit;  // "strain", "field:stress"
        double min = 0, max = 0;
    };
    std::vector<Range> ranges;  // strain, then each field
    struct Worst {              // worstPlate's
        std::string quantity, unit;
        bool found = false;
        size_t plate = 0, frame = 0;
        double value = 0, time = 0;
    };
    std::vector<Worst> worst;   // strain, then each field
};

// The key numbers of a pass over a run.
RunNumbers runNumbers(const std::string& file, const ChainInfo& info, const RunSummary& m);
// Opens `path` (openResults), summarizes it and keeps its numbers; a failure to read is the
// result's error (its message), never an exception.
RunNumbers studyRun(const std::string& path, const PassProgress& progress = {});

// The chain map a study draws of each run (its small multiples): --by position (a bin keeps its
// plates' peak, so no plate is lost in a small picture), at most `rows` rows.
struct StudyMapSpec {
    std::string quantity;  // parseQuantitySpec's: "" is the run's first field
    MapAxis by = MapAxis::Position;
    size_t bins = 200, rows = 150;
    ColorMap colormap = ColorMap::Viridis;
};
struct RunMap {
    HeatmapPlot plot;    // chainMapPlot's, titled with the run's file name; rows 0: none
    bool symmetric = false;  // centred at zero (chainMapPlot's Auto range)
    std::string error;   // why there is none: the run's error, or its quantity's
};
// studyRun, and the run's chain map fed the same pass's frames (no frame read twice). A
// quantity the run lacks is the map's error only: its numbers are read all the same.
RunNumbers studyRun(const std::string& path, const StudyMapSpec& spec, RunMap& map, const PassProgress& progress = {});
// One colour range for all the maps (the values' range widened to round ticks, centred at
// zero when every map is), so that the small multiples compare by colour.
void shareMapRange(std::vector<RunMap>& maps);

// A run's numbers as JSON and back (what a cluster's worker returns); throws on bad JSON.
std::string runNumbersJson(const RunNumbers& r);
RunNumbers runNumbersFromJson(const std::string& text);

// One item of --numbers.
struct StudyNumber {
    enum Kind { Frames, Plates, Warnings, Range, Worst } kind = Frames;
    std::string quantity;  // Range, Worst: "strain" or "field:NAME"
};
// "" is the default list (resolved against the runs by studyTable). Throws InputError naming
// --numbers and the item for an unknown one.
std::vector<StudyNumber> parseStudyNumbers(const std::string& text);

struct StudyColumn {
    std::string name;      // "tension [N]", "worst field:stress" is named "worst stress [MPa]"
    std::string kind;      // "file", "parameter", "number", "error"
    std::string quantity;  // parameters: the parameter's name; numbers: their key ("worst:field:stress")
    std::string unit;
    bool trend = false;    // a value a trend plot shows: a min, a max, a worst plate's value
};
struct StudyTable {
    std::vector<StudyColumn> columns;
    std::vector<std::vector<nlohmann::ordered_json>> rows;  // per run, a cell per column: number, string or null
};
// The table of the runs, in their order; `numbers` empty: the default list.
StudyTable studyTable(const std::vector<RunNumbers>& runs, const std::vector<StudyNumber>& numbers);

// RFC 4180: the columns' names, then a line per run; numbers exactly (exactNumber), an empty cell for null.
std::string studyCsv(const StudyTable& t);
// Whether a CSV file's first line is a study's table (studyCsv's "file,..." column names), not
// a run: a study written into its runs' folder is no run of the next study of that folder.
bool isStudyCsvHeader(const std::string& firstLine);
// {"columns": [{"name", "kind", "quantity", "unit"}...], "rows": [{column name: cell}...]}.
std::string studyJson(const StudyTable& t);

// The trend of the numbers over parameter `x` (its name): a panel per trend column (the
// worst values when `worstOnly`), a curve per combination of the other parameters that vary
// ("misalignment 0.001 m"), its points in the order of x. Runs without x or unread are left
// out. Throws InputError "--x: ..." when no run has the parameter.
LinePlot studyTrendPlot(const StudyTable& t, const std::string& x, bool worstOnly, const std::string& title);

}  // namespace stripview
