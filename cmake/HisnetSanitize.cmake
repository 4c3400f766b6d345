# HISNET_SANITIZE=ON: every target of the build (libraries, tests, the program) with
# AddressSanitizer (LeakSanitizer included) and UndefinedBehaviorSanitizer; the first finding
# aborts the process (-fno-sanitize-recover), so a test with a finding fails. `make sanitize`
# builds and runs the whole suite this way in build-asan (docs/TESTING.md). HISNET_FUZZ=ON
# implies the same flags (cmake/HisnetFuzz.cmake).
#
# CLN (GiNaC's number library) makes one static allocation at exit that LeakSanitizer reports;
# tests/lsan.supp suppresses it. LSAN_OPTIONS must name that file both when the build runs a
# test binary to discover its cases (gtest_discover_tests: a report there deletes the binary)
# and when ctest runs the cases: `make sanitize` exports HISNET_SANITIZER_ENV for both, and
# every test gets it as its ENVIRONMENT too (hisnet_add_test), so a plain ctest works.
option(HISNET_SANITIZE "Build with -fsanitize=address,undefined (make sanitize)" OFF)
set(HISNET_LSAN_SUPPRESSIONS ${CMAKE_CURRENT_LIST_DIR}/../tests/lsan.supp)
cmake_path(NORMAL_PATH HISNET_LSAN_SUPPRESSIONS)
set(HISNET_SANITIZER_ENV "")
if(HISNET_SANITIZE OR HISNET_FUZZ)
  set(HISNET_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
  add_compile_options(${HISNET_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # print_suppressions=0: LSan would otherwise print its table of used suppressions (CLN's
  # allocation) at every exit, into the output of the child processes that tests compare
  # (codegen's Determinism.SeparateProcessesGiveByteIdenticalSource failed on it).
  set(HISNET_SANITIZER_ENV
      "LSAN_OPTIONS=suppressions=${HISNET_LSAN_SUPPRESSIONS}:print_suppressions=0")
endif()
