// `kiesel analyze` end to end: the command line, spec files, CSV/JSON, errors and --plot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "analysis/analysis_files.hpp"
#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace kiesel::testing {
namespace {

class CliAnalyze : public TempDirTest {
protected:
    CliAnalyze() : TempDirTest("cli_analyze") {}
    void SetUp() override {
        TempDirTest::SetUp();
        // particle i at x = 2 i mm moving at i m/s along x; two frames, 0.1 s apart
        std::vector<Vec3> x;
        for (int i = 0; i < 4; ++i) x.push_back({2e-3 * i, 0, 0});
        const Scene s = particle_scene(x, 1e-3);
        Frame f0 = still_frame(s, 0), f1 = still_frame(s, 0.1);
        for (int i = 0; i < 4; ++i) f0.velocity[i] = f1.velocity[i] = {double(i), 0, 0};
        write_results(path("run.h5"), s, {f0, f1});
    }
};

TEST_F(CliAnalyze, OneAnalysisFromTheCommandLineAsCsvAndJson) {
    CliResult r = run_kiesel("analyze run.h5 particles velocity --stat mean,max", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out,
              "time [s],velocity_magnitude_mean [m/s],velocity_magnitude_max [m/s]\n"
              "0,1.5,3\n"
              "0.1,1.5,3\n");
    r = run_kiesel("analyze run.h5 contacts_pp number --format json -o n.json", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    // touching spheres 2 r apart do not overlap: no contact
    EXPECT_EQ(read_text(dir_ / "n.json"),
              "{\"columns\": [{\"name\": \"time\", \"unit\": \"s\", \"values\": [0, 0.1]}, "
              "{\"name\": \"number\", \"unit\": \"\", \"values\": [0, 0]}]}\n");
    r = run_kiesel("analyze run.h5 particles velocity --component x --values-at 0.05", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "id,velocity_x [m/s]\n0,0\n1,1\n2,2\n3,3\n");
}

TEST_F(CliAnalyze, SpecFileWritesEachTableAndNamesTheLineOfAnError) {
    std::ofstream(dir_ / "spec.yaml") << "analyses:\n"
                                         "  - name: speed\n"
                                         "    target: particles\n"
                                         "    quantity: velocity\n"
                                         "    statistics: max\n"
                                         "  - target: particles\n"
                                         "    quantity: number\n"
                                         "    filter: {volume: {box: {min: [-1, -1, -1], max: [3e-3, 1, 1]}}}\n"
                                         "    output: count.csv\n";
    CliResult r = run_kiesel("analyze run.h5 spec.yaml", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(read_text(dir_ / "speed.csv"), "time [s],velocity_magnitude_max [m/s]\n0,3\n0.1,3\n");
    EXPECT_EQ(read_text(dir_ / "count.csv"), "time [s],number\n0,2\n0.1,2\n");
    std::ofstream(dir_ / "bad.yaml") << "analyses:\n  - target: particles\n    quantity: temperature\n";
    r = run_kiesel("analyze run.h5 bad.yaml", dir_);
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "error: bad.yaml:3: 'analyses[0].quantity': the file has no temperatures")) << r.err;
    std::ofstream(dir_ / "typo.yaml") << "analyses:\n  - target: particles\n    quantity: velocity\n    bin: 3\n";
    r = run_kiesel("analyze run.h5 typo.yaml", dir_);
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "error: typo.yaml:4: 'analyses[0].bin': unknown key 'bin'")) << r.err;
    r = run_kiesel("analyze run.h5 particles velocity --box 1,2,3", dir_);
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "'--box': expected 6 numbers separated by commas, got 3")) << r.err;
}

TEST_F(CliAnalyze, PlotWritesAPngOrSaysMatplotlibIsMissing) {
    // a python without matplotlib: the script's exit code 3 becomes a clear error
    std::ofstream(dir_ / "nompl.sh") << "#!/bin/sh\nexit 3\n";
    std::filesystem::permissions(dir_ / "nompl.sh", std::filesystem::perms::owner_all);
    CliResult r = run_kiesel("analyze run.h5 particles velocity --plot v.png", dir_,
                             "KIESEL_PYTHON=" + (dir_ / "nompl.sh").string());
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "--plot: matplotlib is missing for")) << r.err;
    if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
    r = run_in_shell("/usr/bin/python3 -c 'import matplotlib'", dir_);
    if (r.code != 0) GTEST_SKIP() << "no matplotlib for /usr/bin/python3";
    r = run_kiesel("analyze run.h5 particles velocity --stat mean,max --plot v.png", dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string png = read_text(dir_ / "v.png");
    ASSERT_GT(png.size(), 1000u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace kiesel::testing
