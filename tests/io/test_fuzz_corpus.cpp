// Replays the fuzzers' seed corpora (fuzz/corpus/{scene,stl,results}) through the same calls as
// the fuzz targets, in the ordinary test build: every input is accepted or rejected with an
// InputError, nothing else escapes. Under the asan preset this is also the regression test for the
// memory errors the fuzzers found (e.g. the scene reader's dangling YAML key).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_check.hpp"
#include "kiesel/io/results/results_reader.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/io/scene/stl_reader.hpp"
#include "kiesel/sim/scene_checks.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(KIESEL_SOURCE_DIR) / "fuzz" / "corpus";

std::vector<fs::path> corpus(const std::string& target) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(kCorpus / target))
        if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(FuzzCorpus, ScenesParseOrFailWithAnInputError) {
    // The base directory of the scene fuzzer: the files the seed scenes name.
    const fs::path base = fs::temp_directory_path() / ("kiesel_fuzz_corpus_" + std::to_string(::getpid()));
    fs::create_directories(base);
    const fs::path src(KIESEL_SOURCE_DIR);
    for (const auto& e : fs::directory_iterator(src / "tests" / "data" / "scenes"))
        if (e.path().extension() != ".yaml") fs::copy_file(e.path(), base / e.path().filename());
    fs::copy_file(src / "examples" / "hopper" / "funnel.stl", base / "funnel.stl");
    const auto files = corpus("scene");
    ASSERT_GE(files.size(), 5u);
    int parsed = 0;
    for (const fs::path& p : files) {
        try {
            const kiesel::Scene scene = kiesel::io::parse_scene(read_bytes(p), "fuzz.yaml", base.string());
            (void)kiesel::sim::scene_warnings(scene);
            ++parsed;
        } catch (const kiesel::InputError&) {
        } catch (const std::exception& e) {
            ADD_FAILURE() << p << ": " << e.what();
        }
    }
    EXPECT_GE(parsed, 5);  // the examples and full.yaml are valid scenes
    fs::remove_all(base);
}

TEST(FuzzCorpus, StlFilesReadOrFailWithAnInputError) {
    int read = 0;
    for (const fs::path& p : corpus("stl")) {
        try {
            const auto mesh = kiesel::io::read_stl(p.string());
            EXPECT_FALSE(mesh.triangles.empty()) << p;
            ++read;
        } catch (const kiesel::InputError&) {
        } catch (const std::exception& e) {
            ADD_FAILURE() << p << ": " << e.what();
        }
    }
    EXPECT_GE(read, 5);
}

TEST(FuzzCorpus, ResultsFilesReadAndCheck) {
    const auto files = corpus("results");
    ASSERT_GE(files.size(), 3u);
    for (const fs::path& p : files) {
        try {
            const kiesel::io::ResultsReader r(p.string());
            for (std::size_t k = 0; k < r.frame_count(); ++k) (void)r.read_frame(k);
            // The seeds are intact files written by kiesel run (one by a killed run).
            const auto report = kiesel::io::check_results(p.string());
            EXPECT_EQ(report.status, kiesel::io::CheckStatus::Ok) << report.text();
        } catch (const std::exception& e) {
            ADD_FAILURE() << p << ": " << e.what();
        }
    }
}

// The HDF5 1.10.8 bugs in fuzz/hdf5_issues that a damaged global heap triggers (a heap overflow, an
// endless loop, a 4 GiB allocation) are out of reach since results format 2: a reader reads no
// variable-length string, so these files (format 1) are refused cleanly and quickly.
// (checksum_leak.h5 is not here: HDF5 leaks on it, which the asan preset would report.)
TEST(FuzzCorpus, GlobalHeapReproducersAreRefusedCleanly) {
    int seen = 0;
    for (const auto& e : fs::directory_iterator(kCorpus.parent_path() / "hdf5_issues")) {
        if (e.path().extension() != ".h5" || e.path().filename().string().rfind("global_heap_", 0) != 0) continue;
        ++seen;
        SCOPED_TRACE(e.path().string());
        EXPECT_THROW(kiesel::io::ResultsReader(e.path().string()), kiesel::InputError);
        const auto report = kiesel::io::check_results(e.path().string());
        EXPECT_EQ(report.status, kiesel::io::CheckStatus::NotResults) << report.text();
        EXPECT_NE(report.text().find("written by an older Kiesel (format 1)"), std::string::npos) << report.text();
    }
    EXPECT_EQ(seen, 3);
}

}  // namespace
