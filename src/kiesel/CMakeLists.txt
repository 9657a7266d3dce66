# Libraries, one per module. Dependencies point one way: the target links say it, and
# scripts/check-layers.sh (run by scripts/test.sh) checks the includes against the same rule:
#   core <- geometry;  core <- models (header-only) <- catalog;  core <- integrate (header-only)
#   {models, geometry, integrate} <- contact (header-only: the host/device step code both engines share)
#   {core, geometry} <- nsearch
#   {contact, nsearch, integrate, catalog} <- sim (the engines)
#   {catalog, geometry} <- io/scene;  core <- io/results;  {io/results, geometry} <- io/export
#   {io, geometry, nsearch, catalog, models} <- analysis (analysers over results files)
#   {sim, io, analysis} <- run (the run protocol: results file, cadence, stop, callbacks; the
#                               scene's monitors are evaluated by the analysers at every save)
#   {run, analysis} <- apps (kiesel_cli, the `kiesel` program); sim <- apps/kiesel-gui (the
#                        periodic box it draws is sim::box_at, the engines' closed form)
add_library(kiesel_core INTERFACE)
target_link_libraries(kiesel_core INTERFACE kiesel_options)

add_subdirectory(geometry)
add_library(kiesel_models INTERFACE)
target_link_libraries(kiesel_models INTERFACE kiesel_core)
add_subdirectory(catalog)
add_library(kiesel_integrate INTERFACE)
target_link_libraries(kiesel_integrate INTERFACE kiesel_core)
add_library(kiesel_contact INTERFACE)
target_link_libraries(kiesel_contact INTERFACE kiesel_models kiesel_geometry kiesel_integrate)
add_subdirectory(nsearch)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(analysis)
add_subdirectory(run)
