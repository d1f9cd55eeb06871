grabcut3d_add_test(test_evaluation SOURCES test_binary_scores.cpp LIBS grabcut3d::evaluation)
