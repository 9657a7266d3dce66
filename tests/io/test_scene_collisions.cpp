// The `collisions` section of scene files (docs/scene.md "collisions"): off without it, its keys,
// and bad values named by file, line and field.
#include <gtest/gtest.h>

#include <string>

#include "kiesel/io/scene/scene_reader.hpp"
#include "support/scene_file.hpp"

namespace kiesel::io {
namespace {

using kiesel::testing::BadScene;
using kiesel::testing::kGlassHead;

Scene parse(const std::string& text) { return parse_scene(text, "scene.yaml", ""); }

TEST(SceneCollisions, OffWithoutTheSection) {
    const Scene s = parse(kGlassHead);
    EXPECT_FALSE(s.collisions.any());
    EXPECT_EQ(s.collisions.min_normal_force, 0);
}

TEST(SceneCollisions, TheSectionTurnsThemOnWithItsKeys) {
    const Scene all = parse(kGlassHead + "collisions: {}\n");
    EXPECT_TRUE(all.collisions.pairs && all.collisions.walls);
    const Scene pw = parse(kGlassHead +
                           "collisions:\n"
                           "  contacts: particle-wall\n"
                           "  min_normal_force: 0.5\n"
                           "  min_impact_speed: 0.02\n");
    EXPECT_FALSE(pw.collisions.pairs);
    EXPECT_TRUE(pw.collisions.walls);
    EXPECT_EQ(pw.collisions.min_normal_force, 0.5);
    EXPECT_EQ(pw.collisions.min_impact_speed, 0.02);
    const Scene pp = parse(kGlassHead + "collisions: {contacts: particle-particle}\n");
    EXPECT_TRUE(pp.collisions.pairs);
    EXPECT_FALSE(pp.collisions.walls);
    EXPECT_FALSE(parse(kGlassHead + "collisions: {enabled: false, contacts: all}\n").collisions.any());
}

TEST(SceneCollisions, BadValuesNameTheFieldAndLine) {
    const BadScene cases[] = {
        {"unknown kind",
         kGlassHead + "collisions:\n  contacts: walls\n",
         {11, "collisions.contacts", "unknown contacts 'walls' (valid: all, particle-particle, particle-wall)"}},
        {"negative force",
         kGlassHead + "collisions:\n  min_normal_force: -1\n",
         {11, "collisions.min_normal_force", ">= 0"}},
        {"speed not a number",
         kGlassHead + "collisions:\n  min_impact_speed: fast\n",
         {11, "collisions.min_impact_speed", "number"}},
        {"unknown key", kGlassHead + "collisions:\n  min_speed: 1\n", {11, "collisions.min_speed", "unknown key"}},
        {"not a map", kGlassHead + "collisions: yes\n", {10, "collisions", "map"}},
    };
    for (const BadScene& c : cases) kiesel::testing::expect_scene_error(c);
}

}  // namespace
}  // namespace kiesel::io
