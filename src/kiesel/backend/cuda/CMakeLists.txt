# CUDA target: compiles the shared physics headers for the device from day one,
# so that host/device code keeps compiling. The GPU simulator builds on it.
add_library(kiesel_cuda STATIC
  physics_kernels.cu
)
target_link_libraries(kiesel_cuda PUBLIC kiesel_models)
set_target_properties(kiesel_cuda PROPERTIES CUDA_SEPARABLE_COMPILATION OFF POSITION_INDEPENDENT_CODE ON)
target_compile_options(kiesel_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr>)
