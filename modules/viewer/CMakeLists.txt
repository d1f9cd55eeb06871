# Rendering support shared by the viewer and `grabcut3d render`: the vtkCamera <-> pinhole
# conversion and the scene view (colouring by labels, box frusta, PNG output). Only this module
# and its users link VTK's rendering modules.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonTransforms FiltersCore IOImage RenderingCore RenderingOpenGL2)
# Xlib checks for a display before VTK aborts without one. Linked by path, not as X11::X11, so the
# installed package needs no find_package(X11).
find_package(X11 REQUIRED)
grabcut3d_add_module(viewer
  SOURCES
    src/scene_view.cpp
    src/vtk_camera.cpp
  PUBLIC_DEPENDS
    grabcut3d::algorithm VTK::RenderingCore
  PRIVATE_DEPENDS
    grabcut3d::io VTK::CommonTransforms VTK::FiltersCore VTK::IOImage VTK::RenderingOpenGL2
    ${X11_X11_LIB})
target_include_directories(grabcut3d_viewer PRIVATE ${X11_X11_INCLUDE_PATH})
vtk_module_autoinit(TARGETS grabcut3d_viewer MODULES VTK::RenderingCore VTK::RenderingOpenGL2)
