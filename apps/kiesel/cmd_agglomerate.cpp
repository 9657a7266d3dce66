// `kiesel agglomerate`: writes the agglomerate file of a generated spherical agglomerate, to look at
// and to place into scenes (docs/scene.md#agglomerates).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/core/user_text.hpp"
#include "kiesel/io/scene/agglomerate.hpp"
#include "option_values.hpp"

namespace kiesel::cli {

namespace {

struct AgglomerateOptions {
    std::string output;
    io::SphereAgglomerateSpec spec;
};

// The option of a spec key: sphere_radius -> --sphere-radius.
std::string option_of(std::string key) {
    for (char& c : key)
        if (c == '_') c = '-';
    return "--" + key;
}

// The command line that makes the same file, for the file's header.
std::string command_line(const AgglomerateOptions& o) {
    const io::SphereAgglomerateSpec& s = o.spec;
    std::string c = fmt::format("kiesel agglomerate {} --sphere-radius {} --particle-radius {}", o.output,
                                s.sphere_radius, s.particle_radius);
    if (s.particle_radius_min > 0) c += fmt::format(" --particle-radius-min {}", s.particle_radius_min);
    c += fmt::format(" --packing {} --gap {} --jitter {} --seed {}", s.packing, s.gap, s.jitter, s.seed);
    if (s.has_min_distance) c += fmt::format(" --min-distance {}", s.min_distance);
    c += fmt::format(" --max-distance {}", s.max_distance);
    c += s.bond_diameter != 0 ? fmt::format(" --bond-diameter {}", s.bond_diameter)
                              : fmt::format(" --bond-diameter-fraction {}", s.bond_diameter_fraction);
    return c + fmt::format(" --particle-material {} --bond-material {}", s.particle_material, s.bond_material);
}

int make_agglomerate(const AgglomerateOptions& o) {
    if (const auto [key, why] = io::sphere_agglomerate_problem(o.spec); !key.empty()) {
        std::string text = why;  // names the spec's keys, as the scene's generate map does: say the options
        for (const char* k : {"bond_diameter_fraction", "particle_radius_min", "particle_material", "bond_material",
                              "sphere_radius", "particle_radius", "min_distance", "max_distance", "bond_diameter"})
            for (auto at = text.find(k); at != std::string::npos; at = text.find(k, at))
                text.replace(at, std::strlen(k), option_of(k));
        spdlog::error("{}: {} (see 'kiesel agglomerate --help')", option_of(key), text);
        return kExitBadInput;
    }
    const io::Agglomerate a = io::generate_sphere_agglomerate(o.spec);
    if (a.particles.empty()) {
        spdlog::error("no particle lies wholly inside the sphere (a larger --sphere-radius or a smaller --jitter)");
        return kExitBadInput;
    }
    const std::string text = io::agglomerate_yaml(
        a, {"A spherical agglomerate, made by", command_line(o),
            fmt::format("Material aliases: {} (particles), {} (bonds); a scene maps them to its materials.",
                        o.spec.particle_material, o.spec.bond_material)});
    const std::filesystem::path out(o.output);
    std::error_code ec;
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
    std::ofstream f(out, std::ios::binary | std::ios::trunc);
    if (f) f << text;
    if (!f || !f.flush()) {
        spdlog::error("cannot write '{}': {}", printable(o.output), std::strerror(errno));
        return kExitBadInput;
    }
    fmt::print("Wrote {}: {} particles, {} bonds (mean {:.2f} bonds per particle), sphere radius {} m, {} packing\n",
               o.output, a.particles.size(), a.bonds.size(),
               2.0 * static_cast<double>(a.bonds.size()) / static_cast<double>(a.particles.size()),
               o.spec.sphere_radius, o.spec.packing);
    return kExitOk;
}

}  // namespace

void add_agglomerate_command(CLI::App& app, CommandAction& action) {
    CLI::App* cmd =
        app.add_subcommand("agglomerate", "Generate a spherical agglomerate and write its agglomerate file");
    auto o = std::make_shared<AgglomerateOptions>();
    io::SphereAgglomerateSpec& s = o->spec;
    cmd->add_option("FILE", o->output, "Agglomerate file to write (YAML; a file there is replaced)")->required();
    cmd->add_option("--sphere-radius", s.sphere_radius, "Radius of the agglomerate, m")
        ->type_name("R")
        ->required()
        ->check(finite_number("a length in m", true));
    cmd->add_option("--particle-radius", s.particle_radius, "Radius of the particles (the largest with a range), m")
        ->type_name("r")
        ->required()
        ->check(finite_number("a length in m", true));
    cmd->add_option("--particle-radius-min", s.particle_radius_min,
                    "Smallest radius: radii drawn uniformly in [r_min, r] (default: all r), m")
        ->type_name("r_min")
        ->check(finite_number("a length in m", true));
    cmd->add_option("--packing", s.packing, "Lattice: fcc (face-centred cubic, 12 neighbours) or cubic (6)")
        ->check(CLI::IsMember({"fcc", "cubic"}))
        ->capture_default_str();
    cmd->add_option("--gap", s.gap, "Surface gap between neighbouring particles of radius r, m (default 0: touching)")
        ->check(finite_number("a length in m", false));
    cmd->add_option("--jitter", s.jitter, "Each position shifted by a uniform offset in [-a, a]^3, m (default 0)")
        ->type_name("a")
        ->check(finite_number("a length in m", false));
    cmd->add_option("--seed", s.seed, "Seed of the radii and jitter (default 0)")
        ->type_name("N")
        ->check(whole_number(0, UINT64_MAX));
    cmd->add_option("--min-distance", s.min_distance,
                    "Smallest surface gap of a bonded pair, m (default: none, overlapping pairs bonded too)")
        ->type_name("G_MIN")
        ->each([o](const std::string&) { o->spec.has_min_distance = true; });
    cmd->add_option("--max-distance", s.max_distance, "Largest surface gap of a bonded pair, m")
        ->type_name("G_MAX")
        ->required();
    auto* d = cmd->add_option("--bond-diameter", s.bond_diameter, "Bond diameter, m")
                  ->type_name("D")
                  ->check(finite_number("a length in m", true));
    auto* fr = cmd->add_option("--bond-diameter-fraction", s.bond_diameter_fraction,
                               "Bond diameter as a fraction of the smaller particle's diameter, in (0, 1]")
                   ->type_name("F")
                   ->check(finite_number("a fraction", true));
    d->excludes(fr);
    cmd->add_option("--particle-material", s.particle_material, "Material alias of the particles")
        ->type_name("ALIAS")
        ->capture_default_str();
    cmd->add_option("--bond-material", s.bond_material, "Material alias of the bonds")
        ->type_name("ALIAS")
        ->capture_default_str();
    cmd->footer(
        "Packs particles on a lattice centred on the sphere's centre, keeps those that lie wholly inside the\n"
        "sphere, and bonds every pair whose surface gap lies in [--min-distance, --max-distance] (MUSEN's bonds\n"
        "generator). The same options and --seed give the same file on every machine. The file lists the\n"
        "particles (position in the agglomerate's frame, radius, material alias) and the bonds (particle\n"
        "indices, diameter, material alias); a scene places copies of it with a particle block\n"
        "`agglomerate: {file: FILE, materials: {particle: ..., bond: ...}, copies: [...]}`, or generates the\n"
        "same agglomerate itself with `generate:` and these options as keys (docs/scene.md#agglomerates).\n"
        "\n"
        "Examples:\n"
        "  kiesel agglomerate granule.yaml --sphere-radius 5e-3 --particle-radius 0.25e-3 \\\n"
        "      --max-distance 0.05e-3 --bond-diameter-fraction 0.5\n"
        "  kiesel agglomerate rough.yaml --sphere-radius 4e-3 --particle-radius 0.3e-3 --particle-radius-min 0.25e-3 "
        "\\\n"
        "      --packing cubic --jitter 0.01e-3 --seed 7 --max-distance 0.15e-3 --bond-diameter 0.2e-3");
    cmd->callback([o, &action] { action = [o] { return make_agglomerate(*o); }; });
}

}  // namespace kiesel::cli
