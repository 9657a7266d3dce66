#pragma once
// The carry-over rules of a pair slot's contact history, shared by both
// engines:
//  - a pair present in the old and the new Verlet list keeps its history;
//  - a new pair starts with History{} and an open slot (new_slot);
//  - a carried slot that was in contact is marked "was in contact"
//    (carried_slot): if the next pair pass finds it out of range, the contact
//    opened and its history is cleared (open_slot);
//  - on restore every saved contact is "was in contact" (restored_slot).
// The engines keep their own matching of old to new slots, because their
// lists differ in what stays put: the CPU list keeps the particles in id
// order, so the sorted rows of the old and the new list merge
// (nsearch::carry_over); the device engine re-sorts the particles in memory
// at a rebuild, so its slots find their old ones by (id, id) key
// (MatchOldSlots / TakeFrom in sim/device/device_lists.inl). Both apply the
// rules below to what they matched.
//
// The slot state has one encoding per engine, named by its type:
//  - std::uint32_t, the CPU's result word: kOpen, kWasInContact, or (in
//    contact in this step) the address of the reaction it left for the
//    partner;
//  - std::uint8_t, the device's contact byte: kOpen, or kWasInContact, which
//    is also "in contact in this step" (the reaction sits in the slot itself).
#include <cstdint>

#include "kiesel/core/hd.hpp"

namespace kiesel::contact {

template <class State>
struct SlotStates;
template <>
struct SlotStates<std::uint32_t> {
    static constexpr std::uint32_t kOpen = 0xFFFFFFFFu;
    static constexpr std::uint32_t kWasInContact = 0xFFFFFFFEu;  // after a rebuild or restore, until the pair pass
    // Words below kWasInContact address a reaction of this step.
    KIESEL_HDI static constexpr bool holds_reaction(std::uint32_t s) { return s < kWasInContact; }
};
template <>
struct SlotStates<std::uint8_t> {
    static constexpr std::uint8_t kOpen = 0;
    static constexpr std::uint8_t kWasInContact = 1;
    static constexpr std::uint8_t kInContact = kWasInContact;  // in this step: its reaction is in the slot
};

// A slot whose pair is new in the list.
template <class State>
KIESEL_HDI constexpr State new_slot() {
    return SlotStates<State>::kOpen;
}
// The state a slot carried over a rebuild takes, from its state in the old list.
template <class State>
KIESEL_HDI constexpr State carried_slot(State old) {
    return old == SlotStates<State>::kOpen ? SlotStates<State>::kOpen : SlotStates<State>::kWasInContact;
}
// The state of a saved contact on restore.
template <class State>
KIESEL_HDI constexpr State restored_slot() {
    return SlotStates<State>::kWasInContact;
}
// Whether the slot was (or, after the pair pass, is) in contact.
template <class State>
KIESEL_HDI constexpr bool was_in_contact(State s) {
    return s != SlotStates<State>::kOpen;
}
// The pair left contact (or range): its history is cleared. `history` is the
// slot's history or a reference-like view of it that takes a History.
template <class History, class State, class HistoryRef>
KIESEL_HDI void open_slot(State& state, HistoryRef&& history) {
    state = SlotStates<State>::kOpen;
    history = History{};
}

// The row [begin, end) of an inactive particle (it left the domain): every slot still in contact
// opens, so that no partner gathers a reaction from it. `history_at(k)` is slot k's history as
// open_slot takes it.
template <class History, class State, class HistoryAt>
KIESEL_HDI void open_row(std::uint32_t begin, std::uint32_t end, State* state, const HistoryAt& history_at) {
    for (std::uint32_t k = begin; k < end; ++k)
        if (was_in_contact(state[k])) open_slot<History>(state[k], history_at(k));
}

}  // namespace kiesel::contact
