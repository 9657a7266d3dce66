# Libraries, one per module; dependencies point one way:
# core <- geometry <- models (header-only) <- backend <- sim <- io <- apps.
add_library(kiesel_core INTERFACE)
target_link_libraries(kiesel_core INTERFACE kiesel_options)

add_subdirectory(geometry)
add_library(kiesel_models INTERFACE)
target_link_libraries(kiesel_models INTERFACE kiesel_core)
add_subdirectory(models/catalog)
add_subdirectory(nsearch)
add_subdirectory(sim)
add_subdirectory(io)
if(KIESEL_HAVE_CUDA)
  add_subdirectory(backend/cuda)
endif()
