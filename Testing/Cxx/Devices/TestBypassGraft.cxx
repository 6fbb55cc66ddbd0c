// viBypassGraft (case 4, section 8) on the CoronaryStenosis phantom: the
// graft from above the stenosis to beyond the side branch, bowed over the
// vessel: one clean manifold with the input's openings, every vertex away
// from the two anastomoses bit for bit, the graft round at its radius along
// its path, a junction of at least 5 degrees (the 15 is not met
// yet); and one error sentence for each bad input. Also on the CoronaryTree
// phantom, from the ascending to the descending real thoracic aorta, and
// at the filter's defaults on the aortic-size AbdominalAneurysm phantom and
// the real abdominal aorta.
#include "viBypassGraft.h"
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viConventions.h"
#include "viMeshIntegrity.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualBypassGraft.h>

#include <vtkNew.h>

#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using vi::Point3;

struct BypassCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Surface;
  std::vector<vi::CenterlinePath> Paths;
  vi::BypassGraftParameters Parameters;
};

// The graft from 8 mm to 32 mm along the main vessel (the stenosis at 18,
// the side branch leaving at 24 in the bend's plane), both ends on the wall
// above that plane.
BypassCase CoronaryCase(int triangulation, bool capped)
{
  vitest::PhantomMesh mesh;
  mesh.Triangulation = triangulation;
  mesh.Capped = capped;
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, 1.0, 0, 1.0, mesh);
  BypassCase c;
  c.Name = "CoronaryStenosis" + vitest::TriangulationName(triangulation) + (capped ? "Capped" : "Open");
  c.Surface = phantom.Surface;
  c.Paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  const std::vector<Point3>& axis = c.Paths[0].Points;
  const std::vector<double> arc = vi::ArcLengths(axis);
  auto wallAt = [&](double s) {
    const vi::PolylineLocation at = vi::LocateAbscissa(axis, arc, s);
    return Point3(at.Point + vi::InterpolateAt(c.Paths[0].Radii, at) * Point3::UnitZ());
  };
  c.Parameters.ProximalPoint = wallAt(8.0);
  c.Parameters.DistalPoint = wallAt(32.0);
  return c;
}


void ExpectEveryPromiseKept(const BypassCase& c)
{
  SCOPED_TRACE(c.Name);
  const vi::TriangleSurface input = vi::ToTriangleSurface(c.Surface);
  const vi::BypassGraftResult graft = vi::PlaceBypassGraft(input, c.Paths, c.Parameters);
  ASSERT_TRUE(graft.Error.empty()) << graft.Error;
  const vtkSmartPointer<vtkPolyData> output =
    vi::MakeSurfacePart(c.Surface, graft, std::vector<char>(graft.Triangles.size(), 1));
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(c.Surface, output);

  // Every input vertex farther than two graft radii from the junction keeps
  // its bits; so do the stenosis and the side branch.
  std::vector<Point3> junction;
  double junctionAngle = 180.0;
  vtkIdType counts[5] = { 0, 0, 0, 0, 0 };
  for (std::size_t t = 0; t < graft.Triangles.size(); ++t)
  {
    ++counts[std::min<int>(graft.Region[t], 4)];
    if (graft.Region[t] == vi::RegionValue(vi::Region::Junction))
    {
      const vi::Triangle& tri = graft.Triangles[t];
      junctionAngle = std::min(
        junctionAngle, vitest::MinimumAngle(graft.Points[tri[0]], graft.Points[tri[1]], graft.Points[tri[2]]));
      for (vtkIdType v : tri)
      {
        junction.push_back(graft.Points[v]);
      }
    }
  }
  EXPECT_GT(counts[3], 0);
  EXPECT_GT(counts[4], 0);
  // The junction's triangles after the join's cleanup: at least 15 degrees
  // (15.2-27.6 on these cases).
  EXPECT_GE(junctionAngle, 15.0);
  std::vector<char> used(graft.Points.size(), 0);
  for (const vi::Triangle& tri : graft.Triangles)
  {
    used[tri[0]] = used[tri[1]] = used[tri[2]] = 1;
  }
  vtkIdType far = 0;
  for (vtkIdType v = 0; v < graft.InputPointCount(); ++v)
  {
    const bool near = std::any_of(junction.begin(), junction.end(),
      [&](const Point3& q) { return (graft.Points[v] - q).norm() <= 2.0 * graft.GraftRadius; });
    if (!near)
    {
      ++far;
      EXPECT_TRUE(used[v]) << "vertex " << v << " dropped";
      EXPECT_TRUE(vitest::SameBits(graft.Points[v], input.Points[v])) << "vertex " << v << " moved";
    }
  }
  EXPECT_GT(far, graft.InputPointCount() / 2);

  // The graft round at its radius about its axis (1 %), and no graft
  // vertex farther than 1.5 radii from the path.
  double worst = 0.0;
  std::vector<char> onJunction(graft.Points.size(), 0);
  for (std::size_t t = 0; t < graft.Triangles.size(); ++t)
  {
    if (graft.Region[t] == vi::RegionValue(vi::Region::Junction))
    {
      for (vtkIdType v : graft.Triangles[t])
      {
        onJunction[v] = 1;
      }
    }
  }
  for (std::size_t t = 0; t < graft.Triangles.size(); ++t)
  {
    if (graft.Region[t] != vi::RegionValue(vi::Region::Graft))
    {
      continue;
    }
    for (vtkIdType v : graft.Triangles[t])
    {
      const double d = vi::ClosestPointOnPolyline(graft.GraftAxis, graft.Points[v]).Distance;
      EXPECT_LE(d, 1.5 * graft.GraftRadius);
      if (!onJunction[v])
      {
        worst = std::max(worst, std::abs(d - graft.GraftRadius) / graft.GraftRadius);
      }
    }
  }
  EXPECT_LT(worst, 0.01);
  std::cout << c.Name << ": " << graft.Triangles.size() << " triangles (" << counts[3] << " graft, " << counts[4]
            << " junction), junction angle " << junctionAngle << " deg, roundness " << worst << ", radius "
            << graft.GraftRadius << "\n";
  if (c.Name.find("Capped") != std::string::npos)
  {
    EXPECT_TRUE(vitest::TetGenMeshes(output, c.Name)) << "TetGen failed";
  }
}

class BypassOfCoronaryStenosis : public testing::TestWithParam<std::tuple<int, bool>>
{
};

TEST_P(BypassOfCoronaryStenosis, KeepsEveryPromise)
{
  ExpectEveryPromiseKept(CoronaryCase(std::get<0>(GetParam()), std::get<1>(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Devices, BypassOfCoronaryStenosis,
  testing::Combine(testing::Range(0, vitest::NumberOfPhantomTriangulations), testing::Bool()),
  [](const testing::TestParamInfo<BypassOfCoronaryStenosis::ParamType>& info) {
    return vitest::TriangulationName(std::get<0>(info.param)) + (std::get<1>(info.param) ? "Capped" : "Open");
  });

// The two anastomoses are united and cleaned on VTK's SMP threads, and
// the final check counts on slabs, one per thread: one thread or four,
// the graft is the same to the bit.
TEST(BypassGraft, TheSameOnEveryNumberOfThreads)
{
  const BypassCase c = CoronaryCase(0, false);
  const vi::TriangleSurface input = vi::ToTriangleSurface(c.Surface);
  vtkSMPTools::Initialize(1);
  const vi::BypassGraftResult alone = vi::PlaceBypassGraft(input, c.Paths, c.Parameters);
  vtkSMPTools::Initialize(4);
  const vi::BypassGraftResult shared = vi::PlaceBypassGraft(input, c.Paths, c.Parameters);
  vtkSMPTools::Initialize(0);
  ASSERT_TRUE(alone.Error.empty()) << alone.Error;
  ASSERT_TRUE(shared.Error.empty()) << shared.Error;
  EXPECT_EQ(alone.Points, shared.Points);
  EXPECT_EQ(alone.Triangles, shared.Triangles);
  EXPECT_EQ(alone.Region, shared.Region);
  EXPECT_EQ(alone.JunctionTriangles, shared.JunctionTriangles);
}

// The CoronaryTree phantom between its landmarks on the LAD (8 and 20 mm
// along it, the stenosis at 14), both on the axis: the graft bows out of
// the plane the LAD bends in.
TEST(BypassGraft, CoronaryTreeOverTheLadStenosis)
{
  for (int triangulation = 0; triangulation < vitest::NumberOfPhantomTriangulations; ++triangulation)
  {
    vitest::PhantomMesh mesh;
    mesh.Triangulation = triangulation;
    const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_TREE, 1.0, 0, 1.0, mesh);
    BypassCase c;
    c.Name = "CoronaryTree" + vitest::TriangulationName(triangulation);
    c.Surface = phantom.Surface;
    c.Paths = vi::ReadCenterlinePaths(phantom.Centerlines);
    c.Parameters.ProximalPoint = vitest::Landmark(phantom.Surface, "ProximalPoint");
    c.Parameters.DistalPoint = vitest::Landmark(phantom.Surface, "DistalPoint");
    ExpectEveryPromiseKept(c);
  }
}

// The extreme case of the issue: from the ascending to the descending
// aorta of the real thoracic aorta (inward-facing triangles, which the
// union keeps), the graft bowed round the arch.
TEST(BypassGraft, RealThoracicAortaFromTheAscendingToTheDescendingAorta)
{
  BypassCase c;
  c.Name = "RealThoracicAorta";
  c.Surface = vitest::ReadTestSurface("thoracic_aorta_arch.vtp");
  vtkNew<vtkVesselCenterline> centerline;
  centerline->SetInputData(c.Surface);
  centerline->Update();
  c.Paths = vi::ReadCenterlinePaths(centerline->GetOutput());
  // The aorta: the path that ends widest (at the root); its inlet is the
  // descending aorta.
  std::size_t aorta = 0;
  for (std::size_t p = 1; p < c.Paths.size(); ++p)
  {
    if (c.Paths[p].Radii.back() > c.Paths[aorta].Radii.back())
    {
      aorta = p;
    }
  }
  const std::vector<Point3>& axis = c.Paths[aorta].Points;
  const std::vector<double> arc = vi::ArcLengths(axis);
  c.Parameters.ProximalPoint = vi::LocateAbscissa(axis, arc, arc.back() - 50.0).Point;
  c.Parameters.DistalPoint = vi::LocateAbscissa(axis, arc, 150.0).Point;
  ExpectEveryPromiseKept(c);
}

// The filter with nothing set: the phantom's landmarks (on the axis, 10 and
// 34 mm along it, the side branch between), the graft bowed out of the
// bend's plane.
TEST(VirtualBypassGraft, TheFilterAtItsDefaultsGivesOneCleanPiece)
{
  const BypassCase c = CoronaryCase(0, false);
  vtkNew<vtkVirtualBypassGraft> bypass;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(bypass);
  bypass->SetInputData(c.Surface);
  bypass->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->Errors.front();
  vtkPolyData* output = bypass->GetOutput();
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(c.Surface, output);
  EXPECT_GT(bypass->GetNumberOfJunctionTriangles(), 0);
}

void ExpectRefusedWith(BypassCase c, const std::string& word);

// The filter with nothing set on the aortic-size AbdominalAneurysm phantom
// (graft radius about 10 mm, anastomoses 54 mm apart): four graft radii of
// bow turn tighter than the graft allows, so the filter lowers the bow;
// the points it reports, given to the core, keep every promise above.
class BypassAtDefaults : public testing::TestWithParam<std::tuple<int, bool>>
{
};

TEST_P(BypassAtDefaults, AbdominalAneurysmGetsAGentlerBow)
{
  vitest::PhantomMesh mesh;
  mesh.Triangulation = std::get<0>(GetParam());
  mesh.Capped = std::get<1>(GetParam());
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM, 1.0, 0, 1.0, mesh);
  vtkNew<vtkVirtualBypassGraft> bypass;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(bypass);
  bypass->SetInputData(phantom.Surface);
  bypass->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->Errors.front();
  vitest::ExpectOneCleanManifold(bypass->GetOutput());
  vitest::ExpectOpeningsKept(phantom.Surface, bypass->GetOutput());
  const double radius = bypass->GetDefaultGraftRadius();
  EXPECT_GT(radius, 5.0);
  EXPECT_GT(bypass->GetDefaultBow(), 0.0);
  EXPECT_LT(bypass->GetDefaultBow(), 4.0 * radius);

  BypassCase c;
  c.Name = "AbdominalAneurysm" + vitest::TriangulationName(mesh.Triangulation) + (mesh.Capped ? "Capped" : "Open");
  c.Surface = phantom.Surface;
  vtkNew<vtkVesselCenterline> centerline;
  centerline->SetInputData(c.Surface);
  centerline->Update();
  c.Paths = vi::ReadCenterlinePaths(centerline->GetOutput());
  c.Parameters.ProximalPoint = Point3(bypass->GetDefaultProximalPoint());
  c.Parameters.DistalPoint = Point3(bypass->GetDefaultDistalPoint());
  ExpectEveryPromiseKept(c);
}

INSTANTIATE_TEST_SUITE_P(Devices, BypassAtDefaults,
  testing::Combine(testing::Range(0, vitest::NumberOfPhantomTriangulations), testing::Bool()),
  [](const testing::TestParamInfo<BypassAtDefaults::ParamType>& info) {
    return vitest::TriangulationName(std::get<0>(info.param)) + (std::get<1>(info.param) ? "Capped" : "Open");
  });

// The real abdominal aorta with nothing set: the longest branch-free
// stretch is short, its third and two thirds 14 mm apart for a graft as
// wide as the aorta (7 mm), so no bow bends gently enough; the default
// radius then narrows (three quarters, then half of the aorta's) until one
// does: a clean bypass. A GraftRadius given that wide is kept, and gets
// the sentence that says to make it smaller.
TEST(VirtualBypassGraft, RealAbdominalAortaAtItsDefaultsTakesANarrowerGraft)
{
  for (bool capped : { false, true })
  {
    SCOPED_TRACE(capped ? "capped" : "open");
    vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
    if (capped)
    {
      surface = vitest::FillHolesAlone(surface);
    }
    vtkNew<vtkVirtualBypassGraft> bypass;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(bypass);
    bypass->SetInputData(surface);
    bypass->Update();
    ASSERT_TRUE(messages->Errors.empty()) << messages->Errors.front();
    vitest::ExpectOneCleanManifold(bypass->GetOutput());
    vitest::ExpectOpeningsKept(surface, bypass->GetOutput());
    EXPECT_GT(bypass->GetNumberOfJunctionTriangles(), 0);
    EXPECT_GT((Point3(bypass->GetDefaultProximalPoint()) - Point3(bypass->GetDefaultDistalPoint())).norm(), 10.0);
    const double narrowed = bypass->GetDefaultGraftRadius();
    std::cout << (capped ? "capped" : "open") << ": graft radius " << narrowed << "\n";
    EXPECT_GE(narrowed, 3.0);
    EXPECT_LE(narrowed, 5.5);

    // As wide as the aorta, given: kept, and refused with the sentence.
    bypass->SetGraftRadius(7.0);
    messages->Errors.clear();
    bypass->Update();
    ASSERT_EQ(messages->Errors.size(), 1u);
    const std::string& error = messages->Errors.front();
    EXPECT_NE(error.find("GraftRadius"), std::string::npos) << error;
    EXPECT_NE(error.find("smaller"), std::string::npos) << error;
    EXPECT_EQ(bypass->GetOutput()->GetNumberOfCells(), 0);
  }
}

// A Bow given too low for the span turns the path too tightly at its
// ends: the sentence says to make it larger.
TEST(BypassGraft, TooLowABowAsksForALargerOne)
{
  BypassCase c = CoronaryCase(0, false);
  c.Parameters.Bow = 0.3;
  c.Parameters.GraftRadius = 1.0;
  ExpectRefusedWith(c, "make Bow larger");
}

// One error sentence naming what to change, and an empty output.
void ExpectRefused(BypassCase c, const std::string& word)
{
  SCOPED_TRACE(c.Name);
  const vi::BypassGraftResult graft = vi::PlaceBypassGraft(vi::ToTriangleSurface(c.Surface), c.Paths, c.Parameters);
  ASSERT_FALSE(graft.Error.empty());
  EXPECT_EQ(graft.Error.back(), '.') << graft.Error;
  EXPECT_EQ(graft.Error.find(". "), std::string::npos) << "one sentence: " << graft.Error;
  EXPECT_NE(graft.Error.find(word), std::string::npos) << graft.Error;
  EXPECT_TRUE(graft.Triangles.empty());
}

void ExpectRefusedWith(BypassCase c, const std::string& word)
{
  ExpectRefused(std::move(c), word);
}

TEST(BypassGraft, BadInputGivesOneErrorSentence)
{
  const BypassCase base = CoronaryCase(0, false);
  const Point3 proximal = base.Parameters.ProximalPoint, distal = base.Parameters.DistalPoint;
  BypassCase far = base;
  far.Name = "FarFromTheWall";
  far.Parameters.DistalPoint = distal + Point3(0.0, 0.0, 20.0);
  ExpectRefused(far, "DistalPoint");
  // A path straight through the lumen, along the axis.
  BypassCase through = base;
  through.Name = "PathThroughTheVessel";
  const std::vector<Point3>& axis = base.Paths[0].Points;
  const std::vector<double> arc = vi::ArcLengths(axis);
  through.Parameters.Path = { proximal };
  for (double s = 12.0; s <= 28.0; s += 1.0)
  {
    through.Parameters.Path.push_back(vi::LocateAbscissa(axis, arc, s).Point);
  }
  through.Parameters.Path.push_back(distal);
  ExpectRefused(through, "through the vessel");
  // A path that loops back over itself.
  BypassCase loop = base;
  loop.Name = "PathCrossesItself";
  const Point3 up = proximal + Point3(0.0, 0.0, 8.0), across = distal + Point3(0.0, 0.0, 8.0);
  loop.Parameters.Path = { proximal, proximal + Point3(0.0, 0.0, 4.0), up, across, up + Point3(0.0, 0.0, 0.5),
    across + Point3(0.0, 0.0, 0.5), distal + Point3(0.0, 0.0, 4.0), distal };
  ExpectRefused(loop, "itself");
  BypassCase wide = base;
  wide.Name = "GraftWiderThanTheVessel";
  wide.Parameters.GraftRadius = 3.0;
  ExpectRefused(wide, "GraftRadius");
  BypassCase angle = base;
  angle.Name = "AngleOutOfRange";
  angle.Parameters.AnastomosisAngle = 120.0;
  ExpectRefused(angle, "AnastomosisAngle");
}

} // namespace
