// The TriangleSurface / CGAL Surface_mesh bridge keeps geometry bit for bit
// and provenance, so that point and cell data are copied or interpolated
// when the result goes back to vtkPolyData.
#include "viSurfaceMesh.h"
#include "viTriangleSurface.h"
#include "viTestUtilities.h"

#include <vtkVesselPhantomSource.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <array>

#include <gtest/gtest.h>

namespace
{
vtkSmartPointer<vtkPolyData> TubeWithData()
{
  vtkSmartPointer<vtkPolyData> surface = vitest::MakePhantom(vtkVesselPhantomSource::TUBE).Surface;
  vtkNew<vtkDoubleArray> pointValue;
  pointValue->SetName("PointValue");
  pointValue->SetNumberOfComponents(2);
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    pointValue->InsertNextTuple2(i, -2.0 * i);
  }
  vtkNew<vtkIntArray> cellValue;
  cellValue->SetName("CellValue");
  for (vtkIdType i = 0; i < surface->GetNumberOfCells(); ++i)
  {
    cellValue->InsertNextValue(static_cast<int>(3 * i));
  }
  surface->GetPointData()->AddArray(pointValue);
  surface->GetCellData()->AddArray(cellValue);
  return surface;
}
} // namespace

TEST(SurfaceMesh, RoundTripKeepsPointsCellsAndData)
{
  vtkSmartPointer<vtkPolyData> surface = TubeWithData();
  const vi::TriangleSurface triangles = vi::ToTriangleSurface(surface);
  vi::SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(vi::ToSurfaceMesh(triangles, mesh, error)) << error;
  EXPECT_EQ(static_cast<vtkIdType>(mesh.number_of_faces()), surface->GetNumberOfCells());
  const vi::TriangleSurface edited = vi::FromSurfaceMesh(mesh, triangles);
  vtkSmartPointer<vtkPolyData> back =
    vi::MakeSurfacePart(surface, edited, std::vector<char>(edited.Triangles.size(), 1));
  ASSERT_EQ(back->GetNumberOfPoints(), surface->GetNumberOfPoints());
  ASSERT_EQ(back->GetNumberOfCells(), surface->GetNumberOfCells());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    surface->GetPoint(i, p);
    back->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "point " << i << " moved";
    ASSERT_EQ(back->GetPointData()->GetArray("PointValue")->GetComponent(i, 1), -2.0 * i);
  }
  vtkIdType npts = 0, mpts = 0;
  const vtkIdType *pts = nullptr, *qts = nullptr;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, npts, pts);
    back->GetCellPoints(c, mpts, qts);
    ASSERT_TRUE(mpts == 3 && pts[0] == qts[0] && pts[1] == qts[1] && pts[2] == qts[2]) << "cell " << c;
    ASSERT_EQ(back->GetCellData()->GetArray("CellValue")->GetTuple1(c), 3.0 * c);
  }
}

TEST(SurfaceMesh, NewElementsInterpolateFromTheirSources)
{
  vtkSmartPointer<vtkPolyData> surface = TubeWithData();
  const vi::TriangleSurface triangles = vi::ToTriangleSurface(surface);
  vi::SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(vi::ToSurfaceMesh(triangles, mesh, error)) << error;
  auto sources = mesh.property_map<vi::VertexIndex, vi::InsertedPoint>(vi::InsertedPointProperty).first;
  auto faces = mesh.property_map<vi::FaceIndex, vtkIdType>(vi::SurfaceTriangleProperty).first;
  // A vertex halfway between input points 4 and 10, on a face made from
  // cell 7 against an opening's edge (a face, so that the part keeps it).
  const vi::VertexIndex v = mesh.add_vertex(vi::Kernel::Point_3(100, 100, 100));
  sources[v] = vi::InsertedPoint{ { 4, 10 }, { 0.5, 0.5 } };
  vi::SurfaceMesh::Halfedge_index border;
  for (vi::SurfaceMesh::Halfedge_index h : mesh.halfedges())
  {
    if (mesh.is_border(h))
    {
      border = h;
      break;
    }
  }
  const vi::FaceIndex face = mesh.add_face(mesh.source(border), mesh.target(border), v);
  ASSERT_NE(face, vi::SurfaceMesh::null_face());
  faces[face] = 7;
  const vi::TriangleSurface edited = vi::FromSurfaceMesh(mesh, triangles);
  EXPECT_EQ(edited.SourceTriangle.back(), 7);
  vtkSmartPointer<vtkPolyData> back =
    vi::MakeSurfacePart(surface, edited, std::vector<char>(edited.Triangles.size(), 1));
  const vtkIdType last = back->GetNumberOfPoints() - 1;
  EXPECT_DOUBLE_EQ(back->GetPointData()->GetArray("PointValue")->GetComponent(last, 0), 7.0);
  EXPECT_DOUBLE_EQ(back->GetPointData()->GetArray("PointValue")->GetComponent(last, 1), -14.0);
}

TEST(SurfaceMesh, RejectsNonManifoldAndNonTriangleInput)
{
  // Three triangles on one edge.
  vtkNew<vtkPolyData> fin;
  vtkNew<vtkPoints> points;
  for (const auto& p : { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } })
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : { std::array<vtkIdType, 3>{ 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } })
  {
    polys->InsertNextCell(3, t.data());
  }
  fin->SetPoints(points);
  fin->SetPolys(polys);
  vi::SurfaceMesh mesh;
  std::string error;
  EXPECT_FALSE(vi::ToSurfaceMesh(vi::ToTriangleSurface(fin), mesh, error));
  EXPECT_NE(error.find("2-manifold"), std::string::npos) << error;

  // Quads are no triangles: what reaches the bridge has none.
  vtkNew<vtkPlaneSource> quads;
  quads->Update();
  error.clear();
  EXPECT_FALSE(vi::ToSurfaceMesh(vi::ToTriangleSurface(quads->GetOutput()), mesh, error));
  EXPECT_NE(error.find("triangulate"), std::string::npos) << error;
}

TEST(SurfaceMesh, RealMeshesConvert)
{
  for (const char* file : { "thoracic_aorta_arch.vtp", "abdominal_aorta_open_ends.stl" })
  {
    vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface(file);
    vi::SurfaceMesh mesh;
    std::string error;
    ASSERT_TRUE(vi::ToSurfaceMesh(vi::ToTriangleSurface(surface), mesh, error)) << file << ": " << error;
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh)) << file;
    EXPECT_EQ(static_cast<vtkIdType>(mesh.number_of_faces()), surface->GetNumberOfCells()) << file;
  }
}
