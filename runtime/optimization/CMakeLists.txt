# hisnet_optimization: the defensive NLopt wrapper and the network-level design core (docs/MODEL.md
# §5, §7). Takes NetworkModel objects; no GiNaC here (compiling models is the CLI's job).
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
  dependency_pool.cpp
  design.cpp
  design_study.cpp
  family_realisation.cpp
  family_distinction.cpp
  design_evaluator.cpp
  point_cost.cpp)
target_include_directories(hisnet_optimization PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_optimization
  PUBLIC hisnet_models_runtime
  PRIVATE ${HISNET_NLOPT_TARGET})
hisnet_set_warnings(hisnet_optimization)
