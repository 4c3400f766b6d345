include(GoogleTest)

# hisnet_add_test(NAME name LABEL label SOURCES ... LIBS ...): one gtest binary, discovered by ctest.
function(hisnet_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  hisnet_set_warnings(${T_NAME})
  # Every case has a timeout, so a hang fails one test instead of the whole CI run. A
  # sanitizer build runs every case with LSAN_OPTIONS naming tests/lsan.supp.
  set(env)
  if(HISNET_SANITIZER_ENV)
    set(env ENVIRONMENT "${HISNET_SANITIZER_ENV}")
  endif()
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS ${T_LABEL} TIMEOUT 300 ${env}
    DISCOVERY_TIMEOUT 60)
endfunction()

set(HISNET_SKIP_TESTS "" CACHE STRING "test folders to leave out (development aid)")
# Every folder of tests/ that has a CMakeLists.txt (tests of generated/ are in models/; the
# fuzzing harnesses and their corpus replays are in fuzz/). A
# folder needing the symbolic layer returns early without it (HISNET_BUILD_SYMBOLIC=OFF).
foreach(layer support network enumeration symbolic codegen models runtime jit optimization physical study cli
    octave python fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt AND NOT layer IN_LIST HISNET_SKIP_LAYERS
     AND NOT layer IN_LIST HISNET_SKIP_TESTS)
    add_subdirectory(${layer})
  endif()
endforeach()
