// libFuzzer target: io::parse_scene on arbitrary text, with relative CSV/STL paths resolved in a
// temporary base directory that holds the files the seed scenes name (copied from the repository
// at start-up). Every rejection must be an InputError; any other exception, a crash, a leak or
// undefined behaviour is a bug. scene_warnings() runs on every accepted scene.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "fuzz_util.hpp"
#include "kiesel/core/error.hpp"
#include "kiesel/io/scene/scene_reader.hpp"
#include "kiesel/sim/scene_checks.hpp"

namespace {

namespace fs = std::filesystem;

// Resource bounds of the harness, far below the reader's own (1e8 lattice particles, 1000 plane
// subdivisions, 1e5 cylinder segments: legitimate for big runs, but each such input would take
// seconds and gigabytes, and the fuzzer would report it as an out-of-memory "crash").
constexpr std::int64_t kMaxLatticeParticles = 20'000;
constexpr std::int64_t kMaxSubdivisions = 32;
constexpr std::int64_t kMaxSegments = 2'000;

std::string g_base_dir;

// The same whole-string integer rule as the reader (optional '+', from_chars).
std::optional<std::int64_t> as_int(const YAML::Node& n) {
    if (!n.IsScalar()) return std::nullopt;
    std::string_view s = n.Scalar();
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

bool over(const YAML::Node& n, std::int64_t limit) {
    const auto v = as_int(n);
    return v && *v > limit;
}

// True when the scene asks for more work than the harness allows (only the known places where a
// few bytes ask for much memory: lattice counts, plane subdivisions, cylinder segments). Only the
// fixed scene structure is walked, so YAML aliases cannot make this walk itself expensive.
bool too_expensive(const YAML::Node& root) {
    if (!root.IsMap()) return false;
    std::int64_t lattice_total = 0;
    const YAML::Node particles = root["particles"];
    if (particles.IsSequence()) {
        for (const auto& block : particles) {
            if (!block.IsMap()) continue;
            const YAML::Node lattice = block["lattice"];
            if (!lattice.IsMap()) continue;
            const YAML::Node count = lattice["count"];
            if (!count.IsSequence()) continue;
            std::int64_t product = 1;
            for (const auto& c : count) {
                const auto v = as_int(c);
                if (!v || *v < 1) break;  // the reader rejects it
                if (*v > kMaxLatticeParticles) return true;
                product *= *v;
                if (product > kMaxLatticeParticles) return true;
            }
            lattice_total += product;
            if (lattice_total > kMaxLatticeParticles) return true;
        }
    }
    const YAML::Node walls = root["walls"];
    if (walls.IsSequence()) {
        for (const auto& w : walls) {
            if (!w.IsMap()) continue;
            const YAML::Node plane = w["plane"];
            if (plane.IsMap() && over(plane["subdivisions"], kMaxSubdivisions)) return true;
            const YAML::Node cylinder = w["cylinder"];
            if (cylinder.IsMap() && over(cylinder["segments"], kMaxSegments)) return true;
        }
    }
    return false;
}

void copy_into_base(const fs::path& from) {
    std::error_code ec;
    fs::copy_file(from, fs::path(g_base_dir) / from.filename(), fs::copy_options::overwrite_existing, ec);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const fs::path base = kiesel::fuzz::scratch_dir() / ("kiesel_fuzz_scene_" + std::to_string(::getpid()));
    fs::create_directories(base);
    g_base_dir = base.string();
    kiesel::fuzz::remove_at_exit(g_base_dir);
    const fs::path src(KIESEL_SOURCE_DIR);
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(src / "tests" / "data" / "scenes", ec))
        if (e.path().extension() != ".yaml") copy_into_base(e.path());
    copy_into_base(src / "examples" / "hopper" / "funnel.stl");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        if (too_expensive(YAML::Load(text))) return -1;  // -1: keep it out of the corpus
    } catch (const YAML::Exception&) {
        // Not YAML: parse_scene must reject it with an InputError.
    }
    try {
        const kiesel::Scene scene = kiesel::io::parse_scene(text, "fuzz.yaml", g_base_dir);
        (void)kiesel::sim::scene_warnings(scene);
    } catch (const kiesel::InputError&) {
        // Rejected with a located message: fine.
    }
    return 0;
}
