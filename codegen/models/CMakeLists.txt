# The models hisnet generates (half-car host, candidate branches) and the hisnet-gen tool that
# writes generated/ ('make regenerate') or checks it ('generated_up_to_date' test). Needs GiNaC.
if(NOT HISNET_BUILD_SYMBOLIC)
  return()
endif()

add_library(hisnet_models model_generator.cpp netlist_branch.cpp derivation_count.cpp)
target_include_directories(hisnet_models PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_models PUBLIC hisnet_codegen hisnet_symbolic PRIVATE nlohmann_json::nlohmann_json)

hisnet_set_warnings(hisnet_models)

add_executable(hisnet-gen gen_main.cpp)
target_link_libraries(hisnet-gen PRIVATE hisnet_models CLI11::CLI11)
hisnet_set_warnings(hisnet-gen)

add_custom_target(regenerate
  COMMAND hisnet-gen --root ${PROJECT_SOURCE_DIR}
  DEPENDS hisnet-gen
  COMMENT "Regenerating generated/ from specs/generated.json"
  VERBATIM)

if(HISNET_BUILD_TESTS)
  add_test(NAME generated_up_to_date COMMAND hisnet-gen --root ${PROJECT_SOURCE_DIR} --check)
  set_tests_properties(generated_up_to_date PROPERTIES LABELS lint)
endif()
# The compiled-models provider (codegen/models/compiled_models.h): built-ins first, then the
# on-disk cache by structure, then GiNaC and the system compiler (runtime/jit).
add_library(hisnet_model_compiler compiled_models.cpp library_loading.cpp model_cache.cpp
  model_compiler.cpp batch_compile.cpp)
target_include_directories(hisnet_model_compiler PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_model_compiler PUBLIC hisnet_models hisnet_models_runtime hisnet_jit
  PRIVATE nlohmann_json::nlohmann_json hisnet_support)
hisnet_set_warnings(hisnet_model_compiler)

# Pipeline port operators of any host with candidates placed anywhere (issue 13): the generator
# and the provider of runtime::PortNetworkModel (derive, compile, cache, load).
add_library(hisnet_port_models port_generator.cpp port_model.cpp)
target_include_directories(hisnet_port_models PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_port_models PUBLIC hisnet_model_compiler hisnet_enumeration)
hisnet_set_warnings(hisnet_port_models)
