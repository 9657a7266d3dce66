# Installation of the `kiesel` program and of the headers a model plugin
# builds against, and the CMake package that finds them (KieselConfig.cmake),
# for both the install tree and this build tree, so that plugins/template
# builds out of tree against either:
#   cmake -S plugins/template -B build-plugin -DKiesel_DIR=<build dir>          (build tree)
#   cmake -S plugins/template -B build-plugin -DCMAKE_PREFIX_PATH=<install prefix>
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

file(STRINGS ${PROJECT_SOURCE_DIR}/src/kiesel/models/plugin_api.h _api_line REGEX "define KIESEL_PLUGIN_API_VERSION")
string(REGEX MATCH "[0-9]+" KIESEL_PLUGIN_API_VERSION "${_api_line}")

install(TARGETS kiesel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/kiesel/core ${PROJECT_SOURCE_DIR}/src/kiesel/models
                  ${PROJECT_SOURCE_DIR}/src/kiesel/geometry
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kiesel
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
set(_kiesel_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Kiesel)

# Build tree: headers straight from the sources.
set(KIESEL_CONFIG_PREFIX_CODE "set(_kiesel_include_dir \"${PROJECT_SOURCE_DIR}/src\")")
configure_file(${CMAKE_CURRENT_LIST_DIR}/KieselConfig.cmake.in ${PROJECT_BINARY_DIR}/KieselConfig.cmake @ONLY)
# Install tree: relative to the config file's own location.
file(RELATIVE_PATH _rel_prefix "/${_kiesel_cmake_dir}" "/")
set(KIESEL_CONFIG_PREFIX_CODE
    "get_filename_component(_kiesel_include_dir \"\${CMAKE_CURRENT_LIST_DIR}/${_rel_prefix}${CMAKE_INSTALL_INCLUDEDIR}\" ABSOLUTE)")
configure_file(${CMAKE_CURRENT_LIST_DIR}/KieselConfig.cmake.in ${PROJECT_BINARY_DIR}/install/KieselConfig.cmake @ONLY)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/KieselConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/install/KieselConfig.cmake ${PROJECT_BINARY_DIR}/KieselConfigVersion.cmake
        DESTINATION ${_kiesel_cmake_dir})
