# SPDX-License-Identifier: MIT
# A project outside the tree that uses the installed package (tests/package/install_consumer.sh).
cmake_minimum_required(VERSION 3.25)
project(grantherm_consumer LANGUAGES CXX)
find_package(grantherm 0.1 REQUIRED)
add_executable(hertz_step hertz_step.cpp)
target_link_libraries(hertz_step PRIVATE grantherm::core)
