#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "kiesel/core/error.hpp"
#include "kiesel/geometry/shapes.hpp"
#include "kiesel/io/export/stl_writer.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/io/scene/stl_reader.hpp"
#include "kiesel/sim/scene_checks.hpp"

namespace kiesel::io {
namespace {

namespace fs = std::filesystem;
using geometry::TriangleMesh;

std::string data_file(const std::string& name) { return std::string(KIESEL_TEST_DATA_DIR) + "/" + name; }

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void spit(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A fresh directory per test, so tests can run in parallel (ctest -j).
class StlTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ =
            fs::temp_directory_path() / ("kiesel_stl_" + std::to_string(::getpid()) + "_" + std::string(info->name()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string tmp(const std::string& name) const { return (dir_ / name).string(); }

    fs::path dir_;
};

void expect_same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]) << "vertex " << i;
    for (std::size_t t = 0; t < a.triangles.size(); ++t) EXPECT_EQ(a.triangles[t], b.triangles[t]) << "triangle " << t;
}

// Expects read_stl(path) to throw an InputError at `line` whose message names
// the file and contains `text`.
void expect_input_error(const std::string& path, int line, const std::string& text) {
    try {
        read_stl(path);
        ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.line(), line) << what;
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(what.find(path), std::string::npos) << what;
        if (line > 0) {
            EXPECT_NE(what.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << what;
        }
        EXPECT_NE(what.find(text), std::string::npos) << what;
    }
}

TEST_F(StlTest, AsciiCubeIsWelded) {
    const TriangleMesh m = read_stl(data_file("cube_ascii.stl"));
    EXPECT_EQ(m.size(), 12u);
    EXPECT_EQ(m.vertices.size(), 8u);
    EXPECT_DOUBLE_EQ(geometry::surface_area(m), 600.0);
    const auto box = geometry::bounding_box(m);
    EXPECT_EQ(box.min, (Vec3{0, 0, 0}));
    EXPECT_EQ(box.max, (Vec3{10, 10, 10}));
}

TEST_F(StlTest, BinaryAndAsciiGiveTheSameMesh) {
    const TriangleMesh ascii = read_stl(data_file("cube_ascii.stl"));
    write_stl_binary(tmp("cube.stl"), ascii, "kiesel test cube");
    EXPECT_EQ(fs::file_size(tmp("cube.stl")), 84u + 50u * 12u);
    expect_same_mesh(read_stl(tmp("cube.stl")), ascii);
}

TEST_F(StlTest, AsciiWriterRoundTripIsExact) {
    // Non-representable-in-float coordinates: 17 digits must bring back the same doubles.
    const TriangleMesh cyl = geometry::make_cylinder({0.1, 0.2, 0.3}, {1, 2, 3}, 0.7, 1.3, 17, true, true);
    write_stl_ascii(tmp("cyl.stl"), cyl, "cylinder");
    // Reading welds in first-seen order, which differs from the generator's order.
    std::vector<std::array<Vec3, 3>> soup;
    for (const auto& tri : cyl.triangles)
        soup.push_back({cyl.vertices[tri[0]], cyl.vertices[tri[1]], cyl.vertices[tri[2]]});
    expect_same_mesh(read_stl(tmp("cyl.stl")), geometry::weld(soup));
}

TEST_F(StlTest, ScaleIsApplied) {
    const TriangleMesh m = read_stl(data_file("cube_ascii.stl"), 1e-3);
    const auto box = geometry::bounding_box(m);
    EXPECT_EQ(box.min, (Vec3{0, 0, 0}));
    EXPECT_DOUBLE_EQ(box.max.x, 10 * 1e-3);
    EXPECT_DOUBLE_EQ(box.max.z, 10 * 1e-3);
    EXPECT_THROW(read_stl(data_file("cube_ascii.stl"), 0.0), InputError);
    EXPECT_THROW(read_stl(data_file("cube_ascii.stl"), -1.0), InputError);
}

TEST_F(StlTest, BinaryWithSolidHeaderIsReadAsBinary) {
    const TriangleMesh cube = read_stl(data_file("cube_ascii.stl"));
    write_stl_binary(tmp("solid_header.stl"), cube, "solid cube exported by some CAD tool");
    ASSERT_EQ(slurp(tmp("solid_header.stl")).substr(0, 5), "solid");
    expect_same_mesh(read_stl(tmp("solid_header.stl")), cube);
}

TEST_F(StlTest, CrlfTabsAndUppercaseAscii) {
    std::string text = slurp(data_file("cube_ascii.stl"));
    std::string crlf;
    for (char c : text) {
        if (c == '\n')
            crlf += "\r\n";
        else if (c == ' ')
            crlf += " \t ";
        else
            crlf += c;
    }
    // Some exporters shout.
    for (auto pos = crlf.find("vertex"); pos != std::string::npos; pos = crlf.find("vertex", pos))
        crlf.replace(pos, 6, "VERTEX");
    spit(tmp("crlf.stl"), crlf);
    expect_same_mesh(read_stl(tmp("crlf.stl")), read_stl(data_file("cube_ascii.stl")));

    // Line numbers count CRLF lines correctly: break line 6 and expect the error there.
    std::string broken = slurp(data_file("missing_vertex.stl"));
    std::string broken_crlf;
    for (char c : broken) broken_crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    spit(tmp("broken_crlf.stl"), broken_crlf);
    expect_input_error(tmp("broken_crlf.stl"), 6, "expected 'vertex'");
}

TEST_F(StlTest, MultipleSolidsAreMerged) {
    const TriangleMesh m = read_stl(data_file("two_solids.stl"));
    EXPECT_EQ(m.size(), 2u);
    EXPECT_EQ(m.vertices.size(), 4u);  // the diagonal is shared across solids
}

TEST_F(StlTest, MissingFile) {
    expect_input_error(tmp("does_not_exist.stl"), 0, "cannot open: No such file or directory");
}

TEST_F(StlTest, DirectoryIsAnError) { EXPECT_THROW(read_stl(dir_.string()), InputError); }

TEST_F(StlTest, EmptyFile) {
    spit(tmp("empty.stl"), "");
    expect_input_error(tmp("empty.stl"), 0, "empty");
}

TEST_F(StlTest, TruncatedBinary) {
    const TriangleMesh cube = read_stl(data_file("cube_ascii.stl"));
    write_stl_binary(tmp("cube.stl"), cube);
    const std::string bytes = slurp(tmp("cube.stl"));
    spit(tmp("truncated.stl"), bytes.substr(0, bytes.size() - 10));
    // the 12th triangle starts at 84 + 50 * 11 = 634 and is incomplete
    expect_input_error(tmp("truncated.stl"), 0, "truncated binary STL at byte offset 634");
    spit(tmp("header_only.stl"), bytes.substr(0, 50));
    expect_input_error(tmp("header_only.stl"), 0, "byte offset 50");
}

TEST_F(StlTest, BogusHugeCountDoesNotAllocate) {
    std::string bytes(84 + 50, '\x01');
    const std::uint32_t count = 0xffffffffu;
    std::memcpy(bytes.data() + 80, &count, 4);  // little-endian host
    spit(tmp("bogus.stl"), bytes);
    expect_input_error(tmp("bogus.stl"), 0, "header declares 4294967295 triangles");
}

TEST_F(StlTest, BinaryNonFiniteCoordinate) {
    const TriangleMesh cube = read_stl(data_file("cube_ascii.stl"));
    write_stl_binary(tmp("cube.stl"), cube);
    std::string bytes = slurp(tmp("cube.stl"));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(bytes.data() + 84 + 50 * 2 + 12 + 12 + 4, &nan, 4);  // triangle 2, vertex 1, y
    spit(tmp("nan.stl"), bytes);
    expect_input_error(tmp("nan.stl"), 0, "byte offset " + std::to_string(84 + 50 * 2 + 24));
}

TEST_F(StlTest, AsciiMissingVertex) {
    expect_input_error(data_file("missing_vertex.stl"), 6, "expected 'vertex', got 'vertx'");
}

TEST_F(StlTest, AsciiNonNumericCoordinate) {
    expect_input_error(data_file("non_numeric.stl"), 5, "expected a number, got 'abc'");
}

TEST_F(StlTest, AsciiNanCoordinate) { expect_input_error(data_file("nan_coordinate.stl"), 12, "non-finite"); }

TEST_F(StlTest, AsciiTruncatedAndMissingEndsolid) {
    const std::string text = slurp(data_file("cube_ascii.stl"));
    spit(tmp("cut.stl"), text.substr(0, text.find("endsolid")));
    expect_input_error(tmp("cut.stl"), 86, "expected 'facet' or 'endsolid', got end of file");
    spit(tmp("cut_mid.stl"), text.substr(0, text.find("endloop")));
    expect_input_error(tmp("cut_mid.stl"), 7, "expected 'endloop', got end of file");
}

TEST_F(StlTest, OnlyDegenerateTriangles) {
    expect_input_error(data_file("degenerate_only.stl"), 0, "no non-degenerate triangles: all 1 facets have zero area");
}

// One facet of area 0.5 m^2 and two of zero area (collinear vertices, a repeated vertex).
std::string one_good_two_flat_facets() {
    std::string t = "solid mixed\n";
    auto facet = [&](const char* a, const char* b, const char* c) {
        t += fmt::format("facet normal 0 0 0\nouter loop\nvertex {}\nvertex {}\nvertex {}\nendloop\nendfacet\n", a, b,
                         c);
    };
    facet("0 0 0", "1 0 0", "0 1 0");
    facet("0 0 0", "1 1 1", "2 2 2");
    facet("0 0 0", "0 0 0", "0 1 0");
    return t + "endsolid mixed\n";
}

TEST_F(StlTest, ZeroAreaFacetsAreDroppedWithAWarning) {
    spit(tmp("mixed.stl"), one_good_two_flat_facets());
    std::vector<std::string> warnings;
    const TriangleMesh m = read_stl(tmp("mixed.stl"), 1.0, &warnings);
    EXPECT_EQ(m.size(), 1u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], tmp("mixed.stl") + ": 2 of 3 facets have zero area and were dropped");
    // A clean file gives no warning.
    warnings.clear();
    read_stl(data_file("cube_ascii.stl"), 1.0, &warnings);
    EXPECT_TRUE(warnings.empty());
}

TEST_F(StlTest, ZeroAreaFacetsOfAWallAreAmongTheSceneWarnings) {
    fs::create_directories(dir_ / "sub");
    spit(dir_ / "sub" / "mixed.stl", one_good_two_flat_facets());
    spit(dir_ / "scene.yaml", R"(simulation: {time_step: 1.0e-6, end_time: 1.0e-5, save_interval: 1.0e-5}
materials:
  - {name: glass, density: 2500, youngs_modulus: 1.0e7, poisson_ratio: 0.25}
particles:
  - list: {material: glass, radius: 1.0e-3, items: [{position: [0.2, 0.2, 0.5]}]}
walls:
  - {name: flat, material: glass, stl: {file: sub/mixed.stl}}
)");
    const Scene scene = read_scene((dir_ / "scene.yaml").string());
    const std::vector<std::string> w = sim::scene_warnings(scene);
    const auto it = std::find_if(w.begin(), w.end(), [](const std::string& x) {
        return x.find("sub/mixed.stl: 2 of 3 facets have zero area and were dropped") != std::string::npos;
    });
    EXPECT_NE(it, w.end()) << (w.empty() ? std::string("no warnings") : w[0]);
}

TEST_F(StlTest, ExampleFunnelIsWeldedAndFacesInward) {
    const TriangleMesh m = read_stl(std::string(KIESEL_SOURCE_DIR) + "/examples/hopper/funnel.stl", 1e-3);
    EXPECT_EQ(m.size(), 4u * 48u);
    EXPECT_EQ(m.vertices.size(), 3u * 48u);  // welded: 3 rings
    const auto box = geometry::bounding_box(m);
    EXPECT_NEAR(box.min.z, 0.020, 1e-12);
    EXPECT_NEAR(box.max.z, 0.080, 1e-12);
    EXPECT_NEAR(box.max.x, 0.040, 1e-9);
    EXPECT_NEAR(box.min.x, -0.040, 1e-9);
    for (std::size_t t = 0; t < m.size(); ++t) {
        const auto& tri = m.triangles[t];
        const Vec3 c = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
        EXPECT_GT(dot(geometry::triangle_normal(m, t), Vec3{-c.x, -c.y, 0}), 0.0) << "triangle " << t;
    }
    // Open at top and bottom only: every edge but the two rims is shared by two triangles.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const auto& tri : m.triangles)
        for (int k = 0; k < 3; ++k) ++edges[std::minmax(tri[k], tri[(k + 1) % 3])];
    int boundary = 0;
    for (const auto& [e, n] : edges) {
        EXPECT_LE(n, 2);
        boundary += n == 1;
    }
    EXPECT_EQ(boundary, 2 * 48);
}

TEST_F(StlTest, GarbageNeverCrashes) {
    // A poor man's fuzzer: random bytes, random text-ish files and mutated valid
    // files must all end in a clean InputError or a valid mesh.
    std::mt19937 rng(12345);
    const std::string ascii = slurp(data_file("cube_ascii.stl"));
    write_stl_binary(tmp("cube.stl"), read_stl(data_file("cube_ascii.stl")));
    const std::string binary = slurp(tmp("cube.stl"));
    const std::string alphabet =
        "solid facet normal outer loop vertex endloop endfacet endsolid 0123456789.-+eE\n\r\t ";
    for (int round = 0; round < 600; ++round) {
        std::string bytes;
        switch (round % 4) {
            case 0: {
                bytes.resize(rng() % 300);
                for (auto& c : bytes) c = static_cast<char>(rng());
                break;
            }
            case 1: {
                bytes = "solid ";
                const int n = rng() % 400;
                for (int i = 0; i < n; ++i) bytes += alphabet[rng() % alphabet.size()];
                break;
            }
            case 2: {
                bytes = ascii;
                for (int k = 0; k < 3; ++k) bytes[rng() % bytes.size()] = static_cast<char>(rng());
                if (rng() % 2) bytes.resize(rng() % bytes.size());
                break;
            }
            default: {
                bytes = binary;
                for (int k = 0; k < 3; ++k) bytes[rng() % bytes.size()] = static_cast<char>(rng());
                if (rng() % 2) bytes.resize(rng() % bytes.size());
                break;
            }
        }
        spit(tmp("fuzz.stl"), bytes);
        try {
            const TriangleMesh m = read_stl(tmp("fuzz.stl"));
            EXPECT_FALSE(m.triangles.empty());
            for (const auto& tri : m.triangles)
                for (auto i : tri) ASSERT_LT(i, m.vertices.size());
        } catch (const InputError&) {
        }
    }
}

}  // namespace
}  // namespace kiesel::io
