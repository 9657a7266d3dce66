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

std::string csv_header(const std::vector<std::string>& names, const std::vector<std::string>& units) {
    std::string out;
    for (std::size_t c = 0; c < names.size(); ++c) {
        out += (c ? "," : "") + names[c];
        if (!units[c].empty()) out += " [" + units[c] + "]";
    }
    return out + "\n";
}

std::string csv_row(const std::vector<double>& values) {
    std::string out;
    for (std::size_t c = 0; c < values.size(); ++c) out += (c ? "," : "") + number(values[c]);
    return out + "\n";
}

void write_csv(std::ostream& out, const Table& t) {
    out << csv_header(t.names, t.units);
    std::vector<double> row(t.columns.size());
    for (std::size_t r = 0; r < t.rows(); ++r) {
        for (std::size_t c = 0; c < t.columns.size(); ++c) row[c] = t.columns[c][r];
        out << csv_row(row);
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
