// `kiesel scene write`: writes a scene expanded that reads back to the same scene (the writer's own
// tests, tests/io/test_scene_writer.cpp, check every field), keeps the scene's header comments
// unless --drop-header, writes to standard output with -o -, and exits 2 on a bad scene.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "io/scene_dump.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

using kiesel::testing::contains;
using kiesel::testing::run_kiesel;

class CliSceneTest : public kiesel::testing::TempDirTest {
protected:
    CliSceneTest() : TempDirTest("cli_scene") {}
    void write_file(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
    std::string read_file(const std::string& name) const {
        std::ostringstream s;
        s << std::ifstream(path(name)).rdbuf();
        return s.str();
    }
};

const std::string kScene =
    "# Two beads on a lattice.\n"
    "simulation: {time_step: 1.0e-6, end_time: 1.0e-3, save_interval: 1.0e-4}\n"
    "materials: [{name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}]  # a comment lost\n"
    "particles:\n"
    "  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 0], spacing: 2.1e-3, count: [2, 1, 1], "
    "jitter: 1.0e-5}\n"
    "walls: [{material: glass, plane: {center: [0, 0, -1.0e-3], normal: [0, 0, 1], size: 0.01}}]\n";

TEST_F(CliSceneTest, WriteGivesASceneThatReadsBackToTheSameScene) {
    write_file("in.yaml", kScene);
    const auto r = run_kiesel("scene write in.yaml -o out.yaml", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "Wrote out.yaml: 2 particles, 1 walls, 0 bonds")) << r.out;
    const std::string text = read_file("out.yaml");
    EXPECT_EQ(text.rfind("# Two beads on a lattice.\n# in.yaml, written by kiesel scene write\nsimulation:", 0), 0u)
        << text;
    EXPECT_FALSE(contains(text, "a comment lost"));
    EXPECT_EQ(kiesel::test::dump_scene(kiesel::io::read_scene(path("out.yaml"))),
              kiesel::test::dump_scene(kiesel::io::read_scene(path("in.yaml"))));

    const auto to_stdout = run_kiesel("scene write in.yaml -o - --drop-header", dir_);
    ASSERT_EQ(to_stdout.code, 0) << to_stdout.err;
    EXPECT_EQ(to_stdout.out.rfind("# in.yaml, written by kiesel scene write\nsimulation:", 0), 0u) << to_stdout.out;

    write_file("bad.yaml", "simulation: {time_step: -1}\n");
    const auto bad = run_kiesel("scene write bad.yaml -o x.yaml", dir_);
    EXPECT_EQ(bad.code, 2);
    EXPECT_TRUE(contains(bad.err, "bad.yaml:1")) << bad.err;
}

}  // namespace
