# Fuzzing harnesses (tests/fuzz/, docs/TESTING.md).
#
# hisnet_add_fuzz_harness(NAME name SOURCES ... LIBS ...): a harness is one file defining
# LLVMFuzzerTestOneInput for one parser of user input, with its seed corpus in
# tests/fuzz/corpus/<name>/. Every build (any compiler) links it with tests/fuzz/replay_main.cpp
# into fuzz_replay_<name> and adds the ctest case fuzz_corpus.<name> (label corpus): the corpus
# replayed once, a fast regression test of the default run. With HISNET_FUZZ=ON (clang only)
# it is also linked with libFuzzer into <name>_fuzzer, and the case fuzz.<name> (label fuzz,
# configuration Fuzz, so neither `ctest` nor `make test` runs it; `make fuzz` does) fuzzes it
# for HISNET_FUZZ_SECONDS from the seed corpus, into <build>/fuzz/<name>/ (grown corpus,
# artifacts, the last run's log). The target hisnet_fuzzers builds every fuzzer.
option(HISNET_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; make fuzz)" OFF)
set(HISNET_FUZZ_SECONDS 60 CACHE STRING "Seconds each harness runs in its fuzz.<name> test")
if(HISNET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HISNET_FUZZ=ON needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for every library the harnesses call; libFuzzer itself is linked into
  # the fuzzers only.
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_custom_target(hisnet_fuzzers)
endif()

function(hisnet_add_fuzz_harness)
  cmake_parse_arguments(F "" "NAME" "SOURCES;LIBS" ${ARGN})
  set(corpus ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${F_NAME})
  add_executable(fuzz_replay_${F_NAME} ${F_SOURCES} ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
  target_link_libraries(fuzz_replay_${F_NAME} PRIVATE ${F_LIBS})
  target_include_directories(fuzz_replay_${F_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  hisnet_set_warnings(fuzz_replay_${F_NAME})
  add_test(NAME fuzz_corpus.${F_NAME} COMMAND fuzz_replay_${F_NAME} ${corpus})
  set_tests_properties(fuzz_corpus.${F_NAME} PROPERTIES LABELS corpus TIMEOUT 120)
  if(HISNET_SANITIZER_ENV)
    set_tests_properties(fuzz_corpus.${F_NAME} PROPERTIES ENVIRONMENT "${HISNET_SANITIZER_ENV}")
  endif()
  if(NOT HISNET_FUZZ)
    return()
  endif()
  add_executable(${F_NAME}_fuzzer ${F_SOURCES})
  target_link_libraries(${F_NAME}_fuzzer PRIVATE ${F_LIBS})
  target_include_directories(${F_NAME}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${F_NAME}_fuzzer PRIVATE -fsanitize=fuzzer)
  hisnet_set_warnings(${F_NAME}_fuzzer)
  add_dependencies(hisnet_fuzzers ${F_NAME}_fuzzer)
  add_test(NAME fuzz.${F_NAME} CONFIGURATIONS Fuzz
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${F_NAME}_fuzzer> -DSEED=${corpus}
      -DWORK=${CMAKE_BINARY_DIR}/fuzz/${F_NAME} -DSECONDS=${HISNET_FUZZ_SECONDS}
      -P ${PROJECT_SOURCE_DIR}/cmake/RunFuzzer.cmake)
  math(EXPR timeout "${HISNET_FUZZ_SECONDS} + 300")
  set_tests_properties(fuzz.${F_NAME} PROPERTIES LABELS fuzz TIMEOUT ${timeout} RUN_SERIAL ON)
endfunction()
