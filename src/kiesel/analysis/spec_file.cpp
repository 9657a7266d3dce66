#include "kiesel/analysis/spec_file.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "kiesel/core/error.hpp"

namespace kiesel::analysis {

namespace {

// A YAML node with its dotted path and line, for errors that say where.
struct Node {
    YAML::Node node;
    std::string path;
    int line;
};

class SpecParser {
public:
    // `first_line`: the line in `file` of the text's first line (a section cut out of a scene).
    SpecParser(std::string file, std::string top_key, int first_line)
        : file_(std::move(file)), top_key_(std::move(top_key)), offset_(first_line - 1) {}

    [[noreturn]] void fail(const Node& n, const std::string& why) const {
        throw InputError(file_, n.line, n.path, why);
    }

    int line_of(const YAML::Node& n, int fallback) const {
        const YAML::Mark m = n.Mark();
        return m.is_null() ? fallback : m.line + 1 + offset_;
    }

    Node child(const Node& parent, const std::string& key) const {
        return {parent.node[key], parent.path.empty() ? key : parent.path + "." + key,
                line_of(parent.node[key], parent.line)};
    }

    void check_keys(const Node& n, const std::set<std::string>& allowed) const {
        if (!n.node.IsMap()) fail(n, "expected a map of keys");
        for (const auto& kv : n.node) {
            const std::string k = kv.first.as<std::string>();
            if (!allowed.count(k)) {
                std::string list;
                for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
                fail({kv.first, n.path.empty() ? k : n.path + "." + k, line_of(kv.first, n.line)},
                     "unknown key '" + k + "'; allowed keys: " + list);
            }
        }
    }

    double number(const Node& n) const {
        if (!n.node.IsScalar()) fail(n, "expected a number");
        try {
            std::size_t used = 0;
            const std::string s = n.node.Scalar();
            const double v = std::stod(s, &used);
            if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
            return v;
        } catch (const std::exception&) {
            fail(n, "expected a number, got '" + n.node.Scalar() + "'");
        }
    }

    int integer(const Node& n) const {
        const double v = number(n);
        if (v != std::floor(v) || std::abs(v) > 1e9) fail(n, "expected a whole number");
        return static_cast<int>(v);
    }

    std::string text(const Node& n) const {
        if (!n.node.IsScalar()) fail(n, "expected a name");
        return n.node.Scalar();
    }

    std::vector<double> numbers(const Node& n, std::size_t count = 0) const {
        if (!n.node.IsSequence())
            fail(n, count ? "expected a list of " + std::to_string(count) + " numbers" : "expected a list of numbers");
        std::vector<double> out;
        for (std::size_t k = 0; k < n.node.size(); ++k)
            out.push_back(number({n.node[k], n.path + "[" + std::to_string(k) + "]", line_of(n.node[k], n.line)}));
        if (count && out.size() != count)
            fail(n, "expected " + std::to_string(count) + " numbers, got " + std::to_string(out.size()));
        return out;
    }

    Point point(const Node& n) const {
        const std::vector<double> v = numbers(n, 3);
        return {v[0], v[1], v[2]};
    }

    Region region(const Node& n) const {
        if (n.node.IsScalar()) return Region::named(n.node.Scalar());
        check_keys(n, {"box", "sphere", "cylinder", "named"});
        if (n.node.size() != 1) fail(n, "give one of box, sphere, cylinder, named");
        const std::string shape = n.node.begin()->first.as<std::string>();
        const Node s = child(n, shape);
        if (shape == "named") return Region::named(text(s));
        if (shape == "box") {
            check_keys(s, {"min", "max"});
            const Region r = Region::box(point(child(s, "min")), point(child(s, "max")));
            for (int d = 0; d < 3; ++d)
                if (!(r.max[d] > r.min[d])) fail(s, "max must be above min on every axis");
            return r;
        }
        if (shape == "sphere") {
            check_keys(s, {"center", "radius"});
            const Region r = Region::sphere(point(child(s, "center")), number(child(s, "radius")));
            if (!(r.radius > 0)) fail(child(s, "radius"), "must be > 0");
            return r;
        }
        check_keys(s, {"base", "axis", "radius", "height"});
        Point axis{0, 0, 1};
        if (s.node["axis"]) axis = point(child(s, "axis"));
        const Region r =
            Region::cylinder(point(child(s, "base")), axis, number(child(s, "radius")), number(child(s, "height")));
        if (!(r.radius > 0)) fail(child(s, "radius"), "must be > 0");
        if (!(r.height > 0)) fail(child(s, "height"), "must be > 0");
        return r;
    }

    Filter filter(const Node& n) const {
        check_keys(n, {"materials", "diameter", "volume", "time"});
        Filter f;
        if (n.node["materials"]) {
            const Node m = child(n, "materials");
            if (m.node.IsScalar())
                f.materials = {m.node.Scalar()};
            else if (m.node.IsSequence())
                for (std::size_t k = 0; k < m.node.size(); ++k)
                    f.materials.push_back(
                        text({m.node[k], m.path + "[" + std::to_string(k) + "]", line_of(m.node[k], m.line)}));
            else
                fail(m, "expected a material name or a list of them");
        }
        if (n.node["diameter"]) {
            const std::vector<double> d = numbers(child(n, "diameter"), 2);
            if (d[0] > d[1] || d[0] < 0)
                fail(child(n, "diameter"), "expected [smallest, largest] with 0 <= smallest <= largest");
            f.min_diameter = d[0];
            f.max_diameter = d[1];
        }
        if (n.node["volume"]) f.volume = region(child(n, "volume"));
        if (n.node["time"]) {
            const std::vector<double> t = numbers(child(n, "time"), 2);
            if (t[0] > t[1]) fail(child(n, "time"), "expected [begin, end] with begin <= end");
            f.t_begin = t[0];
            f.t_end = t[1];
        }
        return f;
    }

    SpecEntry entry(const Node& n) const {
        check_keys(n, {"name", "target", "quantity", "component", "statistics", "bins", "times", "filter", "wall",
                       "species", "cell_size", "min_per_cell", "output"});
        SpecEntry e;
        e.line = n.line;
        for (const auto& kv : n.node) {
            const std::string key = kv.first.as<std::string>();
            e.field_lines[key] = line_of(kv.first, n.line);
            if (key == "filter" && kv.second.IsMap())
                for (const auto& sub : kv.second)
                    e.field_lines["filter." + sub.first.as<std::string>()] = line_of(sub.first, n.line);
        }
        Request& r = e.request;
        if (n.node["name"]) e.name = text(child(n, "name"));
        if (n.node["output"]) e.output = text(child(n, "output"));
        if (!n.node["target"])
            fail(n,
                 "missing key 'target' (particles, contacts_pp, contacts_pw, walls, bonds, mixing, collisions, "
                 "collisions_pp, collisions_pw)");
        if (!n.node["quantity"]) fail(n, "missing key 'quantity'");
        r.target = text(child(n, "target"));
        r.quantity = text(child(n, "quantity"));
        if (n.node["component"]) r.component = text(child(n, "component"));
        try {
            quantity_unit(r.target, r.quantity, r.component);
        } catch (const InputError& err) {
            fail(child(n, err.field()), err.why());
        }
        if (n.node["statistics"]) {
            const Node s = child(n, "statistics");
            r.statistics.clear();
            std::vector<Node> items;
            if (s.node.IsScalar())
                items.push_back(s);
            else if (s.node.IsSequence())
                for (std::size_t k = 0; k < s.node.size(); ++k)
                    items.push_back({s.node[k], s.path + "[" + std::to_string(k) + "]", line_of(s.node[k], s.line)});
            else
                fail(s, "expected a statistic or a list of them");
            for (const Node& i : items) {
                try {
                    r.statistics.push_back(statistic_from_name(text(i)));
                } catch (const std::invalid_argument& err) {
                    fail(i, err.what());
                }
            }
            if (r.statistics.empty()) fail(s, "no statistic given");
        }
        if (n.node["bins"]) {
            const Node b = child(n, "bins");
            if (b.node.IsScalar()) {
                r.bins.bins = integer(b);
            } else {
                check_keys(b, {"count", "range"});
                if (b.node["count"]) r.bins.bins = integer(child(b, "count"));
                if (b.node["range"]) {
                    const std::vector<double> v = numbers(child(b, "range"), 2);
                    if (!(v[1] > v[0])) fail(child(b, "range"), "expected [lo, hi] with hi > lo");
                    r.bins.lo = v[0];
                    r.bins.hi = v[1];
                }
            }
            if (r.bins.bins < 1 || r.bins.bins > 100000) fail(b, "the bin count must be 1 to 100000");
        }
        if (n.node["times"]) r.times = numbers(child(n, "times"));
        if (n.node["filter"]) r.filter = filter(child(n, "filter"));
        if (n.node["wall"]) {
            r.wall = integer(child(n, "wall"));
            if (r.wall < 0) fail(child(n, "wall"), "must be >= 0");
        }
        if (n.node["species"]) {
            const Node s = child(n, "species");
            check_keys(s, {"by", "size_edges"});
            if (s.node["by"]) r.species.by = text(child(s, "by"));
            if (r.species.by != "material" && r.species.by != "size") fail(child(s, "by"), "give material or size");
            if (s.node["size_edges"]) r.species.size_edges = numbers(child(s, "size_edges"));
            if (r.species.by == "size" && r.species.size_edges.size() < 3)
                fail(s, "species by size needs size_edges: at least 3 ascending diameters [m]");
        }
        if (n.node["cell_size"]) {
            r.cell_size = number(child(n, "cell_size"));
            if (!(r.cell_size > 0)) fail(child(n, "cell_size"), "must be > 0");
        }
        if (n.node["min_per_cell"]) {
            r.min_per_cell = integer(child(n, "min_per_cell"));
            if (r.min_per_cell < 1) fail(child(n, "min_per_cell"), "must be >= 1");
        }
        return e;
    }

    std::vector<SpecEntry> parse(const std::string& text) const {
        YAML::Node root;
        try {
            root = YAML::Load(text);
        } catch (const YAML::Exception& e) {
            throw InputError(file_, e.mark.is_null() ? 0 : e.mark.line + 1 + offset_, "", "not valid YAML: " + e.msg);
        }
        const Node top{root, "", 1 + offset_};
        if (!root.IsMap()) fail(top, "expected a map with the key '" + top_key_ + "' (a list of analyses)");
        check_keys(top, {top_key_});
        const Node list = child(top, top_key_);
        if (!list.node || !list.node.IsSequence() || list.node.size() == 0)
            fail(list, "expected a non-empty list of analyses");
        std::vector<SpecEntry> out;
        for (std::size_t k = 0; k < list.node.size(); ++k)
            out.push_back(
                entry({list.node[k], top_key_ + "[" + std::to_string(k) + "]", line_of(list.node[k], list.line)}));
        return out;
    }

private:
    std::string file_;
    std::string top_key_;
    int offset_ = 0;
};

}  // namespace

Statistic statistic_from_name(const std::string& name) {
    if (name == "mean") return Statistic::mean;
    if (name == "min") return Statistic::min;
    if (name == "max") return Statistic::max;
    if (name == "sum") return Statistic::sum;
    if (name == "count") return Statistic::count;
    if (name == "distribution" || name == "histogram") return Statistic::distribution;
    throw std::invalid_argument("unknown statistic '" + name + "'; give mean, min, max, sum, count or distribution");
}

std::vector<SpecEntry> parse_spec(const std::string& text, const std::string& name) {
    return SpecParser(name, "analyses", 1).parse(text);
}

std::vector<SpecEntry> parse_monitors(const std::string& text, const std::string& file, int first_line) {
    std::vector<SpecEntry> out = SpecParser(file, "monitors", first_line).parse(text);
    for (std::size_t k = 0; k < out.size(); ++k)
        if (!out[k].output.empty())
            throw InputError(file, out[k].line_of("output"), "monitors[" + std::to_string(k) + "].output",
                             "the monitors write one table next to the results file (<results>_monitors.csv); a "
                             "monitor has no output of its own");
    return out;
}

std::vector<SpecEntry> read_spec_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path, 0, "", "cannot open the spec file");
    std::stringstream s;
    s << in.rdbuf();
    return parse_spec(s.str(), path);
}

}  // namespace kiesel::analysis
