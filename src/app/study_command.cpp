// `stripview study FILES|DIR -o study.csv|study.json|study.html [--numbers LIST] [--jobs N]`, or
// `-o trend.svg --x PARAMETER` for the numbers' trend over a parameter: a parameter study. The
// HTML report (analysis/study_html.hpp) adds the trend plots and each run's chain map, made
// in the same pass, and links every run into the web viewer (--viewer). Each run is read in
// one streamed pass (analysis/run_summary.hpp, the pass of `info`), a job per run on the
// machine's cores; the table of run against its parameters and key numbers
// (analysis/study.hpp, docs/study.md) is written whole or not at all. A run that cannot be
// read is its row with an error and a line on stderr; the others go on. Exit 0 when every
// run was read, 2 when some were not (the table is written all the same).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "analysis/plot_file.hpp"
#include "analysis/study.hpp"
#include "analysis/study_html.hpp"
#include "app/analysis_input.hpp"
#include "app/commands.hpp"
#include "io/http_file.hpp"
#include "io/json_input.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview::app {

namespace {

struct StudyArgs {
    std::vector<std::string> inputs;
    std::string output, numbers, x, viewer = "../index.html", map;
    bool viewerGiven = false;
    int width = 1000, height = 640;
    unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
};

bool isRunName(const std::filesystem::path& p) { return hasExtension(p.string(), "svr") || hasExtension(p.string(), "csv"); }

// A .csv in a folder whose first line is a study's table (an earlier study's output).
bool isStudyTable(const std::filesystem::path& p) {
    if (!hasExtension(p.string(), "csv")) return false;
    std::ifstream in(p);
    std::string first(64, '\0');
    in.read(&first[0], std::streamsize(first.size()));
    first.resize(size_t(in.gcount()));
    return isStudyCsvHeader(first);
}

bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) && !ec;
}

// FILES as given; a DIR as its .svr and .csv files by name, but the output and the tables of
// earlier studies (a note each): a study written into the folder of its runs is no run of
// the next.
std::vector<std::string> runFiles(const StudyArgs& a) {
    std::vector<std::string> files;
    for (const std::string& in : a.inputs) {
        std::error_code ec;
        if (!std::filesystem::is_directory(in, ec)) {
            files.push_back(in);
            continue;
        }
        std::vector<std::string> found;
        for (const auto& e : std::filesystem::directory_iterator(in, ec))
            if (isRunName(e.path()) && !e.is_directory() && !sameFile(e.path().string(), a.output)) {
                if (!isStudyTable(e.path()))
                    found.push_back(e.path().string());
                else
                    std::cerr << "stripview study: note: " << printable(e.path().string())
                              << ": left out, a study's table, not a run\n";
            }
        if (ec) throw InputError(printable(in) + ": cannot list it: " + ec.message());
        if (found.empty()) throw InputError(printable(in) + ": no .svr or .csv file in it");
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

// Reads the runs on `jobs` threads, a run at a time each; "3/20 runs" on a terminal. With
// `maps`, each run's chain map too (the HTML report's small multiples), from the same pass.
std::vector<RunNumbers> readRuns(const std::vector<std::string>& files, unsigned jobs, const StudyMapSpec* spec = nullptr,
                                 std::vector<RunMap>* maps = nullptr) {
    std::vector<RunNumbers> runs(files.size());
    if (maps) maps->assign(files.size(), RunMap{});
    std::atomic<size_t> next{0}, done{0};
    std::mutex say;
    const bool progress = ::isatty(STDERR_FILENO);
    const auto work = [&] {
        for (size_t i; (i = next++) < files.size();) {
            runs[i] = maps ? studyRun(files[i], *spec, (*maps)[i]) : studyRun(files[i]);
            const size_t d = ++done;
            if (!progress) continue;
            std::lock_guard<std::mutex> lock(say);
            std::fprintf(stderr, "\rstripview study: %zu/%zu runs", d, files.size());
            std::fflush(stderr);
        }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 1; t < std::min<size_t>(jobs, files.size()); ++t) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
    if (progress) std::fprintf(stderr, "\r%*s\r", 40, "");
    return runs;
}

// The parameters that take more than one value among the runs read: the report's trend plots.
std::vector<std::string> varyingParameters(const StudyTable& t) {
    std::vector<std::string> out;
    for (size_t c = 0; c < t.columns.size(); ++c) {
        if (t.columns[c].kind != "parameter") continue;
        std::vector<double> seen;
        for (const auto& row : t.rows)
            if (row[c].is_number() && row.back().is_null() &&
                std::find(seen.begin(), seen.end(), row[c].get<double>()) == seen.end())
                seen.push_back(row[c].get<double>());
        if (seen.size() > 1) out.push_back(t.columns[c].quantity);
    }
    return out;
}

// A run's link from the report: a URL as it is, a file by its path from the report's folder.
std::string runUrl(const std::string& file, const std::string& output) {
    if (isUrl(file)) return file;
    std::error_code ec;
    const std::filesystem::path from = std::filesystem::absolute(output, ec).parent_path();
    const std::filesystem::path rel = std::filesystem::absolute(file, ec).lexically_normal().lexically_relative(from.lexically_normal());
    return urlPathOf((rel.empty() ? std::filesystem::path(file) : rel).generic_string());
}

std::string studyReport(const StudyArgs& a, const StudyTable& t, const std::vector<RunMap>& maps, size_t runs) {
    StudyHtml h;
    h.title = "study of " + std::to_string(runs) + " runs";
    h.viewer = a.viewer;
    for (const auto& row : t.rows) h.runUrls.push_back(runUrl(row[0].get<std::string>(), a.output));
    const std::vector<std::string> xs = a.x.empty() ? varyingParameters(t) : std::vector<std::string>{a.x};
    for (const std::string& x : xs) {
        const LinePlot plot = studyTrendPlot(t, x, a.numbers.empty(), "over " + x);
        if (!plot.panels.empty()) h.trends.push_back(linePlotLayout(plot, a.width, a.height));
    }
    h.maps = maps;
    shareMapRange(h.maps);
    return studyHtml(t, h);
}

int runStudy(const StudyArgs& a) {
    return reportFailures("study", "", [&] {
        std::vector<std::string> kinds = {"csv", "json", "html"};
        for (const std::string& k : plotFileKinds()) kinds.push_back(k);
        const std::string kind = outputKind(a.output, kinds);
        const bool table = kind == "csv" || kind == "json", html = kind == "html";
        if (table && !a.x.empty()) throw InputError("--x: a trend plot is a .png, .jpg, .svg, .pdf or .html output");
        if (!table && !html && a.x.empty()) throw InputError("-o " + printable(a.output) + ": a trend plot needs --x PARAMETER");
        if (!html && !a.map.empty()) throw InputError("--map: the chain maps are the .html output's");
        if (!html && a.viewerGiven) throw InputError("--viewer: only the .html output links its runs into the viewer");
        if (a.viewer.empty()) throw InputError("--viewer: the web viewer's URL is empty");
        checkOutputName(a.output);  // before any work
        const std::vector<StudyNumber> numbers = parseStudyNumbers(a.numbers);
        const std::vector<std::string> files = runFiles(a);
        checkOutputIsNotInput(a.output, files);
        StudyMapSpec spec;
        spec.quantity = a.map;
        std::vector<RunMap> maps;
        const std::vector<RunNumbers> runs = readRuns(files, a.jobs, html ? &spec : nullptr, html ? &maps : nullptr);
        const StudyTable t = studyTable(runs, numbers);
        if (html) {
            const std::string page = studyReport(a, t, maps, runs.size());
            writeFileAtomically(a.output, page.data(), page.size());
        } else if (table) {
            const std::string text = kind == "csv" ? studyCsv(t) : studyJson(t);
            writeFileAtomically(a.output, text.data(), text.size());
        } else {  // a panel per number: the worst values by default, what --numbers names
            const LinePlot plot = studyTrendPlot(t, a.x, a.numbers.empty(), "study of " + std::to_string(runs.size()) + " runs");
            if (plot.panels.empty()) throw InputError("--x: no number to plot (range:Q or worst:Q in --numbers)");
            writePlot(linePlotLayout(plot, a.width, a.height), a.output);
        }
        size_t failed = 0;
        for (const RunNumbers& r : runs) {
            if (r.error.empty()) continue;
            ++failed;
            const std::string file = printable(r.file);
            std::cerr << "stripview study: " << (r.error.find(file) == std::string::npos ? file + ": " : "")
                      << printable(r.error, 300) << "\n";
        }
        return failed ? kExitBadInput : kExitOk;
    });
}

}  // namespace

CommandRun addStudyCommand(CLI::App& app) {
    auto a = std::make_shared<StudyArgs>();
    CLI::App* cmd = app.add_subcommand("study", "A parameter study: many runs' parameters and key numbers in one table (CSV, JSON or an HTML report)");
    cmd->add_option("RUNS", a->inputs, "results files (.svr, .csv), or folders: their .svr and .csv files")->required();
    cmd->add_option("-o,--output", a->output, "output: .csv or .json, .html (the table, sortable, trend plots and chain maps; "
                                              "a click opens a run in the web viewer), or a trend plot (--x): .png, .jpg, .svg or .pdf; "
                                              "written whole or not at all")->required();
    cmd->add_option("--numbers", a->numbers,
                    "numbers, comma separated: frames, plates, warnings, range:Q, worst:Q (Q: strain or field:NAME); "
                    "default: frames, plates, range and worst of strain and of every field, warnings (docs/study.md)");
    cmd->add_option("--jobs", a->jobs, "runs read at once (default: the machine's cores)")
        ->capture_default_str()
        ->check(CLI::Range(1u, 1024u));
    cmd->add_option("--x", a->x, "PARAMETER: -o trend.png|.jpg|.svg|.pdf plots the numbers over it, a curve per value "
                                 "of the other parameters that vary (default numbers: the worst plates' values); "
                                 ".html: its one trend plot (default: one per parameter that varies)");
    cmd->add_option("--viewer", a->viewer, ".html: the web viewer's page, a URL relative to the report or absolute "
                                           "(default: ../index.html, the report in the results folder of scripts/serve-web.sh)")
        ->capture_default_str()
        ->each([a](const std::string&) { a->viewerGiven = true; });
    cmd->add_option("--map", a->map, ".html: the chain maps' quantity: strain, twist, ... or field:NAME (default: each run's first field)");
    cmd->add_option("--width", a->width, "plot width, pixels (PDF: points)")->capture_default_str()->check(CLI::Range(160, 8192));
    cmd->add_option("--height", a->height, "plot height, pixels (PDF: points)")->capture_default_str()->check(CLI::Range(120, 8192));
    return [a] { return runStudy(*a); };
}

}  // namespace stripview::app
