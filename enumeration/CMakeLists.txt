# hisnet_enumeration: catalogues of candidate networks, generic networks, families, placement
# and bridges (no GiNaC).
add_library(hisnet_enumeration
  complexity.cpp
  species_space.cpp
  network_count.cpp
  shape_generator.cpp
  canonical.cpp
  family.cpp
  limit_lattice.cpp
  catalogue.cpp
  generic_network.cpp
  placement.cpp
  bridge.cpp)
target_link_libraries(hisnet_enumeration PUBLIC hisnet_network)
target_compile_features(hisnet_enumeration PUBLIC cxx_std_20)
hisnet_set_warnings(hisnet_enumeration)
