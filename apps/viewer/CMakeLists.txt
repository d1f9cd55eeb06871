# grabcut3d_viewer: the interactive demo (the target is grabcut3d_viewer_app, since the
# library module is grabcut3d_viewer). With no SCENE it opens the bundled demo scene, found
# through the source tree path compiled in (GRABCUT3D_DEMO_SCENE). --capture shows a depth capture
# (capture_viewer.h), read and followed on a thread of its own (capture_worker.h).
find_package(VTK 9.1 REQUIRED COMPONENTS
  InteractionStyle RenderingCore RenderingFreeType RenderingOpenGL2)
add_executable(grabcut3d_viewer_app
  viewer.cpp box_style.cpp cut_worker.cpp event_log.cpp capture_viewer.cpp capture_worker.cpp
  text_overlay.cpp)
set_target_properties(grabcut3d_viewer_app PROPERTIES OUTPUT_NAME grabcut3d_viewer)
target_link_libraries(grabcut3d_viewer_app PRIVATE
  grabcut3d::core grabcut3d::viewer grabcut3d_app_common grabcut3d_app_capture
  VTK::InteractionStyle VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
target_compile_definitions(grabcut3d_viewer_app PRIVATE
  GRABCUT3D_DEMO_SCENE="${PROJECT_SOURCE_DIR}/datasets/demo/scene.ply")
target_compile_options(grabcut3d_viewer_app PRIVATE -Wall -Wextra)
vtk_module_autoinit(TARGETS grabcut3d_viewer_app MODULES
  VTK::InteractionStyle VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
install(TARGETS grabcut3d_viewer_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
