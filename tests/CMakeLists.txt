find_package(GTest REQUIRED)

# grabcut3d_add_test(NAME SOURCES ... LIBS ...): one GoogleTest executable, its cases
# registered with ctest one by one.
include(GoogleTest)
function(grabcut3d_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    GRABCUT3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRABCUT3D_SHARED_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(core)
add_subdirectory(synthetic)
add_subdirectory(evaluation)
add_subdirectory(cloud)
add_subdirectory(apps)
add_subdirectory(viewer)
add_subdirectory(robustness)
add_subdirectory(fuzz)
