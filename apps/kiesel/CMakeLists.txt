add_executable(kiesel
  main.cpp
  cmd_run.cpp
  cmd_info.cpp
  cmd_export.cpp
  cmd_models.cpp
  cmd_file.cpp
  async_writer.cpp
  disk_check.cpp
  run_report.cpp
  resume.cpp
  progress.cpp
  signals.cpp
)
target_link_libraries(kiesel PRIVATE kiesel_sim kiesel_io CLI11::CLI11 spdlog::spdlog fmt::fmt)
# `kiesel --version` reports the project version (one place to bump: project() in the top CMakeLists).
target_compile_definitions(kiesel PRIVATE KIESEL_VERSION_STRING="${PROJECT_VERSION}")
