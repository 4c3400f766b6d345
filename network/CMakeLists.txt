# hisnet_network: value types and parsers for networks (no GiNaC).
add_library(hisnet_network
  errors.cpp
  element.cpp
  sp_network.cpp
  netlist.cpp
  printable_text.cpp
  text_file.cpp
  node_union.cpp
  host_pipelines.cpp)
target_include_directories(hisnet_network PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_compile_features(hisnet_network PUBLIC cxx_std_20)
hisnet_set_warnings(hisnet_network)
