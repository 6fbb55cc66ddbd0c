// The vtkPolyData / CGAL Surface_mesh bridge keeps geometry bit for bit and
// carries point and cell data, copied or interpolated.
#include "viSurfaceMesh.h"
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
  vi::SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(vi::PolyDataToSurfaceMesh(surface, mesh, error)) << error;
  EXPECT_EQ(static_cast<vtkIdType>(mesh.number_of_faces()), surface->GetNumberOfCells());
  vtkSmartPointer<vtkPolyData> back = vi::SurfaceMeshToPolyData(mesh, surface);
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
  vi::SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(vi::PolyDataToSurfaceMesh(surface, mesh, error)) << error;
  auto sources = mesh.property_map<vi::VertexIndex, vi::PointSource>(vi::PointSourceProperty).first;
  // A vertex halfway between input points 4 and 10, on a face made from cell 7.
  const vi::VertexIndex v = mesh.add_vertex(vi::Kernel::Point_3(100, 100, 100));
  sources[v] = vi::PointSource{ { { 4, 10, -1 } }, { { 0.5, 0.5, 0.0 } } };
  vtkSmartPointer<vtkPolyData> back = vi::SurfaceMeshToPolyData(mesh, surface);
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
  EXPECT_FALSE(vi::PolyDataToSurfaceMesh(fin, mesh, error));
  EXPECT_NE(error.find("2-manifold"), std::string::npos) << error;

  vtkNew<vtkPlaneSource> quads;
  quads->Update();
  error.clear();
  EXPECT_FALSE(vi::PolyDataToSurfaceMesh(quads->GetOutput(), mesh, error));
  EXPECT_NE(error.find("triangulate"), std::string::npos) << error;
}

TEST(SurfaceMesh, RealMeshesConvert)
{
  for (const char* file : { "thoracic_aorta_arch.vtp", "abdominal_aorta_open_ends.stl" })
  {
    vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface(file);
    vi::SurfaceMesh mesh;
    std::string error;
    ASSERT_TRUE(vi::PolyDataToSurfaceMesh(surface, mesh, error)) << file << ": " << error;
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh)) << file;
    EXPECT_EQ(static_cast<vtkIdType>(mesh.number_of_faces()), surface->GetNumberOfCells()) << file;
  }
}
