#pragma once
#include <cstdint>

namespace kiesel::contact {

// Wall reactions (the force and torque of all particle contacts on a wall) are summed per block
// of this many consecutive particle ids, serially in (id, triangle) order within a block, and the
// blocks' sums are then added in block order. Both engines keep this order, so a wall's load has
// the same bits for any thread count, skin or memory order, and on cpu and device-host alike.
// The block is also the CPU engine's unit of work in its gather: 512 ids give a 10k-particle run
// 20 blocks to share between the threads (4096 gave 3, and the second thread idled a third of
// the gather).
constexpr std::uint32_t kWallReactionBlock = 512;

}  // namespace kiesel::contact
