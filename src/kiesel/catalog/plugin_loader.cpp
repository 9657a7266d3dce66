#include "kiesel/catalog/plugin_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>

#include "kiesel/catalog/builders.hpp"

namespace kiesel::catalog {
namespace {

std::string text(const char* s) { return s ? std::string(s) : std::string(); }

kiesel_pair_materials pair_materials(const PairInputs& in) {
    return {in.a.density,
            in.a.youngs_modulus,
            in.a.poisson_ratio,
            in.b.density,
            in.b.youngs_modulus,
            in.b.poisson_ratio,
            in.interaction.restitution,
            in.interaction.sliding_friction,
            in.interaction.rolling_friction};
}

// Calls the plugin's prepare() for one material pair.
models::PluginModel prepare(const kiesel_model& m, const std::vector<std::string>& names, const PairInputs& in) {
    std::vector<double> values;
    for (const std::string& n : names) values.push_back(in.parameters.at(n));
    models::PluginModel out;
    out.evaluate = m.evaluate;
    const kiesel_pair_materials mats = pair_materials(in);
    char error[256] = {};
    if (m.prepare && m.prepare(&mats, values.data(), out.prepared, error) != 0) {
        error[255] = '\0';
        throw std::runtime_error("plugin model '" + text(m.name) + "' rejected the materials '" + in.a.name +
                                 "' and '" + in.b.name + "': " + (error[0] ? error : "no reason given"));
    }
    return out;
}

ModelInfo describe(const kiesel_model& m, const std::string& file) {
    const auto fail = [&](const std::string& why) { throw std::runtime_error(file + ": " + why); };
    if (!m.name || !*m.name) fail("a model has no name");
    if (m.family != KIESEL_PARTICLE_PARTICLE && m.family != KIESEL_PARTICLE_WALL)
        fail("model '" + text(m.name) + "' has an unknown family " + std::to_string(m.family));
    if (m.role != KIESEL_CONTACT_MODEL && m.role != KIESEL_ADDITIVE_MODEL)
        fail("model '" + text(m.name) + "' has an unknown role " + std::to_string(m.role));
    if (!m.evaluate) fail("model '" + text(m.name) + "' has no evaluate function");
    if (m.parameter_count < 0 || (m.parameter_count > 0 && !m.parameters))
        fail("model '" + text(m.name) + "' declares parameters but gives no list");
    ModelInfo info;
    info.name = m.name;
    info.family = m.family == KIESEL_PARTICLE_PARTICLE ? Family::ParticleParticle : Family::ParticleWall;
    info.role = m.role == KIESEL_CONTACT_MODEL ? Role::Contact : Role::Additive;
    info.law = text(m.law);
    info.uses_aux = true;  // unknown: keep it for restarts
    info.uses_temperature = false;
    info.device = false;
    info.reference = "plugin " + file;
    std::vector<std::string> names;
    for (int i = 0; i < m.parameter_count; ++i) {
        const kiesel_parameter_info& p = m.parameters[i];
        if (!p.name || !*p.name) fail("model '" + info.name + "': parameter " + std::to_string(i) + " has no name");
        info.parameters.push_back({p.name, text(p.unit), p.default_value, text(p.description), Constraint::Any});
        names.push_back(p.name);
    }
    const kiesel_model copy = m;
    const bool contact = info.role == Role::Contact;
    builders::set_family_builder(info, [copy, names, contact](const PairInputs& in, auto& p) {
        if (contact) {
            p.kind = decltype(p.kind)::plugin;
            p.plugin = prepare(copy, names, in);
        } else {
            p.use_additive_plugin = true;
            p.additive_plugin = prepare(copy, names, in);
        }
    });
    return info;
}

std::mutex& loader_mutex() {
    static std::mutex m;
    return m;
}

}  // namespace

void load_plugin(const std::string& path) {
    static std::set<std::string> loaded;
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
    const std::string key = ec ? path : canonical.string();
    const std::lock_guard<std::mutex> lock(loader_mutex());
    if (loaded.count(key)) return;
    if (!std::filesystem::exists(key, ec)) throw std::runtime_error(path + ": plugin file does not exist");
    // RTLD_NODELETE: models keep pointers into the library for the life of the process.
    void* handle = dlopen(key.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!handle) throw std::runtime_error(path + ": cannot load plugin: " + text(dlerror()));
    auto entry = reinterpret_cast<kiesel_plugin_entry_fn>(dlsym(handle, "kiesel_plugin_entry"));
    if (!entry)
        throw std::runtime_error(path +
                                 ": not a Kiesel plugin (no function kiesel_plugin_entry; see plugins/template)");
    const kiesel_plugin* plugin = entry();
    if (!plugin) throw std::runtime_error(path + ": kiesel_plugin_entry returned nothing");
    if (plugin->api_version != KIESEL_PLUGIN_API_VERSION)
        throw std::runtime_error(path + ": plugin built for API version " + std::to_string(plugin->api_version) +
                                 ", this Kiesel has version " + std::to_string(KIESEL_PLUGIN_API_VERSION) +
                                 "; rebuild it against these headers");
    if (plugin->model_count < 1 || !plugin->models) throw std::runtime_error(path + ": plugin declares no models");
    std::vector<ModelInfo> infos;
    for (int i = 0; i < plugin->model_count; ++i) infos.push_back(describe(plugin->models[i], path));
    for (ModelInfo& info : infos) register_model(std::move(info));
    loaded.insert(key);
}

std::vector<std::string> load_plugins_from_environment() {
    std::vector<std::string> paths;
    const char* env = std::getenv("KIESEL_PLUGIN_PATH");
    if (!env) return paths;
    const std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(':', start), list.size());
        const std::string p = list.substr(start, end - start);
        if (!p.empty()) {
            load_plugin(p);
            paths.push_back(p);
        }
        start = end + 1;
    }
    return paths;
}

}  // namespace kiesel::catalog
