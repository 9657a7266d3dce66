// A particle that leaves the simulation domain becomes inactive at once, and with it its
// contacts: a partner it was pressing in the step it left feels nothing from it afterwards.
// (Before, the lists kept the contact's slot "in contact" until the next build, and the partner
// gathered a reaction the inactive particle no longer wrote: the stale one on the device engine,
// whatever the CPU engine's reaction buffer held at that index.)
#include <gtest/gtest.h>

#include "validation_util.hpp"

using namespace kiesel;
using namespace kiesel::testing;

TEST(DomainExit, AParticleThatLeftPushesItsPartnerNoMore) {
    Scene s = base_scene(1e-6, 1.0);
    s.gravity = {0, 0, 0};
    s.materials.push_back(material("a", 5e7, 0.3, 2500));
    s.interactions.fallback = {0.5, 0.5, 0.0};
    // A (id 0, the pair's owner) presses B by 10 um and moves up through the domain's top,
    // 0.5 um above it: it leaves in the first step.
    s.particles.push_back(sphere(0.5e-3, {0, 0, 0.99e-3}, {0, 0, 1.0}));
    s.particles.push_back(sphere(0.5e-3, {0, 0, 0}, {0, 0, 0}));
    s.domain.enabled = true;
    s.domain.min = {-2e-3, -2e-3, -1e-3};
    s.domain.max = {2e-3, 2e-3, 0.9905e-3};
    sim::Simulator sim(s, options(1));
    sim.step();
    const Frame first = sim.frame();
    ASSERT_EQ(first.active[0], 0) << "A left the domain in the first step";
    ASSERT_LT(first.velocity[1].z, 0) << "and pushed B down while it did";
    for (int k = 0; k < 3; ++k) sim.step();
    const Frame later = sim.frame();
    // No gravity, no other contact: B keeps its velocity to the bit.
    EXPECT_EQ(later.velocity[1], first.velocity[1]);
    EXPECT_EQ(later.contacts_pp, 0u);
}
