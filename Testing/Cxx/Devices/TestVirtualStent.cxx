// vtkVirtualStent and its core (viTubularStent) on the ThoracicAneurysm,
// Coarctation and CoronaryStenosis phantoms and on both real meshes: one
// watertight manifold without self-intersections, openings and every vertex
// outside the transitions bit for bit, circles on the cut planes, a round
// device of good triangles, a TetGen volume mesh; the coarctation opened to
// the device's area; bad input.
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viOpenings.h"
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
#include <vtkPLYWriter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace
{
using vitest::PartingAbscissa;
using vitest::PointOf;
using vitest::SameBits;
using vitest::Landmark;


constexpr double Pi = 3.14159265358979323846;

struct StentCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Centerlines;
  vi::Point3 Proximal, Distal;
  double StentRadius = 0.0;
  double TransitionLength = 0.0;
};

StentCase PhantomCase(int model, double stentRadius = 0.0)
{
  const vitest::Phantom phantom = vitest::MakePhantom(model);
  StentCase c;
  c.Name = vitest::ModelName(model);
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

double MinimumAngle(const vi::Point3& a, const vi::Point3& b, const vi::Point3& c)
{
  auto angle = [](const vi::Point3& p, const vi::Point3& q, const vi::Point3& r) {
    return std::acos(std::clamp((q - p).normalized().dot((r - p).normalized()), -1.0, 1.0)) * 180.0 / Pi;
  };
  return std::min({ angle(a, b, c), angle(b, c, a), angle(c, a, b) });
}

// TetGen meshes the surface, closed at each opening (a flat polygon facet,
// which TetGen triangulates itself, or a fan), without complaint.
bool TetGenMeshes(vtkPolyData* surface, const std::string& name)
{
  vtkNew<vtkPolyData> closed;
  closed->DeepCopy(surface);
  closed->GetPointData()->Initialize();
  closed->GetCellData()->Initialize();
  // A flat opening (the phantoms' are cut flat) becomes one polygon facet;
  // a real segmentation's, not quite flat, a fan around its centroid.
  for (const vi::BoundaryLoop& loop : vi::ExtractBoundaryLoops(vi::ToTriangleSurface(surface)))
  {
    std::vector<vtkIdType> cap(loop.PointIds.rbegin(), loop.PointIds.rend());
    if (loop.PlaneDeviation <= 1e-6 * loop.MeanRadius)
    {
      closed->GetPolys()->InsertNextCell(static_cast<vtkIdType>(cap.size()), cap.data());
      continue;
    }
    const vtkIdType center = closed->GetPoints()->InsertNextPoint(loop.Centroid.data());
    for (std::size_t k = 0; k < cap.size(); ++k)
    {
      const vtkIdType fan[3] = { cap[k], cap[(k + 1) % cap.size()], center };
      closed->GetPolys()->InsertNextCell(3, fan);
    }
  }
  const std::filesystem::path directory = std::filesystem::temp_directory_path() / ("vi_tetgen_" + name);
  std::filesystem::create_directories(directory);
  // Debian's TetGen reads ASCII PLY (its binary STL reader aborts).
  const std::string file = (directory / "surface.ply").string();
  vtkNew<vtkPLYWriter> writer;
  writer->SetInputData(closed);
  writer->SetFileName(file.c_str());
  writer->SetFileTypeToASCII();
  writer->Write();
  const std::string command = "tetgen -pq1.414 -Q " + file + " > " + (directory / "log.txt").string() + " 2>&1";
  const int status = std::system(command.c_str());
  return status == 0 && std::filesystem::exists(directory / "surface.1.ele");
}

struct Checked
{
  vi::TubularStentResult Stent;
  vtkSmartPointer<vtkPolyData> Output;
};

Checked RunAndCheck(const StentCase& c)
{
  SCOPED_TRACE(c.Name);
  Checked checked;
  const vi::TriangleSurface input = vi::ToTriangleSurface(c.Surface);
  vi::TubularStentParameters parameters;
  parameters.ProximalPoint = c.Proximal;
  parameters.DistalPoint = c.Distal;
  parameters.StentRadius = c.StentRadius;
  parameters.TransitionLength = c.TransitionLength;
  checked.Stent = vi::PlaceTubularStent(input, vi::ReadCenterlinePaths(c.Centerlines), parameters);
  const vi::TubularStentResult& stent = checked.Stent;
  EXPECT_TRUE(stent.Error.empty()) << stent.Error;
  if (!stent.Error.empty())
  {
    return checked;
  }
  vtkSmartPointer<vtkPolyData> output = vi::MakeSurfacePart(c.Surface, stent, std::vector<char>(stent.Triangles.size(), 1));
  checked.Output = output;

  // One connected, watertight-where-the-input-was manifold.
  vitest::ExpectOneCleanManifold(output);
  vitest::ExpectOpeningsKept(c.Surface, output);
  auto* originalIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));

  // Outside the transitions and the device, every vertex bit for bit; no
  // transition vertex was on or beyond its plane 2.
  std::set<vtkIdType> edited(stent.ProximalTransitionPoints.begin(), stent.ProximalTransitionPoints.end());
  edited.insert(stent.DistalTransitionPoints.begin(), stent.DistalTransitionPoints.end());
  const vtkIdType inputCount = c.Surface->GetNumberOfPoints();
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = originalIds->GetValue(v);
    if (original >= 0 && !edited.count(original))
    {
      EXPECT_TRUE(SameBits(PointOf(output, v), PointOf(c.Surface, original))) << "vertex " << original << " moved";
    }
  }
  auto beforeEnd = [&](const std::vector<vtkIdType>& moved, const vi::Point3& point, const vi::Point3& normal) {
    for (vtkIdType v : moved)
    {
      if (v < inputCount)
      {
        EXPECT_LT(normal.dot(PointOf(c.Surface, v) - point), 0.0) << "a vertex at or beyond plane 2 moved";
      }
    }
  };
  beforeEnd(stent.ProximalTransitionPoints, stent.ProximalEndPoint, stent.ProximalEndNormal);
  beforeEnd(stent.DistalTransitionPoints, stent.DistalEndPoint, stent.DistalEndNormal);

  // Circles on the cut planes, centred on the device's axis ends.
  for (vtkIdType v : stent.ProximalContour)
  {
    EXPECT_NEAR((stent.Points[v] - stent.DeviceAxis.front()).norm(), stent.ProximalRadius, 1e-9 * stent.ProximalRadius);
  }
  for (vtkIdType v : stent.DistalContour)
  {
    EXPECT_NEAR((stent.Points[v] - stent.DeviceAxis.back()).norm(), stent.DistalRadius, 1e-9 * stent.DistalRadius);
  }

  // A round device: its vertices at the prescribed radius from its axis.
  for (vtkIdType v : stent.DevicePoints)
  {
    const vi::PolylineLocation at = vi::ClosestPointOnPolyline(stent.DeviceAxis, stent.Points[v]);
    const double radius = vi::InterpolateAt(stent.DeviceRadii, at);
    EXPECT_NEAR(at.Distance, radius, 0.01 * radius);
  }
  if (c.StentRadius > 0.0)
  {
    for (double radius : stent.DeviceRadii)
    {
      EXPECT_NEAR(radius, c.StentRadius, 1e-12 * c.StentRadius);
    }
  }

  // New triangles: well shaped, sized like the patient's wall next to them
  // (the input's triangles within two radii of the device's ends).
  double wallEdge = 0.0;
  int wallEdges = 0;
  std::set<vtkIdType> contour(stent.ProximalContour.begin(), stent.ProximalContour.end());
  contour.insert(stent.DistalContour.begin(), stent.DistalContour.end());
  for (vtkIdType cell = 0; cell < c.Surface->GetNumberOfCells(); ++cell)
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    c.Surface->GetPolys()->GetCellAtId(cell, count, ids);
    const vi::Point3 a = PointOf(c.Surface, ids[0]);
    if ((a - stent.DeviceAxis.front()).norm() < 2.0 * stent.ProximalRadius ||
      (a - stent.DeviceAxis.back()).norm() < 2.0 * stent.DistalRadius)
    {
      for (int k = 0; k < 3; ++k)
      {
        wallEdge += (PointOf(c.Surface, ids[k]) - PointOf(c.Surface, ids[(k + 1) % 3])).norm();
        ++wallEdges;
      }
    }
  }
  wallEdge /= std::max(1, wallEdges);
  double worstAngle = 180.0, shortest = 1e300, longest = 0.0;
  for (std::size_t t = 0; t < stent.Triangles.size(); ++t)
  {
    if (stent.Region[t] != 2)
    {
      continue;
    }
    const vi::Triangle& tri = stent.Triangles[t];
    const vi::Point3 &a = stent.Points[tri[0]], &b = stent.Points[tri[1]], &d = stent.Points[tri[2]];
    worstAngle = std::min(worstAngle, MinimumAngle(a, b, d));
    for (const auto& edge : { b - a, d - b, a - d })
    {
      shortest = std::min(shortest, edge.norm());
      longest = std::max(longest, edge.norm());
    }
  }
  EXPECT_GE(worstAngle, 25.0);
  EXPECT_GE(shortest, 0.5 * wallEdge);
  EXPECT_LE(longest, 2.0 * wallEdge);
  std::cout << c.Name << ": " << output->GetNumberOfCells() << " triangles, device " << stent.DevicePoints.size()
            << " vertices, worst angle " << worstAngle << " deg, edges " << shortest / wallEdge << "-"
            << longest / wallEdge << " of the wall's\n";

  EXPECT_TRUE(TetGenMeshes(output, c.Name)) << "TetGen failed";
  return checked;
}

} // namespace

class StentOfPhantom : public ::testing::TestWithParam<int>
{
};

TEST_P(StentOfPhantom, KeepsEveryPromise)
{
  StentCase c = PhantomCase(GetParam());
  if (GetParam() == vtkVesselPhantomSource::CORONARY_STENOSIS)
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
  ::testing::Values(vtkVesselPhantomSource::THORACIC_ANEURYSM, vtkVesselPhantomSource::COARCTATION,
    vtkVesselPhantomSource::CORONARY_STENOSIS),
  [](const ::testing::TestParamInfo<int>& info) { return vitest::ModelName(info.param); });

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
  vtkNew<vtkVirtualStent> stent;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(stent);
  stent->SetInputData(c.Surface);
  stent->SetCenterlineData(c.Centerlines);
  stent->SetProximalPoint(c.Proximal.data());
  stent->SetDistalPoint(c.Distal.data());
  stent->SetStentRadius(c.StentRadius);
  stent->SetTransitionLength(c.TransitionLength);
  stent->Update();
  ASSERT_EQ(messages->Errors.size(), 1u);
  EXPECT_NE(messages->Errors[0].find(mentions), std::string::npos) << messages->Errors[0];
  EXPECT_EQ(stent->GetOutput()->GetNumberOfPoints(), 0);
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

  // A device a fifth narrower than the 4 mm Tube, blended in over half a
  // radius: the transitions would fold the wall (found by a random search).
  StentCase narrow = PhantomCase(vtkVesselPhantomSource::TUBE);
  const std::vector<vi::CenterlinePath> tube = vi::ReadCenterlinePaths(narrow.Centerlines);
  narrow.Proximal = tube[0].Points[87];
  narrow.Distal = tube[0].Points[191];
  narrow.StentRadius = 3.2;
  narrow.TransitionLength = 2.0;
  ExpectStentError(narrow, "fold the wall");
}
