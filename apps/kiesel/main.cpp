// kiesel: the command-line program. Each command lives in its own cmd_*.cpp; this file builds the
// parser, runs the selected command and turns exceptions into the documented exit codes.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/results/hdf5_exit.hpp"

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

}  // namespace

int main(int argc, char** argv) {
    using namespace kiesel::cli;
    // Before anything touches HDF5: no library noise at exit after damaged files or failed writes.
    kiesel::io::skip_hdf5_exit_handler();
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
                    "  kiesel COMMAND --help                   options of one command\n"
                    "\n") +
        kExitCodeHelp);

    CommandAction action;
    add_run_command(app, action);
    add_info_command(app, action);
    add_export_command(app, action);
    add_models_command(app, action);
    add_file_command(app, action);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version are "errors" with code 0; every real parse error is a usage error.
        const int code = app.exit(e);
        return code == 0 ? kExitOk : kExitBadInput;
    }

    try {
        return action ? action() : kExitBadInput;
    } catch (const kiesel::InputError& e) {
        spdlog::error("{}", e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        return kExitRuntimeError;
    }
}
