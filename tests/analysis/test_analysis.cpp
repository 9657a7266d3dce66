// The analysers against closed forms, on results files written by hand (analysis_files.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "analysis/analysis_files.hpp"
#include "kiesel/analysis/analysis.hpp"
#include "kiesel/analysis/spec_file.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/io/scene/scene_writer.hpp"
#include "support/temp_dir.hpp"

namespace kiesel::analysis {
namespace {

using kiesel::testing::lattice;
using kiesel::testing::particle_scene;
using kiesel::testing::still_frame;
using kiesel::testing::write_results;

constexpr double kPi = std::numbers::pi;

class Analysis : public kiesel::testing::TempDirTest {
protected:
    Analysis() : TempDirTest("analysis") {}
};

Request request(std::string target, std::string quantity, std::vector<Statistic> stats = {Statistic::mean}) {
    Request r;
    r.target = std::move(target);
    r.quantity = std::move(quantity);
    r.statistics = std::move(stats);
    return r;
}

TEST_F(Analysis, CoordinationOfFccIs12AndOfSimpleCubic6) {
    // Nearest neighbours a / sqrt(2) apart in FCC, a apart in SC; radii 0.1 % above half of that
    // so that exactly the nearest neighbours overlap (the second shell is sqrt(2) further).
    const double a = 1e-3;
    const int n = 6;
    const std::vector<Vec3> fcc_basis{{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    const struct {
        std::vector<Vec3> basis;
        double nearest;
        double z;
    } cases[] = {{fcc_basis, a / std::sqrt(2.0), 12}, {{{0, 0, 0}}, a, 6}};
    for (const auto& c : cases) {
        const Scene s = particle_scene(lattice(n, a, c.basis), 0.5005 * c.nearest);
        write_results(path("lattice.h5"), s, {still_frame(s, 0)});
        Request r = request("particles", "coordination", {Statistic::mean, Statistic::min, Statistic::max});
        // only the particles with a full shell of neighbours: centres at least a from the border
        r.filter.volume = Region::box({0.99 * a, 0.99 * a, 0.99 * a},
                                      {(n - 2) * a + 0.01 * a, (n - 2) * a + 0.01 * a, (n - 2) * a + 0.01 * a});
        const Table t = analyze(path("lattice.h5"), r);
        ASSERT_EQ(t.rows(), 1u);
        EXPECT_EQ(t.column("coordination_mean")[0], c.z);
        EXPECT_EQ(t.column("coordination_min")[0], c.z);
        EXPECT_EQ(t.column("coordination_max")[0], c.z);
    }
}

TEST_F(Analysis, PorosityOfSimpleCubicPackingIsOneMinusPiOverSix) {
    // Touching spheres on a cubic lattice of spacing 2 r fill pi/6 of any box spanning a whole
    // number of lattice cells on every axis, wherever it starts: the exact intersection counts
    // the cut spheres' parts (centre counting would be off by a whole layer).
    const double r = 5e-4, a = 2 * r;
    const Scene s = particle_scene(lattice(8, a, {{0, 0, 0}}), r);
    write_results(path("sc.h5"), s, {still_frame(s, 0)});
    Request q = request("particles", "porosity");
    const Vec3 lo{1.3 * r, 2.7 * r, 1.9 * r};
    const Vec3 hi = lo + Vec3{4 * a, 3 * a, 5 * a};
    q.filter.volume = Region::box({lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
    const Table t = analyze(path("sc.h5"), q);
    EXPECT_NEAR(t.column("porosity")[0], 1 - kPi / 6, 1e-9);
    // a sphere volume around one particle of radius R = 1.5 r holds that particle and parts of
    // its 6 neighbours (2 r away: lens of radii r and R at distance 2 r)
    const double big = 1.5 * r, d = 2 * r;
    const double lens = kPi * std::pow(r + big - d, 2) *
                        (d * d + 2 * d * big - 3 * big * big + 2 * d * r + 6 * big * r - 3 * r * r) / (12 * d);
    const double solid = 4.0 / 3.0 * kPi * r * r * r + 6 * lens;
    q.filter.volume = Region::sphere({4 * a, 4 * a, 4 * a}, big);
    EXPECT_NEAR(analyze(path("sc.h5"), q).column("porosity")[0], 1 - solid / (4.0 / 3.0 * kPi * big * big * big), 1e-9);
}

TEST_F(Analysis, PorosityOfAMeshVolumeAgreesWithTheExactBox) {
    // The box of the test above as a closed mesh (a named volume of the stored scene): the spheres
    // its faces cut are measured by quasi-random points (sphere_overlap.hpp), the others whole.
    const double r = 5e-4, a = 2 * r;
    Scene s = particle_scene(lattice(8, a, {{0, 0, 0}}), r);
    const Vec3 lo{1.3 * r, 2.7 * r, 1.9 * r};
    const Vec3 hi = lo + Vec3{4 * a, 3 * a, 5 * a};
    VolumeSpec cube;
    cube.name = "cube";
    cube.shape = VolumeShape::mesh;
    cube.mesh = geometry::make_box(lo, hi);
    s.volumes.push_back(cube);
    s.source_text = io::write_scene_yaml(s);
    write_results(path("sc_mesh.h5"), s, {still_frame(s, 0)});
    Request q = request("particles", "porosity");
    q.filter.volume = Region::named("cube");
    const double mesh = analyze(path("sc_mesh.h5"), q).column("porosity")[0];
    // The box spans whole lattice cells, so a sphere cut at one face has its complement cut at the
    // opposite face; with the same points for every sphere the two counts add up to the whole
    // sphere: the sampling errors cancel here (SphereOverlap.MeshVolumeSampling* measures them).
    EXPECT_NEAR(mesh, 1 - kPi / 6, 1e-12);
}

TEST_F(Analysis, LaceyIsZeroSegregatedAndNearOneForARandomMix) {
    // 20^3 particles on a unit lattice, sample cells of 2 x 2 x 2 lattice sites (8 particles).
    const double a = 1e-3;
    const std::vector<Vec3> x = lattice(20, a, {{0.5, 0.5, 0.5}});
    std::vector<int> segregated(x.size()), mixed(x.size());
    std::mt19937 rng(3);
    for (std::size_t i = 0; i < x.size(); ++i) {
        segregated[i] = x[i].x < 10 * a ? 0 : 1;
        mixed[i] = static_cast<int>(rng() & 1);
    }
    Request r = request("mixing", "lacey");
    r.cell_size = 2 * a;
    r.min_per_cell = 1;
    r.filter.volume = Region::box({0, 0, 0}, {20 * a, 20 * a, 20 * a});
    const Scene s1 = particle_scene(x, 0.4 * a, segregated);
    write_results(path("segregated.h5"), s1, {still_frame(s1, 0)});
    // every sample pure: S^2 = sigma0^2, so M = 0 and the intensity 1
    EXPECT_NEAR(analyze(path("segregated.h5"), r).column("lacey")[0], 0, 1e-12);
    Request ri = r;
    ri.quantity = "segregation_intensity";
    EXPECT_NEAR(analyze(path("segregated.h5"), ri).column("segregation_intensity")[0], 1, 1e-12);
    ri.quantity = "rhodes";
    EXPECT_NEAR(analyze(path("segregated.h5"), ri).column("rhodes")[0], 0, 1e-12);
    // Random mix: E[S^2] = sigmaR^2 = p (1 - p) / 8, so E[M] = 1; over K = 1000 samples S^2
    // scatters by sigmaR^2 sqrt(2 / K) (chi-square), i.e. M by sqrt(2/K) sigmaR^2 /
    // (sigma0^2 - sigmaR^2) = 0.0447 / 7 = 0.0064: 4 standard deviations allowed.
    const Scene s2 = particle_scene(x, 0.4 * a, mixed);
    write_results(path("mixed.h5"), s2, {still_frame(s2, 0)});
    const double m = analyze(path("mixed.h5"), r).column("lacey")[0];
    EXPECT_NEAR(m, 1, 4 * 0.0064);
    // by size classes: the same bed with the second species 10 % larger gives the same index
    Scene s3 = s2;
    for (std::size_t i = 0; i < x.size(); ++i)
        s3.particles[i].radius = s3.particles[i].contact_radius = mixed[i] ? 0.44 * a : 0.4 * a;
    write_results(path("sizes.h5"), s3, {still_frame(s3, 0)});
    Request rs = r;
    rs.species.by = "size";
    rs.species.size_edges = {0, 0.84 * a, 1 * a};
    EXPECT_DOUBLE_EQ(analyze(path("sizes.h5"), rs).column("lacey")[0], m);
}

TEST_F(Analysis, StressOfATwoParticleContactIsTheHandValue) {
    // Two glass spheres (E = 5e7 Pa, nu = 0.3) of radius r overlapping by d along x:
    // E* = E / (2 (1 - nu^2)), R* = r / 2, F_n = (4/3) E* sqrt(R* d) d; on particle 0 the force
    // -F_n x at the branch vector (r - d/2) x: sigma_xx = -(r - d/2) F_n / V, all else 0.
    const double r = 1e-3, d = 1e-5;
    const Scene s = particle_scene({{0, 0, 0}, {2 * r - d, 0, 0}}, r);
    write_results(path("pair.h5"), s, {still_frame(s, 0)});
    const double e_star = 5e7 / (2 * (1 - 0.09)), f_n = 4.0 / 3.0 * e_star * std::sqrt(r / 2 * d) * d;
    const double v = 4.0 / 3.0 * kPi * r * r * r;
    Request q = request("particles", "stress");
    q.component = "xx";
    const Table t = values_at(path("pair.h5"), q, 0);
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_NEAR(t.column("stress_xx")[0], -(r - d / 2) * f_n / v, 1e-12 * f_n / (r * r));
    EXPECT_NEAR(t.column("stress_xx")[1], -(r - d / 2) * f_n / v, 1e-12 * f_n / (r * r));
    q.component = "yy";
    EXPECT_EQ(values_at(path("pair.h5"), q, 0).column("stress_yy")[0], 0);
    q.component = "pressure";  // -trace / 3
    EXPECT_NEAR(values_at(path("pair.h5"), q, 0).column("stress_pressure")[0], (r - d / 2) * f_n / (3 * v),
                1e-12 * f_n / (r * r));
    // the volume average over a box holding both: both moments over the box's volume
    q.quantity = "volume_stress";
    q.component = "xx";
    q.filter.volume = Region::box({-2 * r, -r, -r}, {4 * r, r, r});
    EXPECT_NEAR(analyze(path("pair.h5"), q).column("volume_stress_xx")[0],
                -2 * (r - d / 2) * f_n / (6 * r * 2 * r * 2 * r), 1e-9);
    // the contact itself
    Request c = request("contacts_pp", "normal_force");
    EXPECT_NEAR(analyze(path("pair.h5"), c).column("normal_force_mean")[0], f_n, 1e-12 * f_n);
    c.quantity = "overlap";
    EXPECT_NEAR(analyze(path("pair.h5"), c).column("overlap_mean")[0], d, 1e-15);
    c.quantity = "number";
    EXPECT_EQ(analyze(path("pair.h5"), c).column("number")[0], 1);
}

TEST_F(Analysis, WallContactsAndWallsAtTheFramesPose) {
    // A glass sphere (r = 1 mm) on a steel floor of two triangles: the floor's initial mesh is at
    // z = -2 d, the frame's offset moves it up by d, the centre is at z = r - 2 d, so the overlap
    // is d (only at the frame's pose); F_n = (4/3) E* sqrt(r d) d against the wall (R* = r),
    // 1/E* = (1 - 0.3^2)/5e7 + (1 - 0.29^2)/2e11.
    const double r = 1e-3, d = 1e-5;
    Scene s = particle_scene({{0, 0, r - 2 * d}}, r);
    WallSpec w;
    w.name = "floor";
    w.material = 1;
    w.mesh.vertices = {{-1, -1, -2 * d}, {1, -1, -2 * d}, {1, 1, -2 * d}, {-1, 1, -2 * d}};
    w.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    s.walls.push_back(w);
    Frame f = still_frame(s, 0);
    f.walls[0].offset = {0, 0, d};
    f.walls[0].force = {0, 0, -2.5};
    write_results(path("floor.h5"), s, {f});
    const double e_star = 1 / ((1 - 0.09) / 5e7 + (1 - 0.29 * 0.29) / 2e11);
    Request c = request("contacts_pw", "overlap");
    EXPECT_NEAR(analyze(path("floor.h5"), c).column("overlap_mean")[0], d, 1e-15);
    c.quantity = "normal_force";
    EXPECT_NEAR(analyze(path("floor.h5"), c).column("normal_force_mean")[0], 4.0 / 3.0 * e_star * std::sqrt(r * d) * d,
                1e-12);
    c.quantity = "number";
    EXPECT_EQ(analyze(path("floor.h5"), c).column("number")[0], 1);  // one per wall, not per triangle
    Request wf = request("walls", "force");
    wf.component = "z";
    EXPECT_EQ(analyze(path("floor.h5"), wf).column("floor_force_z")[0], -2.5);
    wf.quantity = "displacement";
    EXPECT_EQ(analyze(path("floor.h5"), wf).column("floor_displacement_z")[0], d);
}

TEST_F(Analysis, TangentialForceIsTheSpringOfTheHistory) {
    // hertz_mindlin (the scene's default model): F_t = -8 G* sqrt(R* d) xi, with
    // 1/G* = 2 * 2 (2 - nu)(1 + nu) / E for two glass spheres; the spring xi = 1e-7 m along y.
    const double r = 1e-3, d = 1e-5, xi = 1e-7;
    const Scene s = particle_scene({{0, 0, 0}, {2 * r - d, 0, 0}}, r);
    Frame f = still_frame(s, 0);
    f.history.valid = true;
    f.history.pair_ids = {0, 1};
    f.history.pair_tangential = {{0, xi, 0}};
    Frame without = still_frame(s, 1e-3);  // saved without a history: no spring known
    write_results(path("spring.h5"), s, {f, without});
    const double g_star = 5e7 / (4 * (2 - 0.3) * (1 + 0.3));
    const Table t = analyze(path("spring.h5"), request("contacts_pp", "tangential_force"));
    EXPECT_NEAR(t.column("tangential_force_mean")[0], 8 * g_star * std::sqrt(r / 2 * d) * xi, 1e-15);
    EXPECT_EQ(t.column("tangential_force_mean")[1], 0);
}

TEST_F(Analysis, ResidenceTimeOfAParticleCrossingABoxIsLengthOverSpeed) {
    // One particle at v = 0.3 m/s along x from x = -1 cm through the box 0 < x < 2 cm, frames
    // every 7 ms (not a divisor of the crossing times): the crossings are found on the straight
    // path between frames, so the time inside is L / v = 66.67 ms to the bisection's 1e-15.
    const double v = 0.3, length = 0.02, dt = 7e-3;
    Scene s = particle_scene({{-0.01, 0, 0}}, 1e-4);
    std::vector<Frame> frames;
    for (int k = 0; k < 20; ++k) frames.push_back(still_frame(s, k * dt, {{-0.01 + v * k * dt, 0, 0}}));
    write_results(path("cross.h5"), s, frames);
    Request r = request("particles", "residence_time", {Statistic::mean, Statistic::count});
    r.filter.volume = Region::box({0, -1, -1}, {length, 1, 1});
    const Table t = analyze(path("cross.h5"), r);
    EXPECT_NEAR(t.column("residence_time_mean")[0], length / v, 1e-12);
    EXPECT_EQ(t.column("residence_time_count")[0], 1);
    EXPECT_DOUBLE_EQ(t.column("time")[0], 19 * dt);
}

TEST_F(Analysis, FragmentsOfAHandBuiltBondGraph) {
    // 7 particles; bonds 0-1, 1-2, 3-4, 4-5 and particle 6 alone: 3 fragments (3, 3, 1). In the
    // second frame bond 1-2 breaks: 4 fragments (2, 1, 3, 1); in the third particle 6 is gone.
    std::vector<Vec3> x;
    for (int i = 0; i < 7; ++i) x.push_back({2e-3 * i, 0, 0});
    Scene s = particle_scene(x, 1e-3);
    for (auto [i, j] : {std::pair{0, 1}, {1, 2}, {3, 4}, {4, 5}}) s.bonds.push_back({i, j, 1e-3, 2e-3, 0});
    Frame f0 = still_frame(s, 0), f1 = still_frame(s, 1e-3), f2 = still_frame(s, 2e-3);
    f1.bond_state[1].broken = f2.bond_state[1].broken = 1;
    f2.active[6] = 0;
    write_results(path("bonds.h5"), s, {f0, f1, f2});
    const Table t = analyze(path("bonds.h5"), request("bonds", "fragments"));
    EXPECT_EQ(t.column("fragments"), (std::vector<double>{3, 4, 3}));
    Request b = request("bonds", "number_broken");
    EXPECT_EQ(analyze(path("bonds.h5"), b).column("number_broken"), (std::vector<double>{0, 1, 1}));
    Request sizes = request("bonds", "fragment_size", {Statistic::max, Statistic::count});
    const Table ts = analyze(path("bonds.h5"), sizes);
    EXPECT_EQ(ts.column("fragment_size_max"), (std::vector<double>{3, 3, 3}));
    EXPECT_EQ(ts.column("fragment_size_count"), (std::vector<double>{3, 4, 3}));
}

TEST_F(Analysis, BondStressesByHand) {
    // One bond of d = 1 mm along x (axis from j to i), its force on i (-3, 4, 0) N: a pull of 3 N
    // (tension) and 4 N across, over pi d^2 / 4 = 7.854e-7 m^2.
    Scene s = particle_scene({{2e-3, 0, 0}, {0, 0, 0}}, 1e-3);
    s.bonds.push_back({0, 1, 1e-3, 2e-3, 0});
    Frame f = still_frame(s, 0);
    f.bond_force[0] = {-3, 4, 0};
    write_results(path("bond_stress.h5"), s, {f});
    const double area = std::numbers::pi * 1e-6 / 4;
    const Table t = analyze(path("bond_stress.h5"), request("bonds", "stress"));
    EXPECT_NEAR(t.column("stress_mean")[0], 3 / area, 1e-9 * 3 / area);
    EXPECT_EQ(t.units[1], "Pa");
    const Table sh = analyze(path("bond_stress.h5"), request("bonds", "shear_stress"));
    EXPECT_NEAR(sh.column("shear_stress_mean")[0], 4 / area, 1e-9 * 4 / area);
}

TEST_F(Analysis, StatisticsDistributionFiltersAndTimes) {
    // Particle i moves at speed i m/s along x; even ones glass, odd ones steel.
    std::vector<Vec3> x;
    std::vector<int> m;
    for (int i = 0; i < 10; ++i) {
        x.push_back({0.01 * i, 0, 0});
        m.push_back(i % 2);
    }
    const Scene s = particle_scene(x, 1e-3, m);
    std::vector<Frame> frames;
    for (int k = 0; k < 3; ++k) {
        Frame f = still_frame(s, k * 0.1);
        for (int i = 0; i < 10; ++i) f.velocity[i] = {double(i) * (k + 1), 0, 0};
        frames.push_back(f);
    }
    write_results(path("speeds.h5"), s, frames);
    Request r = request("particles", "velocity", {Statistic::mean, Statistic::min, Statistic::max, Statistic::sum});
    Table t = analyze(path("speeds.h5"), r);
    EXPECT_EQ(t.column("time"), (std::vector<double>{0, 0.1, 0.2}));
    EXPECT_EQ(t.column("velocity_magnitude_mean"), (std::vector<double>{4.5, 9, 13.5}));
    EXPECT_EQ(t.column("velocity_magnitude_max"), (std::vector<double>{9, 18, 27}));
    EXPECT_EQ(t.units[1], "m/s");
    // material filter: steel = odd particles, speeds 1, 3, 5, 7, 9 at the first frame
    r.filter.materials = {"steel"};
    r.filter.t_end = 0.05;
    t = analyze(path("speeds.h5"), r);
    EXPECT_EQ(t.rows(), 1u);
    EXPECT_EQ(t.column("velocity_magnitude_mean")[0], 5);
    EXPECT_EQ(t.column("velocity_magnitude_sum")[0], 25);
    // at a time between frames: interpolated, 0.05 s is halfway, speeds 1.5 i
    r.filter = {};
    r.times = {0.05};
    EXPECT_DOUBLE_EQ(analyze(path("speeds.h5"), r).column("velocity_magnitude_mean")[0], 4.5 * 1.5);
    // distribution: 5 bins over [0, 10) of the first frame's speeds 0..9: two in each
    Request h = request("particles", "velocity", {Statistic::distribution});
    h.bins = {5, 0, 10};
    h.times = {0};
    const Table d = analyze(path("speeds.h5"), h);
    EXPECT_EQ(d.column("count"), (std::vector<double>(5, 2)));
    EXPECT_EQ(d.column("velocity_magnitude_bin_lo")[1], 2);
    EXPECT_EQ(d.column("fraction")[0], 0.2);
    // number and mass in a volume: particles 0..4 have centres below x = 0.045
    Request n = request("particles", "mass");
    n.filter.volume = Region::box({-1, -1, -1}, {0.045, 1, 1});
    EXPECT_NEAR(analyze(path("speeds.h5"), n).column("mass")[0], (3 * 2500 + 2 * 7800) * 4.0 / 3.0 * kPi * 1e-9, 1e-18);
    // kinetic energy: 0.5 m v^2 of particle 2 (glass) at the first frame
    Request k = request("particles", "kinetic_energy");
    k.component = "translational";
    const Table kv = values_at(path("speeds.h5"), k, 0);
    EXPECT_NEAR(kv.column("kinetic_energy_translational")[2], 0.5 * 2500 * 4.0 / 3.0 * kPi * 1e-9 * 4, 1e-18);
}

TEST_F(Analysis, RequestErrorsNameTheField) {
    const Scene s = particle_scene({{0, 0, 0}}, 1e-3);
    write_results(path("one.h5"), s, {still_frame(s, 0)});
    const auto field_of = [&](const Request& r) {
        try {
            analyze(path("one.h5"), r);
        } catch (const InputError& e) {
            return e.field() + ": " + e.why();
        }
        return std::string("no error");
    };
    EXPECT_NE(field_of(request("particles", "speed")).find("quantity: unknown quantity 'speed'"), std::string::npos);
    EXPECT_NE(field_of(request("particles", "temperature")).find("quantity: the file has no temperatures"),
              std::string::npos);
    Request r = request("particles", "velocity");
    r.filter.materials = {"sand"};
    EXPECT_NE(field_of(r).find("the file has no material 'sand'; its materials are glass, steel"), std::string::npos);
    EXPECT_NE(field_of(request("particles", "porosity")).find("filter.volume"), std::string::npos);
    EXPECT_NE(field_of(request("bonds", "strain")).find("the file has no bonds"), std::string::npos);
    Request t = request("particles", "velocity");
    t.times = {5};
    EXPECT_NE(field_of(t).find("times: time 5"), std::string::npos);
}

// The table front ends list (the GUI's Analysis panel) is the one requests are checked against:
// every analyser's unit and components are accepted, one more component is not.
TEST(AnalysisTable, TheAnalysersAsDataAreWhatRequestsAreCheckedAgainst) {
    const std::vector<AnalyserInfo> all = analysers();
    ASSERT_EQ(all.size(), known_analysers().size());
    for (std::size_t k = 0; k < all.size(); ++k) {
        const AnalyserInfo& a = all[k];
        EXPECT_EQ(known_analysers()[k], a.target + " " + a.quantity);
        EXPECT_EQ(quantity_unit(a.target, a.quantity, ""), a.unit);
        for (const std::string& c : a.components) EXPECT_NO_THROW(quantity_unit(a.target, a.quantity, c));
        EXPECT_THROW(quantity_unit(a.target, a.quantity, "sideways"), InputError) << a.target << " " << a.quantity;
    }
    const auto find = [&](const std::string& t, const std::string& q) {
        for (const AnalyserInfo& a : all)
            if (a.target == t && a.quantity == q) return a;
        ADD_FAILURE() << t << " " << q;
        return AnalyserInfo{};
    };
    EXPECT_EQ(find("particles", "stress").components.front(), "pressure");
    EXPECT_EQ(find("particles", "mass").values, AnalyserInfo::Values::per_time);
    EXPECT_EQ(find("walls", "torque").values, AnalyserInfo::Values::per_wall);
    EXPECT_EQ(find("particles", "residence_time").values, AnalyserInfo::Values::window);
    EXPECT_TRUE(find("mixing", "lacey").components.empty());
}

TEST(AnalysisSpec, ReadsEntriesAndSaysWhereAnErrorIs) {
    const std::vector<SpecEntry> e = parse_spec(
        "analyses:\n"
        "  - name: speed\n"
        "    target: particles\n"
        "    quantity: velocity\n"
        "    statistics: [mean, max]\n"
        "    filter: {materials: glass, diameter: [0, 2e-3], volume: {box: {min: [0, 0, 0], max: [1, 1, 1]}}}\n"
        "  - target: mixing\n"
        "    quantity: lacey\n"
        "    species: {by: size, size_edges: [0, 1e-3, 2e-3]}\n"
        "    cell_size: 0.01\n",
        "spec.yaml");
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(e[0].name, "speed");
    EXPECT_EQ(e[0].request.statistics, (std::vector<Statistic>{Statistic::mean, Statistic::max}));
    EXPECT_EQ(e[0].request.filter.volume.shape, "box");
    EXPECT_EQ(e[0].request.filter.max_diameter, 2e-3);
    EXPECT_EQ(e[1].line, 7);
    EXPECT_EQ(e[1].request.species.size_edges.size(), 3u);
    const auto error_of = [](const std::string& text) {
        try {
            parse_spec(text, "spec.yaml");
        } catch (const InputError& err) {
            return std::string(err.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(
        error_of("analyses:\n  - target: particles\n    quantity: velocity\n    statstics: mean\n"),
        "spec.yaml:4: 'analyses[0].statstics': unknown key 'statstics'; allowed keys: bins, cell_size, component, "
        "filter, min_per_cell, name, output, quantity, species, statistics, target, times, wall");
    EXPECT_EQ(error_of("analyses:\n  - target: particles\n    quantity: speed\n"),
              "spec.yaml:3: 'analyses[0].quantity': unknown quantity 'speed' of particles; its quantities are "
              "angular_velocity, coordination, diameter, force, kinetic_energy, mass, number, porosity, position, "
              "potential_energy, residence_time, stress, temperature, torque, velocity, volume_stress");
    EXPECT_EQ(error_of("analyses:\n  - target: particles\n    quantity: velocity\n    bins: {count: -1}\n"),
              "spec.yaml:4: 'analyses[0].bins': the bin count must be 1 to 100000");
    EXPECT_EQ(error_of("analyses:\n  - target: particles\n    quantity: velocity\n    filter: {diameter: [1, x]}\n"),
              "spec.yaml:4: 'analyses[0].filter.diameter[1]': expected a number, got 'x'");
}

TEST(AnalysisSpec, TheExampleOfTheDocsReads) {
    // the first ```yaml block under "## Spec files" of docs/analysis.md
    std::ifstream in(std::string(KIESEL_SOURCE_DIR) + "/docs/analysis.md");
    std::stringstream all;
    all << in.rdbuf();
    const std::string doc = all.str();
    const std::size_t heading = doc.find("## Spec files");
    ASSERT_NE(heading, std::string::npos);
    const std::size_t start = doc.find("```yaml\n", heading);
    ASSERT_NE(start, std::string::npos);
    const std::size_t end = doc.find("```", start + 8);
    const std::vector<SpecEntry> e = parse_spec(doc.substr(start + 8, end - start - 8), "docs/analysis.md");
    ASSERT_EQ(e.size(), 5u);
    EXPECT_EQ(e[4].request.filter.volume.shape, "named");
    EXPECT_EQ(e[2].request.filter.volume.shape, "cylinder");
}

}  // namespace
}  // namespace kiesel::analysis
