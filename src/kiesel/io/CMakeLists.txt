add_library(kiesel_io STATIC
  results_writer.cpp
  results_reader.cpp
  results_summary.cpp
  results_check.cpp
  results_format.cpp
  results_tools.cpp
  frame_interpolation.cpp
  vtk_writer.cpp
  stl_reader.cpp
  stl_writer.cpp
  scene_reader.cpp
  scene_checks.cpp
)
target_link_libraries(kiesel_io PUBLIC kiesel_sim kiesel_geometry yaml-cpp fmt::fmt)
target_include_directories(kiesel_io PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(kiesel_io PRIVATE ${HDF5_C_LIBRARIES})
