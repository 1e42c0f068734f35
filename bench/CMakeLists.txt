# SPDX-License-Identifier: MIT
# step_timing: whole sheared runs from a LAMMPS data file (used by bench/run next to LAMMPS).
add_executable(step_timing step_timing.cpp)
target_link_libraries(step_timing PRIVATE grantherm::core)
grantherm_set_warnings(step_timing)

# edwards_step: one Edwards sampler step against a plain Hertz step of the same packing.
add_executable(edwards_step edwards_step.cpp)
target_link_libraries(edwards_step PRIVATE grantherm::core)
grantherm_set_warnings(edwards_step)

# kernels: Google Benchmark of the pair loops, the neighbour build and a whole step.
if(GRANTHERM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(kernels kernels.cpp)
  target_link_libraries(kernels PRIVATE grantherm::core benchmark::benchmark)
  target_compile_definitions(kernels PRIVATE GRANTHERM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  grantherm_set_warnings(kernels)
endif()

# scaling: cost per particle-step for N = 10³, 10⁴, 10⁵ (the frictional anchor packing tiled).
add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE grantherm::core)
grantherm_set_warnings(scaling)
