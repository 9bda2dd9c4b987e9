// stripview: renders CVT chain plates deformed by the strip kinematics of the paper.
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>

#include "app/commands.hpp"
#include "io/interrupt.hpp"
#include "io/text.hpp"

int main(int argc, char** argv) {
    using namespace stripview::app;
    CLI::App app{"stripview: deformable strips (CVT chain plates) with deformation zoom"};
    app.require_subcommand(1);
    std::map<std::string, CommandRun> commands;
    commands["deform"] = addDeformCommand(app);
    commands["demo"] = addDemoCommand(app);
    commands["info"] = addInfoCommand(app);
    commands["convert"] = addConvertCommand(app);
    commands["render"] = addRenderCommand(app);
    commands["gallery"] = addGalleryCommand(app);
    commands["export"] = addExportCommand(app);
    commands["view"] = addViewCommand(app);
    commands["bench"] = addBenchCommand(app);
    commands["video"] = addVideoCommand(app);
    commands["history"] = addHistoryCommand(app);
    commands["map"] = addMapCommand(app);
    commands["study"] = addStudyCommand(app);
    checkNumberOptions(app);  // nan, inf, -1 into unsigned: refused alike everywhere
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help: CLI11 prints it
        // One line (CLI11 would add a second, its help hint), escaped: argv may hold anything.
        std::string who = "stripview";
        for (const CLI::App* sub : app.get_subcommands()) who += " " + sub->get_name();
        std::cerr << who << ": " << stripview::printable(e.what(), 300) << " (see " << who << " --help)\n";
        return kExitBadInput;
    }
    // Ctrl-C or a kill removes the temporary files of the run (io/interrupt.hpp), exit 130/143.
    stripview::installInterruptCleanup();
    for (CLI::App* sub : app.get_subcommands())
        if (auto it = commands.find(sub->get_name()); it != commands.end()) return it->second();
    return kExitFailure;
}
