// The `stripview` subcommands. Each registers its options on the CLI11 app and returns the
// process exit status: 0 success, 2 bad input (one line on stderr, nothing on stdout),
// 1 any other failure (e.g. no GL context).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace stripview::app {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// A registered subcommand: run() is called when CLI11 selected it.
using CommandRun = std::function<int()>;

// Runs a command's work and turns what it throws into the exit status and one line on stderr,
// "stripview <command>: <what>": bad input (InputError, FormatError, InputFileError, and
// std::invalid_argument, a plate the mesh generator refuses, after the input's name) exits 2;
// anything else (no GL context, an unwritable output) exits 1.
int reportFailures(const char* command, const std::string& inputName, const std::function<int()>& work);

// Whether an input takes long enough to read that a terminal user wants to see progress: a
// file over 16 MiB (false when its size cannot be read). `info`, `convert`, `history`.
bool isBigInput(const std::string& path);

// One check per kind of number for every option of `app` and its subcommands, by the type
// CLI11 parses into: a FLOAT takes finite numbers only (no nan, inf, 1e999), an INT decimal
// digits with an optional '-', a UINT decimal digits only (CLI11 would take "-1" as 2^64 - 1
// and "010" as 8). What an option takes beyond that is its own check (CLI::Range).
void checkNumberOptions(CLI::App& app);

// The help of --no-culling (render, view, video: RendererOptions::frustumCulling off).
inline constexpr const char* kNoCullingHelp =
    "Send every strip and body, in view or not, and cut pulleys whole (the same picture; for measuring)";

CommandRun addDeformCommand(CLI::App& app);
CommandRun addDemoCommand(CLI::App& app);    // demo_command.cpp
CommandRun addInfoCommand(CLI::App& app);     // info_command.cpp
CommandRun addConvertCommand(CLI::App& app);  // convert_command.cpp
CommandRun addRenderCommand(CLI::App& app);
CommandRun addGalleryCommand(CLI::App& app);
CommandRun addExportCommand(CLI::App& app);   // export_command.cpp
CommandRun addViewCommand(CLI::App& app);  // view_command.cpp
CommandRun addBenchCommand(CLI::App& app);    // bench_command.cpp
CommandRun addVideoCommand(CLI::App& app);    // video_command.cpp
CommandRun addHistoryCommand(CLI::App& app);  // history_command.cpp
CommandRun addMapCommand(CLI::App& app);      // map_command.cpp
CommandRun addStudyCommand(CLI::App& app);    // study_command.cpp

}  // namespace stripview::app
