# The run protocol (run.hpp): setup and checks, the results file and its writer thread, stop and
# pause, callbacks, the last good state after a blow-up, the summary. The CLI, and later the GUI
# and the Python module, call it.
find_package(Threads REQUIRED)
add_library(kiesel_run STATIC
  async_writer.cpp
  disk_check.cpp
  memory_check.cpp
  monitor_log.cpp
  progress_timer.cpp
  results_contents.cpp
  resume.cpp
  run.cpp
  run_control.cpp
  run_plan.cpp
  run_setup.cpp
  run_summary.cpp
)
target_link_libraries(kiesel_run PUBLIC kiesel_sim kiesel_io kiesel_analysis PRIVATE fmt::fmt Threads::Threads)
