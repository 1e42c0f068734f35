# SPDX-License-Identifier: MIT
# compare_lib: the maths of the ergodicity test (energy histogram, E_final(T*), X_E, verdict),
# the readers of shear_md and edwards_anneal results, and the report.
add_library(compare_lib STATIC
  energy_distribution.cpp
  compactivity.cpp
  ergodicity_test.cpp
  inputs.cpp
  comparison.cpp
  convergence.cpp
  flat_measure_analysis.cpp
  rates.cpp
  report.cpp
  report_format.cpp
  flat_measure_report.cpp
)
target_include_directories(compare_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(compare_lib PUBLIC grantherm::core PRIVATE GSL::gsl)
grantherm_set_warnings(compare_lib)

add_executable(compare main.cpp)
target_link_libraries(compare PRIVATE compare_lib)
grantherm_set_warnings(compare)
