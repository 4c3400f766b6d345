# Installs the GiNaC-free runtime (network/, runtime/, runtime/models, runtime/jit, generated/,
# and support/, which runtime/jit links)
# so that a user's project can `find_package(hisnet)` and link hisnet::hisnet_models_runtime.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HISNET_INSTALL_TARGETS hisnet_network hisnet_runtime hisnet_generated hisnet_models_runtime hisnet_jit
  hisnet_support)
install(TARGETS ${HISNET_INSTALL_TARGETS} EXPORT hisnetTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir network runtime generated support)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir}
    FILES_MATCHING PATTERN "*.h")
endforeach()
# The root of the one error hierarchy (header-only; the runtime's errors derive from it).
install(FILES ${PROJECT_SOURCE_DIR}/network/errors.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/network)
install(EXPORT hisnetTargets NAMESPACE hisnet:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hisnet)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hisnetConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hisnetConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hisnet)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hisnetConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hisnetConfig.cmake ${PROJECT_BINARY_DIR}/hisnetConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hisnet)
install(TARGETS hisnet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
