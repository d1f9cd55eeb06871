add_executable(grabcut3d_eval
  click_protocol.cpp
  main.cpp
  method_grabcut3d.cpp
  method_pcl_grabcut.cpp
  method_pcl_lccp.cpp
  method_pcl_mincut.cpp
  plot.cpp
  report.cpp
  suite_common.cpp
  suite_osd.cpp
  suite_psb.cpp
  suite_synthetic.cpp)
# The peers come from PCL's segmentation and surface modules; the pictures from the tools' own
# drawing (common/rgb_image.h).
find_package(PCL 1.13 REQUIRED COMPONENTS common io search segmentation surface)
target_link_libraries(grabcut3d_eval PRIVATE
  grabcut3d::core grabcut3d::cloud grabcut3d::evaluation ${PCL_LIBRARIES}
  grabcut3d_app_common nlohmann_json::nlohmann_json)
target_include_directories(grabcut3d_eval PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_options(grabcut3d_eval PRIVATE -Wall -Wextra)
