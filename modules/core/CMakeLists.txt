# The algorithm (graph, prompts, weights, data term, max-flow, refinement) needs only Eigen;
# PCL and VTK enter through the mesh conversion, the readers and the PCL-style class.
grabcut3d_add_module(core
  SOURCES
    src/box_edge_prior.cpp
    src/box_prompt.cpp
    src/click_prompt.cpp
    src/box_region.cpp
    src/colour_model.cpp
    src/colour_term.cpp
    src/component_filter.cpp
    src/data_term.cpp
    src/edge_weights.cpp
    src/grabcut3d_mesh.cpp
    src/large_page_allocator.cpp
    src/max_flow.cpp
    src/memory_budget.cpp
    src/mesh_colours.cpp
    src/mesh_conversion.cpp
    src/mesh_graph.cpp
    src/mesh_io.cpp
    src/mesh_view.cpp
    src/normal_filter.cpp
    src/parameters.cpp
    src/ply_reader.cpp
    src/prompt_io.cpp
    src/segmentation.cpp
    src/surface_graph.cpp
    src/visibility.cpp
  PUBLIC_DEPENDS
    Eigen3::Eigen pcl_common ${VTK_LIBRARIES}
  PRIVATE_DEPENDS
    pcl_io nlohmann_json::nlohmann_json)
