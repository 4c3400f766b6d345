# hisnet_physical: the nonlinear lumped HIS (orifices, pipes, accumulators, chamber
# compressibility, dual-spring devices) coupled to the half-car and integrated with SUNDIALS
# CVODE (BDF); the physical benchmark, orifice fit, realisation of networks as parts, and the
# physical cost the physical study optimises (study/physical_study.h; docs/MODEL.md §4, §9).
# No GiNaC here.
if(NOT TARGET SUNDIALS::cvode_shared)
  message(WARNING "SUNDIALS CVODE not found: physical/ is not built (install libsundials-dev)")
  return()
endif()

add_library(hisnet_physical
  errors.cpp
  components/accumulator.cpp
  components/cylinder.cpp
  components/dual_spring_device.cpp
  components/fluid.cpp
  components/orifice.cpp
  components/pipe.cpp
  physical_parameters.cpp
  branch_design.cpp
  excitation.cpp
  cvode_solver.cpp
  his_model.cpp
  simulation.cpp
  physical_cost.cpp
  orifice_fit.cpp
  realisation.cpp
  plot.cpp
  options_json.cpp
)
target_include_directories(hisnet_physical PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_physical
  PUBLIC hisnet_runtime hisnet_network nlohmann_json::nlohmann_json
         Eigen3::Eigen
  PRIVATE hisnet_support SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared)
hisnet_set_warnings(hisnet_physical)

# Micro-benchmark of one physical cost evaluation (prints JSON; not a test).
add_executable(physical_bench physical_bench.cpp)
target_link_libraries(physical_bench PRIVATE hisnet_physical)
hisnet_set_warnings(physical_bench)
