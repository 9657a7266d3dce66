# kiesel-gui (docs/gui.md). The view's logic (camera, colour map and legend, the frame packed into
# GPU buffers, picking) is plain C++ in kiesel_gui_core, so the tests check it without a window;
# the Qt widgets (kiesel_gui_qt) stay thin. Four Qt translation units in all (main_window_series.cpp
# needs no moc): the build stays cheap.
add_library(kiesel_gui_core STATIC camera.cpp color_map.cpp view_data.cpp scene_lines.cpp image_series.cpp)
target_link_libraries(kiesel_gui_core PUBLIC kiesel_core kiesel_sim)
target_include_directories(kiesel_gui_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(kiesel_gui_qt STATIC gl_view.cpp main_window.cpp main_window_series.cpp gl_view.hpp main_window.hpp surface_format.hpp)
set_target_properties(kiesel_gui_qt PROPERTIES AUTOMOC ON)
target_link_libraries(kiesel_gui_qt PUBLIC kiesel_gui_core kiesel_run kiesel_io Qt6::Widgets Qt6::OpenGLWidgets
  Qt6::OpenGL)

add_executable(kiesel-gui main.cpp)
target_link_libraries(kiesel-gui PRIVATE kiesel_gui_qt)
install(TARGETS kiesel-gui RUNTIME DESTINATION bin)
