#pragma once
// Checks of the numeric option values, on the text as typed, before CLI11 converts it. CLI11's own
// conversions let values through that a user did not mean: an unsigned option takes "-3" (it
// wraps to 2^64 - 3) and "18446744073709551617" (it wraps to 1), a double takes "nan" (which no
// range check rejects), and its range messages print DBL_MAX in 309 digits. Each validator here
// accepts only a plain decimal number in its range; its message, which CLI11 prefixes with the
// option's name, says the value and the range in short numbers:
//   --every: got '-3'; expected a whole number from 1 to 1000000000
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "kiesel/core/user_text.hpp"

namespace kiesel::cli {

// The value as typed, quoted for the message (escaped: it could hold control bytes).
inline std::string quoted_value(const std::string& value) { return "'" + printable(value) + "'"; }

// A whole number in [min, max], digits only (an optional leading '+'): no sign, no fraction, no
// exponent, no wrap-around.
inline CLI::Validator whole_number(std::uint64_t min, std::uint64_t max) {
    const std::string range = fmt::format("a whole number from {} to {}", min, max);
    return CLI::Validator(
        [min, max, range](std::string& value) -> std::string {
            std::string_view s = value;
            if (!s.empty() && s.front() == '+') s.remove_prefix(1);
            std::uint64_t v = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            const bool digits = !s.empty() && std::isdigit(static_cast<unsigned char>(s.front()));
            if (!digits || ec != std::errc() || end != s.data() + s.size() || v < min || v > max)
                return "got " + quoted_value(value) + "; expected " + range;
            return "";
        },
        fmt::format("{}..{}", min, max), "whole_number");
}

// A finite number, > 0 (`positive`) or >= 0, of the quantity `what` ("a time in s").
inline CLI::Validator finite_number(const std::string& what, bool positive) {
    const std::string range = fmt::format("{}, a finite number {} 0", what, positive ? ">" : ">=");
    return CLI::Validator(
        [positive, range](std::string& value) -> std::string {
            std::string_view s = value;
            if (!s.empty() && s.front() == '+') s.remove_prefix(1);
            double v = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            // from_chars reads "inf" and "nan" as numbers; they are not finite, so they fail below.
            if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v) ||
                (positive ? !(v > 0) : !(v >= 0)))
                return "got " + quoted_value(value) + "; expected " + range;
            return "";
        },
        positive ? "> 0" : ">= 0", "finite_number");
}

// The largest --device-memory-limit: 1 PiB, far above any GPU's memory, far below 2^64 bytes.
inline constexpr std::uint64_t kMaxSizeValue = std::uint64_t{1} << 50;

// A size in bytes: a number (a fraction is allowed: 1.5GB) and an optional unit, B, kB, MB, GB,
// TB (powers of 1000) or KiB, MiB, GiB, TiB (powers of 1024), in any case; at most 1 PiB. Turns
// the value into its byte count (a transform: the option then converts a plain integer).
inline CLI::Validator size_value() {
    return CLI::Validator(
        [](std::string& value) -> std::string {
            const std::string bad = "got " + quoted_value(value) +
                                    "; expected a size from 0 to 1 PiB such as 20GB or 512MiB (kB = 1000 B, KiB = "
                                    "1024 B)";
            std::string_view s = value;
            double number = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), number);
            if (s.empty() || !std::isdigit(static_cast<unsigned char>(s.front())) || ec != std::errc()) return bad;
            std::string unit(end, s.data() + s.size());
            for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (!unit.empty() && unit.front() == ' ') unit.erase(0, 1);
            double factor = 0;
            const std::pair<const char*, double> units[] = {
                {"", 1},      {"b", 1},        {"kb", 1e3},     {"mb", 1e6},     {"gb", 1e9},
                {"tb", 1e12}, {"kib", 0x1p10}, {"mib", 0x1p20}, {"gib", 0x1p30}, {"tib", 0x1p40},
                {"pb", 1e15}, {"pib", 0x1p50}, {"k", 1e3},      {"m", 1e6},      {"g", 1e9}};
            for (const auto& [name, f] : units)
                if (unit == name) factor = f;
            const double bytes = number * factor;
            if (factor == 0 || !std::isfinite(bytes) || bytes > static_cast<double>(kMaxSizeValue)) return bad;
            value = std::to_string(static_cast<std::uint64_t>(bytes));
            return "";
        },
        "", "size_value");
}

}  // namespace kiesel::cli
