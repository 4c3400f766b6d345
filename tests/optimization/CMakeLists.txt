hisnet_add_test(NAME optimization_unit_tests LABEL unit
  SOURCES
    optimizer_test.cpp
    design_core_test.cpp
  LIBS hisnet_optimization)
