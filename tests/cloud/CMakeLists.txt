grabcut3d_add_test(test_cloud
  SOURCES
    test_cloud_graph.cpp
    test_frame_pairing.cpp
    test_grabcut3d_cloud.cpp
    test_object_follower.cpp
    test_oni_recording.cpp
    test_organized_frame.cpp
    test_organized_frames.cpp
  LIBS grabcut3d::cloud grabcut3d::mesh grabcut3d::synthetic grabcut3d::evaluation pcl_io pcl_filters)
