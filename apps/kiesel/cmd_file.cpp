// `kiesel file`: tools for results files: cut, thin, merge, check.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_tools.hpp"
#include "option_values.hpp"

namespace kiesel::cli {

namespace {

// thin --every: a larger K keeps only the first and last frame of any file a run can write.
constexpr std::uint64_t kMaxEvery = 1'000'000'000;

struct FileOptions {
    std::string input;
    std::string second;  // merge: the continuation
    std::string output;
    double from = -std::numeric_limits<double>::infinity();
    double to = std::numeric_limits<double>::infinity();
    std::size_t every = 0;
};

int print_written(const io::ToolSummary& s) {
    for (const std::string& w : s.warnings) spdlog::warn("{}", w);
    fmt::print("Wrote {}: {} of {} frames, t = {:g} .. {:g} s\n", s.output, s.frames_out, s.frames_in, s.first_time,
               s.last_time);
    return kExitOk;
}

// InputError (exit 2) and other failures (exit 1) are reported by main().
int cut(const FileOptions& o) {
    const std::string out = o.output.empty() ? io::derived_output_path(o.input, "_cut.h5") : o.output;
    return print_written(io::cut_results(o.input, out, o.from, o.to));
}

int thin(const FileOptions& o) {
    const std::string out = o.output.empty() ? io::derived_output_path(o.input, "_thin.h5") : o.output;
    return print_written(io::thin_results(o.input, out, o.every));
}

int merge(const FileOptions& o) { return print_written(io::merge_results(o.input, o.second, o.output)); }

int check(const FileOptions& o) {
    const io::CheckReport report = io::check_results(o.input);
    fmt::print("{}", report.text());
    return static_cast<int>(report.status);  // 0 OK, 1 damaged, 2 not a results file (CheckStatus)
}

CLI::App* add_input(CLI::App* cmd, const std::shared_ptr<FileOptions>& o) {
    cmd->add_option("FILE", o->input, "Results file (.h5)")->required();
    return cmd;
}

}  // namespace

void add_file_command(CLI::App& app, CommandAction& action) {
    CLI::App* cmd = app.add_subcommand("file", "Cut, thin, merge or check results files");
    cmd->require_subcommand(1);
    cmd->footer(
        "Subcommands: cut, thin, merge, check. See `kiesel file SUBCOMMAND --help`.\n"
        "cut, thin and merge write a new results file (same format, static data and scene text) and leave\n"
        "their inputs alone; they read files of runs that were killed or are still going (complete frames).\n"
        "\n"
        "Examples:\n"
        "  kiesel file cut hopper.h5 --from 0.5 --to 1.0     writes hopper_cut.h5\n"
        "  kiesel file thin hopper.h5 --every 10              writes hopper_thin.h5\n"
        "  kiesel file merge part1.h5 part2.h5 -o whole.h5\n"
        "  kiesel file check hopper.h5");

    auto o = std::make_shared<FileOptions>();

    CLI::App* c = add_input(cmd->add_subcommand("cut", "Keep the frames between two times"), o);
    c->add_option("--from", o->from, "First time to keep, s (default: the first frame)")
        ->type_name("T1")
        ->check(finite_number("a time in s", false));
    c->add_option("--to", o->to, "Last time to keep, s (default: the last frame)")
        ->type_name("T2")
        ->check(finite_number("a time in s", false));
    c->add_option("-o,--output", o->output,
                  "Output file (a regular file there is replaced; as for run -o); default: FILE's stem + _cut.h5 "
                  "next to FILE")
        ->type_name("OUT");
    c->footer(
        "Writes the frames with T1 <= t <= T2 to a new results file (a frame within a millionth of a time step\n"
        "of a bound counts as on it). Exits with 2 when no frame lies in the range.\n"
        "\n"
        "Example:\n  kiesel file cut hopper.h5 --from 0.5 --to 1.0 -o discharge.h5");
    c->callback([o, &action] { action = [o] { return cut(*o); }; });

    CLI::App* t = add_input(cmd->add_subcommand("thin", "Keep every K-th frame"), o);
    t->add_option("--every", o->every, "Keep frames 0, K, 2K, ... (and the last one)")
        ->type_name("K")
        ->required()
        ->check(whole_number(1, kMaxEvery));
    t->add_option("-o,--output", o->output,
                  "Output file (a regular file there is replaced; as for run -o); default: FILE's stem + _thin.h5 "
                  "next to FILE")
        ->type_name("OUT");
    t->footer(
        "Writes frames 0, K, 2K, ... and the last frame (so the end state is kept) to a new results file.\n"
        "\n"
        "Example:\n  kiesel file thin hopper.h5 --every 10");
    t->callback([o, &action] { action = [o] { return thin(*o); }; });

    CLI::App* m = cmd->add_subcommand("merge", "Join a run and its continuation into one file");
    m->add_option("A", o->input, "Results file of the first part")->required();
    m->add_option("B", o->second, "Results file of the part that continues A (a resumed run)")->required();
    m->add_option("-o,--output", o->output, "Output file (a regular file there is replaced; as for run -o)")
        ->type_name("C")
        ->required();
    m->footer(
        "B must continue A, as `kiesel run --resume A` does: the same scene (particles, radii, materials, walls),\n"
        "time step, seed, models and gravity, and B's first frame one of A's frames (same step, time and state,\n"
        "bit for bit), else exits with 2 saying why. Writes A's frames up to that one, then the rest of B; A's\n"
        "frames after it (B resumed from an earlier frame) are dropped with a warning. The output takes B's run\n"
        "parameters and scene text.\n"
        "\n"
        "Example:\n  kiesel run hopper.yaml -o part1.h5   # stopped with Ctrl-C, then resumed into part2.h5\n"
        "  kiesel file merge part1.h5 part2.h5 -o hopper.h5");
    m->callback([o, &action] { action = [o] { return merge(*o); }; });

    CLI::App* k = add_input(cmd->add_subcommand("check", "Integrity report of a results file"), o);
    k->footer(
        "Checks that the file opens, is a Kiesel results file of a supported format version, holds every\n"
        "dataset with consistent frame counts, that times and steps strictly increase, that every frame reads\n"
        "back with finite values and active flags 0 or 1. Prints what it found and every problem.\n"
        "Exit codes: 0 the file is fine, 1 it is damaged (report on stdout), 2 it is not a results file\n"
        "(missing, not HDF5, another format or an unsupported version).\n"
        "\n"
        "Example:\n  kiesel file check hopper.h5 || echo \"damaged or not a results file\"");
    k->callback([o, &action] { action = [o] { return check(*o); }; });
}

}  // namespace kiesel::cli
