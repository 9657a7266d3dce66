#include <gtest/gtest.h>

#include "kiesel/core/quat.hpp"
#include "kiesel/core/vec3.hpp"

using kiesel::Vec3;

TEST(Vec3, CrossAndDot) {
    const Vec3 a{1, 0, 0}, b{0, 1, 0};
    EXPECT_EQ(kiesel::cross(a, b), (Vec3{0, 0, 1}));
    EXPECT_DOUBLE_EQ(kiesel::dot(a + b, a - b), 0.0);
    EXPECT_DOUBLE_EQ(kiesel::norm(Vec3{3, 4, 12}), 13.0);
}

TEST(Quat, RotationVectorRotatesByAngle) {
    const auto q = kiesel::from_rotation_vector({0, 0, M_PI / 2});
    const Vec3 r = kiesel::rotate(q, {1, 0, 0});
    EXPECT_NEAR(r.x, 0.0, 1e-15);
    EXPECT_NEAR(r.y, 1.0, 1e-15);
    EXPECT_NEAR(r.z, 0.0, 1e-15);
}
