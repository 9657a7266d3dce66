#include "kiesel/io/scene/stl_reader.hpp"

#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "kiesel/core/error.hpp"

namespace kiesel::io {

namespace {

using Soup = std::vector<std::array<Vec3, 3>>;

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kPreambleBytes = kHeaderBytes + 4;  // header + uint32 triangle count
constexpr std::size_t kFacetBytes = 50;                   // normal, 3 vertices (12 float32), uint16 attribute

// Reads the whole file. Reading in chunks until EOF (rather than trusting a
// size query) also works for pipes and reports EISDIR for directories; the
// allocation is bounded by what the file really holds.
std::string read_file(const std::string& path) {
    errno = 0;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw InputError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
    std::string data;
    char chunk[1 << 16];
    for (;;) {
        const std::size_t got = std::fread(chunk, 1, sizeof chunk, f.get());
        data.append(chunk, got);
        if (got < sizeof chunk) break;
    }
    if (std::ferror(f.get())) throw InputError(path, 0, "", std::string("cannot read: ") + std::strerror(errno));
    return data;
}

// Byte by byte, so the host's endianness does not matter (STL is little-endian).
std::uint32_t load_u32_le(const char* p) {
    const auto* b = reinterpret_cast<const unsigned char*>(p);
    return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
}

float load_f32_le(const char* p) {
    std::uint32_t bits = load_u32_le(p);
    return std::bit_cast<float>(bits);
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// True when the data starts with the keyword "solid" (after optional
// whitespace) and holds no NUL byte: a text file. Binary files often carry
// "solid" in their header too, but their float data has NULs.
bool looks_ascii(std::string_view data) {
    std::size_t i = 0;
    while (i < data.size() && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
    if (data.size() - i < 5) return false;
    for (int k = 0; k < 5; ++k)
        if ((data[i + k] | 0x20) != "solid"[k]) return false;
    if (i + 5 < data.size() &&
        !(data[i + 5] == ' ' || data[i + 5] == '\t' || data[i + 5] == '\r' || data[i + 5] == '\n'))
        return false;
    return data.find('\0') == std::string_view::npos;
}

Soup parse_binary(const std::string& path, std::string_view data) {
    const std::uint64_t count = load_u32_le(data.data() + kHeaderBytes);
    Soup soup;
    soup.reserve(count);  // bounded: the caller checked size == 84 + 50 * count
    for (std::uint64_t t = 0; t < count; ++t) {
        const std::size_t offset = kPreambleBytes + t * kFacetBytes;
        const char* p = data.data() + offset + 12;  // skip the stored normal: we recompute it
        std::array<Vec3, 3> tri;
        for (int k = 0; k < 3; ++k) {
            tri[k] = {load_f32_le(p), load_f32_le(p + 4), load_f32_le(p + 8)};
            if (!finite(tri[k]))
                throw InputError(path, 0, "",
                                 "non-finite vertex coordinate in triangle " + std::to_string(t) + " at byte offset " +
                                     std::to_string(offset + 12 + 12 * k));
            p += 12;
        }
        soup.push_back(tri);
    }
    return soup;
}

// Whitespace-separated tokens with 1-based line numbers. CR counts as
// whitespace, so CRLF files need nothing special.
class Tokenizer {
public:
    explicit Tokenizer(std::string_view data) : data_(data) {}

    // Next token, or an empty view at end of input; line() is then the token's line.
    std::string_view next() {
        skip_space();
        const std::size_t start = pos_;
        while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
        return data_.substr(start, pos_ - start);
    }

    // Skips the rest of the current line (the free-form name after solid/endsolid).
    void skip_line() {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
    }

    int line() const { return line_; }

private:
    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

    void skip_space() {
        while (pos_ < data_.size() && is_space(data_[pos_])) {
            if (data_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }

    std::string_view data_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

bool keyword_is(std::string_view token, std::string_view keyword) {
    if (token.size() != keyword.size()) return false;
    for (std::size_t i = 0; i < token.size(); ++i)
        if ((token[i] | 0x20) != keyword[i]) return false;  // exporters differ in case ("SOLID", "Facet")
    return true;
}

// Quotes a token for an error message: bounded length, no control bytes, so
// garbage input cannot produce an unreadable or huge message.
std::string describe(std::string_view token) {
    if (token.empty()) return "end of file";
    std::string s = "'";
    for (std::size_t i = 0; i < token.size() && i < 40; ++i) {
        const unsigned char c = static_cast<unsigned char>(token[i]);
        s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    }
    if (token.size() > 40) s += "...";
    return s + "'";
}

class AsciiParser {
public:
    AsciiParser(const std::string& path, std::string_view data) : path_(path), tok_(data) {}

    Soup parse() {
        std::string_view t = tok_.next();
        do {
            if (!keyword_is(t, "solid")) fail("expected 'solid', got " + describe(t));
            tok_.skip_line();
            for (;;) {
                t = tok_.next();
                if (keyword_is(t, "endsolid")) break;
                if (!keyword_is(t, "facet")) fail("expected 'facet' or 'endsolid', got " + describe(t));
                parse_facet();
            }
            tok_.skip_line();
            t = tok_.next();
        } while (!t.empty());  // several solids may follow each other
        return std::move(soup_);
    }

private:
    [[noreturn]] void fail(const std::string& why) const { throw InputError(path_, tok_.line(), "", why); }

    void expect(std::string_view keyword) {
        const std::string_view t = tok_.next();
        if (!keyword_is(t, keyword)) fail("expected '" + std::string(keyword) + "', got " + describe(t));
    }

    real number() {
        std::string_view t = tok_.next();
        const std::string_view original = t;
        if (t.empty()) fail("expected a number, got end of file");
        if (t.front() == '+') t.remove_prefix(1);  // from_chars rejects a leading '+', C printf may write one
        double value = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec == std::errc::result_out_of_range) fail("number out of range: " + describe(original));
        if (ec != std::errc() || end != t.data() + t.size()) fail("expected a number, got " + describe(original));
        return value;
    }

    Vec3 vertex() {
        expect("vertex");
        Vec3 v;
        v.x = number();
        v.y = number();
        v.z = number();
        if (!finite(v)) fail("non-finite vertex coordinate");
        return v;
    }

    void parse_facet() {
        expect("normal");
        for (int k = 0; k < 3; ++k) number();  // checked for syntax, then ignored: we recompute normals
        expect("outer");
        expect("loop");
        std::array<Vec3, 3> tri;
        for (auto& v : tri) v = vertex();
        expect("endloop");
        expect("endfacet");
        soup_.push_back(tri);
    }

    const std::string& path_;
    Tokenizer tok_;
    Soup soup_;
};

}  // namespace

geometry::TriangleMesh read_stl(const std::string& path, real scale, std::vector<std::string>* warnings) {
    if (!std::isfinite(scale) || !(scale > 0))
        throw InputError(path, 0, "scale", "must be positive and finite, got " + std::to_string(scale));

    const std::string data = read_file(path);
    if (data.empty()) throw InputError(path, 0, "", "file is empty");

    Soup soup;
    const bool size_matches_binary =
        data.size() >= kPreambleBytes &&
        data.size() == kPreambleBytes + kFacetBytes * std::uint64_t{load_u32_le(data.data() + kHeaderBytes)};
    // Decide by size first: a binary file whose header starts with "solid" is
    // common (several CAD exporters write one) and would fail as ASCII. The
    // converse cannot happen in practice: text bytes at offsets 80..83 give a
    // count of at least 0x09090909, i.e. a file of more than 7 GB.
    if (size_matches_binary) {
        soup = parse_binary(path, data);
    } else if (looks_ascii(data)) {
        soup = AsciiParser(path, data).parse();
    } else if (data.size() < kPreambleBytes) {
        throw InputError(path, 0, "",
                         "truncated binary STL at byte offset " + std::to_string(data.size()) + ": the header needs " +
                             std::to_string(kPreambleBytes) + " bytes");
    } else {
        const std::uint64_t count = load_u32_le(data.data() + kHeaderBytes);
        const std::uint64_t expected = kPreambleBytes + kFacetBytes * count;
        const std::uint64_t whole = (data.size() - kPreambleBytes) / kFacetBytes;
        if (data.size() < expected)
            throw InputError(path, 0, "",
                             "truncated binary STL at byte offset " +
                                 std::to_string(kPreambleBytes + kFacetBytes * whole) + ": header declares " +
                                 std::to_string(count) + " triangles (" + std::to_string(expected) +
                                 " bytes) but the file has " + std::to_string(data.size()) + " bytes");
        throw InputError(path, 0, "",
                         "binary STL has " + std::to_string(data.size() - expected) +
                             " unexpected trailing bytes at byte offset " + std::to_string(expected) +
                             ": header declares " + std::to_string(count) + " triangles");
    }

    // Scale before welding so that the degenerate-triangle test sees the final
    // coordinates (a tiny triangle can underflow to zero area).
    for (auto& tri : soup)
        for (auto& v : tri) {
            v *= scale;
            if (!finite(v)) throw InputError(path, 0, "scale", "vertex coordinate overflows after scaling");
        }

    geometry::TriangleMesh mesh = geometry::weld(soup);
    const std::size_t dropped = soup.size() - mesh.triangles.size();  // weld drops only degenerate facets
    if (mesh.triangles.empty())
        throw InputError(path, 0, "",
                         fmt::format("no non-degenerate triangles: all {} facets have zero area", dropped));
    if (dropped > 0 && warnings)
        warnings->push_back(
            fmt::format("{}: {} of {} facets have zero area and were dropped", path, dropped, soup.size()));
    return mesh;
}

}  // namespace kiesel::io
