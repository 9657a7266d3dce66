#pragma once
#include <map>
#include <string>
#include <vector>

#include "kiesel/analysis/analysis.hpp"

namespace kiesel::analysis {

// One analysis of a spec file, with where it was given (for errors found later, against the
// results file) and where its table goes.
struct SpecEntry {
    Request request;
    std::string name;    // "" when not given
    std::string output;  // file for the table; "" when not given
    int line = 0;        // 1-based line of the entry in the spec file
    // The line of each key given ("quantity", "filter.volume", ...), for errors about a field.
    std::map<std::string, int> field_lines;

    // The line of `field` (or of the key above it, or of the entry).
    int line_of(const std::string& field) const {
        for (std::string f = field;;) {
            if (const auto it = field_lines.find(f); it != field_lines.end()) return it->second;
            const std::size_t dot = f.rfind('.');
            if (dot == std::string::npos) return line;
            f.resize(dot);
        }
    }
};

// Reads an analysis spec (YAML, docs/analysis.md "Spec files"): a list `analyses` of entries with
// target, quantity, component, statistics, bins, times, filter, wall, species, cell_size,
// min_per_cell, name, output. Throws InputError(path, line, field, why) for a missing file, bad
// YAML, an unknown key (a typo is an error, not ignored), a value of the wrong type or range, or
// an unknown target, quantity or component.
std::vector<SpecEntry> read_spec_file(const std::string& path);

// The same from text in memory; `name` is the file name for the errors.
std::vector<SpecEntry> parse_spec(const std::string& text, const std::string& name);

// A scene's `monitors` section (Scene::MonitorsSection): the text "monitors:" and a list of entries
// as in a spec (without `output`), whose first line is line `first_line` of `file`; the errors name
// that file's lines and the fields "monitors[k]. ...".
std::vector<SpecEntry> parse_monitors(const std::string& text, const std::string& file, int first_line);

// A statistic by name (mean, min, max, sum, count, distribution); throws std::invalid_argument.
Statistic statistic_from_name(const std::string& name);

}  // namespace kiesel::analysis
