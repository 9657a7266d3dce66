#pragma once
// Byte counts as the run's resource checks (disk_check, memory_check) compute and print them: sums
// of sizes that saturate instead of wrapping (a huge scene must read as "too large", not as a
// small number), and sizes in binary units with the exact count.
#include <cstdint>
#include <limits>
#include <string>

#include <fmt/format.h>

namespace kiesel::run {

// a * b + c, saturating at the largest std::uint64_t instead of wrapping.
inline std::uint64_t saturating_mul_add(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
    constexpr std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    if (a != 0 && b > (max - c) / a) return max;
    return a * b + c;
}

// "1.2 GiB (1288490188 B)", or "1000 B" below a KiB.
inline std::string byte_count_text(std::uint64_t bytes) {
    static constexpr const char* kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    double v = static_cast<double>(bytes);
    int u = 0;
    while (v >= 1024 && u < 6) {
        v /= 1024;
        ++u;
    }
    return u == 0 ? fmt::format("{} B", bytes) : fmt::format("{:.1f} {} ({} B)", v, kUnits[u], bytes);
}

// "1 frame", "21 frames".
inline std::string counted(std::uint64_t n, const char* word) {
    return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

}  // namespace kiesel::run
