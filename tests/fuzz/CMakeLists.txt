# SPDX-License-Identifier: MIT
# libFuzzer targets for the readers (GRANTHERM_BUILD_FUZZERS, clang; presets fuzz and ci-sanitize).
# Each target is a CTest test of the label fuzz: GRANTHERM_FUZZ_TIME seconds of fuzzing from the
# seeds (60 in the fuzz preset, 3 in CI's ci-sanitize), failing on a crash, a sanitizer report, a
# leak or a hang (-timeout: 10 s for one input). New
# inputs are kept in the build tree (fuzz-corpus/<name>), so runs build on each other; crashing
# inputs go to fuzz-artifacts/. A longer run: build-fuzz/tests/fuzz/<target> -max_total_time=600
# build-fuzz/tests/fuzz/fuzz-corpus/<name> <the seed directories below>.
set(GRANTHERM_FUZZ_TIME 60 CACHE STRING "Seconds of fuzzing per target in the CTest tests fuzz.*")
set(_artifacts ${CMAKE_CURRENT_BINARY_DIR}/fuzz-artifacts)
file(MAKE_DIRECTORY ${_artifacts})
add_custom_target(fuzzers)

# grantherm_add_fuzzer(<name> LIBRARIES <libs> SEEDS <directories> [MAX_LEN <bytes>] [DICT <file>]):
# the target <name>_fuzz from <name>_fuzz.cpp and the test fuzz.<name>.
function(grantherm_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "MAX_LEN;DICT" "LIBRARIES;SEEDS")
  set(target ${name}_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  grantherm_set_warnings(${target})
  add_dependencies(fuzzers ${target})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/${name})
  file(MAKE_DIRECTORY ${corpus})
  set(options)
  if(arg_MAX_LEN)
    set(options -max_len=${arg_MAX_LEN})
  endif()
  if(arg_DICT)
    list(APPEND options -dict=${arg_DICT})
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${target} -max_total_time=${GRANTHERM_FUZZ_TIME} -rss_limit_mb=2048 -timeout=10 ${options}
                   -artifact_prefix=${_artifacts}/${name}- -print_final_stats=1 ${corpus} ${arg_SEEDS})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
endfunction()

set(_data ${PROJECT_SOURCE_DIR}/data)
set(_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
# The anchor packings are 30-210 kB; read as seeds they are cut at 8 kB (header and first atoms),
# and seeds/lammps_data adds a complete three-atom file.
grantherm_add_fuzzer(lammps_data LIBRARIES grantherm::core SEEDS ${_seeds}/lammps_data ${_data}/packings MAX_LEN 8192
                     DICT ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/lammps_data.dict)
grantherm_add_fuzzer(schedule LIBRARIES grantherm::core SEEDS ${_data}/schedules MAX_LEN 16384)
grantherm_add_fuzzer(shear_md_config LIBRARIES shear_md_config SEEDS ${_data}/scenes)
grantherm_add_fuzzer(anneal_config LIBRARIES edwards_anneal_lib SEEDS ${_data}/scenes)
grantherm_add_fuzzer(replica_config LIBRARIES replica_exchange_lib SEEDS ${_seeds}/replica_config ${_data}/scenes)
# HDF5 inputs, structure-aware (h5_template.hpp): the input is a list of damages to a valid file,
# so there are no seed files; an empty input is the undamaged file.
grantherm_add_fuzzer(prepared_state LIBRARIES grantherm::core HDF5::HDF5 MAX_LEN 512)
grantherm_add_fuzzer(compare_inputs LIBRARIES compare_lib MAX_LEN 512)
