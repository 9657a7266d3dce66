add_library(kiesel_geometry STATIC
  triangle_mesh.cpp
  shapes.cpp
)
target_link_libraries(kiesel_geometry PUBLIC kiesel_core)
