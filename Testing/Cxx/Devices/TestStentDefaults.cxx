// vtkVirtualStent without points (ProximalPoint == DistalPoint): the
// phantom's landmarks, known after UpdateInformation() once the input has
// its data (what ParaView reads to start the handles); without landmarks
// and without a centerline, a third and two thirds of the computed one;
// landmarks with a side branch between them are not taken; points that are
// set are kept. Each result a clean manifold with the input's openings and
// its device between the two points. On the real meshes, open and capped
// by vtkFillHolesFilter alone (ParaView's "Fill Holes": caps facing against
// the wall), nothing set at all: a centerline with a path per
// outlet, and a stent whose transitions fit between the default points and
// the inlet and bifurcation (TransitionLength 0 shortened where a diameter
// does not fit).
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viConventions.h"
#include "viDefaultLocations.h"
#include "viTriangleSurface.h"
#include "viTestUtilities.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <tuple>

namespace
{

// The abscissas along `path` between which the device's triangles
// (InterventionRegion 2) lie.
std::pair<double, double> DeviceSpan(vtkPolyData* output, const vi::CenterlinePath& path)
{
  vtkDataArray* regions = output->GetCellData()->GetArray(vi::InterventionRegionArray);
  EXPECT_NE(regions, nullptr);
  double from = std::numeric_limits<double>::infinity();
  double to = -from;
  for (vtkIdType c = 0; regions && c < output->GetNumberOfCells(); ++c)
  {
    if (regions->GetTuple1(c) != vi::RegionValue(vi::Region::Device))
    {
      continue;
    }
    const std::array<vtkIdType, 3> ids = vitest::CellPoints(output, c);
    const vi::Point3 centroid =
      (vitest::PointOf(output, ids[0]) + vitest::PointOf(output, ids[1]) + vitest::PointOf(output, ids[2])) / 3.0;
    const double abscissa = vi::ClosestPointOnPolyline(path.Points, centroid).Abscissa;
    from = std::min(from, abscissa);
    to = std::max(to, abscissa);
  }
  return { from, to };
}

double AbscissaOf(const vi::CenterlinePath& path, const vi::Point3& point)
{
  return vi::ClosestPointOnPolyline(path.Points, point).Abscissa;
}

// The device lies between the abscissas `a` and `b` (within a radius
// `slack`) and reaches both (within the same).
void ExpectDeviceBetween(vtkPolyData* output, const vi::CenterlinePath& path, double a, double b, double slack)
{
  const auto [from, to] = DeviceSpan(output, path);
  EXPECT_GT(from, std::min(a, b) - slack);
  EXPECT_LT(from, std::min(a, b) + slack);
  EXPECT_GT(to, std::max(a, b) - slack);
  EXPECT_LT(to, std::max(a, b) + slack);
}

vi::Point3 Vector(const double* p)
{
  return vi::Point3(p[0], p[1], p[2]);
}

// A phantom's surface without its landmarks.
vtkSmartPointer<vtkPolyData> WithoutLandmarks(vtkPolyData* phantom)
{
  vtkSmartPointer<vtkPolyData> surface = vitest::Copy(phantom);
  surface->GetFieldData()->Initialize();
  return surface;
}

} // namespace

TEST(StentDefaults, UnsetPointsTakeThePhantomsLandmarks)
{
  vtkNew<vtkVesselPhantomSource> phantom;
  phantom->SetModelToTube();
  // Before the phantom has run there is nothing to place the points on.
  vtkNew<vtkVirtualStent> early;
  early->SetInputConnection(0, phantom->GetOutputPort(0));
  early->UpdateInformation();
  EXPECT_EQ(Vector(early->GetDefaultProximalPoint()), vi::Point3::Zero());

  // A stent connected once it has (as in ParaView, where the source is
  // applied before a filter is added) knows them before it runs.
  phantom->Update();
  vtkPolyData* surface = phantom->GetOutput(0);
  const vi::Point3 proximal = vitest::Landmark(surface, "ProximalPoint");
  const vi::Point3 distal = vitest::Landmark(surface, "DistalPoint");
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputConnection(0, phantom->GetOutputPort(0));
  stent->SetCenterlineConnection(phantom->GetOutputPort(1));
  stent->UpdateInformation();
  EXPECT_EQ(Vector(stent->GetDefaultProximalPoint()), proximal);
  EXPECT_EQ(Vector(stent->GetDefaultDistalPoint()), distal);

  stent->Update();
  vtkPolyData* output = stent->GetOutput();
  ASSERT_GT(output->GetNumberOfCells(), 0);
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(surface, output);
  const vi::CenterlinePath path = vi::ReadCenterlinePaths(phantom->GetOutput(1))[0];
  ExpectDeviceBetween(output, path, AbscissaOf(path, proximal), AbscissaOf(path, distal), 4.0);
  EXPECT_EQ(Vector(stent->GetProximalPoint()), vi::Point3::Zero()); // the parameters stay as they were
}

TEST(StentDefaults, WithoutLandmarksOrCenterlineTheThirdsOfTheComputedCenterline)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  vtkSmartPointer<vtkPolyData> surface = WithoutLandmarks(tube.Surface);
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(surface);
  stent->Update();
  vtkPolyData* output = stent->GetOutput();
  ASSERT_GT(output->GetNumberOfCells(), 0);
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(surface, output);

  // The true centerline runs between the same opening centroids as the
  // computed one: its thirds are the device's ends.
  // (The computed one starts at the larger opening, the true one's end.)
  const vi::CenterlinePath path = vi::ReadCenterlinePaths(tube.Centerlines)[0];
  const double length = vi::ArcLengths(path.Points).back();
  const double a = AbscissaOf(path, Vector(stent->GetDefaultProximalPoint()));
  const double b = AbscissaOf(path, Vector(stent->GetDefaultDistalPoint()));
  EXPECT_NEAR(std::min(a, b), length / 3.0, 1.0);
  EXPECT_NEAR(std::max(a, b), 2.0 * length / 3.0, 1.0);
  EXPECT_LT(vi::ClosestPointOnPolyline(path.Points, Vector(stent->GetDefaultProximalPoint())).Distance, 0.5);
  ExpectDeviceBetween(output, path, length / 3.0, 2.0 * length / 3.0, 4.0 + 1.0);
}

// The centerline computed for the defaults is kept for the next update of
// the same, unmodified input (ParaView updates on every change of a
// parameter); a modified or another input gets its own.
TEST(StentDefaults, TheComputedCenterlineFollowsTheInput)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  vtkSmartPointer<vtkPolyData> surface = WithoutLandmarks(tube.Surface);
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(surface);
  stent->Update();
  ASSERT_GT(stent->GetOutput()->GetNumberOfCells(), 0);
  const vi::Point3 proximal = Vector(stent->GetDefaultProximalPoint());
  const vi::Point3 distal = Vector(stent->GetDefaultDistalPoint());

  // A parameter changed: the same defaults, a device of the new radius.
  stent->SetStentRadius(3.5);
  stent->Update();
  ASSERT_GT(stent->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(Vector(stent->GetDefaultProximalPoint()), proximal);
  EXPECT_EQ(Vector(stent->GetDefaultDistalPoint()), distal);

  // The same object scaled in place: the defaults scale with it.
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    const vi::Point3 p = 2.0 * vitest::PointOf(surface, v);
    surface->GetPoints()->SetPoint(v, p.data());
  }
  surface->GetPoints()->Modified();
  surface->Modified();
  stent->SetStentRadius(7.0);
  stent->Update();
  ASSERT_GT(stent->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_LT((Vector(stent->GetDefaultProximalPoint()) - 2.0 * proximal).norm(), 1e-9 * proximal.norm());
  EXPECT_LT((Vector(stent->GetDefaultDistalPoint()) - 2.0 * distal).norm(), 1e-9 * distal.norm());

  // Another input: its own centerline.
  stent->SetInputData(WithoutLandmarks(tube.Surface));
  stent->SetStentRadius(0.0);
  stent->Update();
  ASSERT_GT(stent->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_LT((Vector(stent->GetDefaultProximalPoint()) - proximal).norm(), 1e-9 * proximal.norm());
  EXPECT_LT((Vector(stent->GetDefaultDistalPoint()) - distal).norm(), 1e-9 * distal.norm());
}

TEST(StentDefaults, LandmarksWithASideBranchBetweenThemAreNotTaken)
{
  // The coronary phantom's ProximalPoint (10 mm) and DistalPoint (34 mm)
  // are meant for a side-branch stent across the branch at 24 mm.
  const vitest::Phantom coronary = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS);
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(coronary.Surface);
  stent->SetCenterlineData(coronary.Centerlines);
  stent->UpdateInformation();
  const vi::Point3 proximal(stent->GetDefaultProximalPoint());
  const vi::Point3 distal(stent->GetDefaultDistalPoint());
  EXPECT_NE(proximal, vitest::Landmark(coronary.Surface, "ProximalPoint"));
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(coronary.Centerlines);
  const double parting = vitest::PartingAbscissa(paths);
  const vi::CenterlinePath& main = paths[0];
  EXPECT_LT(AbscissaOf(main, proximal), AbscissaOf(main, distal));
  EXPECT_LT(AbscissaOf(main, distal), parting);
  EXPECT_NEAR(AbscissaOf(main, distal), 2.0 * AbscissaOf(main, proximal), 0.5); // thirds of [0, ~parting]

  stent->Update();
  vtkPolyData* output = stent->GetOutput();
  ASSERT_GT(output->GetNumberOfCells(), 0);
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(coronary.Surface, output);
  ExpectDeviceBetween(output, main, AbscissaOf(main, proximal), AbscissaOf(main, distal), 1.5);
}

TEST(StentDefaults, PointsThatAreSetAreKept)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const vi::CenterlinePath path = vi::ReadCenterlinePaths(tube.Centerlines)[0];
  const std::vector<double> arc = vi::ArcLengths(path.Points);
  const vi::Point3 proximal = vi::LocateAbscissa(path.Points, arc, 45.0).Point;
  const vi::Point3 distal = vi::LocateAbscissa(path.Points, arc, 65.0).Point;
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(tube.Surface);
  stent->SetCenterlineData(tube.Centerlines);
  stent->SetProximalPoint(proximal.data());
  stent->SetDistalPoint(distal.data());
  stent->Update();
  ASSERT_GT(stent->GetOutput()->GetNumberOfCells(), 0);
  ExpectDeviceBetween(stent->GetOutput(), path, 45.0, 65.0, 4.0);
  // Nothing was worked out: the defaults are never computed for set points.
  EXPECT_EQ(Vector(stent->GetDefaultProximalPoint()), vi::Point3::Zero());
}

// Each real mesh open and capped, everything left at its default.
class StentDefaultsOnRealMesh : public ::testing::TestWithParam<std::tuple<const char*, bool>>
{
};

TEST_P(StentDefaultsOnRealMesh, GiveACleanStentBetweenTheDefaultPoints)
{
  const auto [file, capped] = GetParam();
  vtkSmartPointer<vtkPolyData> open = vitest::ReadTestSurface(file);
  const std::size_t openings = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(open)).size();
  vtkSmartPointer<vtkPolyData> surface = capped ? vitest::FillHolesAlone(open) : open;

  vtkNew<vtkVesselCenterline> centerline;
  vtkNew<vitest::MessageCapture> centerlineMessages;
  centerlineMessages->Watch(centerline);
  centerline->SetInputData(surface);
  centerline->Update();
  EXPECT_TRUE(centerlineMessages->Errors.empty()) << centerlineMessages->Errors.front();
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(centerline->GetOutput());
  ASSERT_EQ(paths.size(), openings - 1) << "one path per outlet";

  vtkNew<vtkVirtualStent> stent;
  vtkNew<vitest::MessageCapture> stentMessages;
  stentMessages->Watch(stent);
  stent->SetInputData(surface);
  stent->Update();
  ASSERT_TRUE(stentMessages->Errors.empty()) << stentMessages->Errors.front();
  vtkPolyData* output = stent->GetOutput();
  ASSERT_GT(output->GetNumberOfCells(), 0);
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(surface, output);

  // The device's ends at the default points, a third and two thirds of the
  // longest branch-free stretch.
  const std::optional<vi::PathStretch> stretch = vi::LongestBranchFreeStretch(paths);
  ASSERT_TRUE(stretch.has_value());
  const vi::CenterlinePath& path = paths[stretch->Path];
  const vi::PolylineLocation proximal = vi::ClosestPointOnPolyline(path.Points, Vector(stent->GetDefaultProximalPoint()));
  const vi::PolylineLocation distal = vi::ClosestPointOnPolyline(path.Points, Vector(stent->GetDefaultDistalPoint()));
  const double length = stretch->To - stretch->From;
  const double radius = std::max(vi::InterpolateAt(path.Radii, proximal), vi::InterpolateAt(path.Radii, distal));
  EXPECT_NEAR(proximal.Abscissa, stretch->From + length / 3.0, 0.01 * length);
  EXPECT_NEAR(distal.Abscissa, stretch->From + 2.0 * length / 3.0, 0.01 * length);
  ExpectDeviceBetween(output, path, proximal.Abscissa, distal.Abscissa, radius);
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, StentDefaultsOnRealMesh,
  ::testing::Combine(::testing::Values("thoracic_aorta_arch.vtp", "abdominal_aorta_open_ends.stl"), ::testing::Bool()),
  [](const ::testing::TestParamInfo<std::tuple<const char*, bool>>& info) {
    const std::string file = std::get<0>(info.param);
    return std::string(file.rfind("thoracic", 0) == 0 ? "Thoracic" : "Abdominal") +
      (std::get<1>(info.param) ? "Capped" : "Open");
  });
