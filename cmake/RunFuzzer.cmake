# One fixed-time libFuzzer run (the ctest case fuzz.<name>, cmake/HisnetFuzz.cmake):
#   cmake -DFUZZER=exe -DSEED=corpus-dir -DWORK=dir -DSECONDS=n -P RunFuzzer.cmake
# Fuzzes from the checked-in seed corpus SEED into WORK/corpus (new inputs never go into the
# source tree), with a crashing, leaking, timing-out (10 s) or memory-hungry (2 GB) input
# written to WORK/artifacts/. The run's output is kept in WORK/last-run.log; its final stats
# (stat::number_of_executed_units, stat::average_exec_per_sec) are what docs/BENCHMARKS.md
# records. Fails when libFuzzer reports a finding.
foreach(var FUZZER SEED WORK SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "RunFuzzer.cmake: -D${var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
    -print_final_stats=1 -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus ${SEED}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE out)
file(WRITE ${WORK}/last-run.log "${out}")
string(REGEX MATCH "stat::number_of_executed_units: +[0-9]+" execs "${out}")
string(REGEX MATCH "stat::average_exec_per_sec: +[0-9]+" rate "${out}")
message(STATUS "${FUZZER}: ${SECONDS} s, ${execs}, ${rate}")
if(NOT rc EQUAL 0)
  message("${out}")
  message(FATAL_ERROR "${FUZZER} found an input that fails (exit ${rc}): see ${WORK}/artifacts/")
endif()
