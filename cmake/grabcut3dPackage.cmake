# Installs the libraries and headers and exports them as the grabcut3d CMake package:
# find_package(grabcut3d) then gives the imported targets grabcut3d::core and friends.
include(CMakePackageConfigHelpers)
set(GRABCUT3D_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/grabcut3d")
install(EXPORT grabcut3dTargets NAMESPACE grabcut3d:: DESTINATION "${GRABCUT3D_CMAKE_DIR}")
configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/grabcut3dConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/grabcut3dConfig.cmake"
  INSTALL_DESTINATION "${GRABCUT3D_CMAKE_DIR}")
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/grabcut3dConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/grabcut3dConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/grabcut3dConfigVersion.cmake"
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/grabcut3dDependencies.cmake"
  DESTINATION "${GRABCUT3D_CMAKE_DIR}")
