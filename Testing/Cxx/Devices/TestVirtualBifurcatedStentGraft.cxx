// vtkVirtualBifurcatedStentGraft and its core (viBifurcatedStentGraft) on
// the AbdominalAneurysm phantom at its landmarks (both triangulations, open
// and capped, two seeds, in mm and in cm) and on the real abdominal aorta:
// one clean manifold, the openings and every vertex outside the edited
// region bit for bit, the aneurysm sac gone, new triangles of at least 20
// degrees with edges 0.5-2 times the contours', a TetGen volume mesh when
// capped; and one error sentence with an empty output for each bad input.
#include "StentChecks.h"
#include "viBifurcatedStentGraft.h"
#include "viCenterlineGeometry.h"
#include "viDefaultLocations.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualBifurcatedStentGraft.h>

#include <vtkCellData.h>
#include <vtkIdList.h>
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
using vitest::CellPoints;
using vitest::Landmark;
using vitest::PointOf;
using vitest::SameBits;

struct GraftCase
{
  std::string Name; // also TetGen's scratch directory
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerlines; // null: the filter computes one
  bool Capped = false;
  // Unset (all zero): the filter takes the landmarks.
  vi::Point3 Proximal = vi::Point3::Zero(), Distal1 = vi::Point3::Zero(), Distal2 = vi::Point3::Zero();
  double LimbRadius1 = 0.0, LimbRadius2 = 0.0;
  double BisectionPosition = 0.5;
  // The limbs too short for a free stretch, held to the Y's angle just
  // past the septum; or their children's centres within a limb radius of
  // the limbs' clearance from the plane between them, where they are not.
  bool ShortLimbs = false, ChildrenNearTheSeptum = false;
};

struct GraftRun
{
  std::vector<std::string> Errors;
  vtkSmartPointer<vtkPolyData> Output;
};

GraftRun RunFilter(const GraftCase& c)
{
  vtkNew<vtkVirtualBifurcatedStentGraft> graft;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(graft);
  graft->SetInputData(c.Surface);
  if (c.Centerlines)
  {
    graft->SetCenterlineData(c.Centerlines);
  }
  graft->SetProximalPoint(c.Proximal.data());
  graft->SetDistalPoint1(c.Distal1.data());
  graft->SetDistalPoint2(c.Distal2.data());
  graft->SetLimbRadius1(c.LimbRadius1);
  graft->SetLimbRadius2(c.LimbRadius2);
  graft->SetBisectionPosition(c.BisectionPosition);
  graft->Update();
  return { messages->Errors, vitest::Copy(graft->GetOutput()) };
}

GraftCase PhantomCase(int triangulation, bool capped, int seed, double unitScale)
{
  vitest::PhantomMesh mesh;
  mesh.Triangulation = triangulation;
  mesh.Capped = capped;
  const vitest::Phantom phantom =
    vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM, 1.0, seed, unitScale, mesh);
  GraftCase c;
  c.Name = "AbdominalAneurysm" + vitest::TriangulationName(triangulation) + (capped ? "Capped" : "Open") + "Seed" +
    std::to_string(seed) + "Scale" + std::to_string(static_cast<int>(unitScale));
  c.Surface = phantom.Surface;
  c.Centerlines = phantom.Centerlines;
  c.Capped = capped;
  return c;
}


// Between the cuts: in front of all three planes, seen from the removed
// part. Farther from the device centerline than `limit` there.
std::size_t CountFarBetweenCuts(const vi::BifurcatedStentGraftResult& graft, const std::vector<vi::Point3>& points,
  double limit)
{
  std::size_t far = 0;
  for (const vi::Point3& p : points)
  {
    bool between = true;
    for (int c = 0; c < 3; ++c)
    {
      between = between && graft.CutNormals[c].dot(p - graft.CutPoints[c]) > 0.0;
    }
    if (!between)
    {
      continue;
    }
    const double distance = std::min(vi::ClosestPointOnPolyline(graft.Device.Paths[0], p).Distance,
      vi::ClosestPointOnPolyline(graft.Device.Paths[1], p).Distance);
    far += distance > limit;
  }
  return far;
}

std::vector<vi::Point3> PointsOf(vtkPolyData* data)
{
  std::vector<vi::Point3> points;
  for (vtkIdType v = 0; v < data->GetNumberOfPoints(); ++v)
  {
    points.push_back(PointOf(data, v));
  }
  return points;
}

// Every promise on one case, at the landmarks (or the case's points).
void ExpectEveryPromiseKept(const GraftCase& c)
{
  SCOPED_TRACE(c.Name);
  const GraftRun run = RunFilter(c);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  vtkPolyData* input = c.Surface;
  vtkPolyData* output = run.Output;
  ASSERT_GT(output->GetNumberOfCells(), 0);

  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(input, output);

  // Outside the edited region (vertices all of whose cells are untouched
  // wall) bit for bit; and that region is most of the surface.
  auto* pointIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
  auto* cellIds = vtkIdTypeArray::SafeDownCast(output->GetCellData()->GetArray("vtkOriginalCellIds"));
  auto* region = vtkUnsignedCharArray::SafeDownCast(output->GetCellData()->GetArray("InterventionRegion"));
  ASSERT_TRUE(pointIds && cellIds && region);
  output->BuildLinks();
  vtkNew<vtkIdList> cells;
  vtkIdType untouched = 0;
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    output->GetPointCells(v, cells);
    bool edited = false;
    for (vtkIdType k = 0; k < cells->GetNumberOfIds(); ++k)
    {
      edited = edited || region->GetValue(cells->GetId(k)) != 0;
    }
    if (!edited)
    {
      ++untouched;
      ASSERT_GE(pointIds->GetValue(v), 0);
      EXPECT_TRUE(SameBits(PointOf(output, v), PointOf(input, pointIds->GetValue(v)))) << "vertex " << v << " moved";
    }
  }
  EXPECT_GT(untouched, input->GetNumberOfPoints() / 10);

  // New triangles are the device's, of at least 20 degrees.
  double worstAngle = 180.0, shortest = 1e300, longest = 0.0;
  vtkIdType deviceCells = 0;
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    if (cellIds->GetValue(cell) >= 0)
    {
      EXPECT_NE(region->GetValue(cell), 2);
      continue;
    }
    ++deviceCells;
    EXPECT_EQ(region->GetValue(cell), 2);
    const auto ids = CellPoints(output, cell);
    const vi::Point3 a = PointOf(output, ids[0]), b = PointOf(output, ids[1]), d = PointOf(output, ids[2]);
    worstAngle = std::min(worstAngle, vitest::MinimumAngle(a, b, d));
    for (double length : { (a - b).norm(), (b - d).norm(), (d - a).norm() })
    {
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
    }
  }
  EXPECT_GT(deviceCells, 0);
  EXPECT_GE(worstAngle, 20.0);

  // The sac is gone: between the cuts nothing is farther from the device
  // centerline than 1.3 device radii, where the input had plenty.
  vi::BifurcatedStentGraftParameters parameters;
  parameters.ProximalPoint = c.Proximal;
  parameters.DistalPoint1 = c.Distal1;
  parameters.DistalPoint2 = c.Distal2;
  vtkSmartPointer<vtkPolyData> centerlines = c.Centerlines;
  if (!centerlines)
  {
    vtkNew<vtkVesselCenterline> compute;
    compute->SetInputData(input);
    compute->Update();
    centerlines = compute->GetOutput();
  }
  if (c.Proximal == c.Distal1 && c.Distal1 == c.Distal2)
  {
    // What the filter took (the landmarks, or the centerline's defaults,
    // which DefaultsOnTheRealAortaAreWhereItsTestPutsThePoints checks).
    const auto defaults = vi::DefaultBifurcationPoints({ input, centerlines }, vi::ReadCenterlinePaths(centerlines));
    ASSERT_TRUE(defaults.has_value());
    parameters.ProximalPoint = (*defaults)[0];
    parameters.DistalPoint1 = (*defaults)[1];
    parameters.DistalPoint2 = (*defaults)[2];
  }
  parameters.LimbRadius1 = c.LimbRadius1;
  parameters.LimbRadius2 = c.LimbRadius2;
  parameters.BisectionPosition = c.BisectionPosition;
  const vi::BifurcatedStentGraftResult graft =
    vi::PlaceBifurcatedStentGraft(vi::ToTriangleSurface(input), vi::ReadCenterlinePaths(centerlines), parameters);
  ASSERT_TRUE(graft.Error.empty()) << graft.Error;
  EXPECT_EQ(graft.Triangles.size(), static_cast<std::size_t>(output->GetNumberOfCells()));
  // Every input vertex the morphs did not move keeps its bits, and every
  // one they moved lies on a transition or device cell.
  std::vector<char> moved(graft.Points.size(), 0);
  for (vtkIdType v : graft.TransitionPoints)
  {
    moved[v] = 1;
  }
  vtkIdType transitionCells = 0;
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    transitionCells += region->GetValue(cell) == 1;
  }
  EXPECT_GT(transitionCells, 0);
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = pointIds->GetValue(v);
    if (original < 0)
    {
      continue;
    }
    if (!moved[original])
    {
      EXPECT_TRUE(SameBits(PointOf(output, v), PointOf(input, original))) << "unmoved vertex " << original;
      continue;
    }
    output->GetPointCells(v, cells);
    bool edited = false;
    for (vtkIdType k = 0; k < cells->GetNumberOfIds(); ++k)
    {
      edited = edited || region->GetValue(cells->GetId(k)) != 0;
    }
    EXPECT_TRUE(edited) << "moved vertex " << original << " on untouched cells only";
  }

  // Device edges from half the finest contour's mean edge to twice the
  // patient's next to the device (the transitions' mean edge) or the
  // coarsest contour's, whichever is longer: a plane's section has about
  // 1.7 vertices per wall edge, so the contours alone would ask the device
  // for edges finer than the wall it continues (as the bisection's test).
  double transitionEdge = 0.0;
  int transitionEdges = 0;
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    if (region->GetValue(cell) == 1)
    {
      const auto ids = CellPoints(output, cell);
      for (int k = 0; k < 3; ++k)
      {
        transitionEdge += (PointOf(output, ids[k]) - PointOf(output, ids[(k + 1) % 3])).norm();
        ++transitionEdges;
      }
    }
  }
  ASSERT_GT(transitionEdges, 0);
  transitionEdge /= transitionEdges;
  double finest = 1e300, coarsest = 0.0;
  for (const std::vector<vtkIdType>& contour : graft.Contours)
  {
    double sum = 0.0;
    for (std::size_t k = 0; k < contour.size(); ++k)
    {
      sum += (graft.Points[contour[k]] - graft.Points[contour[(k + 1) % contour.size()]]).norm();
    }
    finest = std::min(finest, sum / static_cast<double>(contour.size()));
    coarsest = std::max(coarsest, sum / static_cast<double>(contour.size()));
  }
  EXPECT_GE(shortest, 0.5 * finest);
  EXPECT_LE(longest, 2.0 * std::max(coarsest, transitionEdge));
  const double deviceRadius = std::max({ graft.MainRadius, graft.LimbRadii[0], graft.LimbRadii[1] });
  EXPECT_EQ(CountFarBetweenCuts(graft, PointsOf(output), 1.3 * deviceRadius), 0u);
  const std::size_t sacBefore = CountFarBetweenCuts(graft, PointsOf(input), 1.3 * deviceRadius);
  if (vi::ReadLandmark(input, "LesionPoint"))
  {
    EXPECT_GT(sacBefore, 100u) << "the phantom's aneurysm, between the cuts, bulges beyond 1.3 device radii";
  }
  // The limbs at the device centerline's angle, measured as the
  // bisection's test measures it (vitest::MeasureLimbAngles), within a
  // degree; on the phantom with the septum halfway the limbs (about 80
  // long) run free over a few rings. Short limbs (the septum at 0.7) part
  // at the Y's angle just past the septum instead, two to three and a half
  // limb radii past it (vitest::MeasureLimbPartingAngles), within 2
  // degrees or a tenth of it, as the bisection's test holds them. On the
  // real aorta (cut two radii into the iliacs) the children stand within a
  // limb radius of the limbs' clearance; the device centerline's limbs
  // start where the device's do, beside the septum (its trunk is the
  // computed centerline, BisectionParameters::Trunk), and the device parts
  // at their angle there too: 20.22 degrees against 20.25 at the test's
  // points, 24.22 against 24.32 at the defaults (before, with the Y's limbs
  // from its branch point, 20.1 against 43.7 and 36.5 against 53.9).
  const vitest::LimbAngles limbs = vitest::MeasureLimbAngles(graft.Device);
  if (vi::ReadLandmark(input, "LesionPoint") && !c.ShortLimbs)
  {
    EXPECT_GE(std::min(limbs.Rings[0], limbs.Rings[1]), 2u) << "no free stretch on a limb";
  }
  if (std::min(limbs.Rings[0], limbs.Rings[1]) >= 2)
  {
    EXPECT_NEAR(limbs.Device, limbs.Centerline, 1.0);
  }
  const vitest::LimbAngles parting = vitest::MeasureLimbPartingAngles(graft.Device);
  const vitest::LimbAngles ends = vitest::MeasureLimbEndAngles(graft.Device);
  if (c.ShortLimbs || c.ChildrenNearTheSeptum)
  {
    ASSERT_GE(std::min(parting.Rings[0], parting.Rings[1]), 2u) << "no rings two limb radii past the septum";
  }
  if (c.ShortLimbs || c.ChildrenNearTheSeptum)
  {
    EXPECT_GT(parting.Centerline, 5.0);
    EXPECT_NEAR(parting.Device, parting.Centerline, std::max(2.0, 0.1 * parting.Centerline));
  }
  std::cout << c.Name << ": past the septum the limbs part at " << parting.Device << " degrees, the Y at "
            << parting.Centerline << " (rings " << parting.Rings[0] << "+" << parting.Rings[1]
            << "), at the children's contours " << ends.Device << " against " << ends.Centerline << "\n";
  std::cout << c.Name << ": limbs part at " << limbs.Device << " degrees, the device centerline's at "
            << limbs.Centerline << " (rings fitted " << limbs.Rings[0] << "+" << limbs.Rings[1] << ")\n";
  std::cout << c.Name << ": " << output->GetNumberOfCells() << " triangles, " << deviceCells
            << " device, worst angle " << worstAngle << " deg, radii " << graft.MainRadius << " / "
            << graft.LimbRadii[0] << " / " << graft.LimbRadii[1] << ", input vertices in the sac " << sacBefore
            << ", device edges " << shortest / finest << " of the finest contour's mean edge to "
            << longest / std::max(coarsest, transitionEdge) << " of the coarsest's or the transitions' (contours "
            << finest << "-" << coarsest << ", transitions " << transitionEdge << ")\n";

  if (c.Capped)
  {
    EXPECT_TRUE(vitest::TetGenMeshes(output, c.Name)) << "TetGen failed";
  }
}

// The point `offset` along the path nearest to `point` (beyond it, or
// before it when negative).
vi::Point3 AlongPath(vtkPolyData* centerlines, const vi::Point3& point, double offset)
{
  const vi::CenterlineLocation at = vi::ProjectOntoCenterlines(vi::ReadCenterlinePaths(centerlines), point);
  const std::vector<vi::Point3> path = vi::ReadCenterlinePaths(centerlines)[at.Path].Points;
  return vi::LocateAbscissa(path, vi::ArcLengths(path), at.Location.Abscissa + offset).Point;
}

// One error sentence naming `word`, and an empty output.
void ExpectRefused(const GraftCase& c, const std::string& word)
{
  SCOPED_TRACE(c.Name);
  const GraftRun run = RunFilter(c);
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors.front().find(word), std::string::npos) << run.Errors.front();
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(run.Output->GetNumberOfCells(), 0);
  std::cout << c.Name << ": " << run.Errors.front() << "\n";
}

} // namespace

// (triangulation, capped, seed, unit scale)
class BifurcatedStentGraftOfPhantom : public ::testing::TestWithParam<std::tuple<int, bool, int, double>>
{
};

TEST_P(BifurcatedStentGraftOfPhantom, KeepsEveryPromise)
{
  const auto [triangulation, capped, seed, unitScale] = GetParam();
  ExpectEveryPromiseKept(PhantomCase(triangulation, capped, seed, unitScale));
}

INSTANTIATE_TEST_SUITE_P(AbdominalAneurysm, BifurcatedStentGraftOfPhantom,
  ::testing::Combine(::testing::Range(0, vitest::NumberOfPhantomTriangulations), ::testing::Bool(),
    ::testing::Values(0, 1), ::testing::Values(1.0, 10.0)),
  [](const auto& info) {
    return vitest::TriangulationName(std::get<0>(info.param)) + (std::get<1>(info.param) ? "Capped" : "Open") +
      "Seed" + std::to_string(std::get<2>(info.param)) + (std::get<3>(info.param) == 1.0 ? "Mm" : "Cm");
  });

TEST(VirtualBifurcatedStentGraft, ShortLimbsPartAtTheYsAngle)
{
  for (int triangulation = 0; triangulation < vitest::NumberOfPhantomTriangulations; ++triangulation)
  {
    GraftCase c = PhantomCase(triangulation, false, 0, 1.0);
    c.Name += "Septum0.7";
    c.BisectionPosition = 0.7;
    c.ShortLimbs = true;
    ExpectEveryPromiseKept(c);
  }
}

TEST(VirtualBifurcatedStentGraft, ComputesACenterlineWhenNoneIsConnected)
{
  GraftCase c = PhantomCase(vtkVesselPhantomSource::SEGMENTATION, false, 0, 1.0);
  c.Name += "Computed";
  c.Centerlines = nullptr;
  ExpectEveryPromiseKept(c);
}

TEST(VirtualBifurcatedStentGraft, ReportsTheLandmarksAsDefaults)
{
  const GraftCase c = PhantomCase(vtkVesselPhantomSource::SEGMENTATION, false, 0, 1.0);
  vtkNew<vtkVirtualBifurcatedStentGraft> graft;
  graft->SetInputData(c.Surface);
  graft->UpdateInformation();
  const char* names[3] = { "ProximalPoint", "DistalPoint1", "DistalPoint2" };
  double* reported[3] = { graft->GetDefaultProximalPoint(), graft->GetDefaultDistalPoint1(),
    graft->GetDefaultDistalPoint2() };
  for (int k = 0; k < 3; ++k)
  {
    const vi::Point3 landmark = Landmark(c.Surface, names[k]);
    EXPECT_TRUE(SameBits(vi::Point3(reported[k][0], reported[k][1], reported[k][2]), landmark)) << names[k];
  }
}

TEST(VirtualBifurcatedStentGraft, DistalPointsInEitherOrderGiveTheSameSurface)
{
  GraftCase c = PhantomCase(vtkVesselPhantomSource::SEGMENTATION, false, 0, 1.0);
  c.Proximal = Landmark(c.Surface, "ProximalPoint");
  c.Distal1 = Landmark(c.Surface, "DistalPoint2");
  c.Distal2 = Landmark(c.Surface, "DistalPoint1");
  const GraftRun swapped = RunFilter(c);
  ASSERT_TRUE(swapped.Errors.empty()) << swapped.Errors.front();
  std::swap(c.Distal1, c.Distal2);
  const GraftRun given = RunFilter(c);
  ASSERT_TRUE(given.Errors.empty()) << given.Errors.front();
  EXPECT_EQ(swapped.Output->GetNumberOfCells(), given.Output->GetNumberOfCells());
  EXPECT_EQ(swapped.Output->GetNumberOfPoints(), given.Output->GetNumberOfPoints());
}

TEST(VirtualBifurcatedStentGraft, BadInputGivesOneErrorAndAnEmptyOutput)
{
  const GraftCase phantom = PhantomCase(vtkVesselPhantomSource::SEGMENTATION, false, 0, 1.0);
  const vi::Point3 proximal = Landmark(phantom.Surface, "ProximalPoint");
  const vi::Point3 distal1 = Landmark(phantom.Surface, "DistalPoint1");
  const vi::Point3 distal2 = Landmark(phantom.Surface, "DistalPoint2");
  {
    GraftCase c = phantom;
    c.Name = "both distal points on the first iliac";
    c.Proximal = proximal;
    c.Distal1 = distal1;
    c.Distal2 = AlongPath(phantom.Centerlines, distal1, 15.0);
    ExpectRefused(c, "same child");
  }
  {
    GraftCase c = phantom;
    c.Name = "proximal point on the first iliac";
    c.Proximal = AlongPath(phantom.Centerlines, distal1, -25.0);
    c.Distal1 = distal1;
    c.Distal2 = distal2;
    ExpectRefused(c, "ProximalPoint lies below the bifurcation");
    c.Name = "proximal point on the second iliac";
    c.Proximal = AlongPath(phantom.Centerlines, distal2, -25.0);
    ExpectRefused(c, "ProximalPoint lies below the bifurcation");
  }
  {
    GraftCase c = phantom;
    c.Name = "limbs wider than their cuts are apart";
    c.Proximal = proximal;
    c.Distal1 = distal1;
    c.Distal2 = distal2;
    c.LimbRadius1 = c.LimbRadius2 = 13.0; // the iliacs' 5.5 at the cuts, within the radius check's 2.5 times
    ExpectRefused(c, "LimbRadius1 and LimbRadius2");
  }
  {
    // The Tube phantom has no landmarks of these names.
    const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
    GraftCase c;
    c.Name = "unset points on a tube";
    c.Surface = tube.Surface;
    c.Centerlines = tube.Centerlines;
    ExpectRefused(c, "unset");
  }
  {
    GraftCase c = phantom;
    c.Name = "a limb far wider than its iliac";
    c.Proximal = proximal;
    c.Distal1 = distal1;
    c.Distal2 = distal2;
    c.LimbRadius2 = 20.0;
    ExpectRefused(c, "LimbRadius2 20 is far from the vessel's radius");
  }
  {
    // The left main of the coronary tree divides into the LAD and the
    // circumflex at right angles.
    const vitest::Phantom tree = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_TREE);
    const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(tree.Centerlines);
    GraftCase c;
    c.Name = "left main to LAD and circumflex";
    c.Surface = tree.Surface;
    c.Centerlines = tree.Centerlines;
    c.Distal1 = Landmark(tree.Surface, "ProximalPoint"); // 8 into the LAD
    const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
    c.Proximal = vi::LocateAbscissa(paths[0].Points, arc, 4.0).Point; // in the 10 long left main
    double farthest = 0.0;
    for (const vi::CenterlinePath& path : paths)
    {
      const vi::Point3 p = vi::LocateAbscissa(path.Points, vi::ArcLengths(path.Points), 18.0).Point;
      if ((p - c.Distal1).norm() > farthest)
      {
        farthest = (p - c.Distal1).norm();
        c.Distal2 = p; // 8 into the circumflex
      }
    }
    ExpectRefused(c, "side-branch case");
  }
}

TEST(VirtualBifurcatedStentGraft, RealAbdominalAortaAboveAndBelowTheIliacBifurcation)
{
  GraftCase c;
  c.Name = "abdominal_aorta_open_ends";
  c.Surface = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
  vtkNew<vtkVesselCenterline> centerline;
  centerline->SetInputData(c.Surface);
  centerline->Update();
  c.Centerlines = vitest::Copy(centerline->GetOutput());
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(c.Centerlines);
  ASSERT_EQ(paths.size(), 2u);
  const double parting = vitest::PartingAbscissa(paths);
  const std::vector<double> arcA = vi::ArcLengths(paths[0].Points), arcB = vi::ArcLengths(paths[1].Points);
  const double radius = vi::InterpolateAt(paths[0].Radii, vi::LocateAbscissa(paths[0].Points, arcA, parting));
  // Six inscribed-sphere radii (at the parting) above where the paths part
  // and two into each iliac. (Within about four, where the aorta flares
  // into the crotch, the parent's transition folds or the device cuts
  // through it, or the body's triangles fall below 20 degrees.)
  c.Proximal = vi::LocateAbscissa(paths[0].Points, arcA, parting - 6.0 * radius).Point;
  c.Distal1 = vi::LocateAbscissa(paths[0].Points, arcA, parting + 2.0 * radius).Point;
  c.Distal2 = vi::LocateAbscissa(paths[1].Points, arcB, parting + 2.0 * radius).Point;
  c.ChildrenNearTheSeptum = true;
  std::cout << "real: paths part at " << parting << " of " << arcA.back() << " and " << arcB.back() << ", radius "
            << radius << "\n";
  ExpectEveryPromiseKept(c);

  // Unset, the points are placed about as above (where the paths part
  // depends, by a radius, on whose radius measures it): the proximal one
  // about six radii above the parting, the distal ones one on each iliac,
  // past the parting and within two radii of the points above.
  const auto defaults = vi::DefaultBifurcationPoints({ c.Surface, c.Centerlines }, paths);
  ASSERT_TRUE(defaults.has_value());
  const vi::CenterlineLocation on0 = vi::ProjectOntoCenterlines(paths, (*defaults)[0]);
  EXPECT_NEAR(parting - on0.Location.Abscissa, 6.0 * radius, 1.5 * radius);
  const vi::CenterlineLocation on1 = vi::ProjectOntoCenterlines(paths, (*defaults)[1]);
  const vi::CenterlineLocation on2 = vi::ProjectOntoCenterlines(paths, (*defaults)[2]);
  EXPECT_NE(on1.Path, on2.Path);
  EXPECT_GT(on1.Location.Abscissa, parting);
  EXPECT_GT(on2.Location.Abscissa, parting);
  EXPECT_LT(std::min(((*defaults)[1] - c.Distal1).norm(), ((*defaults)[1] - c.Distal2).norm()), 2.0 * radius);
  EXPECT_LT(std::min(((*defaults)[2] - c.Distal1).norm(), ((*defaults)[2] - c.Distal2).norm()), 2.0 * radius);
  c.Name += "Defaults";
  c.Proximal = c.Distal1 = c.Distal2 = vi::Point3::Zero();
  c.Centerlines = nullptr;
  ExpectEveryPromiseKept(c);
}

TEST(VirtualBifurcatedStentGraft, DefaultsOnTheCoronaryStenosisGiveAGraftOrNameTheSideBranchCase)
{
  // Two centerline paths, the main vessel and a side branch leaving it at
  // 60 degrees (63-65 between the paths at the default distal points, under
  // bisection's 75), and no other branch between the default points.
  // Before the parting was measured one way for the defaults and the
  // graft, every meshing refused with "Another branch leaves between
  // ProximalPoint and the distal points". The limb that turns into the side
  // branch folds at some placements and not at others a fraction of a
  // millimetre away, so either outcome is right: a sound graft, or the
  // sentence naming the side-branch case.
  for (int triangulation = 0; triangulation < vitest::NumberOfPhantomTriangulations; ++triangulation)
  {
    for (bool capped : { false, true })
    {
      vitest::PhantomMesh mesh;
      mesh.Triangulation = triangulation;
      mesh.Capped = capped;
      GraftCase c;
      c.Name = "CoronaryStenosis" + vitest::TriangulationName(triangulation) + (capped ? "Capped" : "Open");
      c.Surface = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, 1.0, 0, 1.0, mesh).Surface;
      SCOPED_TRACE(c.Name);
      const GraftRun run = RunFilter(c);
      if (!run.Errors.empty())
      {
        ASSERT_EQ(run.Errors.size(), 1u);
        EXPECT_NE(run.Errors.front().find("side-branch case of section 7 (vtkVirtualSideBranchStent"), std::string::npos)
          << run.Errors.front();
        EXPECT_EQ(run.Output->GetNumberOfCells(), 0);
        std::cout << c.Name << ": " << run.Errors.front() << "\n";
        continue;
      }
      vitest::ExpectOneCleanManifold(run.Output);
      vitest::ExpectOpeningsKept(c.Surface, run.Output);
      auto* region = vtkUnsignedCharArray::SafeDownCast(run.Output->GetCellData()->GetArray("InterventionRegion"));
      ASSERT_NE(region, nullptr);
      vtkIdType deviceCells = 0;
      for (vtkIdType cell = 0; cell < run.Output->GetNumberOfCells(); ++cell)
      {
        deviceCells += region->GetValue(cell) == 2;
      }
      EXPECT_GT(deviceCells, 0);
      {
        vtkNew<vtkVesselCenterline> compute;
        compute->SetInputData(c.Surface);
        compute->Update();
        const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(compute->GetOutput());
        const auto defaults = vi::DefaultBifurcationPoints({ c.Surface, compute->GetOutput() }, paths);
        ASSERT_TRUE(defaults.has_value());
        vi::BifurcatedStentGraftParameters parameters;
        parameters.ProximalPoint = (*defaults)[0];
        parameters.DistalPoint1 = (*defaults)[1];
        parameters.DistalPoint2 = (*defaults)[2];
        const vi::BifurcatedStentGraftResult graft =
          vi::PlaceBifurcatedStentGraft(vi::ToTriangleSurface(c.Surface), paths, parameters);
        ASSERT_TRUE(graft.Error.empty()) << graft.Error;
        const vitest::LimbAngles parting = vitest::MeasureLimbPartingAngles(graft.Device);
        const vitest::LimbAngles ends = vitest::MeasureLimbEndAngles(graft.Device);
        // The side branch's centre stands within a limb radius of the
        // limbs' clearance, as the real aorta's; that limb of the device
        // centerline starts beside the septum, where the device's does (the
        // main vessel's, clear of it, from the branch point, held clear),
        // and the limbs part at the Y's angle: 35.2-48.7 degrees against
        // 38.6-49.5 (before, with both from the branch point, 34.0-51.9
        // against 49.1-57.9).
        EXPECT_GT(parting.Centerline, 5.0);
        EXPECT_NEAR(parting.Device, parting.Centerline, std::max(2.0, 0.1 * parting.Centerline));
        std::cout << c.Name << ": past the septum the limbs part at " << parting.Device << " degrees, the Y at "
                  << parting.Centerline << " (rings " << parting.Rings[0] << "+" << parting.Rings[1]
                  << "), at the children's contours " << ends.Device << " against " << ends.Centerline << "\n";
      }
      std::cout << c.Name << ": a graft, " << run.Output->GetNumberOfCells() << " triangles, " << deviceCells
                << " device\n";
    }
  }
}
