#include "kiesel/sim/frame_state.hpp"

namespace kiesel::sim {

SavedContacts saved_contacts(const ContactHistory& h, std::size_t n) {
    SavedContacts s;
    s.pair_offsets.assign(n + 1, 0);
    for (std::size_t k = 0; k < h.pair_count(); ++k) ++s.pair_offsets[h.pair_ids[2 * k] + 1];
    for (std::size_t i = 0; i < n; ++i) s.pair_offsets[i + 1] += s.pair_offsets[i];
    s.partner.resize(h.pair_count());
    s.pair_history.resize(h.pair_count());
    for (std::size_t k = 0; k < h.pair_count(); ++k) {  // sorted input: rows fill in order
        s.partner[k] = h.pair_ids[2 * k + 1];
        s.pair_history[k].tangential = h.pair_tangential[k];
        if (k < h.pair_aux.size()) s.pair_history[k].aux = h.pair_aux[k];
        if (k < h.pair_rolling.size()) s.pair_history[k].rolling = h.pair_rolling[k];
    }
    s.wall_offsets.assign(n + 1, 0);
    for (std::size_t k = 0; k < h.wall_count(); ++k) ++s.wall_offsets[h.wall_ids[2 * k] + 1];
    for (std::size_t i = 0; i < n; ++i) s.wall_offsets[i + 1] += s.wall_offsets[i];
    s.triangle.resize(h.wall_count());
    s.wall_history.assign(h.wall_count(), {});
    for (std::size_t k = 0; k < h.wall_count(); ++k) {
        s.triangle[k] = h.wall_ids[2 * k + 1];
        s.wall_history[k].model.tangential = h.wall_tangential[k];
        if (k < h.wall_aux.size()) s.wall_history[k].model.aux = h.wall_aux[k];
        if (k < h.wall_rolling.size()) s.wall_history[k].model.rolling = h.wall_rolling[k];
        s.wall_history[k].active = 1;
    }
    return s;
}

void reserve_contacts(ContactHistory& h, std::size_t pairs, std::size_t walls, KeptHistory kept) {
    h.pair_ids.reserve(2 * pairs);
    h.pair_tangential.reserve(pairs);
    if (kept.aux) h.pair_aux.reserve(pairs);
    if (kept.rolling) h.pair_rolling.reserve(pairs);
    h.wall_ids.reserve(2 * walls);
    h.wall_tangential.reserve(walls);
    if (kept.aux) h.wall_aux.reserve(walls);
    if (kept.rolling) h.wall_rolling.reserve(walls);
}

void add_pair_contact(ContactHistory& h, std::uint32_t i, std::uint32_t j, const models::PairHistory& s,
                      KeptHistory kept) {
    h.pair_ids.push_back(i);
    h.pair_ids.push_back(j);
    h.pair_tangential.push_back(s.tangential);
    if (kept.aux) h.pair_aux.push_back(s.aux);
    if (kept.rolling) h.pair_rolling.push_back(s.rolling);
}

void add_wall_contact(ContactHistory& h, std::uint32_t i, std::uint32_t triangle, const models::PairHistory& s,
                      KeptHistory kept) {
    h.wall_ids.push_back(i);
    h.wall_ids.push_back(triangle);
    h.wall_tangential.push_back(s.tangential);
    if (kept.aux) h.wall_aux.push_back(s.aux);
    if (kept.rolling) h.wall_rolling.push_back(s.rolling);
}

std::uint64_t inactive_count(const Frame& f) {
    std::uint64_t inactive = 0;
    for (const std::uint8_t a : f.active) inactive += a ? 0 : 1;
    return inactive;
}

}  // namespace kiesel::sim
