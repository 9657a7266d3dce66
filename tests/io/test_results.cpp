// Results file (HDF5, SWMR): exact round trip, empty scenes, bad files,
// survival of SIGKILL, following a live writer, and readability by h5py.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/results/results_summary.hpp"
#include "kiesel/io/results/results_writer.hpp"
#include "support/same_bits.hpp"

namespace {

using kiesel::Frame;
using kiesel::InputError;
using kiesel::Quat;
using kiesel::Scene;
using kiesel::Vec3;
using kiesel::io::ResultsReader;
using kiesel::io::ResultsWriter;

namespace fs = std::filesystem;

Scene make_scene() {
    Scene s;
    s.source_file = "scenes/box.yaml";
    s.source_text = "# a comment\ntime_step: 1e-6\nname: \"Kugel\xc3\xa4\"\n";
    s.materials.push_back({"glass", 2500, 6.3e10, 0.25, {}});
    s.materials.push_back({"steel", 7850, 2.1e11, 0.3, {}});
    for (int i = 0; i < 5; ++i) {
        kiesel::ParticleInit p;
        p.radius = 1e-3 * (i + 1) + 1e-17 * i;
        p.contact_radius = p.radius * 1.1;
        p.material = i % 2;
        s.particles.push_back(p);
    }
    kiesel::WallSpec w;
    w.name = "floor";
    w.material = 1;
    w.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.1}};
    w.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    w.rotation_center = {0.5, 0.5, -0.25};
    s.walls.push_back(w);
    s.gravity = {0.1, -0.2, -9.81};
    s.time_step = 1.25e-6;
    s.end_time = 0.5;
    s.save_interval = 0.01;
    s.particle_particle = {{"hertz_mindlin", {}}};
    s.particle_wall = {{"linear_spring", {}}, {"heat_transfer", {}}};
    s.seed = 0xfeedfacecafebeefULL;
    return s;
}

// Distinct, awkward values per frame k, particle i and component: signed
// zero, a subnormal and a NaN check that the round trip is bit-exact.
double value(int k, int i, int c, int field) {
    if (k == 1 && i == 0 && c == 0) return -0.0;
    if (k == 1 && i == 1 && c == 1) return 4.9e-320;
    if (k == 2 && i == 2 && field == 3) return std::numeric_limits<double>::quiet_NaN();
    return std::ldexp(1.0 + k * 0.1 + i * 0.01 + c * 0.001 + field * 1e-4, k - i) / 3.0;
}

Vec3 vec(int k, int i, int field) { return {value(k, i, 0, field), value(k, i, 1, field), value(k, i, 2, field)}; }

Frame make_frame(const Scene& scene, int k) {
    Frame f;
    f.time = 0.01 * k + 1e-18;
    f.step = 8000ULL * k + (1ULL << 40);
    f.contacts_pp = 10 + k;
    f.contacts_pw = 3 * k;
    for (int i = 0; i < static_cast<int>(scene.particles.size()); ++i) {
        f.position.push_back(vec(k, i, 0));
        f.velocity.push_back(vec(k, i, 1));
        f.angular_velocity.push_back(vec(k, i, 2));
        f.force.push_back(vec(k, i, 3));
        f.torque.push_back(vec(k, i, 4));
        f.orientation.push_back({value(k, i, 0, 5), value(k, i, 1, 5), value(k, i, 2, 5), value(k, i, 3, 5)});
        f.active.push_back(static_cast<std::uint8_t>((i + k) % 2));
    }
    for (int w = 0; w < static_cast<int>(scene.walls.size()); ++w) {
        kiesel::WallState s;
        s.offset = vec(k, w, 6);
        s.rotation = {value(k, w, 0, 7), value(k, w, 1, 7), value(k, w, 2, 7), value(k, w, 3, 7)};
        s.velocity = vec(k, w, 8);
        s.angular_velocity = vec(k, w, 9);
        s.force = vec(k, w, 10);
        s.torque = vec(k, w, 11);
        f.walls.push_back(s);
    }
    return f;
}

using kiesel::testing::same_bits;

template <class T>
void expect_same_bits(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_bits(a[i], b[i])) << what << "[" << i << "]";
}

void expect_same_frame(const Frame& a, const Frame& b) {
    EXPECT_TRUE(same_bits(a.time, b.time));
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.contacts_pp, b.contacts_pp);
    EXPECT_EQ(a.contacts_pw, b.contacts_pw);
    expect_same_bits(a.position, b.position, "position");
    expect_same_bits(a.velocity, b.velocity, "velocity");
    expect_same_bits(a.angular_velocity, b.angular_velocity, "angular_velocity");
    expect_same_bits(a.force, b.force, "force");
    expect_same_bits(a.torque, b.torque, "torque");
    expect_same_bits(a.orientation, b.orientation, "orientation");
    expect_same_bits(a.active, b.active, "active");
    ASSERT_EQ(a.walls.size(), b.walls.size());
    for (std::size_t w = 0; w < a.walls.size(); ++w) {
        EXPECT_TRUE(same_bits(a.walls[w].offset, b.walls[w].offset));
        EXPECT_TRUE(same_bits(a.walls[w].rotation, b.walls[w].rotation));
        EXPECT_TRUE(same_bits(a.walls[w].velocity, b.walls[w].velocity));
        EXPECT_TRUE(same_bits(a.walls[w].angular_velocity, b.walls[w].angular_velocity));
        EXPECT_TRUE(same_bits(a.walls[w].force, b.walls[w].force));
        EXPECT_TRUE(same_bits(a.walls[w].torque, b.walls[w].torque));
    }
}

bool have_h5py() {
    return fs::exists("/usr/bin/python3") && std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") == 0;
}

// Runs a Python snippet with /usr/bin/python3; the file path is argv[1].
int run_python(const fs::path& dir, const std::string& code, const fs::path& file) {
    const fs::path script = dir / "check.py";
    std::ofstream(script) << code;
    const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + file.string() + "'";
    return std::system(cmd.c_str());
}

class ResultsTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("kiesel_results_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write_file(const Scene& scene, int frames) {
        const fs::path p = dir_ / "run.h5";
        ResultsWriter w(p.string(), scene);
        for (int k = 0; k < frames; ++k) w.write_frame(make_frame(scene, k));
        EXPECT_EQ(w.frames_written(), static_cast<std::size_t>(frames));
        w.close();
        return p;
    }

    fs::path dir_;
};

TEST_F(ResultsTest, RoundTripIsBitExact) {
    const Scene scene = make_scene();
    const fs::path p = write_file(scene, 3);
    const ResultsReader r(p.string());

    EXPECT_EQ(r.scene_text(), scene.source_text);
    EXPECT_EQ(r.source_file(), scene.source_file);
    EXPECT_TRUE(same_bits(r.time_step(), scene.time_step));
    EXPECT_TRUE(same_bits(r.end_time(), scene.end_time));
    EXPECT_TRUE(same_bits(r.save_interval(), scene.save_interval));
    EXPECT_TRUE(same_bits(r.gravity(), scene.gravity));
    EXPECT_EQ(r.seed(), scene.seed);
    EXPECT_EQ(r.pp_model(), "hertz_mindlin");
    EXPECT_EQ(r.pw_model(), "linear_spring+heat_transfer");
    EXPECT_EQ(r.kiesel_version().empty(), false);
    EXPECT_EQ(r.created().size(), 20u);  // YYYY-MM-DDTHH:MM:SSZ
    EXPECT_EQ(r.created().back(), 'Z');
    EXPECT_GT(r.file_size_bytes(), 0u);

    ASSERT_EQ(r.particle_count(), 5u);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_TRUE(same_bits(r.radius()[i], scene.particles[i].radius));
        EXPECT_TRUE(same_bits(r.contact_radius()[i], scene.particles[i].contact_radius));
        EXPECT_EQ(r.material()[i], scene.particles[i].material);
    }
    ASSERT_EQ(r.materials().size(), 2u);
    for (std::size_t m = 0; m < 2; ++m) {
        EXPECT_EQ(r.materials()[m].name, scene.materials[m].name);
        EXPECT_TRUE(same_bits(r.materials()[m].density, scene.materials[m].density));
        EXPECT_TRUE(same_bits(r.materials()[m].youngs_modulus, scene.materials[m].youngs_modulus));
        EXPECT_TRUE(same_bits(r.materials()[m].poisson_ratio, scene.materials[m].poisson_ratio));
    }
    ASSERT_EQ(r.walls().size(), 1u);
    const auto& w = r.walls()[0];
    EXPECT_EQ(w.name, "floor");
    EXPECT_EQ(w.material, 1);
    EXPECT_TRUE(same_bits(w.rotation_center, scene.walls[0].rotation_center));
    expect_same_bits(w.mesh.vertices, scene.walls[0].mesh.vertices, "vertices");
    expect_same_bits(w.mesh.triangles, scene.walls[0].mesh.triangles, "triangles");
    EXPECT_EQ(w.velocity, Vec3{});

    ASSERT_EQ(r.frame_count(), 3u);
    const auto times = r.times();
    ASSERT_EQ(times.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        const Frame expected = make_frame(scene, k);
        EXPECT_TRUE(same_bits(times[k], expected.time));
        expect_same_frame(r.read_frame(k), expected);
    }
    EXPECT_THROW(r.read_frame(3), std::out_of_range);
}

TEST_F(ResultsTest, EmptySceneWorks) {
    Scene scene;  // no materials, particles or walls
    const fs::path p = write_file(scene, 2);
    ResultsReader r(p.string());
    EXPECT_EQ(r.particle_count(), 0u);
    EXPECT_EQ(r.wall_count(), 0u);
    EXPECT_TRUE(r.materials().empty());
    ASSERT_EQ(r.frame_count(), 2u);
    const Frame f = r.read_frame(1);
    expect_same_frame(f, make_frame(scene, 1));
    EXPECT_TRUE(f.position.empty());
    EXPECT_NE(kiesel::io::summarize_results(r).find("Particles:      0"), std::string::npos);
}

TEST_F(ResultsTest, NoFramesYet) {
    const Scene scene = make_scene();
    const fs::path p = write_file(scene, 0);
    ResultsReader r(p.string());
    EXPECT_EQ(r.frame_count(), 0u);
    EXPECT_TRUE(r.times().empty());
    EXPECT_THROW(r.read_frame(0), std::out_of_range);
    EXPECT_NE(kiesel::io::summarize_results(r).find("none saved"), std::string::npos);
}

TEST_F(ResultsTest, WriterRejectsMismatchedFrame) {
    const Scene scene = make_scene();
    ResultsWriter w((dir_ / "run.h5").string(), scene);
    Frame f = make_frame(scene, 0);
    f.torque.pop_back();
    try {
        w.write_frame(f);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("torque"), std::string::npos) << e.what();
    }
    EXPECT_EQ(w.frames_written(), 0u);
    w.write_frame(make_frame(scene, 0));
    w.close();
    EXPECT_THROW(w.write_frame(make_frame(scene, 1)), std::runtime_error);
    EXPECT_EQ(ResultsReader((dir_ / "run.h5").string()).frame_count(), 1u);
}

TEST_F(ResultsTest, CannotCreateFile) {
    // Missing directories are created; none can be made under a regular file.
    std::ofstream(dir_ / "plain") << "x";
    const std::string p = (dir_ / "plain" / "no_such_dir" / "run.h5").string();
    try {
        ResultsWriter w(p, make_scene());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), p);
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos);
    }
}

// A file of the previous format (variable-length strings) is refused with a clear message, by the
// reader and by the check, without any of its strings being read.
TEST_F(ResultsTest, FormatOneFileIsRefusedClearly) {
    const std::string p = std::string(KIESEL_TEST_DATA_DIR) + "/format1_two_particles_floor.h5";
    try {
        ResultsReader r(p);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "format_version");
        EXPECT_EQ(e.why(), "written by an older Kiesel (format 1); this build reads format 2");
    }
    const auto report = kiesel::io::check_results(p);
    EXPECT_EQ(report.status, kiesel::io::CheckStatus::NotResults);
    EXPECT_NE(report.text().find("written by an older Kiesel (format 1); this build reads format 2"), std::string::npos)
        << report.text();
}

// Every string is stored fixed-length with its exact bytes: empty ones, UTF-8, and a scene text
// of a few MiB; more than 64 MiB (what the reader accepts) is refused by the writer.
TEST_F(ResultsTest, StringsKeepTheirBytesAndHaveALimit) {
    Scene scene = make_scene();
    scene.source_file = "";
    scene.materials[0].name = "";
    scene.materials[1].name = "St\xc3\xa4hle mit langem Namen";
    scene.walls[0].name = "";
    scene.source_text.assign(3 << 20, 'x');
    scene.source_text += "\xe2\x82\xac";
    const fs::path p = write_file(scene, 1);
    const ResultsReader r(p.string());
    EXPECT_EQ(r.source_file(), "");
    EXPECT_EQ(r.scene_text(), scene.source_text);
    EXPECT_EQ(r.materials()[0].name, "");
    EXPECT_EQ(r.materials()[1].name, scene.materials[1].name);
    EXPECT_EQ(r.walls()[0].name, "");

    scene.source_text.assign((64 << 20) + 1, 'x');
    try {
        ResultsWriter w((dir_ / "huge.h5").string(), scene);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "/scene/text");
        EXPECT_NE(e.why().find("more than a results file holds (64 MiB)"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir_ / "huge.h5"));
}

TEST_F(ResultsTest, MissingFileIsInputError) {
    const std::string p = (dir_ / "missing.h5").string();
    try {
        ResultsReader r(p);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), p);
        EXPECT_NE(e.why().find("no such file"), std::string::npos) << e.what();
    }
}

TEST_F(ResultsTest, TextFileIsInputError) {
    const fs::path p = dir_ / "scene.yaml";
    std::ofstream(p) << "time_step: 1e-6\n";
    try {
        ResultsReader r(p.string());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), p.string());
        EXPECT_NE(e.why().find("not an HDF5 file"), std::string::npos) << e.what();
    }
}

// Foreign or damaged HDF5 files, made with h5py.
TEST_F(ResultsTest, WrongContentNamesTheProblem) {
    if (!have_h5py()) GTEST_SKIP() << "/usr/bin/python3 with h5py not available";
    const fs::path other = dir_ / "other.h5";
    ASSERT_EQ(
        run_python(dir_, "import sys, h5py\nh5py.File(sys.argv[1], 'w').create_dataset('x', data=[1, 2])\n", other), 0);
    auto error_field = [](const fs::path& p) -> std::string {
        try {
            ResultsReader r(p.string());
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), p.string());
            return e.field() + ": " + e.why();
        }
        return "no error";
    };
    EXPECT_NE(error_field(other).find("not a Kiesel results file"), std::string::npos) << error_field(other);

    const fs::path p = write_file(make_scene(), 1);
    ASSERT_EQ(run_python(dir_, "import sys, h5py\nh5py.File(sys.argv[1], 'r+').attrs['format_version'] = 3\n", p), 0);
    EXPECT_EQ(error_field(p), "format_version: unsupported version 3 (this build reads format 2)");

    // Variable-length strings (h5py's str, format 1) are refused unread, wherever they are.
    const fs::path vlen = write_file(make_scene(), 1);
    ASSERT_EQ(
        run_python(dir_, "import sys, h5py\nh5py.File(sys.argv[1], 'r+')['walls/0'].attrs['name'] = 'floor'\n", vlen),
        0);
    EXPECT_EQ(
        error_field(vlen).rfind("/walls/0/name: expected fixed-length strings, found a variable-length string", 0), 0u)
        << error_field(vlen);
    const fs::path vlen_text = write_file(make_scene(), 1);
    ASSERT_EQ(run_python(dir_,
                         "import sys, h5py\nf = h5py.File(sys.argv[1], 'r+')\ndel f['scene/text']\n"
                         "f['scene/text'] = 'a: 1'\n",
                         vlen_text),
              0);
    EXPECT_EQ(error_field(vlen_text).rfind("/scene/text: expected fixed-length strings, found a variable-length", 0),
              0u)
        << error_field(vlen_text);
    const fs::path vlen_format = dir_ / "vlen_format.h5";
    ASSERT_EQ(run_python(dir_, "import sys, h5py\nh5py.File(sys.argv[1], 'w').attrs['format'] = 'kiesel-results'\n",
                         vlen_format),
              0);
    EXPECT_EQ(error_field(vlen_format).rfind("format: not a Kiesel results file ('format' is a variable-length", 0), 0u)
        << error_field(vlen_format);

    const fs::path q = write_file(make_scene(), 1);
    ASSERT_EQ(run_python(dir_, "import sys, h5py\ndel h5py.File(sys.argv[1], 'r+')['frames/velocity']\n", q), 0);
    EXPECT_EQ(error_field(q), "/frames/velocity: missing dataset");
}

// A run killed with SIGKILL between (or during) flushed frames leaves a file
// that reads back every completed frame exactly.
TEST_F(ResultsTest, SurvivesSigkill) {
    const Scene scene = make_scene();
    const std::string p = (dir_ / "killed.h5").string();
    int to_parent[2];
    ASSERT_EQ(::pipe(to_parent), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::close(to_parent[0]);
        try {
            ResultsWriter w(p, scene);
            for (int k = 0; k < 5; ++k) {
                w.write_frame(make_frame(scene, k));
                w.flush();
                if (k == 2 && ::write(to_parent[1], "3", 1) != 1) ::_exit(4);
            }
            for (;;) ::pause();
        } catch (...) {
            ::_exit(3);
        }
    }
    ::close(to_parent[1]);
    char message = 0;
    const bool got = ::read(to_parent[0], &message, 1) == 1;
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ::close(to_parent[0]);
    ASSERT_TRUE(got) << "child died before writing 3 frames, status " << status;
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

    ResultsReader r(p);
    ASSERT_GE(r.frame_count(), 3u);
    ASSERT_LE(r.frame_count(), 5u);
    for (std::size_t k = 0; k < r.frame_count(); ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        expect_same_frame(r.read_frame(k), make_frame(scene, static_cast<int>(k)));
    }
    if (have_h5py()) {
        // h5py needs swmr=True to open a file whose writer never closed it.
        EXPECT_EQ(run_python(dir_,
                             "import sys, h5py\nf = h5py.File(sys.argv[1], 'r', swmr=True)\n"
                             "assert f['frames/time'].shape[0] >= 3\n",
                             p),
                  0);
    }
}

// A reader opened on a live run sees new frames after refresh().
TEST_F(ResultsTest, ReaderFollowsLiveWriter) {
    const Scene scene = make_scene();
    const std::string p = (dir_ / "live.h5").string();
    int to_parent[2], to_child[2];
    ASSERT_EQ(::pipe(to_parent), 0);
    ASSERT_EQ(::pipe(to_child), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::close(to_parent[0]);
        ::close(to_child[1]);
        try {
            ResultsWriter w(p, scene);
            w.write_frame(make_frame(scene, 0));
            w.write_frame(make_frame(scene, 1));
            char go = 0;
            if (::write(to_parent[1], "a", 1) != 1 || ::read(to_child[0], &go, 1) != 1) ::_exit(4);
            w.write_frame(make_frame(scene, 2));
            if (::write(to_parent[1], "b", 1) != 1) ::_exit(4);
            for (;;) ::pause();
        } catch (...) {
            ::_exit(3);
        }
    }
    ::close(to_parent[1]);
    ::close(to_child[0]);
    char message = 0;
    std::size_t before = 0, after = 0;
    bool ok = ::read(to_parent[0], &message, 1) == 1;
    try {
        ResultsReader r(p);
        before = r.frame_count();
        ok = ok && ::write(to_child[1], "g", 1) == 1 && ::read(to_parent[0], &message, 1) == 1;
        r.refresh();
        after = r.frame_count();
        if (after == 3) expect_same_frame(r.read_frame(2), make_frame(scene, 2));
    } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    ::close(to_parent[0]);
    ::close(to_child[1]);
    EXPECT_TRUE(ok);
    EXPECT_EQ(before, 2u);
    EXPECT_EQ(after, 3u);
}

// Files written before the Fletcher-32 filter (the fuzz seeds written by kiesel run) read and pass
// the check as before; the check says they have no checksums.
TEST_F(ResultsTest, FilesWithoutChecksumsStillRead) {
    const std::string p = std::string(KIESEL_SOURCE_DIR) + "/fuzz/corpus/results/two_particles_floor.h5";
    const ResultsReader r(p);
    ASSERT_GT(r.frame_count(), 1u);
    for (std::size_t k = 0; k < r.frame_count(); ++k) EXPECT_EQ(r.read_frame(k).position.size(), 2u);
    const auto report = kiesel::io::check_results(p);
    EXPECT_EQ(report.status, kiesel::io::CheckStatus::Ok) << report.text();
    EXPECT_NE(report.text().find("checksums   none"), std::string::npos) << report.text();
}

TEST_F(ResultsTest, ReadableByH5py) {
    if (!have_h5py()) GTEST_SKIP() << "/usr/bin/python3 with h5py not available";
    const fs::path p = write_file(make_scene(), 3);
    const std::string code = R"(import sys, h5py
f = h5py.File(sys.argv[1], 'r')
print(f['frames/position'].shape)
assert f['frames/position'].shape == (3, 5, 3)
assert f['frames/orientation'].shape == (3, 5, 4)
assert f['frames/wall_rotation'].shape == (3, 1, 4)
assert f.attrs['format'].decode() == 'kiesel-results' and f.attrs['format_version'] == 2
assert f['scene'].attrs['n_particles'] == 5
assert f['materials/name'].asstr()[1] == 'steel'
assert f['walls/0/triangles'].shape == (2, 3)
assert f['walls/0'].attrs['name'].decode() == 'floor'
assert f['scene/text'].asstr()[()].startswith('# a comment')
assert f['scene/text'].asstr()[()].endswith('Kugel\u00e4"\n')
assert f['scene'].attrs['source_file'].decode() == 'scenes/box.yaml'
assert 'temperature' not in f['frames'] and 'pair_aux' not in f['history']
)";
    EXPECT_EQ(run_python(dir_, code, p), 0);
}

TEST_F(ResultsTest, SummaryNamesTheEssentials) {
    const fs::path p = write_file(make_scene(), 3);
    const std::string s = kiesel::io::summarize_results(ResultsReader(p.string()));
    for (const char* needle :
         {"Particles:      5", "floor: 2 triangles", "glass", "steel", "kg/m^3", "Frames:         3", "hertz_mindlin",
          "linear_spring", "m/s^2", "scenes/box.yaml", "12 particle-particle, 6 particle-wall", "2 of 5 particles"})
        EXPECT_NE(s.find(needle), std::string::npos) << needle << "\n" << s;
    EXPECT_NE(s.find("t = 1e-18 .. 0.02 s"), std::string::npos) << s;
}

}  // namespace
