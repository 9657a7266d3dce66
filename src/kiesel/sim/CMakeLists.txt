add_library(kiesel_sim STATIC
  simulator.cpp
)
target_link_libraries(kiesel_sim PUBLIC kiesel_models kiesel_geometry PRIVATE OpenMP::OpenMP_CXX)
