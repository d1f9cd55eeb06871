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

TEST(MeshConversion, PolyDataFromArraysRoundTrip) {
  // Triangles and a quad, and a vertex no face uses: points and polygons come back as given.
  MeshArrays arrays = testing::tetrahedron();
  arrays.points.emplace_back(2.0f, 0.5f, -1.25f);
  arrays.points.emplace_back(3.0f, 1.5f, 0.75f);
  arrays.points.emplace_back(0.125f, -2.0f, 4.0f);
  const std::int32_t n = arrays.numPoints();
  arrays.addFace({n - 3, n - 2, n - 1, 0});
  arrays.points.emplace_back(-7.5f, 9.0f, 0.0f);  // no face uses it
  const vtkSmartPointer<vtkPolyData> polydata = polyDataFromArrays(arrays);
  EXPECT_EQ(polydata->GetNumberOfPoints(), arrays.numPoints());
  EXPECT_EQ(polydata->GetNumberOfPolys(), arrays.numFaces());
  const MeshArrays back = meshArraysFromPolyData(polydata);
  EXPECT_EQ(back.face_offsets, arrays.face_offsets);
  EXPECT_EQ(back.face_vertices, arrays.face_vertices);
  ASSERT_EQ(back.points.size(), arrays.points.size());
  for (std::size_t i = 0; i < arrays.points.size(); ++i)
    EXPECT_EQ(back.points[i], arrays.points[i]) << "point " << i;
}

TEST(MeshConversion, PolyDataFromArraysOfNothing) {
  const vtkSmartPointer<vtkPolyData> polydata = polyDataFromArrays(MeshArrays());
  EXPECT_EQ(polydata->GetNumberOfPoints(), 0);
  EXPECT_EQ(polydata->GetNumberOfPolys(), 0);
  const MeshArrays back = meshArraysFromPolyData(polydata);
  EXPECT_EQ(back.numFaces(), 0);
  EXPECT_EQ(back.numPoints(), 0);
}
}  // namespace
}  // namespace grabcut3d
