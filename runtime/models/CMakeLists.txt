# hisnet_models_runtime: the checked-in (and on-demand compiled) models, bound to parameter
# values: transfer-function matrices from the generated host, state spaces, poles; and the
# ModelProvider seam with its built-in implementation (runtime/models/model_provider.h). No GiNaC.
add_library(hisnet_models_runtime
  network_model.cpp
  passive_impedance.cpp
  model_provider.cpp
  builtin_models.cpp
  transfer_matrix.cpp
  port_network_model.cpp)
target_include_directories(hisnet_models_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(hisnet_models_runtime PUBLIC hisnet_runtime hisnet_generated hisnet_network)
hisnet_set_warnings(hisnet_models_runtime)
