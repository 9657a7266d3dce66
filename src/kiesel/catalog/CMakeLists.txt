# The model catalogue (host code): names, parameters and builders of every
# model, plus the plugin loader. One entry file per built-in model, where its
# header is (models/pp/jkr.hpp -> pp/jkr.cpp), found by the glob so that
# adding a model names it nowhere here; catalog.cpp gathers the entries from
# models/model_list.hpp. The physics headers stay header-only in kiesel_models.
file(GLOB KIESEL_CATALOG_ENTRIES CONFIGURE_DEPENDS pp/*.cpp pw/*.cpp ef/*.cpp sb/*.cpp)
add_library(kiesel_catalog STATIC
  catalog.cpp
  builders.cpp
  plugin_loader.cpp
  ${KIESEL_CATALOG_ENTRIES}
)
target_link_libraries(kiesel_catalog PUBLIC kiesel_models ${CMAKE_DL_LIBS})
