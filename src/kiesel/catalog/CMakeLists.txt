# The model catalogue (host code): names, parameters and builders of every
# model, plus the plugin loader. The physics headers stay header-only in
# kiesel_models.
add_library(kiesel_catalog STATIC
  catalog.cpp
  hertz_mindlin_models.cpp
  elastic_adhesive_models.cpp
  liquid_sintering_heat_models.cpp
  field_models.cpp
  plugin_loader.cpp
)
target_link_libraries(kiesel_catalog PUBLIC kiesel_models ${CMAKE_DL_LIBS})
