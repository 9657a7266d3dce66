// Frames taken before the first step (frame 0 of a run) report the contacts
// the run starts from, counted as the step counts them: pairs and wall
// contacts whose physical spheres overlap, one contact per touching point of
// a mesh (the uniqueness rule). Counting them changes nothing else.
#include <gtest/gtest.h>

#include <cstring>

#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

namespace {

constexpr real kR = 1e-3;                 // m, every particle's radius
constexpr real kDelta = 0.01 * kR;        // m, every starting overlap (1 %: below the overlap warning at 2 %)
constexpr real kSit = kR - kDelta;        // m, centre height of a particle pressed into the floor
constexpr real kTouch = 2 * kR - kDelta;  // m, centre distance of a pressed pair

// On the fan plane z = 0 (4 triangles around a centre vertex, their diagonals
// the edges, validation_util.hpp), every particle 1 % into the floor or into
// a neighbour, or in contact range only (contact radius 1.2 R) and apart:
//   0 A on the centre vertex: 4 triangles share the one touching point -> 1 wall contact
//   1 B above the face of triangle 0 (the +x side)                      -> 1
//   2 C above the diagonal edge y = x of triangles 0 and 1: one point   -> 1
//   3 D on top of A                                                     -> pair A-D
//   4 E beside A, on the face of triangle 2 (the -x side)               -> 1, pair A-E
//   5 F, 6 G: contact spheres overlap, physical ones 0.1 R apart         -> nothing
//   7 H: contact sphere reaches the floor, the physical one 0.05 R above -> nothing
// True counts: 2 pairs, 4 wall contacts.
constexpr std::uint64_t kPairs = 2, kWalls = 4;

Scene pressed_scene() {
    Scene s = base_scene(1e-6, 1.0);
    s.gravity = {0, 0, -9.81};
    s.materials.push_back(material("glass", 5e7, 0.3, 2500));
    s.interactions.fallback = {0.5, 0.4, 0.05};
    s.walls.push_back(wall(fan_plane(20 * kR, 0), 0));
    auto add = [&](const Vec3& x, real contact_radius = kR) {
        ParticleInit p = sphere(kR, x, {0, 0, 0});
        p.contact_radius = contact_radius;
        s.particles.push_back(p);
    };
    add({0, 0, kSit});                               // A
    add({5 * kR, 0, kSit});                          // B
    add({5 * kR, 5 * kR, kSit});                     // C
    add({0, 0, kSit + kTouch});                      // D
    add({-kTouch, 0, kSit});                         // E
    add({10 * kR, -5 * kR, 5 * kR}, 1.2 * kR);       // F
    add({10 * kR, -2.9 * kR, 5 * kR}, 1.2 * kR);     // G: 2.1 R from F
    add({-10 * kR, -10 * kR, 1.05 * kR}, 1.2 * kR);  // H
    return s;
}

TEST(InitialContacts, FrameBeforeTheFirstStepCountsTheStartingContacts) {
    const Scene s = pressed_scene();
    sim::Simulator sim(s, options(1));
    const Frame f0 = sim.frame();
    EXPECT_EQ(f0.step, 0u);
    EXPECT_EQ(f0.contacts_pp, kPairs);
    EXPECT_EQ(f0.contacts_pw, kWalls);
    EXPECT_EQ(sim.stats().contacts_pp, kPairs);
    EXPECT_EQ(sim.stats().contacts_pw, kWalls);
    // The state itself is the scene's, with no contact evaluated yet.
    for (std::size_t i = 0; i < s.particles.size(); ++i) EXPECT_EQ(f0.position[i], s.particles[i].position) << i;
    EXPECT_EQ(f0.history.pair_count(), 0u);
    EXPECT_EQ(f0.history.wall_count(), 0u);

    // The first step's force pass evaluates the same positions: the same counts. Its history
    // holds every contact in contact range, the apart F-G and H-floor ones too.
    sim.step();
    const Frame f1 = sim.frame();
    EXPECT_EQ(f1.contacts_pp, kPairs);
    EXPECT_EQ(f1.contacts_pw, kWalls);
    EXPECT_EQ(f1.history.pair_count(), kPairs + 1);
    EXPECT_EQ(f1.history.wall_count(), kWalls + 1);
}

TEST(InitialContacts, StatsBeforeTheFirstStepCountThemToo) {
    sim::Simulator sim(pressed_scene(), options(2));
    const sim::StepStats st = sim.stats();
    EXPECT_EQ(st.contacts_pp, kPairs);
    EXPECT_EQ(st.contacts_pw, kWalls);
}

// Counting builds the lists the first step then uses; the run is bitwise the one that never
// looked before stepping (and the first step's counts, from its own pass, agree).
TEST(InitialContacts, CountingChangesNoStateOfTheRun) {
    const Scene s = pressed_scene();
    sim::Simulator looked(s, options(2)), blind(s, options(2));
    const Frame f0 = looked.frame();
    for (int k = 0; k < 300; ++k) {
        looked.step();
        blind.step();
    }
    const Frame a = looked.frame(), b = blind.frame();
    expect_same_frame(a, b);
    EXPECT_EQ(a.contacts_pp, b.contacts_pp);
    EXPECT_EQ(a.contacts_pw, b.contacts_pw);
    EXPECT_GT(a.history.pair_count(), 0u) << "the pressed contacts must still carry springs";
    EXPECT_EQ(f0.contacts_pp, kPairs);
}

// A resumed simulator reports the saved frame's counts until its first step: they describe the
// step that led to the saved state, and nothing is recounted.
TEST(InitialContacts, ResumedFrameKeepsTheSavedCounts) {
    const Scene s = pressed_scene();
    sim::Simulator first(s, options(1));
    for (int k = 0; k < 50; ++k) first.step();
    Frame saved = first.frame();
    saved.contacts_pp = 1234;  // recognisable: no count of this state gives these
    saved.contacts_pw = 567;
    sim::Simulator resumed(s, options(1), saved);
    EXPECT_EQ(resumed.stats().contacts_pp, 1234u);
    const Frame again = resumed.frame();
    EXPECT_EQ(again.contacts_pp, 1234u);
    EXPECT_EQ(again.contacts_pw, 567u);
    expect_same_frame(again, saved);
}

}  // namespace
