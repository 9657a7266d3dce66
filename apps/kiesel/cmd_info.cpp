// `kiesel info`: a human-readable overview of a results file.
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_summary.hpp"

namespace kiesel::cli {

namespace {

int show_info(const std::string& path) {
    const io::ResultsReader results(path);  // InputError (exit 2) is reported by main()
    // An overview of bad static data would mislead (a particle of material 7 of 1 counted in no
    // material): refused, as `kiesel export vtk` refuses it.
    io::require_valid_static_data(results);
    fmt::print("{}", io::summarize_results(results));
    return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& app, CommandAction& action) {
    auto path = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("info", "Print an overview of a results file");
    cmd->footer(
        "Prints an overview of a results file written by `kiesel run`: file size, scene source, particles, walls,\n"
        "bonds, materials, frames and their time range, time step, models, gravity, seed, and the contacts, active\n"
        "particles and broken bonds at the last frame. Works on the file of a run that is still going or was killed. A "
        "file whose\n"
        "static data is damaged (radii, material indices) is refused with exit code 2: see `kiesel file check`.\n"
        "\n"
        "Example:\n  kiesel info hopper.h5");
    cmd->add_option("FILE", *path, "Results file (.h5)")->required();
    cmd->callback([path, &action] { action = [path] { return show_info(*path); }; });
}

}  // namespace kiesel::cli
