#include "kiesel/io/results/results_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/hdf5_util.hpp"
#include "kiesel/io/results/results_format.hpp"
#include "kiesel/io/results/results_schema.hpp"

namespace kiesel::io {

using namespace detail;

namespace {

namespace fs = std::filesystem;

// Problems grouped by kind: the first few of each kind are listed, the rest counted.
class Problems {
public:
    explicit Problems(std::size_t max_per_kind) : max_(max_per_kind) {}

    void add(const std::string& kind, std::string line) {
        Kind& k = kinds_[kind];
        if (k.count == 0) order_.push_back(kind);
        if (k.lines.size() < max_) k.lines.push_back(std::move(line));
        ++k.count;
    }

    bool empty() const { return order_.empty(); }
    std::size_t count() const {  // problems added, listed or not
        std::size_t n = 0;
        for (const auto& [kind, k] : kinds_) n += k.count;
        return n;
    }

    std::vector<std::string> lines() const {
        std::vector<std::string> out;
        for (const std::string& kind : order_) {
            const Kind& k = kinds_.at(kind);
            for (const std::string& l : k.lines) out.push_back(l);
            if (k.count > k.lines.size())
                out.push_back(fmt::format("... and {} more of this kind ({})", k.count - k.lines.size(), kind));
        }
        return out;
    }

private:
    struct Kind {
        std::vector<std::string> lines;
        std::size_t count = 0;
    };
    std::size_t max_;
    std::map<std::string, Kind> kinds_;
    std::vector<std::string> order_;
};

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// A fixed-length string attribute, or nullopt when it cannot be read. A
// variable-length one is refused unread (results_format.hpp says why).
std::optional<std::string> string_attribute(hid_t loc, const char* name) {
    Handle a = attribute_handle(H5Aopen(loc, name, H5P_DEFAULT));
    if (!a.valid()) return std::nullopt;
    Handle type = type_handle(H5Aget_type(a.get()));
    Handle space = space_handle(H5Aget_space(a.get()));
    if (!type.valid() || !space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1 ||
        !string_type_problem(type.get(), 1).empty())
        return std::nullopt;
    std::vector<std::string> value;
    if (!read_fixed_strings(
            type.get(), 1, [&](hid_t mem, void* buf) { return H5Aread(a.get(), mem, buf); }, value))
        return std::nullopt;
    return value.front();
}

// Name and row count (first extent) of every dataset directly in /frames.
struct ListedDataset {
    std::string name;
    hsize_t rows = 0;
    bool readable = false;
};

std::vector<ListedDataset> frame_dataset_rows(hid_t file, bool& frames_group_ok) {
    std::vector<ListedDataset> out;
    frames_group_ok = false;
    if (H5Lexists(file, "frames", H5P_DEFAULT) <= 0) return out;
    Handle g = group_handle(H5Gopen2(file, "frames", H5P_DEFAULT));
    if (!g.valid()) return out;
    std::vector<std::string> names;
    auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->emplace_back(name);
        return 0;
    };
    if (H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names) < 0) return out;
    frames_group_ok = true;
    for (const std::string& name : names) {
        ListedDataset r;
        r.name = name;
        Handle d = dataset_handle(H5Dopen2(g.get(), name.c_str(), H5P_DEFAULT));
        if (d.valid()) {
            Handle space = space_handle(H5Dget_space(d.get()));
            const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
            if (rank >= 1) {
                std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
                if (H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) >= 0) {
                    r.rows = dims[0];
                    r.readable = true;
                }
            }
        }
        out.push_back(std::move(r));
    }
    return out;
}

// Of the datasets directly in `group`, how many there are and how many carry the Fletcher-32
// checksum filter (files written before the writer added it have none).
std::pair<std::size_t, std::size_t> checksummed_datasets(hid_t file, const char* group) {
    std::pair<std::size_t, std::size_t> n{0, 0};
    if (!link_exists(file, group)) return n;
    Handle g = group_handle(H5Gopen2(file, group, H5P_DEFAULT));
    std::vector<std::string> names;
    auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->emplace_back(name);
        return 0;
    };
    if (!g.valid() || H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names) < 0) return n;
    for (const std::string& name : names) {
        Handle d = dataset_handle(H5Dopen2(g.get(), name.c_str(), H5P_DEFAULT));
        if (!d.valid()) continue;
        Handle dcpl = plist_handle(H5Dget_create_plist(d.get()));
        unsigned flags = 0;
        std::size_t nelmts = 0;
        ++n.first;
        if (dcpl.valid() &&
            H5Pget_filter_by_id2(dcpl.get(), H5Z_FILTER_FLETCHER32, &flags, &nelmts, nullptr, 0, nullptr, nullptr) >= 0)
            ++n.second;
    }
    return n;
}

std::string plural(std::size_t n, const char* word) { return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s"); }

// Whether one value meets `check` (results_schema.hpp allows each check
// only for the element types it fits).
bool passes(Check, const Vec3& v) { return finite(v); }
bool passes(Check, const Quat& q) { return finite(q); }
bool passes(Check check, double x) { return std::isfinite(x) && (check != Check::Absolute || x >= 0); }
bool passes(Check check, std::uint8_t x) { return check != Check::Flag || x <= 1; }
bool passes(Check, std::uint32_t) { return true; }

// The values of one per-particle (per-bond) dataset of a frame: how many fail
// its check, reported as one problem of the dataset's kind. `item` names what
// a value belongs to: "particle" or "bond".
template <class T>
void check_values(const FrameDataset& d, const std::vector<T>& values, const std::string& where, const char* item,
                  Problems& problems) {
    std::size_t bad = 0, first = 0;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!passes(d.check, values[i]) && bad++ == 0) first = i;
    if (bad == 0) return;
    const char* s = bad == 1 ? "" : "s";
    if constexpr (std::is_arithmetic_v<T>) {
        const auto value = +values[first];  // a number, also for uint8_t
        if (d.check == Check::Flag)
            return problems.add(fmt::format("{} flag", d.name),
                                fmt::format("{}: {} {} flag{} neither 0 nor 1 (first: {} {}, value {})", where, bad,
                                            d.name, s, item, first, value));
        if (d.check == Check::Absolute)
            return problems.add(d.name, fmt::format("{}: {} {}{} not finite or below 0 {} (first: {} {}, {} {})", where,
                                                    bad, d.name, s, d.unit, item, first, value, d.unit));
    }
    problems.add(fmt::format("non-finite {}", d.name),
                 fmt::format("{}: {} non-finite {} value{} (first: {} {})", where, bad, d.name, s, item, first));
}

// Whether every checked value of one wall's state passes.
bool wall_ok(const WallState& w) {
    for (const FrameDataset& d : kFrameDatasets)
        if (d.rows == Rows::Walls && d.check != Check::None) {
            const bool ok = std::visit(
                [&](auto m) {
                    if constexpr (std::is_same_v<typename MemberOf<decltype(m)>::Class, WallState>)
                        return passes(d.check, w.*m);
                    else
                        return true;
                },
                d.member);
            if (!ok) return false;
        }
    return true;
}

// Checks one frame's values; `where` names it ("frame 3 (t = 0.1 s)").
void check_frame(const Frame& f, const std::string& where, Problems& problems) {
    for (const FrameDataset& d : kFrameDatasets)
        if ((d.rows == Rows::Particles || d.rows == Rows::Bonds) && d.check != Check::None)
            std::visit(
                [&](auto m) {
                    using M = MemberOf<decltype(m)>;
                    const char* item = d.rows == Rows::Bonds ? "bond" : "particle";
                    if constexpr (std::is_same_v<typename M::Class, Frame> && kIsVector<typename M::Value>) {
                        check_values(d, f.*m, where, item, problems);
                    } else if constexpr (std::is_same_v<typename M::Class, BondState>) {
                        std::vector<typename M::Value> values;
                        values.reserve(f.bond_state.size());
                        for (const BondState& b : f.bond_state) values.push_back(b.*m);
                        check_values(d, values, where, item, problems);
                    }
                },
                d.member);
    for (std::size_t w = 0; w < f.walls.size(); ++w)
        if (!wall_ok(f.walls[w]))
            problems.add("non-finite wall state", fmt::format("{}: wall {} has a non-finite state", where, w));
}

void check_static(const ResultsReader& r, Problems& problems) {
    const std::size_t m = r.materials().size();
    for (std::size_t i = 0; i < r.particle_count(); ++i) {
        const double rad = r.radius()[i], cr = r.contact_radius()[i];
        if (!std::isfinite(rad) || !(rad > 0))
            problems.add("particle radius", fmt::format("/particles/radius: particle {} has radius {}", i, rad));
        if (!std::isfinite(cr) || !(cr >= rad))
            problems.add(
                "particle contact radius",
                fmt::format("/particles/contact_radius: particle {} has contact radius {} (radius {})", i, cr, rad));
        const int mat = r.material()[i];
        if (mat < 0 || static_cast<std::size_t>(mat) >= m)
            problems.add("particle material",
                         fmt::format("/particles/material: particle {} has material {} (the file has {})", i, mat,
                                     plural(m, "material")));
    }
    for (std::size_t k = 0; k < m; ++k) {
        const Material& mat = r.materials()[k];
        if (!std::isfinite(mat.density) || !std::isfinite(mat.youngs_modulus) || !std::isfinite(mat.poisson_ratio))
            problems.add("material",
                         fmt::format("/materials: material {} ('{}') has a non-finite property", k, mat.name));
    }
    for (std::size_t w = 0; w < r.wall_count(); ++w) {
        const WallSpec& wall = r.walls()[w];
        if (wall.material < 0 || static_cast<std::size_t>(wall.material) >= m)
            problems.add("wall material", fmt::format("/walls/{}: material {} (the file has {})", w, wall.material,
                                                      plural(m, "material")));
        bool ok = finite(wall.rotation_center);
        for (const Vec3& v : wall.mesh.vertices) ok = ok && finite(v);
        if (!ok) problems.add("wall geometry", fmt::format("/walls/{}: non-finite vertex or rotation centre", w));
    }
    const std::size_t n = r.particle_count();
    for (std::size_t k = 0; k < r.bond_count(); ++k) {
        const BondSpec& b = r.bonds()[k];
        if (b.i < 0 || b.j <= b.i || static_cast<std::size_t>(b.j) >= n)
            problems.add("bond ids", fmt::format("/bonds/ids: bond {} joins particles {} and {} (the file has {}; "
                                                 "the first id must be the smaller)",
                                                 k, b.i, b.j, plural(n, "particle")));
        if (!std::isfinite(b.diameter) || !(b.diameter > 0))
            problems.add("bond diameter", fmt::format("/bonds/diameter: bond {} has diameter {} m", k, b.diameter));
        if (!std::isfinite(b.initial_length) || !(b.initial_length > 0))
            problems.add("bond length",
                         fmt::format("/bonds/initial_length: bond {} has initial length {} m", k, b.initial_length));
        if (b.material < 0 || static_cast<std::size_t>(b.material) >= m)
            problems.add("bond material", fmt::format("/bonds/material: bond {} has material {} (the file has {})", k,
                                                      b.material, plural(m, "material")));
    }
}

// The /frames/history_* columns and the row counts of the /history tables, read as stored: the
// reader resolves them into each frame's contacts and does not give them out.
struct HistoryIndexColumns {
    std::array<std::vector<std::uint64_t>, kContactKinds> first, count;
    // Rows of the shortest table of each kind: the rows every table of that kind has.
    std::array<std::uint64_t, kContactKinds> table_rows{};
    bool read = false;  // false: a column or table could not be read (reported elsewhere)
};

std::vector<std::uint64_t> read_column(hid_t group, const char* name, hsize_t rows, bool& ok) {
    std::vector<std::uint64_t> out;
    Handle d = dataset_handle(H5Dopen2(group, name, H5P_DEFAULT));
    Handle space = d.valid() ? space_handle(H5Dget_space(d.get())) : Handle{};
    hsize_t dims[1] = {0};
    if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 1 ||
        H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 || dims[0] < rows) {
        ok = false;
        return out;
    }
    out.resize(rows);
    const hsize_t start = 0;
    Handle mem = space_handle(H5Screate_simple(1, &rows, nullptr));
    if (rows > 0 && (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &rows, nullptr) < 0 ||
                     H5Dread(d.get(), H5T_NATIVE_UINT64, mem.get(), space.get(), H5P_DEFAULT, out.data()) < 0))
        ok = false;
    return out;
}

HistoryIndexColumns read_history_index(hid_t file, hsize_t frames) {
    HistoryIndexColumns c;
    bool ok = link_exists(file, "frames") && link_exists(file, "history");
    if (!ok) return c;
    Handle g = group_handle(H5Gopen2(file, "frames", H5P_DEFAULT));
    Handle hg = group_handle(H5Gopen2(file, "history", H5P_DEFAULT));
    if (!g.valid() || !hg.valid()) return c;
    for (Contacts k : {Contacts::Pair, Contacts::Wall}) {
        const std::size_t i = index_of(k);
        c.first[i] = read_column(g.get(), history_index_dataset(k, HistoryIndex::Of::First).name, frames, ok);
        c.count[i] = read_column(g.get(), history_index_dataset(k, HistoryIndex::Of::Count).name, frames, ok);
        c.table_rows[i] = UINT64_MAX;
    }
    for (const HistoryDataset& d : kHistoryDatasets) {
        if (!link_exists(hg.get(), d.name)) {
            ok = ok && d.optional;  // a missing table every file has: the reader names it
            continue;
        }
        Handle t = dataset_handle(H5Dopen2(hg.get(), d.name, H5P_DEFAULT));
        Handle space = t.valid() ? space_handle(H5Dget_space(t.get())) : Handle{};
        hsize_t dims[2] = {0, 0};
        if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != d.rank() ||
            H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) {
            ok = false;
            continue;
        }
        std::uint64_t& rows = c.table_rows[index_of(d.contacts)];
        rows = std::min<std::uint64_t>(rows, dims[0]);
    }
    c.read = ok;
    return c;
}

// Frames that hold a contact history index it consecutively: frame k's contacts start where the
// previous such frame's end, and lie inside every table of their kind. A frame without history
// has first = 2^64 - 1 and count 0 for both kinds. The tables may hold more rows than the frames
// index (those of a frame a kill, or a failed write, cut short), so a last count too small is
// caught only by the contact counts (check_frame_against_run) or the checksum.
void check_history_index(const HistoryIndexColumns& c, std::size_t frames, Problems& problems) {
    std::array<std::uint64_t, kContactKinds> next{};
    for (std::size_t k = 0; k < frames; ++k) {
        const bool pairs_saved = c.first[0][k] != UINT64_MAX, walls_saved = c.first[1][k] != UINT64_MAX;
        if (pairs_saved != walls_saved) {
            problems.add("history index", fmt::format("/frames/history_pair_first, history_wall_first: frame {} holds "
                                                      "the history of one kind of contact only",
                                                      k));
            continue;
        }
        for (Contacts kind : {Contacts::Pair, Contacts::Wall}) {
            const std::size_t i = index_of(kind);
            const char* first_name = history_index_dataset(kind, HistoryIndex::Of::First).name;
            const char* count_name = history_index_dataset(kind, HistoryIndex::Of::Count).name;
            const std::uint64_t first = c.first[i][k], count = c.count[i][k], rows = c.table_rows[i];
            const char* table = kind == Contacts::Pair ? "pair" : "wall";
            if (!pairs_saved) {
                if (count != 0)
                    problems.add("history index", fmt::format("/frames/{}: frame {} is saved without history but "
                                                              "counts {} contacts",
                                                              count_name, k, count));
                continue;
            }
            if (first != next[i])
                problems.add("history index",
                             fmt::format("/frames/{}: frame {}'s contacts start at row {}, not at row {} where the "
                                         "previous frames' end",
                                         first_name, k, first, next[i]));
            if (first > rows || count > rows - first)
                problems.add("history index", fmt::format("/frames/{}: frame {}'s {} contacts from row {} reach past "
                                                          "the end of the /history/{}_* tables ({} rows)",
                                                          count_name, k, count, first, table, rows));
            next[i] = first + count;
        }
    }
}

// The values of a frame that must agree with the run: time = step x time_step and, where history
// was saved, the contact counts against it.
void check_frame_against_run(const Frame& f, double dt, const std::string& where, Problems& problems) {
    // The engines compute time = double(step) * dt, one rounding: within half an ulp of the
    // exact product. 4 ulps leave room for a writer that rounds once more (a fused or extended-
    // precision product), and still catch a flipped bit anywhere in `step` (a change of at least
    // 1 in 2^50 of it, for steps below 2^50) and in all but the lowest three bits of `time`'s
    // mantissa (the checksum catches those).
    if (std::isfinite(dt) && dt > 0 && std::isfinite(f.time)) {
        const double expected = static_cast<double>(f.step) * dt;
        if (std::abs(f.time - expected) > 4 * std::numeric_limits<double>::epsilon() * std::abs(expected))
            problems.add("time and step",
                         fmt::format("/frames/time, step: {} is step {}, which at a time step of {:g} s is t = {:.17g} "
                                     "s, not {:.17g} s",
                                     where, f.step, dt, expected, f.time));
    }
    // contacts_pp (_pw) counts the touching pairs (particle-wall contacts) after the frame's step;
    // the history holds them and also pairs only within their contact radius (contact_radius >
    // radius) and pairs with a particle that left: so contacts <= history contacts, equal only in
    // some runs. The state at step 0 is counted before any contact has a history.
    if (!f.history.valid || f.step == 0) return;
    if (f.contacts_pp > f.history.pair_count())
        problems.add("contact count", fmt::format("/frames/contacts_pp, history_pair_count: {} counts {} "
                                                  "particle-particle contacts but holds the history of {}",
                                                  where, f.contacts_pp, f.history.pair_count()));
    if (f.contacts_pw > f.history.wall_count())
        problems.add("contact count", fmt::format("/frames/contacts_pw, history_wall_count: {} counts {} "
                                                  "particle-wall contacts but holds the history of {}",
                                                  where, f.contacts_pw, f.history.wall_count()));
    if (!std::isfinite(f.history.skin_factor) || f.history.skin_factor < 0)
        problems.add("skin factor",
                     fmt::format("/frames/history_skin_factor: {} has skin factor {}", where, f.history.skin_factor));
}

}  // namespace

std::string CheckReport::text() const {
    std::string s = fmt::format("Checking {}\n", path);
    for (const std::string& f : facts) s += "  " + f + "\n";
    if (!problems.empty()) {
        s += fmt::format("Problems ({}):\n", problems.size());
        for (const std::string& p : problems) s += "  - " + p + "\n";
    }
    switch (status) {
        case CheckStatus::Ok:
            s += fmt::format("Result: OK ({})\n", plural(frames, "complete frame"));
            break;
        case CheckStatus::Damaged:
            s += "Result: DAMAGED\n";
            break;
        case CheckStatus::NotResults:
            s += "Result: NOT A KIESEL RESULTS FILE\n";
            break;
    }
    return s;
}

// The collision records (/collisions): ids of existing particles and walls (i < j for pairs),
// kind 0 or 1, finite values, 0 <= start <= end within the frames' times, forces and speeds >= 0
// where they are magnitudes, in (end time, kind, i, j) order.
std::size_t check_collisions(const ResultsReader& r, const std::vector<double>& times, Problems& problems) {
    std::vector<CollisionRecord> c;
    try {
        c = r.collisions();
    } catch (const std::exception& e) {
        problems.add("collisions", std::string("/collisions cannot be read: ") + e.what());
        return 0;
    }
    const std::size_t n = r.particle_count(), w = r.wall_count();
    const double last = times.empty() ? 0 : times.back();
    const double tol = 1e-6 * r.time_step();
    for (std::size_t k = 0; k < c.size(); ++k) {
        const CollisionRecord& x = c[k];
        const std::string where = fmt::format("/collisions: record {}", k);
        if (x.kind > 1) {
            problems.add("collision kind", fmt::format("{} has kind {} (0 or 1)", where, x.kind));
            continue;
        }
        if (x.i >= n || (x.kind == 0 && (x.j >= n || x.j <= x.i)) || (x.kind == 1 && x.j >= w))
            problems.add("collision ids",
                         fmt::format("{} names {} {} and {} {}, which the file does not hold (pairs i < j)", where,
                                     "particle", x.i, x.kind == 0 ? "particle" : "wall", x.j));
        const double values[] = {x.start_time,
                                 x.end_time,
                                 x.max_normal_force,
                                 x.max_force,
                                 x.impact_normal_velocity,
                                 x.impact_tangential_velocity,
                                 x.rebound_normal_velocity,
                                 x.rebound_tangential_velocity,
                                 x.dissipated_energy};
        bool finite = true;
        for (double v : values) finite = finite && std::isfinite(v);
        if (!finite) {
            problems.add("collision values", where + " holds a value that is not finite");
            continue;
        }
        if (!(x.start_time >= -tol && x.start_time <= x.end_time && x.end_time <= last + tol))
            problems.add("collision times", fmt::format("{}: start {:g} s, end {:g} s: not 0 <= start <= end <= {:g} s",
                                                        where, x.start_time, x.end_time, last));
        if (x.max_force < 0 || x.impact_tangential_velocity < 0 || x.rebound_tangential_velocity < 0)
            problems.add("collision values", where + " has a negative magnitude");
        if (k > 0) {
            const CollisionRecord& p = c[k - 1];
            if (!(std::tie(p.end_time, p.kind, p.i, p.j) < std::tie(x.end_time, x.kind, x.i, x.j)))
                problems.add("collision order", where + " is not after the record before in (end time, kind, i, j)");
        }
    }
    return c.size();
}

CheckReport check_results(const std::string& path, const ResultsReadOptions& options, std::size_t max_per_kind) {
    CheckReport report;
    report.path = path;
    Problems problems(std::max<std::size_t>(1, max_per_kind));
    auto finish = [&](CheckStatus status) {
        report.problems = problems.lines();
        report.status = status == CheckStatus::Ok && !problems.empty() ? CheckStatus::Damaged : status;
        return report;
    };
    auto not_results = [&](const std::string& why) {
        problems.add("not results", why);
        return finish(CheckStatus::NotResults);
    };

    std::error_code ec;
    if (!fs::exists(path, ec)) return not_results("no such file");
    if (fs::is_directory(path, ec)) return not_results("a directory, not a results file");
    const auto size = fs::file_size(path, ec);
    report.facts.push_back(ec ? "size        unknown" : fmt::format("size        {} B", size));

    std::vector<ListedDataset> rows;
    bool frames_group_ok = false;
    HistoryIndexColumns index;
    {
        ErrorSilencer quiet;
        if (H5Fis_hdf5(path.c_str()) <= 0) return not_results("not an HDF5 file");
        // A plain read-only open fails on a file whose writer never closed it (SWMR-write flag
        // still set); the SWMR-read open, as ResultsReader does it, reads such a file.
        Handle file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
        report.closed_cleanly = file.valid();
        if (!file.valid()) {
            Handle fapl = plist_handle(H5Pcreate(H5P_FILE_ACCESS));
            H5Pset_metadata_read_attempts(fapl.get(), std::max(1u, options.metadata_read_attempts));
            file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, fapl.get()));
        }
        if (!file.valid()) {
            const std::string why = last_error_message();
            problems.add("open", "an HDF5 signature but the file does not open" + (why.empty() ? "" : ": " + why));
            return finish(CheckStatus::Damaged);
        }
        const FormatCheck format = check_format(file.get());
        switch (format.verdict) {
            case FormatCheck::Verdict::Current:
                break;
            case FormatCheck::Verdict::NotCurrent:
                return not_results(format.field + ": " + format.why);
            case FormatCheck::Verdict::Unreadable:
                problems.add("root", "'" + format.field + "': " + format.why);
                return finish(CheckStatus::Damaged);
        }
        const auto writer = string_attribute(file.get(), "kiesel_version");
        const auto created = string_attribute(file.get(), "created");
        report.facts.push_back(fmt::format("format      {} version {}, written by kiesel {} ({})", kResultsFormat,
                                           kResultsFormatVersion, writer.value_or("?"), created.value_or("?")));
        report.facts.push_back(report.closed_cleanly
                                   ? std::string("writer      closed the file")
                                   : std::string("writer      did not close the file (a run killed or still going); "
                                                 "read in SWMR mode"));
        rows = frame_dataset_rows(file.get(), frames_group_ok);
        hsize_t time_rows = 0;
        for (const ListedDataset& d : rows)
            if (d.name == "time") time_rows = d.rows;
        index = read_history_index(file.get(), time_rows);
        const auto [nf, cf] = checksummed_datasets(file.get(), "frames");
        const auto [nh, ch] = checksummed_datasets(file.get(), "history");
        report.facts.push_back(cf + ch == 0
                                   ? std::string("checksums   none (a file of an older Kiesel: flipped bits in the "
                                                 "uncompressed values go unnoticed)")
                                   : fmt::format("checksums   Fletcher-32 on {} of {} datasets in /frames and /history "
                                                 "(every chunk read is verified)",
                                                 cf + ch, nf + nh));
    }

    std::optional<ResultsReader> reader;
    try {
        reader.emplace(path, options);
    } catch (const InputError& e) {
        problems.add("structure", std::string("the results reader rejects it: ") + e.what());
        return finish(CheckStatus::Damaged);
    }
    const ResultsReader& r = *reader;
    std::string optional_data;
    for (const std::string& name : optional_datasets(r.contents()))
        optional_data += (optional_data.empty() ? "; with " : ", ") + name;
    report.facts.push_back(fmt::format("contents    {}, {}, {}{}{}", plural(r.particle_count(), "particle"),
                                       plural(r.wall_count(), "wall"), plural(r.materials().size(), "material"),
                                       r.contents().bonds ? ", " + plural(r.bond_count(), "bond") : std::string(),
                                       optional_data));

    // Row counts: /frames/time's length is the number of complete frames; the others may hold
    // one more row (a frame a kill interrupted), never fewer.
    hsize_t time_rows = 0;
    for (const ListedDataset& d : rows)
        if (d.name == "time") time_rows = d.rows;
    std::size_t extra = 0;
    for (const ListedDataset& d : rows) {
        if (!d.readable) {
            problems.add("dataset", "/frames/" + d.name + ": cannot be read");
        } else if (d.rows < time_rows) {
            problems.add("dataset", fmt::format("/frames/{}: {} rows, fewer than the {} complete frames of "
                                                "/frames/time (frames lost)",
                                                d.name, d.rows, time_rows));
        } else if (d.rows > time_rows + 1) {
            problems.add("dataset", fmt::format("/frames/{}: {} rows, more than /frames/time's {} + 1", d.name, d.rows,
                                                time_rows));
        } else if (d.rows == time_rows + 1) {
            ++extra;
        }
    }
    if (!frames_group_ok) problems.add("dataset", "/frames: cannot list its datasets");
    report.facts.push_back(fmt::format(
        "datasets    {} in /frames, each with {} rows{}", rows.size(), time_rows,
        extra == 0 ? std::string() : fmt::format(" ({} with one more: a frame cut short by a kill, ignored)", extra)));

    check_static(r, problems);
    const double dt = r.time_step();
    if (!std::isfinite(dt) || !(dt > 0)) problems.add("time step", fmt::format("/scene/time_step: {} s", dt));

    report.frames = r.frame_count();
    std::vector<double> times;
    try {
        times = r.times();
    } catch (const std::exception& e) {
        problems.add("times", std::string("/frames/time cannot be read: ") + e.what());
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (!std::isfinite(times[k]))
            problems.add("time", fmt::format("/frames/time: frame {} has time {}", k, times[k]));
        else if (k > 0 && std::isfinite(times[k - 1]) && !(times[k] > times[k - 1]))
            problems.add("time order", fmt::format("/frames/time: frame {} (t = {:g} s) does not come after frame {} "
                                                   "(t = {:g} s)",
                                                   k, times[k], k - 1, times[k - 1]));
    }
    std::optional<std::uint64_t> previous_step;
    for (std::size_t k = 0; k < report.frames; ++k) {
        const std::string where =
            k < times.size() ? fmt::format("frame {} (t = {:g} s)", k, times[k]) : fmt::format("frame {}", k);
        Frame f;
        try {
            f = r.read_frame(k);
        } catch (const std::exception& e) {
            problems.add("frame read", where + ": cannot be read: " + e.what());
            continue;
        }
        if (previous_step && !(f.step > *previous_step))
            problems.add("step order", fmt::format("/frames/step: {} has step {}, not after the previous {}", where,
                                                   f.step, *previous_step));
        previous_step = f.step;
        check_frame(f, where, problems);
        check_frame_against_run(f, dt, where, problems);
    }
    if (index.read) check_history_index(index, report.frames, problems);
    if (r.contents().collisions)
        report.facts.push_back(fmt::format("collisions  {} records", check_collisions(r, times, problems)));
    if (times.empty())
        report.facts.push_back("frames      0 complete");
    else
        report.facts.push_back(
            fmt::format("frames      {} complete, t = {:g} .. {:g} s", report.frames, times.front(), times.back()));
    return finish(CheckStatus::Ok);
}

std::vector<std::string> static_data_problems(const ResultsReader& results, std::size_t max_per_kind) {
    Problems problems(std::max<std::size_t>(1, max_per_kind));
    check_static(results, problems);
    return problems.lines();
}

std::vector<std::string> frame_problems(const Frame& frame, const std::string& where, std::size_t max_per_kind) {
    Problems problems(std::max<std::size_t>(1, max_per_kind));
    check_frame(frame, where, problems);
    return problems.lines();
}

void require_valid_static_data(const ResultsReader& results) {
    Problems problems(1);
    check_static(results, problems);
    if (problems.empty()) return;
    const std::vector<std::string> lines = problems.lines();
    const std::size_t more = problems.count() - 1;
    // The lines start with the dataset: "/particles/material: particle 3 has ...".
    const std::string& first = lines.front();
    const std::size_t colon = first.find(": ");
    const std::string field = colon == std::string::npos ? std::string() : first.substr(0, colon);
    const std::string what = colon == std::string::npos ? first : first.substr(colon + 2);
    throw InputError(
        results.path(), 0, field,
        fmt::format("{}{}: the file is damaged (`kiesel file check {}` lists every problem)", what,
                    more == 0 ? std::string() : fmt::format(", and {} more problem{}", more, more == 1 ? "" : "s"),
                    results.path()));
}

}  // namespace kiesel::io
