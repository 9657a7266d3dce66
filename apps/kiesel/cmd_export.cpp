// `kiesel export vtk`: ParaView files from a results file.
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/io/export/collision_csv.hpp"
#include "kiesel/io/export/vtk_writer.hpp"
#include "kiesel/io/results/results_reader.hpp"

namespace kiesel::cli {

namespace {

struct ExportOptions {
    std::string results;
    std::string out_dir;
};

int export_vtk_files(const ExportOptions& o) {
    const io::ResultsReader results(o.results);  // InputError (exit 2) is reported by main()
    io::export_vtk(results, o.out_dir);
    // export_vtk writes, per frame, one particles_<k>.vtp and one walls_<k>.vtp (and one bonds_<k>.vtp
    // for a file with bonds), then one .pvd series of each.
    const std::size_t frames = results.frame_count();
    const std::size_t series = results.contents().bonds ? 3 : 2;
    const std::filesystem::path dir(o.out_dir);
    fmt::print("Wrote {} files for {} frames to {}\n", series * (frames + 1), frames, o.out_dir);
    fmt::print("Open in ParaView:\n  {}\n  {}\n", (dir / "particles.pvd").string(), (dir / "walls.pvd").string());
    if (results.contents().bonds) fmt::print("  {}\n", (dir / "bonds.pvd").string());
    return kExitOk;
}

int export_collision_records(const ExportOptions& o) {
    const io::ResultsReader results(o.results);
    const std::size_t n = io::export_collisions_csv(results, o.out_dir);
    fmt::print("Wrote {} collision records to {}\n", n, o.out_dir);
    return kExitOk;
}

}  // namespace

void add_export_command(CLI::App& app, CommandAction& action) {
    CLI::App* cmd = app.add_subcommand("export", "Convert a results file for other programs");
    cmd->require_subcommand(1);
    cmd->footer(
        "Formats: vtk (ParaView), collisions (CSV). See `kiesel export vtk --help`.\n\nExample:\n  kiesel export vtk "
        "hopper.h5 "
        "hopper_vtk");

    auto o = std::make_shared<ExportOptions>();
    CLI::App* vtk = cmd->add_subcommand("vtk", "Write VTK XML files (ParaView) for every saved frame");
    vtk->footer(
        "Writes VTK XML files for every saved frame k: DIR/particles_<k>.vtp (particles as points with radius,\n"
        "velocity, force, ... as point data) and DIR/walls_<k>.vtp (wall triangles at that time), and the time\n"
        "series DIR/particles.pvd and DIR/walls.pvd to open in ParaView. A file with solid bonds also gives\n"
        "DIR/bonds_<k>.vtp (bonds as lines with force, normal_force, strain, broken as cell data) and\n"
        "DIR/bonds.pvd. DIR is created if needed; existing files of the same names are replaced.\n"
        "\n"
        "Example:\n  kiesel export vtk hopper.h5 hopper_vtk && paraview hopper_vtk/particles.pvd");
    vtk->add_option("FILE", o->results, "Results file (.h5)")->required();
    vtk->add_option("DIR", o->out_dir, "Output directory")->required();
    vtk->callback([o, &action] { action = [o] { return export_vtk_files(*o); }; });

    CLI::App* col = cmd->add_subcommand("collisions", "Write the collision records (/collisions) as CSV");
    col->footer(
        "Writes one line per collision record of FILE (a run whose scene has a `collisions` section) to OUT,\n"
        "after a header whose column names carry their units (docs/results-format.md, /collisions).\n"
        "\n"
        "Example:\n  kiesel export collisions drop.h5 drop_collisions.csv");
    col->add_option("FILE", o->results, "Results file (.h5)")->required();
    col->add_option("OUT", o->out_dir, "CSV file to write")->required();
    col->callback([o, &action] { action = [o] { return export_collision_records(*o); }; });
}

}  // namespace kiesel::cli
