// `kiesel scene write`: reads a scene and writes it as the scene writer does (docs/scene.md,
// "Saving scenes"): expanded, self-contained, every value explicit, reading back to the same scene.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/core/user_text.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/io/scene/scene_writer.hpp"

namespace kiesel::cli {

namespace {

struct SceneWriteArgs {
    std::string scene;
    std::string output;
    bool drop_header = false;
};

int write_scene(const SceneWriteArgs& a) {
    const Scene scene = io::read_scene(a.scene);  // InputError (exit 2) is reported by main()
    io::WriteOptions options;
    if (!a.drop_header) options.original_text = scene.source_text;
    options.header.push_back(fmt::format("{}, written by kiesel scene write", a.scene));
    std::string text;
    try {
        text = io::write_scene_yaml(scene, options);
    } catch (const std::invalid_argument& e) {
        spdlog::error("{}: cannot write the scene: {}", printable(a.scene), e.what());
        return kExitBadInput;
    }
    if (a.output == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
        return kExitOk;
    }
    io::save_scene(scene, a.output, options);  // an InputError naming the output when it cannot be written
    fmt::print("Wrote {}: {} particles, {} walls, {} bonds\n", a.output, scene.particles.size(), scene.walls.size(),
               scene.bonds.size());
    return kExitOk;
}

}  // namespace

void add_scene_command(CLI::App& app, CommandAction& action) {
    CLI::App* cmd = app.add_subcommand("scene", "Scene file tools");
    cmd->require_subcommand(1);
    cmd->footer("Examples:\n  kiesel scene write hopper.yaml -o hopper_expanded.yaml");
    auto args = std::make_shared<SceneWriteArgs>();
    CLI::App* write = cmd->add_subcommand("write", "Read a scene and write it expanded, as the scene writer does");
    write->footer(
        "Reads SCENE and writes the scene it gives as YAML that reads back to the same scene, every number to\n"
        "the bit (docs/scene.md, \"Saving scenes\"): every value explicit, defaults and model parameters included;\n"
        "particles and bonds one by one (CSV files, lattices, packings and agglomerates expanded), wall and volume\n"
        "meshes vertex by vertex (STL files and shapes expanded), library materials as the scene's own, inflows as\n"
        "the insertions they reserve. The output needs no other file. The leading comment block of SCENE is kept\n"
        "(--drop-header drops it); every other comment is lost (the YAML library does not keep them).\n"
        "\n"
        "Examples:\n  kiesel scene write hopper.yaml -o hopper_expanded.yaml\n  kiesel scene write hopper.yaml -o -");
    write->add_option("SCENE", args->scene, "Scene file (YAML)")->required();
    write->add_option("-o,--output", args->output, "Scene file to write (replaced), or - for standard output")
        ->required();
    write->add_flag("--drop-header", args->drop_header, "Do not copy the leading comment block of SCENE");
    write->callback([args, &action] { action = [args] { return write_scene(*args); }; });
}

}  // namespace kiesel::cli
