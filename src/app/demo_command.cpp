// `stripview demo -o chain.svr [--plates N | --links L] [--across W --frames F --duration T
// --ratio R --seed S]`: writes the built-in demo chain (chain/demo_chain.hpp) as a results
// file, so the embedded default scene can be inspected, converted or rendered like any other.
// --append-every MS writes it as a solver does, a frame every MS milliseconds appended to a
// file that readers can follow (chain/results_appender.hpp; `view --follow`, the page's
// ?follow=1).
#include <unistd.h>

#include <chrono>
#include <thread>

#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "chain/csv_results.hpp"
#include "chain/demo_chain.hpp"
#include "chain/results_appender.hpp"
#include "chain/results_file.hpp"
#include "io/text.hpp"

namespace stripview::app {

namespace {

// DemoParams names the bad parameter first; say it as the option the user typed.
std::string asOption(const std::string& message) {
    static const std::pair<const char*, const char*> kNames[] = {
        {"platesAcross: ", "--across: "}, {"plates: ", "--plates: "},     {"links: ", "--links: "},
        {"frames: ", "--frames: "},       {"duration: ", "--duration: "}, {"ratio: ", "--ratio: "},
        {"misalignment: ", "--misalignment: "}, {"tightTension: ", "--tension: "},
        {"slackTension: ", "--slack-tension: "}, {"youngModulus: ", "--stiffness: "},
    };
    for (const auto& [param, option] : kNames)
        if (message.rfind(param, 0) == 0) return option + message.substr(std::string(param).size());
    return message;
}

// The form the name asks for: "svr" (also "-", standard output), "csv", or "" (refused).
std::string outputForm(const std::string& out) {
    if (out == "-" || hasExtension(out, "svr")) return "svr";
    return hasExtension(out, "csv") ? "csv" : "";
}

// The demo appended frame by frame, `everyMs` apart, then finished: a run being written.
void appendDemo(const std::string& out, DemoChain& chain, double everyMs) {
    ResultsAppender file(out, chain.info(), chain.info().frameCount(), OutputOptions{true});
    for (size_t k = 0; k < chain.info().frameCount(); ++k) {
        if (k > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(everyMs));
        file.append(chain, k);
    }
    file.finish();
}

int runDemo(const std::string& out, const DemoParams& params, double appendEveryMs) {
    try {
        checkOutputName(out, OutputOptions{true});  // a device or folder: what it is, before its name
    } catch (const std::exception& e) {
        std::cerr << "stripview demo: " << e.what() << "\n";
        return kExitFailure;
    }
    const std::string form = outputForm(out);
    if (form.empty()) {  // before minutes of generating
        std::cerr << "stripview demo: -o: " << printable(out) << ": end the name in .svr or .csv (or - for standard output)\n";
        return kExitBadInput;
    }
    if (appendEveryMs >= 0 && form != "svr") {
        std::cerr << "stripview demo: --append-every: appends to a .svr file only\n";
        return kExitBadInput;
    }
    if (appendEveryMs >= 0 && out == "-") {
        std::cerr << "stripview demo: --append-every: appends to a file, not standard output\n";
        return kExitBadInput;
    }
    std::unique_ptr<DemoChain> chain;
    try {
        chain = std::make_unique<DemoChain>(params);
    } catch (const std::invalid_argument& e) {
        std::cerr << "stripview demo: " << asOption(e.what()) << "\n";
        return kExitBadInput;
    }
    try {
        std::function<void(size_t, size_t)> progress;
        int shown = -1;
        if (::isatty(STDERR_FILENO))
            progress = [&shown](size_t done, size_t total) {
                const int percent = int(100 * done / total);
                if (percent == shown) return;
                shown = percent;
                std::fprintf(stderr, "\rstripview demo: %d%%", percent);
                if (done == total) std::fprintf(stderr, "\r%*s\r", 30, "");
                std::fflush(stderr);
            };
        // -o - streams the file to standard output; a file is checked for free space first.
        if (appendEveryMs >= 0)
            appendDemo(out, *chain, appendEveryMs);
        else if (form == "csv")
            writeCsvResults(out, *chain, progress);
        else
            writeResults(out, *chain, progress, OutputOptions{true});
        return kExitOk;
    } catch (const std::exception& e) {
        std::cerr << "stripview demo: " << e.what() << "\n";
        return kExitFailure;
    }
}

}  // namespace

CommandRun addDemoCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("demo", "Write the built-in demo chain as a results file (.svr or .csv, by the name)");
    auto out = std::make_shared<std::string>();
    auto p = std::make_shared<DemoParams>();
    auto every = std::make_shared<double>(-1);
    cmd->add_option("-o,--output", *out, "output results file: .svr or .csv (by the name), or - for .svr on standard output; written whole or not at all")->required();
    cmd->add_option("--plates", p->plates, "plate count target: sets links to the even number nearest plates/across");
    cmd->add_option("--links", p->links, "links around the chain (even, >= 50)")->capture_default_str();
    cmd->add_option("--across", p->platesAcross, "plates per link across the width")->capture_default_str();
    cmd->add_option("--frames", p->frames, "frames to write")->capture_default_str();
    cmd->add_option("--duration", p->duration, "seconds the frames cover")->capture_default_str();
    cmd->add_option("--ratio", p->ratio, "R_driven / R_driver, 0.4..2.5")->capture_default_str();
    // What an analyst varies between two runs to compare (issue: compare two runs).
    cmd->add_option("--misalignment", p->misalignment, "m: the driven pulley's groove plane offset, |.| <= 0.005")
        ->capture_default_str();
    cmd->add_option("--tension", p->tightTension, "N per plate in the tight span (the torque transmitted)")
        ->capture_default_str();
    cmd->add_option("--slack-tension", p->slackTension, "N per plate in the slack span")->capture_default_str();
    cmd->add_option("--stiffness", p->youngModulus, "Pa: the plates' Young's modulus, 5e10..5e11")->capture_default_str();
    cmd->add_option("--seed", p->seed, "seed of the pitch sequence and the pin scatter")->capture_default_str();
    cmd->add_flag("!--no-pins", p->pins, "no rocker pins (rigid bodies) in the file");
    cmd->add_flag("!--no-pulleys", p->pulleys, "no pulley sheaves (rigid bodies) in the file");
    cmd->add_flag("--pin-forces", p->pinForces,
                  "the bodies carry a field: each rocker pin its contact force in N (the chain tension at its joint)");
    cmd->add_option("--append-every", *every,
                    "ms: append the frames one at a time, this far apart, as a solver writes a run "
                    "(a file being written that view --follow and the web page's ?follow=1 follow)")
        ->check(CLI::Range(0.0, 60000.0));
    return [out, p, every] { return runDemo(*out, *p, *every); };
}

}  // namespace stripview::app
