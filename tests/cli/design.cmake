# Tests of `hisnet design` and `hisnet simulate` (they run the hisnet program). Included from
# tests/cli/CMakeLists.txt. HISNET_DESIGN_TEST_BINARY names the program target (default hisnet).
if(NOT HISNET_DESIGN_TEST_BINARY)
  set(HISNET_DESIGN_TEST_BINARY hisnet)
endif()
hisnet_add_test(NAME design_cli_tests LABEL cli
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/design_command_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/design_simulate_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pareto_command_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bound_command_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/full_car_design_test.cpp
  LIBS hisnet_study nlohmann_json::nlohmann_json)
target_compile_definitions(design_cli_tests PRIVATE
  HISNET_BINARY="$<TARGET_FILE:${HISNET_DESIGN_TEST_BINARY}>"
  HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(design_cli_tests ${HISNET_DESIGN_TEST_BINARY})
