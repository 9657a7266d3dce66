// The fragments of a bonded assembly (bond_fragments.hpp): connected components of the active
// particles over the unbroken bonds, and the fragment lines of `kiesel info`.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "kiesel/io/results/bond_fragments.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "results_test_files.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace {

using kiesel::BondSpec;
using kiesel::io::bond_fragments;
using kiesel::io::BondFragments;
using kiesel::testing::contains;

constexpr std::uint32_t kNone = BondFragments::kNone;

// Bonds i-j; the diameter, length and material do not matter to the fragments.
std::vector<BondSpec> bonds_between(const std::vector<std::pair<int, int>>& pairs) {
    std::vector<BondSpec> out;
    for (const auto& [i, j] : pairs) out.push_back(BondSpec{i, j, 1e-3, 2e-3, 0});
    return out;
}

TEST(BondFragments, AChainWithOneBrokenBondIsTwoFragments) {
    // 0-1-2-3-4-5 with bond 2-3 (bond index 2) broken: {0, 1, 2} and {3, 4, 5}.
    const auto bonds = bonds_between({{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
    const std::vector<std::uint8_t> broken = {0, 0, 1, 0, 0};
    const std::vector<std::uint8_t> active(6, 1);
    const BondFragments f = bond_fragments(bonds, broken, active);
    ASSERT_EQ(f.count(), 2u);
    EXPECT_EQ(f.sizes, (std::vector<std::size_t>{3, 3}));
    EXPECT_EQ(f.fragment, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 1}));
    // Unbroken, the chain is one fragment.
    const BondFragments whole = bond_fragments(bonds, std::vector<std::uint8_t>(5, 0), active);
    EXPECT_EQ(whole.sizes, (std::vector<std::size_t>{6}));
}

TEST(BondFragments, ParticlesWithoutBondsAreFragmentsOfTheirOwn) {
    // Bond 1-3 only: {0}, {1, 3}, {2}, numbered by their smallest particle id.
    const auto bonds = bonds_between({{1, 3}});
    const BondFragments f = bond_fragments(bonds, std::vector<std::uint8_t>{0}, std::vector<std::uint8_t>(4, 1));
    EXPECT_EQ(f.sizes, (std::vector<std::size_t>{1, 2, 1}));
    EXPECT_EQ(f.fragment, (std::vector<std::uint32_t>{0, 1, 2, 1}));
    // No bonds at all: every particle alone.
    EXPECT_EQ(bond_fragments({}, {}, std::vector<std::uint8_t>(3, 1)).count(), 3u);
}

TEST(BondFragments, InactiveParticlesBelongToNoFragmentAndJoinNothing) {
    // 0-1-2 with particle 1 inactive (it left the domain): its bonds join nothing, so 0 and 2 are
    // apart, and 1 is in no fragment.
    const auto bonds = bonds_between({{0, 1}, {1, 2}});
    const std::vector<std::uint8_t> active = {1, 0, 1};
    const BondFragments f = bond_fragments(bonds, std::vector<std::uint8_t>{0, 0}, active);
    EXPECT_EQ(f.sizes, (std::vector<std::size_t>{1, 1}));
    EXPECT_EQ(f.fragment, (std::vector<std::uint32_t>{0, kNone, 1}));
    // None active: no fragment.
    EXPECT_EQ(bond_fragments(bonds, std::vector<std::uint8_t>{0, 0}, std::vector<std::uint8_t>(3, 0)).count(), 0u);
}

TEST(BondFragments, ACycleHoldsTogetherWithOneBondBroken) {
    // The ring 0-1-2-3-0: one broken bond leaves a chain (one fragment), two opposite broken bonds
    // (0-1 and 2-3) cut it into {0, 3} and {1, 2}.
    const auto bonds = bonds_between({{0, 1}, {1, 2}, {2, 3}, {0, 3}});
    const std::vector<std::uint8_t> active(4, 1);
    EXPECT_EQ(bond_fragments(bonds, std::vector<std::uint8_t>{1, 0, 0, 0}, active).count(), 1u);
    const BondFragments two = bond_fragments(bonds, std::vector<std::uint8_t>{1, 0, 1, 0}, active);
    EXPECT_EQ(two.sizes, (std::vector<std::size_t>{2, 2}));
    EXPECT_EQ(two.fragment, (std::vector<std::uint32_t>{0, 1, 1, 0}));
    // A second, parallel bond on a pair (generate with overlap: true) keeps it joined when the
    // first breaks.
    const auto doubled = bonds_between({{0, 1}, {0, 1}});
    EXPECT_EQ(bond_fragments(doubled, std::vector<std::uint8_t>{1, 0}, std::vector<std::uint8_t>(2, 1)).count(), 1u);
}

TEST(BondFragments, BondsWithIdsOutOfRangeJoinNothing) {
    // A damaged table (results_check.hpp reports it): the bond 0-7 of a 2-particle file is skipped.
    const auto bonds = bonds_between({{0, 7}, {-1, 1}});
    EXPECT_EQ(bond_fragments(bonds, std::vector<std::uint8_t>{0, 0}, std::vector<std::uint8_t>(2, 1)).count(), 2u);
}

class BondFragmentsInfo : public kiesel::testing::TempDirTest {
protected:
    BondFragmentsInfo() : TempDirTest("bond_fragments") {}
};

TEST_F(BondFragmentsInfo, InfoPrintsTheLastFramesFragments) {
    // tool_scene(5): radius (p + 1) mm, glass (2500 kg/m^3) for even p, steel (7800) for odd.
    // Chain 0-1-2-3-4; at the last frame bond 2-3 is broken and particle 4 inactive:
    // fragments {0, 1, 2} and {3}. The largest's mass is 4/3 pi (1^3 2500 + 2^3 7800 + 3^3 2500)
    // 1e-9 = 5.545958e-4 kg, printed with 4 digits.
    kiesel::Scene scene = kiesel::testing::tool_scene(5);
    scene.bonds = bonds_between({{0, 1}, {1, 2}, {2, 3}, {3, 4}});
    scene.solid_bond = {{"elastic", {}}};
    kiesel::io::ResultsWriter w(path("run.h5"), scene);
    for (std::uint64_t k = 0; k < 2; ++k) {
        kiesel::Frame f = kiesel::testing::tool_frame(scene, k);
        for (std::size_t b = 0; b < scene.bonds.size(); ++b) {
            kiesel::BondState s;
            s.broken = static_cast<std::uint8_t>(k == 1 && b == 2);
            f.bond_state.push_back(s);
            f.bond_force.push_back({});
            f.bond_strain.push_back(0);
        }
        if (k == 1) f.active[4] = 0;
        w.write_frame(f);
    }
    w.close();
    const auto info = kiesel::testing::run_kiesel("info run.h5", dir_);
    ASSERT_EQ(info.code, 0) << info.out << info.err;
    EXPECT_TRUE(contains(info.out, "  bonds:        1 of 4 broken\n")) << info.out;
    EXPECT_TRUE(contains(info.out, "  fragments:    2 (the largest: 3 particles, 0.0005546 kg)\n")) << info.out;
    EXPECT_TRUE(contains(info.out,
                         "    particles   1       2-9     10-99   100-999 >= 1000\n"
                         "    fragments   1       1       0       0       0\n"))
        << info.out;

    // --walls: the wall force per frame (tool_frame gives the floor (0, 0, k) N) and the broken
    // bonds at each frame (0, then 1).
    const auto walls = kiesel::testing::run_kiesel("info --walls run.h5", dir_);
    ASSERT_EQ(walls.code, 0) << walls.out << walls.err;
    EXPECT_TRUE(contains(walls.out, "time_s,step,broken_bonds,floor_fx_N,floor_fy_N,floor_fz_N\n0,0,0,0,0,0\n"))
        << walls.out;
    EXPECT_TRUE(contains(walls.out, ",300,1,0,0,1\n")) << walls.out;
}

}  // namespace
