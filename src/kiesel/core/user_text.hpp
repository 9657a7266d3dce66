#pragma once
// User text in messages: bytes of a user's file (a scene value, a CSV header, a key) are quoted in
// error messages, and a binary or UTF-16 file would put control bytes on the terminal (or cut
// the message at a NUL). printable() escapes what cannot be shown; text_file_problem() names the
// likely cause when a file that should be text is not.
#include <cstddef>
#include <string>
#include <string_view>

namespace kiesel {

namespace user_text_detail {

// Length of the well-formed UTF-8 sequence of 2 to 4 bytes at s[i], 0 if there is none (an ASCII
// byte, a stray continuation byte, an overlong form, a surrogate, beyond U+10FFFF, cut short).
inline std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b0 = byte(i);
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xbf;  // allowed range of the second byte
    if (b0 >= 0xc2 && b0 <= 0xdf) {
        n = 2;
    } else if (b0 >= 0xe0 && b0 <= 0xef) {
        n = 3;
        if (b0 == 0xe0) lo = 0xa0;  // overlong
        if (b0 == 0xed) hi = 0x9f;  // UTF-16 surrogates
    } else if (b0 >= 0xf0 && b0 <= 0xf4) {
        n = 4;
        if (b0 == 0xf0) lo = 0x90;  // overlong
        if (b0 == 0xf4) hi = 0x8f;  // beyond U+10FFFF
    } else {
        return 0;
    }
    if (i + n > s.size()) return 0;
    if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
    for (std::size_t k = 2; k < n; ++k)
        if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
    return n;
}

}  // namespace user_text_detail

// `s` with every byte that a terminal would not show as text escaped: tab, newline and carriage
// return as \t \n \r, other control bytes, DEL and bytes that are not part of well-formed UTF-8
// as \xNN (lower-case hex). Printable ASCII and valid UTF-8 (umlauts, CJK) stay as they are, and
// backslashes are kept, so escaping twice changes nothing and Windows paths read as typed.
inline std::string printable(std::string_view s) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
            ++i;
            continue;
        }
        if (const std::size_t n = user_text_detail::utf8_sequence_length(s, i)) {
            out.append(s.substr(i, n));
            i += n;
            continue;
        }
        if (c == '\t')
            out += "\\t";
        else if (c == '\n')
            out += "\\n";
        else if (c == '\r')
            out += "\\r";
        else {
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 0xf];
        }
        ++i;
    }
    return out;
}

// Why `data`, the content of a file that should be UTF-8 text (a scene, a CSV or ASCII STL file),
// is not, or "" when it looks like text:
// - a UTF-16 or UTF-32 byte-order mark (FF FE or FE FF first), or ASCII with a NUL byte after or
//   before every character (UTF-16 without the mark): "UTF-16 text ...: save it as UTF-8";
// - a NUL byte anywhere (no text file holds one; binaries and UTF-16 without a mark do):
//   "not a text file (a NUL byte on line N)";
// - more than 10 % of the first 4096 bytes neither text nor white space (a binary file): "not a
//   text file (N of the first M bytes are binary)".
// A UTF-8 byte-order mark (EF BB BF) is text.
inline std::string text_file_problem(std::string_view data) {
    const auto starts_with = [&](std::string_view prefix) { return data.substr(0, prefix.size()) == prefix; };
    if (starts_with("\xff\xfe") || starts_with("\xfe\xff"))
        return "UTF-16 text (it starts with a UTF-16 byte-order mark): save it as UTF-8";
    if (starts_with(std::string_view("\0\0\xfe\xff", 4))) return "UTF-32 text: save it as UTF-8";
    // UTF-16 without a mark: ASCII characters each with a NUL after (little-endian) or before them.
    const std::string_view pairs = data.substr(0, 256);
    std::size_t le = 0, be = 0;
    for (std::size_t i = 0; i + 1 < pairs.size(); i += 2) {
        le += pairs[i] != '\0' && pairs[i + 1] == '\0';
        be += pairs[i] == '\0' && pairs[i + 1] != '\0';
    }
    const std::size_t n_pairs = pairs.size() / 2;
    if (n_pairs >= 2 && (le * 10 >= n_pairs * 9 || be * 10 >= n_pairs * 9))
        return "UTF-16 text (every other byte is NUL): save it as UTF-8";
    if (const std::size_t nul = data.find('\0'); nul != std::string_view::npos) {
        std::size_t line = 1;
        for (std::size_t i = 0; i < nul; ++i) line += data[i] == '\n';
        return "not a text file (a NUL byte on line " + std::to_string(line) + ")";
    }
    const std::string_view head = data.substr(0, 4096);
    std::size_t binary = 0;
    for (std::size_t i = 0; i < head.size();) {
        const unsigned char c = static_cast<unsigned char>(head[i]);
        if ((c >= 0x20 && c < 0x7f) || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
            ++i;
        } else if (const std::size_t n = user_text_detail::utf8_sequence_length(head, i)) {
            i += n;
        } else {
            ++binary;
            ++i;
        }
    }
    // A multi-byte character cut at byte 4096 counts as one binary byte: far below the threshold.
    if (binary * 10 > head.size())
        return "not a text file (" + std::to_string(binary) + " of the first " + std::to_string(head.size()) +
               " bytes are binary)";
    return "";
}

}  // namespace kiesel
