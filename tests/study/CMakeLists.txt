hisnet_add_test(NAME study_unit_tests LABEL unit
  SOURCES
    job_dependencies_test.cpp
    design_record_test.cpp
    design_core_test.cpp
    design_options_test.cpp
    full_car_study_test.cpp
    result_store_test.cpp
    result_store_trust_test.cpp
    limit_lattice_study_test.cpp
    family_study_test.cpp
    failed_candidate_test.cpp
    passive_impedance_test.cpp
  LIBS hisnet_study hisnet_enumeration)

if(TARGET hisnet_physical_study)
  hisnet_add_test(NAME physical_study_tests LABEL unit
    SOURCES physical_study_test.cpp
    LIBS hisnet_physical_study)
endif()

# Monotonicity on R=2,I=1,C=1 needs models compiled on demand (the symbolic layer).
if(TARGET hisnet_model_compiler)
  hisnet_add_test(NAME study_r2_monotonicity_tests LABEL slow
    SOURCES limit_lattice_r2_study_test.cpp
    LIBS hisnet_study hisnet_enumeration hisnet_model_compiler)
endif()

# Pareto fronts and the passive bound on real studies: each test process optimises its own
# fixture study (seconds in a Release build, minutes under the sanitizers, which skip the slow
# label in CI: .ci/run), and the bound against every candidate of the case study (a minute).
hisnet_add_test(NAME study_front_bound_tests LABEL slow
  SOURCES pareto_front_test.cpp passive_bound_test.cpp passive_bound_all_test.cpp
  LIBS hisnet_study)

# The scheduler's own cost per job (docs/BENCHMARKS.md; not a test).
add_executable(scheduling_bench scheduling_bench.cpp)
target_link_libraries(scheduling_bench PRIVATE hisnet_study)
hisnet_set_warnings(scheduling_bench)
