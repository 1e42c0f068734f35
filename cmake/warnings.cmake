# SPDX-License-Identifier: MIT
# grantherm_set_warnings(target): the project's warning set; never -ffast-math (it breaks NaN
# checks and bit-reproducibility).
function(grantherm_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast)
  if(GRANTHERM_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GRANTHERM_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()
