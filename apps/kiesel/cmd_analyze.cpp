// `kiesel analyze`: the analysers of the analysis library (docs/analysis.md) over a results file,
// from a spec file or one analysis given on the command line, written as CSV or JSON.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/analysis/analysis.hpp"
#include "kiesel/analysis/spec_file.hpp"
#include "kiesel/analysis/table_output.hpp"
#include "kiesel/core/error.hpp"

#ifndef KIESEL_PLOT_SCRIPT
#define KIESEL_PLOT_SCRIPT ""
#endif
#ifndef KIESEL_INSTALLED_PLOT_SCRIPT
#define KIESEL_INSTALLED_PLOT_SCRIPT ""
#endif

namespace kiesel::cli {

namespace {

using analysis::Request;
using analysis::Table;

const std::string kCommandLine = "<command line>";

// The options of one analysis given on the command line, as typed.
struct AnalyzeOptions {
    std::string file;
    std::vector<std::string> what;  // SPEC.yaml, or TARGET QUANTITY
    std::string component, stat = "mean", range, diameter, box, sphere, cylinder, volume, time, at, size_edges;
    std::string species = "material", format = "csv", output, plot;
    std::vector<std::string> materials;
    int bins = 20, wall = -1, min_per_cell = 10;
    double cell_size = 0, values_at = std::nan("");
    bool list = false;
};

std::vector<double> numbers(const std::string& option, const std::string& text, std::size_t count) {
    std::vector<double> out;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ',')) {
        double v = 0;
        const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
        if (item.empty() || ec != std::errc() || end != item.data() + item.size() || !std::isfinite(v))
            throw InputError(kCommandLine, 0, option, "'" + item + "' is not a number");
        out.push_back(v);
    }
    if (count && out.size() != count)
        throw InputError(kCommandLine, 0, option,
                         fmt::format("expected {} numbers separated by commas, got {}", count, out.size()));
    return out;
}

Request command_line_request(const AnalyzeOptions& o) {
    Request r;
    r.target = o.what[0];
    r.quantity = o.what[1];
    r.component = o.component;
    try {
        analysis::quantity_unit(r.target, r.quantity, r.component);
    } catch (const InputError& e) {
        throw InputError(kCommandLine, 0, e.field(), e.why());
    }
    r.statistics.clear();
    std::stringstream s(o.stat);
    std::string item;
    while (std::getline(s, item, ',')) {
        try {
            r.statistics.push_back(analysis::statistic_from_name(item));
        } catch (const std::invalid_argument& e) {
            throw InputError(kCommandLine, 0, "--stat", e.what());
        }
    }
    r.bins.bins = o.bins;
    if (!o.range.empty()) {
        const std::vector<double> v = numbers("--range", o.range, 2);
        if (!(v[1] > v[0])) throw InputError(kCommandLine, 0, "--range", "expected LO,HI with HI > LO");
        r.bins.lo = v[0];
        r.bins.hi = v[1];
    }
    for (const std::string& m : o.materials) r.filter.materials.push_back(m);
    if (!o.diameter.empty()) {
        const std::vector<double> v = numbers("--diameter", o.diameter, 2);
        r.filter.min_diameter = v[0];
        r.filter.max_diameter = v[1];
    }
    const int shapes = !o.box.empty() + !o.sphere.empty() + !o.cylinder.empty() + !o.volume.empty();
    if (shapes > 1) throw InputError(kCommandLine, 0, "--box", "give one of --box, --sphere, --cylinder, --volume");
    if (!o.box.empty()) {
        const std::vector<double> v = numbers("--box", o.box, 6);
        for (int d = 0; d < 3; ++d)
            if (!(v[3 + d] > v[d]))
                throw InputError(kCommandLine, 0, "--box", "expected X0,Y0,Z0,X1,Y1,Z1 with X1 > X0, ...");
        r.filter.volume = analysis::Region::box({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
    }
    if (!o.sphere.empty()) {
        const std::vector<double> v = numbers("--sphere", o.sphere, 4);
        if (!(v[3] > 0)) throw InputError(kCommandLine, 0, "--sphere", "the radius must be > 0");
        r.filter.volume = analysis::Region::sphere({v[0], v[1], v[2]}, v[3]);
    }
    if (!o.cylinder.empty()) {
        const std::vector<double> v = numbers("--cylinder", o.cylinder, 8);
        if (!(v[6] > 0) || !(v[7] > 0))
            throw InputError(kCommandLine, 0, "--cylinder", "the radius and the height must be > 0");
        r.filter.volume = analysis::Region::cylinder({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6], v[7]);
    }
    if (!o.volume.empty()) r.filter.volume = analysis::Region::named(o.volume);
    if (!o.time.empty()) {
        const std::vector<double> v = numbers("--time", o.time, 2);
        if (v[0] > v[1]) throw InputError(kCommandLine, 0, "--time", "expected T0,T1 with T0 <= T1");
        r.filter.t_begin = v[0];
        r.filter.t_end = v[1];
    }
    if (!o.at.empty()) r.times = numbers("--at", o.at, 0);
    r.wall = o.wall;
    r.species.by = o.species;
    if (!o.size_edges.empty()) r.species.size_edges = numbers("--size-edges", o.size_edges, 0);
    r.cell_size = o.cell_size;
    r.min_per_cell = o.min_per_cell;
    return r;
}

void write_table(const Table& t, const std::string& format, const std::string& path) {
    if (path.empty() || path == "-") {
        format == "json" ? analysis::write_json(std::cout, t) : analysis::write_csv(std::cout, t);
        std::cout.flush();
        return;
    }
    std::ofstream out(path);
    if (!out) throw InputError(path, 0, "", std::string("cannot write the table: ") + std::strerror(errno));
    format == "json" ? analysis::write_json(out, t) : analysis::write_csv(out, t);
    out.close();
    if (!out) throw InputError(path, 0, "", "cannot write the table");
}

// The plot script: $KIESEL_PLOT_SCRIPT, the source tree's, or the installed one.
std::string plot_script() {
    if (const char* env = std::getenv("KIESEL_PLOT_SCRIPT"); env && *env) return env;
    std::error_code ec;
    for (const char* p : {KIESEL_PLOT_SCRIPT, KIESEL_INSTALLED_PLOT_SCRIPT})
        if (*p && std::filesystem::exists(p, ec)) return p;
    throw std::runtime_error("--plot: the plot script plot_table.py is not found (set KIESEL_PLOT_SCRIPT)");
}

// Runs /usr/bin/python3 (or $KIESEL_PYTHON) on the plot script, no shell in between.
void plot(const Table& t, const std::string& png, const std::string& title) {
    const std::string script = plot_script();
    const char* env = std::getenv("KIESEL_PYTHON");
    const std::string python = env && *env ? env : "/usr/bin/python3";
    const std::filesystem::path csv =
        std::filesystem::temp_directory_path() / fmt::format("kiesel_plot_{}.csv", static_cast<long>(::getpid()));
    write_table(t, "csv", csv.string());
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("--plot: cannot start " + python);
    if (pid == 0) {
        const char* args[] = {python.c_str(), script.c_str(), csv.c_str(), png.c_str(), title.c_str(), nullptr};
        ::execv(python.c_str(), const_cast<char* const*>(args));
        std::_Exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::error_code ec;
    std::filesystem::remove(csv, ec);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code == 127) throw std::runtime_error("--plot: cannot run " + python);
    if (code == 3)
        throw std::runtime_error("--plot: matplotlib is missing for " + python +
                                 " (Debian: apt-get install python3-matplotlib)");
    if (code != 0) throw std::runtime_error(fmt::format("--plot: the plot script failed (exit code {})", code));
}

int run_analyze(const AnalyzeOptions& o) {
    if (o.list) {
        for (const std::string& a : analysis::known_analysers()) fmt::print("{}\n", a);
        return kExitOk;
    }
    if (o.file.empty()) throw InputError(kCommandLine, 0, "FILE", "give a results file; see 'kiesel analyze --help'");
    if (o.format != "csv" && o.format != "json")
        throw InputError(kCommandLine, 0, "--format", "give csv or json, not '" + o.format + "'");
    if (o.what.empty())
        throw InputError(kCommandLine, 0, "",
                         "give a spec file (SPEC.yaml) or a target and a quantity "
                         "(e.g. particles velocity); see 'kiesel analyze --help'");
    const std::string ext = o.format == "json" ? ".json" : ".csv";
    if (o.what.size() == 1) {  // a spec file
        const std::string& spec = o.what[0];
        const std::vector<analysis::SpecEntry> entries = analysis::read_spec_file(spec);
        for (std::size_t k = 0; k < entries.size(); ++k) {
            const analysis::SpecEntry& e = entries[k];
            std::string out = e.output;
            if (out.empty() && entries.size() > 1) {
                if (e.name.empty())
                    throw InputError(spec, e.line, fmt::format("analyses[{}]", k),
                                     "give 'output' or 'name' when the spec has several analyses");
                out = e.name + ext;
            }
            if (out.empty()) out = o.output;
            if (!o.output.empty() && entries.size() > 1 && e.output.empty())
                out = (std::filesystem::path(o.output) / out).string();
            Table t;
            try {
                t = analysis::analyze(o.file, e.request);
            } catch (const InputError& err) {
                // a request the results file cannot answer: said at the spec's entry
                if (err.file() != o.file) throw;
                throw InputError(spec, e.line_of(err.field()), fmt::format("analyses[{}].{}", k, err.field()),
                                 err.why() + " (in " + o.file + ")");
            }
            write_table(t, o.format, out);
            if (!o.plot.empty() && k == 0) plot(t, o.plot, e.name.empty() ? e.request.quantity : e.name);
        }
        return kExitOk;
    }
    const Request r = command_line_request(o);
    Table t;
    try {
        t = std::isnan(o.values_at) ? analysis::analyze(o.file, r) : analysis::values_at(o.file, r, o.values_at);
    } catch (const InputError& err) {
        if (err.file() != o.file) throw;
        // the field of a request is an option here
        const std::string f = err.field();
        const std::string option = f == "filter.volume"        ? "--box/--sphere/--cylinder/--volume"
                                   : f == "filter.materials"   ? "--material"
                                   : f == "times"              ? "--at"
                                   : f == "statistics"         ? "--stat"
                                   : f == "species.by"         ? "--species"
                                   : f == "species.size_edges" ? "--size-edges"
                                                               : f;
        throw InputError(o.file, 0, option, err.why());
    }
    write_table(t, o.format, o.output);
    if (!o.plot.empty()) plot(t, o.plot, r.target + " " + r.quantity);
    return kExitOk;
}

}  // namespace

void add_analyze_command(CLI::App& app, CommandAction& action) {
    auto o = std::make_shared<AnalyzeOptions>();
    CLI::App* cmd = app.add_subcommand("analyze", "Analyse a results file: statistics, distributions, mixing");
    cmd->footer(
        "Runs the analysers of docs/analysis.md over a results file and writes a table, CSV with a header of names\n"
        "and units (or JSON with --format json): one row per saved frame (or per --at time), or for --stat\n"
        "distribution one row per time and bin. Either a spec file (YAML, several analyses) or one analysis as\n"
        "TARGET QUANTITY:\n"
        "  particles    position velocity angular_velocity force torque diameter temperature kinetic_energy\n"
        "               potential_energy coordination stress volume_stress number mass porosity residence_time\n"
        "  contacts_pp  number overlap normal_force tangential_force relative_velocity (also contacts_pw)\n"
        "  walls        force torque displacement velocity angular_velocity\n"
        "  bonds        force normal_force strain number_intact number_broken fragments fragment_size\n"
        "  mixing       lacey rhodes segregation_intensity\n"
        "  collisions   number duration max_normal_force max_force impact_velocity rebound_velocity restitution\n"
        "               dissipated_energy (also collisions_pp, collisions_pw): the records that ended in --time\n"
        "Vectors take --component x|y|z|magnitude (default), stresses xx|yy|zz|xy|xz|yz|pressure|von_mises.\n"
        "Lists are comma-separated numbers in SI units (m, s). A bad spec is reported as file:line: 'field': why.\n"
        "\n"
        "Examples:\n"
        "  kiesel analyze out.h5 particles velocity --stat mean,max\n"
        "  kiesel analyze out.h5 particles velocity --stat distribution --bins 30 --range 0,2 --at 0.5\n"
        "  kiesel analyze out.h5 particles coordination --box 0,0,0,0.1,0.1,0.05 --plot z.png\n"
        "  kiesel analyze out.h5 particles porosity --cylinder 0,0,0,0,0,1,0.05,0.02\n"
        "  kiesel analyze out.h5 mixing lacey --cell-size 0.01 -o lacey.csv\n"
        "  kiesel analyze out.h5 collisions_pw impact_velocity --stat distribution --bins 20\n"
        "  kiesel analyze out.h5 particles stress --component pressure --values-at 0.2 --format json\n"
        "  kiesel analyze out.h5 analyses.yaml");
    cmd->add_option("FILE", o->file, "Results file (.h5)");
    cmd->add_option("WHAT", o->what, "SPEC.yaml, or TARGET QUANTITY")->expected(0, 2);
    cmd->add_option("--component", o->component, "Component of a vector or tensor quantity");
    cmd->add_option("--stat", o->stat, "Statistics: mean,min,max,sum,count, or distribution (default mean)");
    cmd->add_option("--bins", o->bins, "Bins of the distribution (default 20)")->check(CLI::Range(1, 100000));
    cmd->add_option("--range", o->range, "LO,HI: the distribution's range (default: the values' range)");
    cmd->add_option("--material", o->materials, "Only particles of this material (repeatable)");
    cmd->add_option("--diameter", o->diameter, "DMIN,DMAX: only particles of diameters in [DMIN, DMAX] (m)");
    cmd->add_option("--box", o->box, "X0,Y0,Z0,X1,Y1,Z1: analysis volume, an axis-aligned box (m)");
    cmd->add_option("--sphere", o->sphere, "X,Y,Z,R: analysis volume, a sphere (m)");
    cmd->add_option("--cylinder", o->cylinder, "BX,BY,BZ,AX,AY,AZ,R,H: analysis volume, a cylinder (base, axis) (m)");
    cmd->add_option("--volume", o->volume, "Analysis volume: a volume of the scene, by name");
    cmd->add_option("--time", o->time, "T0,T1: only frames in this time window (s)");
    cmd->add_option("--at", o->at, "T,...: at these times instead (interpolated between frames) (s)");
    cmd->add_option("--values-at", o->values_at, "T: the value of every selected entity at time T (s), with its id");
    cmd->add_option("--wall", o->wall, "walls: only this wall (index; default every wall)");
    cmd->add_option("--species", o->species, "mixing: species by 'material' (default) or 'size'");
    cmd->add_option("--size-edges", o->size_edges, "mixing by size: D0,D1,...: diameter class edges (m)");
    cmd->add_option("--cell-size", o->cell_size, "mixing: sample cell edge (m; default: about 50 particles a cell)");
    cmd->add_option("--min-per-cell", o->min_per_cell, "mixing: leave out samples of fewer particles (default 10)");
    cmd->add_option("--format", o->format, "Output format: csv (default) or json");
    cmd->add_option("-o,--output", o->output, "Output file (default: standard output)");
    cmd->add_option("--plot", o->plot, "Also plot the table to this PNG (python3 + matplotlib)");
    cmd->add_flag("--list", o->list, "List the analysers (target quantity) and exit");
    cmd->callback([o, &action] { action = [o] { return run_analyze(*o); }; });
}

}  // namespace kiesel::cli
