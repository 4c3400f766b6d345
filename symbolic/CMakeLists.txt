# hisnet_symbolic: closed forms with GiNaC. With codegen/, the only layer that links GiNaC.
if(NOT HISNET_BUILD_SYMBOLIC)
  return()
endif()

add_library(hisnet_symbolic
  symbol_table.cpp
  polynomial_form.cpp
  rational_function.cpp
  sp_impedance.cpp
  nodal_analysis.cpp
  pipeline_operator.cpp
  polynomial_in_s.cpp
  half_car.cpp
  half_car_state_space.cpp
  full_car_state_space.cpp
  sparse_polynomial.cpp
  sparse_ring.cpp)
target_include_directories(hisnet_symbolic PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_symbolic PUBLIC hisnet_network PkgConfig::GINAC)
hisnet_set_warnings(hisnet_symbolic)
