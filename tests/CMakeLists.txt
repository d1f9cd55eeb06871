find_package(GTest REQUIRED)

# Every test carries one ctest label, which decides where it runs (`ctest -L unit`):
#   unit    a library's own tests, in-process (GoogleTest cases, one ctest test each)
#   apps    the command-line programs run as a user runs them, the package, the corpus, fuzz smoke
#   viewer  the viewer and rendering, under xvfb-run (left out of the sanitized run: Mesa's
#           software OpenGL is not built with ASan)
#   slow    whole-project builds (the package consumer, the algorithm without PCL)
#   python  the Python module's pytest files (in the sanitized run, the interpreter gets the
#           sanitizers' runtimes preloaded: tests/python)
# scripts/test-sanitized.sh runs the labels unit, apps and python.

# grabcut3d_add_test(NAME SOURCES ... LIBS ... [LABEL l]): one GoogleTest executable, its cases
# registered with ctest one by one under label l (default unit).
include(GoogleTest)
function(grabcut3d_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    GRABCUT3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRABCUT3D_SHARED_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${ARG_LABEL})
endfunction()

add_subdirectory(algorithm)
if(GRABCUT3D_ALGORITHM_ONLY)
  return()
endif()
add_subdirectory(io)
add_subdirectory(mesh)
add_subdirectory(synthetic)
add_subdirectory(evaluation)
add_subdirectory(cloud)
add_subdirectory(apps)
add_subdirectory(viewer)
add_subdirectory(robustness)
add_subdirectory(fuzz)
add_subdirectory(python)
