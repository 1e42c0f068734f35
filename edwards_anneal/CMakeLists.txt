# SPDX-License-Identifier: MIT
add_library(edwards_anneal_lib STATIC anneal_config.cpp run_anneal.cpp)
target_include_directories(edwards_anneal_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edwards_anneal_lib PUBLIC grantherm::core Boost::program_options)
grantherm_set_warnings(edwards_anneal_lib)

add_executable(edwards_anneal main.cpp)
target_link_libraries(edwards_anneal PRIVATE edwards_anneal_lib)
grantherm_set_warnings(edwards_anneal)

# anneal_series: the time series of one path as text columns.
add_executable(anneal_series anneal_series.cpp)
target_link_libraries(anneal_series PRIVATE grantherm::core)
grantherm_set_warnings(anneal_series)

# anneal_ladder: E_final(T*) with errors over seeds, from one or more outputs.
add_executable(anneal_ladder anneal_ladder.cpp)
target_link_libraries(anneal_ladder PRIVATE grantherm::core)
grantherm_set_warnings(anneal_ladder)

# replica_exchange: parallel tempering on e^{-E/T} (the inherent-structure ensemble) or on the
# Makse-Kurchan measure with a ladder in T_aux.
add_library(replica_exchange_lib STATIC replica_config.cpp run_replica_exchange.cpp)
target_include_directories(replica_exchange_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(replica_exchange_lib PUBLIC grantherm::core Boost::program_options)
grantherm_set_warnings(replica_exchange_lib)

add_executable(replica_exchange replica_exchange.cpp)
target_link_libraries(replica_exchange PRIVATE replica_exchange_lib)
grantherm_set_warnings(replica_exchange)

# series_statistics: mean, blocking error and integrated autocorrelation time of a stored series.
add_executable(series_statistics series_statistics.cpp)
target_link_libraries(series_statistics PRIVATE grantherm::core)
grantherm_set_warnings(series_statistics)

# enumerate_stationary: the stationary points of E for a few spheres in a tiny cube (all images).
add_executable(enumerate_stationary enumerate_stationary.cpp enumeration_output.cpp)
target_link_libraries(enumerate_stationary PRIVATE grantherm::core Boost::program_options)
grantherm_set_warnings(enumerate_stationary)
