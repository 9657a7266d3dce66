#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kiesel/core/frame.hpp"
#include "kiesel/core/scene.hpp"
#include "kiesel/io/results/results_contents.hpp"

namespace kiesel::io {

// How ResultsReader opens a file.
struct ResultsReadOptions {
    // In SWMR-read mode, HDF5 re-reads metadata whose checksum fails (it may
    // have raced a live writer), sleeping 1, 2, 4, ... ns in between; 24
    // attempts give a writer about 16 ms to finish. 1 = no retry: for tools
    // that read many damaged files (the fuzzer), where each retry is wasted.
    unsigned metadata_read_attempts = 24;
};

// Reads a results file written by ResultsWriter (docs/results-format.md).
//
// Opens read-only in SWMR-read mode, so it can open the file of a run that is
// still writing (or was killed) and, after refresh(), see frames added since.
// Static data (scene, materials, particles, walls) is read once on opening;
// frames are read on demand.
class ResultsReader {
public:
    // Throws InputError(path, 0, field, why) for a missing file, a file that is
    // not HDF5, not a Kiesel results file, of another format_version (format 1
    // files of older Kiesel versions included), missing a dataset or attribute
    // (named in `field`), or holding a variable-length string (which is never
    // read: docs/results-format.md).
    explicit ResultsReader(const std::string& path);
    ResultsReader(const std::string& path, const ResultsReadOptions& options);
    ResultsReader(const ResultsReader&) = delete;
    ResultsReader& operator=(const ResultsReader&) = delete;
    ResultsReader(ResultsReader&&) noexcept;
    ResultsReader& operator=(ResultsReader&&) noexcept;
    ~ResultsReader();

    // Re-reads the frame count: follows a run that is still writing.
    void refresh();

    // Number of complete frames (the length of /frames/time at the last
    // open or refresh).
    std::size_t frame_count() const;
    std::vector<double> times() const;  // s, one per frame
    // Throws std::out_of_range for k >= frame_count(). The optional data
    // (temperature, the history's pair_aux, wall_aux, pair_rolling and
    // wall_rolling; bond_state, bond_force and bond_strain, one per bond) is
    // filled where the file holds it (contents()) and left empty otherwise.
    Frame read_frame(std::size_t k) const;
    // The same with only the per-frame scalars (time, step, contact counts) and the /frames datasets named in
    // `datasets` ("position", "velocity", "wall_force", "bond_broken", ...: docs/results-format.md), and the contact
    // history only when it names "history": for analysers, which need a few arrays of large frames. The others are left
    // empty (walls and bond states default-valued).
    Frame read_frame(std::size_t k, const std::vector<std::string>& datasets) const;
    const ResultsContents& contents() const;  // the optional data the file holds
    // The collision records (/collisions) of the complete frames, in (end time, kind, i, j)
    // order; empty for files without them (contents().collisions false). collisions_between(a, b):
    // those written with frames a .. b - 1 (that ended after frame a - 1's time and by frame
    // b - 1's; a = 0: from the start). Contacts still open at a frame are in that frame's history
    // (ContactHistory::open_collisions).
    std::vector<CollisionRecord> collisions() const;
    std::vector<CollisionRecord> collisions_between(std::size_t after_frames, std::size_t frames) const;

    const std::string& path() const;
    std::uint64_t file_size_bytes() const;
    const std::string& kiesel_version() const;  // of the program that wrote the file
    const std::string& created() const;         // UTC, ISO 8601

    const std::string& scene_text() const;
    // The library files the scene read (name as the scene gives it, text; no path), in its order;
    // empty for scenes without libraries and files written before libraries existed.
    const std::vector<LibraryText>& libraries() const;
    const std::string& source_file() const;  // as typed: relative to the directory the run started in
    // The same made absolute when the run started; "" for a scene built in code and for files
    // written before this attribute existed (then only source_file() is known).
    const std::string& source_file_absolute() const;
    double time_step() const;      // s
    double end_time() const;       // s
    double save_interval() const;  // s
    Vec3 gravity() const;          // m/s^2
    std::uint64_t seed() const;
    const std::string& pp_model() const;
    const std::string& pw_model() const;

    std::size_t particle_count() const;
    std::size_t wall_count() const;
    const std::vector<double>& radius() const;          // m
    const std::vector<double>& contact_radius() const;  // m
    // s, when each particle enters the run (scenes with inflows); empty in files without it.
    const std::vector<double>& insert_time() const;
    const std::vector<int>& material() const;        // index into materials()
    const std::vector<Material>& materials() const;  // name, density, E, nu (no extra properties)
    // Initial meshes with name, material and rotation_center; the prescribed
    // velocity fields are not stored and come back zero.
    const std::vector<WallSpec>& walls() const;
    // The scene's solid bonds (/bonds), in Scene::bonds order: the bond index of
    // Frame::bond_state, bond_force and bond_strain. Empty (and contents().bonds
    // false) in files of scenes without bonds and in files written before bonds
    // were stored. Ids and material indices are as stored: check them with
    // static_data_problems (results_check.hpp) before indexing with them.
    std::size_t bond_count() const;
    const std::vector<BondSpec>& bonds() const;
    // The solid-bond models, their names joined by `+` (`elastic`); "" without bonds.
    const std::string& bond_model() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace kiesel::io
