#pragma once
// Private to kiesel_results (pulls in hdf5.h): the per-frame datasets of a
// results file, one row each. The writer creates, writes and closes them in
// the order of these tables; the reader opens and reads them, the checker
// checks their values, from the same rows. Adding a per-frame field is one
// row here plus its Frame (WallState, ContactHistory, BondState) member, and
// for optional data a ResultsContents flag. docs/results-format.md lists the
// same rows, with the units and meanings given here.
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "kiesel/core/frame.hpp"
#include "kiesel/io/results/hdf5_util.hpp"
#include "kiesel/io/results/results_contents.hpp"

namespace kiesel::io::detail {

// The type of each value: little-endian in the file, native in memory
// (file_type and mem_type list them in this order).
enum class Element { F64, U64, U32, U8 };

inline hid_t file_type(Element e) {
    const hid_t types[] = {H5T_IEEE_F64LE, H5T_STD_U64LE, H5T_STD_U32LE, H5T_STD_U8LE};
    return types[static_cast<int>(e)];
}
inline hid_t mem_type(Element e) {
    const hid_t types[] = {H5T_NATIVE_DOUBLE, H5T_NATIVE_UINT64, H5T_NATIVE_UINT32, H5T_NATIVE_UINT8};
    return types[static_cast<int>(e)];
}

// What one frame of a /frames dataset holds along its second axis.
enum class Rows {
    One,        // one value per frame: shape (F)
    Particles,  // one row per particle: (F, N), or (F, N, cols)
    Walls,      // one row per wall: (F, W), or (F, W, cols)
    Bonds,      // one row per solid bond: (F, B), or (F, B, cols); only in files with bonds
};

// The two kinds of contact whose history is kept.
enum class Contacts { Pair, Wall };
inline constexpr std::size_t kContactKinds = 2;
constexpr std::size_t index_of(Contacts c) { return static_cast<std::size_t>(c); }

// A /frames value that indexes the /history tables: for one kind of contact,
// the first row of the frame's contacts or their number.
struct HistoryIndex {
    enum class Of { First, Count };
    Contacts contacts;
    Of of;
};

// What results_check requires of every value of a dataset.
enum class Check {
    None,      // anything (time and step have checks of their own)
    Finite,    // every component finite
    Flag,      // 0 or 1
    Absolute,  // finite and not below 0 (an absolute temperature)
};

// Where a /frames dataset's values live in a Frame.
// Rows::One: double Frame::*, std::uint64_t Frame::*, and of Frame::history
// double ContactHistory::*, HistoryIndex. Rows::Particles: the Frame vectors;
// Rows::Bonds: the Frame vectors bond_force and bond_strain, and the BondState
// members (one per Frame::bond_state). Rows::Walls: the WallState members (one
// per Frame::walls).
using FrameMember =
    std::variant<double Frame::*, std::uint64_t Frame::*, std::vector<Vec3> Frame::*, std::vector<Quat> Frame::*,
                 std::vector<double> Frame::*, std::vector<std::uint8_t> Frame::*, Vec3 WallState::*, Quat WallState::*,
                 std::uint32_t WallState::*, double WallState::*, double ContactHistory::*, HistoryIndex,
                 Vec3 BondState::*, double BondState::*, std::uint8_t BondState::*>;

// One dataset /frames/<name>.
struct FrameDataset {
    const char* name;
    Element element;
    Rows rows;
    hsize_t cols;  // the third axis; 0: none
    FrameMember member;
    bool ResultsContents::*optional;  // only in files with this flag; nullptr: in every file
    Check check;
    const char* unit;     // for the docs ("" none, "-" dimensionless)
    const char* meaning;  // for the docs

    constexpr int rank() const { return rows == Rows::One ? 1 : cols == 0 ? 2 : 3; }
    // The rows of Frame::history, which the writer writes after the /history
    // tables they index.
    constexpr bool of_history() const {
        return std::holds_alternative<HistoryIndex>(member) || std::holds_alternative<double ContactHistory::*>(member);
    }
};

// Where a /history table's values live in a ContactHistory.
using HistoryMember = std::variant<std::vector<std::uint32_t> ContactHistory::*, std::vector<Vec3> ContactHistory::*,
                                   std::vector<double> ContactHistory::*>;

// One table /history/<name>: the rows of all frames' contacts of one kind, one
// after another (frame k's are those its /frames/history_* index gives).
struct HistoryDataset {
    const char* name;
    Element element;
    Contacts contacts;  // one row per contact of this kind
    hsize_t cols;       // the second axis; 0: none
    HistoryMember member;
    bool ResultsContents::*optional;  // only in files with this flag; nullptr: in every file
    const char* unit;
    const char* meaning;

    constexpr int rank() const { return cols == 0 ? 1 : 2; }
};

// The /frames datasets in the order the writer creates them. The first is
// /frames/time, which the writer grows last (docs: "its length = complete frames").
inline constexpr std::array kFrameDatasets = [] {
    using enum Element;
    using enum Rows;
    using enum Check;
    using Of = HistoryIndex::Of;
    constexpr bool ResultsContents::*always = nullptr;
    constexpr bool ResultsContents::*bonds = &ResultsContents::bonds;
    return std::array{
        FrameDataset{"time", F64, One, 0, &Frame::time, always, None, "s",
                     "simulated time (its length = complete frames)"},
        FrameDataset{"step", U64, One, 0, &Frame::step, always, None, "", "time-step counter"},
        FrameDataset{"contacts_pp", U64, One, 0, &Frame::contacts_pp, always, None, "", "particle-particle contacts"},
        FrameDataset{"contacts_pw", U64, One, 0, &Frame::contacts_pw, always, None, "", "particle-wall contacts"},
        FrameDataset{"position", F64, Particles, 3, &Frame::position, always, Finite, "m", "particle centre"},
        FrameDataset{"velocity", F64, Particles, 3, &Frame::velocity, always, Finite, "m/s",
                     "translational velocity: the leap-frog half-step velocity v(time − dt/2), exactly what the "
                     "integrator holds (the exact-restart state)"},
        FrameDataset{"angular_velocity", F64, Particles, 3, &Frame::angular_velocity, always, Finite, "rad/s",
                     "angular velocity, at time − dt/2 like `velocity`"},
        FrameDataset{"force", F64, Particles, 3, &Frame::force, always, Finite, "N", "total contact force"},
        FrameDataset{"torque", F64, Particles, 3, &Frame::torque, always, Finite, "N·m", "total contact torque"},
        FrameDataset{"orientation", F64, Particles, 4, &Frame::orientation, always, Finite, "-",
                     "unit quaternion (w, x, y, z)"},
        FrameDataset{"active", U8, Particles, 0, &Frame::active, always, Flag, "-",
                     "1 = in the simulation, 0 = left the domain (keeps its last state)"},
        FrameDataset{"temperature", F64, Particles, 0, &Frame::temperature, &ResultsContents::temperature, Absolute,
                     "K", "particle temperature, only in files of runs with a thermal model"},
        FrameDataset{"displacement", F64, Particles, 3, &Frame::displacement, &ResultsContents::displacement, Finite,
                     "m",
                     "sum of the particle's drifts since t = 0, the periodic wraps left out (unwrapped position = "
                     "the scene's position + this); only in files of runs with periodic faces"},
        FrameDataset{"wall_offset", F64, Walls, 3, &WallState::offset, always, Finite, "m",
                     "translation of the wall's reference point `rotation_center` since t = 0"},
        FrameDataset{"wall_velocity", F64, Walls, 3, &WallState::velocity, always, Finite, "m/s",
                     "velocity of the reference point (moved by `wall_offset`) from this time to the next step: "
                     "the motion program's (for a force-driven wall the leap-frog half-step velocity)"},
        FrameDataset{"wall_angular_velocity", F64, Walls, 3, &WallState::angular_velocity, always, Finite, "rad/s",
                     "angular velocity, like `wall_velocity`"},
        FrameDataset{"wall_force", F64, Walls, 3, &WallState::force, always, Finite, "N",
                     "total contact force on the wall in the step that led to this frame"},
        FrameDataset{"wall_torque", F64, Walls, 3, &WallState::torque, always, Finite, "N·m",
                     "contact torque about the reference point `rotation_center` + `wall_offset`"},
        FrameDataset{"wall_rotation", F64, Walls, 4, &WallState::rotation, always, Finite, "-",
                     "rotation since t = 0 about the reference point, quaternion (w, x, y, z)"},
        FrameDataset{"wall_motion_interval", U32, Walls, 0, &WallState::motion_interval, &ResultsContents::wall_motion,
                     None, "",
                     "index of the motion interval acting (time or force intervals; 0 for a servo or free wall), "
                     "2^32 − 1 when none acts; only in files of scenes with a motion program"},
        FrameDataset{"wall_motion_interval_start", F64, Walls, 0, &WallState::motion_interval_start,
                     &ResultsContents::wall_motion, Finite, "s",
                     "when that interval started (when the last one ended, while none acts)"},
        FrameDataset{"history_pair_first", U64, One, 0, HistoryIndex{Contacts::Pair, Of::First}, always, None, "",
                     "first row of this frame's contacts in `/history/pair_*`; 2^64 − 1 = frame saved without "
                     "history"},
        FrameDataset{"history_pair_count", U64, One, 0, HistoryIndex{Contacts::Pair, Of::Count}, always, None, "",
                     "number of those rows"},
        FrameDataset{"history_wall_first", U64, One, 0, HistoryIndex{Contacts::Wall, Of::First}, always, None, "",
                     "first row of this frame's contacts in `/history/wall_*`; 2^64 − 1 = frame saved without "
                     "history"},
        FrameDataset{"history_wall_count", U64, One, 0, HistoryIndex{Contacts::Wall, Of::Count}, always, None, "",
                     "number of those rows"},
        FrameDataset{"history_skin_factor", F64, One, 0, &ContactHistory::skin_factor, always, None, "-",
                     "the skin tuner's factor (skin / smallest contact radius) at that time"},
        // Per solid bond, in the order of /bonds: the force and strain of the last step, then every
        // field of BondState (what --resume restores bit for bit).
        FrameDataset{"bond_force", F64, Bonds, 3, &Frame::bond_force, bonds, Finite, "N",
                     "force of the bond on its particle i (j gets the opposite) in the step that led to this "
                     "frame; 0 once broken"},
        FrameDataset{"bond_strain", F64, Bonds, 0, &Frame::bond_strain, bonds, Finite, "-",
                     "(L − L0) / L0 in that step"},
        FrameDataset{"bond_tangential_displacement", F64, Bonds, 3, &BondState::tangential_displacement, bonds, Finite,
                     "m", "accumulated tangential motion ξ of i's bond end relative to j's"},
        FrameDataset{"bond_torsion_moment", F64, Bonds, 3, &BondState::torsion_moment, bonds, Finite, "N·m",
                     "torsion moment on i, along the axis"},
        FrameDataset{"bond_bending_moment", F64, Bonds, 3, &BondState::bending_moment, bonds, Finite, "N·m",
                     "bending moment on i, normal to the axis"},
        FrameDataset{"bond_axis", F64, Bonds, 3, &BondState::axis, bonds, Finite, "-",
                     "unit vector from j to i at the last evaluation"},
        FrameDataset{"bond_tangential_plastic", F64, Bonds, 3, &BondState::tangential_plastic, bonds, Finite, "m",
                     "plastic part of ξ (0 in models without tangential plasticity)"},
        FrameDataset{"bond_normal_plastic_strain", F64, Bonds, 0, &BondState::normal_plastic_strain, bonds, Finite, "-",
                     "plastic part of the strain (0 in elastic models)"},
        FrameDataset{"bond_model_state", F64, Bonds, 0, &BondState::model_state, bonds, Finite, "",
                     "the bond model's own scalar (docs/models.md; 0 where unused)"},
        FrameDataset{"bond_broken", U8, Bonds, 0, &BondState::broken, bonds, Flag, "-",
                     "1 once the bond has broken (it acts no more), else 0"},
    };
}();

// The /history tables in the order the writer creates them.
inline constexpr std::array kHistoryDatasets = [] {
    using enum Element;
    using enum Contacts;
    constexpr bool ResultsContents::*always = nullptr;
    return std::array{
        HistoryDataset{"pair_ids", U32, Pair, 2, &ContactHistory::pair_ids, always, "",
                       "particle ids i < j of each particle-particle contact"},
        HistoryDataset{"pair_tangential", F64, Pair, 3, &ContactHistory::pair_tangential, always, "m (N for `hertz`)",
                       "tangential state of that contact: the spring displacement ξ (the `hertz` model keeps the "
                       "tangential force)"},
        HistoryDataset{"wall_ids", U32, Wall, 2, &ContactHistory::wall_ids, always, "",
                       "particle id and global triangle id (triangles of `/walls/0`, then `/walls/1`, ...) of each "
                       "particle-wall contact"},
        HistoryDataset{"wall_tangential", F64, Wall, 3, &ContactHistory::wall_tangential, always, "m",
                       "tangential spring of that contact"},
        HistoryDataset{"pair_aux", F64, Pair, 0, &ContactHistory::pair_aux, &ResultsContents::pair_aux, "",
                       "model state of that contact beyond the spring (a scalar, or bit flags stored in a double), "
                       "only in files of runs whose particle-particle models keep one"},
        HistoryDataset{"wall_aux", F64, Wall, 0, &ContactHistory::wall_aux, &ResultsContents::wall_aux, "",
                       "the same for particle-wall contacts"},
        HistoryDataset{"pair_rolling", F64, Pair, 3, &ContactHistory::pair_rolling, &ResultsContents::pair_rolling,
                       "N·m",
                       "rolling spring moment M_k of that contact (on the first particle), only in files of runs "
                       "whose particle-particle or particle-wall models use `rolling_model: epsd`"},
        HistoryDataset{"wall_rolling", F64, Wall, 3, &ContactHistory::wall_rolling, &ResultsContents::wall_rolling,
                       "N·m", "the same for particle-wall contacts (on the particle)"},
    };
}();

// ---- What the rows say about the C++ types, checked at compile time ----

// How one value of type T is stored: its element type and its columns.
template <class T>
constexpr Element element_of() {
    if constexpr (std::is_same_v<T, std::uint64_t> || std::is_same_v<T, HistoryIndex>) {
        return Element::U64;
    } else if constexpr (std::is_same_v<T, std::uint32_t>) {
        return Element::U32;
    } else if constexpr (std::is_same_v<T, std::uint8_t>) {
        return Element::U8;
    } else {
        static_assert(std::is_same_v<T, double> || std::is_same_v<T, Vec3> || std::is_same_v<T, Quat>,
                      "a value type the results file does not store yet");
        return Element::F64;
    }
}
template <class T>
constexpr hsize_t cols_of() {
    return std::is_same_v<T, Vec3> ? 3 : std::is_same_v<T, Quat> ? 4 : 0;
}
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are stored as N x 3 doubles");
static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat arrays are stored as N x 4 doubles (w, x, y, z)");

// std::visit with one lambda per case.
template <class... F>
struct Overloaded : F... {
    using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;  // clang 14 does not deduce it for an aggregate

// The class and value type of a member pointer (no class for a HistoryIndex).
template <class M>
struct MemberOf {
    using Class = void;
    using Value = M;
};
template <class C, class T>
struct MemberOf<T C::*> {
    using Class = C;
    using Value = T;
};

template <class T>
inline constexpr bool kIsVector = false;
template <class T>
inline constexpr bool kIsVector<std::vector<T>> = true;

template <class T>
struct Unvector {
    using Type = T;
};
template <class T>
struct Unvector<std::vector<T>> {
    using Type = T;
};

// Values of the member's type per file row: 1, or for a vector of plain
// numbers that stores `cols` of them per row (ids: 2 per contact), cols.
template <class T>
constexpr hsize_t values_per_row(hsize_t cols) {
    return cols_of<T>() == 0 ? std::max<hsize_t>(cols, 1) : 1;
}

constexpr bool consistent(const FrameDataset& d) {
    return std::visit(
        [&](auto m) {
            using M = decltype(m);
            if constexpr (std::is_same_v<M, HistoryIndex>) {
                return d.element == Element::U64 && d.rows == Rows::One && d.cols == 0 && d.check == Check::None;
            } else {
                using C = typename MemberOf<M>::Class;
                using V = typename MemberOf<M>::Value;
                using T = typename Unvector<V>::Type;
                // A Frame vector is per particle, or per bond (bond_force, bond_strain).
                const bool rows_fit = std::is_same_v<C, WallState>   ? d.rows == Rows::Walls
                                      : std::is_same_v<C, BondState> ? d.rows == Rows::Bonds
                                      : kIsVector<V> ? d.rows == Rows::Particles || d.rows == Rows::Bonds
                                                     : d.rows == Rows::One;
                // The bond rows are exactly the rows of the bonds flag.
                const bool bond_rows_fit = (d.rows == Rows::Bonds) == (d.optional == &ResultsContents::bonds);
                const bool checkable = d.check == Check::None ||
                                       (d.check == Check::Finite && d.element == Element::F64) ||
                                       (d.check == Check::Flag && d.element == Element::U8) ||
                                       (d.check == Check::Absolute && d.element == Element::F64 && d.cols == 0);
                return d.element == element_of<T>() && d.cols == cols_of<T>() && rows_fit && bond_rows_fit &&
                       (d.rows != Rows::Walls || d.check == Check::None || d.check == Check::Finite) && checkable &&
                       (d.optional == nullptr || d.rows == Rows::Particles || d.rows == Rows::Bonds ||
                        (d.rows == Rows::Walls && d.optional == &ResultsContents::wall_motion));
            }
        },
        d.member);
}

constexpr bool consistent(const HistoryDataset& d) {
    return std::visit(
        [&](auto m) {
            using T = typename MemberOf<decltype(m)>::Value::value_type;
            return d.element == element_of<T>() && (cols_of<T>() == 0 || cols_of<T>() == d.cols);
        },
        d.member);
}

static_assert(std::string_view(kFrameDatasets.front().name) == "time" && kFrameDatasets.front().optional == nullptr,
              "the writer grows /frames/time last, the reader counts frames by it: it comes first");
static_assert(std::ranges::all_of(kFrameDatasets, [](const FrameDataset& d) { return consistent(d); }),
              "a /frames row whose element, rows, columns, check or optional flag do not fit its member "
              "(only per-particle, per-bond and the wall motion rows may be optional, the per-bond ones are those "
              "of the bonds flag)");
static_assert(std::ranges::all_of(kHistoryDatasets, [](const HistoryDataset& d) { return consistent(d); }),
              "a /history row whose element or columns do not fit its member's type");

// ---- Helpers over the tables ----

// Whether a file with `contents` holds dataset `d`.
template <class Dataset>
bool held(const Dataset& d, const ResultsContents& contents) {
    return d.optional == nullptr || contents.*d.optional;
}

// The optional datasets a file with `contents` holds, by name, /frames first;
// the bond data (/bonds and the /frames/bond_* rows) as the one name "bonds", the wall motion
// state (/frames/wall_motion_*) as "wall_motion".
inline std::vector<std::string> optional_datasets(const ResultsContents& contents) {
    std::vector<std::string> names;
    for (const FrameDataset& d : kFrameDatasets)
        if (d.optional && d.rows != Rows::Bonds && d.rows != Rows::Walls && held(d, contents))
            names.emplace_back(d.name);
    if (contents.bonds) names.emplace_back("bonds");
    if (contents.wall_motion) names.emplace_back("wall_motion");
    for (const HistoryDataset& d : kHistoryDatasets)
        if (d.optional && held(d, contents)) names.emplace_back(d.name);
    return names;
}

// The /frames dataset that holds one index value of the contact history.
inline const FrameDataset& history_index_dataset(Contacts contacts, HistoryIndex::Of of) {
    for (const FrameDataset& d : kFrameDatasets)
        if (const auto* i = std::get_if<HistoryIndex>(&d.member); i && i->contacts == contacts && i->of == of) return d;
    throw std::logic_error("results_schema: no /frames row for this history index");
}

// The contacts of one kind in `h`.
inline std::size_t contact_count(const ContactHistory& h, Contacts c) {
    return c == Contacts::Pair ? h.pair_count() : h.wall_count();
}

// The length of the Frame array that a per-particle or per-bond dataset maps
// to (Frame::bond_state for the BondState rows; 0 for other rows).
inline std::size_t array_size(const FrameDataset& d, const Frame& f) {
    return std::visit(
        [&](auto m) -> std::size_t {
            using M = MemberOf<decltype(m)>;
            if constexpr (std::is_same_v<typename M::Class, Frame> && kIsVector<typename M::Value>)
                return (f.*m).size();
            else if constexpr (std::is_same_v<typename M::Class, BondState>)
                return f.bond_state.size();
            else
                return 0;
        },
        d.member);
}

// The length of the ContactHistory array that a /history table maps to, and
// the length it must have for the contacts of `h`.
inline std::size_t array_size(const HistoryDataset& d, const ContactHistory& h) {
    return std::visit([&](auto m) { return (h.*m).size(); }, d.member);
}
inline std::size_t expected_size(const HistoryDataset& d, const ContactHistory& h) {
    return std::visit(
        [&](auto m) {
            using T = typename MemberOf<decltype(m)>::Value::value_type;
            return contact_count(h, d.contacts) * values_per_row<T>(d.cols);
        },
        d.member);
}

// One frame's rows in the /history tables: [first, first + count) of each
// table of one kind of contact.
struct HistoryRange {
    std::uint64_t first = 0;
    std::uint64_t count = 0;
};
using HistoryRanges = std::array<HistoryRange, kContactKinds>;

// The value a HistoryIndex names.
inline std::uint64_t& value_of(HistoryRanges& r, HistoryIndex i) {
    HistoryRange& range = r[index_of(i.contacts)];
    return i.of == HistoryIndex::Of::First ? range.first : range.count;
}

// ---- An open dataset of a file ----

// An open /frames dataset (writer and reader): its row and the extents that
// row has in this file.
struct FrameSeries {
    const FrameDataset* dataset = nullptr;
    Handle dset;
    hsize_t rows = 0;    // N, W or B; 0 for Rows::One
    hsize_t frames = 0;  // extent along the frame axis, as the reader last read it

    bool open() const { return dset.valid(); }
    std::string field() const { return std::string("/frames/") + dataset->name; }
    // Values in one frame (0 when there are no particles, walls or bonds).
    hsize_t values_per_frame() const {
        const int rank = dataset->rank();
        return (rank > 1 ? rows : 1) * (rank > 2 ? dataset->cols : 1);
    }
    // Selects frame k in `file_space`, a dataspace of this dataset.
    herr_t select_frame(hid_t file_space, hsize_t k) const {
        const hsize_t start[3] = {k, 0, 0};
        const hsize_t count[3] = {1, rows, dataset->cols};
        return H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    }
};

// An open /history table (writer and reader).
struct HistoryTable {
    const HistoryDataset* dataset = nullptr;
    Handle dset;
    const char* dataset_group = "history";  // /collisions' tables (collision_schema.hpp) are tables too

    bool open() const { return dset.valid(); }
    std::string field() const { return std::string("/") + dataset_group + "/" + dataset->name; }
};

// The extent of a /frames dataset's second axis in a file of n particles, w walls and b bonds.
inline hsize_t rows_in_file(Rows rows, hsize_t n, hsize_t w, hsize_t b) {
    switch (rows) {
        case Rows::Particles:
            return n;
        case Rows::Walls:
            return w;
        case Rows::Bonds:
            return b;
        case Rows::One:
            break;
    }
    return 0;
}

// The static bond table /bonds (docs/results-format.md), in files with bonds.
inline constexpr const char* kBondsGroup = "bonds";

}  // namespace kiesel::io::detail
