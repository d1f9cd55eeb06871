find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
# What the programs share: the command-line step and the dispatch of subcommands
# (common/command_line.h), the flags of the parameters (common/parameter_options.h), the
# progress of long steps on stderr (common/progress.h), and
# pictures drawn pixel by pixel with their PNG writer (common/rgb_image.h: the frame overlays
# and the eval's plot).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonDataModel IOImage)
add_library(grabcut3d_app_common STATIC
  common/command_line.cpp common/parameter_options.cpp common/progress.cpp common/rgb_image.cpp)
target_include_directories(grabcut3d_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
find_package(Threads REQUIRED)
target_link_libraries(grabcut3d_app_common
  PUBLIC grabcut3d::algorithm grabcut3d::io Boost::program_options Threads::Threads
  PRIVATE VTK::CommonDataModel VTK::IOImage)
target_compile_options(grabcut3d_app_common PRIVATE -Wall -Wextra)
# What grabcut3d capture and grabcut3d_viewer --capture share (common/capture_frame.h): the box
# flag, the source of CAPTURE, a frame's overlay picture, and the files a followed frame is
# saved as.
add_library(grabcut3d_app_capture STATIC common/capture_frame.cpp)
target_link_libraries(grabcut3d_app_capture
  PUBLIC grabcut3d_app_common grabcut3d::cloud nlohmann_json::nlohmann_json
  PRIVATE grabcut3d::io grabcut3d::viewer)
target_compile_options(grabcut3d_app_capture PRIVATE -Wall -Wextra)
add_subdirectory(cli)
add_subdirectory(sweep)
add_subdirectory(eval)
add_subdirectory(viewer)
add_subdirectory(bench)
