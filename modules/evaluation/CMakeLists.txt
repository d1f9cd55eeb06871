grabcut3d_add_module(evaluation
  SOURCES
    src/binary_scores.cpp
    src/click_simulation.cpp
    src/consistency_error.cpp
    src/contingency_table.cpp
    src/cut_discrepancy.cpp
    src/hamming_distance.cpp
    src/label_transfer.cpp
    src/prompt_protocol.cpp
    src/rand_index.cpp
    src/segmentation_comparison.cpp
  PUBLIC_DEPENDS grabcut3d::algorithm grabcut3d::mesh)
