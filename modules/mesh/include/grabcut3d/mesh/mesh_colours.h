#pragma once

#include <cstdint>
#include <vector>

#include <pcl/PCLPointCloud2.h>
#include <Eigen/Core>

#include "grabcut3d/mesh/mesh_view.h"

class vtkPolyData;

namespace grabcut3d {

/// Per-vertex colours of a PCL mesh's vertex cloud, RGB in [0, 1]: its packed `rgb` or `rgba`
/// field (PCL's layout: blue, green, red, alpha bytes; float or uint32, as pcl::io and
/// pcl::toPCLPointCloud2 write it). Empty when the cloud has no such field. Throws
/// grabcut3d::Error when the field lies outside the points or its data is short.
std::vector<Eigen::Vector3f> vertexColours(const pcl::PCLPointCloud2& cloud);

/// Per-vertex colours of VTK polydata: its point scalars when they are an unsigned char array
/// of 3 or 4 components (RGB or RGBA, as VTK's PLY reader and colour mappers give them). Empty
/// otherwise.
std::vector<Eigen::Vector3f> vertexColours(vtkPolyData* polydata);

/// Per-face colours: face f's is the mean of its corners' vertex colours. For `faces` (face
/// indices of the view) in their order, or every face when it is empty. Empty when
/// `vertex_colours` is. Throws grabcut3d::Error when the colours are not one per vertex or a
/// face names a vertex outside the mesh.
std::vector<Eigen::Vector3f> faceColours(const MeshView& view,
                                         const std::vector<Eigen::Vector3f>& vertex_colours,
                                         const std::vector<std::int32_t>& faces = {});

}  // namespace grabcut3d
