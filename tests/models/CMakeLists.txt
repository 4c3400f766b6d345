# Tests of the models: the built-in provider and the runtime models (no GiNaC, every build),
# then the generator, the compiled-models provider and the equivalence with the symbolic layer
# (HISNET_BUILD_SYMBOLIC=ON only).
hisnet_add_test(NAME models_runtime_unit_tests LABEL unit
  SOURCES transfer_matrix_test.cpp state_space_derivative_test.cpp builtin_models_test.cpp
  LIBS hisnet_models_runtime)

if(NOT TARGET hisnet_model_compiler)
  return()
endif()
hisnet_add_test(NAME model_equivalence_tests LABEL equivalence
  SOURCES generated_vs_symbolic_test.cpp generated_vs_numeric_test.cpp state_space_vs_symbolic_test.cpp
    jacobian_vs_symbolic_test.cpp
  LIBS hisnet_models hisnet_models_runtime)
hisnet_add_test(NAME generator_tests LABEL golden
  SOURCES generator_determinism_test.cpp
  LIBS hisnet_models)
hisnet_add_test(NAME netlist_branch_tests LABEL equivalence
  SOURCES netlist_branch_test.cpp
  LIBS hisnet_model_compiler)
hisnet_add_test(NAME jacobian_jit_tests LABEL equivalence
  SOURCES jacobian_jit_test.cpp
  LIBS hisnet_model_compiler)
hisnet_add_test(NAME compiled_models_tests LABEL unit
  SOURCES compiled_models_test.cpp
  LIBS hisnet_model_compiler)
hisnet_add_test(NAME port_model_tests LABEL equivalence
  SOURCES port_model_test.cpp port_passivity_test.cpp
  LIBS hisnet_port_models hisnet_symbolic Eigen3::Eigen)
target_compile_definitions(port_model_tests PRIVATE HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The generation cost of one placement (not a test; prints JSON; docs/BENCHMARKS.md).
add_executable(port_model_bench port_model_bench.cpp)
target_link_libraries(port_model_bench PRIVATE hisnet_port_models)
target_compile_definitions(port_model_bench PRIVATE HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hisnet_set_warnings(port_model_bench)
# The general path end to end: NetworkModel::from_ports against the branch path and an
# independent Laplace solve (issue 13).
hisnet_add_test(NAME port_path_tests LABEL equivalence
  SOURCES port_path_test.cpp
  LIBS hisnet_port_models hisnet_optimization hisnet_test_laplace)
target_compile_definitions(port_path_tests PRIVATE HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Full-car hosts (issue 17): the port path on the 7-DOF car against the built-in layouts and an
# independent nodal solve.
hisnet_add_test(NAME full_car_host_tests LABEL equivalence
  SOURCES full_car_host_test.cpp
  LIBS hisnet_port_models hisnet_optimization hisnet_test_laplace)
target_compile_definitions(full_car_host_tests PRIVATE HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The full car's mechanical state space in closed form (issue 17): generated vs GiNaC, and the
# runtime's assembly vs the numeric port model and the Laplace-domain solve.
hisnet_add_test(NAME full_car_state_space_tests LABEL equivalence
  SOURCES full_car_state_space_test.cpp
  LIBS hisnet_models hisnet_models_runtime)
hisnet_add_test(NAME batch_compile_tests LABEL unit
  SOURCES batch_compile_test.cpp
  LIBS hisnet_model_compiler)
