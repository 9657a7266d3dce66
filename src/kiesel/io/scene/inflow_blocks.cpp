// The `inflow` section: particles or agglomerates a dynamic generator inserts during the run. Each
// entry reserves the slots of every particle it can insert (the count follows from the mode and
// the times), with their material and radius drawn from the mixture (or the agglomerate's), and
// an agglomerate's bonds, their initial velocity drawn here from (seed, insertion index), and the
// step at which each insertion enters (core/scene.hpp InflowSpec); where each goes is decided
// during the run (sim/inflow.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "kiesel/core/counter_rng.hpp"
#include "kiesel/geometry/mixture_sampler.hpp"
#include "kiesel/geometry/volume.hpp"
#include "kiesel/io/scene/scene_parser.hpp"

namespace kiesel::io::scene_detail {
namespace {

// The first step whose time k dt is at or after t (within rounding: t = k dt counts as k).
std::uint64_t first_step_at(double t, double dt) {
    return static_cast<std::uint64_t>(std::max(0.0, std::ceil(t / dt - 1e-9)));
}

// A point uniform in the ball of radius 1 (rejection from the cube: exact, 52 % accepted).
Vec3 unit_ball(philox::Stream& rng) {
    for (;;) {
        const Vec3 v{2 * rng.uniform() - 1, 2 * rng.uniform() - 1, 2 * rng.uniform() - 1};
        if (norm2(v) <= 1) return v;
    }
}

}  // namespace

void Parser::read_inflows(const Field& f) {
    const std::vector<Field> items = list(f);
    for (std::size_t index = 0; index < items.size(); ++index) {
        const Field& item = items[index];
        const MapView m = map(item, {"name", "volume", "mixture", "agglomerate", "start", "end", "rate", "per_step",
                                     "total", "velocity", "angular_velocity", "seed", "max_tries", "insertions"});
        InflowSpec spec;
        spec.name = m.has("name") ? name(m.get("name")) : fmt::format("inflow[{}]", index);
        for (const InflowSpec& other : scene_.inflows)
            if (other.name == spec.name) fail(m.get("name"), "duplicate inflow name '" + spec.name + "'");

        // Where and what: a volume of `volumes`; a mixture of `mixtures` or an agglomerate.
        spec.volume = scene_.volumes[static_cast<std::size_t>(volume_ref(required(m, "volume")))];
        if (m.has("insertions")) {  // the scene writer's form: the insertions as drawn
            read_inflow_insertions(m, item, spec);
            scene_.inflows.push_back(std::move(spec));
            continue;
        }
        if (m.has("mixture") == m.has("agglomerate"))
            fail(m.has("mixture") ? m.get("agglomerate") : item,
                 "give exactly one of mixture (single spheres) and agglomerate (bonded agglomerates)");
        std::optional<geometry::MixtureSampler> sampler;
        std::optional<AgglomerateSource> agg;
        std::map<std::string, AliasTarget> aliases_of;
        real agg_temperature = 0;
        if (m.has("mixture")) {
            const Field mix_f = m.get("mixture");
            const int mix = mixture_ref(mix_f);
            try {
                sampler.emplace(scene_.mixtures[static_cast<std::size_t>(mix)], scene_.materials);
            } catch (const std::invalid_argument& e) {
                fail(mix_f, e.what());
            }
        } else {
            const Field af = m.get("agglomerate");
            const MapView am = map(af, {"file", "generate", "library", "materials", "temperature"});
            agg.emplace(read_agglomerate_source(am, af));
            if (am.has("materials")) read_alias_map(am.get("materials"), *agg, aliases_of);
            check_aliases_mapped(*agg, aliases_of, am.get("materials"), af);
            if (am.has("temperature")) agg_temperature = positive(am.get("temperature"));
            for (const AgglomerateParticle& ap : agg->agglomerate.particles) spec.body.push_back(ap.position);
            spec.bonds_per_unit = agg->agglomerate.bonds.size();
        }
        const std::size_t unit = spec.unit_size();
        const char* what = agg ? "agglomerates" : "particles";

        // When: one of rate, per_step, total, between start and end.
        const double dt = scene_.time_step;
        const double start = m.has("start") ? non_negative(m.get("start")) : 0.0;
        const Field end_f = m.get("end");
        const bool has_end = end_f.present;
        const double end = has_end ? positive(end_f) : start;
        if (has_end && !(end > start)) fail(end_f, fmt::format("must exceed start ({} s), got {} s", start, end));
        int modes = 0;
        for (const char* k : {"rate", "per_step", "total"}) modes += m.has(k) ? 1 : 0;
        if (modes != 1)
            fail(modes == 0 ? item : m.get(m.has("rate") ? "rate" : "per_step"),
                 "give exactly one of rate (particles per second), per_step (particles per step) or total");
        const std::uint64_t k_start = first_step_at(start, dt);
        // At most a scene's particles in all (checked below with the unit size); a count alone here.
        constexpr std::int64_t kMax = kMaxSceneParticles;
        std::vector<std::uint64_t>& steps = spec.steps;
        if (m.has("rate")) {
            const Field rf = m.get("rate");
            const double rate = positive(rf);
            if (!has_end) missing(end_f);
            const double count = std::floor(rate * (end - start) + 1e-9);
            if (count < 1)
                fail(rf, fmt::format("{} {}/s for {} s inserts no {}", rate, what, end - start,
                                     agg ? "agglomerate" : "particle"));
            if (count * static_cast<double>(unit) > static_cast<double>(kMax))
                fail(rf, fmt::format("{} {}/s for {} s would insert {:.3g} particles, more than a scene may "
                                     "hold ({})",
                                     rate, what, end - start, count * static_cast<double>(unit), kMax));
            // Particle i is due at start + i / rate, and enters at the first step at or after that.
            for (std::int64_t i = 0; i < static_cast<std::int64_t>(count); ++i)
                steps.push_back(first_step_at(start + static_cast<double>(i) / rate, dt));
        } else if (m.has("per_step")) {
            const Field pf = m.get("per_step");
            const auto per = static_cast<std::uint64_t>(integer(pf, 1, kMax));
            if (!has_end) missing(end_f);
            const std::uint64_t k_end = first_step_at(end, dt);  // steps k_start .. k_end - 1
            if (k_end <= k_start) fail(end_f, fmt::format("start and end lie within one time step ({} s)", dt));
            if (static_cast<double>(per) * static_cast<double>(k_end - k_start) * static_cast<double>(unit) >
                static_cast<double>(kMax))
                fail(pf, fmt::format("{} {} a step over {} steps are more particles than a scene may hold ({})", per,
                                     what, k_end - k_start, kMax));
            for (std::uint64_t k = k_start; k < k_end; ++k) steps.insert(steps.end(), per, k);
        } else {
            const Field tf = m.get("total");
            const auto total = static_cast<std::uint64_t>(integer(tf, 1, kMax));
            if (static_cast<double>(total) * static_cast<double>(unit) > static_cast<double>(kMax))
                fail(tf, fmt::format("{} {} of {} particles are more particles than a scene may hold ({})", total, what,
                                     unit, kMax));
            // Spread evenly over [start, end): particle i due at start + i (end - start) / total;
            // without an end, all at start.
            for (std::uint64_t i = 0; i < total; ++i)
                steps.push_back(
                    has_end
                        ? first_step_at(start + static_cast<double>(i) * (end - start) / static_cast<double>(total), dt)
                        : k_start);
        }
        if (static_cast<std::int64_t>(scene_.particles.size() + steps.size() * unit) > kMax)
            fail(item, fmt::format("the scene's particles and this inflow's {} are more than a scene may hold ({})",
                                   steps.size() * unit, kMax));
        const std::uint64_t last_step = first_step_at(scene_.end_time, dt);
        if (steps.front() >= last_step)
            scene_.warnings.push_back(
                fmt::format("inflow '{}' starts after the run's end_time ({} s): it inserts "
                            "nothing",
                            spec.name, scene_.end_time));
        else if (steps.back() >= last_step)
            scene_.warnings.push_back(fmt::format(
                "inflow '{}' goes on after the run's end_time ({} s): {} of its {} {} are inserted", spec.name,
                scene_.end_time, std::lower_bound(steps.begin(), steps.end(), last_step) - steps.begin(), steps.size(),
                what));

        // Initial velocity: fixed, or mean + a vector uniform in the ball of radius `spread`.
        Vec3 mean;
        double spread = 0;
        if (m.has("velocity")) {
            const Field vf = m.get("velocity");
            if (vf.node.IsMap()) {
                const MapView v = map(vf, {"mean", "spread"});
                mean = vec3(required(v, "mean"));
                spread = non_negative(required(v, "spread"));
            } else {
                mean = vec3(vf);
            }
        }
        // Initial angular velocity (rad/s), the same for every insertion; an agglomerate turns as a
        // rigid body, each particle's velocity gaining w x r where it is placed (sim/inflow.cpp).
        const Vec3 spin = m.has("angular_velocity") ? vec3(m.get("angular_velocity")) : Vec3{};
        spec.seed = m.has("seed") ? seed(m.get("seed")) : scene_.seed;
        if (m.has("max_tries")) spec.max_tries = static_cast<int>(integer(m.get("max_tries"), 1, 1'000'000));

        // The reserved particles, drawn from (seed, insertion index): inactive at the volume's
        // centre (an agglomerate unrotated about it) until their step.
        const geometry::Volume volume(spec.volume);  // checked by read_volumes
        const Vec3 centre = (volume.bounds().min + volume.bounds().max) * 0.5;
        spec.first = scene_.particles.size();
        spec.first_bond = scene_.bonds.size();
        scene_.particles.reserve(scene_.particles.size() + steps.size() * unit);
        std::size_t where = 0;
        if (agg) {
            bond_sources_.push_back(
                fmt::format("{}:{} ({}, agglomerate {})", file_, item.line, m.get("agglomerate").path, agg->source));
            where = bond_sources_.size() - 1;
            for (const std::string& alias : agg->aliases)
                if (std::any_of(agg->agglomerate.bonds.begin(), agg->agglomerate.bonds.end(),
                                [&](const AgglomerateBond& b) { return b.material == alias; }))
                    bond_materials_.emplace_back(aliases_of.at(alias).material, aliases_of.at(alias).at);
        }
        for (std::size_t k = 0; k < steps.size(); ++k) {
            Vec3 velocity = mean;
            if (spread > 0) {
                philox::Stream rng(spec.seed, k, kInflowVelocityStream);
                velocity += unit_ball(rng) * spread;
            }
            ParticleInit p;
            p.insert_time = static_cast<double>(steps[k]) * dt;
            p.velocity = velocity;
            p.angular_velocity = spin;
            if (!agg) {
                const geometry::MixtureDraw d = sampler->draw(spec.seed, k);
                p.radius = p.contact_radius = d.radius;
                p.material = d.material;
                p.position = centre;
                scene_.particles.push_back(p);
                continue;
            }
            const std::size_t base = scene_.particles.size();
            for (const AgglomerateParticle& ap : agg->agglomerate.particles) {
                p.position = centre + ap.position;
                p.radius = ap.radius;
                p.contact_radius = ap.contact_radius;
                p.material = aliases_of.at(ap.material).material;
                p.temperature = agg_temperature;
                scene_.particles.push_back(p);
            }
            for (const AgglomerateBond& ab : agg->agglomerate.bonds) {
                BondSpec b;
                b.i = static_cast<int>(base) + ab.i;
                b.j = static_cast<int>(base) + ab.j;
                b.diameter = ab.diameter;
                // The file's length, or the centre distance in the agglomerate's own frame (the
                // same wherever and however it is placed).
                const real in_frame =
                    norm(spec.body[static_cast<std::size_t>(ab.j)] - spec.body[static_cast<std::size_t>(ab.i)]);
                b.initial_length = ab.initial_length > 0 ? ab.initial_length : in_frame;
                b.material = aliases_of.at(ab.material).material;
                const std::string why = add_bond(b, ab.initial_length > 0 || in_frame > 0, where, false);
                if (!why.empty())
                    fail(m.get("agglomerate"), fmt::format("bond {}-{} of the agglomerate: {}", ab.i, ab.j, why));
            }
        }
        scene_.inflows.push_back(std::move(spec));
    }
}

}  // namespace kiesel::io::scene_detail
