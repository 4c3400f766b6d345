# GNU Octave reads hisnet's MAT-files (issue 18): examples/octave/reproduce_response.m rebuilds
# `hisnet simulate --mat` responses by an independent method. Needs octave (installed for
# `make test` by scripts/install-deps.sh --test) and a build with MAT-files; skipped otherwise,
# with a configure message.
if(NOT TARGET hisnet)
  return()
endif()
if(NOT HISNET_WITH_MATIO)
  message(STATUS "HISNET_WITH_MATIO is off: the MAT-file round trip through Octave is not tested")
  return()
endif()
find_program(HISNET_OCTAVE octave)
if(NOT HISNET_OCTAVE)
  message(STATUS "octave not found: the MAT-file round trip through Octave is not tested "
                 "(apt-get install octave, or make test, which installs it)")
  return()
endif()
add_test(NAME Octave.RebuildsTheBumpAndFishhookResponsesOfSimulateMat
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_response_test.sh $<TARGET_FILE:hisnet>
          ${PROJECT_SOURCE_DIR} ${HISNET_OCTAVE})
set_tests_properties(Octave.RebuildsTheBumpAndFishhookResponsesOfSimulateMat PROPERTIES
  LABELS cli TIMEOUT 300)
if(HISNET_SANITIZER_ENV)
  set_tests_properties(Octave.RebuildsTheBumpAndFishhookResponsesOfSimulateMat PROPERTIES
    ENVIRONMENT "${HISNET_SANITIZER_ENV}")
endif()

add_test(NAME Octave.LsimOfTheControlPackageReproducesTheBumpAndFishhookPeaks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lsim_response_test.sh $<TARGET_FILE:hisnet>
          ${PROJECT_SOURCE_DIR} ${HISNET_OCTAVE})
set_tests_properties(Octave.LsimOfTheControlPackageReproducesTheBumpAndFishhookPeaks PROPERTIES
  LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)
if(HISNET_SANITIZER_ENV)
  set_tests_properties(Octave.LsimOfTheControlPackageReproducesTheBumpAndFishhookPeaks PROPERTIES
    ENVIRONMENT "${HISNET_SANITIZER_ENV}")
endif()
