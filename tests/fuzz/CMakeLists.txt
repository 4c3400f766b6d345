# Fuzzing harnesses, one per parser of user input (cmake/HisnetFuzz.cmake, docs/TESTING.md).
# Each corpus in corpus/<name>/ is replayed by the default run (label corpus); the fixed-time
# fuzz runs are `make fuzz`. Inputs that still crash a parser wait in known-crashes/<name>/
# (not replayed) until the parser is fixed, then move into the corpus.
hisnet_add_fuzz_harness(NAME sp_network SOURCES sp_network_fuzz.cpp LIBS hisnet_network)
hisnet_add_fuzz_harness(NAME netlist SOURCES netlist_fuzz.cpp LIBS hisnet_network)
hisnet_add_fuzz_harness(NAME assignments SOURCES assignments_fuzz.cpp LIBS hisnet_cli)
hisnet_add_fuzz_harness(NAME complex SOURCES complex_fuzz.cpp LIBS hisnet_cli)
hisnet_add_fuzz_harness(NAME vehicle_json SOURCES vehicle_json_fuzz.cpp fuzz_temp_file.cpp
  LIBS hisnet_cli)
hisnet_add_fuzz_harness(NAME runs_jsonl SOURCES runs_jsonl_fuzz.cpp fuzz_temp_file.cpp
  LIBS hisnet_study)
# The strict numeric option parsers (cli/strict_numbers.h) come with issue 12's input half;
# their harness is built once that header is in the tree.
if(EXISTS ${PROJECT_SOURCE_DIR}/cli/strict_numbers.h)
  hisnet_add_fuzz_harness(NAME strict_numbers SOURCES strict_numbers_fuzz.cpp LIBS hisnet_cli)
endif()
