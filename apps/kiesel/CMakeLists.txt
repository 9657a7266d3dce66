add_executable(kiesel
  main.cpp
)
target_link_libraries(kiesel PRIVATE kiesel_io CLI11::CLI11 spdlog::spdlog fmt::fmt)
