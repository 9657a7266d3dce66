// An inflow in the form the scene writer gives it (`inflow[k].insertions`, docs/scene.md "Saving
// scenes"): not the rule that makes the insertions (a mixture or agglomerate, a rate, a velocity
// spread), which a Scene no longer holds, but what the rule made when the scene was read: the step of
// every insertion, each reserved particle's material, radii and initial velocity and, for
// agglomerates, the body and the bonds of one agglomerate. Reading it reserves the same slots as the
// rule did, so the re-read scene runs to the same bits.
#include <fmt/format.h>

#include <algorithm>

#include "kiesel/geometry/volume.hpp"
#include "kiesel/io/scene/scene_parser.hpp"

namespace kiesel::io::scene_detail {

void Parser::read_inflow_insertions(const MapView& m, const Field& item, InflowSpec& spec) {
    for (const char* key :
         {"mixture", "agglomerate", "start", "end", "rate", "per_step", "total", "velocity", "angular_velocity"})
        if (m.has(key))
            fail(m.get(key), std::string("an inflow with `insertions` gives its particles there, not by ") + key);
    spec.seed = m.has("seed") ? seed(m.get("seed")) : scene_.seed;
    if (m.has("max_tries")) spec.max_tries = static_cast<int>(integer(m.get("max_tries"), 1, 1'000'000));
    const Field f = m.get("insertions");
    const MapView im = map(f, {"steps", "body", "particles", "bonds"});
    const Field steps_f = required(im, "steps");
    for (const Field& s : list(steps_f)) {
        const auto k = static_cast<std::uint64_t>(integer(s, 0, std::numeric_limits<std::int64_t>::max()));
        if (!spec.steps.empty() && k < spec.steps.back())
            fail(s, fmt::format("the steps must not decrease: {} after {}", k, spec.steps.back()));
        spec.steps.push_back(k);
    }
    if (spec.steps.empty()) fail(steps_f, "an inflow inserts at least once");
    if (im.has("body"))
        for (const Field& b : list(im.get("body"))) spec.body.push_back(vec3(b));
    const Field pf = required(im, "particles");
    const std::vector<Field> items = list(pf);
    const std::size_t unit = spec.unit_size();
    if (items.size() != spec.steps.size() * unit)
        fail(pf, fmt::format("expected {} particles ({} insertions of {}), got {}", spec.steps.size() * unit,
                             spec.steps.size(), unit, items.size()));
    if (static_cast<std::int64_t>(scene_.particles.size() + items.size()) > kMaxSceneParticles)
        fail(item, fmt::format("the scene's particles and this inflow's {} are more than a scene may hold ({})",
                               items.size(), kMaxSceneParticles));
    // Reserved particles wait at the volume's centre (an agglomerate unrotated about it), as the rule's.
    const geometry::Volume volume(spec.volume);
    const Vec3 centre = (volume.bounds().min + volume.bounds().max) * 0.5;
    spec.first = scene_.particles.size();
    spec.first_bond = scene_.bonds.size();
    for (std::size_t n = 0; n < items.size(); ++n) {
        const MapView pm =
            map(items[n], {"radius", "contact_radius", "material", "velocity", "angular_velocity", "temperature"});
        ParticleInit p;
        p.radius = positive(required(pm, "radius"));
        p.contact_radius = pm.has("contact_radius") ? positive(pm.get("contact_radius")) : p.radius;
        if (p.contact_radius < p.radius)
            fail(pm.get("contact_radius"),
                 fmt::format("contact_radius {} is smaller than radius {}", p.contact_radius, p.radius));
        p.material = material_ref(required(pm, "material"));
        if (pm.has("velocity")) p.velocity = vec3(pm.get("velocity"));
        if (pm.has("angular_velocity")) p.angular_velocity = vec3(pm.get("angular_velocity"));
        if (pm.has("temperature")) p.temperature = positive(pm.get("temperature"));
        p.insert_time = static_cast<double>(spec.steps[n / unit]) * scene_.time_step;
        p.position = spec.body.empty() ? centre : centre + spec.body[n % unit];
        scene_.particles.push_back(p);
    }
    if (!im.has("bonds")) return;
    if (spec.body.empty()) fail(im.get("bonds"), "only an inflow of agglomerates (with a body) has bonds");
    bond_sources_.push_back(fmt::format("{}:{} ({})", file_, f.line, f.path));
    const std::size_t where = bond_sources_.size() - 1;
    std::vector<BondSpec> one;  // the bonds of one agglomerate, indices into its body
    for (const Field& b : list(im.get("bonds"))) {
        const MapView bm = map(b, {"particles", "diameter", "initial_length", "material"});
        const Field ij_f = required(bm, "particles");
        if (!ij_f.node.IsSequence() || ij_f.node.size() != 2)
            fail(ij_f, "expected 2 indices into the body, got " + describe(ij_f.node));
        const std::vector<Field> ij = list(ij_f);
        BondSpec x;
        x.i = static_cast<int>(integer(ij[0], 0, static_cast<std::int64_t>(unit) - 1));
        x.j = static_cast<int>(integer(ij[1], 0, static_cast<std::int64_t>(unit) - 1));
        x.diameter = positive(required(bm, "diameter"));
        x.initial_length = positive(required(bm, "initial_length"));
        const Field mat_f = required(bm, "material");
        x.material = material_ref(mat_f);
        bond_materials_.emplace_back(x.material, mat_f);
        one.push_back(x);
    }
    spec.bonds_per_unit = one.size();
    for (std::size_t k = 0; k < spec.steps.size(); ++k) {
        const int base = static_cast<int>(spec.first + k * unit);
        for (BondSpec b : one) {
            b.i += base;
            b.j += base;
            const std::string why = add_bond(b, true, where, false);
            if (!why.empty())
                fail(im.get("bonds"), fmt::format("bond {}-{} of the body: {}", b.i - base, b.j - base, why));
        }
    }
}

}  // namespace kiesel::io::scene_detail
