# A Kiesel model plugin, built out of tree against an installed Kiesel (or
# a build tree):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/usr/local        (where Kiesel is installed)
#   cmake -S . -B build -DKiesel_DIR=/path/to/kiesel/build/release   (a build tree)
#   cmake --build build
# then name build/libmy_linear_spring.so under `plugins:` in a scene (or in
# KIESEL_PLUGIN_PATH) and the model under `models:`. Copy this folder, rename
# the target and the model, and edit my_linear_spring.cpp.
cmake_minimum_required(VERSION 3.20)
project(my_kiesel_plugin LANGUAGES CXX)

find_package(Kiesel 0.1 REQUIRED)

# MODULE: a library meant for dlopen, not for linking.
add_library(my_linear_spring MODULE my_linear_spring.cpp)
target_link_libraries(my_linear_spring PRIVATE Kiesel::plugin_api)
# Only kiesel_plugin_entry needs to be visible.
set_target_properties(my_linear_spring PROPERTIES CXX_VISIBILITY_PRESET hidden PREFIX "lib")
