# Tests of runtime/jit (no GiNaC: the sources compiled here are written by hand).
if(NOT TARGET hisnet_jit)
  add_subdirectory(${PROJECT_SOURCE_DIR}/runtime/jit ${CMAKE_BINARY_DIR}/runtime/jit)
endif()

hisnet_add_test(NAME jit_unit_tests LABEL unit
  SOURCES compiled_library_test.cpp cache_trust_test.cpp cache_lock_test.cpp process_test.cpp
    sha256_test.cpp
  LIBS hisnet_jit)
