// `stripview convert IN -o OUT`: between the two forms of a results file, .svr and .csv
// (either direction, or the same form rewritten), by the file names' extensions.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "chain/csv_results.hpp"
#include "chain/results_file.hpp"
#include "io/input_file.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"

namespace stripview::app {

namespace {

// Passes frames (every field) and body poses through and counts the plates that are not
// finite, for the warning (a bad body pose is a FormatError of the reader or the writer).
class CheckedSource final : public FrameSource {
public:
    CheckedSource(FrameSource& inner, std::string name) : inner_(inner), name_(std::move(name)) {}
    const ChainInfo& info() const override { return inner_.info(); }
    bool frameReady(size_t frame) const override { return inner_.frameReady(frame); }
    void requestFrame(size_t frame) override { inner_.requestFrame(frame); }
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override {
        inner_.readFrame(frame, out, field);
        for (const PlateIssue& p : findInvalidPlates(out)) {
            // Every field's read carries the kinematics: count theirs once, with field 0.
            const bool fieldValue = p.field[0] == 'f' || p.field[0] == 'g';
            if (field > 0 && !fieldValue) continue;
            if (invalid++ == 0)
                first = describeIssue(name_, frame, p) + (field > 0 ? " (field " + inner_.info().fields[field].name + ")" : "");
        }
    }
    void readBodies(size_t frame, std::vector<BodyPose>& out) override { inner_.readBodyPoses(frame, out); }
    size_t invalid = 0;
    std::string first;

private:
    FrameSource& inner_;
    std::string name_;
};

bool knownForm(const std::string& path) { return hasExtension(path, "svr") || hasExtension(path, "csv"); }

int runConvert(const std::string& in, const std::string& out) {
    for (const std::string* p : {&in, &out})
        if (!knownForm(*p)) {
            std::cerr << "stripview convert: " << printable(*p) << ": unknown form (the name must end in .svr or .csv)\n";
            return kExitBadInput;
        }
    try {
        checkOutputName(out);  // before reading a byte
        checkOutputIsNotInput(out, {in});
        std::unique_ptr<FrameSource> source = openResults(in);
        CheckedSource checked(*source, in);
        std::function<void(size_t, size_t)> progress;
        int shown = -1;
        if (isBigInput(in) && ::isatty(STDERR_FILENO))
            progress = [&shown](size_t done, size_t total) {
                const int percent = int(100 * done / total);
                if (percent == shown) return;
                shown = percent;
                std::fprintf(stderr, "\rstripview convert: %d%%", percent);
                if (done == total) std::fprintf(stderr, "\r%*s\r", 30, "");
                std::fflush(stderr);
            };
        if (hasExtension(out, "csv"))
            writeCsvResults(out, checked, progress);
        else
            writeResults(out, checked, progress);
        if (checked.invalid)
            std::cerr << "stripview convert: warning: " << checked.invalid
                      << " plate states are not finite or past the bounds of docs/limits.md and were written as they are (first: " << checked.first
                      << "); the renderer skips them\n";
        return kExitOk;
    } catch (const FormatError& e) {
        std::cerr << "stripview convert: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const InputFileError& e) {  // e.g. the output is the input
        std::cerr << "stripview convert: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "stripview convert: " << e.what() << "\n";
        return kExitFailure;
    }
}

}  // namespace

CommandRun addConvertCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("convert", "Convert a results file between .svr and .csv (by extension)");
    auto in = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    cmd->add_option("IN", *in, "input results file, .svr or .csv")->required();
    cmd->add_option("-o,--output", *out, "output file, .svr or .csv; written whole or not at all")->required();
    return [in, out] { return runConvert(*in, *out); };
}

}  // namespace stripview::app
