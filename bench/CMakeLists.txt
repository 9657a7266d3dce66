# Benchmarks (not tests): see bench/README.md.
add_executable(kiesel_b1 b1_kiesel.cpp)
target_link_libraries(kiesel_b1 PRIVATE kiesel_sim)
add_executable(kiesel_b2 b2_kiesel.cpp)
target_link_libraries(kiesel_b2 PRIVATE kiesel_sim)
add_executable(kiesel_b4 b4_kiesel.cpp)
target_link_libraries(kiesel_b4 PRIVATE kiesel_sim)
add_executable(kiesel_packing_bench packing_bench.cpp)
target_link_libraries(kiesel_packing_bench PRIVATE kiesel_geometry)
# The results file of the analysis speed benchmark (bench/analysis.sh).
add_executable(kiesel_analysis_file analysis_file.cpp)
target_link_libraries(kiesel_analysis_file PRIVATE kiesel_io)
