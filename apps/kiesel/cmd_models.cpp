// `kiesel models`: the contact models a scene file may name.
#include <fmt/format.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/models/model_catalog.hpp"

namespace kiesel::cli {

namespace {

int list_models() {
    for (const models::Family family : {models::Family::ParticleParticle, models::Family::ParticleWall}) {
        fmt::print("{} (models.{}):\n", models::family_name(family), models::family_name(family));
        for (const models::ModelInfo& m : models::model_catalog()) {
            if (m.family != family) continue;
            fmt::print("  {}\n    law: {}\n", m.name, m.law);
            if (m.parameters.empty()) {
                fmt::print("    parameters: none\n");
                continue;
            }
            fmt::print("    parameters:\n");
            for (const models::ParameterInfo& p : m.parameters)
                fmt::print("      {} [{}] default {:g}: {}\n", p.name, p.unit.empty() ? "-" : p.unit, p.default_value,
                           p.description);
        }
    }
    return kExitOk;
}

}  // namespace

void add_models_command(CLI::App& app, CommandAction& action) {
    CLI::App* cmd = app.add_subcommand("models", "List the contact models and their parameters");
    cmd->footer(
        "Lists the contact models a scene file may name under `models:`, per family (particle_particle,\n"
        "particle_wall): name, contact law, and each parameter with its unit, default and meaning.\n"
        "\n"
        "Example:\n  kiesel models");
    cmd->callback([&action] { action = [] { return list_models(); }; });
}

}  // namespace kiesel::cli
