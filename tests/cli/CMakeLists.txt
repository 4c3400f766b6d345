if(NOT TARGET hisnet_symbolic)
  # A build without GiNaC: the program with the built-in models only.
  hisnet_add_test(NAME builtin_only_cli_tests LABEL cli
    SOURCES builtin_only_cli_test.cpp
    LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(builtin_only_cli_tests PRIVATE HISNET_BINARY="$<TARGET_FILE:hisnet>")
  add_dependencies(builtin_only_cli_tests hisnet)
  return()
endif()

hisnet_add_test(NAME cli_tests LABEL cli
  SOURCES impedance_cli_test.cpp network_input_test.cpp ss_cli_test.cpp tf_cli_test.cpp
    full_car_cli_test.cpp
    hostile_input_cli_test.cpp strict_numbers_test.cpp
  LIBS hisnet_cli nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE HISNET_BINARY="$<TARGET_FILE:hisnet>"
  HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests hisnet)
include(${CMAKE_CURRENT_SOURCE_DIR}/design.cmake)

hisnet_add_test(NAME cli_docs_tests LABEL cli
  SOURCES cli_docs_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_docs_tests PRIVATE
  HISNET_BINARY="$<TARGET_FILE:hisnet>"
  HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_docs_tests hisnet)

# The design request (validated before any work; the report survives a failing optional stage),
# option names in errors, and the one error hierarchy across the layers.
hisnet_add_test(NAME cli_request_tests LABEL cli
  SOURCES design_request_test.cpp option_names_test.cpp error_hierarchy_test.cpp
  LIBS hisnet_design_cli)

# The study across MPI ranks (study/distributed.h): mpirun -n 2 and -n 3 against one process.
if(HISNET_WITH_MPI)
  hisnet_add_test(NAME design_mpi_tests LABEL cli
    SOURCES design_mpi_test.cpp
    LIBS nlohmann_json::nlohmann_json)
  target_compile_definitions(design_mpi_tests PRIVATE
    HISNET_BINARY="$<TARGET_FILE:hisnet>" HISNET_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(design_mpi_tests hisnet)
endif()

# Files and faults (issue 12): gnuplot injection, planted symlinks, the folder lock, a forged
# runs.jsonl, an unwritable --export-model.
hisnet_add_test(NAME design_files_cli_tests LABEL cli
  SOURCES design_files_test.cpp
  LIBS hisnet_support nlohmann_json::nlohmann_json)
target_compile_definitions(design_files_cli_tests PRIVATE HISNET_BINARY="$<TARGET_FILE:hisnet>")
add_dependencies(design_files_cli_tests hisnet)

# Sizing a sweep (issue 14): design --dry-run and hisnet compile (batch libraries).
hisnet_add_test(NAME design_sizing_cli_tests LABEL cli
  SOURCES design_sizing_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(design_sizing_cli_tests PRIVATE HISNET_BINARY="$<TARGET_FILE:hisnet>")
add_dependencies(design_sizing_cli_tests hisnet)
# --host/--replace on tf, ss, simulate and design (issue 13).
hisnet_add_test(NAME host_placement_cli_tests LABEL cli
  SOURCES host_placement_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(host_placement_cli_tests PRIVATE HISNET_BINARY="$<TARGET_FILE:hisnet>"
  HISNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(host_placement_cli_tests hisnet)

# MAT-files (issue 18): read back with libmatio itself.
if(HISNET_WITH_MATIO)
  hisnet_add_test(NAME mat_file_cli_tests LABEL cli
    SOURCES mat_file_test.cpp
    LIBS hisnet_cli PkgConfig::MATIO nlohmann_json::nlohmann_json fmt::fmt)
  target_compile_definitions(mat_file_cli_tests PRIVATE HISNET_BINARY="$<TARGET_FILE:hisnet>")
  add_dependencies(mat_file_cli_tests hisnet)
endif()
