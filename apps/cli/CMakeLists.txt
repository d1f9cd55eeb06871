add_executable(grabcut3d
  main.cpp
  capture_command.cpp
  generate_command.cpp
  render_command.cpp
  segment_command.cpp)
target_link_libraries(grabcut3d PRIVATE
  grabcut3d::core grabcut3d::cloud grabcut3d::synthetic grabcut3d::evaluation grabcut3d::viewer
  VTK::RenderingCore VTK::RenderingOpenGL2
  grabcut3d_app_common grabcut3d_app_capture nlohmann_json::nlohmann_json)
target_compile_options(grabcut3d PRIVATE -Wall -Wextra)
# `render` creates render windows: VTK's object factories pick the OpenGL implementation.
vtk_module_autoinit(TARGETS grabcut3d MODULES VTK::RenderingCore VTK::RenderingOpenGL2)
install(TARGETS grabcut3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
