grabcut3d_add_test(test_core
  SOURCES
    test_box_prompt.cpp
    test_box_region.cpp
    test_click_prompt.cpp
    test_component_filter.cpp
    test_visibility.cpp
    test_data_term.cpp
    test_edge_weights.cpp
    test_grabcut3d_mesh.cpp
    test_io.cpp
    test_max_flow.cpp
    test_mesh_graph.cpp
    test_ply_reader.cpp
    test_segmentation.cpp
  LIBS grabcut3d::core grabcut3d::synthetic grabcut3d::evaluation ${VTK_LIBRARIES})
