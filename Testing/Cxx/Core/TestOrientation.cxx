// Consistent orientation (viOrientation): triangles that face against their
// neighbours turn back, exactly to what they were; the majority by area of
// each piece keeps its orientation; a consistent surface, inward facing or
// not, is left alone. And what it is for: a vessel capped by
// vtkFillHolesFilter alone (ParaView's "Fill Holes"), whose caps face
// against the wall, gets its centerline and its stent.
#include "viOrientation.h"
#include "viBoundaryLoops.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <random>

namespace
{

vi::Triangle Flipped(vi::Triangle tri)
{
  std::swap(tri[1], tri[2]);
  return tri;
}

} // namespace

TEST(Orientation, ConsistentSurfacesAreLeftAlone)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_TREE);
  vi::TriangleSurface surface = vi::ToTriangleSurface(phantom.Surface);
  const std::vector<vi::Triangle> before = surface.Triangles;
  EXPECT_EQ(vi::OrientConsistently(surface.Points, surface.Triangles), 0u);
  EXPECT_EQ(surface.Triangles, before);
  // Facing inwards everywhere is consistent too: no piece is turned.
  for (vi::Triangle& tri : surface.Triangles)
  {
    tri = Flipped(tri);
  }
  const std::vector<vi::Triangle> inwards = surface.Triangles;
  EXPECT_EQ(vi::OrientConsistently(surface.Points, surface.Triangles), 0u);
  EXPECT_EQ(surface.Triangles, inwards);
}

TEST(Orientation, CapsFacingAgainstTheWallTurnBack)
{
  vitest::PhantomMesh mesh;
  mesh.Capped = true;
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM, 1.0, 0, 1.0, mesh);
  vi::TriangleSurface surface = vi::ToTriangleSurface(phantom.Surface);
  const std::vector<vi::Triangle> before = surface.Triangles;
  vtkDataArray* faces = phantom.Surface->GetCellData()->GetArray("ModelFaceID");
  ASSERT_NE(faces, nullptr);
  std::size_t capTriangles = 0;
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    if (faces->GetTuple1(static_cast<vtkIdType>(t)) != 1.0)
    {
      surface.Triangles[t] = Flipped(surface.Triangles[t]);
      ++capTriangles;
    }
  }
  ASSERT_GT(capTriangles, 10u);
  EXPECT_EQ(vi::OrientConsistently(surface.Points, surface.Triangles), capTriangles);
  EXPECT_EQ(surface.Triangles, before);
}

TEST(Orientation, ScatteredFlippedTrianglesOfARealMeshTurnBack)
{
  vi::TriangleSurface surface = vi::ToTriangleSurface(vitest::ReadTestSurface("thoracic_aorta_arch.vtp"));
  const std::vector<vi::Triangle> before = surface.Triangles;
  std::mt19937 random(7u);
  std::size_t flipped = 0;
  for (vi::Triangle& tri : surface.Triangles)
  {
    if (random() % 100 == 0)
    {
      tri = Flipped(tri);
      ++flipped;
    }
  }
  ASSERT_GT(flipped, 500u);
  EXPECT_EQ(vi::OrientConsistently(surface.Points, surface.Triangles), flipped);
  EXPECT_EQ(surface.Triangles, before);
}

TEST(Orientation, EachPieceKeepsItsLargerSide)
{
  // Two pieces: the phantom, and a copy shifted aside with its smaller
  // part (the caps' few triangles against its whole wall) flipped.
  vitest::PhantomMesh mesh;
  mesh.Capped = true;
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 1.0, 0, 1.0, mesh);
  const vi::TriangleSurface one = vi::ToTriangleSurface(phantom.Surface);
  vi::TriangleSurface two = one;
  const vtkIdType offset = static_cast<vtkIdType>(one.Points.size());
  for (const vi::Point3& p : one.Points)
  {
    two.Points.push_back(p + vi::Point3(500.0, 0.0, 0.0));
  }
  vtkDataArray* faces = phantom.Surface->GetCellData()->GetArray("ModelFaceID");
  std::vector<vi::Triangle> expected = one.Triangles;
  std::size_t capTriangles = 0;
  for (std::size_t t = 0; t < one.Triangles.size(); ++t)
  {
    // The copy faces inwards everywhere, but its caps outwards.
    vi::Triangle copy = Flipped(one.Triangles[t]);
    for (vtkIdType& v : copy)
    {
      v += offset;
    }
    expected.push_back(copy);
    const bool cap = faces->GetTuple1(static_cast<vtkIdType>(t)) != 1.0;
    two.Triangles.push_back(cap ? Flipped(copy) : copy);
    capTriangles += cap;
  }
  EXPECT_EQ(vi::OrientConsistently(two.Points, two.Triangles), capTriangles);
  EXPECT_EQ(two.Triangles, expected);
}

// ParaView's "Fill Holes" on a real vessel, then the filters with their
// defaults: a path per outlet, and a stent.
TEST(Orientation, RealVesselCappedByFillHolesAloneGetsItsCenterlineAndStent)
{
  const vtkSmartPointer<vtkPolyData> open = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
  const std::size_t openings = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(open)).size();
  const vtkSmartPointer<vtkPolyData> capped = vitest::FillHolesAlone(open);
  ASSERT_EQ(vi::ExtractBoundaryLoops(vi::ToTriangleSurface(capped)).size(), 0u);

  vtkNew<vtkVesselCenterline> centerline;
  vtkNew<vitest::MessageCapture> centerlineMessages;
  centerlineMessages->Watch(centerline);
  centerline->SetInputData(capped);
  centerline->Update();
  EXPECT_TRUE(centerlineMessages->Errors.empty()) << centerlineMessages->Errors.front();
  ASSERT_EQ(centerlineMessages->Warnings.size(), 1u);
  EXPECT_NE(centerlineMessages->Warnings[0].find("were flipped"), std::string::npos);
  EXPECT_EQ(static_cast<std::size_t>(centerline->GetOutput()->GetNumberOfLines()), openings - 1);

  vtkNew<vtkVirtualStent> stent;
  vtkNew<vitest::MessageCapture> stentMessages;
  stentMessages->Watch(stent);
  stent->SetInputData(capped);
  stent->Update();
  EXPECT_TRUE(stentMessages->Errors.empty()) << stentMessages->Errors.front();
  vitest::ExpectOneCleanManifold(stent->GetOutput());
  EXPECT_GT(stent->GetOutput()->GetNumberOfPoints(), 0);
}
