#include "kiesel/io/results/results_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <system_error>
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

std::string plural(std::size_t n, const char* word) { return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s"); }

// Whether one value meets `check` (results_schema.hpp allows each check
// only for the element types it fits).
bool passes(Check, const Vec3& v) { return finite(v); }
bool passes(Check, const Quat& q) { return finite(q); }
bool passes(Check check, double x) { return std::isfinite(x) && (check != Check::Absolute || x >= 0); }
bool passes(Check check, std::uint8_t x) { return check != Check::Flag || x <= 1; }

// The values of one per-particle dataset of a frame: how many fail its check,
// reported as one problem of the dataset's kind.
template <class T>
void check_particles(const FrameDataset& d, const std::vector<T>& values, const std::string& where,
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
                                fmt::format("{}: {} {} flag{} neither 0 nor 1 (first: particle {}, value {})", where,
                                            bad, d.name, s, first, value));
        if (d.check == Check::Absolute)
            return problems.add(d.name, fmt::format("{}: {} {}{} not finite or below 0 {} (first: particle {}, {} {})",
                                                    where, bad, d.name, s, d.unit, first, value, d.unit));
    }
    problems.add(fmt::format("non-finite {}", d.name),
                 fmt::format("{}: {} non-finite {} value{} (first: particle {})", where, bad, d.name, s, first));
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
        if (d.rows == Rows::Particles && d.check != Check::None)
            std::visit(
                [&](auto m) {
                    using M = MemberOf<decltype(m)>;
                    if constexpr (std::is_same_v<typename M::Class, Frame> && kIsVector<typename M::Value>)
                        check_particles(d, f.*m, where, problems);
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
    report.facts.push_back(fmt::format("contents    {}, {}, {}{}", plural(r.particle_count(), "particle"),
                                       plural(r.wall_count(), "wall"), plural(r.materials().size(), "material"),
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
    }
    if (times.empty())
        report.facts.push_back("frames      0 complete");
    else
        report.facts.push_back(
            fmt::format("frames      {} complete, t = {:g} .. {:g} s", report.frames, times.front(), times.back()));
    return finish(CheckStatus::Ok);
}

}  // namespace kiesel::io
