#pragma once
#include <string>
#include <vector>

namespace kiesel::catalog {

// Loads a model plugin (a shared library exporting kiesel_plugin_entry, see
// plugin_api.h) and registers its models in the catalogue. Loading the same
// file twice is a no-op. Throws std::runtime_error naming the file and the
// problem (not found, not a Kiesel plugin, wrong API version, a model name
// that clashes, a malformed description).
void load_plugin(const std::string& path);

// The plugins named by the environment variable KIESEL_PLUGIN_PATH (paths
// separated by ':'), loaded once per process; returns the paths loaded.
std::vector<std::string> load_plugins_from_environment();

}  // namespace kiesel::catalog
