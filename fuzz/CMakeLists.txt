# libFuzzer targets for the input readers (scene YAML, STL, results HDF5), built with AddressSanitizer
# and UndefinedBehaviorSanitizer. Configured only with KIESEL_FUZZ=ON and clang, as its own build:
#   cmake --preset fuzz && cmake --build --preset fuzz      (or scripts/fuzz.sh, which also runs them)
# Every target of this build (the libraries included) gets coverage instrumentation and the
# sanitizers, through kiesel_options, which every target links.
# Line tables are all a report's stack needs (file:line per frame). With -O1 (the fuzz preset) in
# place of -O2 -g, scene_reader.cpp takes 9.7 instead of 10.9 CPU s: CI makes this build from
# scratch (scripts/fuzz.sh).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "KIESEL_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang, or use the preset: cmake --preset fuzz")
endif()

set(KIESEL_FUZZ_SANITIZERS "address,undefined")
target_compile_options(kiesel_options INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link,${KIESEL_FUZZ_SANITIZERS} -fno-sanitize-recover=all
  -fno-omit-frame-pointer -gline-tables-only>)
target_link_options(kiesel_options INTERFACE -fsanitize=${KIESEL_FUZZ_SANITIZERS})

foreach(target scene_fuzzer stl_fuzzer results_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE kiesel_io)
  if(target STREQUAL "scene_fuzzer")  # scene_warnings() of the engines' checks
    target_link_libraries(${target} PRIVATE kiesel_sim)
  endif()
  target_include_directories(${target} PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(${target} PRIVATE ${HDF5_C_LIBRARIES})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  # The scene fuzzer copies the CSV and STL files the seed scenes name into its base directory.
  target_compile_definitions(${target} PRIVATE KIESEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
