# The algorithm of 3D GrabCut and the ideas beyond the paper, on a face graph: Eigen alone (no
# PCL, no VTK), so that it builds and its tests run where neither is installed
# (GRABCUT3D_ALGORITHM_ONLY) and bindings can use it without them.
grabcut3d_add_module(algorithm
  SOURCES
    # graph: the face-adjacency graph, flat meshes and the face-graph builder, geodesics
    src/surface_graph.cpp
    src/mesh_graph.cpp
    src/grid_face_graph.cpp
    src/geodesic.cpp
    # energy: parameters, the normal filter, edge weights, data term, colour
    src/parameters.cpp
    src/parameter_fields.cpp
    src/normal_filter.cpp
    src/edge_weights.cpp
    src/data_term.cpp
    src/colour_model.cpp
    src/colour_term.cpp
    # solver: max-flow on flat arrays, the s-t network of the cut
    src/large_page_allocator.cpp
    src/max_flow.cpp
    src/max_flow_checks.cpp
    src/ibfs_max_flow.cpp
    src/hpf_max_flow.cpp
    src/flow_network.cpp
    # refinement: the rules applied after each cut
    src/box_edge_prior.cpp
    src/component_filter.cpp
    src/occlusion_join.cpp
    src/refinement_guard.cpp
    src/visibility.cpp
    # prompts: boxes, frusta, clicks
    src/box_prompt.cpp
    src/click_prompt.cpp
    # the solver class
    src/segmentation.cpp
  PUBLIC_DEPENDS
    Eigen3::Eigen
    Threads::Threads)
