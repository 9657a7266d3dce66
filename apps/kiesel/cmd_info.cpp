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

int show_info(const std::string& path, bool walls) {
    const io::ResultsReader results(path);  // InputError (exit 2) is reported by main()
    // An overview of bad static data would mislead (a particle of material 7 of 1 counted in no
    // material): refused, as `kiesel export vtk` refuses it.
    io::require_valid_static_data(results);
    fmt::print("{}", walls ? io::wall_force_table(results) : io::summarize_results(results));
    return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& app, CommandAction& action) {
    auto path = std::make_shared<std::string>();
    auto walls = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("info", "Print an overview of a results file");
    cmd->footer(
        "Prints an overview of a results file written by `kiesel run`: file size, scene source, particles, walls,\n"
        "bonds, materials, frames and their time range, time step, models, gravity, seed, and the contacts, active\n"
        "particles and broken bonds at the last frame. Works on the file of a run that is still going or was killed. A "
        "file whose\n"
        "static data is damaged (radii, material indices) is refused with exit code 2: see `kiesel file check`.\n"
        "\n"
        "In a file with bonds it adds the fragments at the last frame (particles held together by unbroken bonds): "
        "their\n"
        "count, the largest (particles, mass) and how many have 1, 2-9, 10-99, 100-999 and >= 1000 particles.\n"
        "--walls prints instead the force on each wall at every frame, as CSV.\n"
        "\n"
        "Examples:\n  kiesel info hopper.h5\n  kiesel info --walls bending.h5 > punch_force.csv");
    cmd->add_option("FILE", *path, "Results file (.h5)")->required();
    cmd->add_flag("--walls", *walls,
                  "Print the force on each wall at every frame (CSV: time_s, step, [broken_bonds,] fx, fy, fz in N)");
    cmd->callback([path, walls, &action] { action = [path, walls] { return show_info(*path, *walls); }; });
}

}  // namespace kiesel::cli
