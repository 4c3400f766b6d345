# The Python module `hisnet` (docs/PYTHON.md): a front end beside cli/, over the same layers.
# Built into build/python/ (PYTHONPATH=build/python python3 -c 'import hisnet'); installed by
# `cmake --install` into lib/python3.X/dist-packages under the prefix (Debian's layout).
if(NOT HISNET_WITH_PYTHON OR NOT TARGET hisnet_design_cli)
  return()
endif()
# A sanitized module would need libasan preloaded into python3; sanitized builds leave it out.
if(HISNET_SANITIZE OR HISNET_FUZZ)
  message(STATUS "hisnet: the Python module is not built with the sanitizers")
  return()
endif()
# What the module calls, without Python: also timed alone by binding_reference_bench.
add_library(hisnet_python_core STATIC bound_model.cpp command_runner.cpp)
target_include_directories(hisnet_python_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hisnet_python_core PUBLIC hisnet_design_cli)
hisnet_set_warnings(hisnet_python_core)
pybind11_add_module(hisnet_python MODULE NO_EXTRAS
  module.cpp
  errors.cpp
  command_options.cpp)
set_target_properties(hisnet_python PROPERTIES OUTPUT_NAME hisnet
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(hisnet_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(hisnet_python PRIVATE HISNET_VERSION="${PROJECT_VERSION}")
target_link_libraries(hisnet_python PRIVATE hisnet_python_core)
# bench/python_binding_bench.py: the same calls from C++, beside their Python timings.
add_executable(python_binding_reference_bench binding_reference_bench.cpp)
target_link_libraries(python_binding_reference_bench PRIVATE hisnet_python_core)
hisnet_set_warnings(python_binding_reference_bench)
hisnet_set_warnings(hisnet_python)
set(HISNET_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "where the module is built")
# lib/python3.X/dist-packages under the prefix: on Debian, /usr/local/lib/python3.11/
# dist-packages (the default prefix) and /usr/lib/python3.11/dist-packages are both on the
# system python3's sys.path.
set(HISNET_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "where cmake --install puts the Python module (relative to the prefix)")
install(TARGETS hisnet_python LIBRARY DESTINATION ${HISNET_PYTHON_INSTALL_DIR})
