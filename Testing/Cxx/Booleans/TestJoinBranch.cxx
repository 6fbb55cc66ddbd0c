// vi::JoinBranch, the local union of a main vessel and a side branch, on
// the CoronaryStenosis phantom (both triangulations, open and capped) and
// the real thoracic aorta, with a synthetic branch tube at 60 and 90
// degrees, and on the contacts that booleans fail on.
#include "BranchTube.h"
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

struct JoinCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Main;
  vi::TriangleSurface Branch;
  double BranchRadius = 0.0;
};

JoinCase PhantomCase(int triangulation, bool capped, double degrees)
{
  vitest::PhantomMesh mesh;
  mesh.Triangulation = triangulation;
  mesh.Capped = capped;
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, 1.0, 0, 1.0, mesh);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  // Past the distal landmark, leaving the bend's plane (z = 0) away from
  // the phantom's own side branch.
  const vitest::BranchPlace place = vitest::PlaceBranch(paths[0], 38.0, degrees, Point3::UnitZ());
  JoinCase c;
  c.Name = vitest::TriangulationName(triangulation) + (capped ? "Capped" : "Open") + std::to_string(int(degrees));
  c.Main = phantom.Surface;
  c.BranchRadius = 0.35 * place.VesselRadius;
  c.Branch = vitest::MakeBranchTube(place.Start, place.Axis, c.BranchRadius, 3.0 * place.VesselRadius);
  return c;
}

vtkSmartPointer<vtkPolyData> BranchPolyData(const JoinCase& c)
{
  return vi::ToPolyData(c.Branch);
}

struct Joined
{
  vi::JoinedSurface Surface;
  vtkSmartPointer<vtkPolyData> Stacked; // the two inputs in the join's index space
  vtkSmartPointer<vtkPolyData> Output;
};

Joined Join(const JoinCase& c, const vi::JoinParameters& parameters = {})
{
  Joined joined;
  joined.Stacked = vi::StackJoinInputs(c.Main, BranchPolyData(c));
  joined.Surface = vi::JoinBranch(vi::ToTriangleSurface(c.Main), c.Branch, parameters);
  if (joined.Surface.Error.empty())
  {
    joined.Output = vi::MakeSurfacePart(
      joined.Stacked, joined.Surface, std::vector<char>(joined.Surface.Triangles.size(), 1));
  }
  return joined;
}

// Which of `points` lie inside the closed surface `closed`.
std::vector<char> Enclosed(vtkPolyData* closed, const std::vector<Point3>& points)
{
  vtkNew<vtkPoints> query;
  for (const Point3& p : points)
  {
    query->InsertNextPoint(p.data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(query);
  vtkNew<vtkSelectEnclosedPoints> select;
  select->SetInputData(cloud);
  select->SetSurfaceData(closed);
  select->CheckSurfaceOff();
  select->SetTolerance(1e-9);
  select->Update();
  std::vector<char> inside(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    inside[i] = static_cast<char>(select->IsInside(static_cast<vtkIdType>(i)));
  }
  return inside;
}

vtkSmartPointer<vtkPolyData> Closed(vtkPolyData* surface)
{
  const bool open = !vi::ExtractBoundaryLoops(vi::ToTriangleSurface(surface)).empty();
  return open ? vitest::FillHoles(surface) : vitest::Copy(surface);
}

// The promises of a union: one clean manifold; both inputs' openings bit
// for bit; every main vertex farther than two branch radii from the
// junction there, bit for bit; every input vertex kept exactly when it
// lies outside the other input (up to the junction's cleanup).
void ExpectValidUnion(const JoinCase& c, const Joined& joined)
{
  ASSERT_TRUE(joined.Surface.Error.empty()) << joined.Surface.Error;
  const vi::JoinedSurface& s = joined.Surface;
  vitest::ExpectOneCleanManifold(joined.Output);
  vitest::ExpectOpeningsKept(joined.Stacked, joined.Output);
  EXPECT_GT(s.JunctionTriangles, 0);

  auto* originalIds =
    vtkIdTypeArray::SafeDownCast(joined.Output->GetPointData()->GetArray(vi::OriginalPointIdsArray));
  ASSERT_NE(originalIds, nullptr);
  const vtkIdType stackedPoints = joined.Stacked->GetNumberOfPoints();
  std::vector<char> inOutput(stackedPoints, 0);
  for (vtkIdType v = 0; v < joined.Output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = originalIds->GetValue(v);
    if (original >= 0)
    {
      inOutput[original] = 1;
      if (original < s.MainPointCount)
      {
        EXPECT_TRUE(vitest::SameBits(vitest::PointOf(joined.Output, v), vitest::PointOf(joined.Stacked, original)));
      }
    }
  }
  // The junction: the intersection points the join inserted.
  std::vector<Point3> junction(s.Points.begin() + s.InputPointCount(), s.Points.end());
  ASSERT_FALSE(junction.empty());
  vtkIdType far = 0;
  for (vtkIdType v = 0; v < s.MainPointCount; ++v)
  {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Point3& p : junction)
    {
      nearest = std::min(nearest, (p - s.Points[v]).norm());
    }
    if (nearest > 2.0 * c.BranchRadius)
    {
      ++far;
      EXPECT_TRUE(inOutput[v]) << "main vertex " << v << " far from the junction is gone";
    }
  }
  EXPECT_GT(far, s.MainPointCount / 2);

  // Kept exactly when outside the other input: main vertices against the
  // closed branch, branch vertices against the closed main surface.
  std::vector<Point3> mainPoints(s.Points.begin(), s.Points.begin() + s.MainPointCount);
  // The branch as joined (moved a little where contact was degenerate).
  vi::TriangleSurface branch = c.Branch;
  branch.Points.assign(s.Points.begin() + s.MainPointCount, s.Points.begin() + stackedPoints);
  const std::vector<Point3>& branchPoints = branch.Points;
  const std::vector<char> mainInBranch = Enclosed(Closed(vi::ToPolyData(branch)), mainPoints);
  const std::vector<char> branchInMain = Enclosed(Closed(c.Main), branchPoints);
  vtkIdType dropped[2] = { 0, 0 };
  for (vtkIdType v = 0; v < stackedPoints; ++v)
  {
    const bool isMain = v < s.MainPointCount;
    const bool inside = isMain ? mainInBranch[v] : branchInMain[v - s.MainPointCount];
    if (inside)
    {
      EXPECT_FALSE(inOutput[v]) << (isMain ? "main" : "branch") << " vertex " << v << " inside the other kept";
      ++dropped[isMain ? 0 : 1];
    }
  }
  // The branch's closed end is inside the main vessel.
  EXPECT_GT(dropped[1], 0);
  std::cout << c.Name << ": patch " << s.PatchTriangles << " triangles, junction " << s.JunctionTriangles
            << ", perturbations " << s.Perturbations << ", dropped " << dropped[0] << " main and " << dropped[1]
            << " branch vertices\n";
}

class JoinPhantom : public testing::TestWithParam<std::tuple<int, bool, double>>
{
};

TEST_P(JoinPhantom, IsOneCleanUnionThatKeepsTheRest)
{
  const auto [triangulation, capped, degrees] = GetParam();
  const JoinCase c = PhantomCase(triangulation, capped, degrees);
  vi::JoinParameters parameters;
  parameters.CleanJunction = false;
  ExpectValidUnion(c, Join(c, parameters));
}

INSTANTIATE_TEST_SUITE_P(Booleans, JoinPhantom,
  testing::Combine(testing::Range(0, vitest::NumberOfPhantomTriangulations), testing::Bool(), testing::Values(60.0, 90.0)),
  [](const testing::TestParamInfo<JoinPhantom::ParamType>& info) {
    return vitest::TriangulationName(std::get<0>(info.param)) + (std::get<1>(info.param) ? "Capped" : "Open") +
      std::to_string(static_cast<int>(std::get<2>(info.param)));
  });

// A hostile case ends in a valid union or in one error sentence.
void ExpectUnionOrError(const JoinCase& c, const char* expectedError = nullptr)
{
  const Joined joined = Join(c);
  if (!joined.Surface.Error.empty())
  {
    std::cout << c.Name << ": " << joined.Surface.Error << "\n";
    EXPECT_EQ(joined.Surface.Error.find('.'), joined.Surface.Error.size() - 1) << "one sentence";
    if (expectedError)
    {
      EXPECT_NE(joined.Surface.Error.find(expectedError), std::string::npos) << joined.Surface.Error;
    }
    return;
  }
  EXPECT_EQ(expectedError, nullptr) << c.Name << " joined where it should not";
  ExpectValidUnion(c, joined);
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
    ExpectValidUnion(c, Join(c));
  }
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
