#pragma once
// Limits that more than one module checks, written once so that the earliest check (the scene
// reader) and the one that would fail later (the results writer) cannot drift apart.
#include <cstddef>

namespace kiesel {

// The most bytes of text a results file holds in one string attribute or dataset (all its
// strings together); the reader refuses more, so that a damaged size gives an error, not a huge
// allocation. The scene's text is stored whole, so a scene file may not be larger either.
inline constexpr std::size_t kMaxStoredTextBytes = std::size_t{64} << 20;

}  // namespace kiesel
