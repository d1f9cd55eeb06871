grabcut3d_add_module(evaluation
  SOURCES src/binary_scores.cpp
  PUBLIC_DEPENDS grabcut3d::core)
