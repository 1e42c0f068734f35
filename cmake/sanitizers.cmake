# SPDX-License-Identifier: MIT
# ASan + UBSan for the whole build when GRANTHERM_ENABLE_SANITIZERS is on.
if(GRANTHERM_ENABLE_SANITIZERS)
  # A UBSan finding stops the process (exit code != 0), so that a test fails on it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
