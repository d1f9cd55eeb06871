cmake_minimum_required(VERSION 3.18)
# VTK 9.1's config (found directly or through PCL) needs language C for its MPI::MPI_C probe.
project(grabcut3d VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRABCUT3D_BUILD_TESTS "Build the unit and application tests" ON)
option(GRABCUT3D_BUILD_APPS "Build the command-line applications" ON)
# The algorithm module and its tests alone, without PCL, VTK or Boost: proves the module needs
# Eigen only (the ctest algorithm_without_pcl builds the project this way).
option(GRABCUT3D_ALGORITHM_ONLY "Build only the algorithm module and its tests (Eigen alone)" OFF)
option(GRABCUT3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GRABCUT3D_SANITIZE)
  # Every report is an error: the first one stops the program with a non-zero status.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its own aligned allocator; the system PCL is built without it,
  # so a point cloud allocated in our code and freed in PCL's (or the other way) is a bad-free.
  # Keep the system malloc, as PCL does (16-byte aligned on x86-64).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
option(GRABCUT3D_FUZZ "Build the fuzz targets with libFuzzer (needs clang)" OFF)
if(GRABCUT3D_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)  # as for GRABCUT3D_SANITIZE
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(grabcut3dDependencies)

add_subdirectory(modules)
if(GRABCUT3D_BUILD_APPS AND NOT GRABCUT3D_ALGORITHM_ONLY)
  add_subdirectory(apps)
endif()
if(GRABCUT3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(NOT GRABCUT3D_ALGORITHM_ONLY)
  include(grabcut3dPackage)
endif()
