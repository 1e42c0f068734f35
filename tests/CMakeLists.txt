# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# unit: analytic and finite-difference oracles, brute-force cross-checks; < 1 s each.
add_executable(unit_tests
  unit/box_test.cpp
  unit/hertz_test.cpp
  unit/mindlin_test.cpp
  unit/contact_law_test.cpp
  unit/neighbor_list_test.cpp
  unit/running_stats_test.cpp
  unit/block_average_test.cpp
  unit/time_correlator_test.cpp
  unit/lammps_data_test.cpp
  unit/random_stream_test.cpp
  unit/h5_file_test.cpp
  unit/h5md_writer_test.cpp
)
target_include_directories(unit_tests PRIVATE support)
target_link_libraries(unit_tests PRIVATE grantherm::core GTest::gtest_main GSL::gsl HDF5::HDF5)
target_compile_definitions(unit_tests PRIVATE GRANTHERM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
grantherm_set_warnings(unit_tests)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# physics: conservation laws, two-body closed forms, statistics of thermostats; < ~30 s each.
add_executable(physics_tests
  physics/collision_test.cpp
  physics/nve_energy_test.cpp
  physics/lees_edwards_flow_test.cpp
  physics/langevin_test.cpp
  physics/stiff_cases_test.cpp
  physics/packing_test.cpp
)
target_include_directories(physics_tests PRIVATE support)
target_link_libraries(physics_tests PRIVATE grantherm::core GTest::gtest_main GSL::gsl)
target_compile_definitions(physics_tests PRIVATE GRANTHERM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
grantherm_set_warnings(physics_tests)
gtest_discover_tests(physics_tests PROPERTIES LABELS physics TIMEOUT 120 DISCOVERY_TIMEOUT 60)
