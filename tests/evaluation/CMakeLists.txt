grabcut3d_add_test(test_evaluation
  SOURCES test_binary_scores.cpp test_click_simulation.cpp test_label_transfer.cpp
    test_segmentation_metrics.cpp
  LIBS grabcut3d::evaluation)
