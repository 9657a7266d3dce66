// The dynamic generator (inflow, sim/inflow.hpp): the requested particles (or bonded
// agglomerates) enter at their steps, clear of every particle and wall, with the same bits on
// every engine, for any thread count, and a run resumed mid-inflow continues bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/geometry/triangle_distance.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

std::size_t active_count(const Frame& f) {
    std::size_t n = 0;
    for (const std::uint8_t a : f.active) n += a;
    return n;
}

// Reserves `count` particles of radius r to 1.4 r for an inflow into the box [lo, hi],
// `per_step` of them every `every` steps from `first_step` on (what the scene reader makes of
// `inflow:`).
void add_inflow(Scene& s, std::size_t count, real r, std::uint64_t first_step, std::uint64_t per_step, const Vec3& lo,
                const Vec3& hi, const Vec3& velocity, std::uint64_t every = 1) {
    InflowSpec f;
    f.name = "feed";
    f.volume.name = "box";
    f.volume.shape = VolumeShape::box;
    f.volume.min = lo;
    f.volume.max = hi;
    f.first = s.particles.size();
    f.seed = 42;
    for (std::size_t k = 0; k < count; ++k) {
        f.steps.push_back(first_step + k / per_step * every);
        s.particles.push_back(sphere(r * (1 + 0.2 * static_cast<real>(k % 3)), (lo + hi) * 0.5, velocity));
    }
    s.inflows.push_back(f);
}

// A pour: a few particles at rest on the floor of a closed box, then 200 particles poured in
// from above, 2 every 5 steps from step 10 on (until step 505), falling at 0.5 m/s onto the
// floor and onto each other.
Scene pour() {
    Scene s = base_scene(1e-5, 1.0);
    s.gravity = {0, 0, -9.81};
    s.materials.push_back(material("glass", 5e7, 0.3, 2500));
    s.interactions.fallback = {0.5, 0.4, 0.02};
    const real r = 1e-3;
    for (int i = 0; i < 4; ++i) s.particles.push_back(sphere(r, {0.004 + 0.003 * i, 0.01, r}, {}));
    s.walls.push_back(wall(geometry::make_box({0, 0, 0}, {0.02, 0.02, 0.06}, true), 0));
    add_inflow(s, 200, r, 10, 2, {0.001, 0.001, 0.004}, {0.019, 0.019, 0.04}, {0, 0, -0.5}, 5);
    return s;
}

Frame run(const Scene& s, sim::Backend b, std::uint64_t steps, int threads) {
    sim::Simulator sim(s, {threads, b});
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    return sim.frame();
}

TEST(Inflow, InsertsExactlyTheScheduledParticlesAtTheirSteps) {
    const Scene s = pour();
    sim::Simulator sim(s, options(2));
    EXPECT_EQ(active_count(sim.frame()), 4u);
    EXPECT_EQ(sim.stats().active_particles, 4u);
    // Before step k starts, the particles of steps < k are in: 2 at steps 10, 15, ..., 505.
    for (std::uint64_t k = 0; k < 530; ++k) {
        const std::size_t expected =
            4 + 2 * static_cast<std::size_t>(k > 10 ? std::min<std::uint64_t>((k - 11) / 5 + 1, 100) : 0);
        ASSERT_EQ(active_count(sim.frame()), expected) << "before step " << k;
        ASSERT_EQ(sim.stats().active_particles, expected) << "before step " << k;
        sim.step();
    }
    EXPECT_EQ(active_count(sim.frame()), 204u);
    EXPECT_EQ(sim.stats().lost_particles, 0u);
}

// Without gravity or velocity nothing moves once placed: the final positions are those of the
// insertion, and no two spheres and no sphere and wall may overlap (exactly: d >= r_i + r_j).
// 150 particles of radius 1-1.4 mm in a 24 x 24 x 12 mm box (solid fraction 0.17, half the
// jamming limit of random sequential addition there) through which a wall plane cuts: the
// tries must avoid both.
TEST(Inflow, PlacesParticlesClearOfParticlesAndWalls) {
    Scene s = base_scene(1e-5, 1.0);
    s.materials.push_back(material("glass", 5e7, 0.3, 2500));
    const Vec3 lo{0, 0, 0}, hi{0.024, 0.024, 0.012};
    for (int i = 0; i < 5; ++i) {  // 2 mm above the plane, which is 1.04 of that below them
        const real x = 0.004 * (i + 1);
        s.particles.push_back(sphere(1e-3, {x, 0.012, 0.006 + 0.3 * (x - 0.012) + 2e-3}, {}));
    }
    geometry::TriangleMesh plane = fan_plane(0.05, 0);
    for (Vec3& v : plane.vertices) v = {v.x + 0.012, v.y + 0.012, 0.006 + 0.3 * v.x};  // tilted, through the box
    s.walls.push_back(wall(plane, 0));
    add_inflow(s, 150, 1e-3, 1, 50, lo, hi, {});
    sim::Simulator sim(s, options(2));
    for (int k = 0; k < 6; ++k) {
        sim.step();
        EXPECT_EQ(sim.stats().contacts_pp, 0u) << "step " << k;
        EXPECT_EQ(sim.stats().contacts_pw, 0u) << "step " << k;
    }
    const Frame f = sim.frame();
    ASSERT_EQ(active_count(f), 155u);
    const std::size_t n = s.particles.size();
    for (std::size_t i = 0; i < n; ++i) {
        const real ri = s.particles[i].radius;
        for (std::size_t j = i + 1; j < n; ++j)
            ASSERT_GE(norm(f.position[i] - f.position[j]), ri + s.particles[j].radius) << i << " " << j;
        const auto& v = s.walls[0].mesh.vertices;
        for (const auto& t : s.walls[0].mesh.triangles)
            ASSERT_GE(norm(f.position[i] -
                           geometry::closest_point_on_triangle(f.position[i], v[t[0]], v[t[1]], v[t[2]]).point),
                      ri)
                << i;
        if (i >= 5)
            for (int a = 0; a < 3; ++a) {  // the whole sphere inside the volume
                ASSERT_GE(f.position[i][a] - ri, lo[a]) << i;
                ASSERT_LE(f.position[i][a] + ri, hi[a]) << i;
            }
    }
}

TEST(Inflow, SameBitsForAnyThreadCountAndOnBothEngines) {
    const Scene s = pour();
    const std::uint64_t steps = 800;  // the inflow ends at step 505; contacts and walls act
    const Frame a = run(s, test_backend(), steps, 1);
    const Frame b = run(s, test_backend(), steps, 2);
    ASSERT_EQ(active_count(a), 204u);
    ASSERT_GT(a.contacts_pw, 0u);
    expect_same_frame(a, b);
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA contracts to FMA: not bitwise the CPU";
    const sim::Backend other = test_backend() == sim::Backend::Cpu ? sim::Backend::DeviceHost : sim::Backend::Cpu;
    expect_same_frame(a, run(s, other, steps, 2));
}

TEST(Inflow, ResumedMidInflowIsBitwiseTheUninterruptedRun) {
    const Scene s = pour();
    const Frame whole = run(s, test_backend(), 700, 2);
    sim::Simulator first(s, options(2));
    for (int k = 0; k < 255; ++k) first.step();  // steps 10, ..., 250 inserted: 49 batches
    const Frame saved = first.frame();
    ASSERT_EQ(active_count(saved), 4u + 2 * 49);
    sim::Simulator resumed(s, options(1), saved);
    EXPECT_EQ(resumed.stats().active_particles, 4u + 2 * 49);
    EXPECT_EQ(resumed.stats().lost_particles, 0u);
    while (resumed.step_count() < 700) resumed.step();
    expect_same_frame(resumed.frame(), whole);
}

// The scene syntax end to end: a rate inflow into a cylinder and a total inflow into a sphere,
// without gravity or velocity (nothing moves once placed). At the end exactly the requested
// numbers are in: floor(rate x duration) = 2000 / s x 0.01 s = 20 and total = 30, each wholly
// inside its volume and touching no other.
TEST(Inflow, SceneInflowsInsertTheRequestedNumbersInsideTheirVolumes) {
    const std::string text =
        "simulation: {time_step: 1.0e-5, end_time: 0.012, save_interval: 0.01, seed: 5}\n"
        "gravity: [0, 0, 0]\n"
        "materials:\n"
        "  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}\n"
        "volumes:\n"
        "  - {name: can, cylinder: {base: [0, 0, 0], axis: [1, 1, 0], radius: 0.006, height: 0.02}}\n"
        "  - {name: ball, sphere: {center: [0.05, 0, 0], radius: 0.008}}\n"
        "mixtures:\n"
        "  - name: beads\n"
        "    components:\n"
        "      - {material: glass, size: {distribution: normal, mean: 2.0e-3, std_dev: 0.3e-3, min: 1.4e-3, max: "
        "2.6e-3}}\n"
        "inflow:\n"
        "  - {name: by_rate, volume: can, mixture: beads, start: 0.001, end: 0.011, rate: 2000}\n"
        "  - {name: by_total, volume: ball, mixture: beads, start: 0.002, end: 0.004, total: 30}\n";
    const Scene s = io::parse_scene(text, "inflow.yaml", "");
    ASSERT_EQ(s.inflows.size(), 2u);
    ASSERT_EQ(s.inflows[0].count(), 20u);
    ASSERT_EQ(s.inflows[1].count(), 30u);
    sim::Simulator sim(s, options(2));
    sim.advance_to(s.end_time);
    const Frame f = sim.frame();
    ASSERT_EQ(active_count(f), 50u);
    EXPECT_EQ(f.contacts_pp, 0u);
    const Vec3 axis = Vec3{1, 1, 0} / std::sqrt(2.0);
    for (std::size_t i = 0; i < 50; ++i) {
        const real r = s.particles[i].radius;
        if (i < 20) {  // in the cylinder: 0 <= h - r, h + r <= height, radial distance + r <= radius
            const real h = dot(f.position[i], axis);
            EXPECT_GE(h - r, 0) << i;
            EXPECT_LE(h + r, 0.02) << i;
            EXPECT_LE(norm(f.position[i] - axis * h) + r, 0.006 * (1 + 1e-12)) << i;
        } else {
            EXPECT_LE(norm(f.position[i] - Vec3{0.05, 0, 0}) + r, 0.008 * (1 + 1e-12)) << i;
        }
        for (std::size_t j = i + 1; j < 50; ++j)
            EXPECT_GE(norm(f.position[i] - f.position[j]), r + s.particles[j].radius) << i << " " << j;
    }
}

TEST(Inflow, AVolumeTooFullStopsTheRunSayingSo) {
    Scene s = base_scene(1e-5, 1.0);
    s.materials.push_back(material("glass", 5e7, 0.3, 2500));
    add_inflow(s, 200, 1e-3, 0, 200, {0, 0, 0}, {0.006, 0.006, 0.006}, {});  // room for a few dozen
    sim::Simulator sim(s, options(1));
    try {
        sim.step();
        FAIL() << "expected a SimulationError";
    } catch (const SimulationError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("inflow 'feed'"), std::string::npos) << m;
        EXPECT_NE(m.find("of the 200 particles due"), std::string::npos) << m;
        EXPECT_NE(m.find("too full"), std::string::npos) << m;
    }
}

// ---- inflows of agglomerates -------------------------------------------------------------

// A granule like that of docs/scene.md: three 1 mm beads in a row along x and a 0.5 mm bead
// (contact radius 0.55 mm) beside the first, overlapping it by 0.05 mm (0.1 mm in contact radii:
// an internal overlap, which the placement allows); bonds 0-1 and 1-2 with the file's initial
// length (the centre distance, 2 mm), bond 0-3 without (then the centre distance in the file's
// frame, 1.45 mm).
constexpr const char* kGranule =
    "particles:\n"
    "  - {position: [0, 0, 0], radius: 1.0e-3, material: core}\n"
    "  - {position: [2.0e-3, 0, 0], radius: 1.0e-3, material: core}\n"
    "  - {position: [4.0e-3, 0, 0], radius: 1.0e-3, material: core}\n"
    "  - {position: [0, 1.45e-3, 0], radius: 0.5e-3, contact_radius: 0.55e-3, material: shell}\n"
    "bonds:\n"
    "  - {particles: [0, 1], diameter: 1.0e-3, material: glue, initial_length: 2.0e-3}\n"
    "  - {particles: [1, 2], diameter: 1.0e-3, material: glue, initial_length: 2.0e-3}\n"
    "  - {particles: [0, 3], diameter: 0.5e-3, material: glue}\n";
const Vec3 kGranuleAt[4] = {{0, 0, 0}, {2.0e-3, 0, 0}, {4.0e-3, 0, 0}, {0, 1.45e-3, 0}};

// A scene reading the granule from a file in a fresh directory (removed with the object).
class GranuleScene {
public:
    explicit GranuleScene(const std::string& rest) {
        dir_ =
            std::filesystem::temp_directory_path() / ("kiesel_agg_inflow_" + std::to_string(::getpid()) + "_" +
                                                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir_);
        std::ofstream(dir_ / "granule.yaml") << kGranule;
        scene_ = io::parse_scene(
            "materials:\n"
            "  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}\n"
            "  - {name: binder, density: 1500, youngs_modulus: 5.0e7, poisson_ratio: 0.3,\n"
            "     properties: {tensile_strength: 1.0e7, shear_strength: 1.0e7}}\n"
            "interactions:\n"
            "  default: {restitution: 0.5, sliding_friction: 0.4, rolling_friction: 0.0}\n"
            "models: {solid_bond: elastic}\n" +
                rest,
            (dir_ / "scene.yaml").string(), dir_.string());
    }
    ~GranuleScene() { std::filesystem::remove_all(dir_); }
    const Scene& scene() const { return scene_; }

private:
    std::filesystem::path dir_;
    Scene scene_;
};

const std::string kGranuleInflow =
    "    agglomerate: {file: granule.yaml, materials: {core: glass, shell: glass, glue: binder}}\n";

real contact_radius(const ParticleInit& p) { return std::max(p.radius, p.contact_radius); }

// 24 granules (8 a step at steps 0, 1 and 2) into a 20 mm box through which a tilted wall plane
// cuts and in which three beads rest, without gravity or velocity (nothing moves once placed, to
// rounding). Exactly 8 granules enter at each step; each is the file's rigid body turned by its
// orientation R (x_k - x_0 = R (p_k - p_0) to 1e-12 of its size), every bond is intact with its
// initial length equal to the placed centre distance (to 1e-12 relative: the file's 2 mm, or the
// 1.45 mm of the file's frame), every particle lies wholly inside the box, and no two particles
// of different granules or of a granule and a bead overlap (d >= sum of contact radii), nor a
// particle and the plane (distance >= radius). Only the granule's own 0-3 pair overlaps.
TEST(AgglomerateInflow, InsertsWholeAgglomeratesClearOfParticlesAndWallsInsideTheVolume) {
    const GranuleScene g(
        "simulation: {time_step: 1.0e-6, end_time: 1.0e-4, save_interval: 1.0e-5, seed: 11}\n"
        "gravity: [0, 0, 0]\n"
        "particles:\n"
        "  - list: {material: glass, radius: 1.0e-3, items: [{position: [0.004, 0.01, 0.0085]},\n"
        "           {position: [0.01, 0.01, 0.0085]}, {position: [0.016, 0.01, 0.0085]}]}\n"
        "volumes:\n"
        "  - {name: feed, box: {min: [0, 0, 0], max: [0.02, 0.02, 0.02]}}\n"
        "walls:\n"
        "  - {name: slope, material: glass, plane: {center: [0.01, 0.01, 0.006], normal: [0, 0, 1], size: 0.06}}\n"
        "inflow:\n"
        "  - name: granules\n"
        "    volume: feed\n" +
        kGranuleInflow +
        "    start: 0\n"
        "    end: 3.0e-6\n"
        "    per_step: 8\n");
    const Scene& s = g.scene();
    ASSERT_EQ(s.inflows.size(), 1u);
    const InflowSpec& f = s.inflows[0];
    ASSERT_EQ(f.count(), 24u);
    ASSERT_EQ(s.particles.size(), 3u + 24 * 4);
    ASSERT_EQ(s.bonds.size(), 24u * 3);
    sim::Simulator sim(s, options(2));
    for (std::size_t k = 0; k < 4; ++k) {
        ASSERT_EQ(active_count(sim.frame()), 3 + 32 * std::min<std::size_t>(k, 3)) << "before step " << k;
        ASSERT_EQ(sim.stats().active_particles, 3 + 32 * std::min<std::size_t>(k, 3)) << "before step " << k;
        sim.step();
    }
    const Frame fr = sim.frame();
    EXPECT_EQ(sim.stats().contacts_pw, 0u);
    EXPECT_EQ(sim.stats().broken_bonds, 0u);
    ASSERT_EQ(fr.bond_state.size(), s.bonds.size());
    for (std::size_t b = 0; b < s.bonds.size(); ++b) {
        const BondSpec& bs = s.bonds[b];
        EXPECT_EQ(fr.bond_state[b].broken, 0) << b;
        const real file_length = b % 3 == 2 ? 1.45e-3 : 2.0e-3;
        EXPECT_NEAR(bs.initial_length, file_length, 1e-12 * file_length) << b;
        const real d = norm(fr.position[static_cast<std::size_t>(bs.i)] - fr.position[static_cast<std::size_t>(bs.j)]);
        EXPECT_NEAR(d / bs.initial_length, 1.0, 1e-12) << b;
        // The state is new at the placed ends: the axis from j to i.
        EXPECT_NEAR(
            norm(fr.bond_state[b].axis -
                 (fr.position[static_cast<std::size_t>(bs.i)] - fr.position[static_cast<std::size_t>(bs.j)]) / d),
            0.0, 1e-9)
            << b;
    }
    const std::size_t n = s.particles.size();
    Quat first_q;
    for (std::size_t a = 0; a < 24; ++a) {
        const std::size_t p0 = f.first + 4 * a;
        const Quat q = fr.orientation[p0];
        if (a == 0) first_q = q;
        for (std::size_t m = 0; m < 4; ++m) {
            // One orientation for the whole body (to rounding: the steps since turn each by ~0).
            const Quat qm = fr.orientation[p0 + m];
            EXPECT_NEAR(std::abs(qm.w - q.w) + std::abs(qm.x - q.x) + std::abs(qm.y - q.y) + std::abs(qm.z - q.z), 0,
                        1e-12)
                << a << " " << m;
            const Vec3 expected = rotate(q, kGranuleAt[m] - kGranuleAt[0]);
            EXPECT_LE(norm(fr.position[p0 + m] - fr.position[p0] - expected), 1e-12 * 4e-3) << a << " " << m;
        }
        if (a > 0) {
            EXPECT_NE(q.w, first_q.w) << a;  // turned at random
        }
    }
    const auto& v = s.walls[0].mesh.vertices;
    for (std::size_t i = 0; i < n; ++i) {
        const real ri = contact_radius(s.particles[i]);
        for (std::size_t j = i + 1; j < n; ++j) {
            const bool same_granule = i >= f.first && (i - f.first) / 4 == (j - f.first) / 4;
            if (same_granule) continue;
            ASSERT_GE(norm(fr.position[i] - fr.position[j]), (ri + contact_radius(s.particles[j])) * (1 - 1e-12))
                << i << " " << j;
        }
        for (const auto& t : s.walls[0].mesh.triangles)
            ASSERT_GE(norm(fr.position[i] -
                           geometry::closest_point_on_triangle(fr.position[i], v[t[0]], v[t[1]], v[t[2]]).point),
                      s.particles[i].radius * (1 - 1e-12))
                << i;
        if (i >= f.first)
            for (int a = 0; a < 3; ++a) {
                ASSERT_GE(fr.position[i][a] - ri, -1e-15) << i;
                ASSERT_LE(fr.position[i][a] + ri, 0.02 + 1e-15) << i;
            }
    }
}

// A pour of 12 spinning granules onto a floor, thrown down at 2 m/s with a random spread, so
// that contacts, wall contacts and bond loads act: a granule enters every 16-17 steps until step
// 184. The same bits on 1 and 2 threads and on both engines, and a run cut at step 100 (6
// granules in) and resumed ends with the whole run's bits, bonds included.
const std::string kGranulePour =
    "simulation: {time_step: 1.0e-6, end_time: 1.0e-3, save_interval: 1.0e-4, seed: 5}\n"
    "gravity: [0, 0, -9.81]\n"
    "volumes:\n"
    "  - {name: feed, box: {min: [0, 0, 0], max: [0.016, 0.016, 0.006]}}\n"
    "walls:\n"
    "  - {name: floor, material: glass, plane: {center: [0.008, 0.008, 0], normal: [0, 0, 1], size: 0.05}}\n"
    "inflow:\n"
    "  - name: granules\n"
    "    volume: feed\n" +
    kGranuleInflow +
    "    start: 0\n"
    "    end: 2.0e-4\n"
    "    total: 12\n"
    "    velocity: {mean: [0, 0, -2], spread: 0.5}\n"
    "    angular_velocity: [0, 0, 100]\n";

void expect_same_bonds(const Frame& a, const Frame& b) {
    ASSERT_EQ(a.bond_state.size(), b.bond_state.size());
    for (std::size_t k = 0; k < a.bond_state.size(); ++k) {
        const BondState &x = a.bond_state[k], &y = b.bond_state[k];
        EXPECT_TRUE(x.tangential_displacement == y.tangential_displacement && x.torsion_moment == y.torsion_moment &&
                    x.bending_moment == y.bending_moment && x.axis == y.axis && x.broken == y.broken)
            << "bond " << k;
    }
    EXPECT_TRUE(same_bits(a.bond_force, b.bond_force));
    EXPECT_TRUE(same_bits(a.bond_strain, b.bond_strain));
}

TEST(AgglomerateInflow, SameBitsForAnyThreadCountAndBothEnginesAndResumedAcrossAnInsertion) {
    const GranuleScene g(kGranulePour);
    const Scene& s = g.scene();
    const std::uint64_t steps = 600;
    const Frame a = run(s, test_backend(), steps, 1);
    ASSERT_EQ(active_count(a), 48u);
    ASSERT_GT(a.contacts_pw, 0u);  // the granules reached the floor
    {
        const Frame b = run(s, test_backend(), steps, 2);
        expect_same_frame(a, b);
        expect_same_bonds(a, b);
    }
    sim::Simulator first(s, options(2));
    for (int k = 0; k < 100; ++k) first.step();  // granules of steps 0, 17, ..., 84 in: 6
    const Frame saved = first.frame();
    ASSERT_EQ(active_count(saved), 24u);
    sim::Simulator resumed(s, options(1), saved);
    EXPECT_EQ(resumed.stats().active_particles, 24u);
    EXPECT_EQ(resumed.stats().lost_particles, 0u);
    while (resumed.step_count() < steps) resumed.step();
    expect_same_frame(resumed.frame(), a);
    expect_same_bonds(resumed.frame(), a);
    if (test_backend() == sim::Backend::Cuda) GTEST_SKIP() << "CUDA contracts to FMA: not bitwise the CPU";
    const sim::Backend other = test_backend() == sim::Backend::Cpu ? sim::Backend::DeviceHost : sim::Backend::Cpu;
    const Frame c = run(s, other, steps, 2);
    expect_same_frame(a, c);
    expect_same_bonds(a, c);
}

// A bond whose particles wait for their step does nothing: before a granule enters, its bonds
// carry no force, are not broken, and keep the state they were reserved with.
TEST(AgglomerateInflow, BondsOfWaitingAgglomeratesExertNothing) {
    const GranuleScene g(kGranulePour);
    const Scene& s = g.scene();
    sim::Simulator sim(s, options(2));
    for (int k = 0; k < 50; ++k) sim.step();  // granules of steps 0, 17 and 34 in
    const Frame f = sim.frame();
    const std::size_t in = 3 * 3;  // their bonds
    for (std::size_t b = 0; b < s.bonds.size(); ++b) {
        const bool waiting = b >= in;
        EXPECT_EQ(f.active[static_cast<std::size_t>(s.bonds[b].i)], waiting ? 0 : 1) << b;
        if (waiting) {
            EXPECT_EQ(f.bond_state[b].broken, 0) << b;
            EXPECT_EQ(f.bond_force[b], Vec3{}) << b;
            EXPECT_EQ(f.bond_strain[b], 0.0) << b;
            EXPECT_EQ(f.bond_state[b].tangential_displacement, Vec3{}) << b;
        } else {
            EXPECT_NE(f.bond_force[b], Vec3{}) << b;  // spinning at 100 rad/s: loaded
        }
    }
}

TEST(AgglomerateInflow, AVolumeTooFullStopsTheRunSayingSo) {
    const GranuleScene g(
        "simulation: {time_step: 1.0e-6, end_time: 1.0e-4, save_interval: 1.0e-5}\n"
        "volumes:\n"
        "  - {name: feed, box: {min: [0, 0, 0], max: [0.008, 0.008, 0.008]}}\n"
        "inflow:\n"
        "  - name: granules\n"
        "    volume: feed\n" +
        kGranuleInflow + "    total: 100\n    max_tries: 200\n");
    sim::Simulator sim(g.scene(), options(1));
    try {
        sim.step();
        FAIL() << "expected a SimulationError";
    } catch (const SimulationError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("inflow 'granules'"), std::string::npos) << m;
        EXPECT_NE(m.find("of the 100 agglomerates due"), std::string::npos) << m;
        EXPECT_NE(m.find("too full"), std::string::npos) << m;
    }
}

}  // namespace
