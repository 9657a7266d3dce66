#include "kiesel/io/results/results_reader.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/hdf5_util.hpp"
#include "kiesel/io/results/results_format.hpp"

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
        const std::string why = last_error_message();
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

// One per-frame dataset: shape (F), (F, rows) or (F, rows, cols).
struct Series {
    Handle dset;
    std::string field;
    int rank = 1;
    hsize_t rows = 0;
    hsize_t cols = 0;
    hsize_t frames = 0;
};

}  // namespace

struct ResultsReader::Impl {
    Hdf5Reader h5;
    Handle file;
    bool swmr = false;
    std::string kiesel_version, created;
    std::string scene_text, source_file, pp_model, pw_model;
    double time_step = 0, end_time = 0, save_interval = 0;
    Vec3 gravity;
    std::uint64_t seed = 0;
    std::size_t n_particles = 0, n_walls = 0;
    std::vector<double> radius, contact_radius;
    std::vector<int> material;
    std::vector<Material> materials;
    std::vector<WallSpec> walls;
    std::size_t frame_count = 0;
    Series time, step, contacts_pp, contacts_pw;
    Series position, velocity, angular_velocity, force, torque, orientation, active;
    Series wall_offset, wall_velocity, wall_angular_velocity, wall_force, wall_torque, wall_rotation;
    // Contact history (restarts).
    Series history_pair_first, history_pair_count, history_wall_first, history_wall_count, history_skin_factor;
    Handle pair_ids, pair_tangential, wall_ids, wall_tangential;
    // Optional data (results_contents.hpp): open only where contents says so.
    ResultsContents contents;
    Series temperature;
    Handle pair_aux, wall_aux;

    explicit Impl(const std::string& path) : h5(path) {}

    std::vector<Series*> all_series() {
        return {&time,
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
                &history_skin_factor};
    }

    // Every per-frame dataset the file holds, the optional ones included.
    std::vector<Series*> open_series_list() {
        std::vector<Series*> all = all_series();
        if (contents.temperature) all.push_back(&temperature);
        return all;
    }

    std::vector<const Handle*> history_tables() const {
        std::vector<const Handle*> all = {&pair_ids, &pair_tangential, &wall_ids, &wall_tangential};
        if (contents.pair_aux) all.push_back(&pair_aux);
        if (contents.wall_aux) all.push_back(&wall_aux);
        return all;
    }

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

    void open_series(hid_t frames_group, Series& s, const char* name, int rank, hsize_t rows, hsize_t cols) {
        s.field = std::string("/frames/") + name;
        s.dset = h5.dataset(frames_group, name, s.field);
        s.rank = rank;
        s.rows = rows;
        s.cols = cols;
        update_extent(s);
    }

    // Reads the current frame count of `s` and checks the other extents.
    void update_extent(Series& s) {
        Handle space = space_handle(H5Dget_space(s.dset.get()));
        hsize_t dims[3] = {0, 0, 0};
        if (H5Sget_simple_extent_ndims(space.get()) != s.rank)
            h5.fail(s.field, "expected rank " + std::to_string(s.rank));
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        if ((s.rank > 1 && dims[1] != s.rows) || (s.rank > 2 && dims[2] != s.cols))
            h5.fail(s.field, "shape does not match the scene's particle or wall count");
        s.frames = dims[0];
    }

    void open_frames() {
        Handle g = h5.group(file.get(), "frames", "/frames");
        const hid_t f = g.get();
        const hsize_t n = n_particles, w = n_walls;
        open_series(f, time, "time", 1, 0, 0);
        open_series(f, step, "step", 1, 0, 0);
        open_series(f, contacts_pp, "contacts_pp", 1, 0, 0);
        open_series(f, contacts_pw, "contacts_pw", 1, 0, 0);
        open_series(f, position, "position", 3, n, 3);
        open_series(f, velocity, "velocity", 3, n, 3);
        open_series(f, angular_velocity, "angular_velocity", 3, n, 3);
        open_series(f, force, "force", 3, n, 3);
        open_series(f, torque, "torque", 3, n, 3);
        open_series(f, orientation, "orientation", 3, n, 4);
        open_series(f, active, "active", 2, n, 0);
        open_series(f, wall_offset, "wall_offset", 3, w, 3);
        open_series(f, wall_velocity, "wall_velocity", 3, w, 3);
        open_series(f, wall_angular_velocity, "wall_angular_velocity", 3, w, 3);
        open_series(f, wall_force, "wall_force", 3, w, 3);
        open_series(f, wall_torque, "wall_torque", 3, w, 3);
        open_series(f, wall_rotation, "wall_rotation", 3, w, 4);
        open_series(f, history_pair_first, "history_pair_first", 1, 0, 0);
        open_series(f, history_pair_count, "history_pair_count", 1, 0, 0);
        open_series(f, history_wall_first, "history_wall_first", 1, 0, 0);
        open_series(f, history_wall_count, "history_wall_count", 1, 0, 0);
        open_series(f, history_skin_factor, "history_skin_factor", 1, 0, 0);
        contents.temperature = optional_link(f, "temperature", "/frames/temperature");
        if (contents.temperature) open_series(f, temperature, "temperature", 2, n, 0);
        Handle hg = h5.group(file.get(), "history", "/history");
        pair_ids = h5.dataset(hg.get(), "pair_ids", "/history/pair_ids");
        pair_tangential = h5.dataset(hg.get(), "pair_tangential", "/history/pair_tangential");
        wall_ids = h5.dataset(hg.get(), "wall_ids", "/history/wall_ids");
        wall_tangential = h5.dataset(hg.get(), "wall_tangential", "/history/wall_tangential");
        contents.pair_aux = optional_link(hg.get(), "pair_aux", "/history/pair_aux");
        if (contents.pair_aux) pair_aux = h5.dataset(hg.get(), "pair_aux", "/history/pair_aux");
        contents.wall_aux = optional_link(hg.get(), "wall_aux", "/history/wall_aux");
        if (contents.wall_aux) wall_aux = h5.dataset(hg.get(), "wall_aux", "/history/wall_aux");
        count_frames();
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
        hsize_t count = time.frames;
        for (Series* s : open_series_list()) count = std::min(count, s->frames);
        frame_count = static_cast<std::size_t>(count);
    }

    void refresh() {
        for (Series* s : open_series_list()) {
            if (swmr && H5Drefresh(s->dset.get()) < 0) h5.fail_hdf5(s->field, "cannot refresh");
            update_extent(*s);
        }
        if (swmr)
            for (const Handle* d : history_tables()) H5Drefresh(d->get());
        count_frames();
    }

    void read_row(const Series& s, hsize_t k, hid_t mem_type, void* out) const {
        const hsize_t start[3] = {k, 0, 0};
        const hsize_t count[3] = {1, s.rows, s.cols};
        hsize_t elements = 1;
        for (int i = 1; i < s.rank; ++i) elements *= count[i];
        if (elements == 0) return;
        Handle file_space = space_handle(H5Dget_space(s.dset.get()));
        Handle mem_space = space_handle(H5Screate_simple(1, &elements, nullptr));
        if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
            H5Dread(s.dset.get(), mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, out) < 0)
            h5.fail_hdf5(s.field, "cannot read frame " + std::to_string(k));
    }

    template <class T, class Set>
    void read_walls(const Series& s, hsize_t k, Frame& frame, Set set) const {
        std::vector<T> rows(n_walls);
        read_row(s, k, H5T_NATIVE_DOUBLE, rows.data());
        for (std::size_t i = 0; i < n_walls; ++i) set(frame.walls[i], rows[i]);
    }

    Frame read_frame(std::size_t index) const {
        const hsize_t k = index;
        Frame f;
        read_row(time, k, H5T_NATIVE_DOUBLE, &f.time);
        read_row(step, k, H5T_NATIVE_UINT64, &f.step);
        read_row(contacts_pp, k, H5T_NATIVE_UINT64, &f.contacts_pp);
        read_row(contacts_pw, k, H5T_NATIVE_UINT64, &f.contacts_pw);
        f.position.resize(n_particles);
        f.velocity.resize(n_particles);
        f.angular_velocity.resize(n_particles);
        f.force.resize(n_particles);
        f.torque.resize(n_particles);
        f.orientation.resize(n_particles);
        f.active.resize(n_particles);
        read_row(position, k, H5T_NATIVE_DOUBLE, f.position.data());
        read_row(velocity, k, H5T_NATIVE_DOUBLE, f.velocity.data());
        read_row(angular_velocity, k, H5T_NATIVE_DOUBLE, f.angular_velocity.data());
        read_row(force, k, H5T_NATIVE_DOUBLE, f.force.data());
        read_row(torque, k, H5T_NATIVE_DOUBLE, f.torque.data());
        read_row(orientation, k, H5T_NATIVE_DOUBLE, f.orientation.data());
        read_row(active, k, H5T_NATIVE_UINT8, f.active.data());
        if (contents.temperature) {
            f.temperature.resize(n_particles);
            read_row(temperature, k, H5T_NATIVE_DOUBLE, f.temperature.data());
        }
        f.walls.resize(n_walls);
        read_walls<Vec3>(wall_offset, k, f, [](WallState& w, const Vec3& v) { w.offset = v; });
        read_walls<Vec3>(wall_velocity, k, f, [](WallState& w, const Vec3& v) { w.velocity = v; });
        read_walls<Vec3>(wall_angular_velocity, k, f, [](WallState& w, const Vec3& v) { w.angular_velocity = v; });
        read_walls<Vec3>(wall_force, k, f, [](WallState& w, const Vec3& v) { w.force = v; });
        read_walls<Vec3>(wall_torque, k, f, [](WallState& w, const Vec3& v) { w.torque = v; });
        read_walls<Quat>(wall_rotation, k, f, [](WallState& w, const Quat& q) { w.rotation = q; });
        read_history(k, f.history);
        return f;
    }

    // Rank of a history table: (R, cols), or (R) for cols == 0.
    static int table_rank(hsize_t cols) { return cols == 0 ? 1 : 2; }

    // Rows of a history table, 0 when it has not the expected shape (then
    // read_table names the problem).
    static std::uint64_t table_rows(const Handle& d, hsize_t cols) {
        Handle space = space_handle(H5Dget_space(d.get()));
        hsize_t dims[2] = {0, 0};
        if (H5Sget_simple_extent_ndims(space.get()) != table_rank(cols)) return 0;
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        return static_cast<std::uint64_t>(dims[0]);
    }

    // Rows [first, first + count) of a history table, with bounds checked
    // against the table so a damaged index cannot read out of range.
    void read_table(const Handle& d, const char* field, hsize_t first, hsize_t count, hsize_t cols, hid_t mem_type,
                    void* out) const {
        if (count == 0) return;
        const int rank = table_rank(cols);
        Handle space = space_handle(H5Dget_space(d.get()));
        hsize_t dims[2] = {0, 0};
        if (H5Sget_simple_extent_ndims(space.get()) != rank) h5.fail(field, "expected rank " + std::to_string(rank));
        H5Sget_simple_extent_dims(space.get(), dims, nullptr);
        if ((rank == 2 && dims[1] != cols) || first > dims[0] || count > dims[0] - first)
            h5.fail(field, "the contact history index points outside the table");
        const hsize_t start[2] = {first, 0}, block[2] = {count, cols};
        const hsize_t elements = count * std::max<hsize_t>(cols, 1);
        Handle mem_space = space_handle(H5Screate_simple(1, &elements, nullptr));
        if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, block, nullptr) < 0 ||
            H5Dread(d.get(), mem_type, mem_space.get(), space.get(), H5P_DEFAULT, out) < 0)
            h5.fail_hdf5(field, "cannot read the contact history");
    }

    void read_history(hsize_t k, ContactHistory& h) const {
        std::uint64_t pf = 0, pc = 0, wf = 0, wc = 0;
        read_row(history_pair_first, k, H5T_NATIVE_UINT64, &pf);
        read_row(history_pair_count, k, H5T_NATIVE_UINT64, &pc);
        read_row(history_wall_first, k, H5T_NATIVE_UINT64, &wf);
        read_row(history_wall_count, k, H5T_NATIVE_UINT64, &wc);
        read_row(history_skin_factor, k, H5T_NATIVE_DOUBLE, &h.skin_factor);
        if (pf == UINT64_MAX || wf == UINT64_MAX) return;  // saved without history
        // Check the index against the tables before allocating: a damaged
        // count must give an error, not an enormous allocation.
        auto inside = [](std::uint64_t first, std::uint64_t count, std::uint64_t rows) {
            return first <= rows && count <= rows - first;
        };
        bool pair_ok = inside(pf, pc, table_rows(pair_ids, 2)) && inside(pf, pc, table_rows(pair_tangential, 3));
        bool wall_ok = inside(wf, wc, table_rows(wall_ids, 2)) && inside(wf, wc, table_rows(wall_tangential, 3));
        if (contents.pair_aux) pair_ok = pair_ok && inside(pf, pc, table_rows(pair_aux, 0));
        if (contents.wall_aux) wall_ok = wall_ok && inside(wf, wc, table_rows(wall_aux, 0));
        if (!pair_ok) h5.fail("/frames/history_pair_count", "the contact history index points outside /history");
        if (!wall_ok) h5.fail("/frames/history_wall_count", "the contact history index points outside /history");
        h.pair_ids.resize(2 * pc);
        h.pair_tangential.resize(pc);
        h.wall_ids.resize(2 * wc);
        h.wall_tangential.resize(wc);
        read_table(pair_ids, "/history/pair_ids", pf, pc, 2, H5T_NATIVE_UINT32, h.pair_ids.data());
        read_table(pair_tangential, "/history/pair_tangential", pf, pc, 3, H5T_NATIVE_DOUBLE, h.pair_tangential.data());
        read_table(wall_ids, "/history/wall_ids", wf, wc, 2, H5T_NATIVE_UINT32, h.wall_ids.data());
        read_table(wall_tangential, "/history/wall_tangential", wf, wc, 3, H5T_NATIVE_DOUBLE, h.wall_tangential.data());
        if (contents.pair_aux) {
            h.pair_aux.resize(pc);
            read_table(pair_aux, "/history/pair_aux", pf, pc, 0, H5T_NATIVE_DOUBLE, h.pair_aux.data());
        }
        if (contents.wall_aux) {
            h.wall_aux.resize(wc);
            read_table(wall_aux, "/history/wall_aux", wf, wc, 0, H5T_NATIVE_DOUBLE, h.wall_aux.data());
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
    Handle file_space = space_handle(H5Dget_space(impl_->time.dset.get()));
    Handle mem_space = space_handle(H5Screate_simple(1, &count, nullptr));
    if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr) < 0 ||
        H5Dread(impl_->time.dset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, t.data()) <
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

const std::string& ResultsReader::path() const { return impl_->h5.path(); }

std::uint64_t ResultsReader::file_size_bytes() const {
    std::error_code ec;
    const auto size = std::filesystem::file_size(impl_->h5.path(), ec);
    return ec ? 0 : static_cast<std::uint64_t>(size);
}

const std::string& ResultsReader::kiesel_version() const { return impl_->kiesel_version; }
const std::string& ResultsReader::created() const { return impl_->created; }
const std::string& ResultsReader::scene_text() const { return impl_->scene_text; }
const std::string& ResultsReader::source_file() const { return impl_->source_file; }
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
const std::vector<int>& ResultsReader::material() const { return impl_->material; }
const std::vector<Material>& ResultsReader::materials() const { return impl_->materials; }
const std::vector<WallSpec>& ResultsReader::walls() const { return impl_->walls; }
const ResultsContents& ResultsReader::contents() const { return impl_->contents; }

}  // namespace kiesel::io
