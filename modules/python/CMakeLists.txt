# The Python module `grabcut3d` (pybind11): the compiled part _grabcut3d and the package around
# it, laid out in the build tree as python/grabcut3d/ (PYTHONPATH=build/python) and installed
# into the Python site directory of the install prefix.
#
# On by default where pybind11 and Python's headers are found; skipped, with a message saying
# why, where they are not, or in fuzz builds. In the sanitizer build it is built with ASan and
# UBSan, and its tests run the interpreter with their runtimes preloaded (tests/python), as ASan's
# must be the first library a process loads and the interpreter is not built with it.
if(GRABCUT3D_FUZZ)
  message(STATUS "grabcut3d: the Python module is skipped in fuzz builds")
  return()
endif()
# Debian's python3, where python3-numpy, -pytest and -open3d put their modules (an interpreter
# found first on PATH, pyenv's say, has none of them).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)  # pybind11 uses the Python3 found above
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(python_found OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(python_found ON)
endif()
option(GRABCUT3D_BUILD_PYTHON "Build the Python module (needs pybind11-dev and python3-dev)"
       ${python_found})
if(NOT GRABCUT3D_BUILD_PYTHON)
  message(STATUS "grabcut3d: the Python module is off (GRABCUT3D_BUILD_PYTHON=OFF)")
  return()
endif()
if(NOT python_found)
  message(WARNING "grabcut3d: the Python module is skipped: "
                  "Python3 development files found: ${Python3_FOUND}, pybind11 found: "
                  "${pybind11_FOUND} (Debian: python3-dev pybind11-dev)")
  return()
endif()
message(STATUS "grabcut3d: the Python module is built for ${Python3_EXECUTABLE} "
               "(Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

set(package_dir ${PROJECT_BINARY_DIR}/python/grabcut3d)
# NO_EXTRAS: without link-time optimisation, whose serial link step takes minutes here.
pybind11_add_module(grabcut3d_python NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/parameters.cpp
  src/prompts.cpp
  src/mesh_bindings.cpp
  src/cloud_bindings.cpp)
# The tests run the interpreter the module was built for (tests/python).
set_target_properties(grabcut3d_python PROPERTIES
  OUTPUT_NAME _grabcut3d
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  GRABCUT3D_PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
target_link_libraries(grabcut3d_python PRIVATE
  grabcut3d::algorithm grabcut3d::mesh grabcut3d::io grabcut3d::cloud grabcut3d::evaluation)
target_compile_options(grabcut3d_python PRIVATE -Wall -Wextra)

# The pure-Python part, copied beside the compiled one whenever it changes.
set(package_files __init__.py __init__.pyi py.typed)
foreach(file ${package_files})
  configure_file(grabcut3d/${file} ${package_dir}/${file} COPYONLY)
endforeach()
# The interpreter it is built for, which the package's import error names where another one,
# without numpy, imports it (the compiled part cannot load without numpy).
file(CONFIGURE OUTPUT ${package_dir}/_build.py
  CONTENT "# Written by modules/python/CMakeLists.txt.\nBUILT_FOR = \"@Python3_EXECUTABLE@\"\n"
  @ONLY)

# The site directory of the install prefix, as this Python names it: Debian's scheme for its
# own packages (lib/python3/dist-packages, where /usr/bin/python3 looks under /usr), else the
# upstream one (lib/python3.X/site-packages). cmake --install build --prefix PREFIX, then
# PYTHONPATH=PREFIX/<that> for another prefix.
if(NOT DEFINED GRABCUT3D_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c [=[
import sysconfig
scheme = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else 'posix_prefix'
print(sysconfig.get_path('purelib', scheme, vars={'base': '', 'platbase': ''}).lstrip('/'))
]=]
    OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(GRABCUT3D_PYTHON_INSTALL_DIR ${site_dir} CACHE STRING
      "Where the Python package goes, relative to the install prefix")
endif()
install(TARGETS grabcut3d_python LIBRARY DESTINATION ${GRABCUT3D_PYTHON_INSTALL_DIR}/grabcut3d)
list(TRANSFORM package_files PREPEND grabcut3d/)
install(FILES ${package_files} ${package_dir}/_build.py
        DESTINATION ${GRABCUT3D_PYTHON_INSTALL_DIR}/grabcut3d)
