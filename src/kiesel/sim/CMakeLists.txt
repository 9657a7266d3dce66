add_library(kiesel_sim STATIC
  particle_state.cpp
  wall_set.cpp
  simulator.cpp
)
target_link_libraries(kiesel_sim PUBLIC kiesel_models kiesel_geometry kiesel_nsearch OpenMP::OpenMP_CXX)
