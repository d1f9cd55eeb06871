grabcut3d_add_test(test_synthetic SOURCES test_synthetic_scene.cpp LIBS grabcut3d::synthetic)
