# Two test executables keep link time low on 2-core machines:
#  kiesel_tests      unit, io, run-library and CLI tests (seconds)
#  kiesel_validation physics against ../shared/validation/REFERENCE_CASES.md
find_package(GTest REQUIRED)
include(GoogleTest)

# Compile time, the larger part of CI's budget on 2 cores (CPU seconds of a test file, gcc 12):
# - GoogleTest and the standard headers the tests include are about 2.7 of the 4 s each test
#   file's front end takes: they are precompiled once per executable (with ccache: the sloppiness
#   set beside the launcher in CMakeLists.txt);
# - the code generation of GoogleTest's assertions at -O3 takes about 40 % more than at -O1
#   (test_cli.cpp 14.0 s against 9.8 s), and the code under test is the libraries', built at the
#   build type's level; the test files' own arithmetic gives the same bits at either level
#   (-ffp-contract=off, SSE2), so in Release they are compiled at -O1.
set(KIESEL_TEST_PRECOMPILED <gtest/gtest.h> <algorithm> <cmath> <cstring> <filesystem> <fstream> <map>
  <random> <sstream> <string> <vector>)
function(kiesel_test_compile_time target)
  target_precompile_headers(${target} PRIVATE ${KIESEL_TEST_PRECOMPILED})
  target_compile_options(${target} PRIVATE $<$<AND:$<CONFIG:Release>,$<COMPILE_LANGUAGE:CXX>>:-O1>)
endfunction()

# unit/ (closed forms), io/ (files), reference/ (per-model reference data), run/ (the run library),
# cli/ (the `kiesel` program end to end), analysis/ (the analysers, on files written by hand);
# support/ holds what they share (the temporary-directory fixture, the CLI runner).
file(GLOB KIESEL_UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*.cpp io/*.cpp reference/*.cpp run/*.cpp cli/*.cpp
  analysis/*.cpp)
add_executable(kiesel_tests ${KIESEL_UNIT_TEST_SOURCES} support/unit_main.cpp)
target_include_directories(kiesel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Parts of the device engine tested on their own, with Thrust's OpenMP backend.
if(KIESEL_THRUST_INCLUDE_DIR)
  target_sources(kiesel_tests PRIVATE device/test_device_memory.cpp)
  set_source_files_properties(device/test_device_memory.cpp PROPERTIES
    COMPILE_DEFINITIONS "THRUST_DEVICE_SYSTEM=THRUST_DEVICE_SYSTEM_OMP;THRUST_HOST_SYSTEM=THRUST_HOST_SYSTEM_CPP")
  if(KIESEL_THRUST_EXTRA_INCLUDE)  # not for Debian's /usr/include (see src/kiesel/sim/CMakeLists.txt)
    set_property(SOURCE device/test_device_memory.cpp APPEND PROPERTY INCLUDE_DIRECTORIES "${KIESEL_THRUST_INCLUDE_DIR}")
  endif()
  if(KIESEL_THRUST_NULL_SANITIZER_OFF)  # as for device_engine_omp.cpp (src/kiesel/sim/CMakeLists.txt)
    set_property(SOURCE device/test_device_memory.cpp APPEND PROPERTY COMPILE_OPTIONS "-fno-sanitize=null")
  endif()
  # Its own Thrust definitions come before any header: not with the precompiled ones.
  set_source_files_properties(device/test_device_memory.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
target_link_libraries(kiesel_tests PRIVATE kiesel_run kiesel_analysis GTest::gtest)
# io/test_results_bonds.cpp damages files by hand with the HDF5 C API.
target_include_directories(kiesel_tests PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(kiesel_tests PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(kiesel_tests PRIVATE
  KIESEL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  KIESEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KIESEL_CLI_PATH="$<TARGET_FILE:kiesel>"
  # test_plugin.cpp builds plugins/template out of tree against this build tree.
  KIESEL_CMAKE_COMMAND="${CMAKE_COMMAND}"
  KIESEL_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
  KIESEL_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  KIESEL_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(kiesel_tests kiesel)
kiesel_test_compile_time(kiesel_tests)
gtest_discover_tests(kiesel_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The validation bodies run once per backend: CPU engine, device engine on
# the host (Thrust OpenMP backend) and CUDA (skips without a GPU).
file(GLOB KIESEL_VALIDATION_SOURCES CONFIGURE_DEPENDS validation/*.cpp)
add_executable(kiesel_validation ${KIESEL_VALIDATION_SOURCES})
target_link_libraries(kiesel_validation PRIVATE kiesel_sim kiesel_io GTest::gtest)
target_include_directories(kiesel_validation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
kiesel_test_compile_time(kiesel_validation)
target_compile_definitions(kiesel_validation PRIVATE KIESEL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
set(KIESEL_TEST_BACKENDS cpu device-host)
if(KIESEL_HAVE_CUDA)
  list(APPEND KIESEL_TEST_BACKENDS cuda)
endif()
foreach(backend IN LISTS KIESEL_TEST_BACKENDS)
  gtest_discover_tests(kiesel_validation
    TEST_PREFIX "${backend}."
    # One label per test: a list here would be split into separate arguments
    # of set_tests_properties and swallow ENVIRONMENT. `ctest -L validation`
    # and `ctest -L cuda` still select them (labels match as regular expressions).
    PROPERTIES LABELS "validation-${backend}" ENVIRONMENT "KIESEL_TEST_BACKEND=${backend}"
    DISCOVERY_TIMEOUT 60)
endforeach()

# kiesel-gui's tests (tests/gui/test_gui.cpp): one executable and one CTest entry, run under
# `xvfb-run -a` with Mesa's software OpenGL (Qt's offscreen platform cannot make a GL context).
if(TARGET kiesel_gui_qt)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(kiesel_gui_tests gui/test_gui.cpp gui/test_scene_editor.cpp gui/test_gui_view.cpp)
  target_sources(kiesel_gui_tests PRIVATE gui/test_gui_analysis.cpp)  # the Analysis panel
  set_target_properties(kiesel_gui_tests PROPERTIES AUTOMOC ON)
  target_include_directories(kiesel_gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(kiesel_gui_tests PRIVATE kiesel_gui_qt Qt6::Test GTest::gtest)
  target_compile_definitions(kiesel_gui_tests PRIVATE KIESEL_CLI_PATH="$<TARGET_FILE:kiesel>"
    KIESEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(kiesel_gui_tests kiesel)
  find_program(KIESEL_XVFB_RUN xvfb-run)
  if(KIESEL_XVFB_RUN)
    add_test(NAME gui COMMAND ${KIESEL_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:kiesel_gui_tests>)
    set_tests_properties(gui PROPERTIES LABELS gui TIMEOUT 300
      ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1;OMP_NUM_THREADS=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/gui/lsan.supp:print_suppressions=0")
  else()
    message(STATUS "Kiesel: the GUI test is skipped: xvfb-run not found (apt-get install xvfb xauth)")
    add_test(NAME gui COMMAND sh -c "echo 'skipped: xvfb-run not found (apt-get install xvfb xauth)'; exit 77")
    set_tests_properties(gui PROPERTIES LABELS gui SKIP_RETURN_CODE 77)
  endif()
endif()
