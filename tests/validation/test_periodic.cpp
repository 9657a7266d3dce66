// Periodic boundaries on every backend: a particle crossing a face keeps its momentum, contacts
// across a face give the forces of the same contacts inside the box, Lees-Edwards faces keep the
// imposed shear profile of a dilute gas, and periodic runs keep the bit-for-bit promises (engines,
// thread counts, --resume across wraps, with a moving box and with sliding faces).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "bond_cases.hpp"
#include "kiesel/sim/box_motion.hpp"
#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

Domain periodic_domain(Vec3 lo, Vec3 hi, bool px, bool py, bool pz) {
    Domain d;
    d.enabled = true;
    d.min = lo;
    d.max = hi;
    d.periodic = {px, py, pz};
    return d;
}

Frame run(const Scene& s, std::uint64_t steps, int threads = 1, sim::Backend b = test_backend()) {
    sim::Simulator sim(s, {threads, b});
    for (std::uint64_t k = 0; k < steps; ++k) sim.step();
    return sim.frame();
}

// One free particle crossing the faces of a periodic box along (1, -2, 3) m/s: it keeps its
// velocity to the bit (no force acts; a static face changes nothing), ends inside the box, and
// its displacement is the distance travelled, v t (to rounding of the sum of the drifts).
TEST(Periodic, ParticleCrossingEachFaceKeepsItsMomentum) {
    Scene s = base_scene(1e-5, 1.0);
    s.materials.push_back(material("m", 1e7, 0.3, 2500));
    s.domain = periodic_domain({-5e-3, -5e-3, -5e-3}, {5e-3, 5e-3, 5e-3}, true, true, true);
    const Vec3 v{1, -2, 3};
    s.particles.push_back(sphere(0.5e-3, {4e-3, -4e-3, 2e-3}, v));
    const std::uint64_t steps = 1000;  // 10 ms: 10, 20 and 30 mm, crossing each face one to three times
    const Frame f = run(s, steps);
    ASSERT_EQ(f.active[0], 1);
    EXPECT_EQ(std::memcmp(&f.velocity[0], &v, sizeof(Vec3)), 0) << "the momentum changed at a face";
    for (int a = 0; a < 3; ++a) {
        EXPECT_GE(f.position[0][a], -5e-3);
        EXPECT_LT(f.position[0][a], 5e-3);
        EXPECT_NEAR(f.displacement[0][a], v[a] * steps * 1e-5, 1e-14) << "axis " << a;
    }
    // The unwrapped position differs from the wrapped one by whole box lengths (10 mm).
    const Vec3 unwrapped = s.particles[0].position + f.displacement[0];
    for (int a = 0; a < 3; ++a) {
        const real images = (unwrapped[a] - f.position[0][a]) / 10e-3;
        EXPECT_NEAR(images, std::round(images), 1e-9);
        EXPECT_GE(std::abs(std::round(images)), 1.0) << "axis " << a << " was never crossed";
    }
}

// A cluster of 4 x 4 x 4 spheres overlapping by 6 % of their radius, with random motion and spin.
Scene cluster_scene(const Vec3& shift) {
    Scene s = base_scene(2e-6, 1.0);
    s.materials.push_back(material("m", 5e7, 0.3, 2500));
    s.interactions.fallback = {0.5, 0.5, 0.05};
    s.domain = periodic_domain({0, 0, 0}, {10e-3, 9e-3, 11e-3}, true, true, true);
    std::mt19937_64 rng(5);
    auto u = [&] { return uniform01(rng); };
    const real d = 0.97e-3;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                const Vec3 x{3.6e-3 + i * d, 3.1e-3 + j * d, 3.7e-3 + k * d};
                s.particles.push_back(
                    sphere(0.5e-3, x + shift, {0.02 * (u() - 0.5), 0.02 * (u() - 0.5), 0.02 * (u() - 0.5)}));
                s.particles.back().angular_velocity = {20 * (u() - 0.5), 20 * (u() - 0.5), 20 * (u() - 0.5)};
            }
    return s;
}

// The cluster in the middle of the box, and the same cluster shifted by a fraction of the box
// so that it straddles the faces of all three axes: the same contacts, the same forces to
// rounding (1e-9 of the largest force: the positions differ by the shift in their last bits),
// the same motion.
TEST(Periodic, ContactForcesAcrossFacesAreThoseWithoutTheFace) {
    const Vec3 shift{0.5 * 10e-3, 0.45 * 9e-3, 0.55 * 11e-3};
    const Scene inside = cluster_scene({});
    const Scene across = cluster_scene(shift);
    const std::uint64_t steps = 20;  // 40 us: the cluster is still in contact (it flies apart by 60 us)
    const Frame a = run(inside, steps), b = run(across, steps);
    ASSERT_GT(a.contacts_pp, 100u) << "the cluster must be in contact";
    EXPECT_EQ(a.contacts_pp, b.contacts_pp);
    real fmax = 0;
    for (const Vec3& f : a.force) fmax = std::max(fmax, norm(f));
    ASSERT_GT(fmax, 1e-3);
    const PeriodicBox box = sim::box_at(inside.domain, 0);
    int straddling = 0;
    for (std::size_t i = 0; i < a.force.size(); ++i) {
        EXPECT_LE(norm(a.force[i] - b.force[i]), 1e-9 * fmax) << "particle " << i;
        EXPECT_LE(norm(a.torque[i] - b.torque[i]), 1e-9 * fmax * 1e-3) << "particle " << i;
        EXPECT_LE(norm(a.velocity[i] - b.velocity[i]), 1e-9) << "particle " << i;
        EXPECT_LE(norm(box.minimum_image(b.position[i], a.position[i] + shift)), 1e-12) << "particle " << i;
        EXPECT_LE(norm(a.displacement[i] - b.displacement[i]), 1e-12) << "particle " << i;
        straddling += norm(b.position[i] - (a.position[i] + shift)) > 1e-3 ? 1 : 0;
    }
    EXPECT_GT(straddling, 20) << "the shifted cluster must lie across the faces";
}

// A gas of spheres with some bonds (one of them across a face) in a periodic box: static,
// shrinking (a periodic compaction) or sheared by Lees-Edwards faces.
Scene gas_scene(int variant) {
    Scene s = base_scene(5e-6, 1.0);
    s.materials.push_back(material("m", 1e7, 0.3, 2500));
    s.materials.push_back(bond_material(1e7, 0.3, 1e9, 1e9));
    s.interactions.fallback = {0.7, 0.4, 0.02};
    s.detection.auto_skin = true;
    const real l = 8e-3;
    s.domain = periodic_domain({0, 0, 0}, {l, l, l}, true, variant != 1, true);
    if (variant == 1) s.domain.strain_rate = {-2, 0, -1};  // x and z shrink, y is bounded (open)
    if (variant == 2) {
        s.domain.shear_axis = 0;
        s.domain.gradient_axis = 2;
        s.domain.shear_rate = 50;
    }
    std::mt19937_64 rng(9);
    auto u = [&] { return uniform01(rng); };
    const int m = 6;
    const real h = l / m;
    for (int k = 0; k < m; ++k)
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i)
                s.particles.push_back(sphere(0.4e-3 + 0.1e-3 * u(), {(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h},
                                             {0.6 * (u() - 0.5), 0.6 * (u() - 0.5), 0.6 * (u() - 0.5)}));
    // Bonds: neighbours along x, and one across the x face (i = m - 1 to i = 0 of a row).
    s.solid_bond = {{"elastic", {}}};
    for (int b = 0; b < 10; ++b) {
        const int p = b * m + b % (m - 1);  // row b, a particle with a right-hand neighbour
        s.bonds.push_back(bond(p, p + 1, 0.3e-3, h, 1));
    }
    s.bonds.push_back(bond(m * m + 0, m * m + m - 1, 0.3e-3, h, 1));  // across the x face
    return s;
}

// Wraps have happened when some displacement is not the plain difference of the positions.
std::size_t wrapped_particles(const Scene& s, const Frame& f) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < f.position.size(); ++i)
        if (norm(s.particles[i].position + f.displacement[i] - f.position[i]) > 1e-3) ++n;
    return n;
}

class PeriodicBits : public ::testing::TestWithParam<int> {};

TEST_P(PeriodicBits, EnginesThreadsAndResumeAcrossWrapsGiveTheSameBits) {
    const Scene s = gas_scene(GetParam());
    const std::uint64_t steps = 1200, cut = 700;
    const Frame one = run(s, steps, 1);
    ASSERT_GT(wrapped_particles(s, one), 20u) << "particles must cross the faces";
    ASSERT_GT(one.contacts_pp, 0u);
    EXPECT_EQ(one.broken_bond_count(), 0u);
    expect_same_frame(one, run(s, steps, 2), "1 vs 2 threads");
    const sim::Backend other = test_backend() == sim::Backend::Cpu ? sim::Backend::DeviceHost : sim::Backend::Cpu;
    expect_same_frame(one, run(s, steps, 2, other), "cpu vs device-host");
    sim::Simulator first(s, options(1));
    for (std::uint64_t k = 0; k < cut; ++k) first.step();
    const Frame saved = first.frame();
    ASSERT_GT(wrapped_particles(s, saved), 5u) << "the resume must come after wraps";
    sim::Simulator resumed(s, options(2), saved);
    while (resumed.step_count() < steps) resumed.step();
    expect_same_frame(one, resumed.frame(), "resumed");
}

INSTANTIATE_TEST_SUITE_P(StaticShrinkingSheared, PeriodicBits, ::testing::Values(0, 1, 2));

// A periodic compaction: the x and z lengths shrink at -2 and -1 1/s; every particle stays in
// the closed-form box, and the gas is pushed together (more contacts than in the static box).
TEST(Periodic, ShrinkingBoxCompactsAndHoldsTheParticles) {
    const Scene s = gas_scene(1);
    const std::uint64_t steps = 4000;  // 20 ms: x to 96 %, z to 98 % of its length
    const Frame f = run(s, steps, 2);
    const PeriodicBox box = sim::box_at(s.domain, f.time);
    EXPECT_NEAR(box.length.x, 8e-3 * (1 - 2 * f.time), 1e-15);
    for (std::size_t i = 0; i < f.position.size(); ++i) {
        if (!f.active[i]) continue;
        for (int a : {0, 2}) {
            EXPECT_GE(f.position[i][a], box.lo[a]) << i;
            EXPECT_LE(f.position[i][a], box.lo[a] + box.length[a]) << i;
        }
    }
}

// Lees-Edwards faces in a dilute gas (solid fraction 0.10, restitution 0.9): the mean velocity
// along the shear axis is the imposed profile shear_rate (z - z_centre). The gas starts on that
// profile with a thermal spread (uniform, +-0.1 m/s) and runs for 100 ms, a few collision times,
// in which about a sixth of the particles cross the gradient faces: without the image shifts of
// position and velocity at the sliding faces, each crossing brings the velocity of the other face
// (+-0.16 m/s where the profile wants -+0.16) and the slope falls well below the imposed one. The
// least-squares slope over the last 40 ms (11 snapshots of 200 particles, a statistical spread of
// about 3 %) is held within 10 % of the shear rate, the mean within 5 % of the faces' relative speed.
TEST(Periodic, LeesEdwardsGivesTheImposedMeanVelocityProfile) {
    Scene s = base_scene(2e-5, 1.0);
    s.materials.push_back(material("m", 1e6, 0.3, 2500));  // Rayleigh time 1.4e-4 s
    s.interactions.fallback = {0.9, 0.3, 0.0};
    s.detection.auto_skin = true;
    const real lx = 16e-3, ly = 4e-3, lz = 16e-3, shear_rate = 20;
    s.domain = periodic_domain({0, 0, 0}, {lx, ly, lz}, true, true, true);
    s.domain.shear_axis = 0;
    s.domain.gradient_axis = 2;
    s.domain.shear_rate = shear_rate;
    std::mt19937_64 rng(21);
    auto u = [&] { return uniform01(rng); };
    const int nx = 10, ny = 2, nz = 10;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Vec3 x{(i + 0.5) * lx / nx, (j + 0.5) * ly / ny, (k + 0.5) * lz / nz};
                const Vec3 thermal{0.2 * (u() - 0.5), 0.2 * (u() - 0.5), 0.2 * (u() - 0.5)};
                s.particles.push_back(sphere(0.5e-3, x, thermal + Vec3{shear_rate * (x.z - 0.5 * lz), 0, 0}));
            }
    sim::Simulator sim(s, options(1));
    real sxx = 0, sxy = 0, sx = 0, sy = 0;
    std::size_t n = 0, crossed = 0;
    for (int k = 1; k <= 5000; ++k) {
        sim.step();
        if (k >= 3000 && k % 200 == 0) {
            const Frame f = sim.frame();
            for (std::size_t i = 0; i < f.position.size(); ++i) {
                const real z = f.position[i].z - 0.5 * lz, v = f.velocity[i].x;
                sxx += z * z;
                sxy += z * v;
                sx += z;
                sy += v;
                ++n;
                if (k == 5000)
                    crossed +=
                        std::abs(s.particles[i].position.z + f.displacement[i].z - f.position[i].z) > 0.5 * lz ? 1 : 0;
            }
        }
    }
    EXPECT_GT(crossed, 20u) << "particles must have crossed the sliding faces";
    const real mean_z = sx / n, mean_v = sy / n;
    const real slope = (sxy / n - mean_z * mean_v) / (sxx / n - mean_z * mean_z);
    EXPECT_NEAR(slope, shear_rate, 0.1 * shear_rate);
    EXPECT_NEAR(mean_v - slope * mean_z, 0, 0.05 * shear_rate * lz);
}

// ---- walls across periodic faces --------------------------------------------------------------

// A rectangle z = z0 over [x0, x1] x [y0, y1] as two triangles (normal +z), split along the
// diagonal from (x0, y0) to (x1, y1).
WallSpec rectangle(real x0, real x1, real y0, real y1, real z0, const std::string& name) {
    geometry::TriangleMesh m;
    m.vertices = {{x0, y0, z0}, {x1, y0, z0}, {x1, y1, z0}, {x0, y1, z0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    WallSpec w = wall(m, 0);
    w.name = name;
    return w;
}

// A bead (R = 1 mm) rolling at 0.3 m/s along x on a floor tilted by gravity (g_x = 1 m/s^2, so
// that static friction, 2/7 m g_x, loads the tangential spring: the bead rolls without slipping,
// as tan = 0.1 < 7/2 mu), starting at its resting overlap (Hertz: 4/3 E* sqrt(R) d^1.5 = m g gives
// d = 0.58 um). Periodic: the box is periodic along x with length 10 mm and the floor spans
// exactly that period, so the bead crosses the face at x = 10 mm after about 3.3 ms (step 1650).
// Open: the same bead on a floor 100 mm long.
Scene sliding_scene(bool periodic) {
    Scene s = base_scene(2e-6, 1.0);
    s.gravity = {1, 0, -9.81};
    s.materials.push_back(material("m", 1e7, 0.3, 2500));
    s.interactions.fallback = {0.5, 0.3, 0.0};
    const real l = 10e-3;
    if (periodic) {
        s.domain = periodic_domain({0, -5e-3, -5e-3}, {l, 5e-3, 10e-3}, true, false, false);
        s.walls.push_back(rectangle(0, l, -5e-3, 5e-3, 0, "floor"));
    } else {
        s.walls.push_back(rectangle(-50e-3, 50e-3, -5e-3, 5e-3, 0, "floor"));
    }
    s.particles.push_back(sphere(1e-3, {l - 1e-3, 0.3e-3, 1e-3 - 0.58e-6}, {0.3, 0, 0}));
    s.particles.back().angular_velocity = {0, 0.3 / 1e-3, 0};  // rolling: v = omega R
    return s;
}

// Across the face the bead feels the wall force of the open floor, step by step, to 1e-9 of
// its weight (the positions differ by one period in their last bits), with one wall contact
// at every step (no second one from the floor's image at the seam), and it keeps its
// tangential spring through the wrap (the same value as on the open floor, to 1e-9 relative).
TEST(PeriodicWalls, BeadRollingAcrossAFaceFeelsTheForceOfTheOpenFloor) {
    const Scene periodic = sliding_scene(true), open = sliding_scene(false);
    sim::Simulator a(periodic, options(1)), b(open, options(1));
    const real weight = sphere_mass(2500, 1e-3) * 9.81;
    bool wrapped = false;
    real spring = 0;
    for (int k = 1; k <= 2500; ++k) {  // 5 ms
        a.step();
        b.step();
        if (k % 25 != 0 && (k < 1500 || k > 1800)) continue;  // every step around the crossing
        const Frame fa = a.frame(), fb = b.frame();
        ASSERT_EQ(fa.contacts_pw, 1u) << "step " << k;
        ASSERT_EQ(fb.contacts_pw, 1u) << "step " << k;
        ASSERT_GT(fb.force[0].z, 0.5 * weight) << "step " << k;
        EXPECT_LE(norm(fa.force[0] - fb.force[0]), 1e-9 * weight) << "step " << k;
        EXPECT_LE(norm(fa.torque[0] - fb.torque[0]), 1e-9 * weight * 1e-3) << "step " << k;
        EXPECT_LE(norm(fa.walls[0].force - fb.walls[0].force), 1e-9 * weight) << "step " << k;
        ASSERT_EQ(fa.history.wall_count(), 1u);
        ASSERT_EQ(fb.history.wall_count(), 1u);
        const Vec3 ta = fa.history.wall_tangential[0], tb = fb.history.wall_tangential[0];
        ASSERT_GT(norm(tb), 0) << "static friction loads the spring";
        EXPECT_LE(norm(ta - tb), 1e-9 * norm(tb)) << "step " << k;
        wrapped = wrapped || fa.position[0].x < 5e-3;
        spring = norm(ta);
    }
    EXPECT_TRUE(wrapped) << "the bead must cross the face";
    EXPECT_GT(spring, 0);
}

// A plate shorter than the box that crosses the lower x face (x in [-2, 2] mm, the box [0, 10)
// mm) holds a bead at x = 1 mm and, through its image, one at x = 9 mm: the two lie 1 mm from
// the plate's centre line on either side, so they feel the same force (mirrored), to 1e-9 of
// the weight. A third bead at x = 5 mm has no plate under it and falls freely. The plate's
// total force is minus the sum of the two beads' contact forces.
TEST(PeriodicWalls, PlateAtAFaceHoldsBeadsOnBothSides) {
    Scene s = base_scene(2e-6, 1.0);
    s.gravity = {0, 0, -9.81};
    s.materials.push_back(material("m", 1e7, 0.3, 2500));
    s.interactions.fallback = {0.5, 0.3, 0.0};
    s.domain = periodic_domain({0, -5e-3, -5e-3}, {10e-3, 5e-3, 10e-3}, true, false, false);
    s.walls.push_back(rectangle(-2e-3, 2e-3, -2e-3, 2e-3, 0, "plate"));
    const real z = 1e-3 - 0.58e-6;
    s.particles.push_back(sphere(1e-3, {1e-3, 0, z}, {}));
    s.particles.push_back(sphere(1e-3, {9e-3, 0, z}, {}));
    s.particles.push_back(sphere(1e-3, {5e-3, 0, z}, {}));
    const real weight = sphere_mass(2500, 1e-3) * 9.81;
    const Frame f = run(s, 500);
    EXPECT_EQ(f.contacts_pw, 2u);
    ASSERT_GT(f.force[0].z, 0.5 * weight);
    EXPECT_NEAR(f.force[1].z, f.force[0].z, 1e-9 * weight);
    EXPECT_NEAR(f.force[1].x, -f.force[0].x, 1e-9 * weight);
    EXPECT_NEAR(f.position[1].z, f.position[0].z, 1e-12);
    EXPECT_EQ(norm(f.force[2]), 0) << "no plate under the middle bead";
    EXPECT_LT(f.velocity[2].z, -0.9 * 9.81 * f.time);
    EXPECT_LE(norm(f.walls[0].force + f.force[0] + f.force[1]), 1e-12 * weight);
}

// A falling gas (periodic along x and y; z bounded) on a floor that spans the period, with a
// plate crossing the x face that moves along x at 0.2 m/s: the same bits on both engines, 1
// and 2 threads and across a resume after wraps, for a static and a shrinking box (x at -2 1/s:
// the floor spans the period at t = 0, so only its part inside the moving box acts).
Scene walls_gas_scene(bool shrinking) {
    Scene s = base_scene(5e-6, 1.0);
    s.gravity = {0, 0, -9.81};
    s.materials.push_back(material("m", 1e7, 0.3, 2500));
    s.interactions.fallback = {0.1, 0.4, 0.02};  // little rebound: the beads come to lie on the walls
    s.detection.auto_skin = true;
    const real l = 8e-3;
    s.domain = periodic_domain({0, 0, -1e-3}, {l, l, 12e-3}, true, true, false);
    if (shrinking) s.domain.strain_rate = {-2, 0, 0};
    s.walls.push_back(rectangle(0, l, 0, l, 0, "floor"));
    WallSpec plate = rectangle(-1.5e-3, 1.5e-3, 0, l, 4e-3, "plate");
    plate.velocity = {0.2, 0, 0};
    s.walls.push_back(plate);
    std::mt19937_64 rng(13);
    auto u = [&] { return uniform01(rng); };
    const int m = 5;
    const real h = l / m;
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i)
                // Layers 0.05 to 0.15 mm above the floor and (the third) above the plate.
                s.particles.push_back(sphere(0.4e-3 + 0.1e-3 * u(), {(i + 0.5) * h, (j + 0.5) * h, 0.55e-3 + k * 2e-3},
                                             {0.6 * (u() - 0.5), 0.6 * (u() - 0.5), -0.1 * u()}));
    return s;
}

void expect_same_walls(const Frame& a, const Frame& b, const std::string& what) {
    expect_same_frame(a, b, what);
    EXPECT_EQ(a.history.wall_ids, b.history.wall_ids) << what;
    EXPECT_TRUE(same_bits(a.history.wall_tangential, b.history.wall_tangential)) << what;
    ASSERT_EQ(a.walls.size(), b.walls.size());
    for (std::size_t w = 0; w < a.walls.size(); ++w) {
        EXPECT_EQ(std::memcmp(&a.walls[w].force, &b.walls[w].force, sizeof(Vec3)), 0) << what << " wall " << w;
        EXPECT_EQ(std::memcmp(&a.walls[w].torque, &b.walls[w].torque, sizeof(Vec3)), 0) << what << " wall " << w;
    }
}

class PeriodicWallBits : public ::testing::TestWithParam<bool> {};

TEST_P(PeriodicWallBits, EnginesThreadsAndResumeGiveTheSameBits) {
    const Scene s = walls_gas_scene(GetParam());
    const std::uint64_t steps = 1600, cut = 900;
    const Frame one = run(s, steps, 1);
    ASSERT_GT(wrapped_particles(s, one), 10u) << "particles must cross the faces";
    ASSERT_GT(one.contacts_pw, 10u) << "the gas must lie on the walls";
    ASSERT_GT(norm(one.walls[1].force), 0) << "the plate must carry particles";
    expect_same_walls(one, run(s, steps, 2), "1 vs 2 threads");
    const sim::Backend other = test_backend() == sim::Backend::Cpu ? sim::Backend::DeviceHost : sim::Backend::Cpu;
    expect_same_walls(one, run(s, steps, 2, other), "cpu vs device-host");
    sim::Simulator first(s, options(1));
    for (std::uint64_t k = 0; k < cut; ++k) first.step();
    const Frame saved = first.frame();
    ASSERT_GT(saved.history.wall_count(), 0u);
    sim::Simulator resumed(s, options(2), saved);
    while (resumed.step_count() < steps) resumed.step();
    expect_same_walls(one, resumed.frame(), "resumed");
}

INSTANTIATE_TEST_SUITE_P(StaticShrinking, PeriodicWallBits, ::testing::Values(false, true));

}  // namespace
