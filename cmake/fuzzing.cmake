# SPDX-License-Identifier: MIT
# GRANTHERM_BUILD_FUZZERS: every target gets libFuzzer's coverage hooks plus ASan and UBSan
# (-fsanitize=fuzzer-no-link,...); only the fuzz targets in tests/fuzz link libFuzzer's main
# (-fsanitize=fuzzer,...). UB aborts instead of printing and going on, so that libFuzzer sees it.
if(GRANTHERM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRANTHERM_BUILD_FUZZERS needs clang (libFuzzer); this is ${CMAKE_CXX_COMPILER_ID}. "
                        "Use the fuzz preset: cmake --preset fuzz")
  endif()
  if(GRANTHERM_ENABLE_SANITIZERS)
    message(FATAL_ERROR "GRANTHERM_BUILD_FUZZERS already enables ASan and UBSan; leave GRANTHERM_ENABLE_SANITIZERS off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
