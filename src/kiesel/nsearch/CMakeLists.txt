add_library(kiesel_nsearch STATIC
  cell_list.cpp
  pair_list.cpp
  wall_list.cpp
  skin_tuner.cpp
)
target_link_libraries(kiesel_nsearch PUBLIC kiesel_core kiesel_geometry OpenMP::OpenMP_CXX)
