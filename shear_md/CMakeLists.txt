# SPDX-License-Identifier: MIT
add_library(shear_md_config STATIC shear_md_config.cpp)
target_include_directories(shear_md_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shear_md_config PUBLIC grantherm::core Boost::program_options)
grantherm_set_warnings(shear_md_config)

add_executable(shear_md main.cpp)
target_link_libraries(shear_md PRIVATE shear_md_config)
grantherm_set_warnings(shear_md)

# flow_curves: fits across result files (Herschel–Bulkley, power laws, viscosity exponent).
add_executable(flow_curves flow_curves.cpp)
target_link_libraries(flow_curves PRIVATE grantherm::core)
grantherm_set_warnings(flow_curves)
