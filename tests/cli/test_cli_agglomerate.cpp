// `kiesel agglomerate`: writes the file of a generated spherical agglomerate that read_agglomerate
// and scenes read back; refuses bad options with exit 2.
#include <gtest/gtest.h>

#include <string>

#include "kiesel/io/scene/agglomerate.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

using kiesel::testing::contains;
using kiesel::testing::run_kiesel;

class CliAgglomerateTest : public kiesel::testing::TempDirTest {
protected:
    CliAgglomerateTest() : TempDirTest("cli_agglo") {}
};

// fcc of touching R = 1 mm particles in a sphere of 3.1 mm: the centre and its 12 neighbours,
// bonded along the 12 spokes and the cuboctahedron's 24 edges (tests/io/test_scene_agglomerates.cpp).
TEST_F(CliAgglomerateTest, WritesAFileThatScenesRead) {
    const auto r = run_kiesel(
        "agglomerate sub/g.yaml --sphere-radius 3.1e-3 --particle-radius 1e-3 --max-distance 1e-4 "
        "--bond-diameter-fraction 0.5 --bond-material glue",
        dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "Wrote sub/g.yaml: 13 particles, 36 bonds")) << r.out;
    const kiesel::io::Agglomerate a = kiesel::io::read_agglomerate(path("sub/g.yaml"));
    EXPECT_EQ(a.particles.size(), 13u);
    ASSERT_EQ(a.bonds.size(), 36u);
    EXPECT_EQ(a.bonds[0].material, "glue");
    EXPECT_EQ(a.bonds[0].diameter, 1e-3);
    // The header says how to make the same file again.
    EXPECT_TRUE(contains(kiesel::testing::read_text(path("sub/g.yaml")), "# kiesel agglomerate sub/g.yaml"));

    const std::string scene =
        "simulation: {time_step: 1.0e-6, end_time: 1.0e-3, save_interval: 1.0e-4}\n"
        "materials:\n"
        "  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}\n"
        "  - {name: cement, density: 2000, youngs_modulus: 1.0e8, poisson_ratio: 0.25,\n"
        "     properties: {tensile_strength: 1.0e6, shear_strength: 5.0e5}}\n"
        "particles:\n"
        "  - agglomerate:\n"
        "      file: sub/g.yaml\n"
        "      materials: {particle: glass, glue: cement}\n"
        "      copies: [{position: [0, 0, 0.01], velocity: [0, 0, -2]}]\n";
    const kiesel::Scene s = kiesel::io::parse_scene(scene, "scene.yaml", dir_.string());
    EXPECT_EQ(s.particles.size(), 13u);
    EXPECT_EQ(s.bonds.size(), 36u);

    const auto help = run_kiesel("agglomerate --help", dir_);
    EXPECT_EQ(help.code, 0);
    EXPECT_TRUE(contains(help.out, "Examples:")) << help.out;
    EXPECT_TRUE(contains(help.out, "--max-distance")) << help.out;

    const auto bad = run_kiesel(
        "agglomerate x.yaml --sphere-radius 1e-3 --particle-radius 2e-3 --max-distance 0 --bond-diameter 1e-4", dir_);
    EXPECT_EQ(bad.code, 2);
    EXPECT_TRUE(contains(bad.err, "--particle-radius: --particle-radius 0.002 exceeds --sphere-radius 0.001"))
        << bad.err;
    const auto neither =
        run_kiesel("agglomerate x.yaml --sphere-radius 1e-3 --particle-radius 2e-4 --max-distance 0", dir_);
    EXPECT_EQ(neither.code, 2);
    EXPECT_TRUE(contains(neither.err, "--bond-diameter")) << neither.err;
}

}  // namespace
