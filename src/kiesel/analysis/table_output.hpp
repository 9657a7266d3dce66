#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "kiesel/analysis/analysis.hpp"

namespace kiesel::analysis {

// CSV: a header line of "name [unit]" (just the name where the unit is ""), then one line per
// row; numbers in the shortest form that reads back to the same double, NaN as "nan".
void write_csv(std::ostream& out, const Table& t);
// The same header line and a row line, newline included: what the run's monitors append.
std::string csv_header(const std::vector<std::string>& names, const std::vector<std::string>& units);
std::string csv_row(const std::vector<double>& values);

// JSON: {"columns": [{"name": ..., "unit": ..., "values": [...]}, ...]}; NaN as null.
void write_json(std::ostream& out, const Table& t);

}  // namespace kiesel::analysis
