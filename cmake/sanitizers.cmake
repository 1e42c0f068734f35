# SPDX-License-Identifier: MIT
# ASan + UBSan for the whole build when GRANTHERM_ENABLE_SANITIZERS is on.
if(GRANTHERM_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
