# grabcut3d_bench (issue 5): ours against a paper-faithful baseline built from VTK and Boost, and
# our max-flow against Boost's and PCL's Boykov-Kolmogorov (subcommands scale, plot, ply-load,
# oni-playback). Not part of ctest; `cmake --build BUILD --target bench` runs `scale` with its
# default arguments (under xvfb-run when it is installed: the plot is drawn by VTK's charts,
# which need a display).
add_executable(grabcut3d_bench
  bench.cpp
  baseline.cpp
  clouds.cpp
  flow_compare.cpp
  frames.cpp
  measure.cpp
  normal_filter_bench.cpp
  oni_playback.cpp
  ply_load.cpp
  report.cpp
  scale.cpp
  # frames: the eval's LCCP peer (and the box crop it needs), timed as grabcut3d_eval runs it
  ${PROJECT_SOURCE_DIR}/apps/eval/method_pcl_lccp.cpp
  ${PROJECT_SOURCE_DIR}/apps/eval/method_grabcut3d.cpp)
find_package(PCL 1.13 REQUIRED COMPONENTS common io segmentation)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel ChartsCore ViewsContext2D RenderingContextOpenGL2
  RenderingOpenGL2 RenderingFreeType InteractionStyle)
target_link_libraries(grabcut3d_bench PRIVATE
  grabcut3d::core grabcut3d::cloud grabcut3d::synthetic grabcut3d::evaluation ${PCL_LIBRARIES}
  VTK::CommonCore VTK::CommonDataModel VTK::ChartsCore VTK::ViewsContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle grabcut3d_app_common nlohmann_json::nlohmann_json)
target_include_directories(grabcut3d_bench PRIVATE ${PCL_INCLUDE_DIRS}
  ${PROJECT_SOURCE_DIR}/apps/eval)
target_compile_options(grabcut3d_bench PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS grabcut3d_bench MODULES
  VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)

find_program(GRABCUT3D_XVFB_RUN xvfb-run)
if(GRABCUT3D_XVFB_RUN)
  set(bench_command ${GRABCUT3D_XVFB_RUN} -a $<TARGET_FILE:grabcut3d_bench>)
else()
  set(bench_command $<TARGET_FILE:grabcut3d_bench>)
endif()
add_custom_target(bench
  COMMAND ${bench_command} scale --out ${CMAKE_BINARY_DIR}/bench_out
  DEPENDS grabcut3d_bench
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  USES_TERMINAL
  COMMENT "grabcut3d_bench: every size, tight and loose boxes (takes several minutes)")
# Boost.Graph's own iterators trip GCC 12's -Wmaybe-uninitialized (false positives in its headers).
set_source_files_properties(baseline.cpp flow_compare.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-maybe-uninitialized)
