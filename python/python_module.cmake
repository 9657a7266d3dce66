# Whether the Python module (python/) is built: KIESEL_PYTHON (on by default) and pybind11 found
# (Debian's pybind11-dev, CONFIG mode) for /usr/bin/python3, the interpreter with numpy (the
# `python3` on PATH may be another one). Sets KIESEL_HAVE_PYTHON.
#
# The module is a shared object that links Kiesel's static libraries, so those are then compiled
# as position-independent code (CMAKE_POSITION_INDEPENDENT_CODE, before src/kiesel is added).
# -fno-semantic-interposition keeps GCC inlining the libraries' own functions within a file as it
# does without -fPIC (no Kiesel function is meant to be replaced by another library's), so the
# `kiesel` program's code stays what it was. Neither changes a result bit (same floating-point
# operations; scripts/same-results.sh).
set(KIESEL_HAVE_PYTHON OFF)
if(KIESEL_PYTHON)
  if(KIESEL_FUZZ OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    # A sanitized extension cannot be imported by an unsanitized interpreter.
    message(STATUS "Kiesel: Python module off in sanitizer and fuzz builds")
  else()
    if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
      set(Python_EXECUTABLE /usr/bin/python3)
    endif()
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG QUIET)
    if(pybind11_FOUND)
      set(KIESEL_HAVE_PYTHON ON)
      set(CMAKE_POSITION_INDEPENDENT_CODE ON)
      target_compile_options(kiesel_options INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-fno-semantic-interposition>)
      message(STATUS "Kiesel: Python module with pybind11 ${pybind11_VERSION} for ${Python_EXECUTABLE}")
    else()
      message(STATUS "Kiesel: no pybind11 (Debian: pybind11-dev); the Python module is not built")
    endif()
  endif()
endif()
