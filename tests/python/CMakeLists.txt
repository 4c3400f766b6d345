# The Python module (python/, docs/PYTHON.md) tested with the system python3 it is built for:
# one ctest per test class of test_*.py (unittest, no other package than NumPy), each naming
# the behaviour it checks. HISNET_BIN is the program the tests compare with (the CLI's JSON).
if(NOT TARGET hisnet_python OR NOT TARGET hisnet)
  return()
endif()
set(HISNET_PYTHON_TEST_CLASSES
  test_network.ParseReadsExpressionsAndNetlists
  test_network.EnumerateAndImpedanceReturnWhatTheCliPrints
  test_model.StateSpaceEqualsTheCliJsonToTheLastBit
  test_model.TransferFunctionsFollowTheNumpyShapeContract
  test_model.SimulateReturnsZeroCopyHistoriesWithTheCliPeaks
  test_errors.ErrorsAreTheCliErrorsAsPythonExceptions
  test_errors.ThreadsMakingTheirFirstArraysAtOnceDoNotDeadlock
  test_design.DesignReturnsTheReportItWrites)
foreach(test_class ${HISNET_PYTHON_TEST_CLASSES})
  string(REPLACE "test_" "" name ${test_class})
  add_test(NAME Python.${name}
    COMMAND ${Python3_EXECUTABLE} -m unittest -v ${test_class}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${HISNET_PYTHON_DIR};HISNET_BIN=$<TARGET_FILE:hisnet>;PYTHONDONTWRITEBYTECODE=1")
endforeach()

# cmake --install puts the module where the system python3 finds it under the prefix.
add_test(NAME Python.InstallPutsTheModuleWherePython3FindsIt
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${HISNET_PYTHON_INSTALL_DIR} ${Python3_EXECUTABLE})
set_tests_properties(Python.InstallPutsTheModuleWherePython3FindsIt PROPERTIES
  LABELS python TIMEOUT 300)

# examples/python/design_and_inspect.py runs (designs one candidate on a small budget).
add_test(NAME Python.ExampleDesignsAndInspectsACandidate
  COMMAND bash -c "set -o pipefail && d=$(mktemp -d) && trap 'rm -rf $d' EXIT && ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/design_and_inspect.py --out $d/study --budget 1500 | tee $d/log && grep -q 'peak |F_R| over the bump' $d/log")
set_tests_properties(Python.ExampleDesignsAndInspectsACandidate PROPERTIES LABELS python
  TIMEOUT 300 ENVIRONMENT "PYTHONPATH=${HISNET_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1")
