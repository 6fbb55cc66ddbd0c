// vtkVirtualStent and its core (viTubularStent) on the ThoracicAneurysm,
// Coarctation and CoronaryStenosis phantoms and on both real meshes: one
// watertight manifold without self-intersections, openings and every vertex
// outside the transitions bit for bit, circles on the cut planes, a round
// device of good triangles, a TetGen volume mesh; the coarctation opened to
// the device's area; bad input.
#include "StentChecks.h"
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viPlaneSplit.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"
#include "viTubularStent.h"

#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>
#include <vtkVirtualStent.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace
{
using vitest::PartingAbscissa;
using vitest::PointOf;
using vitest::SameBits;
using vitest::Landmark;

using vi::Pi;

using stenttest::Checked;
using stenttest::RunAndCheck;
using stenttest::StentCase;

StentCase PhantomCase(int model, double stentRadius = 0.0, int triangulation = vtkVesselPhantomSource::SEGMENTATION)
{
  const vitest::Phantom phantom = vitest::MakePhantom(model, 1.0, 0, 1.0, { triangulation });
  StentCase c;
  c.Name = vitest::ModelName(model) + vitest::TriangulationName(triangulation); // a file name for TetGen
  c.Surface = phantom.Surface;
  c.Centerlines = phantom.Centerlines;
  if (!phantom.Surface->GetFieldData()->GetArray("ProximalPoint"))
  {
    return c; // no landmarks: the caller places the points
  }
  c.Proximal = Landmark(phantom.Surface, "ProximalPoint");
  const bool bifurcated = phantom.Surface->GetFieldData()->GetArray("DistalPoint") == nullptr;
  c.Distal = Landmark(phantom.Surface, bifurcated ? "DistalPoint1" : "DistalPoint");
  c.StentRadius = stentRadius;
  return c;
}

// Where the first two paths part: the first point of path 0 more than a
// radius from path 1.
StentCase RealCase(const std::string& name)
{
  StentCase c;
  c.Name = name;
  if (name == "thoracic")
  {
    // The descending aorta: from the inlet at its upper end to where the
    // paths part, a stent in the middle third.
    c.Surface = vitest::ReadTestSurface("thoracic_aorta_arch.vtp");
    c.Centerlines = vitest::ReadTestSurface("thoracic_aorta_arch_centerlines.vtp");
  }
  else
  {
    // The infrarenal aorta, above the iliac bifurcation.
    c.Surface = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
    vtkNew<vtkVesselCenterline> centerline;
    centerline->SetInputData(c.Surface);
    centerline->Update();
    c.Centerlines = centerline->GetOutput();
  }
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(c.Centerlines);
  const double parting = PartingAbscissa(paths);
  const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
  // Where a surgeon could land a tubular device between the inlet and the
  // first branch, with transitions of about half a radius.
  const double from = name == "thoracic" ? 0.25 : 0.3, to = name == "thoracic" ? 0.5 : 0.65;
  c.TransitionLength = name == "thoracic" ? 10.0 : 7.0;
  c.Proximal = vi::LocateAbscissa(paths[0].Points, arc, from * parting).Point;
  c.Distal = vi::LocateAbscissa(paths[0].Points, arc, to * parting).Point;
  std::cout << name << ": paths part at " << parting << " of " << arc.back() << "\n";
  return c;
}

} // namespace

// At the landmarks of every phantom with a tubular segment, meshed both
// ways.
class StentOfPhantom : public ::testing::TestWithParam<std::tuple<int, int>>
{
};

TEST_P(StentOfPhantom, KeepsEveryPromise)
{
  const auto [model, triangulation] = GetParam();
  StentCase c = PhantomCase(model, 0.0, triangulation);
  if (model == vtkVesselPhantomSource::CORONARY_STENOSIS)
  {
    // Across the stenosis (18 mm) and short of the side branch (24 mm).
    const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(c.Centerlines);
    const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
    c.Proximal = vi::LocateAbscissa(paths[0].Points, arc, 12.0).Point;
    c.Distal = vi::LocateAbscissa(paths[0].Points, arc, 20.5).Point;
    c.TransitionLength = 1.5;
  }
  RunAndCheck(c);
}

INSTANTIATE_TEST_SUITE_P(Models, StentOfPhantom,
  ::testing::Combine(::testing::Values(vtkVesselPhantomSource::TUBE, vtkVesselPhantomSource::THORACIC_ANEURYSM,
                       vtkVesselPhantomSource::COARCTATION, vtkVesselPhantomSource::CORONARY_STENOSIS,
                       vtkVesselPhantomSource::CORONARY_TREE),
    ::testing::Range(0, vitest::NumberOfPhantomTriangulations)),
  [](const ::testing::TestParamInfo<std::tuple<int, int>>& info) {
    return vitest::ModelName(std::get<0>(info.param)) + vitest::TriangulationName(std::get<1>(info.param));
  });

TEST(VirtualStent, RealThoracicAortaDescendingSegment)
{
  RunAndCheck(RealCase("thoracic"));
}

TEST(VirtualStent, RealAbdominalAortaInfrarenalSegment)
{
  RunAndCheck(RealCase("abdominal"));
}

TEST(VirtualStent, OpensTheCoarctationToTheDevicesArea)
{
  StentCase c = PhantomCase(vtkVesselPhantomSource::COARCTATION, 9.0);
  const Checked checked = RunAndCheck(c);
  const vi::TubularStentResult& stent = checked.Stent;
  ASSERT_TRUE(stent.Error.empty());
  vi::TriangleSurface output;
  output.Points = stent.Points;
  output.Triangles = stent.Triangles;
  // The section square to the device through every tenth device vertex.
  double smallest = 1e300;
  for (std::size_t k = 0; k < stent.DevicePoints.size(); k += 10)
  {
    const vtkIdType v = stent.DevicePoints[k];
    const vi::PolylineLocation at = vi::ClosestPointOnPolyline(stent.DeviceAxis, stent.Points[v]);
    const vi::Point3 tangent = stent.DeviceAxis[at.Segment + 1] - stent.DeviceAxis[at.Segment];
    smallest = std::min(smallest, vi::SectionArea(output, v, tangent));
  }
  const double device = Pi * 9.0 * 9.0;
  EXPECT_GE(smallest, 0.98 * device);
  EXPECT_LE(smallest, 1.001 * device);
  std::cout << "smallest lumen area along the device: " << smallest / device << " of the device's\n";
}

TEST(VirtualStent, DistalBeforeProximalGivesTheSameSurface)
{
  const StentCase c = PhantomCase(vtkVesselPhantomSource::THORACIC_ANEURYSM);
  vtkSmartPointer<vtkPolyData> outputs[2];
  for (int order = 0; order < 2; ++order)
  {
    vtkNew<vtkVirtualStent> stent;
    stent->SetInputData(c.Surface);
    stent->SetCenterlineData(c.Centerlines);
    stent->SetProximalPoint((order == 0 ? c.Proximal : c.Distal).data());
    stent->SetDistalPoint((order == 0 ? c.Distal : c.Proximal).data());
    stent->Update();
    outputs[order] = stent->GetOutput();
  }
  ASSERT_GT(outputs[0]->GetNumberOfPoints(), 0);
  ASSERT_EQ(outputs[0]->GetNumberOfPoints(), outputs[1]->GetNumberOfPoints());
  for (vtkIdType v = 0; v < outputs[0]->GetNumberOfPoints(); ++v)
  {
    ASSERT_TRUE(SameBits(PointOf(outputs[0], v), PointOf(outputs[1], v)));
  }
  EXPECT_NE(outputs[0]->GetCellData()->GetArray("InterventionRegion"), nullptr);
}

TEST(VirtualStent, ComputesACenterlineWhenNoneIsConnected)
{
  const StentCase c = PhantomCase(vtkVesselPhantomSource::THORACIC_ANEURYSM);
  vtkNew<vtkVirtualStent> stent;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(stent);
  stent->SetInputData(c.Surface);
  stent->SetProximalPoint(c.Proximal.data());
  stent->SetDistalPoint(c.Distal.data());
  stent->Update();
  EXPECT_TRUE(messages->Errors.empty());
  EXPECT_GT(stent->GetOutput()->GetNumberOfCells(), c.Surface->GetNumberOfCells() / 2);
  EXPECT_EQ(vi::ExtractBoundaryLoops(vi::ToTriangleSurface(stent->GetOutput())).size(), 2u);
}

TEST(VirtualStent, ComputesACenterlineOnACoarseCoronaryTree)
{
  // Edges longer than its smallest outlets are wide, as on a real tree from
  // angiography: the centerline the stent computes must still reach every
  // outlet. A stent across the LAD's stenosis, at the phantom's landmarks.
  vtkSmartPointer<vtkPolyData> tree = vitest::CoarseCoronaryTree();
  vtkNew<vtkVirtualStent> stent;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(stent);
  stent->SetInputData(tree);
  stent->SetProximalPoint(Landmark(tree, "ProximalPoint").data());
  stent->SetDistalPoint(Landmark(tree, "DistalPoint").data());
  stent->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->Errors.front();
  vtkPolyData* output = stent->GetOutput();
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(tree, output);
  vtkDataArray* region = output->GetCellData()->GetArray("InterventionRegion");
  ASSERT_NE(region, nullptr);
  int device = 0;
  for (vtkIdType c = 0; c < output->GetNumberOfCells(); ++c)
  {
    device += region->GetTuple1(c) == 2 ? 1 : 0;
  }
  EXPECT_GT(device, 0) << "no device triangles";
}

namespace
{
void ExpectStentError(const StentCase& c, const std::string& mentions)
{
  const stenttest::FilterRun run = stenttest::RunFilter(c);
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors[0].find(mentions), std::string::npos) << run.Errors[0];
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
}
} // namespace

TEST(VirtualStent, BadInputGivesOneErrorAndAnEmptyOutput)
{
  // Points on the two iliac arteries.
  StentCase iliacs = PhantomCase(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM);
  iliacs.Proximal = Landmark(iliacs.Surface, "DistalPoint1");
  iliacs.Distal = Landmark(iliacs.Surface, "DistalPoint2");
  ExpectStentError(iliacs, "different vessel paths");

  StentCase c = PhantomCase(vtkVesselPhantomSource::THORACIC_ANEURYSM);
  StentCase longTransition = c;
  longTransition.TransitionLength = 1000.0;
  ExpectStentError(longTransition, "reaches an opening");

  StentCase huge = c;
  huge.StentRadius = 100.0;
  ExpectStentError(huge, "leave the lumen");

  // A millimetre apart (equal points are unset: TestStentDefaults).
  StentCase tight = c;
  tight.Distal = tight.Proximal + vi::Point3(1.0, 0.0, 0.0);
  ExpectStentError(tight, "overlap");

  StentCase far = c;
  far.Distal = far.Distal + vi::Point3(500.0, 0.0, 0.0);
  ExpectStentError(far, "more than two vessel radii");
}

// A side branch between the points, capped (no rim in the segment to tell
// of it): its path parts from the stented one between them.
TEST(VirtualStent, CappedSideBranchBetweenThePointsIsRefused)
{
  // The coronary phantom's landmarks (10 and 34 mm) span its side branch
  // (24 mm).
  StentCase c = PhantomCase(vtkVesselPhantomSource::CORONARY_STENOSIS);
  c.Surface = vitest::FillHoles(c.Surface);
  ExpectStentError(c, "has another opening");
}

// A device a fifth narrower than the 4 mm Tube, blended in over half a
// radius: refused as folded while the bridge evened the cut contours after
// the morphs (found by a random search), a valid placement since.
TEST(VirtualStent, NarrowDeviceOverHalfARadiusKeepsEveryPromise)
{
  StentCase narrow = PhantomCase(vtkVesselPhantomSource::TUBE);
  const std::vector<vi::CenterlinePath> tube = vi::ReadCenterlinePaths(narrow.Centerlines);
  narrow.Proximal = tube[0].Points[87];
  narrow.Distal = tube[0].Points[191];
  narrow.StentRadius = 3.2;
  narrow.TransitionLength = 2.0;
  RunAndCheck(narrow);
}

// Placements in the CoronaryTree's LAD (path 0: the left main to abscissa
// 10, the stenosis at 24, a diagonal at 40), default radius and
// transitions, that were refused as folded while the bridge evened the
// cut contours after the morphs: each keeps every promise.
TEST(VirtualStent, CoronaryTreeLadPlacementsOnceRefusedAsFolded)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_TREE);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  const std::vector<double> arc = vi::ArcLengths(paths[0].Points);
  const std::pair<double, double> placements[] = { { 16, 27 }, { 16, 30 }, { 16, 34 }, { 18, 28 }, { 18, 34 },
    { 20, 30 }, { 22, 34 } };
  for (const auto& [proximal, distal] : placements)
  {
    StentCase c;
    c.Name = "CoronaryTree LAD " + std::to_string(proximal) + "-" + std::to_string(distal);
    SCOPED_TRACE(c.Name);
    c.Surface = phantom.Surface;
    c.Centerlines = phantom.Centerlines;
    c.Proximal = vi::LocateAbscissa(paths[0].Points, arc, proximal).Point;
    c.Distal = vi::LocateAbscissa(paths[0].Points, arc, distal).Point;
    const vi::TubularStentResult stent = stenttest::PlaceStent(c);
    ASSERT_TRUE(stent.Error.empty()) << stent.Error;
    stenttest::ExpectEveryPromiseKept(
      c, stent, vi::MakeSurfacePart(c.Surface, stent, std::vector<char>(stent.Triangles.size(), 1)), false);
  }
}
