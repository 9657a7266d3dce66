# Input and output, three libraries that know nothing of the engines:
#   kiesel_scene    scene files (YAML) and STL meshes -> Scene
#   kiesel_results  the HDF5 results file: writer, reader, checker, cut/thin/merge, summary
#   kiesel_export   ParaView (VTK XML) and STL output
# kiesel_io is all three.
add_library(kiesel_scene STATIC
  scene/scene_reader.cpp
  scene/monitors_section.cpp
  scene/yaml_fields.cpp
  scene/model_specs.cpp
  scene/particle_blocks.cpp
  scene/wall_motion.cpp
  scene/wall_shapes.cpp
  scene/volume_section.cpp
  scene/mixture_section.cpp
  scene/generate_block.cpp
  scene/bond_blocks.cpp
  scene/periodic_domain.cpp
  scene/inflow_blocks.cpp
  scene/inflow_insertions.cpp
  scene/scene_writer.cpp
  scene/scene_writer_sections.cpp
  scene/gap_pairs.cpp
  scene/agglomerate_file.cpp
  scene/temperature_laws.cpp
  scene/library_files.cpp
  scene/agglomerate_blocks.cpp
  scene/sphere_agglomerate.cpp
  scene/stl_reader.cpp
)
target_link_libraries(kiesel_scene PUBLIC kiesel_catalog kiesel_geometry yaml-cpp fmt::fmt)

add_library(kiesel_results STATIC
  results/results_writer.cpp
  results/fail_stop_driver.cpp
  results/output_lock.cpp
  results/hdf5_exit.cpp
  results/results_reader.cpp
  results/results_summary.cpp
  results/bond_fragments.cpp
  results/results_check.cpp
  results/results_format.cpp
  results/results_tools.cpp
  results/frame_interpolation.cpp
)
target_link_libraries(kiesel_results PUBLIC kiesel_core fmt::fmt)
target_include_directories(kiesel_results PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(kiesel_results PRIVATE ${HDF5_C_LIBRARIES})

add_library(kiesel_export STATIC
  export/vtk_writer.cpp
  export/stl_writer.cpp
  export/collision_csv.cpp
)
target_link_libraries(kiesel_export PUBLIC kiesel_results kiesel_geometry fmt::fmt)

add_library(kiesel_io INTERFACE)
target_link_libraries(kiesel_io INTERFACE kiesel_scene kiesel_results kiesel_export)

# Shipped libraries (docs/scene.md#libraries): found by name in the installed data folder, or in
# the source tree when run from a build tree.
include(GNUInstallDirs)
target_compile_definitions(kiesel_scene PRIVATE
  KIESEL_INSTALLED_LIBRARY_DIR="${CMAKE_INSTALL_FULL_DATADIR}/kiesel/libraries"
  KIESEL_SOURCE_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/data/libraries")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/data/libraries/" DESTINATION "${CMAKE_INSTALL_DATADIR}/kiesel/libraries")
