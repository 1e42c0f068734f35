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

  # simd_means: issue 26, step 1, the means of a SIMD pair loop (GCC vector extensions, xsimd).
  # xsimd is optional and looked for here only, so the CI build never needs it.
  # (Header only; Debian's xsimd CMake target drags in an xtl library that is not installed.)
  find_path(GRANTHERM_XSIMD_INCLUDE_DIR xsimd/xsimd.hpp)
  add_executable(simd_means simd_means.cpp)
  target_link_libraries(simd_means PRIVATE grantherm::core benchmark::benchmark)
  target_compile_definitions(simd_means PRIVATE GRANTHERM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(GRANTHERM_XSIMD_INCLUDE_DIR)
    target_include_directories(simd_means SYSTEM PRIVATE ${GRANTHERM_XSIMD_INCLUDE_DIR})
    target_compile_definitions(simd_means PRIVATE GRANTHERM_HAVE_XSIMD)
  else()
    message(STATUS "simd_means: xsimd not found, its xsimd kernels are left out")
  endif()
  # Highway (optional, also looked for here only): the file includes itself once per target.
  find_path(GRANTHERM_HWY_INCLUDE_DIR hwy/highway.h)
  find_library(GRANTHERM_HWY_LIBRARY hwy)
  if(GRANTHERM_HWY_INCLUDE_DIR AND GRANTHERM_HWY_LIBRARY)
    target_include_directories(simd_means SYSTEM PRIVATE ${GRANTHERM_HWY_INCLUDE_DIR})
    target_link_libraries(simd_means PRIVATE ${GRANTHERM_HWY_LIBRARY})
    target_compile_definitions(simd_means PRIVATE GRANTHERM_HAVE_HWY
                               GRANTHERM_SIMD_MEANS_SELF="${CMAKE_CURRENT_SOURCE_DIR}/simd_means.cpp")
  else()
    message(STATUS "simd_means: Highway not found, its kernels are left out")
  endif()
  grantherm_set_warnings(simd_means)
  # 256/512-bit vectors in target-attributed functions: the ABI note is not a problem here.
  target_compile_options(simd_means PRIVATE -Wno-psabi)
endif()

# scaling: cost per particle-step for N = 10³, 10⁴, 10⁵ (the frictional anchor packing tiled).
add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE grantherm::core)
grantherm_set_warnings(scaling)
