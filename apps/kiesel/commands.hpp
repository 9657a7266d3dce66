#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace kiesel::cli {

// What main() runs after parsing: the selected command, returning the process exit code.
using CommandAction = std::function<int()>;

// Each adds its subcommand (options, description, example) to `app`. When the command line selects
// it, parsing stores the command in `action`; main() runs it after parsing has finished, so that
// no work starts on a command line that turns out to be invalid.
void add_run_command(CLI::App& app, CommandAction& action);
void add_info_command(CLI::App& app, CommandAction& action);
void add_export_command(CLI::App& app, CommandAction& action);
void add_models_command(CLI::App& app, CommandAction& action);
void add_file_command(CLI::App& app, CommandAction& action);
void add_agglomerate_command(CLI::App& app, CommandAction& action);
void add_generate_command(CLI::App& app, CommandAction& action);
void add_analyze_command(CLI::App& app, CommandAction& action);
void add_scene_command(CLI::App& app, CommandAction& action);

}  // namespace kiesel::cli
