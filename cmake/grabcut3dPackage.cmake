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

# The pkg-config file beside it (cmake/grabcut3d.pc.in says what it holds): the prefix from the
# file's own place, VTK's include directories, and VTK's library files, which only the generator
# knows.
file(RELATIVE_PATH GRABCUT3D_PC_PREFIX_FROM_PCDIR
  "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
string(REGEX REPLACE "/$" "" GRABCUT3D_PC_PREFIX_FROM_PCDIR "${GRABCUT3D_PC_PREFIX_FROM_PCDIR}")
# VTK's libraries: the ones found and, through their interface links, the ones their headers
# call (vtkContourFilter's inline calls need CommonMisc), each once.
set(vtk_libraries "")
set(pending ${VTK_LIBRARIES})
while(pending)
  list(POP_FRONT pending library)
  if(library IN_LIST vtk_libraries OR NOT TARGET ${library})
    continue()
  endif()
  list(APPEND vtk_libraries ${library})
  get_target_property(links ${library} INTERFACE_LINK_LIBRARIES)
  if(links)
    string(REGEX MATCHALL "VTK::[A-Za-z0-9_]+" linked "${links}")
    list(APPEND pending ${linked})
  endif()
endwhile()
set(vtk_include_dirs "")
set(GRABCUT3D_PC_VTK_LIBS "")
foreach(library ${vtk_libraries})
  get_target_property(dirs ${library} INTERFACE_INCLUDE_DIRECTORIES)
  foreach(dir ${dirs})
    string(REGEX REPLACE "/$" "" dir "${dir}")
    if(dir AND NOT dir STREQUAL "/usr/include")  # the compiler's own
      list(APPEND vtk_include_dirs "${dir}")
    endif()
  endforeach()
  get_target_property(type ${library} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    string(APPEND GRABCUT3D_PC_VTK_LIBS " $<TARGET_LINKER_FILE:${library}>")
  endif()
endforeach()
list(REMOVE_DUPLICATES vtk_include_dirs)
list(TRANSFORM vtk_include_dirs PREPEND "-I")
string(JOIN " " GRABCUT3D_PC_VTK_CFLAGS ${vtk_include_dirs})
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/cmake/grabcut3d.pc.in"
  "${CMAKE_CURRENT_BINARY_DIR}/grabcut3d.pc.genex" @ONLY)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/grabcut3d.pc"
  INPUT "${CMAKE_CURRENT_BINARY_DIR}/grabcut3d.pc.genex")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/grabcut3d.pc"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
