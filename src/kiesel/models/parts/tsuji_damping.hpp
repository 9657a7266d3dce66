#pragma once
#include <cmath>

#include "kiesel/core/constants.hpp"
#include "kiesel/core/hd.hpp"

namespace kiesel::models {

// Tsuji-form viscous damping of a Hertzian spring of stiffness S (Tsuji et
// al. 1992, as in MUSEN and Chung & Ooi 2011), shared by hertz_mindlin, jkr
// and popov_jkr: 2 sqrt(5/6) beta sqrt(S m*), with beta = ln e / sqrt(pi^2 +
// ln^2 e) <= 0 from the restitution coefficient e. The normal force
// multiplies by v_n before the square root, the tangential coefficient
// does not; the two are kept apart so that each keeps its rounding.

// The normal damping force 2 sqrt(5/6) beta v_n sqrt(S_n m*).
// Lane generic (core/lanes.hpp): R is real or one contact per SIMD lane.
template <class R>
KIESEL_HDI R tsuji_normal_damping(const R& beta, const R& v_n, const R& s_n, const R& m_eff) {
    return kTsujiDamping * beta * v_n * sqrt(s_n * m_eff);
}

// The tangential damping coefficient 2 sqrt(5/6) beta sqrt(S_t m*) (N s/m, <= 0).
template <class R>
KIESEL_HDI R tsuji_damping_coefficient(const R& beta, const R& s_t, const R& m_eff) {
    return kTsujiDamping * beta * sqrt(s_t * m_eff);
}

}  // namespace kiesel::models
