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
target_link_libraries(study_report PRIVATE grantherm::core GSL::gsl)
grantherm_set_warnings(study_report)
