cmake_minimum_required(VERSION 3.25)
project(Kiesel VERSION 0.1.0 DESCRIPTION "GPU-accelerated discrete element method" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KIESEL_BUILD_TESTS "Build the test suite" ON)
option(KIESEL_BUILD_BENCH "Build the benchmarks" ON)
option(KIESEL_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see the fuzz preset)" OFF)
# The desktop application (apps/kiesel-gui, docs/gui.md): on by default where Qt 6 is found.
# Qt Charts (the Analysis panel's plots) is required with the rest: one GUI, not two variants.
find_package(Qt6 6.2 QUIET COMPONENTS Widgets OpenGL OpenGLWidgets Charts)
if(Qt6_FOUND)
  set(KIESEL_GUI_DEFAULT ON)
else()
  set(KIESEL_GUI_DEFAULT OFF)
endif()
option(KIESEL_GUI "Build kiesel-gui (Qt 6 Widgets + OpenGL)" ${KIESEL_GUI_DEFAULT})
option(KIESEL_PYTHON "Build the Python module (python/, pybind11) where pybind11 is found" ON)
option(KIESEL_NATIVE_ARCH "Compile for the building machine's CPU (-march=native): the CPU engine's SIMD pair pass needs AVX2" ON)
set(KIESEL_CUDA "AUTO" CACHE STRING "Build the CUDA target: AUTO (if nvcc is found), ON or OFF")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # The sloppiness lets ccache cache the files compiled with a precompiled header (the tests':
  # tests/CMakeLists.txt); without it ccache compiles them every time. (ccache 4.7 takes its
  # settings from the environment only.)
  set(KIESEL_CCACHE_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${KIESEL_CCACHE_LAUNCHER})
  set(CMAKE_CUDA_COMPILER_LAUNCHER ${KIESEL_CCACHE_LAUNCHER})
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)

# CUDA: compiled wherever nvcc exists, so device code never rots.
if(NOT KIESEL_CUDA STREQUAL "OFF")
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      # The GPUs of this machine where nvidia-smi sees any: their own machine code, nothing else.
      # Elsewhere (CI, a build host without a GPU) only sm_80's PTX: nvcc's front end and optimiser
      # check the device code, and the driver of any GPU from sm_80 up compiles the PTX at the first
      # start and caches it (~/.nv/ComputeCache). Machine code is what costs: ptxas alone took over
      # 4 CPU minutes for sm_90 (cicc about as long again, per architecture), most of a clean
      # build on 2 cores. -DCMAKE_CUDA_ARCHITECTURES="80;90" builds several (docs/gpu.md).
      set(KIESEL_CUDA_ARCHITECTURES_VISIBLE "")
      find_program(KIESEL_NVIDIA_SMI nvidia-smi)
      if(KIESEL_NVIDIA_SMI)
        execute_process(COMMAND ${KIESEL_NVIDIA_SMI} --query-gpu=compute_cap --format=csv,noheader
                        OUTPUT_VARIABLE caps RESULT_VARIABLE smi_rc ERROR_QUIET TIMEOUT 20)
        if(smi_rc EQUAL 0)
          string(REGEX MATCHALL "[0-9]+\\.[0-9]+" caps "${caps}")
          foreach(cap IN LISTS caps)
            string(REPLACE "." "" cap "${cap}")
            list(APPEND KIESEL_CUDA_ARCHITECTURES_VISIBLE ${cap})
          endforeach()
          list(REMOVE_DUPLICATES KIESEL_CUDA_ARCHITECTURES_VISIBLE)
        endif()
      endif()
      if(KIESEL_CUDA_ARCHITECTURES_VISIBLE)
        set(CMAKE_CUDA_ARCHITECTURES ${KIESEL_CUDA_ARCHITECTURES_VISIBLE})
      else()
        set(CMAKE_CUDA_ARCHITECTURES 80-virtual)
      endif()
    endif()
    message(STATUS "Kiesel: CUDA architectures ${CMAKE_CUDA_ARCHITECTURES}")
    enable_language(CUDA)
    # C++20 for the device code (designated initialisers in the step functors). CMake 3.25 knows
    # nvcc's dialects only up to C++17 (later versions add C++20, with the same flag): teach it.
    if(NOT "cuda_std_20" IN_LIST CMAKE_CUDA_COMPILE_FEATURES)
      set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
      set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
      set(CMAKE_CUDA20_COMPILE_FEATURES cuda_std_20)
      list(APPEND CMAKE_CUDA_COMPILE_FEATURES cuda_std_20)
    endif()
    set(CMAKE_CUDA_STANDARD 20)
    set(KIESEL_HAVE_CUDA ON)
  elseif(KIESEL_CUDA STREQUAL "ON")
    message(FATAL_ERROR "KIESEL_CUDA=ON but no CUDA compiler was found")
  endif()
endif()
message(STATUS "Kiesel: CUDA target ${KIESEL_HAVE_CUDA}")

# Common warnings and floating-point policy: no contraction into FMA, so the
# same source gives the same bits for any thread count and build. -fno-math-errno
# changes no result (sqrt stays the correctly rounded IEEE operation; nothing
# here reads errno after a math call): it drops the errno branch and the call
# GCC otherwise keeps beside every sqrt (2.6 % of the instructions of B2).
add_library(kiesel_options INTERFACE)
target_compile_options(kiesel_options INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno>)
target_include_directories(kiesel_options INTERFACE ${PROJECT_SOURCE_DIR}/src)
# The building machine's instruction set (KIESEL_NATIVE_ARCH), as GROMACS picks its SIMD level at
# configure time: Kiesel is built where it runs. The bits do not change with it: the same IEEE
# operations, no contraction (above), and GCC does not reorder floating-point sums when it
# vectorises. With AVX2 the CPU engine evaluates the default contact law four contacts at a time
# (sim/cpu/contact_lanes.hpp); without it, one at a time. OFF gives a binary for any x86-64.
if(KIESEL_NATIVE_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native KIESEL_HAVE_MARCH_NATIVE)
  if(KIESEL_HAVE_MARCH_NATIVE)
    target_compile_options(kiesel_options INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-march=native>)
  endif()
endif()
message(STATUS "Kiesel: -march=native ${KIESEL_HAVE_MARCH_NATIVE}")

# The Python module links the static libraries into a shared object, so they must then be
# position-independent code (python/python_module.cmake).
include(python/python_module.cmake)

add_subdirectory(src/kiesel)
add_subdirectory(apps/kiesel)
if(KIESEL_GUI)
  if(NOT Qt6_FOUND)
    message(FATAL_ERROR "KIESEL_GUI is ON but Qt 6 (Widgets, OpenGL, OpenGLWidgets, Charts) was not found: "
      "apt-get install qt6-base-dev libqt6opengl6-dev qt6-charts-dev, or configure with -DKIESEL_GUI=OFF")
  endif()
  add_subdirectory(apps/kiesel-gui)
  message(STATUS "Kiesel: kiesel-gui with Qt ${Qt6_VERSION}")
else()
  message(STATUS "Kiesel: kiesel-gui not built (Qt 6 Widgets/OpenGLWidgets/Charts not found or KIESEL_GUI=OFF; "
    "apt-get install qt6-base-dev libqt6opengl6-dev qt6-charts-dev to build it)")
endif()
include(cmake/plugin_package.cmake)

if(KIESEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KIESEL_HAVE_PYTHON)  # after enable_testing(): it adds the pytest suite to CTest
  add_subdirectory(python)
endif()
if(KIESEL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(KIESEL_FUZZ)
  add_subdirectory(fuzz)
endif()
