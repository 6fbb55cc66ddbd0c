// vi::JoinBranch, the local union of a main vessel and a side branch, on
// the CoronaryStenosis phantom (both triangulations, open and capped) and
// the real thoracic aorta, with a synthetic branch tube at 60 and 90
// degrees, and on the contacts that booleans fail on.
#include "viBranchTube.h"
#include "JoinChecks.h"
#include "viTestUtilities.h"

#include "viBoundaryLoops.h"
#include "viConventions.h"
#include "viJoinBranch.h"
#include "viJoinInputs.h"
#include "viTriangleSurface.h"
#include "vtkVesselPhantomSource.h"

#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSelectEnclosedPoints.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <string>

namespace
{

using vi::Point3;
using namespace jointest;

class JoinPhantom : public testing::TestWithParam<std::tuple<int, bool, double>>
{
};

TEST_P(JoinPhantom, IsOneCleanUnionThatKeepsTheRest)
{
  const auto [triangulation, capped, degrees] = GetParam();
  const JoinCase c = PhantomCase(triangulation, capped, degrees);
  // As the boolean leaves it (every input vertex outside the other kept),
  // then cleaned.
  vi::JoinParameters raw;
  raw.CleanJunction = false;
  ExpectValidUnion(c, Join(c, raw), false);
  const Joined cleaned = Join(c);
  ExpectValidUnion(c, cleaned, true);
  if (capped)
  {
    EXPECT_TRUE(VolumeMeshes(cleaned, c.Name)) << "TetGen failed";
  }
}

INSTANTIATE_TEST_SUITE_P(Booleans, JoinPhantom,
  testing::Combine(testing::Range(0, vitest::NumberOfPhantomTriangulations), testing::Bool(), testing::Values(60.0, 90.0)),
  [](const testing::TestParamInfo<JoinPhantom::ParamType>& info) {
    return vitest::TriangulationName(std::get<0>(info.param)) + (std::get<1>(info.param) ? "Capped" : "Open") +
      std::to_string(static_cast<int>(std::get<2>(info.param)));
  });

// A hostile case ends in a valid union, its junction cleaned to a minimum
// angle of 15 degrees, or in one error sentence, with either method.
void ExpectUnionOrError(JoinCase c, const char* expectedError = nullptr)
{
  const std::string name = c.Name;
  for (vi::BooleanMethod method : { vi::BooleanMethod::Corefinement, vi::BooleanMethod::Nef })
  {
    vi::JoinParameters parameters;
    parameters.Method = method;
    c.Name = name + (method == vi::BooleanMethod::Nef ? "Nef" : "Corefinement");
    const Joined joined = Join(c, parameters);
    if (!joined.Surface.Error.empty())
    {
      std::cout << c.Name << ": " << joined.Surface.Error << "\n";
      EXPECT_EQ(joined.Surface.Error.find('.'), joined.Surface.Error.size() - 1) << "one sentence";
      if (expectedError)
      {
        EXPECT_NE(joined.Surface.Error.find(expectedError), std::string::npos) << joined.Surface.Error;
      }
      continue;
    }
    EXPECT_EQ(expectedError, nullptr) << c.Name << " joined where it should not";
    ExpectValidUnion(c, joined, true);
  }
}

// The phantom's main vessel, a branch square to the bend's plane (z) from
// `start`, so that its closed end lies in the plane z = start.z exactly.
JoinCase SquareBranchCase(const std::string& name, const Point3& start, double radiusFactor = 0.35)
{
  JoinCase c = PhantomCase(0, true, 90.0);
  c.Name = name;
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(
    vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS).Centerlines);
  const vitest::BranchPlace place = vitest::PlaceBranch(paths[0], 38.0, 90.0, Point3::UnitZ());
  c.BranchRadius = radiusFactor * place.VesselRadius;
  c.Branch = vitest::MakeBranchTube(start, Point3::UnitZ(), c.BranchRadius, 3.0 * place.VesselRadius);
  return c;
}

// The main vertex nearest to `p`.
vtkIdType NearestMainVertex(vtkPolyData* main, const Point3& p)
{
  vtkIdType best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (vtkIdType v = 0; v < main->GetNumberOfPoints(); ++v)
  {
    const double d = (vitest::PointOf(main, v) - p).norm();
    if (d < nearest)
    {
      nearest = d;
      best = v;
    }
  }
  return best;
}

// The branch vertex nearest the main surface's vertices (the first rings
// hold none of them) and that nearest main vertex.
std::pair<vtkIdType, vtkIdType> ClosestPair(const JoinCase& c)
{
  std::pair<vtkIdType, vtkIdType> best(-1, -1);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b + 1 < c.Branch.Points.size(); ++b)
  {
    const vtkIdType m = NearestMainVertex(c.Main, c.Branch.Points[b]);
    const double d = (vitest::PointOf(c.Main, m) - c.Branch.Points[b]).norm();
    if (d < nearest)
    {
      nearest = d;
      best = { static_cast<vtkIdType>(b), m };
    }
  }
  return best;
}

TEST(JoinBranch, BranchCapCoplanarWithAMainTriangle)
{
  // The branch's closed end in the plane of a main triangle flattened at
  // the bottom of the vessel (z = const), overlapping it.
  JoinCase c = PhantomCase(0, true, 90.0);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(
    vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS).Centerlines);
  const vitest::BranchPlace place = vitest::PlaceBranch(paths[0], 38.0, 90.0, Point3::UnitZ());
  const Point3 bottom = place.Start - place.VesselRadius * Point3::UnitZ();
  vtkNew<vtkPolyData> main;
  main->DeepCopy(c.Main);
  const vtkIdType seed = NearestMainVertex(main, bottom);
  const double level = vitest::PointOf(main, seed)[2];
  // Flatten the triangles around the seed vertex onto z = level.
  vtkNew<vtkIdList> cells;
  main->BuildLinks();
  main->GetPointCells(seed, cells);
  for (vtkIdType k = 0; k < cells->GetNumberOfIds(); ++k)
  {
    for (vtkIdType v : vitest::CellPoints(main, cells->GetId(k)))
    {
      Point3 p = vitest::PointOf(main, v);
      p[2] = level;
      main->GetPoints()->SetPoint(v, p.data());
    }
  }
  JoinCase hostile = SquareBranchCase("CapCoplanar", Point3(place.Start[0], place.Start[1], level));
  hostile.Main = main;
  ExpectUnionOrError(hostile);
}

TEST(JoinBranch, BranchTangentToTheWall)
{
  // A branch square to the main vessel, moved sideways so that its tube
  // touches the wall from inside where it starts, then leaves through it.
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(
    vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS).Centerlines);
  const vitest::BranchPlace place = vitest::PlaceBranch(paths[0], 38.0, 90.0, Point3::UnitZ());
  const vi::PolylineLocation at = vi::LocateAbscissa(paths[0].Points, vi::ArcLengths(paths[0].Points), 38.0);
  const Point3 tangent = vi::TangentAt(paths[0].Points, at).normalized();
  const Point3 sideways = tangent.cross(Point3::UnitZ()).normalized();
  const double r = 0.35 * place.VesselRadius;
  ExpectUnionOrError(SquareBranchCase("Tangent", place.Start + (place.VesselRadius - r) * sideways));
}

TEST(JoinBranch, BranchVertexOnAWallVertex)
{
  JoinCase c = PhantomCase(0, true, 90.0);
  c.Name = "VertexOnVertex";
  const auto pair = ClosestPair(c);
  c.Branch.Points[pair.first] = vitest::PointOf(c.Main, pair.second);
  ExpectUnionOrError(c);
}

TEST(JoinBranch, BranchVertexOnAWallEdge)
{
  // A main edge whose midpoint is exact (its coordinates' sums are), so
  // that a branch vertex put there lies on the edge exactly.
  JoinCase c = PhantomCase(0, true, 90.0);
  c.Name = "VertexOnEdge";
  const auto pair = ClosestPair(c);
  const Point3 near = c.Branch.Points[pair.first];
  auto exactSum = [](double a, double b) {
    const double s = a + b;
    const double bb = s - a;
    return (a - (s - bb)) + (b - bb) == 0.0;
  };
  double nearest = std::numeric_limits<double>::infinity();
  Point3 midpoint = Point3::Zero();
  for (vtkIdType t = 0; t < c.Main->GetNumberOfCells(); ++t)
  {
    const auto tri = vitest::CellPoints(c.Main, t);
    for (int k = 0; k < 3; ++k)
    {
      const Point3 a = vitest::PointOf(c.Main, tri[k]);
      const Point3 b = vitest::PointOf(c.Main, tri[(k + 1) % 3]);
      if (exactSum(a[0], b[0]) && exactSum(a[1], b[1]) && exactSum(a[2], b[2]))
      {
        const Point3 m = (a + b) * 0.5;
        if ((m - near).norm() < nearest)
        {
          nearest = (m - near).norm();
          midpoint = m;
        }
      }
    }
  }
  ASSERT_LT(nearest, c.BranchRadius);
  c.Branch.Points[pair.first] = midpoint;
  ExpectUnionOrError(c);
}

TEST(JoinBranch, BranchWiderThanTheStenosis)
{
  // At the 70 % stenosis the lumen is narrower than the branch: the tube
  // swallows the vessel's whole cross-section there.
  JoinCase c = PhantomCase(0, true, 90.0);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(
    vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS).Centerlines);
  const vitest::BranchPlace place = vitest::PlaceBranch(paths[0], 18.0, 90.0, Point3::UnitZ());
  c.Name = "ThroughStenosis";
  c.BranchRadius = 0.6;
  c.Branch = vitest::MakeBranchTube(place.Start, place.Axis, c.BranchRadius, 3.0);
  ExpectUnionOrError(c);
}

TEST(JoinBranch, RefusesABranchInsideTheMainVessel)
{
  JoinCase c = PhantomCase(0, false, 90.0);
  c.Branch = vitest::MakeBranchTube(c.Branch.Points.back(), Point3::UnitZ(), 0.2, 0.5);
  const Joined joined = Join(c);
  EXPECT_NE(joined.Surface.Error.find("does not cross the main surface"), std::string::npos) << joined.Surface.Error;
}

TEST(JoinBranch, RefusesABranchOpenInsideTheMainVessel)
{
  // Closed end outside, open end inside: the opening cannot be kept.
  JoinCase c = PhantomCase(0, false, 90.0);
  const Point3 start = c.Branch.Points.back();
  c.Branch = vitest::MakeBranchTube(start + 3.0 * Point3::UnitZ(), -Point3::UnitZ(), 0.4, 3.0);
  const Joined joined = Join(c);
  EXPECT_NE(joined.Surface.Error.find("open end lies inside the main surface"), std::string::npos)
    << joined.Surface.Error;
}

TEST(JoinBranch, RealThoracicAorta)
{
  JoinCase c;
  c.Main = vitest::ReadTestSurface("thoracic_aorta_arch.vtp");
  const std::vector<vi::CenterlinePath> paths =
    vi::ReadCenterlinePaths(vitest::ReadTestSurface("thoracic_aorta_arch_centerlines.vtp"));
  for (double degrees : { 60.0, 90.0 })
  {
    const vitest::BranchPlace place = vitest::PlaceBranch(paths[1], 80.0, degrees, Point3::UnitX());
    c.Name = "RealThoracicAorta" + std::to_string(int(degrees));
    c.BranchRadius = 0.3 * place.VesselRadius;
    c.Branch = vitest::MakeBranchTube(place.Start, place.Axis, c.BranchRadius, 2.5 * place.VesselRadius, 32);
    const Joined corefined = Join(c);
    ExpectValidUnion(c, corefined, true);
    vi::JoinParameters nef;
    nef.Method = vi::BooleanMethod::Nef;
    c.Name += "Nef";
    const Joined joined = Join(c, nef);
    ExpectValidUnion(c, joined, true);
    if (corefined.Output && joined.Output)
    {
      const double volume = vitest::EnclosedVolume(corefined.Output);
      EXPECT_NEAR(vitest::EnclosedVolume(joined.Output), volume, 1e-6 * volume);
    }
  }
}

class NefAgainstCorefinement : public testing::TestWithParam<std::tuple<int, double>>
{
};

TEST_P(NefAgainstCorefinement, GiveTheSameUnion)
{
  const auto [triangulation, degrees] = GetParam();
  const JoinCase c = PhantomCase(triangulation, true, degrees);
  vi::JoinParameters parameters;
  parameters.CleanJunction = false;
  const Joined corefined = Join(c, parameters);
  parameters.Method = vi::BooleanMethod::Nef;
  const Joined nef = Join(c, parameters);
  ExpectValidUnion(c, corefined, false);
  ExpectValidUnion(c, nef, false);
  ASSERT_TRUE(corefined.Output && nef.Output);
  const double volume = vitest::EnclosedVolume(corefined.Output);
  const double nefVolume = vitest::EnclosedVolume(nef.Output);
  const double size = vitest::ModelSize(c.Main);
  const double hausdorff = vitest::VertexHausdorff(corefined.Output, nef.Output);
  std::cout << c.Name << ": volumes " << volume << " and " << nefVolume << " (relative difference "
            << std::abs(volume - nefVolume) / volume << "), Hausdorff " << hausdorff / size << " of the model\n";
  EXPECT_LT(std::abs(volume - nefVolume), 1e-6 * volume);
  EXPECT_LT(hausdorff, 1e-6 * size);
  // And the main surface's volume grew by the branch's part outside it.
  EXPECT_GT(volume, vitest::EnclosedVolume(c.Main));
}

INSTANTIATE_TEST_SUITE_P(Booleans, NefAgainstCorefinement,
  testing::Combine(testing::Range(0, vitest::NumberOfPhantomTriangulations), testing::Values(60.0, 90.0)),
  [](const testing::TestParamInfo<NefAgainstCorefinement::ParamType>& info) {
    return vitest::TriangulationName(std::get<0>(info.param)) + "Capped" +
      std::to_string(static_cast<int>(std::get<1>(info.param)));
  });

TEST(JoinBranch, SmoothedJunctionStaysAValidUnion)
{
  const JoinCase c = PhantomCase(0, false, 60.0);
  vi::JoinParameters parameters;
  parameters.SmoothJunction = true;
  ExpectValidUnion(c, Join(c, parameters), true);
}

TEST(JoinBranch, RefusesABranchThatMissesTheMainSurface)
{
  JoinCase c = PhantomCase(0, false, 90.0);
  for (Point3& p : c.Branch.Points)
  {
    p += Point3(0.0, 0.0, 40.0);
  }
  const Joined joined = Join(c);
  EXPECT_NE(joined.Surface.Error.find("does not cross the main surface"), std::string::npos) << joined.Surface.Error;
}

} // namespace
