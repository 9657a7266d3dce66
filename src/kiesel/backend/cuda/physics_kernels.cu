// CUDA kernels over the shared physics headers. They compile wherever nvcc
// exists, so that every force law, the contact geometry and the integrator
// stay valid device code from the first day; the GPU simulator (issue 3)
// drives them. No physics is written here: only the per-thread loops.
#include <cstdint>

#include "kiesel/backend/cpu/pair_contact.hpp"
#include "kiesel/backend/cpu/wall_contact.hpp"
#include "kiesel/integrate/leapfrog.hpp"
#include "kiesel/models/contact_law.hpp"
#include "kiesel/nsearch/cell_grid.hpp"

namespace kiesel::backend::cuda {

// Views of the structure-of-arrays particle data (raw device pointers).
struct ParticleView {
    Vec3* position;
    Vec3* velocity;
    Vec3* angular_velocity;
    Quat* orientation;
    Vec3* force;
    Vec3* torque;
    const real* radius;
    const real* mass;
    const real* inv_mass;
    const real* inv_inertia;
    const std::int32_t* material;
    const std::uint8_t* active;
    std::uint32_t count;
};

// Half-list pair pass: one thread per particle, results per slot so that a
// second kernel can gather them in partner order (no atomics).
template <class Model>
__global__ void pair_pass_kernel(ParticleView p, const std::uint32_t* offsets, const std::uint32_t* partner,
                                 typename Model::History* history, const typename Model::Params* params,
                                 std::uint32_t materials, PairContactResult* slot_result, std::uint8_t* in_contact,
                                 real dt) {
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= p.count || !p.active[i]) return;
    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k) {
        const std::uint32_t j = partner[k];
        PairContactResult r;
        const PairBodies b{p.position[i],
                           p.position[j],
                           p.velocity[i],
                           p.velocity[j],
                           p.angular_velocity[i],
                           p.angular_velocity[j],
                           p.radius[i],
                           p.radius[j],
                           p.mass[i],
                           p.mass[j],
                           0,
                           0};
        const bool touching = p.active[j] && evaluate_pair<Model>(params[p.material[i] * materials + p.material[j]],
                                                                  history[k], b, p.radius[i] + p.radius[j], dt, r);
        if (!touching) history[k] = typename Model::History{};
        in_contact[k] = touching ? 1 : 0;
        slot_result[k] = r;
    }
}

// Gathers own and incoming slot results in partner order and integrates.
__global__ void gather_integrate_kernel(ParticleView p, const std::uint32_t* offsets, const std::uint32_t* in_offsets,
                                        const std::uint32_t* in_slots, const PairContactResult* slot_result,
                                        const std::uint8_t* in_contact, Vec3 gravity, real kick_dt, real dt) {
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= p.count || !p.active[i]) return;
    Vec3 f{}, t{};
    for (std::uint32_t k = offsets[i]; k < offsets[i + 1]; ++k)
        if (in_contact[k]) {
            f += slot_result[k].force_i;
            t += slot_result[k].torque_i;
        }
    for (std::uint32_t s = in_offsets[i]; s < in_offsets[i + 1]; ++s) {
        const std::uint32_t k = in_slots[s];
        if (in_contact[k]) {
            f -= slot_result[k].force_i;
            t += slot_result[k].torque_j;
        }
    }
    p.force[i] = f;
    p.torque[i] = t;
    integrate::kick_drift(p.position[i], p.velocity[i], f * p.inv_mass[i] + gravity, kick_dt, dt);
    integrate::kick(p.angular_velocity[i], t * p.inv_inertia[i], kick_dt);
    integrate::rotate_orientation(p.orientation[i], p.angular_velocity[i], dt);
}

// Cell index of every particle (binning by sort starts here).
__global__ void cell_index_kernel(const Vec3* position, std::uint32_t count, nsearch::CellGrid grid,
                                  std::uint32_t* cell) {
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < count) cell[i] = grid.cell_of(position[i]);
}

// Closest-point test of particle-triangle candidates.
__global__ void wall_touch_kernel(const Vec3* position, const real* radius, const std::uint32_t* particle,
                                  const std::uint32_t* triangle, std::uint32_t count, const Vec3* vertices,
                                  const std::array<std::uint32_t, 3>* triangles, WallTouch* touches,
                                  std::uint8_t* touching) {
    const std::uint32_t k = blockIdx.x * blockDim.x + threadIdx.x;
    if (k >= count) return;
    WallTouch t;
    t.slot = k;
    t.triangle = triangle[k];
    const std::uint32_t i = particle[k];
    touching[k] = touch_triangle(position[i], radius[i], vertices, triangles[t.triangle], t) ? 1 : 0;
    touches[k] = t;
}

// One instantiation per model of the registry.
template __global__ void pair_pass_kernel<models::PairLaw>(ParticleView, const std::uint32_t*, const std::uint32_t*,
                                                           models::PairLaw::History*, const models::PairLaw::Params*,
                                                           std::uint32_t, PairContactResult*, std::uint8_t*, real);

}  // namespace kiesel::backend::cuda
