# The commands (everything but main.cpp) are the kiesel_cli library, so that tests and later
# programs link them; the `kiesel` program is main.cpp on top.
add_library(kiesel_cli STATIC
  cmd_run.cpp
  cmd_info.cpp
  cmd_export.cpp
  cmd_models.cpp
  cmd_file.cpp
  cmd_agglomerate.cpp
  cmd_generate.cpp
  cmd_analyze.cpp
  cmd_scene.cpp
  progress.cpp
  signals.cpp
)
target_link_libraries(kiesel_cli PUBLIC kiesel_run kiesel_io kiesel_analysis CLI11::CLI11 spdlog::spdlog fmt::fmt)
# `kiesel analyze --plot` runs this script (with /usr/bin/python3 and matplotlib): from the source
# tree when run from a build tree, else the installed copy.
include(GNUInstallDirs)
target_compile_definitions(kiesel_cli PRIVATE
  KIESEL_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_table.py"
  KIESEL_INSTALLED_PLOT_SCRIPT="${CMAKE_INSTALL_FULL_DATADIR}/kiesel/plot_table.py")
install(PROGRAMS "${PROJECT_SOURCE_DIR}/scripts/plot_table.py" DESTINATION "${CMAKE_INSTALL_DATADIR}/kiesel")

add_executable(kiesel main.cpp)
target_link_libraries(kiesel PRIVATE kiesel_cli)
# `kiesel --version` reports the project version (one place to bump: project() in the top CMakeLists).
target_compile_definitions(kiesel PRIVATE KIESEL_VERSION_STRING="${PROJECT_VERSION}")
