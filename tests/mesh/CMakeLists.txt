grabcut3d_add_test(test_mesh
  SOURCES
    test_box_region.cpp
    test_grabcut3d_mesh.cpp
    test_mesh_colours.cpp
    test_mesh_conversion.cpp
    test_picking.cpp
  LIBS grabcut3d::core grabcut3d::synthetic grabcut3d::evaluation ${VTK_LIBRARIES})
