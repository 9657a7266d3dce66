#pragma once
// The Analysis panel's form without Qt: what its fields hold, as typed, and the analysis request
// (analysis/analysis.hpp) they make; and back, the form that shows a request (one read from a
// `kiesel analyze` spec file). Apart from the widgets so that the tests check the parsing without
// a window. The analysers offered are the library's own table (analysis::analysers()).
#include <string>
#include <vector>

#include "kiesel/analysis/analysis.hpp"

namespace kiesel::gui {

struct AnalysisForm {
    std::string target = "particles";
    std::string quantity = "velocity";
    std::string component;  // "" = the quantity's default
    int wall = -1;          // walls: the wall's index; -1 = every wall
    // Over time (statistics, one column each) or the distribution (histogram) at each time.
    bool distribution = false;
    std::vector<analysis::Statistic> statistics{analysis::Statistic::mean};
    int bins = 20;
    std::string range;  // "LO,HI"; "" = the values' range over the analysis
    std::string times;  // "T,..." [s]: the states at these times, interpolated; "" = every saved frame
    // The filter.
    std::string materials;     // "glass, steel"; "" = every material
    std::string diameter;      // "DMIN,DMAX" [m]
    std::string volume_shape;  // "" (anywhere), "box", "sphere", "cylinder", "named"
    std::string volume;        // the shape's numbers (volume_hint), or the scene volume's name
    std::string time;          // "T0,T1" [s]
    // Mixing.
    std::string species = "material";  // or "size"
    std::string size_edges;            // "D0,D1,..." [m]
    std::string cell_size;             // [m]; "" = about 50 particles a cell
    int min_per_cell = 10;
};

// The request of a form. Throws InputError("analysis panel", 0, FIELD, why), FIELD the panel's
// label of the field ("diameter", "volume", ...), for a field that does not parse. What only the
// results file can answer (a material it has not, a volume its scene lacks) is left to
// analysis::analyze(), whose error the panel shows as it comes.
analysis::Request to_request(const AnalysisForm& form);

// The form that shows `request` (numbers in the shortest form that reads back the same double).
AnalysisForm to_form(const analysis::Request& request);

// The targets, in the library's order, and one analyser's entry (nullptr for an unknown one).
std::vector<std::string> analysis_targets();
std::vector<const analysis::AnalyserInfo*> analysers_of(const std::string& target);
const analysis::AnalyserInfo* find_analyser(const std::string& target, const std::string& quantity);

// What the volume field expects for a shape, e.g. "X0,Y0,Z0,X1,Y1,Z1 (m)".
std::string volume_hint(const std::string& shape);

}  // namespace kiesel::gui
