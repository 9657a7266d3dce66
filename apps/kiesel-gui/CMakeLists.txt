# kiesel-gui (docs/gui.md). The view's logic (camera, colour map and legend, the frame packed into
# GPU buffers, picking) is plain C++ in kiesel_gui_core, so the tests check it without a window;
# the Qt widgets (kiesel_gui_qt) stay thin: five Qt translation units in all (view, window, the
# Analysis and Scene panels; main_window_series.cpp needs no moc), so the build stays cheap.
add_library(kiesel_gui_core STATIC camera.cpp color_map.cpp view_data.cpp scene_lines.cpp image_series.cpp)
target_link_libraries(kiesel_gui_core PUBLIC kiesel_core kiesel_sim)
target_include_directories(kiesel_gui_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(kiesel_gui_qt STATIC gl_view.cpp main_window.cpp main_window_series.cpp gl_view.hpp main_window.hpp surface_format.hpp)
set_target_properties(kiesel_gui_qt PROPERTIES AUTOMOC ON)
target_link_libraries(kiesel_gui_qt PUBLIC kiesel_gui_core kiesel_run kiesel_io Qt6::Widgets Qt6::OpenGLWidgets
  Qt6::OpenGL)

# The Analysis panel (docs/gui.md): its form and plot data without Qt, its widgets with Qt Charts.
target_sources(kiesel_gui_core PRIVATE analysis_form.cpp analysis_plot.cpp)
target_link_libraries(kiesel_gui_core PUBLIC kiesel_analysis)
target_sources(kiesel_gui_qt PRIVATE analysis_panel.cpp analysis_panel.hpp)
target_link_libraries(kiesel_gui_qt PUBLIC Qt6::Charts)

add_executable(kiesel-gui main.cpp)
target_link_libraries(kiesel-gui PRIVATE kiesel_gui_qt)
install(TARGETS kiesel-gui RUNTIME DESTINATION bin)

# The scene editor (docs/gui.md, "Scene editor"): the document and the scene keys' table without
# Qt (tested without a window), its panel in one Qt translation unit.
target_sources(kiesel_gui_core PRIVATE scene_document.cpp scene_fields.cpp)
target_link_libraries(kiesel_gui_core PUBLIC kiesel_io kiesel_run)
target_sources(kiesel_gui_qt PRIVATE scene_editor.cpp scene_editor.hpp)
