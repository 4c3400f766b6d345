# hisnet_set_warnings(target): one warning set for every target of the project.
option(HISNET_WERROR "Treat compiler warnings as errors" OFF)
function(hisnet_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  # GCC 12 reports false -Wrestrict positives inside libstdc++ string concatenation (GCC PR 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(HISNET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
