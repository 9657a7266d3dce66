#include "kiesel/io/results/results_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/hdf5_util.hpp"
#include "kiesel/io/results/results_format.hpp"

// The build does not (yet) pass the project version down; keep in step with
// project(VERSION) in the top-level CMakeLists.txt until it does.
#ifndef KIESEL_VERSION_STRING
#define KIESEL_VERSION_STRING "0.1.0"
#endif

namespace kiesel::io {

using namespace detail;

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are written as N x 3 doubles");
static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat arrays are written as N x 4 doubles (w, x, y, z)");
static_assert(sizeof(std::array<std::uint32_t, 3>) == 3 * sizeof(std::uint32_t), "triangles are T x 3 uint32");

namespace {

// Chunks of at most 1 MiB keep a frame's chunk inside HDF5's default chunk
// cache; one frame per chunk means each compressed chunk is written exactly
// once, so the file never rewrites (and reallocates) filtered data in place.
constexpr hsize_t kChunkBytes = 1 << 20;
// Per-frame scalars (time, step, contacts) are tiny: many frames per chunk,
// uncompressed so that rewriting the growing chunk keeps its size.
constexpr hsize_t kScalarChunk = 1024;
// Paged file-space allocation: no metadata object smaller than a page
// straddles a page boundary. Linux checks for a fatal signal between the pages
// of a write(), so SIGKILL can tear a multi-page write but not a write within
// one page. Before this, the SIGKILL test once left a dataset's object header
// torn across a page boundary: its checksum failed and the dataset was lost.
// (Extensible-array data blocks of the chunk index outgrow a page after ~1000
// frames; a kill inside exactly that write remains a small residual risk.)
constexpr hsize_t kFilePage = 4096;
// Level 1: DEM doubles compress little beyond what shuffle gains; speed wins.
constexpr unsigned kDeflateLevel = 1;

std::string utc_now_iso8601() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

// One extensible dataset along the frame axis: shape (F), (F, rows) or
// (F, rows, cols).
struct Series {
    Handle dset;
    std::string name;
    int rank = 1;
    hsize_t rows = 0;
    hsize_t cols = 0;
    hid_t mem_type = H5I_INVALID_HID;
};

class Hdf5Writer {
public:
    explicit Hdf5Writer(std::string path) : path_(std::move(path)) {}

    void check(herr_t status, const std::string& what) const {
        if (status < 0) fail(what);
    }
    hid_t check_id(hid_t id, const std::string& what) const {
        if (id < 0) fail(what);
        return id;
    }
    [[noreturn]] void fail(const std::string& what) const {
        const std::string why = last_error_message();
        throw std::runtime_error(path_ + ": " + what + (why.empty() ? "" : ": " + why));
    }

    Handle create_group(hid_t loc, const std::string& name) const {
        return group_handle(check_id(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                     "cannot create group " + name));
    }

    void attr_raw(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, hsize_t n, const void* value) const {
        Handle space = space_handle(n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
        Handle attr = attribute_handle(check_id(H5Acreate2(loc, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                                                std::string("cannot create attribute ") + name));
        check(H5Awrite(attr.get(), mem_type, value), std::string("cannot write attribute ") + name);
    }
    // Strings are fixed-length (results_format.hpp: no global heap); the
    // reader refuses more than kMaxStringBytes, so the writer never writes it.
    void require_string_size(std::size_t bytes, const std::string& what) const {
        if (bytes > kMaxStringBytes)
            throw InputError(path_, 0, what,
                             std::to_string(bytes) + " bytes of text, more than a results file holds (" +
                                 std::to_string(kMaxStringBytes >> 20) + " MiB)");
    }
    void attr(hid_t loc, const char* name, const std::string& value) const {
        require_string_size(value.size(), name);
        Handle type = fixed_string_type(value.size());
        attr_raw(loc, name, type.get(), type.get(), 0, value.c_str());  // "" writes its nul: size 1
    }
    void attr(hid_t loc, const char* name, double value) const {
        attr_raw(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, &value);
    }
    void attr(hid_t loc, const char* name, std::int64_t value) const {
        attr_raw(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, 0, &value);
    }
    void attr(hid_t loc, const char* name, std::uint64_t value) const {
        attr_raw(loc, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, 0, &value);
    }
    void attr(hid_t loc, const char* name, const Vec3& value) const {
        attr_raw(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, &value);
    }

    // Static (write-once) array of shape `dims`; chunked and compressed when
    // non-empty (an empty dataset cannot be chunked with fixed zero extent).
    void array(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, std::vector<hsize_t> dims,
               const void* data) const {
        Handle space = space_handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
        Handle dcpl = plist_handle(H5Pcreate(H5P_DATASET_CREATE));
        hsize_t total = 1;
        for (hsize_t d : dims) total *= d;
        if (total > 0) {
            std::vector<hsize_t> chunk = dims;
            hsize_t row_bytes = H5Tget_size(mem_type);
            for (std::size_t i = 1; i < dims.size(); ++i) row_bytes *= dims[i];
            chunk[0] = std::clamp<hsize_t>(kChunkBytes / row_bytes, 1, dims[0]);
            check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), "chunking");
            compress(dcpl.get());
        }
        Handle dset =
            dataset_handle(check_id(H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                    std::string("cannot create dataset ") + name));
        if (total > 0)
            check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                  std::string("cannot write dataset ") + name);
    }

    // 1-D dataset of strings, each padded with nuls to the longest.
    void strings(hid_t loc, const char* name, const std::vector<std::string>& values) const {
        std::size_t size = 1;
        for (const auto& v : values) size = std::max(size, v.size());
        require_string_size(size * values.size(), name);
        std::vector<char> buf(size * values.size(), '\0');
        for (std::size_t i = 0; i < values.size(); ++i)
            std::memcpy(buf.data() + i * size, values[i].data(), values[i].size());
        Handle type = fixed_string_type(size);
        const hsize_t n = values.size();
        Handle space = space_handle(H5Screate_simple(1, &n, nullptr));
        Handle dset = dataset_handle(
            check_id(H5Dcreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     std::string("cannot create dataset ") + name));
        if (n > 0)
            check(H5Dwrite(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()),
                  std::string("cannot write dataset ") + name);
    }

    // Scalar dataset holding one string (the scene text).
    void text(hid_t loc, const char* name, const std::string& value) const {
        require_string_size(value.size(), name);
        Handle type = fixed_string_type(value.size());
        Handle space = space_handle(H5Screate(H5S_SCALAR));
        Handle dset = dataset_handle(
            check_id(H5Dcreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                     std::string("cannot create dataset ") + name));
        check(H5Dwrite(dset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()),
              std::string("cannot write dataset ") + name);
    }

    // Extensible series with zero frames. A zero-sized particle or wall axis
    // is made unlimited too: a chunk needs extent >= 1 on every axis.
    Series series(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, int rank, hsize_t rows, hsize_t cols,
                  bool compressed) const {
        Series s;
        s.name = name;
        s.rank = rank;
        s.rows = rows;
        s.cols = cols;
        s.mem_type = mem_type;
        const hsize_t dims[3] = {0, rows, cols};
        // A zero-sized particle (wall) axis is declared unlimited: a chunk
        // needs extent >= 1 on every axis. Otherwise only the frame axis is:
        // HDF5 then indexes chunks with an extensible array, compact and
        // SWMR-safe (two unlimited axes give a v2 B-tree, which under SWMR
        // grew the file by ~55 KB per frame for 5 particles).
        const hsize_t maxdims[3] = {H5S_UNLIMITED, rows == 0 ? H5S_UNLIMITED : rows, cols};
        hsize_t chunk[3] = {kScalarChunk, 1, cols};
        if (rank > 1) {
            const hsize_t row_bytes = H5Tget_size(mem_type) * (rank == 3 ? cols : 1);
            chunk[0] = 1;
            chunk[1] = std::clamp<hsize_t>(kChunkBytes / row_bytes, 1, std::max<hsize_t>(rows, 1));
        }
        Handle space = space_handle(H5Screate_simple(rank, dims, maxdims));
        Handle dcpl = plist_handle(H5Pcreate(H5P_DATASET_CREATE));
        check(H5Pset_chunk(dcpl.get(), rank, chunk), "chunking");
        if (compressed) compress(dcpl.get());
        s.dset =
            dataset_handle(check_id(H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                    std::string("cannot create dataset /frames/") + name));
        return s;
    }

    // Grows `s` to `frame + 1` frames and writes row `frame` from `data`.
    void append(Series& s, hsize_t frame, const void* data) const {
        const hsize_t extent[3] = {frame + 1, s.rows, s.cols};
        check(H5Dset_extent(s.dset.get(), extent), "cannot extend /frames/" + s.name);
        const hsize_t start[3] = {frame, 0, 0};
        const hsize_t count[3] = {1, s.rows, s.cols};
        hsize_t elements = 1;
        for (int i = 1; i < s.rank; ++i) elements *= count[i];
        if (elements == 0) return;
        Handle file_space = space_handle(H5Dget_space(s.dset.get()));
        check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), "selection");
        Handle mem_space = space_handle(H5Screate_simple(1, &elements, nullptr));
        check(H5Dwrite(s.dset.get(), s.mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
              "cannot write /frames/" + s.name);
    }

    // Table growing by rows (contact history of all frames, concatenated):
    // shape (R, cols), or (R) for cols == 0, chunked by about `frame_rows`
    // (the rows one frame is expected to add), at least 256 rows and at most
    // a quarter of kChunkBytes. Reading one frame's rows decompresses whole
    // chunks: a chunk far larger than a frame's rows (e.g. 256 KiB for the
    // four contacts of a small scene) would be decompressed for every read.
    Series rows_table(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, hsize_t cols,
                      hsize_t frame_rows) const {
        Series s;
        s.name = name;
        s.rank = cols == 0 ? 1 : 2;
        s.rows = cols;  // `rows` holds the column count for a table
        s.mem_type = mem_type;
        const hsize_t dims[2] = {0, cols}, maxdims[2] = {H5S_UNLIMITED, cols};
        const hsize_t max_rows =
            std::max<hsize_t>(1, kChunkBytes / (H5Tget_size(mem_type) * std::max<hsize_t>(cols, 1)) / 4);
        const hsize_t chunk[2] = {std::min(max_rows, std::bit_ceil(std::max<hsize_t>(frame_rows, 256))), cols};
        Handle space = space_handle(H5Screate_simple(s.rank, dims, maxdims));
        Handle dcpl = plist_handle(H5Pcreate(H5P_DATASET_CREATE));
        check(H5Pset_chunk(dcpl.get(), s.rank, chunk), "chunking");
        compress(dcpl.get());
        s.dset =
            dataset_handle(check_id(H5Dcreate2(loc, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                    std::string("cannot create dataset /history/") + name));
        return s;
    }

    // Appends `count` rows at row `first` of a table.
    void append_rows(Series& s, hsize_t first, hsize_t count, const void* data) const {
        if (count == 0) return;
        const hsize_t extent[2] = {first + count, s.rows};
        check(H5Dset_extent(s.dset.get(), extent), "cannot extend /history/" + s.name);
        const hsize_t start[2] = {first, 0}, block[2] = {count, s.rows};
        Handle file_space = space_handle(H5Dget_space(s.dset.get()));
        check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, block, nullptr), "selection");
        const hsize_t elements = count * std::max<hsize_t>(s.rows, 1);
        Handle mem_space = space_handle(H5Screate_simple(1, &elements, nullptr));
        check(H5Dwrite(s.dset.get(), s.mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
              "cannot write /history/" + s.name);
    }

    const std::string& path() const { return path_; }

private:
    void compress(hid_t dcpl) const {
        // Shuffle groups the bytes of equal significance: doubles then deflate far better.
        check(H5Pset_shuffle(dcpl), "shuffle filter");
        check(H5Pset_deflate(dcpl, kDeflateLevel), "deflate filter");
    }

    std::string path_;
};

std::vector<std::string> material_names(const Scene& scene) {
    std::vector<std::string> names;
    for (const auto& m : scene.materials) names.push_back(m.name);
    return names;
}

template <class Get>
std::vector<double> material_column(const Scene& scene, Get get) {
    std::vector<double> out;
    for (const auto& m : scene.materials) out.push_back(get(m));
    return out;
}

}  // namespace

struct ResultsWriter::Impl {
    Hdf5Writer h5;
    Handle file;
    std::size_t n_particles = 0;
    std::size_t n_walls = 0;
    std::size_t frames = 0;
    ResultsContents contents;
    Series time, step, contacts_pp, contacts_pw;
    Series position, velocity, angular_velocity, force, torque, orientation, active;
    Series temperature;  // only with contents.temperature
    Series wall_offset, wall_velocity, wall_angular_velocity, wall_force, wall_torque, wall_rotation;
    // Contact history for restarts: per frame the first row and row count in
    // the /history tables, which hold all frames' contacts one after another.
    Series history_pair_first, history_pair_count, history_wall_first, history_wall_count, history_skin_factor;
    Series pair_ids, pair_tangential, wall_ids, wall_tangential;
    Series pair_aux, wall_aux;  // only with contents.pair_aux, contents.wall_aux
    std::uint64_t pair_rows = 0, wall_rows = 0;

    explicit Impl(const std::string& path) : h5(path) {}

    void write_root() {
        const hid_t root = file.get();
        h5.attr(root, "format", std::string(kResultsFormat));
        h5.attr(root, "format_version", kResultsFormatVersion);
        h5.attr(root, "kiesel_version", std::string(KIESEL_VERSION_STRING));
        h5.attr(root, "created", utc_now_iso8601());
    }

    void write_scene(const Scene& scene) {
        Handle g = h5.create_group(file.get(), "scene");
        h5.attr(g.get(), "source_file", scene.source_file);
        h5.attr(g.get(), "time_step", double{scene.time_step});
        h5.attr(g.get(), "end_time", double{scene.end_time});
        h5.attr(g.get(), "save_interval", double{scene.save_interval});
        h5.attr(g.get(), "gravity", scene.gravity);
        h5.attr(g.get(), "seed", std::uint64_t{scene.seed});
        h5.attr(g.get(), "pp_model", model_names(scene.particle_particle));
        h5.attr(g.get(), "pw_model", model_names(scene.particle_wall));
        h5.attr(g.get(), "n_particles", static_cast<std::int64_t>(scene.particles.size()));
        h5.attr(g.get(), "n_walls", static_cast<std::int64_t>(scene.walls.size()));
        h5.require_string_size(scene.source_text.size(), "/scene/text");  // names the dataset in the error
        h5.text(g.get(), "text", scene.source_text);
    }

    void write_materials(const Scene& scene) {
        Handle g = h5.create_group(file.get(), "materials");
        const std::vector<hsize_t> dims{scene.materials.size()};
        h5.strings(g.get(), "name", material_names(scene));
        const auto density = material_column(scene, [](const Material& m) { return m.density; });
        const auto youngs = material_column(scene, [](const Material& m) { return m.youngs_modulus; });
        const auto poisson = material_column(scene, [](const Material& m) { return m.poisson_ratio; });
        h5.array(g.get(), "density", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, density.data());
        h5.array(g.get(), "youngs_modulus", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, youngs.data());
        h5.array(g.get(), "poisson_ratio", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, poisson.data());
    }

    void write_particles(const Scene& scene) {
        Handle g = h5.create_group(file.get(), "particles");
        std::vector<double> radius, contact_radius;
        std::vector<std::int32_t> material;
        for (const auto& p : scene.particles) {
            radius.push_back(p.radius);
            contact_radius.push_back(p.contact_radius);
            material.push_back(p.material);
        }
        const std::vector<hsize_t> dims{scene.particles.size()};
        h5.array(g.get(), "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, radius.data());
        h5.array(g.get(), "contact_radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, contact_radius.data());
        h5.array(g.get(), "material", H5T_STD_I32LE, H5T_NATIVE_INT32, dims, material.data());
    }

    void write_walls(const Scene& scene) {
        Handle g = h5.create_group(file.get(), "walls");
        for (std::size_t k = 0; k < scene.walls.size(); ++k) {
            const WallSpec& w = scene.walls[k];
            Handle wg = h5.create_group(g.get(), std::to_string(k));
            h5.attr(wg.get(), "name", w.name);
            h5.attr(wg.get(), "material", static_cast<std::int64_t>(w.material));
            h5.attr(wg.get(), "rotation_center", w.rotation_center);
            h5.array(wg.get(), "vertices", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {w.mesh.vertices.size(), 3},
                     w.mesh.vertices.data());
            h5.array(wg.get(), "triangles", H5T_STD_U32LE, H5T_NATIVE_UINT32, {w.mesh.triangles.size(), 3},
                     w.mesh.triangles.data());
        }
    }

    void create_frames() {
        Handle g = h5.create_group(file.get(), "frames");
        const hid_t f = g.get();
        const hsize_t n = n_particles, w = n_walls;
        time = h5.series(f, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, 0, 0, false);
        step = h5.series(f, "step", H5T_STD_U64LE, H5T_NATIVE_UINT64, 1, 0, 0, false);
        contacts_pp = h5.series(f, "contacts_pp", H5T_STD_U64LE, H5T_NATIVE_UINT64, 1, 0, 0, false);
        contacts_pw = h5.series(f, "contacts_pw", H5T_STD_U64LE, H5T_NATIVE_UINT64, 1, 0, 0, false);
        auto vec = [&](const char* name, hsize_t rows, hsize_t cols) {
            return h5.series(f, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, rows, cols, true);
        };
        position = vec("position", n, 3);
        velocity = vec("velocity", n, 3);
        angular_velocity = vec("angular_velocity", n, 3);
        force = vec("force", n, 3);
        torque = vec("torque", n, 3);
        orientation = vec("orientation", n, 4);
        active = h5.series(f, "active", H5T_STD_U8LE, H5T_NATIVE_UINT8, 2, n, 0, true);
        if (contents.temperature)
            temperature = h5.series(f, "temperature", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 2, n, 0, true);
        wall_offset = vec("wall_offset", w, 3);
        wall_velocity = vec("wall_velocity", w, 3);
        wall_angular_velocity = vec("wall_angular_velocity", w, 3);
        wall_force = vec("wall_force", w, 3);
        wall_torque = vec("wall_torque", w, 3);
        wall_rotation = vec("wall_rotation", w, 4);
        auto counter = [&](const char* name) {
            return h5.series(f, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, 1, 0, 0, false);
        };
        history_pair_first = counter("history_pair_first");
        history_pair_count = counter("history_pair_count");
        history_wall_first = counter("history_wall_first");
        history_wall_count = counter("history_wall_count");
        history_skin_factor = h5.series(f, "history_skin_factor", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, 0, 0, false);
        Handle hg = h5.create_group(file.get(), "history");
        // Contacts per frame: about 6 per particle in a dense packing (half its
        // 12 neighbours), up to 3 walls (a corner).
        const hsize_t pair_rows_hint = 6 * n, wall_rows_hint = 3 * n;
        pair_ids = h5.rows_table(hg.get(), "pair_ids", H5T_STD_U32LE, H5T_NATIVE_UINT32, 2, pair_rows_hint);
        pair_tangential =
            h5.rows_table(hg.get(), "pair_tangential", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, pair_rows_hint);
        wall_ids = h5.rows_table(hg.get(), "wall_ids", H5T_STD_U32LE, H5T_NATIVE_UINT32, 2, wall_rows_hint);
        wall_tangential =
            h5.rows_table(hg.get(), "wall_tangential", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, wall_rows_hint);
        if (contents.pair_aux)
            pair_aux = h5.rows_table(hg.get(), "pair_aux", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, pair_rows_hint);
        if (contents.wall_aux)
            wall_aux = h5.rows_table(hg.get(), "wall_aux", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, wall_rows_hint);
    }

    void write_history(hsize_t k, const ContactHistory& h) {
        const std::uint64_t np = h.valid ? h.pair_count() : 0, nw = h.valid ? h.wall_count() : 0;
        h5.append_rows(pair_ids, pair_rows, np, h.pair_ids.data());
        h5.append_rows(pair_tangential, pair_rows, np, h.pair_tangential.data());
        h5.append_rows(wall_ids, wall_rows, nw, h.wall_ids.data());
        h5.append_rows(wall_tangential, wall_rows, nw, h.wall_tangential.data());
        if (contents.pair_aux) h5.append_rows(pair_aux, pair_rows, np, h.pair_aux.data());
        if (contents.wall_aux) h5.append_rows(wall_aux, wall_rows, nw, h.wall_aux.data());
        // A frame without history is marked by first = UINT64_MAX.
        const std::uint64_t pf = h.valid ? pair_rows : UINT64_MAX, wf = h.valid ? wall_rows : UINT64_MAX;
        h5.append(history_pair_first, k, &pf);
        h5.append(history_pair_count, k, &np);
        h5.append(history_wall_first, k, &wf);
        h5.append(history_wall_count, k, &nw);
        h5.append(history_skin_factor, k, &h.skin_factor);
        pair_rows += np;
        wall_rows += nw;
    }

    void require_open() const {
        if (!file.valid()) throw std::runtime_error(h5.path() + ": results file already closed");
    }

    void flush() const { h5.check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), "cannot flush"); }

    void check_sizes(const Frame& frame) const {
        auto need = [&](std::size_t got, std::size_t want, const char* field) {
            if (got != want)
                throw std::invalid_argument(h5.path() + ": frame field '" + field + "' has " + std::to_string(got) +
                                            " entries, the scene has " + std::to_string(want));
        };
        need(frame.position.size(), n_particles, "position");
        need(frame.velocity.size(), n_particles, "velocity");
        need(frame.angular_velocity.size(), n_particles, "angular_velocity");
        need(frame.orientation.size(), n_particles, "orientation");
        need(frame.force.size(), n_particles, "force");
        need(frame.torque.size(), n_particles, "torque");
        need(frame.active.size(), n_particles, "active");
        need(frame.walls.size(), n_walls, "walls");
        // Optional data: exactly what the file was created for. Data the file
        // has no dataset for is refused, not dropped: nothing is lost silently.
        auto optional_field = [&](bool in_file, std::size_t got, std::size_t want, const char* field) {
            if (in_file) {
                need(got, want, field);
            } else if (got != 0) {
                throw std::invalid_argument(h5.path() + ": frame field '" + field +
                                            "' is given, but the file was created without it (ResultsContents)");
            }
        };
        optional_field(contents.temperature, frame.temperature.size(), n_particles, "temperature");
        const ContactHistory& h = frame.history;
        if (h.valid && (h.pair_ids.size() != 2 * h.pair_count() || h.wall_ids.size() != 2 * h.wall_count()))
            throw std::invalid_argument(h5.path() + ": inconsistent contact history");
        // A frame saved without history (valid == false) writes none of it.
        if (h.valid) {
            optional_field(contents.pair_aux, h.pair_aux.size(), h.pair_count(), "history.pair_aux");
            optional_field(contents.wall_aux, h.wall_aux.size(), h.wall_count(), "history.wall_aux");
        }
    }

    template <class T, class Get>
    void append_walls(Series& s, hsize_t k, const Frame& frame, Get get) {
        std::vector<T> rows;
        rows.reserve(frame.walls.size());
        for (const auto& w : frame.walls) rows.push_back(get(w));
        h5.append(s, k, rows.data());
    }

    void write_frame(const Frame& frame) {
        const hsize_t k = frames;
        h5.append(step, k, &frame.step);
        h5.append(contacts_pp, k, &frame.contacts_pp);
        h5.append(contacts_pw, k, &frame.contacts_pw);
        h5.append(position, k, frame.position.data());
        h5.append(velocity, k, frame.velocity.data());
        h5.append(angular_velocity, k, frame.angular_velocity.data());
        h5.append(force, k, frame.force.data());
        h5.append(torque, k, frame.torque.data());
        h5.append(orientation, k, frame.orientation.data());
        h5.append(active, k, frame.active.data());
        if (contents.temperature) h5.append(temperature, k, frame.temperature.data());
        append_walls<Vec3>(wall_offset, k, frame, [](const WallState& w) { return w.offset; });
        append_walls<Vec3>(wall_velocity, k, frame, [](const WallState& w) { return w.velocity; });
        append_walls<Vec3>(wall_angular_velocity, k, frame, [](const WallState& w) { return w.angular_velocity; });
        append_walls<Vec3>(wall_force, k, frame, [](const WallState& w) { return w.force; });
        append_walls<Vec3>(wall_torque, k, frame, [](const WallState& w) { return w.torque; });
        append_walls<Quat>(wall_rotation, k, frame, [](const WallState& w) { return w.rotation; });
        write_history(k, frame.history);
        // Everything else reaches the disk before /frames/time grows, so a
        // reader that trusts time's length never sees a half-written frame.
        flush();
        h5.append(time, k, &frame.time);
        flush();
        ++frames;
    }

    void close() {
        if (!file.valid()) return;
        Series* all[] = {&time,
                         &step,
                         &contacts_pp,
                         &contacts_pw,
                         &position,
                         &velocity,
                         &angular_velocity,
                         &force,
                         &torque,
                         &orientation,
                         &active,
                         &temperature,
                         &wall_offset,
                         &wall_velocity,
                         &wall_angular_velocity,
                         &wall_force,
                         &wall_torque,
                         &wall_rotation,
                         &history_pair_first,
                         &history_pair_count,
                         &history_wall_first,
                         &history_wall_count,
                         &history_skin_factor,
                         &pair_ids,
                         &pair_tangential,
                         &wall_ids,
                         &wall_tangential,
                         &pair_aux,
                         &wall_aux};
        for (Series* s : all) s->dset.reset();
        if (!file.reset()) h5.fail("cannot close");
    }
};

ResultsWriter::ResultsWriter(const std::string& path, const Scene& scene, const ResultsContents& contents)
    : impl_(std::make_unique<Impl>(path)) {
    ErrorSilencer quiet;
    Impl& m = *impl_;
    m.contents = contents;
    m.n_particles = scene.particles.size();
    m.n_walls = scene.walls.size();

    // The file is built under a temporary name and renamed into place once it
    // is in SWMR mode: a run killed while creating it leaves no half-made
    // file at `path` (HDF5 cannot open one that never reached SWMR mode).
    const std::string staging = path + ".partial-" + std::to_string(::getpid());

    // SWMR needs the latest file format (superblock v3, append-friendly chunk indices).
    Handle fapl = plist_handle(H5Pcreate(H5P_FILE_ACCESS));
    H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    Handle fcpl = plist_handle(H5Pcreate(H5P_FILE_CREATE));
    H5Pset_file_space_strategy(fcpl.get(), H5F_FSPACE_STRATEGY_PAGE, 0, 1);
    H5Pset_file_space_page_size(fcpl.get(), kFilePage);
    errno = 0;
    const hid_t fid = H5Fcreate(staging.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
    if (fid < 0) {
        std::string why = "cannot create results file";
        const std::string detail = errno != 0 ? std::strerror(errno) : last_error_message();
        if (!detail.empty()) why.append(": ").append(detail);
        throw InputError(path, 0, "", why);
    }
    m.file = file_handle(fid);
    try {
        // SWMR forbids creating objects or attributes later: create everything now.
        m.write_root();
        m.write_scene(scene);
        m.write_materials(scene);
        m.write_particles(scene);
        m.write_walls(scene);
        m.create_frames();
        m.h5.check(H5Fstart_swmr_write(m.file.get()), "cannot start SWMR write mode");
        m.flush();
        std::error_code ec;
        std::filesystem::rename(staging, path, ec);
        if (ec) throw InputError(path, 0, "", "cannot create results file: " + ec.message());
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(staging, ignored);
        throw;
    }
}

ResultsWriter::ResultsWriter(ResultsWriter&&) noexcept = default;
ResultsWriter& ResultsWriter::operator=(ResultsWriter&&) noexcept = default;

ResultsWriter::~ResultsWriter() {
    if (!impl_) return;
    try {
        close();
    } catch (...) {
        // A destructor must not throw; close() explicitly to see the error.
    }
}

void ResultsWriter::write_frame(const Frame& frame) {
    ErrorSilencer quiet;
    impl_->require_open();
    impl_->check_sizes(frame);
    impl_->write_frame(frame);
}

void ResultsWriter::flush() {
    ErrorSilencer quiet;
    impl_->require_open();
    impl_->flush();
}

void ResultsWriter::close() {
    ErrorSilencer quiet;
    impl_->close();
}

std::size_t ResultsWriter::frames_written() const { return impl_->frames; }

const ResultsContents& ResultsWriter::contents() const { return impl_->contents; }

const std::string& ResultsWriter::path() const { return impl_->h5.path(); }

}  // namespace kiesel::io
