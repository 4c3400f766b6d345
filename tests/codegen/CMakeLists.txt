# Tests of codegen/ (and, through it, of runtime/jit on generated sources).
if(NOT TARGET hisnet_codegen)
  return()
endif()
# runtime/CMakeLists.txt adds runtime/jit; a checkout without runtime/ still gets the JIT here.
if(NOT TARGET hisnet_jit)
  add_subdirectory(${PROJECT_SOURCE_DIR}/runtime/jit ${CMAKE_BINARY_DIR}/runtime/jit)
endif()

add_library(hisnet_codegen_test_support STATIC
  codegen_test_support.cpp
  determinism_cases.cpp
)
target_include_directories(hisnet_codegen_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hisnet_codegen_test_support PUBLIC hisnet_codegen hisnet_jit GTest::gtest)
hisnet_set_warnings(hisnet_codegen_test_support)

# Prints the emitted determinism cases; run twice by the cross-process determinism test.
add_executable(codegen_determinism_probe determinism_probe.cpp)
target_link_libraries(codegen_determinism_probe PRIVATE hisnet_codegen_test_support)
hisnet_set_warnings(codegen_determinism_probe)

hisnet_add_test(NAME codegen_unit_tests LABEL unit
  SOURCES
    cpp_printer_test.cpp
    determinism_test.cpp
    emitter_test.cpp
    file_writer_test.cpp
    float_format_test.cpp
    horner_test.cpp
    ir_builder_test.cpp
    ir_test.cpp
    spec_hash_test.cpp
  LIBS hisnet_codegen_test_support)
target_compile_definitions(codegen_unit_tests PRIVATE
  HISNET_DETERMINISM_PROBE="$<TARGET_FILE:codegen_determinism_probe>")
add_dependencies(codegen_unit_tests codegen_determinism_probe)

hisnet_add_test(NAME codegen_golden_tests LABEL golden
  SOURCES cpp_printer_golden_test.cpp
  LIBS hisnet_codegen_test_support)
target_compile_definitions(codegen_golden_tests PRIVATE
  HISNET_CODEGEN_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

hisnet_add_test(NAME codegen_equivalence_tests LABEL equivalence
  SOURCES equivalence_test.cpp
  LIBS hisnet_codegen_test_support)

# Size and compile-time measurement for large polynomials (not a test): prints JSON.
add_executable(codegen_size_bench codegen_size_bench.cpp)
target_link_libraries(codegen_size_bench PRIVATE hisnet_codegen hisnet_jit)
hisnet_set_warnings(codegen_size_bench)

# The same for the real fully symbolic half-car denominator (needs symbolic/; not built by
# default, so a change of symbolic/'s API cannot break the default build):
#   cmake --build build --target codegen_half_car_bench && build/bin/codegen_half_car_bench 1 2
if(TARGET hisnet_symbolic)
  add_executable(codegen_half_car_bench EXCLUDE_FROM_ALL codegen_half_car_bench.cpp)
  target_link_libraries(codegen_half_car_bench PRIVATE hisnet_codegen hisnet_jit hisnet_symbolic)
  hisnet_set_warnings(codegen_half_car_bench)
endif()
