add_executable(shear_md main.cpp)
target_link_libraries(shear_md PRIVATE grantherm::core Boost::program_options)
grantherm_set_warnings(shear_md)
