# Point clouds and organized depth frames: the neighbour graph of a cloud (kNN or radius: FLANN's
# index as PCL's KdTree builds it, queried in batches; PCL's normal estimation) for the solver, GrabCut3DCloud, the PCL-style class, and
# the meshing and camera of organized frames.
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree features surface)
grabcut3d_add_module(cloud
  SOURCES
    src/cloud_graph.cpp
    src/cloud_io.cpp
    src/frame_camera.cpp
    src/frame_pairing.cpp
    src/grabcut3d_cloud.cpp
    src/oni_recording.cpp
    src/organized_mesh.cpp
    src/object_follower.cpp
    src/organized_frame.cpp
  PUBLIC_DEPENDS
    grabcut3d::algorithm pcl_common pcl_search pcl_kdtree pcl_features pcl_surface
  PRIVATE_DEPENDS
    grabcut3d::io pcl_io FLANN::FLANN)
