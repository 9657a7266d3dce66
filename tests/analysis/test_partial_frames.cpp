// The reader-side layer the analysers stand on: frames read in part, and interpolated in part.
#include <gtest/gtest.h>

#include "io/results_test_files.hpp"
#include "kiesel/io/results/frame_interpolation.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "support/temp_dir.hpp"

namespace kiesel::testing {
namespace {

class PartialFrames : public TempDirTest {
protected:
    PartialFrames() : TempDirTest("partial_frames") {}
};

TEST_F(PartialFrames, ReadOnlyTheNamedDatasetsAndInterpolateThem) {
    const Scene s = tool_scene(3);
    write_tool_file(path("tool.h5"), s, 3);
    const io::ResultsReader r(path("tool.h5"));
    const Frame whole = r.read_frame(1);
    const Frame part = r.read_frame(1, {"velocity", "wall_force"});
    EXPECT_EQ(part.time, whole.time);
    EXPECT_EQ(part.step, whole.step);
    EXPECT_EQ(part.contacts_pw, whole.contacts_pw);  // the per-frame scalars always come
    EXPECT_EQ(part.velocity, whole.velocity);
    EXPECT_TRUE(part.position.empty());
    EXPECT_TRUE(part.force.empty());
    ASSERT_EQ(part.walls.size(), 1u);
    EXPECT_EQ(part.walls[0].force, whole.walls[0].force);
    EXPECT_EQ(part.walls[0].offset, Vec3{});  // not read
    EXPECT_FALSE(part.history.valid);
    // between frames 1 and 2: the arrays read are blended, the others stay empty
    const Frame a = r.read_frame(1, {"position"}), b = r.read_frame(2, {"position"});
    const double t = 0.25 * a.time + 0.75 * b.time;
    const Frame f = io::interpolate_between(a, b, t);
    ASSERT_EQ(f.position.size(), 3u);
    EXPECT_TRUE(f.velocity.empty());
    // tool_frame: position x = k + i, so 1.75 + i at k = 1.75
    EXPECT_NEAR(f.position[2].x, 3.75, 1e-12);
    EXPECT_EQ(f.position, io::interpolate_frame(r, t).position);
}

}  // namespace
}  // namespace kiesel::testing
