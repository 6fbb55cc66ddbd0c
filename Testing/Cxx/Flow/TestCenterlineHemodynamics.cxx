// vtkCenterlineHemodynamics and its core: Poiseuille's pressure drop on
// the straight-ish Tube phantom (both triangulations), the same drop in mm
// and in m, Murray's split and a narrowing found at the CoronaryStenosis
// lesion with FFR falling across it, the drop of the Coarctation and the
// stenosis falling after vtkVirtualStent; bad input.
#include "viCenterlineGeometry.h"
#include "viCenterlineHemodynamics.h"
#include "viTestUtilities.h"

#include <vtkCenterlineHemodynamics.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
using vi::Pi;

constexpr double Viscosity = 0.0035;

struct FlowRun
{
  vtkSmartPointer<vtkPolyData> Output;
  std::vector<std::string> Errors;
  double MaximumPressureDrop = 0.0;
  double MinimumFFR = 1.0;
};

FlowRun RunHemodynamics(vtkPolyData* surface, vtkPolyData* centerlines, double inflow, double unitScale = 1.0,
  const std::vector<double>& fractions = {})
{
  vtkNew<vtkCenterlineHemodynamics> filter;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(filter);
  filter->SetInputData(surface);
  if (centerlines)
  {
    filter->SetCenterlineData(centerlines);
  }
  filter->SetInflowRate(inflow);
  filter->SetUnitScale(unitScale);
  for (double f : fractions)
  {
    filter->AddOutletFlowFraction(f);
  }
  filter->Update();
  FlowRun run;
  run.Output = vitest::Copy(filter->GetOutput());
  run.Errors = messages->Errors;
  run.MaximumPressureDrop = filter->GetMaximumPressureDrop();
  run.MinimumFFR = filter->GetMinimumFFR();
  return run;
}

double FieldValue(vtkPolyData* output, const char* name, vtkIdType path)
{
  vtkDataArray* array = output->GetFieldData()->GetArray(name);
  return array && path < array->GetNumberOfTuples() ? array->GetTuple1(path) : std::nan("");
}

// 8 mu L Q / (pi r^4), lengths given in mm.
double PoiseuilleDrop(double lengthMm, double radiusMm, double inflow)
{
  const double length = lengthMm * 1e-3, radius = radiusMm * 1e-3;
  return 8.0 * Viscosity * length * inflow / (Pi * std::pow(radius, 4));
}

// The values of point array `name` along path `path` of the output, with
// the abscissas.
struct Profile
{
  std::vector<vi::Point3> Points;
  std::vector<double> Abscissa, Values;
};
Profile PathProfile(vtkPolyData* output, const char* name, vtkIdType path)
{
  Profile profile;
  vtkDataArray* values = output->GetPointData()->GetArray(name);
  vtkDataArray* abscissa = output->GetPointData()->GetArray("Abscissa");
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  output->GetCellPoints(path, count, ids);
  for (vtkIdType i = 0; i < count; ++i)
  {
    profile.Points.push_back(vitest::PointOf(output, ids[i]));
    profile.Abscissa.push_back(abscissa->GetTuple1(ids[i]));
    profile.Values.push_back(values->GetTuple1(ids[i]));
  }
  return profile;
}

// The value at the profile point nearest `p`.
double ValueNear(const Profile& profile, const vi::Point3& p)
{
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < profile.Points.size(); ++i)
  {
    if ((profile.Points[i] - p).norm() < (profile.Points[nearest] - p).norm())
    {
      nearest = i;
    }
  }
  return profile.Values[nearest];
}

double PathLength(vtkPolyData* centerlines, std::size_t path)
{
  return vi::ArcLengths(vi::ReadCenterlinePaths(centerlines)[path].Points).back();
}

} // namespace

class HemodynamicsOfTube : public testing::TestWithParam<int>
{
};

TEST_P(HemodynamicsOfTube, GivesPoiseuillesDrop)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 1.0, 0, 1.0, { GetParam() });
  const double inflow = 5e-6;
  const FlowRun run = RunHemodynamics(tube.Surface, tube.Centerlines, inflow);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  const double expected = PoiseuilleDrop(PathLength(tube.Centerlines, 0), 4.0, inflow);
  const double drop = FieldValue(run.Output, "TotalPressureDrop", 0);
  std::cout << vitest::TriangulationName(GetParam()) << ": drop " << drop << " Pa, Poiseuille " << expected
            << " Pa (" << 100.0 * (drop / expected - 1.0) << " %)\n";
  EXPECT_NEAR(drop, expected, 0.02 * expected);
  EXPECT_DOUBLE_EQ(run.MaximumPressureDrop, drop);
  // The whole inflow leaves through the one outlet, every section carries
  // it, its area is the tube's, and the pressure only falls.
  EXPECT_DOUBLE_EQ(FieldValue(run.Output, "OutletFlowRate", 0), inflow);
  const Profile area = PathProfile(run.Output, "Area", 0);
  const Profile flow = PathProfile(run.Output, "Flow", 0);
  const Profile pressure = PathProfile(run.Output, "Pressure", 0);
  for (std::size_t i = 0; i < area.Values.size(); ++i)
  {
    EXPECT_NEAR(area.Values[i], Pi * 16.0, 0.03 * Pi * 16.0) << "at abscissa " << area.Abscissa[i];
    EXPECT_DOUBLE_EQ(flow.Values[i], inflow);
    if (i > 0)
    {
      EXPECT_LT(pressure.Values[i], pressure.Values[i - 1]);
    }
  }
  EXPECT_NEAR(pressure.Values.front(), 13332.24, 1e-9);
  EXPECT_NEAR(FieldValue(run.Output, "MinimumFFR", 0), pressure.Values.back() / pressure.Values.front(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Triangulations, HemodynamicsOfTube,
  testing::Range(0, vitest::NumberOfPhantomTriangulations),
  [](const testing::TestParamInfo<int>& info) { return vitest::TriangulationName(info.param); });

TEST(CenterlineHemodynamics, SameDropInMillimetresAndMetres)
{
  const vitest::Phantom mm = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const vitest::Phantom m = vitest::MakePhantom(vtkVesselPhantomSource::TUBE, 1.0, 0, 0.001);
  const FlowRun inMm = RunHemodynamics(mm.Surface, mm.Centerlines, 5e-6);
  const FlowRun inM = RunHemodynamics(m.Surface, m.Centerlines, 5e-6, 0.001);
  ASSERT_TRUE(inMm.Errors.empty() && inM.Errors.empty());
  const double a = FieldValue(inMm.Output, "TotalPressureDrop", 0), b = FieldValue(inM.Output, "TotalPressureDrop", 0);
  std::cout << "drop in mm " << a << " Pa, in m " << b << " Pa\n";
  EXPECT_NEAR(a, b, 1e-3 * a);
  // Without UnitScale the metre model reads as a millimetre one, a
  // thousand times smaller: L / r^4 grows a thousand million times.
  const FlowRun misread = RunHemodynamics(m.Surface, m.Centerlines, 5e-6);
  EXPECT_NEAR(FieldValue(misread.Output, "TotalPressureDrop", 0), 1e9 * a, 1e6 * a);
}

TEST(CenterlineHemodynamics, ComputesACenterlineWhenNoneIsConnected)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const FlowRun given = RunHemodynamics(tube.Surface, tube.Centerlines, 5e-6);
  const FlowRun computed = RunHemodynamics(tube.Surface, nullptr, 5e-6);
  ASSERT_TRUE(computed.Errors.empty()) << computed.Errors.front();
  ASSERT_EQ(computed.Output->GetNumberOfCells(), 1);
  const double a = FieldValue(given.Output, "TotalPressureDrop", 0);
  const double b = FieldValue(computed.Output, "TotalPressureDrop", 0);
  std::cout << "drop along the phantom's centerline " << a << " Pa, along a computed one " << b << " Pa\n";
  EXPECT_NEAR(b, a, 0.03 * a);
}

TEST(CenterlineHemodynamics, CoronaryStenosisLowersFFRDistally)
{
  const vitest::Phantom coronary = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS);
  const double inflow = 1.5e-6; // hyperaemic flow of a 3 mm coronary artery
  const FlowRun run = RunHemodynamics(coronary.Surface, coronary.Centerlines, inflow);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  ASSERT_EQ(run.Output->GetNumberOfCells(), 2);
  // Murray: the outlets share the inflow as their radii cubed.
  const double main = FieldValue(run.Output, "OutletFlowRate", 0), side = FieldValue(run.Output, "OutletFlowRate", 1);
  EXPECT_NEAR(main + side, inflow, 1e-12 * inflow);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(coronary.Centerlines);
  const double ratio = std::pow(paths[0].Radii.back() / paths[1].Radii.back(), 3.0);
  std::cout << "outlet flows " << main << ", " << side << " m^3/s (ratio " << main / side << ", radii cubed "
            << ratio << ")\n";
  EXPECT_NEAR(main / side, ratio, 0.15 * ratio);
  // FFR falls across the lesion, on the main path and on the side branch's
  // (which runs through it too).
  const vi::Point3 lesion = vitest::Landmark(coronary.Surface, "LesionPoint");
  const vi::PolylineLocation at = vi::ClosestPointOnPolyline(paths[0].Points, lesion);
  const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
  const vi::Point3 before = vi::LocateAbscissa(paths[0].Points, arc, at.Abscissa - 5.0).Point;
  const vi::Point3 after = vi::LocateAbscissa(paths[0].Points, arc, at.Abscissa + 4.0).Point;
  for (vtkIdType path = 0; path < 2; ++path)
  {
    const Profile ffr = PathProfile(run.Output, "FFR", path);
    const double proximal = ValueNear(ffr, before), distal = ValueNear(ffr, after);
    std::cout << "path " << path << ": FFR " << proximal << " before the lesion, " << distal << " after, "
              << FieldValue(run.Output, "MinimumFFR", path) << " lowest\n";
    EXPECT_GT(proximal, 0.97);
    EXPECT_LT(distal, proximal - 0.1);
    EXPECT_LT(FieldValue(run.Output, "MinimumFFR", path), 1.0);
  }
  EXPECT_LT(run.MinimumFFR, 0.75);
}

TEST(CenterlineHemodynamics, NarrowingFoundAtTheLesion)
{
  const vitest::Phantom coronary = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS);
  const vi::TriangleSurface surface = vi::ToTriangleSurface(coronary.Surface);
  vi::HemodynamicsParameters parameters;
  parameters.InflowRate = 1.5e-6;
  const vi::HemodynamicsResult result =
    vi::ComputeCenterlineHemodynamics(surface, nullptr, vi::ReadCenterlinePaths(coronary.Centerlines), parameters);
  ASSERT_TRUE(result.Error.empty()) << result.Error;
  const vi::PathHemodynamics& main = result.Paths[0];
  ASSERT_EQ(main.Narrowings.size(), 1u);
  const vi::Narrowing& narrowing = main.Narrowings[0];
  const vi::Point3 lesion = vitest::Landmark(coronary.Surface, "LesionPoint");
  const double lesionAbscissa = vi::ClosestPointOnPolyline(main.Path.Points, lesion).Abscissa;
  // 70 % of the diameter: 9 % of the area is left at the throat.
  std::cout << "throat at " << narrowing.Throat << " mm (lesion " << lesionAbscissa << "), area ratio "
            << narrowing.ThroatArea / narrowing.ReferenceArea << ", viscous " << narrowing.ViscousLoss
            << " Pa, expansion " << narrowing.ExpansionLoss << " Pa\n";
  EXPECT_NEAR(narrowing.Throat, lesionAbscissa, 1.0);
  EXPECT_NEAR(narrowing.ThroatArea / narrowing.ReferenceArea, 0.09, 0.05);
  EXPECT_LT(narrowing.Start, lesionAbscissa - 1.0);
  EXPECT_GT(narrowing.End, lesionAbscissa + 1.0);
  // The lesion's two losses are most of the path's drop, the expansion
  // the larger at this flow (a throat Reynolds number near 700).
  EXPECT_GT(narrowing.ViscousLoss, 0.0);
  EXPECT_GT(narrowing.ExpansionLoss, narrowing.ViscousLoss);
  EXPECT_GT(narrowing.ViscousLoss + narrowing.ExpansionLoss, 0.8 * main.PressureDrop);
  EXPECT_LT(narrowing.ViscousLoss + narrowing.ExpansionLoss, main.PressureDrop);
  // The side branch runs through the same lesion.
  ASSERT_EQ(result.Paths[1].Narrowings.size(), 1u);
  EXPECT_NEAR(result.Paths[1].Narrowings[0].Throat, lesionAbscissa, 1.0);
}

TEST(CenterlineHemodynamics, CoarctationDropFallsAfterTheStent)
{
  const vitest::Phantom coarctation = vitest::MakePhantom(vtkVesselPhantomSource::COARCTATION);
  const double inflow = 80e-6; // a resting cardiac output in the descending aorta
  const FlowRun before = RunHemodynamics(coarctation.Surface, coarctation.Centerlines, inflow);
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(coarctation.Surface);
  stent->SetCenterlineData(coarctation.Centerlines);
  stent->Update();
  ASSERT_GT(stent->GetOutput()->GetNumberOfCells(), 0);
  const FlowRun after = RunHemodynamics(stent->GetOutput(), coarctation.Centerlines, inflow);
  ASSERT_TRUE(before.Errors.empty() && after.Errors.empty());
  std::cout << "coarctation: drop " << before.MaximumPressureDrop << " Pa before, " << after.MaximumPressureDrop
            << " Pa after the stent\n";
  EXPECT_LT(after.MaximumPressureDrop, 0.5 * before.MaximumPressureDrop);
  EXPECT_GT(after.MinimumFFR, before.MinimumFFR);
}

TEST(CenterlineHemodynamics, CoronaryStenosisAfterTheStent)
{
  // The paper's Fig. 17 logic: a flow-limiting lesion before, none after.
  const vitest::Phantom coronary = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS);
  const double inflow = 1.5e-6;
  const FlowRun before = RunHemodynamics(coronary.Surface, coronary.Centerlines, inflow);
  // Over the lesion (14-22 mm), short of the side branch at 24 mm (the
  // default points keep clear of the lesion: see StentDefaults).
  const vi::CenterlinePath main = vi::ReadCenterlinePaths(coronary.Centerlines)[0];
  const std::vector<double> arc = vi::ArcLengths(main.Points);
  const double lesion = vi::ClosestPointOnPolyline(main.Points, vitest::Landmark(coronary.Surface, "LesionPoint")).Abscissa;
  vtkNew<vtkVirtualStent> stent;
  stent->SetInputData(coronary.Surface);
  stent->SetCenterlineData(coronary.Centerlines);
  stent->SetProximalPoint(vi::LocateAbscissa(main.Points, arc, lesion - 5.0).Point.data());
  stent->SetDistalPoint(vi::LocateAbscissa(main.Points, arc, lesion + 3.5).Point.data());
  stent->Update();
  ASSERT_GT(stent->GetOutput()->GetNumberOfCells(), 0);
  const FlowRun after = RunHemodynamics(stent->GetOutput(), coronary.Centerlines, inflow);
  ASSERT_TRUE(before.Errors.empty() && after.Errors.empty());
  std::cout << "coronary stenosis: minimum FFR " << before.MinimumFFR << " before, " << after.MinimumFFR
            << " after the stent\n";
  EXPECT_LT(before.MinimumFFR, 0.75);
  EXPECT_GT(after.MinimumFFR, 0.9);
}

TEST(CenterlineHemodynamics, GivenOutletSharesAreKept)
{
  const vitest::Phantom coronary = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS);
  const FlowRun run = RunHemodynamics(coronary.Surface, coronary.Centerlines, 2e-6, 1.0, { 3.0, 1.0 });
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  EXPECT_NEAR(FieldValue(run.Output, "OutletFlowRate", 0), 1.5e-6, 1e-18);
  EXPECT_NEAR(FieldValue(run.Output, "OutletFlowRate", 1), 0.5e-6, 1e-18);
  // The trunk carries both, the side branch's end its own.
  const Profile flow = PathProfile(run.Output, "Flow", 1);
  EXPECT_NEAR(flow.Values.front(), 2e-6, 1e-18);
  EXPECT_NEAR(flow.Values.back(), 0.5e-6, 1e-18);
}

TEST(CenterlineHemodynamics, BadInputGetsOneErrorAndNoOutput)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  struct Case
  {
    double Inflow;
    double UnitScale;
    std::vector<double> Fractions;
    const char* Mentions;
  };
  const Case cases[] = { { 0.0, 1.0, {}, "InflowRate" }, { -1e-6, 1.0, {}, "InflowRate" },
    { 1e-6, 0.0, {}, "UnitScale" }, { 1e-6, 1.0, { 0.5, 0.5 }, "OutletFlowFractions" },
    { 1e-6, 1.0, { 0.0 }, "OutletFlowFractions" } };
  for (const Case& c : cases)
  {
    const FlowRun run = RunHemodynamics(tube.Surface, tube.Centerlines, c.Inflow, c.UnitScale, c.Fractions);
    ASSERT_EQ(run.Errors.size(), 1u) << c.Mentions;
    EXPECT_NE(run.Errors[0].find(c.Mentions), std::string::npos) << run.Errors[0];
    EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
    EXPECT_EQ(run.MaximumPressureDrop, 0.0);
  }
  vtkNew<vtkPolyData> empty;
  const FlowRun run = RunHemodynamics(empty, tube.Centerlines, 1e-6);
  EXPECT_EQ(run.Errors.size(), 1u);
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
  // A centerline far from the vessel crosses its lumen nowhere.
  vtkSmartPointer<vtkPolyData> away = vitest::Copy(tube.Centerlines);
  for (vtkIdType p = 0; p < away->GetNumberOfPoints(); ++p)
  {
    double x[3];
    away->GetPoint(p, x);
    x[1] += 500.0;
    away->GetPoints()->SetPoint(p, x);
  }
  const FlowRun far = RunHemodynamics(tube.Surface, away, 1e-6);
  ASSERT_EQ(far.Errors.size(), 1u);
  EXPECT_NE(far.Errors[0].find("centerline"), std::string::npos) << far.Errors[0];
  EXPECT_EQ(far.Output->GetNumberOfPoints(), 0);
}
