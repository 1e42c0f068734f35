# SPDX-License-Identifier: MIT
add_library(core STATIC
  src/types.cpp
  src/version.cpp
  src/box.cpp
  src/particle_system.cpp
  src/probe_force.cpp
  src/observe/linear_fit.cpp
  src/observe/error_scaling.cpp
  src/observe/herschel_bulkley.cpp
  src/observe/linear_response.cpp
  src/observe/einstein.cpp
  src/observe/self_scattering.cpp
  src/random/random_stream.cpp
  src/contact/material.cpp
  src/neighbor/neighbor_list.cpp
  src/integrate/time_step.cpp
  src/integrate/velocity_verlet.cpp
  src/observe/thermo.cpp
  src/observe/block_average.cpp
  src/observe/importance_weights.cpp
  src/observe/mbar.cpp
  src/observe/time_correlator.cpp
  src/io/lammps_data.cpp
  src/io/h5_file.cpp
  src/io/h5md_writer.cpp
  src/io/provenance.cpp
  src/io/extxyz.cpp
  src/io/checkpoint.cpp
  src/io/h5_state_archive.cpp
  src/prepare/packing.cpp
  src/edwards/jammed_energy.cpp
  src/edwards/schedule.cpp
  src/edwards/edwards_sampler.cpp
  src/edwards/replica_exchange.cpp
  src/minimize/inherent_structure.cpp
  src/minimize/stationary_point.cpp
  src/edwards/end_state.cpp
  src/edwards/basin_harmonics.cpp
  src/edwards/flat_measure.cpp
  src/edwards/basin_integration.cpp
  src/enumerate/cubic_symmetry.cpp
  src/enumerate/metropolis.cpp
  src/enumerate/stationary_catalogue.cpp
  src/enumerate/stationary_enumeration.cpp
)
add_library(grantherm::core ALIAS core)
target_include_directories(core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(core PUBLIC cxx_std_20)
target_link_libraries(core PUBLIC Eigen3::Eigen PRIVATE GSL::gsl HDF5::HDF5)
if(OpenMP_CXX_FOUND)
  target_link_libraries(core PUBLIC OpenMP::OpenMP_CXX)
endif()
# The version reaches one file only: with it PUBLIC, every configure (new sources, a new commit)
# recompiled the whole project.
set_source_files_properties(src/version.cpp PROPERTIES COMPILE_DEFINITIONS "GRANTHERM_CODE_VERSION=\"${GRANTHERM_CODE_VERSION}\"")
target_compile_definitions(core PUBLIC
  # Eigen's SSE packets on 3-vectors cost shuffles on every operation of the pair loop; scalar
  # code is 1.5x faster there (bench/run). Results stay IEEE-exact either way.
  EIGEN_DONT_VECTORIZE)
# sqrt without the errno branch: not -ffast-math (NaN checks and bit-reproducibility are kept).
target_compile_options(core PUBLIC -fno-math-errno)
grantherm_set_warnings(core)

install(TARGETS core EXPORT granthermTargets ARCHIVE DESTINATION lib)
install(DIRECTORY include/core DESTINATION include)
install(EXPORT granthermTargets NAMESPACE grantherm:: DESTINATION lib/cmake/grantherm)
# The package files, so that another project's find_package(grantherm) finds grantherm::core.
include(CMakePackageConfigHelpers)
if(OpenMP_CXX_FOUND)
  set(GRANTHERM_EXPORT_OPENMP TRUE)
else()
  set(GRANTHERM_EXPORT_OPENMP FALSE)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/granthermConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/granthermConfig.cmake INSTALL_DESTINATION lib/cmake/grantherm)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/granthermConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/granthermConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/granthermConfigVersion.cmake
  DESTINATION lib/cmake/grantherm)
