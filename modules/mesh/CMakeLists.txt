# Meshes of PCL and VTK: read in place (MeshView), converted, coloured, the box region found on
# them, clicks picked on them, and the PCL-style class GrabCut3DMesh.
grabcut3d_add_module(mesh
  SOURCES
    src/box_region.cpp
    src/grabcut3d_mesh.cpp
    src/mesh_colours.cpp
    src/mesh_conversion.cpp
    src/mesh_view.cpp
    src/picking.cpp
  PUBLIC_DEPENDS
    grabcut3d::algorithm pcl_common ${VTK_LIBRARIES}
  PRIVATE_DEPENDS
    pcl_io)
