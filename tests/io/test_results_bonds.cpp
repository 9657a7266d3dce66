// Solid bonds in the results file and the tools: the bond table and the per-frame bond arrays
// round-trip bit for bit, files without bonds (and files written before bonds were stored) still
// read, `file check` catches a damaged bond table or bond values, cut/thin/merge carry the bonds,
// resume compares the stored table with the scene, `info` counts bonds and broken bonds, and the
// VTK export writes one bond line per bond with its cell data.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/export/vtk_writer.hpp"
#include "kiesel/io/results/frame_interpolation.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_summary.hpp"
#include "kiesel/io/results/results_tools.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/run/resume.hpp"
#include "kiesel/run/run_summary.hpp"
#include "results_test_files.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"
#include "vtk_read.hpp"

namespace {

namespace fs = std::filesystem;
using kiesel::BondSpec;
using kiesel::BondState;
using kiesel::Frame;
using kiesel::InputError;
using kiesel::Scene;
using kiesel::Vec3;
using kiesel::io::CheckStatus;
using kiesel::io::ResultsReader;
using kiesel::io::ResultsWriter;
using kiesel::testing::attribute;
using kiesel::testing::contains;
using kiesel::testing::data_array;
using kiesel::testing::slurp;
using kiesel::testing::tool_frame;
using kiesel::testing::tool_scene;
using kiesel::testing::xml_problem;

// Four particles (tool_scene), three bonds 0-1, 1-2, 0-3 of distinct sizes and materials.
Scene bond_scene() {
    Scene s = tool_scene(4);
    s.bonds = {BondSpec{0, 1, 1e-3, 3e-3, 0}, BondSpec{1, 2, 1.5e-3, 5e-3, 1}, BondSpec{0, 3, 0.5e-3, 5e-3, 0}};
    s.solid_bond = {{"elastic", {}}};
    return s;
}

// tool_frame with every bond field a distinct value of (k, bond, component); bond 2 is broken
// from frame 1 on. Bond 1 holds the bit patterns that a careless copy would lose: -0 and the
// smallest subnormal.
Frame bond_frame(const Scene& scene, std::uint64_t k) {
    Frame f = tool_frame(scene, k);
    const double x = static_cast<double>(k);
    for (std::size_t b = 0; b < scene.bonds.size(); ++b) {
        const double y = static_cast<double>(b) + 1;
        BondState s;
        s.tangential_displacement = {1e-7 * x, -2e-7 * y, 3e-9};
        s.torsion_moment = {0, 0, 1e-5 * x * y};
        s.bending_moment = {-1e-6 * y, 2e-6 * x, 0};
        s.axis = {0.6, 0, -0.8};
        s.tangential_plastic = {1e-9 * y, 0, -1e-9 * x};
        s.normal_plastic_strain = 1e-4 * x + 1e-5 * y;
        s.model_state = 0.25 * y;
        s.broken = static_cast<std::uint8_t>(b == 2 && k >= 1);
        if (b == 1) {
            s.tangential_plastic.y = -0.0;
            s.model_state = std::numeric_limits<double>::denorm_min();
        }
        f.bond_state.push_back(s);
        f.bond_force.push_back(s.broken ? Vec3{} : Vec3{0.1 * y, -0.2 * x, 0.3 * (x + y)});
        f.bond_strain.push_back(s.broken ? 0.0 : 1e-3 * (x - y));
    }
    return f;
}

// Frames `first` .. `last` of bond_frame, with a contact history (resume and merge need one).
std::string write_bond_file(const std::string& path, const Scene& scene, std::uint64_t first, std::uint64_t last) {
    ResultsWriter w(path, scene);
    for (std::uint64_t k = first; k <= last; ++k) {
        Frame f = bond_frame(scene, k);
        f.history.valid = true;  // no contacts: none counted
        f.history.skin_factor = 0.5;
        f.contacts_pp = f.contacts_pw = 0;
        w.write_frame(f);
    }
    w.close();
    return path;
}

bool same_bits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

// Every field of the two states bit for bit; names the first that differs.
std::string bond_state_difference(const BondState& a, const BondState& b) {
#define KIESEL_FIELD(name) \
    if (!same_bits(&a.name, &b.name, sizeof a.name)) return #name;
    KIESEL_FIELD(tangential_displacement)
    KIESEL_FIELD(torsion_moment)
    KIESEL_FIELD(bending_moment)
    KIESEL_FIELD(axis)
    KIESEL_FIELD(tangential_plastic)
    KIESEL_FIELD(normal_plastic_strain)
    KIESEL_FIELD(model_state)
    KIESEL_FIELD(broken)
#undef KIESEL_FIELD
    return "";
}

void expect_same_bonds(const Frame& got, const Frame& want) {
    ASSERT_EQ(got.bond_state.size(), want.bond_state.size());
    ASSERT_EQ(got.bond_force.size(), want.bond_force.size());
    ASSERT_EQ(got.bond_strain.size(), want.bond_strain.size());
    for (std::size_t b = 0; b < want.bond_state.size(); ++b) {
        EXPECT_EQ(bond_state_difference(got.bond_state[b], want.bond_state[b]), "") << "bond " << b;
        EXPECT_TRUE(same_bits(&got.bond_force[b], &want.bond_force[b], sizeof(Vec3))) << "bond " << b;
        EXPECT_TRUE(same_bits(&got.bond_strain[b], &want.bond_strain[b], sizeof(double))) << "bond " << b;
    }
}

void expect_same_table(const std::vector<BondSpec>& got, const std::vector<BondSpec>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t b = 0; b < want.size(); ++b) {
        EXPECT_EQ(got[b].i, want[b].i) << b;
        EXPECT_EQ(got[b].j, want[b].j) << b;
        EXPECT_TRUE(same_bits(&got[b].diameter, &want[b].diameter, sizeof(double))) << b;
        EXPECT_TRUE(same_bits(&got[b].initial_length, &want[b].initial_length, sizeof(double))) << b;
        EXPECT_EQ(got[b].material, want[b].material) << b;
    }
}

// ---- Damage written by hand with the HDF5 C API ----

// Overwrites the elements [start, start + count) (row-major, of a dataset of rank <= 3) of
// `dataset` with `values` of HDF5 memory type `type`; HDF5 recomputes the chunk's checksum, so only
// Kiesel's own checks can find the damage.
void overwrite(const std::string& file, const char* dataset, const std::vector<hsize_t>& start,
               const std::vector<hsize_t>& count, hid_t type, const void* values) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
    ASSERT_GE(d, 0) << dataset;
    const hid_t space = H5Dget_space(d);
    hsize_t n = 1;
    for (hsize_t c : count) n *= c;
    const hid_t mem = H5Screate_simple(1, &n, nullptr);
    EXPECT_GE(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), 0);
    EXPECT_GE(H5Dwrite(d, type, mem, space, H5P_DEFAULT, values), 0);
    H5Sclose(mem);
    H5Sclose(space);
    H5Dclose(d);
    EXPECT_GE(H5Fclose(f), 0);
}

// Replaces `dataset` by a 1-D float64 dataset of `values` (another length than the table's).
void replace_with(const std::string& file, const char* dataset, const std::vector<double>& values) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    EXPECT_GE(H5Ldelete(f, dataset, H5P_DEFAULT), 0);
    const hsize_t n = values.size();
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(f, dataset, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    H5Dclose(d);
    H5Sclose(space);
    EXPECT_GE(H5Fclose(f), 0);
}

bool link_exists(const std::string& file, const char* path) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return false;
    const htri_t e = H5Lexists(f, path, H5P_DEFAULT);
    H5Fclose(f);
    return e > 0;
}

// Whether `dataset` has the Fletcher-32 filter (the crash-safety design: every chunked dataset).
bool has_checksum(const std::string& file, const char* dataset) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
    const hid_t dcpl = H5Dget_create_plist(d);
    unsigned flags = 0;
    std::size_t n = 0;
    const bool yes = H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &n, nullptr, 0, nullptr, nullptr) >= 0;
    H5Pclose(dcpl);
    H5Dclose(d);
    H5Fclose(f);
    return yes;
}

std::string problems_text(const kiesel::io::CheckReport& r) {
    std::string s;
    for (const std::string& p : r.problems) s += p + "\n";
    return s;
}

constexpr const char* kBondDatasets[] = {"/frames/bond_force",
                                         "/frames/bond_strain",
                                         "/frames/bond_tangential_displacement",
                                         "/frames/bond_torsion_moment",
                                         "/frames/bond_bending_moment",
                                         "/frames/bond_axis",
                                         "/frames/bond_tangential_plastic",
                                         "/frames/bond_normal_plastic_strain",
                                         "/frames/bond_model_state",
                                         "/frames/bond_broken",
                                         "/bonds/ids",
                                         "/bonds/diameter",
                                         "/bonds/initial_length",
                                         "/bonds/material"};

class ResultsBondsTest : public kiesel::testing::TempDirTest {
protected:
    ResultsBondsTest() : TempDirTest("bonds") {}
    // The helpers above probe links that may be missing: no HDF5 error stacks on stderr.
    void SetUp() override {
        TempDirTest::SetUp();
        H5Eget_auto2(H5E_DEFAULT, &print_, &print_data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    void TearDown() override {
        H5Eset_auto2(H5E_DEFAULT, print_, print_data_);
        TempDirTest::TearDown();
    }

private:
    H5E_auto2_t print_ = nullptr;
    void* print_data_ = nullptr;
};

TEST_F(ResultsBondsTest, TableAndFramesRoundTripBitForBit) {
    const Scene scene = bond_scene();
    const std::string p = write_bond_file(path("run.h5"), scene, 0, 2);
    for (const char* d : kBondDatasets) {
        EXPECT_TRUE(link_exists(p, d)) << d;
        EXPECT_TRUE(has_checksum(p, d)) << d;
    }
    const ResultsReader r(p);
    EXPECT_TRUE(r.contents().bonds);
    EXPECT_EQ(r.bond_count(), 3u);
    EXPECT_EQ(r.bond_model(), "elastic");
    expect_same_table(r.bonds(), scene.bonds);
    ASSERT_EQ(r.frame_count(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        const Frame f = r.read_frame(k);
        expect_same_bonds(f, bond_frame(scene, k));
        EXPECT_EQ(f.broken_bond_count(), k >= 1 ? 1u : 0u);
        // The particle state is unchanged by the bond rows.
        EXPECT_EQ(f.position, bond_frame(scene, k).position);
    }
    // Frames read out of order (random access per frame) are the same.
    expect_same_bonds(r.read_frame(1), bond_frame(scene, 1));

    const auto report = kiesel::io::check_results(p);
    EXPECT_EQ(report.status, CheckStatus::Ok) << report.text();
    EXPECT_TRUE(contains(report.text(), "4 particles, 1 wall, 2 materials, 3 bonds; with bonds")) << report.text();
}

TEST_F(ResultsBondsTest, WriterRefusesBondArraysThatDoNotFitTheScene) {
    const Scene scene = bond_scene();
    ResultsWriter w(path("run.h5"), scene);
    EXPECT_TRUE(w.contents().bonds);  // set from the scene
    for (const char* field : {"bond_state", "bond_force", "bond_strain"}) {
        Frame f = bond_frame(scene, 0);
        if (std::string(field) == "bond_state") f.bond_state.pop_back();
        if (std::string(field) == "bond_force") f.bond_force.clear();
        if (std::string(field) == "bond_strain") f.bond_strain.push_back(0);
        try {
            w.write_frame(f);
            ADD_FAILURE() << field << ": expected std::invalid_argument";
        } catch (const std::invalid_argument& e) {
            EXPECT_TRUE(contains(e.what(), std::string("'") + field + "'")) << e.what();
        }
    }
    EXPECT_EQ(w.frames_written(), 0u);
    w.close();

    // A scene without bonds: no bond data is accepted (it would be lost), and none is asked for
    // even when the caller's contents say bonds.
    const Scene plain = tool_scene(4);
    kiesel::io::ResultsContents contents;
    contents.bonds = true;
    ResultsWriter v(path("plain.h5"), plain, contents);
    EXPECT_FALSE(v.contents().bonds);
    Frame f = tool_frame(plain, 0);
    f.bond_strain = {0.1};
    EXPECT_THROW(v.write_frame(f), std::invalid_argument);
    v.write_frame(tool_frame(plain, 0));
    v.close();
}

// A file without bonds holds none of the bond datasets, so it is laid out as the files written
// before bonds were stored; such a file (tests/data/format2_before_bonds.h5, written by Kiesel at
// 0390446: two particles falling on a floor, 3 frames) reads with empty bond arrays and checks OK.
TEST_F(ResultsBondsTest, FilesWithoutBondsAndOlderFilesStillRead) {
    const Scene plain = tool_scene(3);
    kiesel::testing::write_tool_file(path("plain.h5"), plain, 2);
    EXPECT_FALSE(link_exists(path("plain.h5"), "/bonds"));
    for (const char* d : kBondDatasets) EXPECT_FALSE(link_exists(path("plain.h5"), d)) << d;

    const std::string old = std::string(KIESEL_TEST_DATA_DIR) + "/format2_before_bonds.h5";
    for (const std::string& p : {path("plain.h5"), old}) {
        SCOPED_TRACE(p);
        const ResultsReader r(p);
        EXPECT_FALSE(r.contents().bonds);
        EXPECT_EQ(r.bond_count(), 0u);
        EXPECT_EQ(r.bond_model(), "");
        ASSERT_GE(r.frame_count(), 2u);
        const Frame f = r.read_frame(r.frame_count() - 1);
        EXPECT_TRUE(f.bond_state.empty());
        EXPECT_TRUE(f.bond_force.empty());
        EXPECT_TRUE(f.bond_strain.empty());
        EXPECT_FALSE(f.position.empty());
        const auto report = kiesel::io::check_results(p);
        EXPECT_EQ(report.status, CheckStatus::Ok) << report.text();
        EXPECT_FALSE(contains(kiesel::io::summarize_results(r), "Bonds:"));
    }
    const ResultsReader r(old);
    EXPECT_EQ(r.particle_count(), 2u);
    EXPECT_EQ(r.frame_count(), 3u);
    EXPECT_EQ(r.kiesel_version(), "0.1.0");
}

TEST_F(ResultsBondsTest, CheckFindsADamagedBondTable) {
    const Scene scene = bond_scene();
    struct Case {
        const char* what;
        const char* dataset;
        std::vector<hsize_t> start, count;
        std::vector<std::uint32_t> u32;
        std::vector<double> f64;
        const char* expected;
    };
    const std::vector<Case> cases = {
        {"an id out of range", "/bonds/ids", {1, 1}, {1, 1}, {99}, {}, "/bonds/ids: bond 1 joins particles 1 and 99"},
        {"ids in the wrong order",
         "/bonds/ids",
         {0, 0},
         {1, 2},
         {2, 1},
         {},
         "/bonds/ids: bond 0 joins particles 2 and 1"},
        {"an id past INT_MAX", "/bonds/ids", {2, 0}, {1, 1}, {0xffffffffu}, {}, "bond 2 joins particles 2147483647"},
        {"a zero diameter", "/bonds/diameter", {0}, {1}, {}, {0.0}, "/bonds/diameter: bond 0 has diameter 0 m"},
        {"a NaN length", "/bonds/initial_length", {2}, {1}, {}, {std::nan("")}, "bond 2 has initial length nan m"},
        {"a material out of range", "/bonds/material", {1}, {1}, {7}, {}, "/bonds/material: bond 1 has material 7"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        const std::string p = write_bond_file(path("damaged.h5"), scene, 0, 1);
        if (!c.u32.empty()) overwrite(p, c.dataset, c.start, c.count, H5T_NATIVE_UINT32, c.u32.data());
        if (!c.f64.empty()) overwrite(p, c.dataset, c.start, c.count, H5T_NATIVE_DOUBLE, c.f64.data());
        const auto report = kiesel::io::check_results(p);
        EXPECT_EQ(report.status, CheckStatus::Damaged);
        EXPECT_TRUE(contains(problems_text(report), c.expected)) << report.text();
        // info and export refuse it before indexing particles with it.
        const ResultsReader r(p);
        try {
            kiesel::io::require_valid_static_data(r);
            ADD_FAILURE() << "expected InputError";
        } catch (const InputError& e) {
            EXPECT_TRUE(contains(e.field(), "/bonds/")) << e.what();
        }
        EXPECT_THROW(kiesel::io::export_vtk(r, path("vtk")), InputError);
    }

    // A table whose datasets differ in length, and per-frame rows of another bond count, are
    // refused by the reader; check reports that.
    const std::string p = write_bond_file(path("short.h5"), scene, 0, 1);
    replace_with(p, "/bonds/diameter", {1e-3, 1e-3});
    const auto report = kiesel::io::check_results(p);
    EXPECT_EQ(report.status, CheckStatus::Damaged);
    EXPECT_TRUE(contains(problems_text(report), "'/bonds': its datasets differ in length")) << report.text();
}

TEST_F(ResultsBondsTest, CheckFindsBadBondValues) {
    const Scene scene = bond_scene();
    const std::uint8_t two = 2;
    const double nan = std::nan("");
    {
        const std::string p = write_bond_file(path("flag.h5"), scene, 0, 2);
        overwrite(p, "/frames/bond_broken", {1, 0}, {1, 1}, H5T_NATIVE_UINT8, &two);
        const auto report = kiesel::io::check_results(p);
        EXPECT_EQ(report.status, CheckStatus::Damaged);
        EXPECT_TRUE(contains(problems_text(report),
                             "frame 1 (t = 0.0015 s): 1 bond_broken flag neither 0 nor 1 "
                             "(first: bond 0, value 2)"))
            << report.text();
    }
    for (const char* dataset : {"/frames/bond_force", "/frames/bond_tangential_plastic", "/frames/bond_axis"}) {
        SCOPED_TRACE(dataset);
        const std::string p = write_bond_file(path("nan.h5"), scene, 0, 2);
        overwrite(p, dataset, {2, 1, 2}, {1, 1, 1}, H5T_NATIVE_DOUBLE, &nan);
        const auto report = kiesel::io::check_results(p);
        EXPECT_EQ(report.status, CheckStatus::Damaged);
        const std::string name = std::string(dataset).substr(std::strlen("/frames/"));
        EXPECT_TRUE(
            contains(problems_text(report), "frame 2 (t = 0.003 s): 1 non-finite " + name + " value (first: bond 1)"))
            << report.text();
    }
    for (const char* dataset : {"/frames/bond_strain", "/frames/bond_model_state"}) {
        SCOPED_TRACE(dataset);
        const std::string p = write_bond_file(path("nan.h5"), scene, 0, 2);
        overwrite(p, dataset, {0, 2}, {1, 1}, H5T_NATIVE_DOUBLE, &nan);
        const auto report = kiesel::io::check_results(p);
        EXPECT_EQ(report.status, CheckStatus::Damaged);
        EXPECT_TRUE(contains(problems_text(report), "(first: bond 2)")) << report.text();
    }
}

TEST_F(ResultsBondsTest, CutThinAndMergeKeepTheBonds) {
    const Scene scene = bond_scene();
    const std::string all = write_bond_file(path("all.h5"), scene, 0, 5);
    // Frame k is at t = 300 k dt = k 1.5 ms.
    kiesel::io::cut_results(all, path("cut.h5"), 1.5e-3, 4.5e-3);
    kiesel::io::thin_results(all, path("thin.h5"), 2);
    {
        const ResultsReader cut(path("cut.h5"));
        EXPECT_TRUE(cut.contents().bonds);
        EXPECT_EQ(cut.bond_model(), "elastic");
        expect_same_table(cut.bonds(), scene.bonds);
        ASSERT_EQ(cut.frame_count(), 3u);
        for (std::size_t k = 0; k < 3; ++k) expect_same_bonds(cut.read_frame(k), bond_frame(scene, k + 1));
        const ResultsReader thin(path("thin.h5"));
        expect_same_table(thin.bonds(), scene.bonds);
        ASSERT_EQ(thin.frame_count(), 4u);  // 0, 2, 4 and the last, 5
        expect_same_bonds(thin.read_frame(3), bond_frame(scene, 5));
    }

    // A run (frames 0 .. 3) and its continuation from frame 3 (frames 3 .. 5) give all frames.
    const std::string a = write_bond_file(path("a.h5"), scene, 0, 3);
    const std::string b = write_bond_file(path("b.h5"), scene, 3, 5);
    kiesel::io::merge_results(a, b, path("merged.h5"));
    const ResultsReader merged(path("merged.h5"));
    expect_same_table(merged.bonds(), scene.bonds);
    ASSERT_EQ(merged.frame_count(), 6u);
    for (std::size_t k = 0; k < 6; ++k) expect_same_bonds(merged.read_frame(k), bond_frame(scene, k));
    EXPECT_EQ(kiesel::io::check_results(path("merged.h5")).status, CheckStatus::Ok);

    auto merge_refused = [&](const std::string& second, const std::string& expected) {
        try {
            kiesel::io::merge_results(a, second, path("out.h5"));
            ADD_FAILURE() << "expected InputError for " << second;
        } catch (const InputError& e) {
            EXPECT_TRUE(contains(e.what(), expected)) << e.what();
        }
    };
    // Another bond table: another scene.
    Scene other = scene;
    other.bonds[1].diameter *= 1 + 1e-15;
    merge_refused(write_bond_file(path("other.h5"), other, 3, 5), "the scenes differ (bond 1 differs)");
    Scene fewer = scene;
    fewer.bonds.pop_back();
    {
        ResultsWriter w(path("fewer.h5"), fewer);
        Frame f = bond_frame(fewer, 3);
        w.write_frame(f);
        w.close();
    }
    merge_refused(path("fewer.h5"), "the scenes differ (3 bonds against 2)");
    // The same bonds, but the continuation starts from another bond state: another run.
    {
        ResultsWriter w(path("moved.h5"), scene);
        Frame f = bond_frame(scene, 3);
        f.history.valid = true;
        f.bond_state[2].broken = 0;
        w.write_frame(f);
        w.close();
    }
    merge_refused(path("moved.h5"), "bond 2's state differs");
}

// Between saved frames (the GUI's display): force and strain interpolated, the state the nearer
// frame's; exactly at a saved time the saved frame.
TEST_F(ResultsBondsTest, InterpolationCarriesTheBonds) {
    const Scene scene = bond_scene();
    const ResultsReader r(write_bond_file(path("run.h5"), scene, 0, 1));
    const Frame a = bond_frame(scene, 0), b = bond_frame(scene, 1);
    expect_same_bonds(kiesel::io::interpolate_frame(r, b.time), b);
    // A quarter of the way (s = 0.25): bond 0's force x 0.1 both times, y -0.2 x: -0.05; strain
    // 1e-3 (x - 1): -1e-3 + 0.25e-3 = -0.75e-3; to 1e-17 for the rounding of a + s (b - a).
    const Frame f = kiesel::io::interpolate_frame(r, a.time + 0.25 * (b.time - a.time));
    ASSERT_EQ(f.bond_force.size(), 3u);
    EXPECT_NEAR(f.bond_force[0].x, 0.1, 1e-17);
    EXPECT_NEAR(f.bond_force[0].y, -0.05, 1e-17);
    EXPECT_NEAR(f.bond_strain[0], -0.75e-3, 1e-17);
    ASSERT_EQ(f.bond_state.size(), 3u);
    EXPECT_EQ(bond_state_difference(f.bond_state[2], a.bond_state[2]), "");  // the nearer, unbroken
    EXPECT_EQ(f.broken_bond_count(), 0u);
    EXPECT_EQ(kiesel::io::interpolate_frame(r, a.time + 0.75 * (b.time - a.time)).broken_bond_count(), 1u);
}

// kiesel run --resume: the scene's bonds must be those stored; the frame carries the bond state.
TEST_F(ResultsBondsTest, ResumeComparesTheBondTable) {
    const std::string text = R"(simulation: {time_step: 5.0e-6, end_time: 1.0e-3, save_interval: 5.0e-4}
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3,
     properties: {tensile_strength: 1.0e6, shear_strength: 1.0e6}}
particles:
  - lattice: {material: glass, radius: 1.0e-3, origin: [0, 0, 1.0e-3], spacing: 2.0e-3, count: [3, 1, 1]}
bonds:
  - list: {material: glass, diameter: 1.0e-3, items: [{particles: [0, 1]}, {particles: [1, 2]}]}
)";
    std::ofstream(path("bonded.yaml")) << text;
    const Scene scene = kiesel::io::read_scene(path("bonded.yaml"));
    ASSERT_EQ(scene.bonds.size(), 2u);
    auto write = [&](const std::string& name, const Scene& s) {
        ResultsWriter w(path(name), s);
        Frame f = bond_frame(s, 1);
        f.history.valid = true;
        w.write_frame(f);
        w.close();
        return path(name);
    };
    const kiesel::run::ResumePoint point = kiesel::run::load_resume_point(write("ok.h5", scene));
    expect_same_table(point.scene.bonds, scene.bonds);
    expect_same_bonds(point.frame, bond_frame(scene, 1));

    auto refused = [&](const Scene& stored, const std::string& expected) {
        try {
            kiesel::run::load_resume_point(write("bad.h5", stored));
            ADD_FAILURE() << "expected InputError";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), "/bonds");
            EXPECT_TRUE(contains(e.what(), expected)) << e.what();
        }
    };
    // The stored scene text reads as `scene`; the file's table is another one.
    Scene wider = scene;
    wider.bonds[1].diameter = std::nextafter(wider.bonds[1].diameter, 1.0);  // one ulp: bit for bit
    refused(wider, "bond 1: its diameter is now 0.001 m, the run used 0.0010000000000000002 m");
    Scene longer = scene;
    longer.bonds[0].initial_length *= 2;
    refused(longer, "bond 0: its initial length is now");
    Scene rewired = scene;
    rewired.bonds[1].i = 0;
    refused(rewired, "bond 1: joins particles 1 and 2 now, the run's joined 0 and 2");
    Scene fewer = scene;
    fewer.bonds.pop_back();
    refused(fewer, "the stored scene now gives 2 bonds, the file has 1");
    Scene none = scene;
    none.bonds.clear();
    refused(none, "the file holds no bond table");
}

TEST_F(ResultsBondsTest, SummariesCountBondsAndBrokenBonds) {
    const Scene scene = bond_scene();
    const std::string p = write_bond_file(path("run.h5"), scene, 0, 2);
    const ResultsReader r(p);
    const std::string text = kiesel::io::summarize_results(r);
    EXPECT_TRUE(contains(text, "Bonds:          3 (diameter 0.0005 .. 0.0015 m), model elastic\n")) << text;
    EXPECT_TRUE(contains(text, "  bonds:        1 of 3 broken\n")) << text;
    EXPECT_TRUE(contains(text, "Optional data:  bonds\n")) << text;

    // The CLI prints the same (on a file written by the writer: exactly known values; a run's file
    // is RunInfoCheckAndResumeOfABondedScene's).
    const auto info = kiesel::testing::run_kiesel("info run.h5", dir_);
    ASSERT_EQ(info.code, 0) << info.out << info.err;
    EXPECT_TRUE(contains(info.out, "Bonds:          3")) << info.out;
    EXPECT_TRUE(contains(info.out, "  bonds:        1 of 3 broken")) << info.out;
    const auto check = kiesel::testing::run_kiesel("file check run.h5", dir_);
    EXPECT_EQ(check.code, 0) << check.out;
    EXPECT_TRUE(contains(check.out, "3 bonds")) << check.out;
    const auto exported = kiesel::testing::run_kiesel("export vtk run.h5 vtk", dir_);
    ASSERT_EQ(exported.code, 0) << exported.out << exported.err;
    // 3 frames: particles, walls and bonds files per frame, and three .pvd series.
    EXPECT_TRUE(contains(exported.out, "Wrote 12 files for 3 frames to vtk")) << exported.out;
    EXPECT_TRUE(contains(exported.out, "vtk/bonds.pvd")) << exported.out;

    // The run summary's counts.
    kiesel::run::RunSummary s;
    s.bonds = 54;
    s.broken_bonds = 3;
    EXPECT_TRUE(contains(kiesel::run::summary_json(s), "  \"bonds\": 54,\n  \"broken_bonds\": 3,\n"));
    EXPECT_TRUE(contains(kiesel::run::summary_text(s), "  bonds            3 of 54 broken\n"));
    EXPECT_FALSE(contains(kiesel::run::summary_text(kiesel::run::RunSummary{}), "bonds"));
}

TEST_F(ResultsBondsTest, VtkExportWritesOneLinePerBond) {
    const Scene scene = bond_scene();
    const ResultsReader r(write_bond_file(path("run.h5"), scene, 0, 1));
    const fs::path out = dir_ / "vtk";
    kiesel::io::export_vtk(r, out.string());

    const Frame f = bond_frame(scene, 1);
    const std::string xml = slurp(out / "bonds_000001.vtp");
    EXPECT_EQ(xml_problem(xml), "");
    EXPECT_EQ(attribute(xml, "NumberOfPoints"), "4");  // the particle centres
    EXPECT_EQ(attribute(xml, "NumberOfLines"), "3");
    EXPECT_EQ(attribute(xml, "NumberOfVerts"), "0");
    const auto points = data_array<double>(xml, "position");
    ASSERT_EQ(points.size(), 12u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(points[3 * i], f.position[i].x) << i;
    EXPECT_EQ(data_array<std::int64_t>(xml, "connectivity"), (std::vector<std::int64_t>{0, 1, 1, 2, 0, 3}));
    EXPECT_EQ(data_array<std::int64_t>(xml, "offsets"), (std::vector<std::int64_t>{2, 4, 6}));
    EXPECT_EQ(data_array<std::int64_t>(xml, "id"), (std::vector<std::int64_t>{0, 1, 2}));
    EXPECT_EQ(data_array<std::int32_t>(xml, "material"), (std::vector<std::int32_t>{0, 1, 0}));
    EXPECT_EQ(data_array<double>(xml, "diameter"), (std::vector<double>{1e-3, 1.5e-3, 0.5e-3}));
    EXPECT_EQ(data_array<std::uint8_t>(xml, "broken"), (std::vector<std::uint8_t>{0, 0, 1}));
    // Frame 1 (x = 1), bond b (y = b + 1): force (0.1 y, -0.2, 0.3 (1 + y)), strain 1e-3 (1 - y);
    // bond 2 is broken: force and strain 0.
    const auto force = data_array<double>(xml, "force");
    ASSERT_EQ(force.size(), 9u);
    EXPECT_EQ(force[0], 0.1);
    EXPECT_EQ(force[4], -0.2);
    EXPECT_EQ(force[5], 0.3 * 3);
    EXPECT_EQ(force[6], 0.0);
    const auto strain = data_array<double>(xml, "strain");
    EXPECT_EQ(strain, (std::vector<double>{0.0, 1e-3 * -1.0, 0.0}));
    // normal_force = -F . axis with axis (0.6, 0, -0.8): bond 0: -(0.1 0.6 - 0.6 0.8) = 0.42 N
    // (tension), bond 1: -(0.2 0.6 - 0.9 0.8) = 0.6 N; to 1e-15 N for the rounding of the product.
    const auto normal = data_array<double>(xml, "normal_force");
    ASSERT_EQ(normal.size(), 3u);
    EXPECT_NEAR(normal[0], 0.42, 1e-15);
    EXPECT_NEAR(normal[1], 0.6, 1e-15);
    EXPECT_EQ(normal[2], 0.0);

    // The particle files keep their arrays; the series lists the bond files.
    const std::string particles = slurp(out / "particles_000001.vtp");
    for (const char* name : {"radius", "velocity", "force", "orientation", "active"})
        EXPECT_TRUE(contains(particles, std::string("Name=\"") + name + "\"")) << name;
    const std::string pvd = slurp(out / "bonds.pvd");
    EXPECT_EQ(xml_problem(pvd), "");
    EXPECT_TRUE(contains(pvd, "file=\"bonds_000000.vtp\"")) << pvd;
    EXPECT_TRUE(contains(pvd, "file=\"bonds_000001.vtp\"")) << pvd;

    // A file without bonds gets no bond files.
    const Scene plain = tool_scene(3);
    kiesel::testing::write_tool_file(path("plain.h5"), plain, 1);
    kiesel::io::export_vtk(ResultsReader(path("plain.h5")), (dir_ / "plain").string());
    EXPECT_FALSE(fs::exists(dir_ / "plain" / "bonds.pvd"));
    EXPECT_FALSE(fs::exists(dir_ / "plain" / "bonds_000000.vtp"));
    EXPECT_TRUE(fs::exists(dir_ / "plain" / "particles.pvd"));
}

// VTK's own reader, where /usr/bin/python3 has the vtk module (Debian python3-vtk9).
TEST_F(ResultsBondsTest, VtkReaderReadsTheBondFile) {
    if (std::system("/usr/bin/python3 -c 'import vtk' 2>/dev/null") != 0)
        GTEST_SKIP() << "/usr/bin/python3 without the vtk module";
    const ResultsReader r(write_bond_file(path("run.h5"), bond_scene(), 0, 1));
    kiesel::io::export_vtk(r, (dir_ / "vtk").string());
    std::ofstream(dir_ / "check.py") << R"(import sys, vtk
from vtk.util.numpy_support import vtk_to_numpy
r = vtk.vtkXMLPolyDataReader()
r.SetFileName(sys.argv[1] + '/bonds_000001.vtp')
r.Update()
assert r.GetErrorCode() == 0
b = r.GetOutput()
assert b.GetNumberOfPoints() == 4 and b.GetNumberOfLines() == 3, (b.GetNumberOfPoints(), b.GetNumberOfLines())
cd = b.GetCellData()
assert list(vtk_to_numpy(cd.GetArray('broken'))) == [0, 0, 1]
assert cd.GetArray('force').GetNumberOfComponents() == 3
assert abs(cd.GetArray('normal_force').GetValue(0) - 0.42) < 1e-15
ids = vtk.vtkIdList()
b.GetCellPoints(2, ids)
assert (ids.GetId(0), ids.GetId(1)) == (0, 3)
)";
    const std::string cmd =
        "/usr/bin/python3 " + (dir_ / "check.py").string() + " " + (dir_ / "vtk").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
}

// The results fuzzer's seed with bonds (fuzz/corpus/results/bonds.h5, written by
// scripts/make_results_seeds.sh through KIESEL_WRITE_FUZZ_SEED): every bond field set, one bond broken.
TEST_F(ResultsBondsTest, FuzzSeed) {
    const char* seed = std::getenv("KIESEL_WRITE_FUZZ_SEED");
    const std::string file = seed && *seed ? std::string(seed) : path("bonds.h5");
    Scene scene = bond_scene();
    scene.source_text = "# bonds: tool_scene(4) with 3 bonds, one broken from frame 1 on\n";
    write_bond_file(file, scene, 0, 2);
    const ResultsReader r(file);
    EXPECT_EQ(r.bond_count(), 3u);
    EXPECT_EQ(r.frame_count(), 3u);
    EXPECT_EQ(kiesel::io::check_results(file).status, CheckStatus::Ok);
}

// End to end through `kiesel`: a run of a bonded scene, its counts in the summary, info and check,
// and a run resumed from a cut of its file continues the bonds bit for bit (the bond state comes
// from the file).
TEST_F(ResultsBondsTest, RunInfoCheckAndResumeOfABondedScene) {
    // Bond 0-1 is stretched 5 % (L0 = 2 mm at 2.1 mm): sigma = E eps = 1e8 0.05 = 5 MPa > the
    // tensile strength 1 MPa, so it breaks in the first step. Bond 1-2 is unstrained and particle 2
    // moves sideways at 1 cm/s: after 200 steps of 1 us, xi = 2 um, tau = G xi / L0 = 4e7 2e-6 /
    // 2.1e-3 = 3.8e4 Pa, and the bending stress stays as far below the strengths: it holds.
    std::ofstream(path("bonded.yaml")) << R"(simulation: {time_step: 1.0e-6, end_time: 2.0e-4, save_interval: 5.0e-5}
materials:
  - {name: glass, density: 2500, youngs_modulus: 5.0e7, poisson_ratio: 0.3}
  - {name: glue, density: 1000, youngs_modulus: 1.0e8, poisson_ratio: 0.25,
     properties: {tensile_strength: 1.0e6, shear_strength: 5.0e5}}
gravity: [0, 0, 0]
particles:
  - list:
      material: glass
      radius: 1.0e-3
      items:
        - {position: [0, 0, 0]}
        - {position: [2.1e-3, 0, 0]}
        - {position: [4.2e-3, 0, 0], velocity: [0, 0.01, 0]}
bonds:
  - list:
      material: glue
      diameter: 1.0e-4
      items:
        - {particles: [0, 1], initial_length: 2.0e-3}
        - {particles: [1, 2]}
)";
    const auto run = kiesel::testing::run_kiesel("run bonded.yaml -o whole.h5 --summary-json s.json", dir_);
    ASSERT_EQ(run.code, 0) << run.out << run.err;
    EXPECT_TRUE(contains(run.out, "  bonds            1 of 2 broken\n")) << run.out;
    const std::string json = kiesel::testing::read_text(dir_ / "s.json");
    EXPECT_TRUE(contains(json, "\"bonds\": 2,\n  \"broken_bonds\": 1,\n")) << json;

    const auto info = kiesel::testing::run_kiesel("info whole.h5", dir_);
    ASSERT_EQ(info.code, 0) << info.out << info.err;
    EXPECT_TRUE(contains(info.out, "Bonds:          2 (diameter 0.0001 .. 0.0001 m), model elastic\n")) << info.out;
    EXPECT_TRUE(contains(info.out, "  bonds:        1 of 2 broken\n")) << info.out;
    const auto check = kiesel::testing::run_kiesel("file check whole.h5", dir_);
    EXPECT_EQ(check.code, 0) << check.out;
    EXPECT_TRUE(contains(check.out, "3 particles, 0 walls, 2 materials, 2 bonds")) << check.out;

    const ResultsReader whole(path("whole.h5"));
    ASSERT_EQ(whole.frame_count(), 5u);  // t = 0, 50, 100, 150, 200 us
    const Frame end = whole.read_frame(4);
    ASSERT_EQ(end.bond_state.size(), 2u);
    EXPECT_EQ(end.bond_state[0].broken, 1);
    EXPECT_EQ(end.bond_state[1].broken, 0);
    EXPECT_NE(end.bond_state[1].tangential_displacement.y, 0.0);  // loaded: something to compare
    EXPECT_EQ(end.bond_force[0], Vec3{});                         // a broken bond acts no more

    // Resumed from t = 100 us (a cut of the file): the same end state, bit for bit.
    ASSERT_EQ(kiesel::testing::run_kiesel("file cut whole.h5 --to 1.0e-4 -o part.h5", dir_).code, 0);
    const auto resumed = kiesel::testing::run_kiesel("run --resume part.h5 -o rest.h5 -q", dir_);
    ASSERT_EQ(resumed.code, 0) << resumed.out << resumed.err;
    const ResultsReader rest(path("rest.h5"));
    ASSERT_EQ(rest.frame_count(), 3u);  // 100 (the resumed state), 150, 200 us
    const Frame again = rest.read_frame(2);
    EXPECT_EQ(again.step, end.step);
    EXPECT_EQ(again.position, end.position);
    expect_same_bonds(again, end);

    // The run and its continuation merge into one file that checks OK.
    ASSERT_EQ(kiesel::testing::run_kiesel("file merge part.h5 rest.h5 -o merged.h5", dir_).code, 0);
    EXPECT_EQ(kiesel::testing::run_kiesel("file check merged.h5", dir_).code, 0);
}

}  // namespace
