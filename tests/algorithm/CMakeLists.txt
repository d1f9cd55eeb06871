# The algorithm's tests link the algorithm alone (and Boost's max-flow, header-only, to check
# ours against): no PCL, no VTK.
find_package(Boost 1.74 QUIET)
grabcut3d_add_test(test_algorithm
  SOURCES
    test_box_edge_prior.cpp
    test_box_prompt.cpp
    test_cancellation.cpp
    test_click_prompt.cpp
    test_colour_model.cpp
    test_colour_term.cpp
    test_component_filter.cpp
    test_data_term.cpp
    test_edge_weights.cpp
    test_flow_network.cpp
    test_grid_face_graph.cpp
    test_large_page_allocator.cpp
    test_max_flow.cpp
    test_max_flow_solvers.cpp
    test_mesh_graph.cpp
    test_normal_filter.cpp
    test_occlusion_join.cpp
    test_parameter_fields.cpp
    test_refinement_guard.cpp
    test_segmentation.cpp
    test_stage_timer.cpp
    test_visibility.cpp
  LIBS grabcut3d::algorithm Boost::headers)

# Every public header of the module compiles on its own with Eigen's include path and the
# module's, and nothing else (no PCL, no VTK): one translation unit per header.
file(GLOB_RECURSE algorithm_headers RELATIVE ${PROJECT_SOURCE_DIR}/modules/algorithm/include
  ${PROJECT_SOURCE_DIR}/modules/algorithm/include/grabcut3d/algorithm/*.h)
set(header_sources)
foreach(header ${algorithm_headers})
  string(MAKE_C_IDENTIFIER ${header} stem)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${stem}.cpp)
  file(WRITE ${source}.in "#include \"${header}\"\n#include \"${header}\"\n")
  configure_file(${source}.in ${source} COPYONLY)
  list(APPEND header_sources ${source})
endforeach()
add_library(algorithm_headers OBJECT ${header_sources})
target_include_directories(algorithm_headers PRIVATE
  ${PROJECT_SOURCE_DIR}/modules/algorithm/include)
target_link_libraries(algorithm_headers PRIVATE Eigen3::Eigen)
target_compile_options(algorithm_headers PRIVATE -Wall -Wextra)

# The whole project configured with only the algorithm (PCL and VTK made unfindable), its tests
# built and run.
if(NOT GRABCUT3D_ALGORITHM_ONLY)
  add_test(NAME algorithm_without_pcl
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_without_pcl.sh ${PROJECT_SOURCE_DIR}
      ${PROJECT_BINARY_DIR}/algorithm_only)
  set_tests_properties(algorithm_without_pcl PROPERTIES TIMEOUT 1200 LABELS slow)
endif()
