// Field, MapView and the generic conversions: each checks the YAML node's type and range and
// fails with the field's file, line and dotted path.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>

#include "kiesel/io/scene/scene_parser.hpp"

namespace kiesel::io::scene_detail {

namespace fs = std::filesystem;

std::string join(const std::vector<std::string>& items) {
    std::string s;
    for (const auto& item : items) s += (s.empty() ? "" : ", ") + item;
    return s;
}

int mark_line(const YAML::Node& n, int fallback) {
    if (!n.IsDefined()) return fallback;
    const YAML::Mark m = n.Mark();
    return m.is_null() ? fallback : m.line + 1;
}

std::string describe(const YAML::Node& n) {
    switch (n.Type()) {
        case YAML::NodeType::Null:
            return "nothing";
        case YAML::NodeType::Scalar:
            return "'" + n.Scalar() + "'";
        case YAML::NodeType::Sequence:
            return fmt::format("a list of {} item{}", n.size(), n.size() == 1 ? "" : "s");
        case YAML::NodeType::Map:
            return "a map";
        default:
            return "an undefined value";
    }
}

std::string trim(std::string_view s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string_view::npos) return {};
    const auto e = s.find_last_not_of(" \t\r\n");
    return std::string(s.substr(b, e - b + 1));
}

std::optional<double> parse_double(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<std::int64_t> parse_int(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<std::uint64_t> parse_uint(std::string_view s) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

Field map_entry(const Field& parent, const YAML::Node& key, const YAML::Node& value) {
    const std::string k = key.IsScalar() ? key.Scalar() : std::string();
    Field child;
    child.node = value;
    child.path = parent.path.empty() ? k : parent.path + "." + k;
    child.key_line = mark_line(key, parent.line);
    child.line = value.IsNull() ? child.key_line : mark_line(value, child.key_line);
    child.present = true;
    return child;
}

MapView Parser::map(const Field& f, const std::vector<std::string>& allowed) const {
    if (!f.node.IsMap()) fail(f, "expected a map with keys " + join(allowed) + ", got " + describe(f.node));
    MapView m;
    m.self = f;
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
        // A copy: `it->` returns a proxy that dies with the full expression, so a reference to its
        // `first` dangles (found by the fuzzer, ASan stack-use-after-scope).
        const YAML::Node key = it->first;
        const std::string k = key.IsScalar() ? key.Scalar() : std::string();
        Field child = map_entry(f, key, it->second);
        if (!key.IsScalar()) fail(child.key_line, f.path, "keys must be plain names, got " + describe(key));
        bool known = false;
        for (const auto& a : allowed) known = known || a == k;
        if (!known) fail(child.key_line, child.path, "unknown key '" + k + "'; allowed keys: " + join(allowed));
        if (const Field* first = m.find(k))
            fail(child.key_line, child.path,
                 fmt::format("duplicate key '{}' (first given at line {})", k, first->key_line));
        m.entries.emplace_back(k, std::move(child));
    }
    return m;
}

std::vector<Field> Parser::list(const Field& f) const {
    if (!f.node.IsSequence()) fail(f, "expected a list, got " + describe(f.node));
    std::vector<Field> items;
    std::size_t i = 0;
    for (YAML::const_iterator it = f.node.begin(); it != f.node.end(); ++it) {
        const YAML::Node n = *it;
        Field item;
        item.node = n;
        item.path = fmt::format("{}[{}]", f.path, i++);
        item.line = item.key_line = n.IsNull() ? f.line : mark_line(n, f.line);
        item.present = true;
        items.push_back(std::move(item));
    }
    return items;
}

double Parser::number(const Field& f) const {
    if (!f.node.IsScalar()) fail(f, "expected a number, got " + describe(f.node));
    const auto v = parse_double(f.node.Scalar());
    if (!v) fail(f, "expected a number, got " + describe(f.node));
    if (!std::isfinite(*v)) fail(f, "expected a finite number, got " + describe(f.node));
    return *v;
}

double Parser::positive(const Field& f) const {
    const double v = number(f);
    if (!(v > 0)) fail(f, fmt::format("must be > 0, got {}", v));
    return v;
}

double Parser::non_negative(const Field& f) const {
    const double v = number(f);
    if (v < 0) fail(f, fmt::format("must be >= 0, got {}", v));
    return v;
}

Vec3 Parser::vec3(const Field& f) const {
    const char* want = "expected a list of 3 numbers";
    if (!f.node.IsSequence() || f.node.size() != 3) fail(f, std::string(want) + ", got " + describe(f.node));
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
        const YAML::Node n = f.node[static_cast<std::size_t>(i)];
        const auto x = n.IsScalar() ? parse_double(n.Scalar()) : std::nullopt;
        if (!x || !std::isfinite(*x)) fail(f, fmt::format("{}, element {} is {}", want, i, describe(n)));
        v[i] = *x;
    }
    return v;
}

std::string Parser::name(const Field& f) const {
    if (!f.node.IsScalar() || trim(f.node.Scalar()).empty()) fail(f, "expected a name, got " + describe(f.node));
    return f.node.Scalar();
}

bool Parser::boolean(const Field& f) const {
    bool v = false;
    if (!f.node.IsScalar() || !YAML::convert<bool>::decode(f.node, v))
        fail(f, "expected true or false, got " + describe(f.node));
    return v;
}

std::int64_t Parser::integer(const Field& f, std::int64_t min, std::int64_t max) const {
    const auto v = f.node.IsScalar() ? parse_int(f.node.Scalar()) : std::nullopt;
    if (!v) fail(f, "expected an integer, got " + describe(f.node));
    if (*v < min || *v > max) fail(f, fmt::format("must be between {} and {}, got {}", min, max, *v));
    return *v;
}

std::uint64_t Parser::seed(const Field& f) const {
    const auto v = f.node.IsScalar() ? parse_uint(f.node.Scalar()) : std::nullopt;
    if (!v) fail(f, "expected a non-negative integer, got " + describe(f.node));
    return *v;
}

Quat Parser::quaternion(const Field& f) const {
    const char* want = "expected a list of 4 numbers (w, x, y, z), not all zero";
    if (!f.node.IsSequence() || f.node.size() != 4) fail(f, std::string(want) + ", got " + describe(f.node));
    double c[4];
    for (std::size_t i = 0; i < 4; ++i) {
        const YAML::Node n = f.node[i];
        const auto x = n.IsScalar() ? parse_double(n.Scalar()) : std::nullopt;
        if (!x || !std::isfinite(*x)) fail(f, fmt::format("{}; element {} is {}", want, i, describe(n)));
        c[i] = *x;
    }
    if (c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0) fail(f, want);
    const Quat q{c[0], c[1], c[2], c[3]};
    return unit_to_rounding(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z) ? q : normalized(q);
}

std::string Parser::resolve(const std::string& path) const {
    const fs::path p(path);
    if (p.is_absolute() || base_dir_.empty()) return p.lexically_normal().string();
    return (fs::path(base_dir_) / p).lexically_normal().string();
}

}  // namespace kiesel::io::scene_detail
