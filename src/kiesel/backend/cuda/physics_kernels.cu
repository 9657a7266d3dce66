#include "kiesel/core/vec3.hpp"
__global__ void kiesel_placeholder_kernel(kiesel::Vec3* v) { v[0] = kiesel::cross(v[1], v[2]); }
