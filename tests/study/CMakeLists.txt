hisnet_add_test(NAME study_unit_tests LABEL unit
  SOURCES
    job_dependencies_test.cpp
    design_core_test.cpp
    design_options_test.cpp
    result_store_test.cpp
    result_store_trust_test.cpp
    limit_lattice_study_test.cpp
    family_study_test.cpp
  LIBS hisnet_study hisnet_enumeration)

if(TARGET hisnet_physical_study)
  hisnet_add_test(NAME physical_study_tests LABEL unit
    SOURCES physical_study_test.cpp
    LIBS hisnet_physical_study)
endif()
