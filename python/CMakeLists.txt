# The Python module `hisnet` (docs/PYTHON.md): a front end beside cli/, over the same layers.
# Built into build/python/ (PYTHONPATH=build/python python3 -c 'import hisnet'); installed by
# `cmake --install` into lib/python3/dist-packages under the prefix (Debian's layout).
if(NOT HISNET_WITH_PYTHON OR NOT TARGET hisnet_design_cli)
  return()
endif()
# A sanitized module would need libasan preloaded into python3; sanitized builds leave it out.
if(HISNET_SANITIZE OR HISNET_FUZZ)
  message(STATUS "hisnet: the Python module is not built with the sanitizers")
  return()
endif()
pybind11_add_module(hisnet_python MODULE NO_EXTRAS
  module.cpp
  errors.cpp
  command_options.cpp
  command_runner.cpp
  bound_model.cpp)
set_target_properties(hisnet_python PROPERTIES OUTPUT_NAME hisnet
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_include_directories(hisnet_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(hisnet_python PRIVATE HISNET_VERSION="${PROJECT_VERSION}")
target_link_libraries(hisnet_python PRIVATE hisnet_design_cli)
hisnet_set_warnings(hisnet_python)
set(HISNET_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "where the module is built")
include(GNUInstallDirs)
install(TARGETS hisnet_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
