# The viewer module's camera conversion (no display needed), and the viewer and the render
# command run as a user runs them, under xvfb-run (VTK 9.1 of Debian renders through GLX only).
grabcut3d_add_test(test_viewer
  SOURCES test_vtk_camera.cpp
  LIBS grabcut3d::viewer VTK::RenderingCore)
vtk_module_autoinit(TARGETS test_viewer MODULES VTK::RenderingCore VTK::RenderingOpenGL2)
