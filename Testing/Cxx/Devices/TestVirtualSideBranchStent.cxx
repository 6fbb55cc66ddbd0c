// vtkVirtualSideBranchStent and its core (viSideBranchStent) on the
// CoronaryStenosis and CoronaryTree phantoms (both triangulations, open and
// capped, two seeds) and on the real abdominal (an iliac as the side
// branch) and thoracic aortas (a supra-aortic branch): one clean manifold,
// the openings and every vertex away from the transitions and the junction
// bit for bit, both stents round at their radii, a junction of at least 15
// degrees, Nef and corefinement giving the same union, a TetGen volume mesh
// when capped; and one error sentence with an empty output for each bad
// input.
#include "viCenterlineGeometry.h"
#include "viConventions.h"
#include "viDefaultLocations.h"
#include "viSideBranchStent.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualSideBranchStent.h>

#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

namespace
{
using vi::Point3;
using vitest::CellPoints;
using vitest::PointOf;
using vitest::SameBits;

struct SideCase
{
  std::string Name; // also TetGen's scratch directory
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerlines; // null: computed
  bool Capped = false;
  // Unset (all equal): the defaults (landmarks, or the centerline's).
  Point3 Proximal = Point3::Zero(), Distal = Point3::Zero(), Side = Point3::Zero();
  double StentRadius = 0.0, SideBranchRadius = 0.0;
};

struct FilterRun
{
  std::vector<std::string> Errors;
  vtkSmartPointer<vtkPolyData> Output;
};

FilterRun RunFilter(const SideCase& c, int method = vtkVirtualSideBranchStent::COREFINEMENT)
{
  vtkNew<vtkVirtualSideBranchStent> stent;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(stent);
  stent->SetInputData(c.Surface);
  if (c.Centerlines)
  {
    stent->SetCenterlineData(c.Centerlines);
  }
  stent->SetProximalPoint(c.Proximal.data());
  stent->SetDistalPoint(c.Distal.data());
  stent->SetSideBranchPoint(c.Side.data());
  stent->SetStentRadius(c.StentRadius);
  stent->SetSideBranchRadius(c.SideBranchRadius);
  stent->SetBooleanMethod(method);
  stent->Update();
  return { messages->Errors, vitest::Copy(stent->GetOutput()) };
}

vtkSmartPointer<vtkPolyData> CenterlinesOf(const SideCase& c)
{
  if (c.Centerlines)
  {
    return c.Centerlines;
  }
  vtkNew<vtkVesselCenterline> compute;
  compute->SetInputData(c.Surface);
  compute->Update();
  return vitest::Copy(compute->GetOutput());
}

// The core on the case, with the points the filter takes.
vi::SideBranchStentResult RunCore(const SideCase& c, const vi::JoinParameters& join = {})
{
  const vtkSmartPointer<vtkPolyData> centerlines = CenterlinesOf(c);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(centerlines);
  vi::SideBranchStentParameters parameters;
  parameters.ProximalPoint = c.Proximal;
  parameters.DistalPoint = c.Distal;
  parameters.SideBranchPoint = c.Side;
  parameters.StentRadius = c.StentRadius;
  parameters.SideBranchRadius = c.SideBranchRadius;
  parameters.Join = join;
  const vi::TriangleSurface surface = vi::ToTriangleSurface(c.Surface);
  if (c.Proximal == c.Distal && c.Distal == c.Side)
  {
    // As the filter does.
    return vi::PlaceSideBranchStentAtFirstOf(
      surface, paths, vi::DefaultSideBranchPlacements({ c.Surface, centerlines }, paths), parameters);
  }
  return vi::PlaceSideBranchStent(surface, paths, parameters);
}


// |distance from the axis - radius| / radius for a point of a tube whose
// radius runs linearly from `r0` to `r1` along the axis.
double OffRadius(const std::vector<Point3>& axis, double r0, double r1, const Point3& p)
{
  const vi::PolylineLocation at = vi::ClosestPointOnPolyline(axis, p);
  const double length = vi::ArcLengths(axis).back();
  const double radius = r0 + (r1 - r0) * at.Abscissa / length;
  return std::abs(at.Distance - radius) / radius;
}

struct Measured
{
  double JunctionAngle = 180.0;
  double WorstRoundness = 0.0;
  vtkIdType JunctionCells = 0;
};

// Every promise of the issue on one result.
Measured ExpectEveryPromiseKept(const SideCase& c)
{
  SCOPED_TRACE(c.Name);
  Measured measured;
  const FilterRun run = RunFilter(c);
  EXPECT_TRUE(run.Errors.empty()) << run.Errors.front();
  if (!run.Errors.empty())
  {
    return measured;
  }
  vtkPolyData* input = c.Surface;
  vtkPolyData* output = run.Output;
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(input, output);

  const vi::SideBranchStentResult stent = RunCore(c);
  EXPECT_TRUE(stent.Error.empty()) << stent.Error;
  if (!stent.Error.empty())
  {
    return measured;
  }
  EXPECT_EQ(stent.Triangles.size(), static_cast<std::size_t>(output->GetNumberOfCells()));
  auto* pointIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
  auto* region = vtkUnsignedCharArray::SafeDownCast(output->GetCellData()->GetArray("InterventionRegion"));
  EXPECT_TRUE(pointIds && region);
  if (!pointIds || !region)
  {
    return measured;
  }

  // The junction: where its triangles' vertices are; and the minimum
  // angle there.
  std::vector<Point3> junction;
  std::vector<char> onJunction(output->GetNumberOfPoints(), 0), onDevice(output->GetNumberOfPoints(), 0);
  vtkIdType counts[5] = { 0, 0, 0, 0, 0 };
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    const int value = region->GetValue(cell);
    EXPECT_LE(value, 4);
    if (value > 4)
    {
      return measured;
    }
    ++counts[value];
    const auto ids = CellPoints(output, cell);
    if (value == vi::RegionValue(vi::Region::Junction))
    {
      measured.JunctionAngle = std::min(
        measured.JunctionAngle, vitest::MinimumAngle(PointOf(output, ids[0]), PointOf(output, ids[1]), PointOf(output, ids[2])));
      for (vtkIdType v : ids)
      {
        onJunction[v] = 1;
        junction.push_back(PointOf(output, v));
      }
    }
    if (value == vi::RegionValue(vi::Region::Device))
    {
      for (vtkIdType v : ids)
      {
        onDevice[v] = 1;
      }
    }
  }
  measured.JunctionCells = counts[4];
  EXPECT_GT(counts[0], 0);
  EXPECT_GT(counts[1], 0);
  EXPECT_GT(counts[2], 0);
  EXPECT_GT(counts[4], 0);
  EXPECT_GE(measured.JunctionAngle, 15.0);

  // Every input vertex that no morph moved and that lies farther than two
  // side-branch radii from the junction keeps its bits.
  std::vector<char> moved(stent.Points.size(), 0);
  for (vtkIdType v : stent.TransitionPoints)
  {
    moved[v] = 1;
  }
  const double reach = 2.0 * stent.SideBranchRadius;
  vtkIdType far = 0;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = pointIds->GetValue(v);
    if (original < 0 || moved[original])
    {
      continue;
    }
    const Point3 p = PointOf(output, v);
    const bool near = std::any_of(junction.begin(), junction.end(), [&](const Point3& q) { return (p - q).norm() <= reach; });
    if (!near)
    {
      ++far;
      EXPECT_TRUE(SameBits(p, PointOf(input, original))) << "vertex " << original << " moved";
    }
  }
  EXPECT_GT(far, input->GetNumberOfPoints() / 4);

  // Both stents round: each device vertex off the junction at its radius
  // from one of the two axes, within 1 %.
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    if (!onDevice[v] || onJunction[v] || pointIds->GetValue(v) >= 0)
    {
      continue;
    }
    const Point3 p = PointOf(output, v);
    const double off = std::min(OffRadius(stent.MainAxis, stent.ProximalRadius, stent.DistalRadius, p),
      OffRadius(stent.BranchAxis, stent.SideBranchRadius, stent.SideBranchRadius, p));
    measured.WorstRoundness = std::max(measured.WorstRoundness, off);
  }
  EXPECT_LT(measured.WorstRoundness, 0.01);
  if (c.StentRadius > 0.0)
  {
    EXPECT_DOUBLE_EQ(stent.ProximalRadius, c.StentRadius);
    EXPECT_DOUBLE_EQ(stent.DistalRadius, c.StentRadius);
  }
  if (c.SideBranchRadius > 0.0)
  {
    EXPECT_DOUBLE_EQ(stent.SideBranchRadius, c.SideBranchRadius);
  }
  // The side stent ends inside the main one.
  const vi::PolylineLocation end = vi::ClosestPointOnPolyline(stent.MainAxis, stent.BranchEnd);
  EXPECT_LT(end.Distance + stent.SideBranchRadius, std::max(stent.ProximalRadius, stent.DistalRadius));

  std::cout << c.Name << ": " << output->GetNumberOfCells() << " triangles (" << counts[2] << " device, " << counts[4]
            << " junction), junction angle " << measured.JunctionAngle << " deg, roundness "
            << measured.WorstRoundness << ", radii " << stent.ProximalRadius << " / " << stent.DistalRadius << " / "
            << stent.SideBranchRadius << ", perturbations " << stent.Perturbations << "\n";
  if (c.Capped)
  {
    EXPECT_TRUE(vitest::TetGenMeshes(output, c.Name)) << "TetGen failed";
  }
  return measured;
}

SideCase PhantomCase(int model, int triangulation, bool capped, int seed)
{
  vitest::PhantomMesh mesh;
  mesh.Triangulation = triangulation;
  mesh.Capped = capped;
  const vitest::Phantom phantom = vitest::MakePhantom(model, 1.0, seed, 1.0, mesh);
  SideCase c;
  c.Name = vitest::ModelName(model) + vitest::TriangulationName(triangulation) + (capped ? "Capped" : "Open") + "Seed" +
    std::to_string(seed);
  c.Surface = phantom.Surface;
  c.Centerlines = phantom.Centerlines;
  c.Capped = capped;
  return c;
}

// One error sentence naming `word`, and an empty output.
void ExpectRefused(const SideCase& c, const std::string& word)
{
  SCOPED_TRACE(c.Name);
  const FilterRun run = RunFilter(c);
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors[0].find(word), std::string::npos) << run.Errors[0];
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(run.Output->GetNumberOfCells(), 0);
}

class SideBranchPhantom : public testing::TestWithParam<std::tuple<int, int, bool, int>>
{
};

TEST_P(SideBranchPhantom, KeepsEveryPromise)
{
  const auto [model, triangulation, capped, seed] = GetParam();
  ExpectEveryPromiseKept(PhantomCase(model, triangulation, capped, seed));
}

INSTANTIATE_TEST_SUITE_P(Coronary, SideBranchPhantom,
  testing::Combine(testing::Values(vtkVesselPhantomSource::CORONARY_STENOSIS, vtkVesselPhantomSource::CORONARY_TREE),
    testing::Range(0, vitest::NumberOfPhantomTriangulations), testing::Bool(), testing::Values(0, 1)),
  [](const testing::TestParamInfo<SideBranchPhantom::ParamType>& info) {
    return vitest::ModelName(std::get<0>(info.param)) + vitest::TriangulationName(std::get<1>(info.param)) +
      (std::get<2>(info.param) ? "Capped" : "Open") + "Seed" + std::to_string(std::get<3>(info.param));
  });

// Nef and corefinement, the junction left as the boolean made it, give the
// same union: volumes within 1e-6, vertices within 1e-6 of the model's
// size of the other surface.
class NefAgainstCorefinementInTheStent : public testing::TestWithParam<int>
{
};

TEST_P(NefAgainstCorefinementInTheStent, GiveTheSameUnion)
{
  const SideCase c = PhantomCase(vtkVesselPhantomSource::CORONARY_STENOSIS, GetParam(), true, 0);
  vi::JoinParameters join;
  join.CleanJunction = false;
  const vi::SideBranchStentResult corefined = RunCore(c, join);
  join.Method = vi::BooleanMethod::Nef;
  const vi::SideBranchStentResult nef = RunCore(c, join);
  ASSERT_TRUE(corefined.Error.empty()) << corefined.Error;
  ASSERT_TRUE(nef.Error.empty()) << nef.Error;
  const vtkSmartPointer<vtkPolyData> a =
    vi::MakeSurfacePart(c.Surface, corefined, std::vector<char>(corefined.Triangles.size(), 1));
  const vtkSmartPointer<vtkPolyData> b = vi::MakeSurfacePart(c.Surface, nef, std::vector<char>(nef.Triangles.size(), 1));
  const double volume = vitest::EnclosedVolume(a), nefVolume = vitest::EnclosedVolume(b);
  const double size = vitest::ModelSize(c.Surface);
  const double hausdorff = vitest::VertexHausdorff(a, b);
  std::cout << c.Name << ": volumes " << volume << " and " << nefVolume << " (relative difference "
            << std::abs(volume - nefVolume) / volume << "), Hausdorff " << hausdorff / size << " of the model\n";
  EXPECT_LT(std::abs(volume - nefVolume), 1e-6 * volume);
  EXPECT_LT(hausdorff, 1e-6 * size);
}

INSTANTIATE_TEST_SUITE_P(CoronaryStenosisCapped, NefAgainstCorefinementInTheStent,
  testing::Range(0, vitest::NumberOfPhantomTriangulations),
  [](const testing::TestParamInfo<int>& info) { return vitest::TriangulationName(info.param); });

TEST(VirtualSideBranchStent, TheFilterWithNefKeepsEveryPromiseToo)
{
  SideCase c = PhantomCase(vtkVesselPhantomSource::CORONARY_STENOSIS, 0, false, 0);
  const FilterRun run = RunFilter(c, vtkVirtualSideBranchStent::NEF);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  vitest::ExpectOneCleanManifold(run.Output);
  vitest::ExpectOpeningsKept(c.Surface, run.Output);
}

TEST(VirtualSideBranchStent, GivenRadiiAreTheStents)
{
  SideCase c = PhantomCase(vtkVesselPhantomSource::CORONARY_STENOSIS, 0, false, 0);
  c.Name += "Radii";
  c.StentRadius = 1.5;
  c.SideBranchRadius = 0.9;
  ExpectEveryPromiseKept(c);
}

TEST(VirtualSideBranchStent, ComputesACenterlineWhenNoneIsConnected)
{
  SideCase c = PhantomCase(vtkVesselPhantomSource::CORONARY_STENOSIS, 1, false, 0);
  c.Name += "OwnCenterline";
  c.Centerlines = nullptr;
  ExpectEveryPromiseKept(c);
}

// A coronary tree with its own centerline computed, as a user connects
// one: the paths share their trunks and every bifurcation offers itself
// once per pair of paths, the left main's nearly equal children first; the
// defaults must still find a placement that gives a stent. The lofted
// meshing kinks the computed centerline at the left main's bifurcation.
class SideBranchTreeAtTheDefaults : public testing::TestWithParam<std::tuple<int, bool>>
{
};

TEST_P(SideBranchTreeAtTheDefaults, KeepsEveryPromise)
{
  const auto [triangulation, capped] = GetParam();
  SideCase c = PhantomCase(vtkVesselPhantomSource::CORONARY_TREE, triangulation, capped, 0);
  c.Name += "OwnCenterline";
  c.Centerlines = nullptr;
  const Measured measured = ExpectEveryPromiseKept(c);
  EXPECT_GT(measured.JunctionCells, 0);
}

INSTANTIATE_TEST_SUITE_P(CoronaryTree, SideBranchTreeAtTheDefaults,
  testing::Combine(testing::Range(0, vitest::NumberOfPhantomTriangulations), testing::Bool()),
  [](const testing::TestParamInfo<SideBranchTreeAtTheDefaults::ParamType>& info) {
    return vitest::TriangulationName(std::get<0>(info.param)) + (std::get<1>(info.param) ? "Capped" : "Open");
  });

TEST(VirtualSideBranchStent, ReportsTheLandmarksAsDefaults)
{
  const SideCase c = PhantomCase(vtkVesselPhantomSource::CORONARY_STENOSIS, 0, false, 0);
  vtkNew<vtkVirtualSideBranchStent> stent;
  stent->SetInputData(c.Surface);
  stent->SetCenterlineData(c.Centerlines);
  stent->UpdateInformation();
  const Point3 side = vitest::Landmark(c.Surface, "SideBranchPoint");
  EXPECT_TRUE(SameBits(Point3(stent->GetDefaultSideBranchPoint()), side));
  stent->Update();
  EXPECT_GT(stent->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_GT(stent->GetNumberOfJunctionTriangles(), 0);
  EXPECT_TRUE(SameBits(Point3(stent->GetDefaultProximalPoint()), vitest::Landmark(c.Surface, "ProximalPoint")));
}

TEST(VirtualSideBranchStent, BadInputGivesOneErrorAndAnEmptyOutput)
{
  const SideCase base = PhantomCase(vtkVesselPhantomSource::CORONARY_STENOSIS, 0, false, 0);
  const Point3 proximal = vitest::Landmark(base.Surface, "ProximalPoint");
  const Point3 distal = vitest::Landmark(base.Surface, "DistalPoint");
  const Point3 side = vitest::Landmark(base.Surface, "SideBranchPoint");
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(base.Centerlines);
  auto with = [&](const std::string& name, const Point3& p, const Point3& d, const Point3& s) {
    SideCase c = base;
    c.Name = name;
    c.Proximal = p;
    c.Distal = d;
    c.Side = s;
    return c;
  };
  ExpectRefused(with("FarProximal", proximal + Point3(0, 0, 50), distal, side), "ProximalPoint");
  ExpectRefused(with("FarSide", proximal, distal, side + Point3(0, 0, 50)), "SideBranchPoint");
  // SideBranchPoint on the main vessel.
  ExpectRefused(with("SideOnMain", proximal, distal, vitest::Landmark(base.Surface, "LesionPoint")), "main vessel");
  // Both main points upstream of the ostium.
  const Point3 lesion = vitest::Landmark(base.Surface, "LesionPoint");
  ExpectRefused(with("OstiumOutside", proximal, lesion, side), "does not leave");
  // The side cut right at the main vessel's wall.
  const std::vector<Point3>& sidePath = paths[1].Points;
  const Point3 atOstium = vi::LocateAbscissa(sidePath, vi::ArcLengths(sidePath), 0.25 * 8.0).Point;
  ExpectRefused(with("SideAtTheWall", proximal, distal, atOstium), "SideBranchPoint");
  SideCase wide = with("WideSideStent", proximal, distal, side);
  wide.SideBranchRadius = 2.4;
  ExpectRefused(wide, "SideBranchRadius");
  SideCase nan = with("NaN", proximal, distal, Point3(std::nan(""), 0, 0));
  ExpectRefused(nan, "finite");
  // A tube has no side branch to place the points at.
  SideCase tube = PhantomCase(vtkVesselPhantomSource::TUBE, 0, false, 0);
  ExpectRefused(tube, "SideBranchPoint");
}

TEST(VirtualSideBranchStent, RealAbdominalAortaWithAnIliacAsTheSideBranch)
{
  for (bool capped : { false, true })
  {
    SideCase c;
    const vtkSmartPointer<vtkPolyData> open = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
    c.Surface = capped ? vitest::FillHoles(open) : open;
    c.Capped = capped;
    c.Name = std::string("RealAbdominalAorta") + (capped ? "Capped" : "Open");
    const Measured measured = ExpectEveryPromiseKept(c);
    EXPECT_GT(measured.JunctionCells, 0);
  }
}

// The supra-aortic branches leave the arch about two aortic radii apart:
// the default placements with roomy margins fail there (their cuts reach
// the next branch's ostium), and a tighter one succeeds.
TEST(VirtualSideBranchStent, RealThoracicAortaAtTheDefaults)
{
  SideCase c;
  c.Surface = vitest::ReadTestSurface("thoracic_aorta_arch.vtp");
  c.Name = "RealThoracicAortaDefaults";
  c.Centerlines = CenterlinesOf(c);
  const Measured measured = ExpectEveryPromiseKept(c);
  EXPECT_GT(measured.JunctionCells, 0);
}

// Capped by a hole filler, the same aorta's computed centerline differs:
// the first placements of the roomiest margin fail (the side device does
// not fit, the cuts reach the next ostium), and a later one of the same
// margin, into a supra-aortic branch's own child, succeeds.
TEST(VirtualSideBranchStent, RealThoracicAortaCappedAtTheDefaults)
{
  SideCase c;
  c.Surface = vitest::FillHoles(vitest::ReadTestSurface("thoracic_aorta_arch.vtp"));
  c.Capped = true;
  c.Name = "RealThoracicAortaCappedDefaults";
  c.Centerlines = CenterlinesOf(c);
  const Measured measured = ExpectEveryPromiseKept(c);
  EXPECT_GT(measured.JunctionCells, 0);
}

// The points placed as a user would: the main stent from the descending
// aorta to just short of the left carotid artery, the side stent into the
// left subclavian artery, the branch nearest the descending aorta.
TEST(VirtualSideBranchStent, RealThoracicAortaWithASupraAorticBranch)
{
  SideCase c;
  c.Surface = vitest::ReadTestSurface("thoracic_aorta_arch.vtp");
  c.Name = "RealThoracicAorta";
  c.Centerlines = CenterlinesOf(c);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(c.Centerlines);
  // The aorta: the path that ends widest (at the aortic root).
  std::size_t aorta = 0;
  for (std::size_t p = 1; p < paths.size(); ++p)
  {
    if (paths[p].Radii.back() > paths[aorta].Radii.back())
    {
      aorta = p;
    }
  }
  // Where each other path leaves the aorta's lumen, along both.
  const std::vector<double> arcAorta = vi::ArcLengths(paths[aorta].Points);
  double firstExit = 1e300, exitOnSide = 0.0;
  std::size_t side = aorta;
  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    const std::vector<double> arc = vi::ArcLengths(paths[p].Points);
    for (std::size_t k = 0; p != aorta && k < paths[p].Points.size(); ++k)
    {
      const vi::PolylineLocation at = vi::ClosestPointOnPolyline(paths[aorta].Points, paths[p].Points[k]);
      if (at.Distance > vi::InterpolateAt(paths[aorta].Radii, at))
      {
        if (at.Abscissa < firstExit)
        {
          firstExit = at.Abscissa;
          exitOnSide = arc[k];
          side = p;
        }
        break;
      }
    }
  }
  ASSERT_NE(side, aorta);
  c.Proximal = vi::LocateAbscissa(paths[aorta].Points, arcAorta, firstExit - 30.0).Point;
  c.Distal = vi::LocateAbscissa(paths[aorta].Points, arcAorta, firstExit + 10.0).Point;
  c.Side = vi::LocateAbscissa(paths[side].Points, vi::ArcLengths(paths[side].Points), exitOnSide + 15.0).Point;
  const Measured measured = ExpectEveryPromiseKept(c);
  EXPECT_GT(measured.JunctionCells, 0);
}

} // namespace
