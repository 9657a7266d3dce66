#pragma once
// Frame <-> engine state, the parts both engines share: the saved contacts
// as rows of lists for restore(), the contact history a snapshot saves, and
// the particle counts of a restored frame. The engines keep their own copies
// of the particle arrays (the device engine reorders them by id).
#include <cstdint>
#include <vector>

#include "kiesel/contact/wall_contact.hpp"
#include "kiesel/core/frame.hpp"
#include "kiesel/models/contact_state.hpp"

namespace kiesel::sim {

// A saved frame's contacts as CSR rows per particle (ids are indices: the
// state arrives in id order), with their histories. These become the
// "previous" lists of a restored engine: the first step's rebuild carries
// them over like any other rebuild does. Every saved contact was in contact.
struct SavedContacts {
    std::vector<std::uint32_t> pair_offsets;  // n + 1
    std::vector<std::uint32_t> partner;       // ascending within a row (the history is sorted)
    std::vector<models::PairHistory> pair_history;
    std::vector<std::uint32_t> wall_offsets;                           // n + 1
    std::vector<std::uint32_t> triangle;                               // ascending within a row
    std::vector<contact::WallSlot<models::PairHistory>> wall_history;  // active = 1
};
SavedContacts saved_contacts(const ContactHistory& h, std::size_t n);

// What a run keeps of PairHistory beyond the tangential spring (LawTables'
// flags): the parts a snapshot saves.
struct KeptHistory {
    bool aux = false;      // the model state
    bool rolling = false;  // the rolling spring (rolling_model: epsd)
};

// Room for `pairs` pair and `walls` wall contacts, so that the adds below do not grow the arrays
// by doubling (a frame of 100k particles in a dense bed would hold 4 MB of slack).
void reserve_contacts(ContactHistory& h, std::size_t pairs, std::size_t walls, KeptHistory kept);
// Appends one contact of the last step to a history being saved (in (id, id)
// order); the model state and the rolling spring only when the run keeps them.
void add_pair_contact(ContactHistory& h, std::uint32_t i, std::uint32_t j, const models::PairHistory& s,
                      KeptHistory kept);
void add_wall_contact(ContactHistory& h, std::uint32_t i, std::uint32_t triangle, const models::PairHistory& s,
                      KeptHistory kept);

// Particles of a frame that left the domain.
std::uint64_t inactive_count(const Frame& f);

}  // namespace kiesel::sim
