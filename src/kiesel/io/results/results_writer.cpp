#include "kiesel/io/results/results_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/core/malloc_policy.hpp"
#include "kiesel/io/results/collision_schema.hpp"
#include "kiesel/io/results/fail_stop_driver.hpp"
#include "kiesel/io/results/hdf5_util.hpp"
#include "kiesel/io/results/output_lock.hpp"
#include "kiesel/io/results/results_format.hpp"
#include "kiesel/io/results/results_schema.hpp"

// The build does not (yet) pass the project version down; keep in step with
// project(VERSION) in the top-level CMakeLists.txt until it does.
#ifndef KIESEL_VERSION_STRING
#define KIESEL_VERSION_STRING "0.1.0"
#endif

namespace kiesel::io {

using namespace detail;

static_assert(sizeof(std::array<std::uint32_t, 3>) == 3 * sizeof(std::uint32_t), "triangles are T x 3 uint32");

namespace {

// Chunks of at most 1 MiB keep a frame's chunk inside HDF5's default chunk
// cache; one frame per chunk means each compressed chunk is written exactly
// once, so the file never rewrites (and reallocates) filtered data in place.
constexpr hsize_t kChunkBytes = 1 << 20;
// Per-frame scalars (time, step, contacts) are tiny: many frames per chunk,
// uncompressed so that rewriting the growing chunk keeps its size (HDF5 then
// rewrites it in place). 511 doubles and the 4-byte Fletcher-32 checksum are
// 4092 bytes: the chunk fits in one file page (kFilePage), so a SIGKILL
// cannot tear its rewrite, which would fail the checksum of every frame in it.
constexpr hsize_t kScalarChunk = 511;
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

// `path` made absolute against the current directory, "" for "" (a scene built in code) or when
// the current directory cannot be read.
std::string absolute_path(const std::string& path) {
    if (path.empty()) return "";
    std::error_code ec;
    const std::filesystem::path p = std::filesystem::absolute(path, ec);
    return ec ? std::string() : p.lexically_normal().string();
}

class Hdf5Writer {
public:
    Hdf5Writer(std::string path, const FailStopStatus* status) : path_(std::move(path)), status_(status) {}

    void check(herr_t status, const std::string& what) const {
        if (status < 0) fail(what);
    }
    hid_t check_id(hid_t id, const std::string& what) const {
        if (id < 0) fail(what);
        return id;
    }
    [[noreturn]] void fail(const std::string& what) const {
        // A failed write says so in one line with the operating system's reason, naming the
        // output (not the staging name, nor HDF5's many fields): "out.h5: write failed: No space
        // left on device (errno 28)".
        if (status_ && status_->error != 0) throw std::runtime_error(write_failed_message(path_, status_->error));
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

    // /frames/<name> of `d` with zero frames, `rows` particles or walls.
    FrameSeries series(hid_t loc, const FrameDataset& d, hsize_t rows) const {
        FrameSeries s;
        s.dataset = &d;
        s.rows = rows;
        const int rank = d.rank();
        const hsize_t cols = d.cols;
        const hid_t mem_type = detail::mem_type(d.element);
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
        if (rank > 1)
            compress(dcpl.get());
        else
            checksum(dcpl.get());  // the per-frame scalars stay uncompressed (kScalarChunk)
        s.dset = dataset_handle(
            check_id(H5Dcreate2(loc, d.name, file_type(d.element), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                     "cannot create dataset " + s.field()));
        return s;
    }

    // Grows `s` to `frame + 1` frames and writes row `frame` from `data`.
    void append(FrameSeries& s, hsize_t frame, const void* data) const {
        const hsize_t extent[3] = {frame + 1, s.rows, s.dataset->cols};
        check(H5Dset_extent(s.dset.get(), extent), "cannot extend " + s.field());
        const hsize_t elements = s.values_per_frame();
        if (elements == 0) return;
        Handle file_space = space_handle(H5Dget_space(s.dset.get()));
        check(s.select_frame(file_space.get(), frame), "selection");
        Handle mem_space = space_handle(H5Screate_simple(1, &elements, nullptr));
        check(
            H5Dwrite(s.dset.get(), mem_type(s.dataset->element), mem_space.get(), file_space.get(), H5P_DEFAULT, data),
            "cannot write " + s.field());
    }

    // Table /history/<name> of `d` growing by rows (contact history of all
    // frames, concatenated): shape (R, cols), or (R) for cols == 0, chunked by
    // about `frame_rows` (the rows one frame is expected to add), at least 256
    // rows and at most a quarter of kChunkBytes. Reading one frame's rows
    // decompresses whole chunks: a chunk far larger than a frame's rows (e.g.
    // 256 KiB for the four contacts of a small scene) would be decompressed
    // for every read.
    HistoryTable table(hid_t loc, const HistoryDataset& d, hsize_t frame_rows) const {
        HistoryTable t;
        t.dataset = &d;
        const hsize_t cols = d.cols;
        const hsize_t dims[2] = {0, cols}, maxdims[2] = {H5S_UNLIMITED, cols};
        const hsize_t max_rows =
            std::max<hsize_t>(1, kChunkBytes / (H5Tget_size(mem_type(d.element)) * std::max<hsize_t>(cols, 1)) / 4);
        const hsize_t chunk[2] = {std::min(max_rows, std::bit_ceil(std::max<hsize_t>(frame_rows, 256))), cols};
        Handle space = space_handle(H5Screate_simple(d.rank(), dims, maxdims));
        Handle dcpl = plist_handle(H5Pcreate(H5P_DATASET_CREATE));
        check(H5Pset_chunk(dcpl.get(), d.rank(), chunk), "chunking");
        compress(dcpl.get());
        t.dset = dataset_handle(
            check_id(H5Dcreate2(loc, d.name, file_type(d.element), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                     "cannot create dataset " + t.field()));
        return t;
    }

    // Appends `count` rows at row `first` of a table.
    void append_rows(HistoryTable& t, hsize_t first, hsize_t count, const void* data) const {
        if (count == 0) return;
        const hsize_t cols = t.dataset->cols;
        const hsize_t extent[2] = {first + count, cols};
        check(H5Dset_extent(t.dset.get(), extent), "cannot extend " + t.field());
        const hsize_t start[2] = {first, 0}, block[2] = {count, cols};
        Handle file_space = space_handle(H5Dget_space(t.dset.get()));
        check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, block, nullptr), "selection");
        const hsize_t elements = count * std::max<hsize_t>(cols, 1);
        Handle mem_space = space_handle(H5Screate_simple(1, &elements, nullptr));
        check(
            H5Dwrite(t.dset.get(), mem_type(t.dataset->element), mem_space.get(), file_space.get(), H5P_DEFAULT, data),
            "cannot write " + t.field());
    }

    const std::string& path() const { return path_; }

private:
    // Compression, then the checksum: every chunked dataset gets both, but the per-frame scalars
    // only the checksum.
    void compress(hid_t dcpl) const {
        // Shuffle groups the bytes of equal significance: doubles then deflate far better.
        check(H5Pset_shuffle(dcpl), "shuffle filter");
        check(H5Pset_deflate(dcpl, kDeflateLevel), "deflate filter");
        checksum(dcpl);
    }
    // Fletcher-32 over each stored chunk, last in the pipeline: HDF5 checks it on every read and
    // fails the read of a chunk whose bytes changed (a flipped bit in uncompressed data would
    // otherwise read as a wrong value; zlib's own check covers only compressed data).
    void checksum(hid_t dcpl) const { check(H5Pset_fletcher32(dcpl), "Fletcher-32 filter"); }

    std::string path_;
    const FailStopStatus* status_;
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
    // First, so that it goes last: the lock outlives the file it guards.
    std::optional<OutputLock> lock;
    // Filled in by the file driver (fail_stop_driver.hpp); read after the file is closed too.
    FailStopStatus status;
    std::filesystem::path target;  // the file written: `path` with its symbolic links followed
    Hdf5Writer h5;
    Handle file;
    std::size_t n_particles = 0;
    std::size_t n_walls = 0;
    std::size_t n_bonds = 0;
    std::size_t frames = 0;
    ResultsContents contents;
    // One per row of kFrameDatasets (kHistoryDatasets); those of optional
    // data the file is created without stay closed.
    std::array<FrameSeries, kFrameDatasets.size()> series;
    std::array<HistoryTable, kHistoryDatasets.size()> tables;
    // Rows in the /history tables so far, per kind of contact: they hold all
    // frames' contacts one after another.
    std::array<std::uint64_t, kContactKinds> history_rows{};
    // /collisions (files with contents.collisions): the record tables, the open contacts' tables
    // and the per-frame indices, with their rows so far.
    std::array<HistoryTable, kCollisionDatasets.size()> collision_tables;
    std::array<HistoryTable, kOpenDatasets.size()> open_tables;
    std::uint64_t collision_rows = 0, open_rows = 0;

    explicit Impl(const std::string& path) : h5(path, &status) {}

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
        // The path as typed is relative to the directory the run started in; the absolute one lets
        // a resume from another directory find the scene's CSV and STL files (resume.hpp).
        h5.attr(g.get(), "source_file_absolute", absolute_path(scene.source_file));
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
        // The library files the scene read, verbatim: --resume refuses a library that changed.
        if (!scene.libraries.empty()) {
            std::vector<std::string> names, texts;
            for (const LibraryText& l : scene.libraries) {
                names.push_back(l.name);
                texts.push_back(l.text);
            }
            h5.strings(g.get(), "library_names", names);
            h5.strings(g.get(), "library_texts", texts);
        }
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
        // Scenes with inflows (or files made from their results) only: when each particle enters.
        const bool inserted =
            !scene.inflows.empty() || std::any_of(scene.particles.begin(), scene.particles.end(),
                                                  [](const ParticleInit& p) { return p.insert_time != 0; });
        if (inserted) {
            std::vector<double> insert_time;
            for (const auto& p : scene.particles) insert_time.push_back(p.insert_time);
            h5.array(g.get(), "insert_time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, insert_time.data());
        }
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

    // The scene's bonds, once (only in files with bonds): Scene::bonds order is the bond index of
    // the /frames/bond_* rows.
    void write_bonds(const Scene& scene) {
        if (!contents.bonds) return;
        Handle g = h5.create_group(file.get(), kBondsGroup);
        h5.attr(g.get(), "sb_model", model_names(scene.solid_bond));
        std::vector<std::uint32_t> ids;
        std::vector<double> diameter, initial_length;
        std::vector<std::int32_t> material;
        for (const BondSpec& b : scene.bonds) {
            ids.push_back(static_cast<std::uint32_t>(b.i));
            ids.push_back(static_cast<std::uint32_t>(b.j));
            diameter.push_back(b.diameter);
            initial_length.push_back(b.initial_length);
            material.push_back(b.material);
        }
        const std::vector<hsize_t> dims{scene.bonds.size()};
        h5.array(g.get(), "ids", H5T_STD_U32LE, H5T_NATIVE_UINT32, {scene.bonds.size(), 2}, ids.data());
        h5.array(g.get(), "diameter", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, diameter.data());
        h5.array(g.get(), "initial_length", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, initial_length.data());
        h5.array(g.get(), "material", H5T_STD_I32LE, H5T_NATIVE_INT32, dims, material.data());
    }

    void create_frames() {
        Handle g = h5.create_group(file.get(), "frames");
        for (std::size_t i = 0; i < kFrameDatasets.size(); ++i) {
            const FrameDataset& d = kFrameDatasets[i];
            if (held(d, contents))
                series[i] = h5.series(g.get(), d, rows_in_file(d.rows, n_particles, n_walls, n_bonds));
        }
        Handle hg = h5.create_group(file.get(), "history");
        // Contacts per frame: about 6 per particle in a dense packing (half its
        // 12 neighbours), up to 3 walls (a corner).
        const std::array<hsize_t, kContactKinds> rows_hint = {6 * n_particles, 3 * n_particles};
        for (std::size_t i = 0; i < kHistoryDatasets.size(); ++i) {
            const HistoryDataset& d = kHistoryDatasets[i];
            if (held(d, contents)) tables[i] = h5.table(hg.get(), d, rows_hint[index_of(d.contacts)]);
        }
    }

    void create_collisions() {
        if (!contents.collisions) return;
        Handle g = h5.create_group(file.get(), kCollisionsGroup);
        for (std::size_t i = 0; i < kCollisionDatasets.size(); ++i)
            collision_tables[i] = h5.table(g.get(), kCollisionDatasets[i], 256);
        for (std::size_t i = 0; i < kOpenDatasets.size(); ++i)
            open_tables[i] = h5.table(g.get(), kOpenDatasets[i], 256);
        for (HistoryTable& t : collision_tables) t.dataset_group = kCollisionsGroup;
        for (HistoryTable& t : open_tables) t.dataset_group = kCollisionsGroup;
    }

    // The frame's new records, its open contacts and its indices: before /frames/time grows.
    void write_collisions(const Frame& frame) {
        if (!contents.collisions) return;
        const std::vector<CollisionRecord>& r = frame.collisions;
        const hsize_t n = r.size();
        std::vector<std::uint32_t> ids(2 * n);
        std::vector<std::uint8_t> kind(n);
        std::vector<double> values(n);
        for (std::size_t k = 0; k < n; ++k) {
            ids[2 * k] = r[k].i;
            ids[2 * k + 1] = r[k].j;
            kind[k] = r[k].kind;
        }
        h5.append_rows(collision_tables[kCollisionIds], collision_rows, n, ids.data());
        h5.append_rows(collision_tables[kCollisionKind], collision_rows, n, kind.data());
        for (std::size_t c = 0; c < kCollisionValues.size(); ++c) {
            for (std::size_t k = 0; k < n; ++k) values[k] = r[k].*kCollisionValues[c];
            h5.append_rows(collision_tables[kCollisionFirstValue + c], collision_rows, n, values.data());
        }
        collision_rows += n;
        const std::vector<OpenCollision>& o = frame.history.open_collisions;
        const hsize_t m = o.size();
        std::vector<std::uint32_t> oids(2 * m);
        std::vector<std::uint8_t> okind(m);
        std::vector<std::uint64_t> steps(2 * m);
        std::vector<double> ovalues(kOpenValues * m);
        for (std::size_t k = 0; k < m; ++k) {
            oids[2 * k] = o[k].i;
            oids[2 * k + 1] = o[k].j;
            okind[k] = o[k].kind;
            steps[2 * k] = o[k].first_step;
            steps[2 * k + 1] = o[k].last_step;
            open_values(o[k], &ovalues[kOpenValues * k]);
        }
        h5.append_rows(open_tables[0], open_rows, m, oids.data());
        h5.append_rows(open_tables[1], open_rows, m, okind.data());
        h5.append_rows(open_tables[2], open_rows, m, steps.data());
        h5.append_rows(open_tables[3], open_rows, m, ovalues.data());
        const std::uint64_t first = open_rows;
        open_rows += m;
        const std::uint64_t count = m;
        h5.append_rows(open_tables[kFrameRecords], frames, 1, &collision_rows);
        h5.append_rows(open_tables[kFrameOpenFirst], frames, 1, &first);
        h5.append_rows(open_tables[kFrameOpenCount], frames, 1, &count);
    }

    // Appends this frame's contacts to the /history tables; returns where
    // they are, first = UINT64_MAX for a frame without history.
    HistoryRanges write_history(const ContactHistory& h) {
        HistoryRanges ranges;
        for (Contacts c : {Contacts::Pair, Contacts::Wall}) {
            ranges[index_of(c)].first = h.valid ? history_rows[index_of(c)] : UINT64_MAX;
            ranges[index_of(c)].count = h.valid ? contact_count(h, c) : 0;
        }
        for (HistoryTable& t : tables) {
            if (!t.open()) continue;
            const std::uint64_t count = ranges[index_of(t.dataset->contacts)].count;
            std::visit(
                [&](auto m) { h5.append_rows(t, history_rows[index_of(t.dataset->contacts)], count, (h.*m).data()); },
                t.dataset->member);
        }
        for (Contacts c : {Contacts::Pair, Contacts::Wall}) history_rows[index_of(c)] += ranges[index_of(c)].count;
        return ranges;
    }

    // Writes frame k of `s` from `frame` (`ranges`: its /history rows).
    void append_values(FrameSeries& s, hsize_t k, const Frame& frame, HistoryRanges ranges) {
        std::visit(Overloaded{[&](HistoryIndex i) { h5.append(s, k, &value_of(ranges, i)); },
                              [&](auto m) {
                                  using C = typename MemberOf<decltype(m)>::Class;
                                  using V = typename MemberOf<decltype(m)>::Value;
                                  if constexpr (std::is_same_v<C, WallState>) {
                                      std::vector<V> rows;
                                      rows.reserve(frame.walls.size());
                                      for (const WallState& w : frame.walls) rows.push_back(w.*m);
                                      h5.append(s, k, rows.data());
                                  } else if constexpr (std::is_same_v<C, BondState>) {
                                      std::vector<V> rows;
                                      rows.reserve(frame.bond_state.size());
                                      for (const BondState& b : frame.bond_state) rows.push_back(b.*m);
                                      h5.append(s, k, rows.data());
                                  } else if constexpr (std::is_same_v<C, ContactHistory>) {
                                      h5.append(s, k, &(frame.history.*m));
                                  } else if constexpr (kIsVector<V>) {
                                      h5.append(s, k, (frame.*m).data());
                                  } else {
                                      h5.append(s, k, &(frame.*m));
                                  }
                              }},
                   s.dataset->member);
    }

    void require_open() const {
        if (!file.valid()) throw std::runtime_error(h5.path() + ": results file already closed");
    }

    void flush() const { h5.check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), "cannot flush"); }

    void check_sizes(const Frame& frame) const {
        auto need = [&](std::size_t got, std::size_t want, const std::string& field) {
            if (got != want)
                throw std::invalid_argument(h5.path() + ": frame field '" + field + "' has " + std::to_string(got) +
                                            " entries, the scene has " + std::to_string(want));
        };
        // Optional data: exactly what the file was created for. Data the file
        // has no dataset for is refused, not dropped: nothing is lost silently.
        auto optional_field = [&](bool in_file, std::size_t got, std::size_t want, const std::string& field) {
            if (in_file) {
                need(got, want, field);
            } else if (got != 0) {
                throw std::invalid_argument(h5.path() + ": frame field '" + field +
                                            "' is given, but the file was created without it (ResultsContents)");
            }
        };
        for (const FrameDataset& d : kFrameDatasets)
            if (d.rows == Rows::Particles && !d.optional) need(array_size(d, frame), n_particles, d.name);
        need(frame.walls.size(), n_walls, "walls");
        for (const FrameDataset& d : kFrameDatasets)
            if (d.rows == Rows::Particles && d.optional)
                optional_field(contents.*d.optional, array_size(d, frame), n_particles, d.name);
        // The bond arrays: one entry per scene bond, none in a file without bonds.
        const auto bond_field = [&](std::size_t got, const char* field) {
            if (contents.bonds) {
                need(got, n_bonds, field);
            } else if (got != 0) {
                throw std::invalid_argument(h5.path() + ": frame field '" + field +
                                            "' is given, but the scene has no bonds");
            }
        };
        bond_field(frame.bond_state.size(), "bond_state");
        bond_field(frame.bond_force.size(), "bond_force");
        bond_field(frame.bond_strain.size(), "bond_strain");
        const ContactHistory& h = frame.history;
        // A frame saved without history (valid == false) writes none of it.
        if (!h.valid) return;
        for (const HistoryDataset& d : kHistoryDatasets)
            if (!d.optional && array_size(d, h) != expected_size(d, h))
                throw std::invalid_argument(h5.path() + ": inconsistent contact history");
        for (const HistoryDataset& d : kHistoryDatasets)
            if (d.optional)
                optional_field(contents.*d.optional, array_size(d, h), expected_size(d, h),
                               std::string("history.") + d.name);
    }

    void write_frame(const Frame& frame) {
        // After a failed write the driver writes nothing more: the file keeps the frames before it.
        if (status.error != 0) throw std::runtime_error(write_failed_message(h5.path(), status.error));
        const hsize_t k = frames;
        FrameSeries& time = series.front();
        // The particle and wall state, then the contact history: the /history
        // tables before the /frames rows that index them.
        for (FrameSeries& s : series)
            if (s.open() && &s != &time && !s.dataset->of_history()) append_values(s, k, frame, {});
        const HistoryRanges ranges = write_history(frame.history);
        write_collisions(frame);
        for (FrameSeries& s : series)
            if (s.open() && s.dataset->of_history()) append_values(s, k, frame, ranges);
        // Everything else reaches the disk before /frames/time grows, so a
        // reader that trusts time's length never sees a half-written frame.
        flush();
        append_values(time, k, frame, ranges);
        flush();
        ++frames;
    }

    void close() {
        if (!file.valid()) return;
        const bool failed_before = status.error != 0;  // reported by the write that failed
        for (FrameSeries& s : series) s.dset.reset();
        for (HistoryTable& t : tables) t.dset.reset();
        for (HistoryTable& t : collision_tables) t.dset.reset();
        for (HistoryTable& t : open_tables) t.dset.reset();
        const bool closed = file.reset();
        if (status.error != 0 && !failed_before)
            throw std::runtime_error(write_failed_message(h5.path(), status.error));
        if (!closed && status.error == 0) h5.fail("cannot close");
    }

    // After a failure while creating the file: closed before its staging file is removed.
    void close_quietly() noexcept {
        try {
            close();
        } catch (...) {
            // The file goes anyway.
        }
    }
};

std::string write_failed_message(const std::string& output, int error) {
    return output + ": write failed: " + std::strerror(error) + " (errno " + std::to_string(error) + ")";
}

namespace {

namespace fs = std::filesystem;

// What an existing non-regular file is, for the message that refuses it.
std::string kind_of(fs::file_type type) {
    switch (type) {
        case fs::file_type::directory:
            return "a directory";
        case fs::file_type::character:
            return "a character device";
        case fs::file_type::block:
            return "a block device";
        case fs::file_type::fifo:
            return "a FIFO (named pipe)";
        case fs::file_type::socket:
            return "a socket";
        default:
            return "not a regular file";
    }
}

// The file `path` names, symbolic links followed (as the kernel does, at most 40; a relative
// target is relative to the link's directory): the results are written through a link, and the
// link stays.
fs::path resolve_links(const std::string& path) {
    fs::path p = path;
    for (int hops = 0; hops < 40; ++hops) {
        std::error_code ec;
        if (!fs::is_symlink(fs::symlink_status(p, ec)) || ec) return p;
        const fs::path target = fs::read_symlink(p, ec);
        if (ec) throw InputError(path, 0, "", "cannot read the symbolic link " + p.string() + ": " + ec.message());
        p = target.is_absolute() ? target : p.parent_path() / target;
    }
    throw InputError(path, 0, "", "too many levels of symbolic links");
}

// The path the results file goes to: `path` with its links followed, checked to be a regular file
// or nothing (the file is renamed over it: a device node, FIFO or directory would be replaced),
// with its directory created.
fs::path results_target(const std::string& path) {
    const fs::path target = resolve_links(path);
    std::error_code ec;
    const fs::file_status st = fs::status(target, ec);
    if (fs::exists(st) && !fs::is_regular_file(st)) {
        const std::string named =
            target.string() == path ? "" : " (the symbolic link's target " + target.string() + ")";
        throw InputError(path, 0, "",
                         "the output exists and is " + kind_of(st.type()) + named +
                             ", not a regular file: refused, since writing the results replaces it; choose "
                             "another output with -o");
    }
    const fs::path dir = target.parent_path();
    if (!dir.empty()) {
        fs::create_directories(dir, ec);
        if (ec) throw InputError(path, 0, "", "cannot create the directory " + dir.string() + ": " + ec.message());
    }
    return target;
}

}  // namespace

ResultsWriter::ResultsWriter(const std::string& path, const Scene& scene, const ResultsContents& contents)
    : impl_(std::make_unique<Impl>(path)) {
    set_malloc_policy();  // compression's scratch memory is kept (core/malloc_policy.hpp)
    ErrorSilencer quiet;
    Impl& m = *impl_;
    m.contents = contents;
    m.contents.bonds = !scene.bonds.empty();  // the bonds are the scene's (results_contents.hpp)
    // A scene with a motion program always saves its state; the file tools copy it from their input
    // (whose walls as read from a file carry no program).
    m.contents.wall_motion = contents.wall_motion || has_motion_program(scene);
    m.contents.collisions = contents.collisions || scene.collisions.any();
    m.n_particles = scene.particles.size();
    m.n_walls = scene.walls.size();
    m.n_bonds = scene.bonds.size();

    m.target = results_target(path);
    const fs::path& target = m.target;
    // One writer per output: a second one is refused while this one lives (output_lock.hpp).
    m.lock.emplace(target.string(), path);

    // The file is built under a temporary name next to its target and renamed into place once it
    // is in SWMR mode: a run killed while creating it leaves no half-made file at `path` (HDF5
    // cannot open one that never reached SWMR mode).
    const std::string staging = target.string() + ".partial-" + std::to_string(::getpid());

    // SWMR needs the latest file format (superblock v3, append-friendly chunk indices).
    Handle fapl = plist_handle(H5Pcreate(H5P_FILE_ACCESS));
    H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    if (set_fail_stop_driver(fapl.get(), &m.status) < 0)
        throw std::runtime_error(path + ": cannot set up the HDF5 file driver: " + last_error_message());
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
        m.write_bonds(scene);
        m.create_frames();
        m.create_collisions();
        m.h5.check(H5Fstart_swmr_write(m.file.get()), "cannot start SWMR write mode");
        m.flush();
        std::error_code ec;
        fs::rename(staging, target, ec);
        if (ec) throw InputError(path, 0, "", "cannot create results file: " + ec.message());
    } catch (...) {
        m.close_quietly();
        std::error_code ignored;
        fs::remove(staging, ignored);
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

void ResultsWriter::discard() noexcept {
    ErrorSilencer quiet;
    impl_->close_quietly();
    std::error_code ignored;
    std::filesystem::remove(impl_->target, ignored);
}

std::size_t ResultsWriter::frames_written() const { return impl_->frames; }

const ResultsContents& ResultsWriter::contents() const { return impl_->contents; }

const std::string& ResultsWriter::path() const { return impl_->h5.path(); }

}  // namespace kiesel::io
