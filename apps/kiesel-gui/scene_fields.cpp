#include "scene_fields.hpp"

#include <string_view>

namespace kiesel::gui {

namespace {

// From docs/scene.md (keep in step with it). The top-level sections first.
constexpr FieldInfo kFields[] = {
    {"simulation", "", "required", "time step, end time, saves, seed"},
    {"simulation.time_step", "s", "required", "> 0 (the Rayleigh time's 20 % is the checks' limit)"},
    {"simulation.end_time", "s", "required", "> 0"},
    {"simulation.save_interval", "s", "required", "> 0; time between saved states"},
    {"simulation.seed", "", "0", "integer >= 0: seeds every random generator of the scene"},
    {"simulation.initial_temperature", "K", "293.15", "> 0; start temperature of particles that give none"},
    {"simulation.orientations", "", "true", "false: every orientation stays as given (a cheaper step)"},
    {"simulation.device", "", "cpu", "cpu | gpu | device-host"},
    {"simulation.stop_when", "", "none", "{broken_bonds: N} or {broken_bond_fraction: f}"},
    {"gravity", "m/s^2", "[0, 0, -9.81]", "vector"},
    {"library", "", "none", "a library file or a list of them"},
    {"materials", "", "required", "a list of at least one material"},
    {"materials[].name", "", "required", "unique among the materials"},
    {"materials[].density", "kg/m^3", "required", "> 0 (number or temperature law)"},
    {"materials[].youngs_modulus", "Pa", "required", "> 0 (number or temperature law)"},
    {"materials[].poisson_ratio", "", "required", "-1 < nu < 0.5 (number or temperature law)"},
    {"materials[].properties", "model-specific", "none",
     "named values the models need (surface_energy, heat_capacity, ...)"},
    {"interactions", "", "", "coefficients per pair of materials"},
    {"interactions.default", "", "", "for every pair not listed in pairs"},
    {"interactions.default.restitution", "", "0.5", "0 < e <= 1"},
    {"interactions.default.sliding_friction", "", "0.5", ">= 0"},
    {"interactions.default.rolling_friction", "", "0.0", ">= 0"},
    {"interactions.pairs", "", "none", "per-pair coefficients"},
    {"interactions.pairs[].materials", "", "required", "[name, name]"},
    {"interactions.pairs[].restitution", "", "interactions.default's", "0 < e <= 1"},
    {"interactions.pairs[].sliding_friction", "", "interactions.default's", ">= 0"},
    {"interactions.pairs[].rolling_friction", "", "interactions.default's", ">= 0"},
    {"interactions.bonded_contact", "", "false", "bonded particles also get the contact force"},
    {"plugins", "", "none", "paths of model plugins"},
    {"models", "", "", "the models of each family (kiesel models)"},
    {"models.particle_particle", "", "hertz_mindlin", "one contact model plus additive ones"},
    {"models.particle_wall", "", "hertz_mindlin", "one contact model plus additive ones"},
    {"models.external_fields", "", "none", "fields acting on every particle"},
    {"models.solid_bond", "", "elastic", "one bond model plus additive ones"},
    {"collisions", "", "none", "collision records"},
    {"collisions.enabled", "", "true", "false records nothing"},
    {"collisions.contacts", "", "all", "all | particle-particle | particle-wall"},
    {"collisions.min_normal_force", "N", "0", ">= 0"},
    {"collisions.min_impact_speed", "m/s", "0", ">= 0"},
    {"contact_detection", "", "", "Verlet list"},
    {"contact_detection.skin", "", "auto", "auto or a factor > 0 of the smallest contact radius"},
    {"contact_detection.skin_start", "", "0.1", "> 0; the initial factor of auto"},
    {"domain", "", "none", "the box; particles leaving an open face are deactivated"},
    {"domain.min", "m", "required", "vector"},
    {"domain.max", "m", "required", "vector, larger than min in every component"},
    {"domain.periodic", "", "none", "a list of axes x, y, z: those faces are periodic"},
    {"domain.strain_rate", "1/s", "[0, 0, 0]", "of each periodic length; non-zero on periodic axes only"},
    {"domain.lees_edwards", "", "none", "{shear_rate, shear, gradient}"},
    {"volumes", "", "none", "named volumes for generators and inflows"},
    {"mixtures", "", "none", "named mixtures of materials and sizes"},
    {"particles", "", "none", "particle blocks: list, csv, lattice, generate, agglomerate"},
    {"particles[].lattice.material", "", "required", "a material's name"},
    {"particles[].lattice.radius", "m", "required", "> 0"},
    {"particles[].lattice.contact_radius", "m", "= radius", ">= radius"},
    {"particles[].lattice.origin", "m", "required", "centre of the first particle"},
    {"particles[].lattice.spacing", "m", "required", "> 0 (number or vector)"},
    {"particles[].lattice.count", "", "required", "3 integers >= 1"},
    {"particles[].lattice.jitter", "m", "0", ">= 0"},
    {"particles[].lattice.velocity", "m/s", "[0, 0, 0]", "vector"},
    {"particles[].lattice.velocity_jitter", "m/s", "0", ">= 0"},
    {"particles[].lattice.temperature", "K", "simulation.initial_temperature", "> 0"},
    {"particles[].lattice.seed", "", "simulation.seed", "integer >= 0"},
    {"particles[].csv.file", "", "required", "path relative to the scene file"},
    {"particles[].generate.volume", "", "required", "a volume's name"},
    {"particles[].generate.mixture", "", "required", "a mixture's name"},
    {"walls", "", "none", "triangle-mesh walls"},
    {"walls[].name", "", "wall<k>", "unique among the walls"},
    {"walls[].material", "", "required", "a material's name"},
    {"walls[].plane", "", "", "one shape: plane, box, cylinder, stl, mesh or library"},
    {"walls[].plane.center", "m", "required", "vector"},
    {"walls[].plane.normal", "", "required", "not zero; points to the particles' side"},
    {"walls[].plane.size", "m", "required", "> 0: side of the square"},
    {"walls[].plane.subdivisions", "", "1", "1..1000"},
    {"walls[].box.min", "m", "required", "vector"},
    {"walls[].box.max", "m", "required", "> min in every component"},
    {"walls[].box.open_top", "", "false", "leave out the +z face"},
    {"walls[].cylinder.base", "m", "required", "centre of the bottom circle"},
    {"walls[].cylinder.axis", "", "required", "not zero"},
    {"walls[].cylinder.radius", "m", "required", "> 0"},
    {"walls[].cylinder.height", "m", "required", "> 0"},
    {"walls[].cylinder.segments", "", "64", "3..100000"},
    {"walls[].cylinder.bottom_cap", "", "false", "close the base end"},
    {"walls[].cylinder.top_cap", "", "false", "close the other end"},
    {"walls[].stl.file", "", "required", "STL path relative to the scene file"},
    {"walls[].stl.scale", "", "1", "> 0 (1e-3 for a file in mm)"},
    {"walls[].stl.offset", "m", "[0, 0, 0]", "added after scaling"},
    {"walls[].velocity", "m/s", "[0, 0, 0]", "constant translation (not with motion)"},
    {"walls[].angular_velocity", "rad/s", "[0, 0, 0]", "constant rotation (not with motion)"},
    {"walls[].rotation_center", "m", "[0, 0, 0]", "vector or centroid"},
    {"walls[].motion", "", "none", "one of intervals, force_intervals, servo, free"},
    {"walls[].motion.intervals[].start", "s", "the end of the interval before", ">= 0"},
    {"walls[].motion.intervals[].end", "s", "required except on the last", "> start"},
    {"walls[].motion.intervals[].velocity", "m/s", "[0, 0, 0]", "of the rotation centre"},
    {"walls[].motion.intervals[].angular_velocity", "rad/s", "[0, 0, 0]", "rotation vector"},
    {"walls[].motion.intervals[].rotation_center", "m", "the wall's rotation_center", "vector or centroid"},
    {"bonds", "", "none", "solid bonds: list, csv, generate"},
    {"inflow", "", "none", "generators inserting particles during the run"},
    {"inflow[].name", "", "inflow[k]", "unique among the inflows"},
    {"inflow[].volume", "", "required", "a volume's name"},
    {"inflow[].mixture", "", "", "a mixture's name (or agglomerate)"},
    {"inflow[].start", "s", "0", ">= 0"},
    {"inflow[].end", "s", "required with rate and per_step", "> start"},
    {"inflow[].rate", "1/s", "", "> 0 (or per_step, or total)"},
    {"inflow[].per_step", "", "", "integer >= 1 per step"},
    {"inflow[].total", "", "", "integer >= 1 in all"},
    {"inflow[].velocity", "m/s", "[0, 0, 0]", "vector or {mean, spread}"},
    {"monitors", "", "none", "analyses evaluated at every save"},
};

}  // namespace

std::string path_pattern(const std::string& path) {
    std::string p;
    for (std::size_t i = 0; i < path.size(); ++i) {
        p += path[i];
        if (path[i] == '[') {
            while (i + 1 < path.size() && path[i + 1] != ']') ++i;
        }
    }
    return p;
}

const FieldInfo* field_info(const std::string& path) {
    const std::string p = path_pattern(path);
    for (const FieldInfo& f : kFields)
        if (p == f.pattern) return &f;
    return nullptr;
}

std::vector<std::string> known_keys(const std::string& path) {
    const std::string prefix = path.empty() ? "" : path_pattern(path) + ".";
    std::vector<std::string> keys;
    for (const FieldInfo& f : kFields) {
        const std::string_view pat = f.pattern;
        if (pat.substr(0, prefix.size()) != prefix) continue;
        const std::string_view rest = pat.substr(prefix.size());
        if (rest.empty() || rest.find_first_of(".[") != std::string_view::npos) continue;
        keys.emplace_back(rest);
    }
    return keys;
}

std::string field_tooltip(const FieldInfo& f) {
    std::string t;
    if (*f.unit) t += std::string("unit ") + f.unit + "; ";
    if (*f.default_) t += std::string("default ") + f.default_ + "; ";
    return t + f.constraint;
}

}  // namespace kiesel::gui
