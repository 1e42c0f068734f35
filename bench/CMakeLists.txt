# SPDX-License-Identifier: MIT
add_executable(step_timing step_timing.cpp)
target_link_libraries(step_timing PRIVATE grantherm::core)
grantherm_set_warnings(step_timing)
