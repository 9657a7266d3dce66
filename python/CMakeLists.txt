# The Python module `kiesel` (docs/python.md): the extension `_kiesel` (pybind11) and the pure-Python
# package around it, put together in <build>/python so that PYTHONPATH=<build>/python imports it.
# No link-time optimisation of the module (pybind11 adds -flto unless this is defined): a long
# serial link on 2 cores for no gain, the engines being in the static libraries.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_kiesel
  src/module.cpp
  src/errors.cpp
  src/frame_binding.cpp
  src/results_binding.cpp
  src/scene_binding.cpp
  src/run_binding.cpp
  src/analysis_binding.cpp
)
target_link_libraries(_kiesel PRIVATE kiesel_run kiesel_io kiesel_analysis)
set(KIESEL_PYTHON_DIR "${PROJECT_BINARY_DIR}/python")
set_target_properties(_kiesel PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${KIESEL_PYTHON_DIR}/kiesel")

# The package's .py files, copied next to the extension at every build (a changed file is copied again).
file(GLOB KIESEL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kiesel/*.py)
set(KIESEL_PYTHON_COPIES)
foreach(src IN LISTS KIESEL_PYTHON_SOURCES)
  get_filename_component(name "${src}" NAME)
  set(dst "${KIESEL_PYTHON_DIR}/kiesel/${name}")
  add_custom_command(OUTPUT "${dst}" COMMAND ${CMAKE_COMMAND} -E copy "${src}" "${dst}" DEPENDS "${src}" VERBATIM)
  list(APPEND KIESEL_PYTHON_COPIES "${dst}")
endforeach()
add_custom_target(kiesel_python ALL DEPENDS ${KIESEL_PYTHON_COPIES} _kiesel)

if(KIESEL_BUILD_TESTS)
  # One CTest entry for the whole pytest suite (python/tests), so that ctest and scripts/test.sh run it.
  add_test(NAME python.pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${KIESEL_PYTHON_DIR};KIESEL_CLI=$<TARGET_FILE:kiesel>;KIESEL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
