// Meshes of VTK and PCL: the face graph of their arrays agrees with VTK's own edge neighbours,
// and a PCL mesh round trip keeps the graph.

#include <gtest/gtest.h>

#include <random>
#include <set>

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include "grabcut3d/algorithm/error.h"
#include "grabcut3d/algorithm/mesh_graph.h"
#include "grabcut3d/mesh/mesh_conversion.h"
#include "test_meshes.h"
namespace grabcut3d {
namespace {

TEST(MeshGraph, AgreesWithVtkEdgeNeighbours) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(23);
  sphere->SetPhiResolution(17);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> polydata = sphere->GetOutput();
  const MeshArrays arrays = meshArraysFromPolyData(polydata);
  MeshTopologyReport report;
  const SurfaceGraph graph = buildFaceGraph(arrays, &report);
  checkSurfaceGraph(graph);
  polydata->BuildLinks();
  vtkNew<vtkIdList> cell_points, edge_neighbours;
  for (vtkIdType cell = 0; cell < polydata->GetNumberOfCells(); ++cell) {
    polydata->GetCellPoints(cell, cell_points);
    std::set<std::int32_t> expected;
    const vtkIdType size = cell_points->GetNumberOfIds();
    for (vtkIdType k = 0; k < size; ++k) {
      polydata->GetCellEdgeNeighbors(cell, cell_points->GetId(k),
                                     cell_points->GetId((k + 1) % size), edge_neighbours);
      for (vtkIdType n = 0; n < edge_neighbours->GetNumberOfIds(); ++n)
        expected.insert(static_cast<std::int32_t>(edge_neighbours->GetId(n)));
    }
    EXPECT_EQ(testing::neighbourSet(graph, static_cast<std::int32_t>(cell)), expected)
        << "cell " << cell;
  }
  EXPECT_EQ(report.boundary_edges, 0);
  EXPECT_EQ(report.components, 1);
}

TEST(MeshGraph, PclMeshRoundTripKeepsTheGraph) {
  const MeshArrays arrays = testing::tetrahedron();
  const pcl::PolygonMesh mesh = polygonMeshFromArrays(arrays);
  const MeshArrays back = meshArraysFromPolygonMesh(mesh);
  EXPECT_EQ(back.face_vertices, arrays.face_vertices);
  EXPECT_EQ(back.face_offsets, arrays.face_offsets);
  ASSERT_EQ(back.points.size(), arrays.points.size());
  for (std::size_t i = 0; i < arrays.points.size(); ++i)
    EXPECT_EQ(back.points[i], arrays.points[i]);
  const MeshArrays via_vtk = meshArraysFromPolyData(polyDataFromPolygonMesh(mesh));
  EXPECT_EQ(via_vtk.face_vertices, arrays.face_vertices);
}
}  // namespace
}  // namespace grabcut3d
