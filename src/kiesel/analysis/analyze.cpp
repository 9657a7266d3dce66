// analyze() and values_at(): the analysers of analysis.hpp over a results file, one frame at a time.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kiesel/analysis/analysis.hpp"
#include "kiesel/analysis/contact_search.hpp"
#include "kiesel/analysis/mixing.hpp"
#include "kiesel/analysis/monitor.hpp"
#include "kiesel/analysis/sphere_overlap.hpp"
#include "kiesel/analysis/static_data.hpp"
#include "kiesel/analysis/statistics.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/core/frame.hpp"
#include "kiesel/geometry/volume.hpp"
#include "kiesel/io/results/bond_fragments.hpp"
#include "kiesel/io/results/frame_interpolation.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"

namespace kiesel::analysis {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Vec3 to_vec(const Point& p) { return {p[0], p[1], p[2]}; }

// How a quantity's values come: per entity at each time (statistics over them), one value per
// time (a count, a mass, an index), one value per wall, or per particle over the whole window.
enum class Kind { entities, scalar, per_wall, window };

struct QuantityInfo {
    Kind kind;
    const char* unit;
    const char* components;  // "vector", "stress", "energy", "relative", "" (a scalar)
};

// The collision records' quantities (io::ResultsReader::collisions): statistics over the records
// that ended in the time window, one row at its end, like residence_time.
std::map<std::string, QuantityInfo> collision_quantities() {
    return {{"number", {Kind::window, "", ""}},
            {"duration", {Kind::window, "s", ""}},
            {"max_normal_force", {Kind::window, "N", ""}},
            {"max_force", {Kind::window, "N", ""}},
            {"impact_velocity", {Kind::window, "m/s", "collision"}},
            {"rebound_velocity", {Kind::window, "m/s", "collision"}},
            {"restitution", {Kind::window, "-", ""}},
            {"dissipated_energy", {Kind::window, "J", ""}}};
}

bool is_collisions(const std::string& target) { return target.rfind("collisions", 0) == 0; }

// The analysers: target -> quantity -> what it is.
const std::map<std::string, std::map<std::string, QuantityInfo>>& table_of_quantities() {
    static const std::map<std::string, std::map<std::string, QuantityInfo>> t = {
        {"particles",
         {{"position", {Kind::entities, "m", "vector"}},
          {"velocity", {Kind::entities, "m/s", "vector"}},
          {"angular_velocity", {Kind::entities, "rad/s", "vector"}},
          {"force", {Kind::entities, "N", "vector"}},
          {"torque", {Kind::entities, "N m", "vector"}},
          {"diameter", {Kind::entities, "m", ""}},
          {"temperature", {Kind::entities, "K", ""}},
          {"kinetic_energy", {Kind::entities, "J", "energy"}},
          {"potential_energy", {Kind::entities, "J", ""}},
          {"coordination", {Kind::entities, "", ""}},
          {"stress", {Kind::entities, "Pa", "stress"}},
          {"volume_stress", {Kind::scalar, "Pa", "stress"}},
          {"number", {Kind::scalar, "", ""}},
          {"mass", {Kind::scalar, "kg", ""}},
          {"porosity", {Kind::scalar, "-", ""}},
          {"residence_time", {Kind::window, "s", ""}}}},
        {"contacts_pp",
         {{"number", {Kind::scalar, "", ""}},
          {"overlap", {Kind::entities, "m", ""}},
          {"normal_force", {Kind::entities, "N", ""}},
          {"tangential_force", {Kind::entities, "N", ""}},
          {"relative_velocity", {Kind::entities, "m/s", "relative"}}}},
        {"contacts_pw",
         {{"number", {Kind::scalar, "", ""}},
          {"overlap", {Kind::entities, "m", ""}},
          {"normal_force", {Kind::entities, "N", ""}},
          {"tangential_force", {Kind::entities, "N", ""}},
          {"relative_velocity", {Kind::entities, "m/s", "relative"}}}},
        {"walls",
         {{"force", {Kind::per_wall, "N", "vector"}},
          {"torque", {Kind::per_wall, "N m", "vector"}},
          {"displacement", {Kind::per_wall, "m", "vector"}},
          {"velocity", {Kind::per_wall, "m/s", "vector"}},
          {"angular_velocity", {Kind::per_wall, "rad/s", "vector"}}}},
        {"bonds",
         {{"force", {Kind::entities, "N", "vector"}},
          {"normal_force", {Kind::entities, "N", ""}},
          {"strain", {Kind::entities, "-", ""}},
          {"stress", {Kind::entities, "Pa", ""}},
          {"shear_stress", {Kind::entities, "Pa", ""}},
          {"number_intact", {Kind::scalar, "", ""}},
          {"number_broken", {Kind::scalar, "", ""}},
          {"fragments", {Kind::scalar, "", ""}},
          {"fragment_size", {Kind::entities, "", ""}}}},
        {"collisions", collision_quantities()},
        {"collisions_pp", collision_quantities()},
        {"collisions_pw", collision_quantities()},
        {"mixing",
         {{"lacey", {Kind::scalar, "-", ""}},
          {"rhodes", {Kind::scalar, "-", ""}},
          {"segregation_intensity", {Kind::scalar, "-", ""}}}},
    };
    return t;
}

[[noreturn]] void bad(const std::string& file, const std::string& field, const std::string& why) {
    throw InputError(file, 0, field, why);
}

std::string join_keys(const auto& m) {
    std::string s;
    for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k;
    return s;
}

const QuantityInfo& info_of(const std::string& file, const std::string& target, const std::string& quantity) {
    const auto& t = table_of_quantities();
    const auto it = t.find(target);
    if (it == t.end()) bad(file, "target", "unknown target '" + target + "'; the targets are " + join_keys(t));
    const auto q = it->second.find(quantity);
    if (q == it->second.end())
        bad(file, "quantity",
            "unknown quantity '" + quantity + "' of " + target + "; its quantities are " + join_keys(it->second));
    return q->second;
}

// The component a request asks for, checked; the default when none is given.
// The components of a kind of quantity, the default first (none for a scalar).
std::vector<std::string> components_of(const std::string& kind) {
    if (kind == "vector") return {"magnitude", "x", "y", "z"};
    if (kind == "stress") return {"pressure", "xx", "yy", "zz", "xy", "xz", "yz", "von_mises"};
    if (kind == "energy") return {"total", "translational", "rotational"};
    if (kind == "relative") return {"magnitude", "normal", "tangential"};
    if (kind == "collision") return {"normal", "tangential"};
    return {};
}

std::string component_of(const std::string& file, const QuantityInfo& q, const std::string& c) {
    const std::vector<std::string> allowed = components_of(q.components);
    if (allowed.empty()) {
        if (!c.empty()) bad(file, "component", "'" + c + "' given for a quantity that has no components");
        return "";
    }
    if (c.empty()) return allowed.front();
    if (std::find(allowed.begin(), allowed.end(), c) == allowed.end()) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        bad(file, "component", "unknown component '" + c + "'; give one of " + list);
    }
    return c;
}

double pick(const Vec3& v, const std::string& c) {
    if (c == "x") return v.x;
    if (c == "y") return v.y;
    if (c == "z") return v.z;
    return norm(v);
}

// A symmetric tensor as its six components and the derived scalars.
struct Sym {
    double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
    void add_outer(const Vec3& a, const Vec3& b, double scale) {
        // the symmetric part of a (x) b: sum_c r_c (x) F_c is symmetric for a body in equilibrium
        xx += scale * a.x * b.x;
        yy += scale * a.y * b.y;
        zz += scale * a.z * b.z;
        xy += scale * 0.5 * (a.x * b.y + a.y * b.x);
        xz += scale * 0.5 * (a.x * b.z + a.z * b.x);
        yz += scale * 0.5 * (a.y * b.z + a.z * b.y);
    }
    double get(const std::string& c) const {
        if (c == "xx") return xx;
        if (c == "yy") return yy;
        if (c == "zz") return zz;
        if (c == "xy") return xy;
        if (c == "xz") return xz;
        if (c == "yz") return yz;
        if (c == "von_mises")
            return std::sqrt(0.5 * ((xx - yy) * (xx - yy) + (yy - zz) * (yy - zz) + (zz - xx) * (zz - xx)) +
                             3 * (xy * xy + xz * xz + yz * yz));
        return -(xx + yy + zz) / 3;  // pressure, > 0 in compression
    }
};

// Everything an analysis needs from the file besides the frames.
struct Context {
    const StaticData& r;
    const Request& req;
    std::string file;
    QuantityInfo q;
    std::string component;
    std::vector<double> radius, mass;
    std::vector<std::uint8_t> static_pass;  // material and size filter
    std::optional<geometry::Volume> volume;
    // Contact laws: per material (1 - nu^2) / E and 2 (2 - nu)(1 + nu) / E, for E* and G*.
    std::vector<double> e_term, g_term;
    enum class Tangential { spring, force, none } tangential = Tangential::none;
    std::vector<std::string> datasets;  // what to read of each frame
    // Species per particle (mixing), -1 = none.
    std::vector<int> species;
    std::size_t species_count = 0;
};

VolumeSpec region_spec(const Context& ctx, const Region& g) {
    VolumeSpec v;
    const std::string field = "filter.volume";
    if (g.shape == "box") {
        v.shape = VolumeShape::box;
        v.min = to_vec(g.min);
        v.max = to_vec(g.max);
    } else if (g.shape == "sphere") {
        v.shape = VolumeShape::sphere;
        v.center = to_vec(g.center);
        v.radius = g.radius;
    } else if (g.shape == "cylinder") {
        v.shape = VolumeShape::cylinder;
        v.base = to_vec(g.base);
        const Vec3 a = to_vec(g.axis);
        if (!(norm(a) > 0)) bad(ctx.file, field + ".axis", "the cylinder's axis is zero");
        v.axis = a / norm(a);
        v.radius = g.radius;
        v.height = g.height;
    } else if (g.shape == "named") {
        // The scene's volumes (of a file: from the scene text it stores).
        std::vector<VolumeSpec> volumes;
        try {
            volumes = ctx.r.volumes();
        } catch (const InputError& e) {
            bad(ctx.file, field, "cannot read the volumes of the scene stored in the file: " + std::string(e.what()));
        }
        std::string names;
        for (const VolumeSpec& s : volumes) {
            if (s.name == g.name) return s;
            names += (names.empty() ? "" : ", ") + s.name;
        }
        bad(ctx.file, field,
            "the scene has no volume named '" + g.name + "'" +
                (names.empty() ? " (it has none)" : "; its volumes are " + names));
    } else {
        bad(ctx.file, field + ".shape", "unknown shape '" + g.shape + "'; give box, cylinder, sphere or named");
    }
    v.name = g.shape;
    return v;
}

Context make_context(const StaticData& r, const Request& req, const std::string& file) {
    Context ctx{r, req, file, info_of(file, req.target, req.quantity), "", {}, {}, {}, {}, {}, {}, {}, {}, {}, 0};
    ctx.component = component_of(file, ctx.q, req.component);
    const std::size_t n = r.particle_count();
    ctx.radius = r.radius();
    ctx.mass.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int m = r.material()[i];
        const double density =
            m >= 0 && static_cast<std::size_t>(m) < r.materials().size() ? r.materials()[m].density : 0;
        ctx.mass[i] = density * 4.0 / 3.0 * kPi * std::pow(ctx.radius[i], 3);
    }
    // Filters.
    std::vector<std::uint8_t> material_ok(r.materials().size(), req.filter.materials.empty() ? 1 : 0);
    for (const std::string& name : req.filter.materials) {
        bool found = false;
        std::string names;
        for (std::size_t m = 0; m < r.materials().size(); ++m) {
            names += (names.empty() ? "" : ", ") + r.materials()[m].name;
            if (r.materials()[m].name == name) material_ok[m] = found = true;
        }
        if (!found)
            bad(file, "filter.materials", "the file has no material '" + name + "'; its materials are " + names);
    }
    if (req.filter.min_diameter > req.filter.max_diameter)
        bad(file, "filter.diameter", "the smallest diameter is above the largest");
    ctx.static_pass.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int m = r.material()[i];
        const double d = 2 * ctx.radius[i];
        ctx.static_pass[i] = m >= 0 && static_cast<std::size_t>(m) < material_ok.size() && material_ok[m] &&
                             d >= req.filter.min_diameter && d <= req.filter.max_diameter;
    }
    if (!req.filter.volume.empty()) {
        try {
            ctx.volume.emplace(region_spec(ctx, req.filter.volume));
        } catch (const std::invalid_argument& e) {
            bad(file, "filter.volume", e.what());
        }
    }
    // Contact laws.
    for (const Material& m : r.materials()) {
        ctx.e_term.push_back((1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);
        ctx.g_term.push_back(2 * (2 - m.poisson_ratio) * (1 + m.poisson_ratio) / m.youngs_modulus);
    }
    const std::string first_model = r.pp_model().substr(0, r.pp_model().find('+'));
    if (first_model.rfind("hertz_mindlin", 0) == 0)
        ctx.tangential = Context::Tangential::spring;
    else if (first_model == "hertz")
        ctx.tangential = Context::Tangential::force;
    // What each analyser reads.
    const std::string& t = req.target;
    const std::string& qn = req.quantity;
    std::vector<std::string>& d = ctx.datasets;
    // positions for the volume filter and the quantities of positions (and the mixing grid)
    d = {"active"};
    if (!req.filter.volume.empty() || t == "mixing" || qn == "position" || qn == "potential_energy" ||
        qn == "coordination" || qn == "porosity" || qn == "residence_time" || t == "contacts_pp" ||
        t == "contacts_pw" || qn == "stress" || qn == "volume_stress")
        d.push_back("position");
    const bool contacts = t == "contacts_pp" || t == "contacts_pw" || qn == "stress" || qn == "volume_stress";
    if (t == "particles") {
        if (qn == "velocity" || qn == "kinetic_energy") d.push_back("velocity");
        if (qn == "angular_velocity" || qn == "kinetic_energy") d.push_back("angular_velocity");
        if (qn == "force") d.push_back("force");
        if (qn == "torque") d.push_back("torque");
        if (qn == "temperature") {
            if (!r.has_temperature())
                bad(file, "quantity", "the file has no temperatures (the run had no thermal model)");
            d.push_back("temperature");
        }
    }
    if (contacts) {
        d.insert(d.end(), {"velocity", "angular_velocity", "wall_offset", "wall_rotation", "wall_velocity",
                           "wall_angular_velocity", "history"});
    }
    if (t == "walls")
        d.insert(d.end(), {"wall_force", "wall_torque", "wall_offset", "wall_velocity", "wall_angular_velocity"});
    if (t == "bonds") {
        if (r.bond_count() == 0) bad(file, "target", "the file has no bonds");
        d.insert(d.end(), {"bond_force", "bond_strain", "bond_axis", "bond_broken"});
    }
    if (t == "walls" && req.wall >= static_cast<int>(r.wall_count()))
        bad(file, "wall", "wall " + std::to_string(req.wall) + " of " + std::to_string(r.wall_count()));
    if ((qn == "porosity" || qn == "volume_stress" || qn == "residence_time") && !ctx.volume)
        bad(file, "filter.volume", req.quantity + " needs an analysis volume");
    if (t == "mixing") {
        ctx.species.assign(n, -1);
        if (req.species.by == "material") {
            ctx.species_count = r.materials().size();
            for (std::size_t i = 0; i < n; ++i) ctx.species[i] = r.material()[i];
        } else if (req.species.by == "size") {
            const auto& e = req.species.size_edges;
            if (e.size() < 3 || !std::is_sorted(e.begin(), e.end()))
                bad(file, "species.size_edges", "give at least 3 ascending diameter edges (two classes or more)");
            ctx.species_count = e.size() - 1;
            for (std::size_t i = 0; i < n; ++i) {
                const double dia = 2 * ctx.radius[i];
                for (std::size_t k = 0; k + 1 < e.size(); ++k)
                    if (dia >= e[k] && (dia < e[k + 1] || (k + 2 == e.size() && dia == e[k + 1])))
                        ctx.species[i] = static_cast<int>(k);
            }
        } else {
            bad(file, "species.by", "unknown '" + req.species.by + "'; give material or size");
        }
        if (req.cell_size < 0) bad(file, "cell_size", "must be > 0 (or 0 for the default)");
    }
    if (req.bins.bins < 1) bad(file, "bins", "at least 1 bin");
    if (is_collisions(t)) {
        if (!r.has_collisions())
            bad(file, "target", "the file holds no collision records (its scene has no `collisions` section)");
        if (ctx.volume) bad(file, "filter.volume", "collision records have no position: no volume filter");
        d.clear();
    }
    return ctx;
}

bool selected(const Context& ctx, const Frame& f, std::size_t i) {
    return f.active[i] && ctx.static_pass[i] && (!ctx.volume || ctx.volume->inside(f.position[i]));
}

std::vector<TriangleMesh> wall_meshes(const StaticData& r, const Frame& f) {
    std::vector<TriangleMesh> out;
    for (std::size_t w = 0; w < r.wall_count(); ++w) {
        const WallSpec& spec = r.walls()[w];
        TriangleMesh m = spec.mesh;
        const WallState s = w < f.walls.size() ? f.walls[w] : WallState{};
        for (Vec3& v : m.vertices) v = rotate(s.rotation, v - spec.rotation_center) + spec.rotation_center + s.offset;
        out.push_back(std::move(m));
    }
    return out;
}

// One contact with its elastic forces, from the frame's geometry.
struct ContactValues {
    std::uint32_t a, b;  // particles (pp), or particle and global triangle (pw)
    double overlap;
    Vec3 normal;             // from a to b (to the wall)
    double normal_force;     // N, elastic Hertz (4/3) E* sqrt(R* d) d, repulsive > 0
    Vec3 tangential;         // N, on a
    Vec3 relative_velocity;  // m/s, of a's contact point relative to b's
};

double hertz(double e_star, double r_star, double overlap) {
    return 4.0 / 3.0 * e_star * std::sqrt(r_star * overlap) * overlap;
}

std::vector<ContactValues> pair_contacts(const Context& ctx, const Frame& f) {
    const auto& mat = ctx.r.material();
    std::vector<ContactValues> out;
    const std::vector<PairContact> pairs = find_pair_contacts(f.position, ctx.radius, f.active);
    out.reserve(pairs.size());
    const ContactHistory& h = f.history;
    std::size_t hk = 0;  // both sorted by (i, j): a merge
    for (const PairContact& p : pairs) {
        ContactValues c{p.i, p.j, p.overlap, p.normal, 0, {}, {}};
        const double ri = ctx.radius[p.i], rj = ctx.radius[p.j];
        const double r_star = ri * rj / (ri + rj);
        const int mi = mat[p.i], mj = mat[p.j];
        const double e_star = 1 / (ctx.e_term[mi] + ctx.e_term[mj]);
        c.normal_force = hertz(e_star, r_star, p.overlap);
        if (h.valid && ctx.tangential != Context::Tangential::none) {
            while (hk < h.pair_count() &&
                   (h.pair_ids[2 * hk] < p.i || (h.pair_ids[2 * hk] == p.i && h.pair_ids[2 * hk + 1] < p.j)))
                ++hk;
            if (hk < h.pair_count() && h.pair_ids[2 * hk] == p.i && h.pair_ids[2 * hk + 1] == p.j) {
                const Vec3 xi = h.pair_tangential[hk];
                if (ctx.tangential == Context::Tangential::force) {
                    c.tangential = xi;
                } else {
                    const double g_star = 1 / (ctx.g_term[mi] + ctx.g_term[mj]);
                    c.tangential = -8 * g_star * std::sqrt(r_star * p.overlap) * xi;
                }
            }
        }
        if (!f.velocity.empty()) {
            const Vec3 va = f.velocity[p.i] + cross(f.angular_velocity[p.i], (ri - 0.5 * p.overlap) * p.normal);
            const Vec3 vb = f.velocity[p.j] + cross(f.angular_velocity[p.j], -(rj - 0.5 * p.overlap) * p.normal);
            c.relative_velocity = va - vb;
        }
        out.push_back(c);
    }
    return out;
}

std::vector<ContactValues> wall_contacts(const Context& ctx, const Frame& f) {
    const auto& mat = ctx.r.material();
    const std::vector<TriangleMesh> meshes = wall_meshes(ctx.r, f);
    std::vector<ContactValues> out;
    const ContactHistory& h = f.history;
    for (const WallContact& w : find_wall_contacts(f.position, ctx.radius, f.active, meshes)) {
        ContactValues c{w.particle, w.triangle, w.overlap, w.normal, 0, {}, {}};
        const double r = ctx.radius[w.particle];
        const int mi = mat[w.particle], mw = ctx.r.walls()[w.wall].material;
        c.normal_force = hertz(1 / (ctx.e_term[mi] + ctx.e_term[mw]), r, w.overlap);
        if (h.valid && ctx.tangential != Context::Tangential::none) {
            // the history is sorted by (particle, triangle): binary search on the pairs
            std::size_t lo = 0, hi = h.wall_count();
            while (lo < hi) {
                const std::size_t mid = (lo + hi) / 2;
                const std::uint32_t p = h.wall_ids[2 * mid], t = h.wall_ids[2 * mid + 1];
                if (p < w.particle || (p == w.particle && t < w.triangle))
                    lo = mid + 1;
                else
                    hi = mid;
            }
            if (lo < h.wall_count() && h.wall_ids[2 * lo] == w.particle && h.wall_ids[2 * lo + 1] == w.triangle) {
                const Vec3 xi = h.wall_tangential[lo];
                const double g_star = 1 / (ctx.g_term[mi] + ctx.g_term[mw]);
                c.tangential =
                    ctx.tangential == Context::Tangential::force ? xi : -8 * g_star * std::sqrt(r * w.overlap) * xi;
            }
        }
        if (!f.velocity.empty()) {
            const WallState s = w.wall < f.walls.size() ? f.walls[w.wall] : WallState{};
            const Vec3 point = f.position[w.particle] + (r - w.overlap) * w.normal;
            const Vec3 centre = ctx.r.walls()[w.wall].rotation_center + s.offset;
            const Vec3 vw = s.velocity + cross(s.angular_velocity, point - centre);
            c.relative_velocity =
                f.velocity[w.particle] + cross(f.angular_velocity[w.particle], (r - w.overlap) * w.normal) - vw;
        }
        out.push_back(c);
    }
    return out;
}

// Per particle: sum over its contacts of r_c (x) F_c [N m] (the stress times the particle's volume).
std::vector<Sym> contact_moments(const Context& ctx, const Frame& f) {
    std::vector<Sym> s(ctx.radius.size());
    for (const ContactValues& c : pair_contacts(ctx, f)) {
        // force on a: -F_n n + F_t; on b the opposite; branch vectors from each centre to the
        // middle of the overlap
        const Vec3 fa = -c.normal_force * c.normal + c.tangential;
        s[c.a].add_outer((ctx.radius[c.a] - 0.5 * c.overlap) * c.normal, fa, 1);
        s[c.b].add_outer(-(ctx.radius[c.b] - 0.5 * c.overlap) * c.normal, -fa, 1);
    }
    for (const ContactValues& c : wall_contacts(ctx, f))
        s[c.a].add_outer((ctx.radius[c.a] - c.overlap) * c.normal, -c.normal_force * c.normal + c.tangential, 1);
    return s;
}

double contact_value(const Context& ctx, const ContactValues& c) {
    const std::string& q = ctx.req.quantity;
    if (q == "overlap") return c.overlap;
    if (q == "normal_force") return c.normal_force;
    if (q == "tangential_force") return norm(c.tangential);
    // relative_velocity
    const double vn = dot(c.relative_velocity, c.normal);
    if (ctx.component == "normal") return vn;
    if (ctx.component == "tangential") return norm(c.relative_velocity - vn * c.normal);
    return norm(c.relative_velocity);
}

// The values of one frame: one per selected entity (with its ids), or one scalar, or one per wall.
struct Values {
    std::vector<double> v, id, id2;
};

Values evaluate(const Context& ctx, const Frame& f) {
    Values out;
    const std::string& t = ctx.req.target;
    const std::string& q = ctx.req.quantity;
    const std::size_t n = ctx.radius.size();
    const auto push = [&](double value, double id, double id2 = kNaN) {
        out.v.push_back(value);
        out.id.push_back(id);
        out.id2.push_back(id2);
    };
    if (t == "particles") {
        if (q == "number" || q == "mass") {
            double sum = 0;
            for (std::size_t i = 0; i < n; ++i)
                if (selected(ctx, f, i)) sum += q == "number" ? 1.0 : ctx.mass[i];
            out.v = {sum};
            return out;
        }
        if (q == "porosity") {
            // every active particle of the material and size filter, by the part of it inside
            double solid = 0;
            const geometry::Aabb& box = ctx.volume->bounds();
            for (std::size_t i = 0; i < n; ++i) {
                if (!f.active[i] || !ctx.static_pass[i]) continue;
                const Vec3& p = f.position[i];
                const double r = ctx.radius[i];
                if (p.x + r <= box.min.x || p.y + r <= box.min.y || p.z + r <= box.min.z || p.x - r >= box.max.x ||
                    p.y - r >= box.max.y || p.z - r >= box.max.z)
                    continue;
                solid += sphere_volume_inside(*ctx.volume, p, r);
            }
            out.v = {1 - solid / ctx.volume->volume()};
            return out;
        }
        if (q == "volume_stress") {
            const std::vector<Sym> m = contact_moments(ctx, f);
            Sym total;
            for (std::size_t i = 0; i < n; ++i)
                if (selected(ctx, f, i)) {
                    total.xx += m[i].xx;
                    total.yy += m[i].yy;
                    total.zz += m[i].zz;
                    total.xy += m[i].xy;
                    total.xz += m[i].xz;
                    total.yz += m[i].yz;
                }
            out.v = {total.get(ctx.component) / ctx.volume->volume()};
            return out;
        }
        std::vector<std::uint32_t> coordination;
        std::vector<Sym> moments;
        if (q == "coordination") coordination = pair_contact_counts(f.position, ctx.radius, f.active);
        if (q == "stress") moments = contact_moments(ctx, f);
        const Vec3 g = ctx.r.gravity();
        for (std::size_t i = 0; i < n; ++i) {
            if (!selected(ctx, f, i)) continue;
            double v = 0;
            if (q == "position")
                v = pick(f.position[i], ctx.component);
            else if (q == "velocity")
                v = pick(f.velocity[i], ctx.component);
            else if (q == "angular_velocity")
                v = pick(f.angular_velocity[i], ctx.component);
            else if (q == "force")
                v = pick(f.force[i], ctx.component);
            else if (q == "torque")
                v = pick(f.torque[i], ctx.component);
            else if (q == "diameter")
                v = 2 * ctx.radius[i];
            else if (q == "temperature")
                v = f.temperature[i];
            else if (q == "potential_energy")
                v = -ctx.mass[i] * dot(g, f.position[i]);
            else if (q == "kinetic_energy") {
                const double r = ctx.radius[i], m = ctx.mass[i];
                const double trans = 0.5 * m * norm2(f.velocity[i]);
                const double rot = 0.5 * 0.4 * m * r * r * norm2(f.angular_velocity[i]);
                v = ctx.component == "translational" ? trans : ctx.component == "rotational" ? rot : trans + rot;
            } else if (q == "coordination")
                v = coordination[i];
            else if (q == "stress")
                v = moments[i].get(ctx.component) / (4.0 / 3.0 * kPi * std::pow(ctx.radius[i], 3));
            push(v, static_cast<double>(i));
        }
        return out;
    }
    if (t == "contacts_pp" || t == "contacts_pw") {
        const std::vector<ContactValues> cs = t == "contacts_pp" ? pair_contacts(ctx, f) : wall_contacts(ctx, f);
        double number = 0;
        for (const ContactValues& c : cs) {
            const bool pass =
                t == "contacts_pp" ? selected(ctx, f, c.a) || selected(ctx, f, c.b) : selected(ctx, f, c.a);
            if (!pass) continue;
            number += 1;
            if (q != "number") push(contact_value(ctx, c), c.a, c.b);
        }
        if (q == "number") out.v = {number};
        return out;
    }
    if (t == "walls") {
        for (std::size_t w = 0; w < f.walls.size(); ++w) {
            if (ctx.req.wall >= 0 && static_cast<int>(w) != ctx.req.wall) continue;
            const WallState& s = f.walls[w];
            const Vec3 v = q == "force"              ? s.force
                           : q == "torque"           ? s.torque
                           : q == "velocity"         ? s.velocity
                           : q == "angular_velocity" ? s.angular_velocity
                                                     : s.offset;
            out.v.push_back(pick(v, ctx.component));
            out.id.push_back(static_cast<double>(w));
        }
        return out;
    }
    if (t == "bonds") {
        const auto& bonds = ctx.r.bonds();
        const auto bond_pass = [&](const BondSpec& b) {
            const auto ok = [&](int id) { return id >= 0 && static_cast<std::size_t>(id) < n && selected(ctx, f, id); };
            return ok(b.i) || ok(b.j);
        };
        if (q == "fragments" || q == "fragment_size") {
            std::vector<std::uint8_t> broken(bonds.size()), active(n);
            for (std::size_t b = 0; b < bonds.size(); ++b) broken[b] = f.bond_state[b].broken;
            // fragments of the selected particles only
            for (std::size_t i = 0; i < n; ++i) active[i] = selected(ctx, f, i);
            const io::BondFragments fr = io::bond_fragments(bonds, broken, active);
            if (q == "fragments")
                out.v = {static_cast<double>(fr.count())};
            else
                for (std::size_t k = 0; k < fr.count(); ++k) push(static_cast<double>(fr.sizes[k]), k);
            return out;
        }
        double intact = 0, broken = 0;
        for (std::size_t b = 0; b < bonds.size(); ++b) {
            if (!bond_pass(bonds[b])) continue;
            const bool is_broken = f.bond_state[b].broken != 0;
            (is_broken ? broken : intact) += 1;
            if (q == "force")
                push(pick(f.bond_force[b], ctx.component), b);
            else if (q == "normal_force")
                push(-dot(f.bond_force[b], f.bond_state[b].axis), b);
            else if (q == "strain")
                push(f.bond_strain[b], b);
            else if (q == "stress" || q == "shear_stress") {
                // Over the bond's cross-section pi d^2 / 4: the axial part (> 0 in tension) or the
                // magnitude of the rest; the moments' share of the peak stress is left out.
                const Vec3 a = f.bond_state[b].axis, F = f.bond_force[b];
                const double area = std::numbers::pi * bonds[b].diameter * bonds[b].diameter / 4;
                const double axial = -dot(F, a);
                push(q == "stress" ? axial / area : norm(F + axial * a) / area, b);
            }
        }
        if (q == "number_intact") out.v = {intact};
        if (q == "number_broken") out.v = {broken};
        return out;
    }
    // mixing: a grid of sample cells over the volume's bounds, or the selected particles' bounds
    Vec3 lo, hi;
    if (ctx.volume) {
        lo = ctx.volume->bounds().min;
        hi = ctx.volume->bounds().max;
    } else {
        lo = Vec3{1, 1, 1} * std::numeric_limits<double>::max();
        hi = -lo;
        for (std::size_t i = 0; i < n; ++i)
            if (selected(ctx, f, i)) {
                lo = vmin(lo, f.position[i]);
                hi = vmax(hi, f.position[i]);
            }
    }
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) count += selected(ctx, f, i) && ctx.species[i] >= 0;
    MixingIndices m;
    if (count > 0) {
        const Vec3 ext = vmax(hi - lo, Vec3{1e-300, 1e-300, 1e-300});
        double cell = ctx.req.cell_size;
        if (cell <= 0) cell = std::cbrt(50.0 * ext.x * ext.y * ext.z / static_cast<double>(count));
        int dims[3];
        for (int d = 0; d < 3; ++d) dims[d] = std::max(1, static_cast<int>(std::ceil(ext[d] / cell - 1e-9)));
        const std::size_t cells = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
        std::vector<std::size_t> counts(cells * ctx.species_count, 0);
        for (std::size_t i = 0; i < n; ++i) {
            if (!selected(ctx, f, i) || ctx.species[i] < 0) continue;
            int c[3];
            for (int d = 0; d < 3; ++d)
                c[d] = std::clamp(static_cast<int>(std::floor((f.position[i][d] - lo[d]) / cell)), 0, dims[d] - 1);
            const std::size_t k = (static_cast<std::size_t>(c[2]) * dims[1] + c[1]) * dims[0] + c[0];
            ++counts[k * ctx.species_count + static_cast<std::size_t>(ctx.species[i])];
        }
        m = mixing_indices(counts, ctx.species_count, static_cast<std::size_t>(std::max(ctx.req.min_per_cell, 1)));
    } else {
        m.lacey = m.rhodes = m.segregation_intensity = kNaN;
    }
    out.v = {q == "lacey" ? m.lacey : q == "rhodes" ? m.rhodes : m.segregation_intensity};
    return out;
}

// Reads the frames (or interpolated states) a request asks for, one at a time.
class FrameSource {
public:
    FrameSource(const Context& ctx, const io::ResultsReader& reader) : ctx_(ctx), reader_(reader) {
        const std::vector<double> t = reader.times();
        if (ctx.req.times.empty()) {
            for (std::size_t k = 0; k < t.size(); ++k)
                if (t[k] >= ctx.req.filter.t_begin && t[k] <= ctx.req.filter.t_end) frames_.push_back(k);
        } else {
            for (double x : ctx.req.times)
                if (t.empty() || !(x >= t.front() && x <= t.back()))
                    bad(ctx.file, "times",
                        "time " + std::to_string(x) + " s is outside the saved frames" +
                            (t.empty() ? " (the file has none)"
                                       : " (" + std::to_string(t.front()) + " to " + std::to_string(t.back()) + " s)"));
            times_ = ctx.req.times;
            saved_ = t;
        }
    }
    std::size_t size() const { return times_.empty() ? frames_.size() : times_.size(); }
    Frame get(std::size_t k) const {
        if (times_.empty()) return reader_.read_frame(frames_[k], ctx_.datasets);
        const double x = times_[k];
        const auto it = std::lower_bound(saved_.begin(), saved_.end(), x);
        const std::size_t b = static_cast<std::size_t>(it - saved_.begin());
        if (saved_[b] == x) return reader_.read_frame(b, ctx_.datasets);
        Frame fa = reader_.read_frame(b - 1, ctx_.datasets), fb = reader_.read_frame(b, ctx_.datasets);
        Frame f = io::interpolate_between(fa, fb, x);
        // the contacts of the nearer frame's history (interpolation drops it)
        f.history = (x - saved_[b - 1] <= saved_[b] - x) ? std::move(fa.history) : std::move(fb.history);
        return f;
    }

private:
    const Context& ctx_;
    const io::ResultsReader& reader_;
    std::vector<std::size_t> frames_;
    std::vector<double> times_, saved_;
};

std::string column_base(const Context& ctx) {
    std::string s = ctx.req.quantity;
    if (!ctx.component.empty()) s += "_" + ctx.component;
    return s;
}

const char* statistic_name(Statistic s) {
    switch (s) {
        case Statistic::mean:
            return "mean";
        case Statistic::min:
            return "min";
        case Statistic::max:
            return "max";
        case Statistic::sum:
            return "sum";
        case Statistic::count:
            return "count";
        case Statistic::distribution:
            return "distribution";
    }
    return "?";
}

// Time inside the volume of each particle over the window: each interval between two
// consecutive frames counts whole when the particle is inside at both ends, and up to the
// crossing (bisection on the straight path between the two positions) when inside at one.
std::vector<double> residence_times(const Context& ctx, const io::ResultsReader& reader, std::vector<double>& ids) {
    FrameSource src(ctx, reader);
    const std::size_t n = ctx.radius.size();
    std::vector<double> t_in(n, 0);
    std::vector<std::uint8_t> ever(n, 0);
    if (src.size() == 0) return {};
    Frame prev = src.get(0);
    for (std::size_t k = 1; k < src.size(); ++k) {
        Frame cur = src.get(k);
        const double dt = cur.time - prev.time;
        for (std::size_t i = 0; i < n; ++i) {
            if (!ctx.static_pass[i] || !prev.active[i] || !cur.active[i]) continue;
            const Vec3 a = prev.position[i], b = cur.position[i];
            const bool in_a = ctx.volume->inside(a), in_b = ctx.volume->inside(b);
            if (in_a || in_b) ever[i] = 1;
            if (in_a && in_b) {
                t_in[i] += dt;
            } else if (in_a != in_b) {
                double lo = 0, hi = 1;  // s at which the path crosses: inside(a + s (b - a)) changes
                for (int it = 0; it < 50; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    (ctx.volume->inside(a + mid * (b - a)) == in_a ? lo : hi) = mid;
                }
                t_in[i] += dt * (in_a ? lo : 1 - lo);
            }
        }
        prev = std::move(cur);
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i)
        if (ever[i]) {
            out.push_back(t_in[i]);
            ids.push_back(static_cast<double>(i));
        }
    return out;
}

// The quantity of each record of the file that ended in the window, of the target's kind, with a
// particle that passes the material and size filter (for walls the particle, for pairs either).
std::vector<double> collision_values(const Context& ctx, const io::ResultsReader& reader) {
    const std::string& t = ctx.req.target;
    const std::string& q = ctx.req.quantity;
    const bool normal = ctx.component != "tangential";
    std::vector<double> out;
    for (const CollisionRecord& c : reader.collisions()) {
        if ((t == "collisions_pp" && c.kind != 0) || (t == "collisions_pw" && c.kind != 1)) continue;
        if (!(c.end_time >= ctx.req.filter.t_begin && c.end_time <= ctx.req.filter.t_end)) continue;
        const bool pass = (c.i < ctx.static_pass.size() && ctx.static_pass[c.i]) ||
                          (c.kind == 0 && c.j < ctx.static_pass.size() && ctx.static_pass[c.j]);
        if (!pass) continue;
        double v = 1;  // number: counted
        if (q == "duration")
            v = c.duration();
        else if (q == "max_normal_force")
            v = c.max_normal_force;
        else if (q == "max_force")
            v = c.max_force;
        else if (q == "impact_velocity")
            v = normal ? c.impact_normal_velocity : c.impact_tangential_velocity;
        else if (q == "rebound_velocity")
            v = normal ? c.rebound_normal_velocity : c.rebound_tangential_velocity;
        else if (q == "restitution")
            v = c.impact_normal_velocity > 0 ? c.rebound_normal_velocity / c.impact_normal_velocity : kNaN;
        else if (q == "dissipated_energy")
            v = c.dissipated_energy;
        out.push_back(v);
    }
    return out;
}

void add_distribution_rows(Table& t, double time, const std::vector<double>& v, const Bins& bins, double lo,
                           double hi) {
    const Histogram h = histogram(v, bins.bins, lo, hi);
    const double width = (hi - lo) / bins.bins;
    for (int k = 0; k < bins.bins; ++k) {
        t.columns[0].push_back(time);
        t.columns[1].push_back(lo + k * width);
        t.columns[2].push_back(k + 1 == bins.bins ? hi : lo + (k + 1) * width);
        t.columns[3].push_back(h.counts[k]);
        t.columns[4].push_back(v.empty() ? kNaN : h.counts[k] / static_cast<double>(v.size()));
        t.columns[5].push_back(h.outside);
    }
}

Table distribution_table(const Context& ctx) {
    Table t;
    const std::string unit = ctx.q.unit;
    t.add_column("time", "s");
    t.add_column(column_base(ctx) + "_bin_lo", unit);
    t.add_column(column_base(ctx) + "_bin_hi", unit);
    t.add_column("count", "");
    t.add_column("fraction", "-");
    t.add_column("outside", "");
    return t;
}

double statistic_value(const Summary& s, Statistic st) {
    return st == Statistic::mean  ? s.mean
           : st == Statistic::min ? s.min
           : st == Statistic::max ? s.max
           : st == Statistic::sum ? s.sum
                                  : static_cast<double>(s.count);
}

// A time series' values at one frame, after its time: the scalar, one per wall, or the statistics
// over the entities in the request's order. What analyze() writes per time and a monitor per save.
std::vector<double> row_of(const Context& ctx, const Frame& f) {
    Values v = evaluate(ctx, f);
    if (ctx.q.kind == Kind::scalar || ctx.q.kind == Kind::per_wall) return std::move(v.v);
    const Summary s = summarize(v.v);
    std::vector<double> row;
    for (Statistic st : ctx.req.statistics) row.push_back(statistic_value(s, st));
    return row;
}

// The columns of that row (names, units): a per-wall quantity's one per wall of the request.
void row_columns(const Context& ctx, Table& t) {
    const std::string base = column_base(ctx);
    if (ctx.q.kind == Kind::scalar) {
        t.add_column(base, ctx.q.unit);
    } else if (ctx.q.kind == Kind::per_wall) {
        for (std::size_t w = 0; w < ctx.r.wall_count(); ++w)
            if (ctx.req.wall < 0 || static_cast<int>(w) == ctx.req.wall)
                t.add_column(ctx.r.walls()[w].name + "_" + base, ctx.q.unit);
    } else {
        for (Statistic st : ctx.req.statistics)
            t.add_column(base + "_" + statistic_name(st), st == Statistic::count ? "" : ctx.q.unit);
    }
}

}  // namespace

std::size_t Table::add_column(std::string name, std::string unit, std::vector<double> values) {
    names.push_back(std::move(name));
    units.push_back(std::move(unit));
    columns.push_back(std::move(values));
    return columns.size() - 1;
}

const std::vector<double>& Table::column(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return columns[k];
    throw std::out_of_range("the table has no column '" + name + "'");
}

Region Region::box(Point lo, Point hi) {
    Region r;
    r.shape = "box";
    r.min = lo;
    r.max = hi;
    return r;
}

Region Region::sphere(Point c, double radius) {
    Region r;
    r.shape = "sphere";
    r.center = c;
    r.radius = radius;
    return r;
}

Region Region::cylinder(Point base, Point axis, double radius, double height) {
    Region r;
    r.shape = "cylinder";
    r.base = base;
    r.axis = axis;
    r.radius = radius;
    r.height = height;
    return r;
}

Region Region::named(std::string name) {
    Region r;
    r.shape = "named";
    r.name = std::move(name);
    return r;
}

Table analyze(const std::string& results_path, const Request& request) {
    const io::ResultsReader reader(results_path);
    // Damaged static data (a material index out of range, a bond id past the particles) would
    // index out of bounds: refused, as `kiesel info` refuses it.
    io::require_valid_static_data(reader);
    const StaticData data = StaticData::of_file(reader);
    const Context ctx = make_context(data, request, results_path);
    const bool distribution = std::find(request.statistics.begin(), request.statistics.end(),
                                        Statistic::distribution) != request.statistics.end();
    if (distribution && request.statistics.size() > 1)
        bad(results_path, "statistics", "distribution cannot be combined with other statistics in one table");
    if (request.statistics.empty()) bad(results_path, "statistics", "no statistic asked for");
    const std::string base = column_base(ctx);

    if (ctx.q.kind == Kind::window) {
        std::vector<double> ids;
        const std::vector<double> v =
            is_collisions(request.target) ? collision_values(ctx, reader) : residence_times(ctx, reader, ids);
        const std::vector<double> t = reader.times();
        double end = kNaN;
        for (double x : t)
            if (x >= request.filter.t_begin && x <= request.filter.t_end) end = x;
        if (distribution) {
            Table out = distribution_table(ctx);
            const Summary s = summarize(v);
            const double lo = request.bins.lo != request.bins.hi ? request.bins.lo : (v.empty() ? 0 : s.min);
            const double hi = request.bins.lo != request.bins.hi ? request.bins.hi : (v.empty() ? 0 : s.max);
            add_distribution_rows(out, end, v, request.bins, lo, hi);
            return out;
        }
        Table out;
        out.add_column("time", "s", {end});
        const Summary s = summarize(v);
        if (is_collisions(request.target) && request.quantity == "number") {
            out.add_column("number", "", {static_cast<double>(s.count)});
            return out;
        }
        for (Statistic st : request.statistics)
            out.add_column(base + "_" + statistic_name(st), st == Statistic::count ? "" : ctx.q.unit,
                           {statistic_value(s, st)});
        return out;
    }

    FrameSource src(ctx, reader);
    if (ctx.q.kind == Kind::scalar || ctx.q.kind == Kind::per_wall) {
        Table out;
        out.add_column("time", "s");
        for (std::size_t k = 0; k < src.size(); ++k) {
            const Frame f = src.get(k);
            const std::vector<double> v = row_of(ctx, f);
            if (out.columns.size() == 1) row_columns(ctx, out);
            if (v.size() + 1 != out.columns.size())
                bad(results_path, "wall", "frame " + std::to_string(k) + " holds another number of walls");
            out.columns[0].push_back(f.time);
            for (std::size_t c = 0; c < v.size(); ++c) out.columns[c + 1].push_back(v[c]);
        }
        if (out.columns.size() == 1) out.add_column(base, ctx.q.unit);
        return out;
    }

    // Entities: statistics over them at each time.
    if (distribution) {
        double lo = request.bins.lo, hi = request.bins.hi;
        if (lo == hi) {  // one pass for the range of every time
            lo = std::numeric_limits<double>::infinity();
            hi = -lo;
            for (std::size_t k = 0; k < src.size(); ++k) {
                const Summary s = summarize(evaluate(ctx, src.get(k)).v);
                if (s.count == 0) continue;
                lo = std::min(lo, s.min);
                hi = std::max(hi, s.max);
            }
            if (lo > hi) lo = hi = 0;
        }
        Table out = distribution_table(ctx);
        for (std::size_t k = 0; k < src.size(); ++k) {
            const Frame f = src.get(k);
            add_distribution_rows(out, f.time, evaluate(ctx, f).v, request.bins, lo, hi);
        }
        return out;
    }
    Table out;
    out.add_column("time", "s");
    row_columns(ctx, out);
    for (std::size_t k = 0; k < src.size(); ++k) {
        const Frame f = src.get(k);
        const std::vector<double> v = row_of(ctx, f);
        out.columns[0].push_back(f.time);
        for (std::size_t c = 0; c < v.size(); ++c) out.columns[c + 1].push_back(v[c]);
    }
    return out;
}

Table values_at(const std::string& results_path, const Request& request, double time) {
    const io::ResultsReader reader(results_path);
    io::require_valid_static_data(reader);
    const StaticData data = StaticData::of_file(reader);
    Request r = request;
    r.times = {time};
    const Context ctx = make_context(data, r, results_path);
    if (ctx.q.kind == Kind::window || r.target == "mixing")
        bad(results_path, "quantity", r.quantity + " has no value per entity at one time");
    const FrameSource src(ctx, reader);
    const Values v = evaluate(ctx, src.get(0));
    Table out;
    const bool pair = r.target == "contacts_pp" || r.target == "contacts_pw";
    if (ctx.q.kind == Kind::scalar) {
        out.add_column(column_base(ctx), ctx.q.unit, v.v);
        return out;
    }
    out.add_column(pair ? (r.target == "contacts_pw" ? "particle" : "id") : "id", "", v.id);
    if (pair) out.add_column(r.target == "contacts_pw" ? "triangle" : "id2", "", v.id2);
    out.add_column(column_base(ctx), ctx.q.unit, v.v);
    return out;
}

std::string quantity_unit(const std::string& target, const std::string& quantity, const std::string& component) {
    const QuantityInfo& q = info_of("", target, quantity);
    component_of("", q, component);
    return q.unit;
}

std::vector<std::string> known_analysers() {
    std::vector<std::string> out;
    for (const AnalyserInfo& a : analysers()) out.push_back(a.target + " " + a.quantity);
    return out;
}

std::vector<AnalyserInfo> analysers() {
    std::vector<AnalyserInfo> out;
    for (const auto& [target, quantities] : table_of_quantities())
        for (const auto& [name, q] : quantities) {
            const AnalyserInfo::Values values = q.kind == Kind::entities   ? AnalyserInfo::Values::entities
                                                : q.kind == Kind::scalar   ? AnalyserInfo::Values::per_time
                                                : q.kind == Kind::per_wall ? AnalyserInfo::Values::per_wall
                                                                           : AnalyserInfo::Values::window;
            out.push_back({target, name, q.unit, components_of(q.components), values});
        }
    return out;
}

}  // namespace kiesel::analysis

namespace kiesel::analysis {

// The monitor keeps what its Context refers to (the request, the static data) in one place that
// does not move.
struct Monitor::Impl {
    Request request;
    std::shared_ptr<const StaticData> data;
    std::string file;
    std::optional<Context> ctx;
    Table columns;
};

Monitor::Monitor(const Request& request, std::shared_ptr<const StaticData> data, const std::string& file)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.request = request;
    m.data = std::move(data);
    m.file = file;
    const auto refuse = [&](const std::string& field, const std::string& why) { bad(file, field, why); };
    if (request.statistics.empty()) refuse("statistics", "no statistic asked for");
    for (Statistic st : request.statistics)
        if (st == Statistic::distribution)
            refuse("statistics",
                   "a monitor writes one row per save: distribution (a table per time) is for `kiesel analyze`");
    if (!request.times.empty())
        refuse("times", "a monitor is evaluated at every save; interpolated times are for `kiesel analyze`");
    if (std::isfinite(request.filter.t_begin) || std::isfinite(request.filter.t_end))
        refuse("filter.time", "a monitor is evaluated at every save; a time window is for `kiesel analyze`");
    m.ctx.emplace(make_context(*m.data, m.request, file));
    if (m.ctx->q.kind == Kind::window)
        refuse("quantity", request.quantity + " spans the whole run: it is for `kiesel analyze` on the results file");
    row_columns(*m.ctx, m.columns);
}

Monitor::~Monitor() = default;
Monitor::Monitor(Monitor&&) noexcept = default;
Monitor& Monitor::operator=(Monitor&&) noexcept = default;

const std::vector<std::string>& Monitor::names() const { return impl_->columns.names; }
const std::vector<std::string>& Monitor::units() const { return impl_->columns.units; }

std::vector<double> Monitor::row(const Frame& frame) const {
    std::vector<double> v = row_of(*impl_->ctx, frame);
    if (v.size() != impl_->columns.names.size())
        throw std::runtime_error(impl_->file + ": monitor: the frame at t = " + std::to_string(frame.time) +
                                 " s holds another number of walls than the scene");
    return v;
}

}  // namespace kiesel::analysis
