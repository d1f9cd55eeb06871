grabcut3d_add_module(synthetic
  SOURCES src/synthetic_frame.cpp src/synthetic_scene.cpp
  PUBLIC_DEPENDS grabcut3d::algorithm pcl_common
  PRIVATE_DEPENDS VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore)
