# Examples, built with the project and run as smoke tests.
add_executable(example_frequency_response frequency_response.cpp)
target_link_libraries(example_frequency_response PRIVATE hisnet_models_runtime)
hisnet_set_warnings(example_frequency_response)
if(HISNET_BUILD_TESTS)
  add_test(NAME example_frequency_response COMMAND example_frequency_response)
  set_tests_properties(example_frequency_response PROPERTIES LABELS example)
  # Install into a scratch prefix, then build examples/consumer against it with find_package.
  # Not in a sanitizer build (make sanitize): the consumer is compiled without the sanitizer
  # runtime, so it cannot link the instrumented libraries; `make test` checks the package.
  if(HISNET_SANITIZE)
    return()
  endif()
  add_test(NAME installed_package_is_usable
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
      -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test
      -P ${PROJECT_SOURCE_DIR}/cmake/TestInstalledPackage.cmake)
  # It configures, builds and runs a consumer of the installed package (about 20 s): "slow", so
  # `ctest -LE slow` is the quick loop while developing.
  set_tests_properties(installed_package_is_usable PROPERTIES LABELS "example;slow" TIMEOUT 600)
endif()
