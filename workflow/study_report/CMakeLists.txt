# SPDX-License-Identifier: MIT
# study_report: the paper's figures and the table of fitted numbers from the workflow's result
# files (workflow/Snakefile, rule report).
add_executable(study_report
  main.cpp
  manifest.cpp
  result_file.cpp
  study_data.cpp
  figures.cpp
  study_page.cpp
)
# The claims table: its own library, so that the unit tests check its verdicts on made-up numbers.
add_library(study_claims STATIC claims.cpp block_correlation.cpp diffusive_regime.cpp linear_response.cpp stationarity.cpp)
target_include_directories(study_claims PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(study_claims PUBLIC grantherm::core GSL::gsl)
grantherm_set_warnings(study_claims)
target_link_libraries(study_report PRIVATE grantherm::core study_claims GSL::gsl)
grantherm_set_warnings(study_report)
