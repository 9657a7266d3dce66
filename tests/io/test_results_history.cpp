// The contact history saved with each frame reads back bit for bit, and a
// frame saved without one reads back as such.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_writer.hpp"

using namespace kiesel;

namespace {

Scene tiny_scene() {
    Scene s;
    s.time_step = 1e-6;
    s.end_time = 1e-3;
    s.save_interval = 1e-4;
    s.materials.push_back({"m", 2500, 1e7, 0.3, {}});
    for (int i = 0; i < 3; ++i) {
        ParticleInit p;
        p.radius = p.contact_radius = 1e-3;
        p.position = {i * 2e-3, 0, 0};
        s.particles.push_back(p);
    }
    return s;
}

Frame frame_of(const Scene& s, double t, std::uint64_t step) {
    Frame f;
    f.time = t;
    f.step = step;
    const std::size_t n = s.particles.size();
    f.position.assign(n, Vec3{1, 2, 3});
    f.velocity.assign(n, Vec3{});
    f.angular_velocity.assign(n, Vec3{});
    f.orientation.assign(n, Quat{});
    f.force.assign(n, Vec3{});
    f.torque.assign(n, Vec3{});
    f.active.assign(n, 1);
    return f;
}

TEST(ResultsHistory, RoundTripAcrossFrames) {
    const auto path = (std::filesystem::temp_directory_path() / "kiesel_history_test.h5").string();
    const Scene s = tiny_scene();
    Frame a = frame_of(s, 0, 0);
    a.history.valid = true;  // valid and empty: no contacts yet
    Frame b = frame_of(s, 1e-4, 100);
    b.history.valid = true;
    b.history.pair_ids = {0, 1, 1, 2};
    b.history.pair_tangential = {{1e-7, -2e-8, 0.1234567890123456e-9}, {-0.0, 5e-300, 3}};
    b.history.wall_ids = {2, 7};
    b.history.wall_tangential = {{4, 5, 6}};
    b.history.skin_factor = 0.37;
    Frame c = frame_of(s, 2e-4, 200);  // no history
    {
        io::ResultsWriter w(path, s);
        w.write_frame(a);
        w.write_frame(b);
        w.write_frame(c);
    }
    const io::ResultsReader r(path);
    ASSERT_EQ(r.frame_count(), 3u);
    const Frame ra = r.read_frame(0), rb = r.read_frame(1), rc = r.read_frame(2);
    EXPECT_TRUE(ra.history.valid);
    EXPECT_EQ(ra.history.pair_count(), 0u);
    EXPECT_TRUE(rb.history.valid);
    EXPECT_EQ(rb.history.pair_ids, b.history.pair_ids);
    EXPECT_EQ(rb.history.wall_ids, b.history.wall_ids);
    ASSERT_EQ(rb.history.pair_count(), 2u);
    EXPECT_EQ(std::memcmp(rb.history.pair_tangential.data(), b.history.pair_tangential.data(), 2 * sizeof(Vec3)), 0);
    EXPECT_EQ(rb.history.wall_tangential[0], b.history.wall_tangential[0]);
    EXPECT_EQ(rb.history.skin_factor, 0.37);
    EXPECT_FALSE(rc.history.valid);
    std::filesystem::remove(path);
}

}  // namespace
