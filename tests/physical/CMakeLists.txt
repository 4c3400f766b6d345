if(NOT TARGET hisnet_physical)
  return()
endif()

hisnet_add_test(NAME physical_unit_tests LABEL unit
  SOURCES
    components_test.cpp
    parameters_test.cpp
    model_test.cpp
    linear_consistency_test.cpp
    plot_files_test.cpp
  LIBS hisnet_physical hisnet_models_runtime)

# `hisnet realise` through a small driver of cli/realise_command.cpp (the lead wires the
# command into cli/main.cpp; the driver keeps the command tested until then and after).
if(TARGET hisnet_cli)
  # Once cli/CMakeLists.txt lists realise_command.cpp in hisnet_cli, the driver takes it from
  # there instead of compiling it again.
  get_target_property(_hisnet_cli_sources hisnet_cli SOURCES)
  set(_realise_source ${PROJECT_SOURCE_DIR}/cli/realise_command.cpp)
  foreach(_s IN LISTS _hisnet_cli_sources)
    if(_s MATCHES "realise_command\\.cpp$")
      set(_realise_source "")
    endif()
  endforeach()
  add_executable(hisnet_realise_driver realise_driver_main.cpp ${_realise_source})
  target_include_directories(hisnet_realise_driver PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(hisnet_realise_driver PRIVATE hisnet_cli hisnet_physical CLI11::CLI11)
  hisnet_set_warnings(hisnet_realise_driver)
  hisnet_add_test(NAME physical_cli_tests LABEL cli
    SOURCES realise_cli_test.cpp
    LIBS hisnet_study hisnet_support nlohmann_json::nlohmann_json)
  target_compile_definitions(physical_cli_tests PRIVATE
    HISNET_BINARY="$<TARGET_FILE:hisnet_realise_driver>")
  add_dependencies(physical_cli_tests hisnet_realise_driver)
endif()
