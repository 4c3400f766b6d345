# hisnet_models_runtime: the checked-in (and on-demand compiled) models, bound to parameter
# values: transfer-function matrices from the generated host, state spaces, poles. No GiNaC.
add_library(hisnet_models_runtime
  network_model.cpp
  transfer_matrix.cpp)
target_include_directories(hisnet_models_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(hisnet_models_runtime PUBLIC hisnet_runtime hisnet_generated)
hisnet_set_warnings(hisnet_models_runtime)
