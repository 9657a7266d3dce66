# Analysers over results files (docs/analysis.md): reads through io::ResultsReader only, never the
# engines. Its public API (analysis.hpp) is what the Python module binds.
add_library(kiesel_analysis STATIC
  analyze.cpp
  contact_search.cpp
  mixing.cpp
  monitor_set.cpp
  sphere_overlap.cpp
  spec_file.cpp
  static_data.cpp
  table_output.cpp
)
target_link_libraries(kiesel_analysis PUBLIC kiesel_scene kiesel_results kiesel_geometry yaml-cpp fmt::fmt)
