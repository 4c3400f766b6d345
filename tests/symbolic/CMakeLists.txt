if(NOT TARGET hisnet_symbolic)
  return()
endif()

hisnet_add_test(NAME symbolic_tests LABEL identity
  SOURCES nodal_analysis_test.cpp sp_impedance_test.cpp polynomial_form_test.cpp
    sparse_polynomial_test.cpp half_car_expanded_test.cpp hostile_values_test.cpp
    pipeline_operator_test.cpp
  LIBS hisnet_symbolic Eigen3::Eigen)
