#pragma once
// The device engine's vocabulary: Thrust vectors on the metered allocator
// (dvec), raw pointers and counting iterators for the functors, the keys of
// list slots, and the views the functors take (ParticleView, TriangleView).
// Part of the one device-engine source; the contract is stated at the top
// of device_engine.inl.
#ifndef KIESEL_DEVICE_NS
#error "include kiesel/sim/device/device_engine.inl with KIESEL_DEVICE_NS defined (see there)"
#endif
#include <thrust/binary_search.h>
#include <thrust/copy.h>
#include <thrust/count.h>
#include <thrust/device_vector.h>
#include <thrust/execution_policy.h>
#include <thrust/fill.h>
#include <thrust/for_each.h>
#include <thrust/functional.h>
#include <thrust/gather.h>
#include <thrust/host_vector.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/iterator/transform_iterator.h>
#include <thrust/reduce.h>
#include <thrust/scan.h>
#include <thrust/sequence.h>
#include <thrust/sort.h>
#include <thrust/transform.h>
#include <thrust/transform_reduce.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "kiesel/contact/bond_step.hpp"
#include "kiesel/contact/contact_slots.hpp"
#include "kiesel/contact/pair_contact.hpp"
#include "kiesel/contact/particle_step.hpp"
#include "kiesel/contact/periodic_step.hpp"
#include "kiesel/contact/wall_contact.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/integrate/leapfrog.hpp"
#include "kiesel/models/contact_law.hpp"
#include "kiesel/models/field_law.hpp"
#include "kiesel/models/sole_contact_law.hpp"
#include "kiesel/nsearch/bonded_pairs.hpp"
#include "kiesel/nsearch/candidates.hpp"
#include "kiesel/nsearch/cell_grid.hpp"
#include "kiesel/nsearch/cell_levels.hpp"
#include "kiesel/nsearch/morton.hpp"
#include "kiesel/nsearch/periodic_cells.hpp"
#include "kiesel/nsearch/skin_tuner.hpp"
#include "kiesel/nsearch/wall_images.hpp"
#include "kiesel/sim/bond_set.hpp"
#include "kiesel/sim/box_motion.hpp"
#include "kiesel/sim/device/device_memory.hpp"
#include "kiesel/sim/engine.hpp"
#include "kiesel/sim/frame_state.hpp"
#include "kiesel/sim/inflow.hpp"
#include "kiesel/sim/law_tables.hpp"
#include "kiesel/sim/particle_state.hpp"
#include "kiesel/sim/stability.hpp"
#include "kiesel/sim/wall_set.hpp"

namespace kiesel::sim {
void device_synchronize();  // cudaDeviceSynchronize with CUDA, nothing otherwise
}

namespace kiesel::sim::KIESEL_DEVICE_NS {
// Device memory free now (cudaMemGetInfo), or 0 where the device is the host: the automatic
// memory limit (none on the host, whose memory the operating system manages).
std::size_t free_device_bytes();

namespace {

using models::PairLaw;
using models::WallLaw;
using WallHistory = contact::WallSlotHistory<WallLaw>;
template <class T>
using dvec = thrust::device_vector<T, MeteredAllocator<T>>;
template <class T>
T* raw(dvec<T>& v) {
    return thrust::raw_pointer_cast(v.data());
}
template <class T>
const T* raw(const dvec<T>& v) {
    return thrust::raw_pointer_cast(v.data());
}
thrust::counting_iterator<std::uint32_t> count_from(std::uint32_t i) {
    return thrust::counting_iterator<std::uint32_t>(i);
}

constexpr std::uint32_t kNone = 0xFFFFFFFFu;
constexpr std::uint32_t kDeepFlag = 0x80000000u;
constexpr std::uint64_t kReorderEvery = 16;  // Morton re-sort every this many list builds

KIESEL_HDI std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

// First index in sorted keys[0, n) holding key, or kNone.
KIESEL_HDI std::uint32_t find_key(const std::uint64_t* keys, std::uint32_t n, std::uint64_t key) {
    std::uint32_t lo = 0, hi = n;
    while (lo < hi) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (keys[mid] < key)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < n && keys[lo] == key ? lo : kNone;
}

// An old list's keys, sorted, with the slot each came from: how per-slot values find their
// new slots at a rebuild.
struct OldKeysView {
    const std::uint64_t* sorted;
    const std::uint32_t* slot;
    std::uint32_t count;
    // The old slot that held `key`, or kNone.
    KIESEL_HDI std::uint32_t slot_of(std::uint64_t key) const {
        const std::uint32_t at = find_key(sorted, count, key);
        return at == kNone ? kNone : slot[at];
    }
};

// ---- the engine's arrays ---------------------------------------------------

// The particles on the device: sim::ParticleState's arrays in the engine's
// memory order (Morton re-sorted), with the id of each memory slot.
struct DeviceParticles {
    dvec<std::uint32_t> id;
    dvec<Vec3> position, velocity, angular_velocity, force, torque;
    dvec<Quat> orientation;
    dvec<real> radius, contact_radius, mass, inv_mass, inv_inertia;
    dvec<std::int32_t> material;
    dvec<std::uint8_t> active;
    dvec<real> temperature, inv_heat_capacity;  // runs with temperatures only
    dvec<Vec3> position_at_build;               // at the last list build
    dvec<Vec3> displacement;                    // runs with periodic faces only: Frame::displacement
};

// The pair list (the CSR rows of nsearch::PairList, rows sorted by partner id) with its
// per-slot state.
struct DevicePairList {
    dvec<std::uint32_t> offsets, partner;
    dvec<std::uint32_t> in_offsets, in_slots;  // transposed: slots by partner, owners by ascending id
    dvec<Vec3> tangential;                     // the tangential spring
    dvec<real> aux;                            // the model's state (LawTables::aux runs only)
    dvec<Vec3> rolling;                        // the rolling spring (LawTables::rolling runs only)
    dvec<std::uint8_t> in_contact;             // per slot: contact::SlotStates<std::uint8_t>
    dvec<Vec3> react_f, react_t;               // force and torque on the partner
    dvec<real> react_q;                        // heat into the partner (thermal runs only)
};

// The wall list (CSR rows of triangles, ascending) with its per-slot state.
struct DeviceWallList {
    dvec<std::uint32_t> offsets, triangle;
    dvec<std::uint64_t> key;  // pair_key(particle id, triangle) per slot
    dvec<WallHistory> history;
    dvec<Vec3> react_f, react_t;  // force and torque on the wall
};

// The walls' geometry now (sim::WallSet's arrays, uploaded after each move).
// The solid bonds (sim/bond_set.hpp's arrays on the device), in bond-id order.
struct DeviceBonds {
    dvec<std::uint32_t> end_i, end_j;  // particle ids
    dvec<real> diameter, initial_length;
    dvec<std::int32_t> material;
    dvec<BondState> state;
    dvec<models::BondForce> load;        // the last step's, per bond
    dvec<std::uint32_t> offsets, bonds;  // per particle id: its bonds, ascending
    dvec<std::uint32_t> slot_of;         // per particle id: its memory slot (changes when particles re-sort)

    contact::BondArrays arrays() {
        return {raw(end_i), raw(end_j), raw(diameter), raw(initial_length), raw(material), raw(state), raw(load)};
    }
    contact::BondIncidence incidence() const { return {raw(offsets), raw(bonds)}; }
};

struct DeviceWallGeometry {
    dvec<Vec3> vertices, normals;
    dvec<std::array<std::uint32_t, 3>> triangles;
    dvec<real> plane_offsets;
    dvec<std::uint32_t> triangle_wall;
    dvec<std::int32_t> material;  // per wall, like the three below
    dvec<Vec3> velocity, angular_velocity, centre;
    dvec<std::uint8_t> span;  // per wall, contact::WallImages::span (periodic runs with walls only)
};

// ---- views -----------------------------------------------------------------

// The particle arrays (contact::ParticleArrays, named as in ParticleState) with the ids of the
// memory slots: the device engine re-sorts particles along a Morton curve.
struct ParticleView : contact::ParticleArrays {
    const std::uint32_t* id;
    bool thermal;  // the run has temperatures (temperature, inv_heat_capacity set)
};

struct TriangleView {
    const Vec3* vertices;
    const std::array<std::uint32_t, 3>* triangles;
    const Vec3* normals;
    const real* plane_offsets;
};

}  // namespace
}  // namespace kiesel::sim::KIESEL_DEVICE_NS
