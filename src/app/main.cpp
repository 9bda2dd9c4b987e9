// stripview: renders CVT chain plates deformed by the strip kinematics of the paper.
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>

#include "app/commands.hpp"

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
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? kExitOk : kExitBadInput;
    }
    for (CLI::App* sub : app.get_subcommands())
        if (auto it = commands.find(sub->get_name()); it != commands.end()) return it->second();
    return kExitFailure;
}
