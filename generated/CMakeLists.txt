# hisnet_generated: the checked-in evaluators. Built without GiNaC, with the strictest warnings.
# Do not edit the sources: `make regenerate` rewrites them from specs/generated.json.
add_library(hisnet_generated
  half_car_p3q2.cpp
  half_car_state_space.cpp
  full_car_state_space.cpp
  branches_r1i1c1.cpp
  catalogue.cpp)
target_include_directories(hisnet_generated PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
hisnet_set_warnings(hisnet_generated)
