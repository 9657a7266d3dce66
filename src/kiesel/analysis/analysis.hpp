#pragma once
// The analysis library's public API: every analyser over a results file behind one call,
// analyze(path, request) -> Table. Value types only (strings, doubles, std::vector<double>
// columns, std::array<double, 3> points), so that the Python module binds it as it is and hands
// the columns to numpy. What each quantity is computed from: docs/analysis.md.
//
// Frames are read one at a time (io::ResultsReader::read_frame): a file is never held whole in
// memory, only the frame being analysed (two for interpolated times, one per frame pair for
// residence times).
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace kiesel::analysis {

using Point = std::array<double, 3>;

// Columns of equal length with a name and an SI unit each ("m/s", "N", "-" for numbers without
// a unit, "" for counts and indices). The CLI writes it as CSV or JSON; Python as numpy arrays.
struct Table {
    std::vector<std::string> names;
    std::vector<std::string> units;
    std::vector<std::vector<double>> columns;

    std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
    // Appends a column (an empty one to be filled by push_row); returns its index.
    std::size_t add_column(std::string name, std::string unit, std::vector<double> values = {});
    // The column called `name`; throws std::out_of_range naming it when there is none.
    const std::vector<double>& column(const std::string& name) const;
};

// An analysis volume: a shape given inline, or (shape "named") a volume of the scene's
// `volumes` section, looked up by `name` in the scene text stored in the results file.
struct Region {
    std::string shape;    // "" (none: everywhere), "box", "cylinder", "sphere", "named"
    std::string name;     // shape "named": the scene volume's name
    Point min{}, max{};   // box corners [m] (axis-aligned)
    Point base{};         // cylinder: centre of the base disc [m]
    Point axis{0, 0, 1};  // cylinder: axis, from the base to the top (need not be unit)
    Point center{};       // sphere centre [m]
    double radius = 0;    // cylinder, sphere [m]
    double height = 0;    // cylinder [m]

    bool empty() const { return shape.empty(); }
    static Region box(Point lo, Point hi);
    static Region sphere(Point c, double r);
    static Region cylinder(Point base, Point axis, double r, double h);
    static Region named(std::string name);
};

// Which particles (and their contacts, bonds) an analyser looks at. A particle passes when it is
// active, of one of `materials` (names; empty: all), with a diameter in [min_diameter,
// max_diameter] and its centre inside `volume` (empty: anywhere). A contact or a bond passes when
// one of its particles does. Frames pass with a time in [t_begin, t_end].
struct Filter {
    std::vector<std::string> materials;
    double min_diameter = 0;                                        // m
    double max_diameter = std::numeric_limits<double>::infinity();  // m
    Region volume;
    double t_begin = -std::numeric_limits<double>::infinity();  // s
    double t_end = std::numeric_limits<double>::infinity();     // s
};

// Statistics over the selected entities at each time: mean, min, max, sum and count give one
// column each (in this order, those asked for); distribution gives the histogram table instead.
enum class Statistic { mean, min, max, sum, count, distribution };

// Histogram bins: `bins` equal bins over [lo, hi]; lo == hi (the default) takes the range of the
// values over the whole analysis (all times), so that every time has the same bins. Values outside
// [lo, hi] are counted in neither bin (the table's `outside` column says how many).
struct Bins {
    int bins = 20;
    double lo = 0, hi = 0;
};

// How species are told apart for the mixing indices.
struct Species {
    std::string by = "material";     // "material" (one species per material) or "size"
    std::vector<double> size_edges;  // by "size": diameter class edges [m], ascending
};

// One analysis. `target` and `quantity` pick the analyser (docs/analysis.md has the full list):
//   particles: position velocity angular_velocity force torque diameter temperature
//              kinetic_energy potential_energy coordination stress number mass residence_time
//              porosity
//   contacts_pp, contacts_pw: number overlap normal_force tangential_force relative_velocity
//   walls:     force torque displacement velocity          (per wall: `wall` index or all)
//   bonds:     force normal_force strain number_intact number_broken fragments fragment_size
//   mixing:    lacey rhodes segregation_intensity
//   collisions, collisions_pp, collisions_pw: number duration max_normal_force max_force
//              impact_velocity rebound_velocity restitution dissipated_energy (the records that
//              ended in the time window, one row at its end; impact/rebound take component
//              normal (default) or tangential)
// `component` picks from a vector: x, y, z or magnitude (the default); from the stress tensor xx,
// yy, zz, xy, xz, yz, pressure (-trace/3, the default) or von_mises.
struct Request {
    std::string target = "particles";
    std::string quantity = "velocity";
    std::string component;
    std::vector<Statistic> statistics{Statistic::mean};
    Bins bins;
    Filter filter;
    // Empty: every saved frame in the time window. Else the state at each of these times,
    // interpolated between the saved frames around it (io/results/frame_interpolation.hpp).
    std::vector<double> times;
    int wall = -1;  // walls: the wall's index, -1 = every wall (one column set each)
    // Mixing: species and the sample grid (cells of `cell_size` [m] over the volume's bounds, or
    // over the selected particles' bounds without a volume); samples holding fewer than
    // `min_per_cell` particles are left out.
    Species species;
    double cell_size = 0;  // m; 0: chosen so that a cell holds about 50 particles on average
    int min_per_cell = 10;
};

// Runs one analysis over a results file (io::ResultsReader). The table has one row per time
// ("time" [s] first), or for Statistic::distribution one row per (time, bin): time, bin_lo,
// bin_hi, count, fraction, and `outside` per time. Per-particle quantities that span the window
// (residence_time) have one row, at the window's end. Throws kiesel::InputError naming the
// field for a request that does not make sense for the file (an unknown quantity, a material the
// file has not, temperature in a file without it, ...).
Table analyze(const std::string& results_path, const Request& request);

// The value of the quantity for each selected entity (particle, contact, bond, wall) at one time
// (interpolated between saved frames when it is not one): columns "id" (particle id; for contacts
// "id" and "id2", for pw contacts the particle and the global triangle id; bonds the bond index)
// and the value (named for the quantity and component). Not for mixing and residence_time.
Table values_at(const std::string& results_path, const Request& request, double time);

// The quantity's SI unit ("m/s" for velocity, ...); throws InputError for an unknown one.
std::string quantity_unit(const std::string& target, const std::string& quantity, const std::string& component);

// The analysers the library knows, as "target quantity" lines: for --help and Python's dir().
std::vector<std::string> known_analysers();

// One analyser, as data: what a front end offers for a target and quantity (the GUI's Analysis
// panel lists these; the CLI's --list prints target and quantity). The same table as analyze()
// checks requests against, so a front end cannot offer what the library refuses.
struct AnalyserInfo {
    // How the values come: per entity at each time (the statistics and distributions apply), one
    // value per time (a count, a mass, an index: one column whatever the statistics), one per
    // wall and component, or over the whole time window (one row at its end; the statistics
    // and distributions apply over its entities or records).
    enum class Values { entities, per_time, per_wall, window };
    std::string target, quantity;
    std::string unit;                     // SI, as quantity_unit()
    std::vector<std::string> components;  // the components it takes, the default first; empty: none
    Values values = Values::entities;
};
std::vector<AnalyserInfo> analysers();  // sorted by target, then quantity

}  // namespace kiesel::analysis
