hisnet_add_test(NAME enumeration_tests LABEL unit
  SOURCES
    complexity_test.cpp
    canonical_test.cpp
    catalogue_test.cpp
    family_test.cpp
    limit_lattice_test.cpp
    generic_network_test.cpp
    placement_test.cpp
    site_placement_test.cpp
    host_pipelines_test.cpp
    bridge_test.cpp
  LIBS hisnet_enumeration)
target_compile_definitions(enumeration_tests PRIVATE HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Placement checked against the symbolic layer's Z(s) (needs GiNaC).
if(TARGET hisnet_symbolic)
  hisnet_add_test(NAME enumeration_symbolic_tests LABEL unit
    SOURCES placement_impedance_test.cpp
    LIBS hisnet_enumeration hisnet_symbolic)
  target_compile_definitions(enumeration_symbolic_tests
    PRIVATE HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The `hisnet enumerate` command in-process (a build without GiNaC has only its stub).
if(TARGET hisnet_cli AND TARGET hisnet_symbolic)
  hisnet_add_test(NAME enumerate_command_tests LABEL cli
    SOURCES enumerate_command_test.cpp
    LIBS hisnet_cli)
  target_compile_definitions(enumerate_command_tests
    PRIVATE HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
