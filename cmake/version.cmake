# SPDX-License-Identifier: MIT
# GRANTHERM_CODE_VERSION: `git describe` of the source tree at configure time, or the project
# version when the tree is not a git checkout.
find_package(Git QUIET)
set(GRANTHERM_CODE_VERSION "${PROJECT_VERSION}")
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _describe OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _rc ERROR_QUIET)
  if(_rc EQUAL 0 AND _describe)
    set(GRANTHERM_CODE_VERSION "${PROJECT_VERSION}+${_describe}")
  endif()
endif()
