# hisnet_optimization: the defensive NLopt wrapper, the certified search over start sets, the
# family fit, and the network-level evaluator the studies optimise (docs/MODEL.md §5, §7; the
# studies themselves are in study/). Takes NetworkModel objects; no GiNaC here.
add_library(hisnet_optimization
  optimizer.cpp
  optimizer_options.cpp
  optimizer_presets.cpp
  optimizer_run.cpp
  optimizer_nlopt.cpp
  optimizer_global_stages.cpp
  optimizer_local_stages.cpp
  optimizer_starts.cpp
  optimizer_status.cpp
  certified_search.cpp
  family_realisation.cpp
  design_evaluator.cpp
  full_car_design_evaluator.cpp
  point_cost.cpp)
target_include_directories(hisnet_optimization PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_optimization
  PUBLIC hisnet_models_runtime
  PRIVATE ${HISNET_NLOPT_TARGET})
hisnet_set_warnings(hisnet_optimization)
