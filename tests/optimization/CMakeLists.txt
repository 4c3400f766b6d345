hisnet_add_test(NAME optimization_unit_tests LABEL unit
  SOURCES
    optimizer_test.cpp
    optimizer_status_test.cpp
    optimizer_options_json_test.cpp
    optimizer_presets_test.cpp
    optimizer_stages_test.cpp
    certified_search_test.cpp
    design_evaluator_gradient_test.cpp
    point_gradient_test.cpp
    full_car_design_evaluator_test.cpp
  LIBS hisnet_optimization hisnet_enumeration)
