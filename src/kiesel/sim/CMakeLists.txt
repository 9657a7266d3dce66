# The simulator: the facade, the CPU (OpenMP) engine and the device engine.
# The device engine's one source (device/device_engine.inl) is compiled for
# the host against Thrust's OpenMP backend ("device on host", always when
# Thrust headers exist) and by nvcc for CUDA (when nvcc exists).
add_library(kiesel_sim STATIC
  particle_state.cpp
  frame_state.cpp
  law_tables.cpp
  thermal_laws.cpp
  bond_set.cpp
  stability.cpp
  initial_checks.cpp
  wall_set.cpp
  box_motion.cpp
  inflow.cpp
  cpu/cpu_engine.cpp
  scene_checks.cpp
  simulator.cpp
  collision_tracker.cpp
  device/device_engine_none.cpp
)
target_link_libraries(kiesel_sim PUBLIC kiesel_contact kiesel_integrate kiesel_catalog kiesel_nsearch OpenMP::OpenMP_CXX
  PRIVATE fmt::fmt)  # the blow-up and scene-check messages

find_path(KIESEL_THRUST_INCLUDE_DIR thrust/version.h
  HINTS /usr/local/cuda/include/cccl /usr/local/cuda/include
  DOC "Thrust headers (CCCL from the CUDA toolkit, or Debian's libthrust-dev)")
if(KIESEL_THRUST_INCLUDE_DIR)
  target_sources(kiesel_sim PRIVATE device/device_engine_omp.cpp)
  set_source_files_properties(device/device_engine_omp.cpp PROPERTIES
    COMPILE_DEFINITIONS "THRUST_DEVICE_SYSTEM=THRUST_DEVICE_SYSTEM_OMP;THRUST_HOST_SYSTEM=THRUST_HOST_SYSTEM_CPP")
  # Debian's libthrust-dev lives in /usr/include, which the compiler searches anyway; naming it
  # again can turn it into -isystem /usr/include, which breaks libstdc++'s #include_next.
  if(KIESEL_THRUST_INCLUDE_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES OR KIESEL_THRUST_INCLUDE_DIR STREQUAL "/usr/include")
    set(KIESEL_THRUST_EXTRA_INCLUDE OFF CACHE INTERNAL "Thrust needs no -I of its own")
  else()
    set(KIESEL_THRUST_EXTRA_INCLUDE ON CACHE INTERNAL "Thrust needs -I KIESEL_THRUST_INCLUDE_DIR")
    set_property(SOURCE device/device_engine_omp.cpp APPEND PROPERTY INCLUDE_DIRECTORIES "${KIESEL_THRUST_INCLUDE_DIR}")
  endif()
  target_compile_definitions(kiesel_sim PRIVATE KIESEL_HAVE_THRUST)
  file(STRINGS "${KIESEL_THRUST_INCLUDE_DIR}/thrust/version.h" _thrust_version REGEX "^#define THRUST_VERSION [0-9]+")
  string(REGEX MATCH "[0-9]+" _thrust_version "${_thrust_version}")
  message(STATUS "Kiesel: device-host engine with Thrust ${_thrust_version} from ${KIESEL_THRUST_INCLUDE_DIR}")
  # Thrust before CCCL 3.1 dispatches through references bound to null
  # execution policies inside its own headers (thrust/detail/reference.h,
  # select_system.inl; NVIDIA/cccl#1645, fixed by cccl#4226): under UBSan every
  # device-host run stops there, in code that is not ours. In sanitizer builds
  # only that one check is turned off, and only for this file; its functors are
  # the CPU engine's functions, which are checked with it on.
  if(_thrust_version LESS 300100 AND CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*undefined")
    set(KIESEL_THRUST_NULL_SANITIZER_OFF ON CACHE INTERNAL "Thrust files are built with -fno-sanitize=null")
    set_property(SOURCE device/device_engine_omp.cpp APPEND PROPERTY COMPILE_OPTIONS "-fno-sanitize=null")
    message(STATUS "Kiesel: UBSan's null check is off for device_engine_omp.cpp (Thrust ${_thrust_version} < 3.1)")
  else()
    set(KIESEL_THRUST_NULL_SANITIZER_OFF OFF CACHE INTERNAL "Thrust files are built with -fno-sanitize=null")
  endif()
else()
  message(STATUS "Kiesel: no Thrust headers; the device-host engine is disabled")
endif()
if(KIESEL_HAVE_CUDA)
  target_sources(kiesel_sim PRIVATE device/device_engine_cuda.cu)
  target_compile_definitions(kiesel_sim PRIVATE KIESEL_HAVE_CUDA)
  # --threads=0: nvcc compiles the architectures (CMAKE_CUDA_ARCHITECTURES, where several are given) in
  # parallel, one per core; this one file is most of a clean build's time.
  set_source_files_properties(device/device_engine_cuda.cu PROPERTIES
    COMPILE_OPTIONS "--expt-relaxed-constexpr;-Xcudafe=--diag_suppress=esa_on_defaulted_function_ignored;--threads=0")
  find_package(CUDAToolkit REQUIRED)
  target_link_libraries(kiesel_sim PRIVATE CUDA::cudart_static)
endif()
