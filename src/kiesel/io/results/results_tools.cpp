#include "kiesel/io/results/results_tools.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "kiesel/core/error.hpp"
#include "kiesel/io/results/results_writer.hpp"

namespace kiesel::io {

namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    return fs::equivalent(a, b, ec) && !ec;
}

void refuse_overwriting_input(const std::string& output, const std::string& input) {
    if (same_file(output, input))
        throw InputError(output, 0, "", "the output is the input file " + input + "; choose another with -o");
}

// Frame `index` of `from`.
struct FrameRef {
    const ResultsReader* from;
    std::size_t index;
};

std::vector<FrameRef> frames_of(const ResultsReader& from, const std::vector<std::size_t>& indices) {
    std::vector<FrameRef> refs;
    for (std::size_t k : indices) refs.push_back({&from, k});
    return refs;
}

// Writes `frames` to `output` with `scene` and `contents`; a failure removes the half-made output.
ToolSummary copy_frames(const std::vector<FrameRef>& frames, const std::string& output, const Scene& scene,
                        const ResultsContents& contents, ToolSummary summary) {
    summary.output = output;
    ResultsWriter writer(output, scene, contents);
    try {
        const FrameRef* prev = nullptr;
        for (const FrameRef& ref : frames) {
            Frame f = ref.from->read_frame(ref.index);
            // The collision records written with the input's frames since the frame copied before
            // from the same input (or with this frame alone): thin keeps them all, cut those that
            // ended in its window, merge each input's up to the join.
            if (contents.collisions) {
                const std::size_t after = prev && prev->from == ref.from ? prev->index + 1 : ref.index;
                f.collisions = ref.from->collisions_between(after, ref.index + 1);
            }
            prev = &ref;
            if (summary.frames_out == 0) summary.first_time = f.time;
            summary.last_time = f.time;
            writer.write_frame(f);
            ++summary.frames_out;
        }
        writer.close();
    } catch (...) {
        writer.discard();  // closes; a half-made output is of no use (a symlink's target goes, not the link)
        throw;
    }
    return summary;
}

// Bit for bit: a continuation reads its bonds from the same scene.
bool same_bond(const BondSpec& x, const BondSpec& y) {
    return x.i == y.i && x.j == y.j && std::memcmp(&x.diameter, &y.diameter, sizeof(real)) == 0 &&
           std::memcmp(&x.initial_length, &y.initial_length, sizeof(real)) == 0 && x.material == y.material;
}

// Every field of two bond states bit for bit (not the struct's padding).
bool same_bond_state(const BondState& x, const BondState& y) {
    const auto same = [](const auto& u, const auto& v) { return std::memcmp(&u, &v, sizeof u) == 0; };
    return same(x.tangential_displacement, y.tangential_displacement) && same(x.torsion_moment, y.torsion_moment) &&
           same(x.bending_moment, y.bending_moment) && same(x.axis, y.axis) &&
           same(x.tangential_plastic, y.tangential_plastic) && same(x.normal_plastic_strain, y.normal_plastic_strain) &&
           same(x.model_state, y.model_state) && x.broken == y.broken;
}

std::string describe_mismatch(const ResultsReader& a, const ResultsReader& b) {
    if (a.particle_count() != b.particle_count())
        return fmt::format("{} particles against {}", a.particle_count(), b.particle_count());
    for (std::size_t i = 0; i < a.particle_count(); ++i) {
        if (a.radius()[i] != b.radius()[i] || a.contact_radius()[i] != b.contact_radius()[i])
            return fmt::format("particle {} has another radius or contact radius", i);
        if (a.material()[i] != b.material()[i]) return fmt::format("particle {} has another material", i);
    }
    if (a.materials().size() != b.materials().size())
        return fmt::format("{} materials against {}", a.materials().size(), b.materials().size());
    for (std::size_t k = 0; k < a.materials().size(); ++k) {
        const Material &x = a.materials()[k], &y = b.materials()[k];
        if (x.name != y.name || x.density != y.density || x.youngs_modulus != y.youngs_modulus ||
            x.poisson_ratio != y.poisson_ratio)
            return fmt::format("material {} ('{}' against '{}') differs", k, x.name, y.name);
    }
    if (a.wall_count() != b.wall_count()) return fmt::format("{} walls against {}", a.wall_count(), b.wall_count());
    for (std::size_t w = 0; w < a.wall_count(); ++w) {
        const WallSpec &x = a.walls()[w], &y = b.walls()[w];
        if (x.name != y.name || x.material != y.material || x.rotation_center != y.rotation_center ||
            x.mesh.vertices != y.mesh.vertices || x.mesh.triangles != y.mesh.triangles)
            return fmt::format("wall {} ('{}' against '{}') differs", w, x.name, y.name);
    }
    if (a.bond_count() != b.bond_count()) return fmt::format("{} bonds against {}", a.bond_count(), b.bond_count());
    for (std::size_t k = 0; k < a.bond_count(); ++k)
        if (!same_bond(a.bonds()[k], b.bonds()[k])) return fmt::format("bond {} differs", k);
    if (a.bond_model() != b.bond_model())
        return fmt::format("other solid-bond models ('{}' against '{}')", a.bond_model(), b.bond_model());
    // The output holds one set of optional datasets: a part without one would lose data.
    const ResultsContents &ca = a.contents(), &cb = b.contents();
    if (ca.temperature != cb.temperature)
        return fmt::format("temperatures only in the {} file", ca.temperature ? "first" : "second");
    if (ca.pair_aux != cb.pair_aux || ca.wall_aux != cb.wall_aux)
        return "the contact history's aux values are not in both files";
    if (ca.pair_rolling != cb.pair_rolling || ca.wall_rolling != cb.wall_rolling)
        return "the contact history's rolling springs are not in both files";
    if (ca.displacement != cb.displacement)
        return fmt::format("periodic displacements only in the {} file", ca.displacement ? "first" : "second");
    return {};
}

// The run parameters a resumed run keeps (it re-reads them from the stored scene): another value
// means B is another simulation.
std::string describe_run_mismatch(const ResultsReader& a, const ResultsReader& b) {
    if (a.time_step() != b.time_step())
        return fmt::format("another time step ({:g} s against {:g} s)", b.time_step(), a.time_step());
    if (a.seed() != b.seed()) return fmt::format("another seed ({} against {})", b.seed(), a.seed());
    if (a.pp_model() != b.pp_model())
        return fmt::format("other particle-particle models ('{}' against '{}')", b.pp_model(), a.pp_model());
    if (a.pw_model() != b.pw_model())
        return fmt::format("other particle-wall models ('{}' against '{}')", b.pw_model(), a.pw_model());
    if (a.gravity() != b.gravity()) {
        const Vec3 ga = a.gravity(), gb = b.gravity();
        return fmt::format("another gravity (({:g}, {:g}, {:g}) against ({:g}, {:g}, {:g}) m/s^2)", gb.x, gb.y, gb.z,
                           ga.x, ga.y, ga.z);
    }
    return {};
}

// The first particle (wall) whose state in `x` is not bit for bit that in `y`, as "particle i's
// position differs: ..." (empty when all agree). A resumed run writes the state it starts from
// unchanged, so a difference in any bit means another run.
std::string state_difference(const Frame& x, const Frame& y) {
    const std::pair<const char*, const std::vector<Vec3> Frame::*> vectors[] = {
        {"position", &Frame::position}, {"velocity", &Frame::velocity}, {"angular velocity", &Frame::angular_velocity}};
    for (const auto& [name, m] : vectors) {
        const std::vector<Vec3>&u = x.*m, &v = y.*m;
        for (std::size_t i = 0; i < std::min(u.size(), v.size()); ++i)
            if (std::memcmp(&u[i], &v[i], sizeof(Vec3)) != 0)
                return fmt::format(
                    "particle {}'s {} differs: ({:.17g}, {:.17g}, {:.17g}) against ({:.17g}, {:.17g}, "
                    "{:.17g})",
                    i, name, u[i].x, u[i].y, u[i].z, v[i].x, v[i].y, v[i].z);
    }
    for (std::size_t i = 0; i < std::min(x.orientation.size(), y.orientation.size()); ++i)
        if (std::memcmp(&x.orientation[i], &y.orientation[i], sizeof(Quat)) != 0)
            return fmt::format("particle {}'s orientation differs", i);
    for (std::size_t w = 0; w < std::min(x.walls.size(), y.walls.size()); ++w)
        if (std::memcmp(&x.walls[w].offset, &y.walls[w].offset, sizeof(Vec3)) != 0 ||
            std::memcmp(&x.walls[w].rotation, &y.walls[w].rotation, sizeof(Quat)) != 0)
            return fmt::format("wall {}'s offset or rotation differs", w);
    // A force-driven wall's velocities and interval are state too (sim/wall_set.hpp).
    for (std::size_t w = 0; w < std::min(x.walls.size(), y.walls.size()); ++w)
        if (std::memcmp(&x.walls[w].velocity, &y.walls[w].velocity, sizeof(Vec3)) != 0 ||
            std::memcmp(&x.walls[w].angular_velocity, &y.walls[w].angular_velocity, sizeof(Vec3)) != 0 ||
            x.walls[w].motion_interval != y.walls[w].motion_interval)
            return fmt::format("wall {}'s velocity or motion interval differs", w);
    for (std::size_t k = 0; k < std::min(x.bond_state.size(), y.bond_state.size()); ++k)
        if (!same_bond_state(x.bond_state[k], y.bond_state[k])) return fmt::format("bond {}'s state differs", k);
    return {};
}

// Out of line with `why` a run-time value (gcc 12 warns -Wrestrict, a false positive, when
// InputError's message building is inlined with constant parts).
[[noreturn]] [[gnu::noinline]] void refuse_merge(const std::string& first, const std::string& second,
                                                 const std::string& why) {
    throw InputError(second, 0, "", "not a continuation of " + first + ": " + why);
}

// The index of A's frame that `start` (B's first frame) is: same time, step and state. Else
// InputError says why B is not A's continuation. Found by its time (bit for bit: a resumed run
// carries the time it resumes from), so only that frame of A is read.
std::size_t find_start(const ResultsReader& a, const ResultsReader& b, const Frame& start) {
    auto refuse = [&](const std::string& why) { refuse_merge(a.path(), b.path(), why); };
    const std::vector<double> ta = a.times();
    const std::string b_starts = fmt::format("it starts at t = {:g} s (step {})", start.time, start.step);
    for (std::size_t k = ta.size(); k-- > 0;) {
        if (ta[k] != start.time) continue;
        const Frame f = a.read_frame(k);
        if (f.step != start.step)
            refuse(fmt::format("{}, but {}'s frame {} at that time is step {}", b_starts, a.path(), k, f.step));
        if (const std::string diff = state_difference(start, f); !diff.empty())
            refuse(
                fmt::format("{}, as {}'s frame {}, but not in its state: {}; another run "
                            "(another seed or initial state?)",
                            b_starts, a.path(), k, diff));
        return k;
    }
    if (start.time > ta.back())
        refuse_merge(a.path(), b.path(),
                     fmt::format("{}, but {} ends at t = {:g} s (step {}): a gap between them", b_starts, a.path(),
                                 ta.back(), a.read_frame(ta.size() - 1).step));
    if (start.time < ta.front())
        refuse_merge(a.path(), b.path(),
                     fmt::format("{}, before {} starts (t = {:g} s): does it come before it? Then swap the two",
                                 b_starts, a.path(), ta.front()));
    refuse_merge(a.path(), b.path(),
                 fmt::format("{}, the time of no frame of {} (t = {:g} .. {:g} s, every {:g} s)", b_starts, a.path(),
                             ta.front(), ta.back(), a.save_interval()));
}

}  // namespace

std::string derived_output_path(const std::string& input, const std::string& suffix) {
    fs::path p(input);
    return p.replace_filename(p.stem().string() + suffix).string();
}

Scene scene_of(const ResultsReader& r) {
    Scene s;
    // The absolute path where the input has one: the tool may run in another directory than the
    // run did, and a resume from the output looks for the scene's files by this path.
    s.source_file = r.source_file_absolute().empty() ? r.source_file() : r.source_file_absolute();
    s.source_text = r.scene_text();
    s.libraries = r.libraries();
    s.materials = r.materials();
    s.time_step = r.time_step();
    s.end_time = r.end_time();
    s.save_interval = r.save_interval();
    s.gravity = r.gravity();
    s.seed = r.seed();
    s.particle_particle = models_from_names(r.pp_model());
    s.particle_wall = models_from_names(r.pw_model());
    s.particles.resize(r.particle_count());
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        s.particles[i].radius = r.radius()[i];
        s.particles[i].contact_radius = r.contact_radius()[i];
        s.particles[i].material = r.material()[i];
        if (!r.insert_time().empty()) s.particles[i].insert_time = r.insert_time()[i];
    }
    s.walls = r.walls();
    s.bonds = r.bonds();
    if (!s.bonds.empty()) s.solid_bond = models_from_names(r.bond_model());
    return s;
}

ToolSummary cut_results(const std::string& input, const std::string& output, double from, double to) {
    if (std::isnan(from) || std::isnan(to)) throw InputError(input, 0, "", "--from and --to must be numbers");
    if (from > to) throw InputError(input, 0, "", fmt::format("--from {:g} s is after --to {:g} s", from, to));
    refuse_overwriting_input(output, input);
    const ResultsReader in(input);
    const std::vector<double> times = in.times();
    const double dt = in.time_step();
    const double tol = std::isfinite(dt) && dt > 0 ? 1e-6 * dt : 0.0;
    std::vector<std::size_t> keep;
    for (std::size_t k = 0; k < times.size(); ++k)
        if (times[k] >= from - tol && times[k] <= to + tol) keep.push_back(k);
    if (keep.empty())
        throw InputError(input, 0, "",
                         times.empty()
                             ? std::string("the file holds no frames")
                             : fmt::format("no frame between {:g} and {:g} s (the file holds t = {:g} .. {:g} s)", from,
                                           to, times.front(), times.back()));
    ToolSummary summary;
    summary.frames_in = times.size();
    return copy_frames(frames_of(in, keep), output, scene_of(in), in.contents(), summary);
}

ToolSummary thin_results(const std::string& input, const std::string& output, std::size_t every) {
    if (every == 0) throw InputError(input, 0, "", "--every must be at least 1");
    refuse_overwriting_input(output, input);
    const ResultsReader in(input);
    const std::size_t n = in.frame_count();
    if (n == 0) throw InputError(input, 0, "", "the file holds no frames");
    std::vector<std::size_t> keep;
    for (std::size_t k = 0; k < n; k += every) keep.push_back(k);
    if (keep.back() != n - 1) keep.push_back(n - 1);
    ToolSummary summary;
    summary.frames_in = n;
    return copy_frames(frames_of(in, keep), output, scene_of(in), in.contents(), summary);
}

ToolSummary merge_results(const std::string& first, const std::string& second, const std::string& output) {
    refuse_overwriting_input(output, first);
    refuse_overwriting_input(output, second);
    const ResultsReader a(first), b(second);
    auto refuse = [&](const std::string& why) { refuse_merge(first, second, why); };
    if (const std::string why = describe_mismatch(a, b); !why.empty()) refuse("the scenes differ (" + why + ")");
    if (const std::string why = describe_run_mismatch(a, b); !why.empty()) refuse(why);
    if (a.frame_count() == 0 && b.frame_count() == 0) throw InputError(first, 0, "", "neither file holds a frame");
    if (a.frame_count() == 0) throw InputError(first, 0, "", "the file holds no frames: nothing to continue");
    if (b.frame_count() == 0) refuse("the file holds no frames (a resumed run writes the state it resumed from first)");

    // A resumed run's file starts with the state it resumed from, one of A's frames (the last one
    // holding a contact history): find it.
    const Frame start = b.read_frame(0);
    const std::size_t join = find_start(a, b, start);
    const std::size_t na = a.frame_count(), nb = b.frame_count();
    std::vector<FrameRef> frames;
    for (std::size_t k = 0; k <= join; ++k) frames.push_back({&a, k});
    for (std::size_t k = 1; k < nb; ++k) frames.push_back({&b, k});
    ToolSummary summary;
    summary.frames_in = na + nb;
    if (join + 1 < na) {
        const std::vector<double> ta = a.times();
        const std::string dropped = join + 2 == na ? fmt::format("frame {} (t = {:g} s) is", join + 1, ta[join + 1])
                                                   : fmt::format("frames {} .. {} (t = {:g} .. {:g} s) are", join + 1,
                                                                 na - 1, ta[join + 1], ta.back());
        summary.warnings.push_back(
            fmt::format("{} resumes from frame {} (t = {:g} s), not from the last, of {}: its {} "
                        "dropped, {}'s frames replace them",
                        second, join, ta[join], first, dropped, second));
    }
    return copy_frames(frames, output, scene_of(b), b.contents(), summary);
}

}  // namespace kiesel::io
