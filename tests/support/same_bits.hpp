#pragma once
// Whether two values or two arrays hold the same bytes: the tests' "same bits" (results do not
// depend on the thread count, the skin, the search, the engine or a resume).
#include <cstring>
#include <vector>

namespace kiesel::testing {

// (memcmp of empty vectors would pass it null pointers: undefined, and UBSan says so.)
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// One value's bytes (for the members of a struct with padding, compared one by one).
template <class T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

}  // namespace kiesel::testing
