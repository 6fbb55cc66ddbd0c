// vtkSurfaceIntegrity finds each planted defect, reports zero on clean
// meshes (phantoms and the real ones) and rejects bad input.
#include "viMeshIntegrity.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkSurfaceIntegrity.h>
#include <vtkVesselPhantomSource.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace
{
vtkSmartPointer<vtkPolyData> Soup(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<vtkIdType, 3>>& triangles)
{
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& p : points)
  {
    pts->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : triangles)
  {
    polys->InsertNextCell(3, t.data());
  }
  surface->SetPoints(pts);
  surface->SetPolys(polys);
  return surface;
}

// The tube phantom's triangles, editable.
struct EditableSurface
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  explicit EditableSurface(vtkPolyData* surface)
  {
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      Eigen::Vector3d p;
      surface->GetPoint(i, p.data());
      Points.push_back(p);
    }
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    for (surface->GetPolys()->InitTraversal(); surface->GetPolys()->GetNextCell(npts, pts);)
    {
      Triangles.push_back({ pts[0], pts[1], pts[2] });
    }
  }
  Eigen::Vector3d Normal(std::size_t t) const
  {
    const auto& v = Triangles[t];
    return (Points[v[1]] - Points[v[0]]).cross(Points[v[2]] - Points[v[0]]).normalized();
  }
  vtkSmartPointer<vtkPolyData> Build() const { return Soup(Points, Triangles); }
  // Adds a small triangle through the centre of triangle t, square to it,
  // `size` times its first edge across.
  void Pierce(std::size_t t, double size)
  {
    const auto v = Triangles[t];
    const Eigen::Vector3d c = (Points[v[0]] + Points[v[1]] + Points[v[2]]) / 3.0;
    const Eigen::Vector3d n = Normal(t);
    const Eigen::Vector3d along = (Points[v[1]] - Points[v[0]]).normalized();
    const double h = 0.5 * size * (Points[v[1]] - Points[v[0]]).norm();
    const vtkIdType first = static_cast<vtkIdType>(Points.size());
    Points.push_back(c - h * n - h * along);
    Points.push_back(c - h * n + h * along);
    Points.push_back(c + h * n);
    Triangles.push_back({ first, first + 1, first + 2 });
  }
};

vtkSmartPointer<vtkSurfaceIntegrity> Check(vtkPolyData* surface)
{
  auto integrity = vtkSmartPointer<vtkSurfaceIntegrity>::New();
  integrity->SetInputData(surface);
  integrity->Update();
  return integrity;
}

const vitest::Phantom& Tube()
{
  static const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  return tube;
}

// A triangle in the middle of the tube, far from both openings.
std::size_t MiddleTriangle(const EditableSurface& s)
{
  const Eigen::Vector3d middle(52.0, 0.0, 9.0); // near the curve at half its length
  std::size_t best = 0;
  double bestDistance = 1e300;
  for (std::size_t t = 0; t < s.Triangles.size(); ++t)
  {
    const double d = ((s.Points[s.Triangles[t][0]] - middle).cwiseProduct(Eigen::Vector3d(1, 0, 1))).norm();
    if (d < bestDistance)
    {
      bestDistance = d;
      best = t;
    }
  }
  return best;
}
} // namespace

TEST(SurfaceIntegrity, CleanPhantomReportsNoDefect)
{
  auto integrity = Check(Tube().Surface);
  EXPECT_EQ(integrity->GetNumberOfBoundaryLoops(), 2);
  EXPECT_EQ(integrity->GetNumberOfNonManifoldEdges(), 0);
  EXPECT_EQ(integrity->GetNumberOfSelfIntersections(), 0);
  EXPECT_EQ(integrity->GetNumberOfDegenerateTriangles(), 0);
  EXPECT_EQ(integrity->GetNumberOfConnectedComponents(), 1);
  EXPECT_TRUE(integrity->GetIsConsistentlyOriented());
  EXPECT_TRUE(integrity->IsClean());
  vtkFieldData* fd = integrity->GetOutput()->GetFieldData();
  for (const char* name : { "NumberOfBoundaryLoops", "NumberOfNonManifoldEdges", "NumberOfSelfIntersections",
         "NumberOfDegenerateTriangles", "MinimumAngle", "IsConsistentlyOriented" })
  {
    ASSERT_NE(fd->GetArray(name), nullptr) << name;
  }
  EXPECT_EQ(fd->GetArray("NumberOfBoundaryLoops")->GetTuple1(0), 2.0);
  EXPECT_EQ(fd->GetArray("IsConsistentlyOriented")->GetTuple1(0), 1.0);
  // Passed through: the same points and cells.
  EXPECT_EQ(integrity->GetOutput()->GetPoints(), Tube().Surface->GetPoints());
  EXPECT_EQ(integrity->GetOutput()->GetNumberOfCells(), Tube().Surface->GetNumberOfCells());
}

TEST(SurfaceIntegrity, FindsAHole)
{
  EditableSurface s(Tube().Surface);
  s.Triangles.erase(s.Triangles.begin() + MiddleTriangle(s));
  auto integrity = Check(s.Build());
  EXPECT_EQ(integrity->GetNumberOfBoundaryLoops(), 3);
  EXPECT_EQ(integrity->GetNumberOfNonManifoldEdges(), 0);
  EXPECT_TRUE(integrity->GetIsConsistentlyOriented());
}

TEST(SurfaceIntegrity, FindsANonManifoldEdge)
{
  EditableSurface s(Tube().Surface);
  const std::size_t t = MiddleTriangle(s);
  const auto v = s.Triangles[t];
  // A fin on edge (v0, v1), standing outward.
  const double h = (s.Points[v[0]] - s.Points[v[1]]).norm();
  s.Points.push_back(0.5 * (s.Points[v[0]] + s.Points[v[1]]) + h * s.Normal(t));
  s.Triangles.push_back({ v[1], v[0], static_cast<vtkIdType>(s.Points.size() - 1) });
  auto integrity = Check(s.Build());
  EXPECT_EQ(integrity->GetNumberOfNonManifoldEdges(), 1);
  EXPECT_EQ(integrity->GetNumberOfSelfIntersections(), 0);
  EXPECT_FALSE(integrity->IsClean());
}

TEST(SurfaceIntegrity, FindsAFlippedTriangle)
{
  EditableSurface s(Tube().Surface);
  auto& t = s.Triangles[MiddleTriangle(s)];
  std::swap(t[1], t[2]);
  auto integrity = Check(s.Build());
  EXPECT_FALSE(integrity->GetIsConsistentlyOriented());
  EXPECT_EQ(integrity->GetNumberOfBoundaryLoops(), 2);
  EXPECT_EQ(integrity->GetNumberOfNonManifoldEdges(), 0);
  EXPECT_EQ(integrity->GetNumberOfSelfIntersections(), 0);
}

TEST(SurfaceIntegrity, FindsATrianglePiercingTheWall)
{
  EditableSurface s(Tube().Surface);
  s.Pierce(MiddleTriangle(s), 0.6);
  auto integrity = Check(s.Build());
  EXPECT_GE(integrity->GetNumberOfSelfIntersections(), 1);
  EXPECT_EQ(integrity->GetNumberOfConnectedComponents(), 2);
}

// The count runs on slabs across the mesh, one per thread of VTK's SMP
// backend: a pair must be counted once whichever slab holds it. Small
// triangles piercing every 40th wall triangle at its centre, each
// crossing that triangle alone, all along the tube (and so across every
// slab's boundary), count once each with one thread, two and four.
TEST(SurfaceIntegrity, CountsEachPairOnceOnEveryNumberOfThreads)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 0.5);
  EditableSurface s(tube.Surface);
  ASSERT_GT(s.Triangles.size(), 40000u); // room for four slabs
  const std::size_t wall = s.Triangles.size();
  std::size_t planted = 0;
  for (std::size_t t = 0; t < wall; t += 40)
  {
    s.Pierce(t, 0.1);
    ++planted;
  }
  const vi::TriangleSurface pierced = vi::ToTriangleSurface(s.Build());
  for (int threads : { 1, 2, 4 })
  {
    vtkSMPTools::Initialize(threads);
    EXPECT_EQ(vi::CountSelfIntersections(pierced), static_cast<vtkIdType>(planted)) << threads << " threads";
  }
  vtkSMPTools::Initialize(0);
}

TEST(SurfaceIntegrity, FindsADegenerateTriangle)
{
  EditableSurface s(Tube().Surface);
  // Three exactly collinear points (integers survive any rounding), and a
  // triangle that repeats a vertex.
  for (const Eigen::Vector3d& p : { Eigen::Vector3d(100, 100, 100), Eigen::Vector3d(101, 102, 103), Eigen::Vector3d(103, 106, 109) })
  {
    s.Points.push_back(p);
  }
  const vtkIdType n = static_cast<vtkIdType>(s.Points.size());
  s.Triangles.push_back({ n - 3, n - 2, n - 1 });
  s.Triangles.push_back({ n - 3, n - 3, n - 1 });
  auto integrity = Check(s.Build());
  EXPECT_EQ(integrity->GetNumberOfDegenerateTriangles(), 2);
}

TEST(SurfaceIntegrity, CountsExactlyOneCrossingPair)
{
  auto integrity = Check(Soup({ { 0, 0, 0 }, { 2, 0, 0 }, { 1, 2, 0 }, { 1, 1, -1 }, { 1, 1, 1 }, { 1.2, 3, 0.1 } },
    { { 0, 1, 2 }, { 3, 4, 5 } }));
  EXPECT_EQ(integrity->GetNumberOfSelfIntersections(), 1);
  EXPECT_EQ(integrity->GetNumberOfConnectedComponents(), 2);
}

TEST(SurfaceIntegrity, JudgesNeighboursBeyondWhatTheyShare)
{
  // Sharing an edge, folded flat onto each other: they overlap.
  EXPECT_EQ(vi::CountSelfIntersections(vi::ToTriangleSurface(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.5, 0.8, 0 } }, { { 0, 1, 2 }, { 1, 0, 3 } }))), 1);
  // Sharing an edge, on opposite sides: a flat strip, no overlap.
  EXPECT_EQ(vi::CountSelfIntersections(vi::ToTriangleSurface(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.5, -0.8, 0 } }, { { 0, 1, 2 }, { 1, 0, 3 } }))), 0);
  // Sharing a vertex, coplanar, one wedge inside the other.
  EXPECT_EQ(vi::CountSelfIntersections(vi::ToTriangleSurface(Soup({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 1, 0.5, 0 }, { 0.5, 1, 0 } }, { { 0, 1, 2 }, { 0, 3, 4 } }))), 1);
  // Sharing a vertex, the other triangle crossing through.
  EXPECT_EQ(vi::CountSelfIntersections(vi::ToTriangleSurface(Soup({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { 1, 0.5, -1 }, { 0.5, 1, 1 } }, { { 0, 1, 2 }, { 0, 3, 4 } }))), 1);
  // Sharing a vertex, a fan that only touches there.
  EXPECT_EQ(vi::CountSelfIntersections(vi::ToTriangleSurface(Soup({ { 0, 0, 0 }, { 2, 0, 0 }, { 0, 2, 0 }, { -1, -0.5, 0.3 }, { -0.5, -1, 0.2 } }, { { 0, 1, 2 }, { 0, 3, 4 } }))), 0);
  // The same triangle twice.
  EXPECT_EQ(vi::CountSelfIntersections(vi::ToTriangleSurface(Soup({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 }, { 0, 2, 1 } }))), 1);
}

TEST(SurfaceIntegrity, RealMeshesCheckClean)
{
  struct RealMesh
  {
    const char* File;
    int Openings;
  };
  for (const RealMesh& mesh : { RealMesh{ "thoracic_aorta_arch.vtp", 6 }, RealMesh{ "abdominal_aorta_open_ends.stl", 3 } })
  {
    vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface(mesh.File);
    ASSERT_GT(surface->GetNumberOfCells(), 10000) << mesh.File;
    auto integrity = Check(surface);
    EXPECT_EQ(integrity->GetNumberOfBoundaryLoops(), mesh.Openings) << mesh.File;
    EXPECT_EQ(integrity->GetNumberOfNonManifoldEdges(), 0) << mesh.File;
    EXPECT_EQ(integrity->GetNumberOfSelfIntersections(), 0) << mesh.File;
    EXPECT_EQ(integrity->GetNumberOfConnectedComponents(), 1) << mesh.File;
    EXPECT_EQ(integrity->GetNumberOfDegenerateTriangles(), 0) << mesh.File;
    EXPECT_TRUE(integrity->GetIsConsistentlyOriented()) << mesh.File;
  }
  // The abdominal aorta is the one with slivers.
  EXPECT_LT(Check(vitest::ReadTestSurface("abdominal_aorta_open_ends.stl"))->GetMinimumAngle(), 0.1);
}

TEST(SurfaceIntegrity, TriangulatesOtherPolygonsWithAWarning)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 3);
  plane->Update();
  vtkNew<vtkSurfaceIntegrity> integrity;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(integrity);
  integrity->SetInputConnection(plane->GetOutputPort());
  integrity->Update();
  EXPECT_EQ(messages->Warnings.size(), 1u);
  EXPECT_TRUE(messages->Errors.empty());
  EXPECT_EQ(integrity->GetNumberOfBoundaryLoops(), 1);
  // Cells of 1/4 by 1/3 split into right triangles: atan(3/4).
  EXPECT_NEAR(integrity->GetMinimumAngle(), 36.87, 0.01);
  EXPECT_EQ(integrity->GetOutput()->GetNumberOfCells(), 12); // the input, passed through
}

TEST(SurfaceIntegrity, BadInputGivesOneErrorAndAnEmptyOutput)
{
  std::vector<vtkSmartPointer<vtkPolyData>> inputs;
  inputs.push_back(vtkSmartPointer<vtkPolyData>::New()); // empty
  {
    auto lines = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    pts->InsertNextPoint(1, 0, 0);
    vtkNew<vtkCellArray> cells;
    const vtkIdType line[2] = { 0, 1 };
    cells->InsertNextCell(2, line);
    lines->SetPoints(pts);
    lines->SetLines(cells);
    inputs.push_back(lines);
  }
  {
    EditableSurface s(Tube().Surface);
    s.Points[10] = Eigen::Vector3d(std::nan(""), 0, 0);
    inputs.push_back(s.Build());
  }
  for (const auto& input : inputs)
  {
    vtkNew<vtkSurfaceIntegrity> integrity;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(integrity);
    integrity->SetInputData(input);
    integrity->Update();
    ASSERT_EQ(messages->Errors.size(), 1u);
    EXPECT_NE(messages->Errors[0].find(';'), std::string::npos) << "the sentence says what to change: " << messages->Errors[0];
    EXPECT_EQ(integrity->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_EQ(integrity->GetOutput()->GetNumberOfCells(), 0);
  }
}
