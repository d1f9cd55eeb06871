grabcut3d_add_test(test_io
  SOURCES
    test_io.cpp
    test_memory_budget.cpp
    test_ply_reader.cpp
    test_prompt_clicks.cpp
  LIBS grabcut3d::core grabcut3d::synthetic ${VTK_LIBRARIES})
