# hisnet_study: design studies over an evaluator (docs/DESIGN.md): the options and their hash, the
# result store (append-and-fsync, resume), the job runner (threads, dependencies, progress), and
# the network-level design study with its limit lattice, families and ranking. No GiNaC here.
add_library(hisnet_study
  design_options.cpp
  candidate_result.cpp
  design_record.cpp
  config_hash.cpp
  result_store.cpp
  record_checks.cpp
  job_dependencies.cpp
  job_runner.cpp
  design_problem.cpp
  candidate_optimisation.cpp
  limit_links.cpp
  family_member.cpp
  failed_job.cpp
  ranking.cpp
  family_distinction.cpp
  design_study.cpp
  pareto_front.cpp
  pareto_study.cpp
  network_storage_form.cpp
  bound_problem.cpp
  passive_bound.cpp)
# The study across MPI ranks (distributed.h): the MPI runner, or the one-process stand-in.
if(HISNET_WITH_MPI)
  target_sources(hisnet_study PRIVATE distributed_mpi.cpp)
  target_link_libraries(hisnet_study PRIVATE MPI::MPI_CXX)
else()
  target_sources(hisnet_study PRIVATE distributed_serial.cpp)
endif()
target_include_directories(hisnet_study PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hisnet_study PUBLIC hisnet_optimization hisnet_network PRIVATE hisnet_support)
hisnet_set_warnings(hisnet_study)

# hisnet_physical_study: the physical-realisation stage as a study over the physical evaluator
# (physical/), and the linear start it begins from.
if(TARGET hisnet_physical)
  add_library(hisnet_physical_study physical_study.cpp physical_study_report.cpp linear_start.cpp)
  target_include_directories(hisnet_physical_study PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(hisnet_physical_study PUBLIC hisnet_study hisnet_physical)
  hisnet_set_warnings(hisnet_physical_study)
endif()
