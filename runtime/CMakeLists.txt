# hisnet_runtime: numeric half-car model, simulation, load cases and metrics. No GiNaC here.

get_filename_component(HISNET_REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}" DIRECTORY)

# Embed specs/parameters.json at build time (no run-time dependency on the repository).
set(HISNET_PARAMETERS_JSON_FILE ${HISNET_REPO_ROOT}/specs/parameters.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HISNET_PARAMETERS_JSON_FILE})
file(READ ${HISNET_PARAMETERS_JSON_FILE} HISNET_PARAMETERS_JSON)
string(FIND "${HISNET_PARAMETERS_JSON}" ")hisnet_json\"" _hisnet_delimiter)
if(NOT _hisnet_delimiter EQUAL -1)
  message(FATAL_ERROR "specs/parameters.json contains the raw-string delimiter )hisnet_json\"")
endif()
set(HISNET_RUNTIME_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated_include)
configure_file(vehicle/parameters_json.h.in
               ${HISNET_RUNTIME_GENERATED}/hisnet_runtime_generated/parameters_json.h @ONLY)

add_library(hisnet_runtime
  vehicle/branch_operator.cpp
  vehicle/branch_realisation.cpp
  vehicle/cost_evaluator.cpp
  numerics/adjoint_channel.cpp
  numerics/balancing.cpp
  numerics/discretisation.cpp
  vehicle/half_car_frequency_response.cpp
  vehicle/half_car_model.cpp
  vehicle/half_car_port_frequency_response.cpp
  vehicle/half_car_port_model.cpp
  vehicle/his_admittance.cpp
  vehicle/his_geometry.cpp
  numerics/input_history.cpp
  numerics/inter_sample_extremum.cpp
  numerics/metrics.cpp
  numerics/number_format.cpp
  vehicle/parameters.cpp
  vehicle/port_geometry.cpp
  vehicle/port_operator.cpp
  vehicle/port_passivity.cpp
  vehicle/port_realisation.cpp
  numerics/polynomial.cpp
  numerics/response_channel.cpp
  numerics/sensitivity_channel.cpp
  numerics/sensitivity_discretisation.cpp
  numerics/simulator.cpp
  numerics/state_space.cpp
  numerics/state_space_derivative.cpp
  numerics/lyapunov.cpp
  numerics/stationary_variance.cpp
  vehicle/half_car_sensitivity.cpp
  vehicle/full_car_parameters.cpp
  vehicle/full_car_port_model.cpp
  vehicle/full_car_model.cpp
  numerics/validation.cpp
  load_cases/bicycle_model.cpp
  load_cases/bump.cpp
  load_cases/fishhook.cpp
  load_cases/rough_road.cpp
  load_cases/full_car_load_cases.cpp
  load_cases/options_json.cpp
)
target_include_directories(hisnet_runtime
  PUBLIC $<BUILD_INTERFACE:${HISNET_REPO_ROOT}> $<INSTALL_INTERFACE:include>
  PRIVATE ${HISNET_RUNTIME_GENERATED})
# hisnet_generated: the closed-form mechanical state space (generated/half_car_state_space.cpp).
target_link_libraries(hisnet_runtime PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json hisnet_generated)
hisnet_set_warnings(hisnet_runtime)

# Micro-benchmark of one optimiser cost evaluation (prints JSON; not a test).
add_executable(runtime_bench runtime_bench.cpp)
target_link_libraries(runtime_bench PRIVATE hisnet_runtime)
hisnet_set_warnings(runtime_bench)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/jit/CMakeLists.txt)
  add_subdirectory(jit)
endif()
