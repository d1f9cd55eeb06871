#pragma once

#include <cstdint>
#include <vector>

#include <pcl/PolygonMesh.h>
#include <vtkSmartPointer.h>

#include "grabcut3d/algorithm/mesh_graph.h"

class vtkPolyData;

namespace grabcut3d {

/// The vertices (x, y, z fields of the mesh's cloud) and polygons of a PCL mesh as flat
/// arrays. Throws Error when the cloud has no float x, y, z fields.
MeshArrays meshArraysFromPolygonMesh(const pcl::PolygonMesh& mesh);

/// The points and polygons (the Polys cell array; vertices, lines and strips are not faces
/// and are left out) of VTK polydata as flat arrays.
MeshArrays meshArraysFromPolyData(vtkPolyData* polydata);

/// A PCL mesh with the given points and polygons (fields x, y, z).
pcl::PolygonMesh polygonMeshFromArrays(const MeshArrays& arrays);

/// VTK polydata of a PCL mesh (PCL's own conversion, colours included).
vtkSmartPointer<vtkPolyData> polyDataFromPolygonMesh(const pcl::PolygonMesh& mesh);

/// VTK polydata with the given points (float) and polygons (the Polys cell array), in order:
/// meshArraysFromPolyData gives the arrays back.
vtkSmartPointer<vtkPolyData> polyDataFromArrays(const MeshArrays& arrays);

/// The faces with keep[f] != 0 and only the vertices they use, every vertex field (colours,
/// normals) carried over. `keep` has one entry per polygon.
pcl::PolygonMesh extractFaces(const pcl::PolygonMesh& mesh, const std::vector<std::uint8_t>& keep);

}  // namespace grabcut3d
