#include "kiesel/analysis/table_output.hpp"

#include <cmath>

#include <fmt/format.h>

namespace kiesel::analysis {

namespace {

std::string number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{}", v);
}

std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            out += std::string("\\") + c;
        else if (static_cast<unsigned char>(c) < 0x20)
            out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
            out += c;
    }
    return out + "\"";
}

}  // namespace

void write_csv(std::ostream& out, const Table& t) {
    for (std::size_t c = 0; c < t.names.size(); ++c) {
        out << (c ? "," : "") << t.names[c];
        if (!t.units[c].empty()) out << " [" << t.units[c] << "]";
    }
    out << "\n";
    for (std::size_t r = 0; r < t.rows(); ++r) {
        for (std::size_t c = 0; c < t.columns.size(); ++c) out << (c ? "," : "") << number(t.columns[c][r]);
        out << "\n";
    }
}

void write_json(std::ostream& out, const Table& t) {
    out << "{\"columns\": [";
    for (std::size_t c = 0; c < t.names.size(); ++c) {
        out << (c ? ", " : "") << "{\"name\": " << json_string(t.names[c]) << ", \"unit\": " << json_string(t.units[c])
            << ", \"values\": [";
        for (std::size_t r = 0; r < t.columns[c].size(); ++r) {
            const double v = t.columns[c][r];
            out << (r ? ", " : "") << (std::isfinite(v) ? fmt::format("{}", v) : std::string("null"));
        }
        out << "]}";
    }
    out << "]}\n";
}

}  // namespace kiesel::analysis
