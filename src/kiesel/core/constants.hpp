#pragma once
// Mathematical and physical constants of more than one model, written once.
#include "kiesel/core/real.hpp"

namespace kiesel {

inline constexpr real kPi = 3.14159265358979323846;  // the double nearest pi (as M_PI)
inline constexpr real kPi2 = kPi * kPi;              // pi^2, rounded once: 9.869604401089358

// 2 sqrt(5/6), the factor of Tsuji et al.'s (1992) viscous damping of a
// Hertzian spring, F = 2 sqrt(5/6) beta v sqrt(S m*) (parts/tsuji_damping.hpp).
inline constexpr real kTsujiDamping = 1.8257418583505538;

}  // namespace kiesel
