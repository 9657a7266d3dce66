// `kiesel models`: the models a scene file may name.
#include <fmt/format.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/catalog/catalog.hpp"
#include "kiesel/catalog/plugin_loader.hpp"

namespace kiesel::cli {

namespace {

const char* role_name(const catalog::ModelInfo& m) {
    const bool bond = m.family == catalog::Family::SolidBond;
    switch (m.role) {
        case catalog::Role::Contact:
            return bond ? "bond model (one per run)" : "contact model (one per family)";
        case catalog::Role::Additive:
            return bond ? "additive (any number, added to the bond model)"
                        : "additive (any number, added to the contact model)";
        case catalog::Role::Field:
            return "external field";
    }
    return "";
}

int list_models(const std::vector<std::string>& plugins) {
    catalog::load_plugins_from_environment();
    for (const std::string& p : plugins) catalog::load_plugin(p);
    for (const catalog::Family family : {catalog::Family::ParticleParticle, catalog::Family::ParticleWall,
                                         catalog::Family::ExternalField, catalog::Family::SolidBond}) {
        fmt::print("{} (models.{}):\n", catalog::family_name(family), catalog::family_name(family));
        for (const catalog::ModelInfo& m : catalog::model_catalog()) {
            if (m.family != family) continue;
            fmt::print("  {}  [{}{}]\n    law: {}\n", m.name, role_name(m), m.device ? "" : "; CPU only", m.law);
            if (!m.reference.empty()) fmt::print("    reference: {}\n", m.reference);
            if (!m.material_properties.empty()) {
                fmt::print("    material properties:\n");
                for (const catalog::PropertyInfo& p : m.material_properties)
                    fmt::print("      {} [{}]: {}\n", p.name, p.unit.empty() ? "-" : p.unit, p.description);
            }
            if (m.exchanges_heat) fmt::print("    thermal: exchanges heat (materials need heat_capacity [J/(kg K)])\n");
            if (m.parameters.empty()) {
                fmt::print("    parameters: none\n");
                continue;
            }
            fmt::print("    parameters:\n");
            for (const catalog::ParameterInfo& p : m.parameters) {
                if (!p.choices.empty()) {
                    fmt::print("      {} [one of: {}] default {}: {}\n", p.name, fmt::join(p.choices, ", "),
                               p.choices[static_cast<std::size_t>(p.default_value)], p.description);
                    continue;
                }
                const std::string c = p.constraint == catalog::Constraint::Any
                                          ? std::string()
                                          : ", " + catalog::constraint_text(p.constraint);
                fmt::print("      {} [{}] default {:g}{}: {}\n", p.name, p.unit.empty() ? "-" : p.unit, p.default_value,
                           c, p.description);
            }
        }
    }
    return kExitOk;
}

}  // namespace

void add_models_command(CLI::App& app, CommandAction& action) {
    CLI::App* cmd = app.add_subcommand("models", "List the models and their parameters");
    static std::vector<std::string> plugins;
    cmd->add_option("--plugin", plugins, "also list the models of this plugin library (repeatable)")
        ->check(CLI::ExistingFile);
    cmd->footer(
        "Lists the models a scene file may name under `models:`, per family (particle_particle,\n"
        "particle_wall, external_fields, solid_bond): name, role, law, the material properties it needs, and\n"
        "each parameter with its unit, default, constraint and meaning. Plugins named by\n"
        "KIESEL_PLUGIN_PATH (paths separated by ':') or --plugin are listed too.\n"
        "\n"
        "Examples:\n  kiesel models\n  kiesel models --plugin build/plugins/libmy_model.so");
    cmd->callback([&action] { action = [] { return list_models(plugins); }; });
}

}  // namespace kiesel::cli
