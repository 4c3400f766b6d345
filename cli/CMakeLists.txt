# The hisnet command-line program (links every layer).
add_library(hisnet_cli STATIC
  network_input.cpp
  network_model_argument.cpp
  model_settings.cpp
  impedance_command.cpp
  tf_command.cpp
  ss_command.cpp
  bench_command.cpp
  enumerate_command.cpp
  option_names.cpp
  physical_stage.cpp
  realise_request.cpp
  realise_command.cpp
  report/atomic_file.cpp)
target_include_directories(hisnet_cli PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_cli PUBLIC hisnet_symbolic hisnet_enumeration hisnet_model_compiler hisnet_physical hisnet_optimization CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
hisnet_set_warnings(hisnet_cli)

include(${CMAKE_CURRENT_SOURCE_DIR}/design.cmake)

add_executable(hisnet main.cpp)
target_link_libraries(hisnet PRIVATE hisnet_cli hisnet_design_cli)
hisnet_set_warnings(hisnet)
