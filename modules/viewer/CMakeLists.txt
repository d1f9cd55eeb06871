# Rendering support shared by the viewer and `grabcut3d render`: the vtkCamera <-> pinhole
# conversion and the scene view (colouring by labels, box frusta, PNG output). Only this module
# and its users link VTK's rendering modules.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonTransforms FiltersCore IOImage RenderingCore RenderingOpenGL2)
find_package(X11 REQUIRED)  # to check for a display before VTK aborts without one
grabcut3d_add_module(viewer
  SOURCES
    src/scene_view.cpp
    src/vtk_camera.cpp
  PUBLIC_DEPENDS
    grabcut3d::core VTK::RenderingCore
  PRIVATE_DEPENDS
    VTK::CommonTransforms VTK::FiltersCore VTK::IOImage VTK::RenderingOpenGL2 X11::X11)
vtk_module_autoinit(TARGETS grabcut3d_viewer MODULES VTK::RenderingCore VTK::RenderingOpenGL2)
