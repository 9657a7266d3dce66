#include "kiesel/io/results/results_reader.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>
#include <variant>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/collision_schema.hpp"
#include "kiesel/io/results/hdf5_util.hpp"
#include "kiesel/io/results/results_format.hpp"
#include "kiesel/io/results/results_schema.hpp"

namespace kiesel::io {

using namespace detail;

namespace {

// Reading helpers that name the offending object in the InputError.
class Hdf5Reader {
public:
    explicit Hdf5Reader(std::string path) : path_(std::move(path)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& why) const {
        throw InputError(path_, 0, field, why);
    }
    [[noreturn]] void fail_hdf5(const std::string& field, const std::string& what) const {
        std::string why = last_error_message();
        // HDF5's "data error detected by Fletcher32 checksum": say what it means.
        if (why.find("Fletcher32") != std::string::npos)
            why =
                "checksum mismatch: its stored bytes changed after they were written (a damaged file; `kiesel "
                "file check` lists the damage)";
        fail(field, what + (why.empty() ? "" : ": " + why));
    }

    // Fails with `missing` when there is no such link, and with HDF5's reason when the group that
    // should hold it cannot be read (damaged metadata): "missing" would mislead there.
    void require_link(hid_t loc, const std::string& name, const std::string& field, const char* missing) const {
        const htri_t exists = H5Lexists(loc, name.c_str(), H5P_DEFAULT);
        if (exists < 0) fail_hdf5(field, "cannot read the containing group (damaged file?)");
        if (exists == 0) fail(field, missing);
    }

    Handle group(hid_t loc, const std::string& name, const std::string& field) const {
        require_link(loc, name, field, "missing group");
        const hid_t id = H5Gopen2(loc, name.c_str(), H5P_DEFAULT);
        if (id < 0) fail_hdf5(field, "cannot open group");
        return group_handle(id);
    }

    Handle dataset(hid_t loc, const std::string& name, const std::string& field) const {
        require_link(loc, name, field, "missing dataset");
        const hid_t id = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
        if (id < 0) fail_hdf5(field, "cannot open dataset");
        return dataset_handle(id);
    }

    Handle attribute(hid_t loc, const char* name, const std::string& field) const {
        const htri_t exists = H5Aexists(loc, name);
        if (exists < 0) fail_hdf5(field, "cannot read the attributes (damaged file?)");
        if (exists == 0) fail(field, "missing attribute");
        const hid_t id = H5Aopen(loc, name, H5P_DEFAULT);
        if (id < 0) fail_hdf5(field, "cannot open attribute");
        return attribute_handle(id);
    }

    // Elements in the attribute (1 for a scalar).
    static hssize_t attribute_elements(hid_t attr) {
        Handle space = space_handle(H5Aget_space(attr));
        return H5Sget_simple_extent_npoints(space.get());
    }

    template <class T>
    void attr_numbers(hid_t loc, const char* name, const std::string& field, hid_t mem_type, T* out, hssize_t n) const {
        Handle a = attribute(loc, name, field);
        if (attribute_elements(a.get()) != n) fail(field, "expected " + std::to_string(n) + " value(s)");
        if (H5Aread(a.get(), mem_type, out) < 0) fail_hdf5(field, "cannot read attribute");
    }
    double attr_double(hid_t loc, const char* name, const std::string& field) const {
        double v = 0;
        attr_numbers(loc, name, field, H5T_NATIVE_DOUBLE, &v, 1);
        return v;
    }
    std::int64_t attr_int64(hid_t loc, const char* name, const std::string& field) const {
        std::int64_t v = 0;
        attr_numbers(loc, name, field, H5T_NATIVE_INT64, &v, 1);
        return v;
    }
    std::uint64_t attr_uint64(hid_t loc, const char* name, const std::string& field) const {
        std::uint64_t v = 0;
        attr_numbers(loc, name, field, H5T_NATIVE_UINT64, &v, 1);
        return v;
    }
    Vec3 attr_vec3(hid_t loc, const char* name, const std::string& field) const {
        Vec3 v;
        attr_numbers(loc, name, field, H5T_NATIVE_DOUBLE, &v.x, 3);
        return v;
    }

    std::string attr_string(hid_t loc, const char* name, const std::string& field) const {
        Handle a = attribute(loc, name, field);
        Handle type = type_handle(H5Aget_type(a.get()));
        Handle space = space_handle(H5Aget_space(a.get()));
        if (!type.valid() || !space.valid()) fail_hdf5(field, "cannot read attribute");
        if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(field, "expected a single string");
        return read_strings(type.get(), space.get(), field,
                            [&](hid_t mem, void* buf) { return H5Aread(a.get(), mem, buf); })
            .front();
    }

    // All strings of a 1-D (or scalar) string dataset.
    std::vector<std::string> dataset_strings(hid_t loc, const std::string& name, const std::string& field) const {
        Handle d = dataset(loc, name, field);
        Handle type = type_handle(H5Dget_type(d.get()));
        Handle space = space_handle(H5Dget_space(d.get()));
        if (!type.valid() || !space.valid()) fail_hdf5(field, "cannot read dataset");
        if (H5Sget_simple_extent_ndims(space.get()) > 1) fail(field, "expected rank 0 or 1");
        return read_strings(type.get(), space.get(), field, [&](hid_t mem, void* buf) {
            return H5Dread(d.get(), mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
        });
    }

    // Numeric dataset converted to T; checks the rank and, where `cols` > 0,
    // the second extent. Returns the first extent through `rows`.
    template <class T>
    std::vector<T> dataset_numbers(hid_t loc, const std::string& name, const std::string& field, hid_t mem_type,
                                   int rank, hsize_t cols, hsize_t& rows) const {
        Handle d = dataset(loc, name, field);
        Handle space = space_handle(H5Dget_space(d.get()));
        hsize_t dims[2] = {0, 0};
        if (H5Sget_simple_extent_ndims(space.get()) != rank) fail(field, "expected rank " + std::to_string(rank));
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        if (rank == 2 && dims[1] != cols) fail(field, "expected " + std::to_string(cols) + " columns");
        rows = dims[0];
        std::vector<T> out(rows * (rank == 2 ? cols : 1));
        if (!out.empty() && H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
            fail_hdf5(field, "cannot read dataset");
        return out;
    }

    const std::string& path() const { return path_; }

private:
    // Fixed-length strings only: the type is checked before anything is read,
    // so a variable-length string (format 1, h5py's str) is never read
    // (results_format.hpp says why).
    template <class Read>
    std::vector<std::string> read_strings(hid_t file_type, hid_t space, const std::string& field, Read read) const {
        const hssize_t n = H5Sget_simple_extent_npoints(space);
        if (const std::string problem = string_type_problem(file_type, n); !problem.empty())
            fail(field, "expected fixed-length strings, found " + problem);
        std::vector<std::string> out;
        if (!read_fixed_strings(file_type, n, read, out)) fail_hdf5(field, "cannot read strings");
        return out;
    }

    std::string path_;
};

// Calls f(i) for the index of every row of `table`, first the rows of the
// datasets every file holds, then those of optional data: the order in which
// the reader opens (and refreshes) them, so the first problem of a damaged
// file found is that of a dataset every file has.
template <class Table, class F>
void required_then_optional(const Table& table, F f) {
    for (std::size_t i = 0; i < table.size(); ++i)
        if (!table[i].optional) f(i);
    for (std::size_t i = 0; i < table.size(); ++i)
        if (table[i].optional) f(i);
}

}  // namespace

struct ResultsReader::Impl {
    Hdf5Reader h5;
    Handle file;
    bool swmr = false;
    std::string kiesel_version, created;
    std::string scene_text, source_file, source_file_absolute, pp_model, pw_model;
    std::vector<LibraryText> libraries;
    double time_step = 0, end_time = 0, save_interval = 0;
    Vec3 gravity;
    std::uint64_t seed = 0;
    std::size_t n_particles = 0, n_walls = 0;
    std::vector<double> radius, contact_radius;
    std::vector<double> insert_time;  // empty when the file has none
    std::vector<int> material;
    std::vector<Material> materials;
    std::vector<WallSpec> walls;
    std::vector<BondSpec> bonds;
    std::string bond_model;
    std::size_t frame_count = 0;
    // One per row of kFrameDatasets (kHistoryDatasets); optional data
    // (results_contents.hpp) is open only where contents says so.
    std::array<FrameSeries, kFrameDatasets.size()> series;
    std::array<HistoryTable, kHistoryDatasets.size()> tables;
    // /collisions (contents.collisions): collision_schema.hpp's tables.
    std::array<HistoryTable, kCollisionDatasets.size()> collision_tables;
    std::array<HistoryTable, kOpenDatasets.size()> open_tables;
    ResultsContents contents;

    explicit Impl(const std::string& path) : h5(path) {}

    const FrameSeries& time() const { return series.front(); }

    void open(const std::string& path, const ResultsReadOptions& options) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) h5.fail("", "no such file");
        if (std::filesystem::is_directory(path, ec)) h5.fail("", "is a directory, not a results file");
        if (H5Fis_hdf5(path.c_str()) <= 0) h5.fail("", "not an HDF5 file");
        // SWMR read follows a live (or killed) writer; files from other tools
        // in older formats refuse it, so fall back to a plain read-only open.
        // A SWMR reader re-reads metadata whose checksum fails, in case it
        // raced the writer, sleeping 1, 2, 4, ... ns in between. HDF5's default
        // of 100 attempts would stall for ages on damaged metadata; 24 (our
        // default) give a live writer about 16 ms to finish a write.
        Handle fapl = plist_handle(H5Pcreate(H5P_FILE_ACCESS));
        H5Pset_metadata_read_attempts(fapl.get(), std::max(1u, options.metadata_read_attempts));
        hid_t fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, fapl.get());
        swmr = fid >= 0;
        if (fid < 0) fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        if (fid < 0) h5.fail_hdf5("", "cannot open HDF5 file");
        file = file_handle(fid);
    }

    void read_root() {
        const hid_t root = file.get();
        const FormatCheck format = check_format(root);
        if (format.verdict != FormatCheck::Verdict::Current) h5.fail(format.field, format.why);
        kiesel_version = h5.attr_string(root, "kiesel_version", "kiesel_version");
        created = h5.attr_string(root, "created", "created");
    }

    void read_scene() {
        Handle g = h5.group(file.get(), "scene", "/scene");
        const hid_t s = g.get();
        source_file = h5.attr_string(s, "source_file", "/scene/source_file");
        // Optional: files written before it existed hold only the path as typed.
        const htri_t has_absolute = H5Aexists(s, "source_file_absolute");
        if (has_absolute < 0) h5.fail_hdf5("/scene/source_file_absolute", "cannot read the attributes (damaged file?)");
        if (has_absolute > 0)
            source_file_absolute = h5.attr_string(s, "source_file_absolute", "/scene/source_file_absolute");
        time_step = h5.attr_double(s, "time_step", "/scene/time_step");
        end_time = h5.attr_double(s, "end_time", "/scene/end_time");
        save_interval = h5.attr_double(s, "save_interval", "/scene/save_interval");
        gravity = h5.attr_vec3(s, "gravity", "/scene/gravity");
        seed = h5.attr_uint64(s, "seed", "/scene/seed");
        pp_model = h5.attr_string(s, "pp_model", "/scene/pp_model");
        pw_model = h5.attr_string(s, "pw_model", "/scene/pw_model");
        const std::int64_t np = h5.attr_int64(s, "n_particles", "/scene/n_particles");
        const std::int64_t nw = h5.attr_int64(s, "n_walls", "/scene/n_walls");
        if (np < 0 || nw < 0) h5.fail("/scene", "negative particle or wall count");
        n_particles = static_cast<std::size_t>(np);
        n_walls = static_cast<std::size_t>(nw);
        const auto text = h5.dataset_strings(s, "text", "/scene/text");
        scene_text = text.empty() ? std::string() : text.front();
        // Optional: only files of scenes that read library files have them.
        if (link_exists(s, "library_names")) {
            const auto names = h5.dataset_strings(s, "library_names", "/scene/library_names");
            const auto texts = h5.dataset_strings(s, "library_texts", "/scene/library_texts");
            if (names.size() != texts.size()) h5.fail("/scene/library_texts", "not as long as /scene/library_names");
            for (std::size_t k = 0; k < names.size(); ++k) libraries.push_back({names[k], "", texts[k]});
        }
    }

    void read_materials() {
        Handle g = h5.group(file.get(), "materials", "/materials");
        const hid_t m = g.get();
        const auto names = h5.dataset_strings(m, "name", "/materials/name");
        hsize_t n[3];
        const auto density =
            h5.dataset_numbers<double>(m, "density", "/materials/density", H5T_NATIVE_DOUBLE, 1, 0, n[0]);
        const auto youngs =
            h5.dataset_numbers<double>(m, "youngs_modulus", "/materials/youngs_modulus", H5T_NATIVE_DOUBLE, 1, 0, n[1]);
        const auto poisson =
            h5.dataset_numbers<double>(m, "poisson_ratio", "/materials/poisson_ratio", H5T_NATIVE_DOUBLE, 1, 0, n[2]);
        if (n[0] != names.size() || n[1] != names.size() || n[2] != names.size())
            h5.fail("/materials", "datasets differ in length");
        for (std::size_t i = 0; i < names.size(); ++i) {
            Material mat;
            mat.name = names[i];
            mat.density = density[i];
            mat.youngs_modulus = youngs[i];
            mat.poisson_ratio = poisson[i];
            materials.push_back(std::move(mat));
        }
    }

    void read_particles() {
        Handle g = h5.group(file.get(), "particles", "/particles");
        const hid_t p = g.get();
        hsize_t n[3];
        radius = h5.dataset_numbers<double>(p, "radius", "/particles/radius", H5T_NATIVE_DOUBLE, 1, 0, n[0]);
        contact_radius =
            h5.dataset_numbers<double>(p, "contact_radius", "/particles/contact_radius", H5T_NATIVE_DOUBLE, 1, 0, n[1]);
        material = h5.dataset_numbers<int>(p, "material", "/particles/material", H5T_NATIVE_INT, 1, 0, n[2]);
        for (int i = 0; i < 3; ++i)
            if (n[i] != n_particles) h5.fail("/particles", "length differs from /scene n_particles");
        if (link_exists(p, "insert_time")) {  // optional: files of scenes with inflows
            hsize_t m = 0;
            insert_time =
                h5.dataset_numbers<double>(p, "insert_time", "/particles/insert_time", H5T_NATIVE_DOUBLE, 1, 0, m);
            if (m != n_particles) h5.fail("/particles/insert_time", "length differs from /scene n_particles");
        }
    }

    void read_walls() {
        Handle g = h5.group(file.get(), "walls", "/walls");
        for (std::size_t k = 0; k < n_walls; ++k) {
            const std::string name = std::to_string(k);
            const std::string field = "/walls/" + name;
            Handle wg = h5.group(g.get(), name, field);
            WallSpec w;
            w.name = h5.attr_string(wg.get(), "name", field + "/name");
            w.material = static_cast<int>(h5.attr_int64(wg.get(), "material", field + "/material"));
            w.rotation_center = h5.attr_vec3(wg.get(), "rotation_center", field + "/rotation_center");
            hsize_t nv = 0, nt = 0;
            const auto v =
                h5.dataset_numbers<double>(wg.get(), "vertices", field + "/vertices", H5T_NATIVE_DOUBLE, 2, 3, nv);
            const auto t = h5.dataset_numbers<std::uint32_t>(wg.get(), "triangles", field + "/triangles",
                                                             H5T_NATIVE_UINT32, 2, 3, nt);
            for (hsize_t i = 0; i < nv; ++i) w.mesh.vertices.push_back({v[3 * i], v[3 * i + 1], v[3 * i + 2]});
            for (hsize_t i = 0; i < nt; ++i) {
                const std::array<std::uint32_t, 3> tri{t[3 * i], t[3 * i + 1], t[3 * i + 2]};
                for (std::uint32_t idx : tri)
                    if (idx >= nv) h5.fail(field + "/triangles", "vertex index out of range");
                w.mesh.triangles.push_back(tri);
            }
            walls.push_back(std::move(w));
        }
    }

    // The bond table, where the file has one (files of scenes without bonds, and files written
    // before bonds were stored, have none: then no bonds and contents.bonds false). Ids and
    // indices are taken as they are: results_check says whether they are in range.
    void read_bonds() {
        contents.bonds = optional_link(file.get(), kBondsGroup, "/bonds");
        if (!contents.bonds) return;
        Handle g = h5.group(file.get(), kBondsGroup, "/bonds");
        const hid_t b = g.get();
        bond_model = h5.attr_string(b, "sb_model", "/bonds/sb_model");
        hsize_t n[4];
        const auto ids = h5.dataset_numbers<std::uint32_t>(b, "ids", "/bonds/ids", H5T_NATIVE_UINT32, 2, 2, n[0]);
        const auto diameter =
            h5.dataset_numbers<double>(b, "diameter", "/bonds/diameter", H5T_NATIVE_DOUBLE, 1, 0, n[1]);
        const auto initial_length =
            h5.dataset_numbers<double>(b, "initial_length", "/bonds/initial_length", H5T_NATIVE_DOUBLE, 1, 0, n[2]);
        const auto material = h5.dataset_numbers<int>(b, "material", "/bonds/material", H5T_NATIVE_INT, 1, 0, n[3]);
        for (int i = 1; i < 4; ++i)
            if (n[i] != n[0]) h5.fail("/bonds", "its datasets differ in length");
        // An id past INT_MAX (a damaged file) stays out of range as INT_MAX.
        const auto id = [](std::uint32_t v) {
            return static_cast<int>(std::min<std::uint32_t>(v, std::numeric_limits<int>::max()));
        };
        bonds.resize(n[0]);
        for (std::size_t k = 0; k < bonds.size(); ++k)
            bonds[k] = BondSpec{id(ids[2 * k]), id(ids[2 * k + 1]), diameter[k], initial_length[k], material[k]};
    }

    void open_series(hid_t frames_group, FrameSeries& s, const FrameDataset& d) {
        s.dataset = &d;
        s.rows = rows_in_file(d.rows, n_particles, n_walls, bonds.size());
        s.dset = h5.dataset(frames_group, d.name, s.field());
        update_extent(s);
    }

    // Reads the current frame count of `s` and checks the other extents.
    void update_extent(FrameSeries& s) {
        Handle space = space_handle(H5Dget_space(s.dset.get()));
        hsize_t dims[3] = {0, 0, 0};
        const int rank = s.dataset->rank();
        if (H5Sget_simple_extent_ndims(space.get()) != rank)
            h5.fail(s.field(), "expected rank " + std::to_string(rank));
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        if ((rank > 1 && dims[1] != s.rows) || (rank > 2 && dims[2] != s.dataset->cols))
            h5.fail(s.field(), "shape does not match the scene's particle, wall or bond count");
        s.frames = dims[0];
    }

    // Opens every dataset the file holds and sets `contents` by the optional ones it has.
    void open_frames() {
        Handle g = h5.group(file.get(), "frames", "/frames");
        required_then_optional(kFrameDatasets, [&](std::size_t i) {
            const FrameDataset& d = kFrameDatasets[i];
            // The bond rows are there exactly when /bonds is (read_bonds): a missing one is an error.
            if (d.optional && d.rows != Rows::Bonds)
                contents.*d.optional = optional_link(g.get(), d.name, std::string("/frames/") + d.name);
            if (held(d, contents)) open_series(g.get(), series[i], d);
        });
        Handle hg = h5.group(file.get(), "history", "/history");
        required_then_optional(kHistoryDatasets, [&](std::size_t i) {
            const HistoryDataset& d = kHistoryDatasets[i];
            HistoryTable& t = tables[i];
            t.dataset = &d;
            if (d.optional) contents.*d.optional = optional_link(hg.get(), d.name, t.field());
            if (held(d, contents)) t.dset = h5.dataset(hg.get(), d.name, t.field());
        });
        open_collisions();
        count_frames();
    }

    void open_collisions() {
        contents.collisions = optional_link(file.get(), kCollisionsGroup, "/collisions");
        if (!contents.collisions) return;
        Handle g = h5.group(file.get(), kCollisionsGroup, "/collisions");
        auto open = [&](auto& tables, const auto& datasets) {
            for (std::size_t i = 0; i < datasets.size(); ++i) {
                HistoryTable& t = tables[i];
                t.dataset = &datasets[i];
                t.dataset_group = kCollisionsGroup;
                t.dset = h5.dataset(g.get(), t.dataset->name, t.field());
            }
        };
        open(collision_tables, kCollisionDatasets);
        open(open_tables, kOpenDatasets);
    }

    // One value of a per-frame /collisions index.
    std::uint64_t collision_index(std::size_t which, std::size_t k) const {
        std::uint64_t v = 0;
        read_table(open_tables[which], k, 1, &v);
        return v;
    }

    // Records in the file after its first `frames` frames (0 for none).
    std::uint64_t records_after(std::size_t frames) const {
        if (!contents.collisions || frames == 0) return 0;
        const std::uint64_t n = collision_index(kFrameRecords, frames - 1);
        if (n > table_rows(collision_tables[kCollisionIds]))
            h5.fail("/collisions/frame_records", "counts more records than /collisions holds");
        return n;
    }

    // Record rows [begin, end).
    std::vector<CollisionRecord> read_collisions(std::uint64_t begin, std::uint64_t end) const {
        std::vector<CollisionRecord> out;
        if (!contents.collisions || end <= begin) return out;
        const std::uint64_t n = end - begin;
        std::vector<std::uint32_t> ids(2 * n);
        std::vector<std::uint8_t> kind(n);
        std::vector<double> values(n);
        read_table(collision_tables[kCollisionIds], begin, n, ids.data());
        read_table(collision_tables[kCollisionKind], begin, n, kind.data());
        out.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            out[k].i = ids[2 * k];
            out[k].j = ids[2 * k + 1];
            out[k].kind = kind[k];
        }
        for (std::size_t c = 0; c < kCollisionValues.size(); ++c) {
            read_table(collision_tables[kCollisionFirstValue + c], begin, n, values.data());
            for (std::size_t k = 0; k < n; ++k) out[k].*kCollisionValues[c] = values[k];
        }
        return out;
    }

    // Frame k's open contacts.
    std::vector<OpenCollision> read_open_collisions(std::size_t k) const {
        std::vector<OpenCollision> out;
        if (!contents.collisions) return out;
        const std::uint64_t first = collision_index(kFrameOpenFirst, k), count = collision_index(kFrameOpenCount, k);
        const std::uint64_t rows = table_rows(open_tables[0]);
        if (first > rows || count > rows - first)
            h5.fail("/collisions/frame_open_count", "the open contacts' index points outside /collisions/open_*");
        std::vector<std::uint32_t> ids(2 * count);
        std::vector<std::uint8_t> kind(count);
        std::vector<std::uint64_t> steps(2 * count);
        std::vector<double> values(kOpenValues * count);
        read_table(open_tables[0], first, count, ids.data());
        read_table(open_tables[1], first, count, kind.data());
        read_table(open_tables[2], first, count, steps.data());
        read_table(open_tables[3], first, count, values.data());
        out.resize(count);
        for (std::size_t c = 0; c < count; ++c) {
            out[c].i = ids[2 * c];
            out[c].j = ids[2 * c + 1];
            out[c].kind = kind[c];
            out[c].first_step = steps[2 * c];
            out[c].last_step = steps[2 * c + 1];
            set_open_values(out[c], &values[kOpenValues * c]);
        }
        return out;
    }

    // Whether an optional dataset is there; a group that cannot be read is an
    // error, not "absent" (which would silently drop the data).
    bool optional_link(hid_t loc, const char* name, const std::string& field) const {
        const htri_t exists = H5Lexists(loc, name, H5P_DEFAULT);
        if (exists < 0) h5.fail_hdf5(field, "cannot read the containing group (damaged file?)");
        return exists > 0;
    }

    // The writer grows /frames/time last; the minimum also guards against a
    // file whose datasets were cut short some other way.
    void count_frames() {
        hsize_t count = time().frames;
        for (const FrameSeries& s : series)
            if (s.open()) count = std::min(count, s.frames);
        frame_count = static_cast<std::size_t>(count);
    }

    void refresh() {
        required_then_optional(kFrameDatasets, [&](std::size_t i) {
            FrameSeries& s = series[i];
            if (!s.open()) return;
            if (swmr && H5Drefresh(s.dset.get()) < 0) h5.fail_hdf5(s.field(), "cannot refresh");
            update_extent(s);
        });
        if (swmr)
            for (const HistoryTable& t : tables)
                if (t.open()) H5Drefresh(t.dset.get());
        if (swmr) {
            for (const HistoryTable& t : collision_tables)
                if (t.open()) H5Drefresh(t.dset.get());
            for (const HistoryTable& t : open_tables)
                if (t.open()) H5Drefresh(t.dset.get());
        }
        count_frames();
    }

    void read_row(const FrameSeries& s, hsize_t k, void* out) const {
        const hsize_t elements = s.values_per_frame();
        if (elements == 0) return;
        Handle file_space = space_handle(H5Dget_space(s.dset.get()));
        Handle mem_space = space_handle(H5Screate_simple(1, &elements, nullptr));
        if (s.select_frame(file_space.get(), k) < 0 || H5Dread(s.dset.get(), mem_type(s.dataset->element),
                                                               mem_space.get(), file_space.get(), H5P_DEFAULT, out) < 0)
            h5.fail_hdf5(s.field(), "cannot read frame " + std::to_string(k));
    }

    // Reads frame k of `s` into `frame` (the /history index into `ranges`).
    void read_values(const FrameSeries& s, hsize_t k, Frame& frame, HistoryRanges& ranges) const {
        std::visit(Overloaded{[&](HistoryIndex i) { read_row(s, k, &value_of(ranges, i)); },
                              [&](auto m) {
                                  using C = typename MemberOf<decltype(m)>::Class;
                                  using V = typename MemberOf<decltype(m)>::Value;
                                  if constexpr (std::is_same_v<C, WallState>) {
                                      std::vector<V> rows(n_walls);
                                      read_row(s, k, rows.data());
                                      for (std::size_t i = 0; i < n_walls; ++i) frame.walls[i].*m = rows[i];
                                  } else if constexpr (std::is_same_v<C, BondState>) {
                                      std::vector<V> rows(frame.bond_state.size());
                                      read_row(s, k, rows.data());
                                      for (std::size_t i = 0; i < rows.size(); ++i) frame.bond_state[i].*m = rows[i];
                                  } else if constexpr (std::is_same_v<C, ContactHistory>) {
                                      read_row(s, k, &(frame.history.*m));
                                  } else if constexpr (kIsVector<V>) {
                                      (frame.*m).resize(s.rows);  // particles, or bonds
                                      read_row(s, k, (frame.*m).data());
                                  } else {
                                      read_row(s, k, &(frame.*m));
                                  }
                              }},
                   s.dataset->member);
    }

    // Every dataset, or (`only` given) the per-frame scalars and those named in it; the history only when
    // every dataset is read or `only` names "history".
    Frame read_frame(std::size_t index, const std::vector<std::string>* only = nullptr) const {
        const hsize_t k = index;
        Frame f;
        f.walls.resize(n_walls);
        f.bond_state.resize(bonds.size());  // none without bonds
        HistoryRanges ranges;
        const auto wanted = [only](const FrameSeries& s) {
            if (only == nullptr || s.dataset->rows == Rows::One) return true;  // the scalars cost nothing
            const std::string_view name = s.dataset->name;
            for (const std::string& n : *only)
                if (n == name) return true;
            return false;
        };
        for (const FrameSeries& s : series)
            if (s.open() && wanted(s)) read_values(s, k, f, ranges);
        if (only == nullptr || std::find(only->begin(), only->end(), "history") != only->end()) {
            read_history(ranges, f.history);
            if (f.history.valid) f.history.open_collisions = read_open_collisions(index);
        }
        return f;
    }

    // Rows of a history table, 0 when it has not the expected shape (then
    // read_table names the problem).
    static std::uint64_t table_rows(const HistoryTable& t) {
        Handle space = space_handle(H5Dget_space(t.dset.get()));
        hsize_t dims[2] = {0, 0};
        if (H5Sget_simple_extent_ndims(space.get()) != t.dataset->rank()) return 0;
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        return static_cast<std::uint64_t>(dims[0]);
    }

    // Rows [first, first + count) of a history table, with bounds checked
    // against the table so a damaged index cannot read out of range.
    void read_table(const HistoryTable& t, hsize_t first, hsize_t count, void* out) const {
        if (count == 0) return;
        const hsize_t cols = t.dataset->cols;
        const int rank = t.dataset->rank();
        Handle space = space_handle(H5Dget_space(t.dset.get()));
        hsize_t dims[2] = {0, 0};
        if (H5Sget_simple_extent_ndims(space.get()) != rank)
            h5.fail(t.field(), "expected rank " + std::to_string(rank));
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        if ((rank == 2 && dims[1] != cols) || first > dims[0] || count > dims[0] - first)
            h5.fail(t.field(), "the contact history index points outside the table");
        const hsize_t start[2] = {first, 0}, block[2] = {count, cols};
        const hsize_t elements = count * std::max<hsize_t>(cols, 1);
        Handle mem_space = space_handle(H5Screate_simple(1, &elements, nullptr));
        if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, block, nullptr) < 0 ||
            H5Dread(t.dset.get(), mem_type(t.dataset->element), mem_space.get(), space.get(), H5P_DEFAULT, out) < 0)
            h5.fail_hdf5(t.field(), "cannot read the contact history");
    }

    // The frame's contacts, at `ranges` of the /history tables.
    void read_history(const HistoryRanges& ranges, ContactHistory& h) const {
        const HistoryRange &pairs = ranges[index_of(Contacts::Pair)], &walls = ranges[index_of(Contacts::Wall)];
        if (pairs.first == UINT64_MAX || walls.first == UINT64_MAX) return;  // saved without history
        // Check the index against the tables before allocating: a damaged
        // count must give an error, not an enormous allocation.
        auto inside = [](std::uint64_t first, std::uint64_t count, std::uint64_t rows) {
            return first <= rows && count <= rows - first;
        };
        std::array<bool, kContactKinds> ok = {true, true};
        for (const HistoryTable& t : tables) {
            const std::size_t c = index_of(t.dataset->contacts);
            if (t.open()) ok[c] = ok[c] && inside(ranges[c].first, ranges[c].count, table_rows(t));
        }
        for (Contacts c : {Contacts::Pair, Contacts::Wall})
            if (!ok[index_of(c)])
                h5.fail(std::string("/frames/") + history_index_dataset(c, HistoryIndex::Of::Count).name,
                        "the contact history index points outside /history");
        for (const HistoryTable& t : tables) {
            if (!t.open()) continue;
            const HistoryRange& r = ranges[index_of(t.dataset->contacts)];
            std::visit(
                [&](auto m) {
                    using T = typename MemberOf<decltype(m)>::Value::value_type;
                    (h.*m).resize(r.count * values_per_row<T>(t.dataset->cols));
                    read_table(t, r.first, r.count, (h.*m).data());
                },
                t.dataset->member);
        }
        h.valid = true;
    }
};

ResultsReader::ResultsReader(const std::string& path) : ResultsReader(path, ResultsReadOptions{}) {}

ResultsReader::ResultsReader(const std::string& path, const ResultsReadOptions& options)
    : impl_(std::make_unique<Impl>(path)) {
    ErrorSilencer quiet;
    impl_->open(path, options);
    impl_->read_root();
    impl_->read_scene();
    impl_->read_materials();
    impl_->read_particles();
    impl_->read_walls();
    impl_->read_bonds();
    impl_->open_frames();
}

ResultsReader::ResultsReader(ResultsReader&&) noexcept = default;
ResultsReader& ResultsReader::operator=(ResultsReader&&) noexcept = default;
ResultsReader::~ResultsReader() = default;

void ResultsReader::refresh() {
    ErrorSilencer quiet;
    impl_->refresh();
}

std::size_t ResultsReader::frame_count() const { return impl_->frame_count; }

std::vector<double> ResultsReader::times() const {
    ErrorSilencer quiet;
    std::vector<double> t(impl_->frame_count);
    if (t.empty()) return t;
    const hsize_t count = t.size();
    const hsize_t start = 0;
    Handle file_space = space_handle(H5Dget_space(impl_->time().dset.get()));
    Handle mem_space = space_handle(H5Screate_simple(1, &count, nullptr));
    if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr) < 0 ||
        H5Dread(impl_->time().dset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, t.data()) <
            0)
        impl_->h5.fail_hdf5("/frames/time", "cannot read");
    return t;
}

Frame ResultsReader::read_frame(std::size_t k) const {
    if (k >= impl_->frame_count)
        throw std::out_of_range(impl_->h5.path() + ": frame " + std::to_string(k) + " out of range (the file has " +
                                std::to_string(impl_->frame_count) + " frames)");
    ErrorSilencer quiet;
    return impl_->read_frame(k);
}

Frame ResultsReader::read_frame(std::size_t k, const std::vector<std::string>& datasets) const {
    if (k >= impl_->frame_count)
        throw std::out_of_range(impl_->h5.path() + ": frame " + std::to_string(k) + " out of range (the file has " +
                                std::to_string(impl_->frame_count) + " frames)");
    ErrorSilencer quiet;
    return impl_->read_frame(k, &datasets);
}

const std::string& ResultsReader::path() const { return impl_->h5.path(); }

std::uint64_t ResultsReader::file_size_bytes() const {
    std::error_code ec;
    const auto size = std::filesystem::file_size(impl_->h5.path(), ec);
    return ec ? 0 : static_cast<std::uint64_t>(size);
}

const std::string& ResultsReader::kiesel_version() const { return impl_->kiesel_version; }
const std::string& ResultsReader::created() const { return impl_->created; }
const std::string& ResultsReader::scene_text() const { return impl_->scene_text; }
const std::vector<LibraryText>& ResultsReader::libraries() const { return impl_->libraries; }
const std::string& ResultsReader::source_file() const { return impl_->source_file; }
const std::string& ResultsReader::source_file_absolute() const { return impl_->source_file_absolute; }
double ResultsReader::time_step() const { return impl_->time_step; }
double ResultsReader::end_time() const { return impl_->end_time; }
double ResultsReader::save_interval() const { return impl_->save_interval; }
Vec3 ResultsReader::gravity() const { return impl_->gravity; }
std::uint64_t ResultsReader::seed() const { return impl_->seed; }
const std::string& ResultsReader::pp_model() const { return impl_->pp_model; }
const std::string& ResultsReader::pw_model() const { return impl_->pw_model; }
std::size_t ResultsReader::particle_count() const { return impl_->n_particles; }
std::size_t ResultsReader::wall_count() const { return impl_->n_walls; }
const std::vector<double>& ResultsReader::radius() const { return impl_->radius; }
const std::vector<double>& ResultsReader::contact_radius() const { return impl_->contact_radius; }
const std::vector<double>& ResultsReader::insert_time() const { return impl_->insert_time; }
const std::vector<int>& ResultsReader::material() const { return impl_->material; }
const std::vector<Material>& ResultsReader::materials() const { return impl_->materials; }
const std::vector<WallSpec>& ResultsReader::walls() const { return impl_->walls; }
std::size_t ResultsReader::bond_count() const { return impl_->bonds.size(); }
const std::vector<BondSpec>& ResultsReader::bonds() const { return impl_->bonds; }
const std::string& ResultsReader::bond_model() const { return impl_->bond_model; }
const ResultsContents& ResultsReader::contents() const { return impl_->contents; }

std::vector<CollisionRecord> ResultsReader::collisions() const { return collisions_between(0, impl_->frame_count); }
std::vector<CollisionRecord> ResultsReader::collisions_between(std::size_t after_frames, std::size_t frames) const {
    ErrorSilencer quiet;
    frames = std::min(frames, impl_->frame_count);
    if (after_frames >= frames) return {};
    const std::uint64_t begin = impl_->records_after(after_frames), end = impl_->records_after(frames);
    if (begin > end) impl_->h5.fail("/collisions/frame_records", "decreases from one frame to the next");
    return impl_->read_collisions(begin, end);
}

}  // namespace kiesel::io
