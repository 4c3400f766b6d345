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
  test_design.DesignReturnsTheReportItWrites)
foreach(test_class ${HISNET_PYTHON_TEST_CLASSES})
  string(REPLACE "test_" "" name ${test_class})
  string(REPLACE "." "." name ${name})
  add_test(NAME Python.${name}
    COMMAND ${Python3_EXECUTABLE} -m unittest -v ${test_class}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.${name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${HISNET_PYTHON_DIR};HISNET_BIN=$<TARGET_FILE:hisnet>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
