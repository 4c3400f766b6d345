hisnet_add_test(NAME runtime_unit_tests LABEL unit
  SOURCES
    adjoint_channel_test.cpp
    balancing_test.cpp
    branch_operator_test.cpp
    continuous_peak_test.cpp
    cost_evaluator_test.cpp
    discretisation_test.cpp
    full_car_load_cases_test.cpp
    full_car_port_model_test.cpp
    full_car_road_test.cpp
    half_car_model_test.cpp
    load_cases_bump_test.cpp
    load_cases_fishhook_test.cpp
    load_cases_rough_road_test.cpp
    metrics_test.cpp
    numeric_state_space_reference.cpp
    parameters_test.cpp
    sensitivity_channel_test.cpp
    simulator_test.cpp
    state_space_closed_form_test.cpp
    stationary_variance_test.cpp
  LIBS hisnet_runtime)

# The independent second method (CVODE) links SUNDIALS; only this test does.
if(TARGET SUNDIALS::cvode_shared)
  hisnet_add_test(NAME runtime_cvode_cross_check LABEL unit
    SOURCES cvode_cross_check_test.cpp cvode_reference.cpp
    LIBS hisnet_runtime SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
         SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
else()
  message(WARNING "SUNDIALS not found: runtime_cvode_cross_check is not built")
endif()

# The half-car driven by pipeline port operators (issue 13) and its independent netlist solve
# (tests/support/laplace_half_car.h); the branch-form equivalence uses the built-in models.
hisnet_add_test(NAME runtime_port_model_tests LABEL unit
  SOURCES
    half_car_port_laplace_test.cpp
    half_car_port_model_test.cpp
    port_operator_test.cpp
    port_passivity_test.cpp
    port_realisation_test.cpp
  LIBS hisnet_models_runtime hisnet_test_laplace)
