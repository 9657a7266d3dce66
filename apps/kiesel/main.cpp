// kiesel: the command-line program. Each command lives in its own cmd_*.cpp; this file builds the
// parser, runs the selected command and turns exceptions into the documented exit codes.
#include <cstdio>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/core/omp_wait_policy.hpp"
#include "kiesel/core/user_text.hpp"
#include "kiesel/io/results/hdf5_exit.hpp"
#include "signals.hpp"

#ifndef KIESEL_VERSION_STRING
#define KIESEL_VERSION_STRING "unknown"
#endif

namespace {

// Diagnostics go to stderr as "error: ..." / "warning: ..." (coloured on a terminal only), so that
// stdout carries only the command's output and scripts can grep stderr for the level.
void setup_logging() {
    auto logger = spdlog::stderr_color_mt("kiesel");
    logger->set_pattern("%^%l%$: %v");
    spdlog::set_default_logger(logger);
}

// The one "error: " line for a command line CLI11 rejected (main() prints it through spdlog, so it
// reads like every other diagnostic; docs/cli.md). It names the command whose options were being
// read and ends with where to look. An unknown command is said as such: CLI11 would answer
// "A subcommand is required", as it takes the unknown word for an extra argument.
std::string usage_error_message(const CLI::App& app, const CLI::ParseError& e) {
    std::string path = app.get_name();
    const CLI::App* cmd = &app;
    while (!cmd->get_subcommands().empty()) {
        cmd = cmd->get_subcommands().front();
        path += " " + cmd->get_name();
    }
    const std::string see = " (see '" + path + " --help')";
    if (cmd->get_require_subcommand_min() > 0 && cmd->get_subcommands().empty()) {
        std::string names;
        for (const CLI::App* sub : cmd->get_subcommands([](const CLI::App* a) { return !a->get_name().empty(); }))
            names += (names.empty() ? "" : ", ") + sub->get_name();
        const std::string what = cmd == &app ? "command" : "subcommand", of = cmd == &app ? "" : " of '" + path + "'";
        const std::vector<std::string> rest = cmd->remaining();
        for (const std::string& arg : rest)
            if (arg.empty() || arg.front() != '-')
                return "unknown " + what + " '" + kiesel::printable(arg) + "'" + of + "; the " + what + "s are " +
                       names + see;
        if (!rest.empty())
            return "'" + kiesel::printable(rest.front()) + "' is not an option of '" + path + "'; give a " + what +
                   " first: " + names + see;
        return "missing " + what + of + ": give one of " + names + see;
    }
    std::string message = e.what();
    // CLI11 says "--threads: 1 required N:0..4096 missing" for an option without its value.
    if (const auto colon = message.find(": "); e.get_name() == "ArgumentMismatch" && colon != std::string::npos &&
                                               message.size() > 8 && message.ends_with(" missing"))
        message = message.substr(0, colon) + ": the value is missing";
    return kiesel::printable(message) + see;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace kiesel::cli;
    kiesel::use_passive_omp_wait(argv);  // may run the program again, so before anything else
    // Before anything touches HDF5: no library noise at exit after damaged files or failed writes.
    kiesel::io::skip_hdf5_exit_handler();
    ignore_file_size_signal();
    setup_logging();

    CLI::App app("Kiesel: discrete element method (DEM) simulations of granular materials.", "kiesel");
    app.set_version_flag("--version", std::string("kiesel ") + KIESEL_VERSION_STRING);
    app.require_subcommand(1);
    app.footer(
        std::string("Examples:\n"
                    "  kiesel run hopper.yaml -o hopper.h5     simulate, save results\n"
                    "  kiesel info hopper.h5                   what is in a results file\n"
                    "  kiesel export vtk hopper.h5 vtk/        files for ParaView\n"
                    "  kiesel models                           contact models and parameters\n"
                    "  kiesel file check hopper.h5             integrity of a results file (also cut, thin, merge)\n"
                    "  kiesel agglomerate granule.yaml ...     a bonded spherical agglomerate for scenes\n"
                    "  kiesel generate bed.yaml -o bed.csv     a scene's packing, as CSV\n"
                    "  kiesel scene write bed.yaml -o out.yaml the scene expanded, as the scene writer saves it\n"
                    "  kiesel analyze hopper.h5 spec.yaml     statistics, distributions, mixing, porosity\n"
                    "  kiesel COMMAND --help                   options of one command\n"
                    "\n") +
        kExitCodeHelp);

    CommandAction action;
    add_run_command(app, action);
    add_info_command(app, action);
    add_export_command(app, action);
    add_models_command(app, action);
    add_file_command(app, action);
    add_agglomerate_command(app, action);
    add_generate_command(app, action);
    add_analyze_command(app, action);
    add_scene_command(app, action);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version are "errors" with code 0, printed by CLI11 to stdout; every real
        // parse error is a usage error.
        if (e.get_exit_code() == 0) {
            app.exit(e);
            return kExitOk;
        }
        spdlog::error("{}", usage_error_message(app, e));
        return kExitBadInput;
    }

    try {
        return action ? action() : kExitBadInput;
    } catch (const kiesel::InputError& e) {
        spdlog::error("{}", e.what());
        return kExitBadInput;
    } catch (const std::bad_alloc&) {
        // The commands say what they were doing where they can; this is the rest.
        spdlog::error("out of memory");
        return kExitRuntimeError;
    } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        return kExitRuntimeError;
    }
}
