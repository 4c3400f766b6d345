# The hisnet command-line program (links every layer). Without the symbolic layer
# (HISNET_BUILD_SYMBOLIC=OFF) it works with the built-in models only: the commands that need
# GiNaC are replaced by symbolic_unavailable.cpp, which says so, and models come from
# runtime::BuiltinModels (model_provider_builtin.cpp) instead of codegen::CompiledModels.
set(HISNET_CLI_SOURCES
  network_input.cpp
  strict_numbers.cpp
  network_model_argument.cpp
  host_placement.cpp
  model_settings.cpp
  tf_command.cpp
  bode_grid.cpp
  ss_command.cpp
  full_car_command.cpp
  option_names.cpp
  physical_stage.cpp
  realise_request.cpp
  realise_command.cpp
  report/atomic_file.cpp
  report/mat_struct.cpp)
if(TARGET hisnet_model_compiler)
  list(APPEND HISNET_CLI_SOURCES model_provider_compiled.cpp tf_closed_form.cpp
    impedance_command.cpp bench_command.cpp enumerate_command.cpp compile_command.cpp)
  set(HISNET_CLI_MODEL_LIBS hisnet_symbolic hisnet_model_compiler hisnet_port_models)
else()
  list(APPEND HISNET_CLI_SOURCES model_provider_builtin.cpp symbolic_unavailable.cpp)
  set(HISNET_CLI_MODEL_LIBS hisnet_models_runtime)
endif()
if(HISNET_WITH_MATIO)
  list(APPEND HISNET_CLI_SOURCES report/mat_file.cpp)
else()
  list(APPEND HISNET_CLI_SOURCES report/mat_file_unavailable.cpp)
endif()
add_library(hisnet_cli STATIC ${HISNET_CLI_SOURCES})
target_include_directories(hisnet_cli PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_cli PUBLIC ${HISNET_CLI_MODEL_LIBS} hisnet_enumeration hisnet_physical_study CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json hisnet_support)
hisnet_set_warnings(hisnet_cli)
if(HISNET_WITH_MATIO)
  target_link_libraries(hisnet_cli PRIVATE PkgConfig::MATIO)
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/design.cmake)

add_executable(hisnet main.cpp)
target_link_libraries(hisnet PRIVATE hisnet_cli hisnet_design_cli)
hisnet_set_warnings(hisnet)
