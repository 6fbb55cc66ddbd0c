// vtkBisectBifurcation on the AbdominalAneurysm phantom cut above the
// aneurysm and in both iliacs (the three outer parts in one surface), with
// the default Y and with the phantom's centerline between the cuts, on
// both triangulations, open and capped, in mm and in cm, and on the real
// abdominal aorta cut where the bifurcated graft's test cuts it, its
// contours circularized by vtkMorphTransition (and, for soundness alone, as
// the split leaves them): one clean
// manifold (no self-intersections, none between the limbs or at the septum)
// whose only openings are the input's, bit for bit; every vertex off the
// contours and every input triangle bit for bit (caps with their
// ModelFaceID), a TetGen volume mesh when capped; the body's
// circles and the limbs' rings circular to 1 % of their radius; the septum
// in one plane at BisectionPosition; the limbs at the Y's angle (where
// they run free, or just past the septum where they are short); new
// triangles at least 20 degrees, their edges from half the finer
// contour's to twice the wall's next to them or the coarser contour's;
// and one error sentence with an empty output for bad input.
#include "viBisectBifurcation.h"
#include "viBoundaryLoops.h"
#include "viBridgeTube.h"
#include "viFilterInput.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkBisectBifurcation.h>
#include <vtkMorphTransition.h>
#include <vtkVesselCenterline.h>
#include <vtkVesselPhantomSource.h>

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
using vitest::CellPoints;
using vitest::Copy;
using vitest::Landmark;
using vitest::PointOf;
using vitest::SameBits;
using vitest::Split;

struct Bifurcation
{
  std::string Name; // also TetGen's scratch directory
  bool Capped = false;
  bool Circularized = false; // each cut part through vtkMorphTransition
  vtkSmartPointer<vtkPolyData> Surface; // the aorta above the cut and both iliacs below theirs
  vtkSmartPointer<vtkPolyData> Centerline; // the phantom's, parent cut to each child cut
};

// Cut above the aneurysm (ProximalPoint) and in both iliacs (DistalPoint1
// and 2), keep the outer parts. Each part comes from its own split, so its
// CutContour marks only its own cut.
// A cut part with its contour made a circle, evenly spaced, by
// vtkMorphTransition with its defaults.
vtkSmartPointer<vtkPolyData> Circularize(vtkPolyData* part, vtkPolyData* centerlines)
{
  vtkNew<vtkMorphTransition> morph;
  morph->SetInputData(part);
  morph->SetCenterlineData(centerlines);
  morph->Update();
  return Copy(morph->GetOutput());
}

// The three outer parts of `surface` cut at `proximal` and the two distal
// points (circularized or as the split leaves them), and its centerline
// between the cuts.
Bifurcation CutAt(const std::string& name, vtkPolyData* surface, vtkPolyData* centerlines, const vi::Point3& proximal,
  const vi::Point3 (&distal)[2], bool circularized)
{
  vtkNew<vtkAppendPolyData> append;
  const std::pair<vi::Point3, int> cuts[3] = { { proximal, 0 }, { distal[0], 1 }, { distal[1], 1 } };
  for (const auto& [at, side] : cuts)
  {
    const vtkSmartPointer<vtkPolyData> part = Split(surface, centerlines, at, side);
    append->AddInputData(circularized ? Circularize(part, centerlines) : part);
  }
  append->Update();
  Bifurcation cut;
  cut.Name = name + (circularized ? "Circularized" : "AsCut");
  cut.Circularized = circularized;
  cut.Surface = Copy(append->GetOutput());
  std::vector<vi::CenterlinePath> between;
  for (const vi::CenterlinePath& path : vi::ReadCenterlinePaths(centerlines))
  {
    const vi::PolylineLocation top = vi::ClosestPointOnPolyline(path.Points, proximal);
    const vi::PolylineLocation a = vi::ClosestPointOnPolyline(path.Points, distal[0]);
    const vi::PolylineLocation b = vi::ClosestPointOnPolyline(path.Points, distal[1]);
    vi::CenterlinePath piece;
    piece.Points = vi::PathBetween(path.Points, top.Abscissa, a.Distance < b.Distance ? a.Abscissa : b.Abscissa);
    piece.Radii.assign(piece.Points.size(), 0.0);
    between.push_back(piece);
  }
  cut.Centerline = vi::MakeCenterlinePolyData(between);
  return cut;
}

Bifurcation CutBifurcation(
  int triangulation, bool capped = false, int seed = 0, double unitScale = 1.0, bool circularized = true)
{
  vitest::PhantomMesh mesh;
  mesh.Triangulation = triangulation;
  mesh.Capped = capped;
  const vitest::Phantom phantom =
    vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM, 1.0, seed, unitScale, mesh);
  const vi::Point3 proximal = Landmark(phantom.Surface, "ProximalPoint");
  const vi::Point3 distal[2] = { Landmark(phantom.Surface, "DistalPoint1"), Landmark(phantom.Surface, "DistalPoint2") };
  Bifurcation cut = CutAt("AbdominalAneurysm" + vitest::TriangulationName(triangulation) +
      (capped ? "Capped" : "Open") + "Seed" + std::to_string(seed) + (unitScale == 1.0 ? "Mm" : "Cm"),
    phantom.Surface, phantom.Centerlines, proximal, distal, circularized);
  cut.Capped = capped;
  return cut;
}

struct Run
{
  vtkSmartPointer<vtkPolyData> Output;
  std::vector<std::string> Errors;
};

Run Bisect(vtkPolyData* surface, vtkPolyData* centerline, double position = 0.5, double limb1 = 0.0,
  double limb2 = 0.0)
{
  vtkNew<vtkBisectBifurcation> bisect;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(bisect);
  bisect->SetInputData(surface);
  if (centerline)
  {
    bisect->SetCenterlineData(centerline);
  }
  bisect->SetBisectionPosition(position);
  bisect->SetLimbRadius1(limb1);
  bisect->SetLimbRadius2(limb2);
  bisect->Update();
  return { Copy(bisect->GetOutput()), messages->Errors };
}

std::vector<std::vector<vtkIdType>> CutContours(vtkPolyData* surface)
{
  return vi::MarkedContours(surface, vi::ToTriangleSurface(surface));
}

double MeanEdge(vtkPolyData* data, const std::vector<vtkIdType>& loop)
{
  double sum = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    sum += (PointOf(data, loop[k]) - PointOf(data, loop[(k + 1) % loop.size()])).norm();
  }
  return sum / static_cast<double>(loop.size());
}


// Everything the filter promises, for one cut bifurcation.
// A capped result is also volume-meshed where `volumeMesh` says so (TetGen
// takes tens of seconds here). `limbsRunFree`: the limbs are long enough
// to run free of the septum and of the bend onto their children over a
// few rings, where the limbs' angle is measured. `limbsShort`: too short
// for that, they are held at the Y's angle just past the septum instead.
// `childrenNearTheSeptum`: each child's centre within a limb radius of the
// limbs' clearance from the plane between them, where they are not.
void CheckBisection(const Bifurcation& cut, vtkPolyData* centerline, double position, bool volumeMesh = false,
  bool limbsRunFree = false, bool limbsShort = false, bool childrenNearTheSeptum = false)
{
  SCOPED_TRACE(cut.Name + (centerline ? ", given centerline" : ", default Y") + ", position " +
    std::to_string(position));
  vtkPolyData* input = cut.Surface;
  const std::vector<std::vector<vtkIdType>> contours = CutContours(input);
  ASSERT_EQ(contours.size(), 3u) << "the test needs three cut contours";
  const Run run = Bisect(input, centerline, position);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  vtkPolyData* output = run.Output;
  ASSERT_GT(output->GetNumberOfCells(), input->GetNumberOfCells());
  auto* pointIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
  auto* cellIds = vtkIdTypeArray::SafeDownCast(output->GetCellData()->GetArray("vtkOriginalCellIds"));
  auto* region = vtkUnsignedCharArray::SafeDownCast(output->GetCellData()->GetArray("InterventionRegion"));
  ASSERT_TRUE(pointIds && cellIds && region);

  // Every input vertex once; off the contours bit for bit.
  std::vector<vtkIdType> outputOf(input->GetNumberOfPoints(), -1);
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = pointIds->GetValue(v);
    if (original >= 0)
    {
      ASSERT_EQ(outputOf[original], -1);
      outputOf[original] = v;
    }
  }
  std::vector<char> onContour(input->GetNumberOfPoints(), 0);
  double finest = 1e300, coarsest = 0.0;
  for (const std::vector<vtkIdType>& contour : contours)
  {
    for (vtkIdType v : contour)
    {
      onContour[v] = 1;
    }
    finest = std::min(finest, MeanEdge(input, contour));
    coarsest = std::max(coarsest, MeanEdge(input, contour));
  }
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    ASSERT_GE(outputOf[v], 0) << "input vertex " << v << " lost";
    if (!onContour[v])
    {
      EXPECT_TRUE(SameBits(PointOf(input, v), PointOf(output, outputOf[v]))) << "wall vertex " << v << " moved";
    }
  }

  // One clean manifold whose openings are the input's, bit for bit.
  const vi::IntegrityReport report = vitest::ExpectOneCleanManifold(output);
  std::set<std::set<vtkIdType>> openings;
  for (const vi::BoundaryLoop& loop : vi::ExtractBoundaryLoops(vi::ToTriangleSurface(input)))
  {
    if (!onContour[loop.PointIds.front()])
    {
      openings.insert(std::set<vtkIdType>(loop.PointIds.begin(), loop.PointIds.end()));
    }
  }
  ASSERT_EQ(openings.size(), cut.Capped ? 0u : 3u);
  const std::vector<vi::BoundaryLoop> outputLoops = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(output));
  EXPECT_EQ(outputLoops.size(), openings.size());
  for (const vi::BoundaryLoop& loop : outputLoops)
  {
    std::set<vtkIdType> originals;
    for (vtkIdType v : loop.PointIds)
    {
      originals.insert(pointIds->GetValue(v));
      EXPECT_TRUE(pointIds->GetValue(v) >= 0 &&
        SameBits(PointOf(output, v), PointOf(input, pointIds->GetValue(v))));
    }
    EXPECT_TRUE(openings.count(originals)) << "a boundary loop that is not an opening of the input";
  }

  // Every input triangle as it was (the caps with their ModelFaceID).
  vtkDataArray* faceIds = input->GetCellData()->GetArray("ModelFaceID");
  vtkDataArray* outputFaceIds = output->GetCellData()->GetArray("ModelFaceID");
  ASSERT_EQ(faceIds != nullptr, cut.Capped);
  ASSERT_EQ(outputFaceIds != nullptr, cut.Capped);
  std::vector<char> kept(input->GetNumberOfCells(), 0);
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    const vtkIdType original = cellIds->GetValue(cell);
    if (original < 0)
    {
      continue;
    }
    ASSERT_FALSE(kept[original]) << "input triangle " << original << " twice";
    kept[original] = 1;
    const auto ids = CellPoints(output, cell);
    const auto originalIds = CellPoints(input, original);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(pointIds->GetValue(ids[k]), originalIds[k]) << "input triangle " << original << " changed";
    }
    if (faceIds)
    {
      EXPECT_EQ(outputFaceIds->GetTuple1(cell), faceIds->GetTuple1(original));
    }
  }
  EXPECT_EQ(std::count(kept.begin(), kept.end(), 1), input->GetNumberOfCells()) << "input triangles lost";
  if (cut.Capped && volumeMesh)
  {
    EXPECT_TRUE(vitest::TetGenMeshes(output, cut.Name)) << "TetGen failed";
  }

  // The patient's wall next to the device: its triangles within two radii
  // of a contour's centre. A plane's section has about 1.7 vertices per wall
  // edge, so the contours alone would ask the device for edges finer than
  // the wall it continues.
  double wallEdge = 0.0;
  int wallEdges = 0;
  for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
  {
    const auto ids = CellPoints(input, cell);
    bool near = false;
    for (const std::vector<vtkIdType>& contour : contours)
    {
      vi::Point3 centre = vi::Point3::Zero();
      for (vtkIdType v : contour)
      {
        centre += PointOf(input, v);
      }
      centre /= static_cast<double>(contour.size());
      const double radius = (PointOf(input, contour.front()) - centre).norm();
      near = near || (PointOf(input, ids[0]) - centre).norm() < 2.0 * radius;
    }
    if (near)
    {
      for (int k = 0; k < 3; ++k)
      {
        wallEdge += (PointOf(input, ids[k]) - PointOf(input, ids[(k + 1) % 3])).norm();
        ++wallEdges;
      }
    }
  }
  wallEdge /= std::max(1, wallEdges);

  // New triangles: device region, at least 20 degrees, edges from half the
  // finer contour's to twice the wall's next to them or the coarser
  // contour's (as the tubular stent's are held).
  double worstAngle = 180.0, shortest = 1e300, longest = 0.0;
  vtkIdType deviceCells = 0;
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    if (cellIds->GetValue(cell) >= 0)
    {
      continue;
    }
    ++deviceCells;
    EXPECT_EQ(region->GetValue(cell), 2);
    const auto ids = CellPoints(output, cell);
    const vi::Point3 a = PointOf(output, ids[0]), b = PointOf(output, ids[1]), c = PointOf(output, ids[2]);
    worstAngle = std::min(worstAngle, vitest::MinimumAngle(a, b, c));
    for (double length : { (a - b).norm(), (b - c).norm(), (c - a).norm() })
    {
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
    }
  }
  if (cut.Circularized)
  {
    EXPECT_GE(worstAngle, 20.0);
    EXPECT_GE(shortest, 0.5 * finest);
    EXPECT_LE(longest, 2.0 * std::max(wallEdge, coarsest));
  }

  // The core's rings: body circles and limb rings circular to 1 %, the
  // septum in its plane, at BisectionPosition along the device centerline.
  vi::TriangleSurface surface = vi::ToTriangleSurface(input);
  vi::BisectionParameters parameters;
  parameters.BisectionPosition = position;
  if (centerline)
  {
    const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(centerline);
    parameters.Paths = { paths[0].Points, paths[1].Points };
  }
  const vi::BisectedSurface core = vi::BisectCutContours(surface, contours, parameters);
  ASSERT_TRUE(core.Error.empty()) << core.Error;
  const vi::BisectionResult& device = core.Device;
  double roundness = 0.0;
  for (std::size_t j = 1; j < device.BodyHalves.size(); ++j)
  {
    for (int i = 0; i < 2; ++i)
    {
      const double r = device.BodyCircleRadii[j - 1][i];
      for (vtkIdType v : device.BodyHalves[j][i])
      {
        const double off = std::abs((core.Points[v] - device.BodyCircleCenters[j - 1][i]).norm() - r) / r;
        roundness = std::max(roundness, off);
      }
    }
  }
  for (int i = 0; i < 2; ++i)
  {
    for (std::size_t k = 0; k < device.LimbRings[i].size(); ++k)
    {
      const double r = device.LimbRingRadii[i][k];
      for (vtkIdType v : device.LimbRings[i][k])
      {
        roundness = std::max(roundness, std::abs((core.Points[v] - device.LimbAxes[i][k]).norm() - r) / r);
      }
    }
  }
  EXPECT_LT(roundness, 0.01);
  ASSERT_GE(device.Septum.size(), 2u);
  for (vtkIdType v : device.Septum)
  {
    EXPECT_LT(std::abs((core.Points[v] - device.SeptumCenter).dot(device.SeptumNormal)), 1e-9 * finest);
  }
  if (centerline)
  {
    // Pi3 on the centerline at the given fraction of the paths' mean
    // length, within two edges (the paths are smoothed and bent onto the
    // contours' centres, which shortens them a little).
    double meanLength = 0.0, meanAbscissa = 0.0;
    for (const vi::CenterlinePath& path : vi::ReadCenterlinePaths(centerline))
    {
      meanAbscissa += 0.5 * vi::ClosestPointOnPolyline(path.Points, device.SeptumCenter).Abscissa;
      meanLength += 0.5 * vi::ArcLengths(path.Points).back();
    }
    EXPECT_NEAR(meanAbscissa, position * meanLength, 2.0 * coarsest);
  }
  // The limbs at the device centerline's angle: each limb's ring centres
  // fitted by a line over the middle half of the stretch where it runs
  // free (past where it leaves the other limb's side at the septum, before
  // where it bends onto its child's circle), against the device
  // centerline's limbs fitted over the same stretch, within a degree (the
  // limbs' axes lie on the smoothed centerline there). Before the limbs
  // followed it, they parted at two thirds of its angle or less (14.6
  // degrees against 23.2 with the default Y). Limbs too short for a free
  // stretch (the septum at 0.7 or more, the real aorta's) leave nothing to
  // measure here; they are measured just past the septum below.
  const vitest::LimbAngles limbs = vitest::MeasureLimbAngles(device);
  if (limbsRunFree)
  {
    EXPECT_GE(std::min(limbs.Rings[0], limbs.Rings[1]), 2u) << "no free stretch on a limb";
  }
  if (std::min(limbs.Rings[0], limbs.Rings[1]) >= 2)
  {
    EXPECT_NEAR(limbs.Device, limbs.Centerline, 1.0);
  }
  // Short limbs (no free stretch for the hold to leave) at the Y's angle
  // just past the septum: each limb's ring centres from two to three and a
  // half limb radii past Pi3 fitted by a line (vitest::MeasureLimbPartingAngles;
  // before two radii the limb is still turning from square to the septum),
  // against the device centerline as given over the same stretch, within
  // 2 degrees or a tenth of its angle: on the 60-degree Y's limbs, 5.6
  // radii long, the bend onto children whose contours face 37 degrees
  // apart reaches back into that stretch (62.6 there). Before, the limbs
  // left the septum side by side, held parallel until the Y's limbs stood
  // clear, and parted there at 12.7-17.7 degrees against 38.2-40.1 (the
  // septum at 0.7), 16.5 against 40.0 (the 40-degree Y), 58.8 against 60.0;
  // now at the Y's angle to 1e-4 but for the 60-degree Y.
  // Where a child's centre stands within a limb radius of the clearance
  // (the real aorta cut two radii into the iliacs) a Y whose limbs leave
  // its branch point cannot be kept: the device's limb starts a limb radius
  // and a little off the plane between the limbs and ends less than two off
  // it, four limb radii on, where the Y's limb climbs from the plane itself;
  // moved out beside the septum at the Y's angle, the limb folds in the
  // bend back onto its child (min angle 1.7 degrees, self-intersections).
  // The default Y's limbs start where the device's do, beside the septum,
  // and reach the children along their normals, so the device keeps its
  // angle: 18.30 degrees against 18.32 on the real aorta (before, with
  // limbs from the branch point, 14.6-16.5 against 41.3). A centerline as
  // given (the vessel's, parting at the crotch) still leaves the device
  // bending from the septum onto its child over its whole length, and what
  // is kept there is that the limbs part, at less than its angle (20.4-20.5
  // degrees against 45.1), and the filter says so in a warning that names
  // what to change; where the device follows its centerline it says
  // nothing.
  const vitest::LimbAngles parting = vitest::MeasureLimbPartingAngles(device);
  const vitest::LimbAngles ends = vitest::MeasureLimbEndAngles(device);
  if (!childrenNearTheSeptum || !centerline)
  {
    EXPECT_EQ(device.Warning, "");
  }
  if (limbsShort)
  {
    ASSERT_GE(std::min(parting.Rings[0], parting.Rings[1]), 2u) << "no rings two limb radii past the septum";
    EXPECT_NEAR(parting.Device, parting.Centerline, std::max(2.0, 0.1 * parting.Centerline));
  }
  if (childrenNearTheSeptum)
  {
    ASSERT_GE(std::min(parting.Rings[0], parting.Rings[1]), 2u) << "no rings two limb radii past the septum";
    if (centerline)
    {
      EXPECT_GT(parting.Device, 5.0);
      EXPECT_LT(parting.Device, parting.Centerline);
      EXPECT_NE(device.Warning.find("connect no centerline"), std::string::npos) << device.Warning;
    }
    else
    {
      EXPECT_GT(parting.Centerline, 5.0);
      EXPECT_NEAR(parting.Device, parting.Centerline, std::max(2.0, 0.1 * parting.Centerline));
    }
  }
  std::cout << cut.Name << (centerline ? ", given centerline" : ", default Y") << ", position " << position
            << ": past the septum the limbs part at " << parting.Device << " degrees, the Y at " << parting.Centerline
            << " (rings " << parting.Rings[0] << "+" << parting.Rings[1] << "), at the children's contours "
            << ends.Device << " against " << ends.Centerline << ", limbs "
            << device.LimbAbscissas[0].back() / device.LimbRingRadii[0][0] << " and "
            << device.LimbAbscissas[1].back() / device.LimbRingRadii[1][0] << " radii long\n";
  std::cout << cut.Name << (centerline ? ", given centerline" : ", default Y")
            << ", position " << position << ": limbs part at " << limbs.Device
            << " degrees, the device centerline's at " << limbs.Centerline
            << " (rings fitted " << limbs.Rings[0] << "+" << limbs.Rings[1]
            << ")\n";
  std::cout << cut.Name << (centerline ? ", given centerline" : ", default Y") << ", position " << position << ": "
            << deviceCells << " device triangles, " << device.BodyHalves.size() << " body rings, "
            << device.LimbRings[0].size() << "+" << device.LimbRings[1].size() << " limb rings, septum "
            << device.Septum.size() << " vertices; min angle " << worstAngle << " (whole surface "
            << report.MinimumAngle << "), edges " << shortest / finest << " of the finer contour's - "
            << longest / std::max(wallEdge, coarsest) << " of the wall's or the coarser contour's (wall edge " << wallEdge
            << ", contours " << finest << "-" << coarsest << "), roundness " << roundness << "\n";
}

} // namespace

// (triangulation, capped, seed, unit scale)
class BisectionOfPhantom : public ::testing::TestWithParam<std::tuple<int, bool, int, double>>
{
protected:
  Bifurcation Cut() const
  {
    const auto [triangulation, capped, seed, unitScale] = GetParam();
    return CutBifurcation(triangulation, capped, seed, unitScale);
  }
};

TEST_P(BisectionOfPhantom, DefaultY)
{
  const Bifurcation cut = this->Cut();
  CheckBisection(cut, nullptr, 0.5, true, true);
  CheckBisection(cut, nullptr, 0.7, false, false, cut.Circularized);
}

TEST_P(BisectionOfPhantom, PhantomCenterline)
{
  // The phantom's iliacs part about 70 % of the way from the upper cut.
  const Bifurcation cut = this->Cut();
  CheckBisection(cut, cut.Centerline, 0.8);
}

INSTANTIATE_TEST_SUITE_P(AbdominalAneurysm, BisectionOfPhantom,
  ::testing::Combine(::testing::Range(0, vitest::NumberOfPhantomTriangulations), ::testing::Bool(),
    ::testing::Values(0, 1), ::testing::Values(1.0, 10.0)),
  [](const auto& info) {
    return vitest::TriangulationName(std::get<0>(info.param)) + (std::get<1>(info.param) ? "Capped" : "Open") +
      "Seed" + std::to_string(std::get<2>(info.param)) + (std::get<3>(info.param) == 1.0 ? "Mm" : "Cm");
  });

TEST(BisectBifurcation, RealAbdominalAortaCutWhereTheGraftIsCut)
{
  const vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
  vtkNew<vtkVesselCenterline> centerline;
  centerline->SetInputData(surface);
  centerline->Update();
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(centerline->GetOutput());
  ASSERT_EQ(paths.size(), 2u);
  const double parting = vitest::PartingAbscissa(paths);
  const std::vector<double> arcA = vi::ArcLengths(paths[0].Points), arcB = vi::ArcLengths(paths[1].Points);
  const double radius = vi::InterpolateAt(paths[0].Radii, vi::LocateAbscissa(paths[0].Points, arcA, parting));
  const vi::Point3 proximal = vi::LocateAbscissa(paths[0].Points, arcA, parting - 6.0 * radius).Point;
  const vi::Point3 distal[2] = { vi::LocateAbscissa(paths[0].Points, arcA, parting + 2.0 * radius).Point,
    vi::LocateAbscissa(paths[1].Points, arcB, parting + 2.0 * radius).Point };
  for (bool circularized : { true, false })
  {
    const Bifurcation cut = CutAt("RealAbdominalAorta", surface, centerline->GetOutput(), proximal, distal, circularized);
    // The septum halfway: the paths part about 0.75 of the way from the
    // upper cut, and a septum nearer the iliac cuts, two radii below the
    // crotch, leaves the limbs too short to turn in.
    CheckBisection(cut, nullptr, 0.5, false, false, false, true);
    CheckBisection(cut, cut.Centerline, 0.5, false, false, false, true);
  }
}

TEST(BisectBifurcation, LimbsKeepTheAngleOfAGivenY)
{
  // A Y from the parent's centre to a branch point on the way to the
  // children's midpoint, placed so that its straight limbs to the
  // children's centres part at 20, 40 and 60 degrees; the septum at the
  // branch point. At 40 and 60 degrees the limbs (about 47 and 32 long,
  // 8.5 and 6 limb radii) leave each other's side and bend onto their
  // children with no free stretch between; they are held to the Y's angle
  // just past the septum instead.
  const Bifurcation cut = CutBifurcation(vtkVesselPhantomSource::SEGMENTATION);
  const std::vector<std::vector<vtkIdType>> contours = CutContours(cut.Surface);
  ASSERT_EQ(contours.size(), 3u);
  std::vector<vi::Point3> points;
  for (vtkIdType v = 0; v < cut.Surface->GetNumberOfPoints(); ++v)
  {
    points.push_back(PointOf(cut.Surface, v));
  }
  std::vector<vi::LoopCircle> circles;
  for (const std::vector<vtkIdType>& contour : contours)
  {
    circles.push_back(vi::MeasureCircle(points, contour));
  }
  std::sort(circles.begin(), circles.end(), [](const vi::LoopCircle& a, const vi::LoopCircle& b) {
    return a.Radius > b.Radius;
  });
  const vi::Point3 top = circles[0].Center;
  const vi::Point3 middle = 0.5 * (circles[1].Center + circles[2].Center);
  const double halfGap = 0.5 * (circles[1].Center - circles[2].Center).norm();
  for (double degrees : { 20.0, 40.0, 60.0 })
  {
    const double above = halfGap / std::tan(0.5 * degrees * vi::Pi / 180.0);
    const vi::Point3 branch = middle + above * (top - middle).normalized();
    std::vector<vi::CenterlinePath> y(2);
    for (int i = 0; i < 2; ++i)
    {
      for (const auto& [from, to] : { std::pair(top, branch), std::pair(branch, circles[1 + i].Center) })
      {
        for (int k = y[i].Points.empty() ? 0 : 1; k <= 40; ++k)
        {
          y[i].Points.push_back(from + (to - from) * (k / 40.0));
        }
      }
      y[i].Radii.assign(y[i].Points.size(), 0.0);
    }
    const double trunk = (branch - top).norm();
    const double limb = 0.5 * ((circles[1].Center - branch).norm() + (circles[2].Center - branch).norm());
    SCOPED_TRACE(std::to_string(degrees) + " degrees");
    CheckBisection(cut, vi::MakeCenterlinePolyData(y), trunk / (trunk + limb), false, degrees < 30.0, degrees > 30.0);
  }
}

TEST(BisectBifurcation, ContoursAsTheSplitLeavesThemGiveAValidSurface)
{
  // A plane's section of a segmentation puts contour vertices a hair
  // apart where it passes near a mesh vertex. Spaced evenly they would fold
  // the wall beside them, so they stay, and the triangles next to them are
  // as thin as the wall's there: only the surface's soundness is asserted.
  for (int seed : { 0, 1 })
  {
    CheckBisection(CutBifurcation(vtkVesselPhantomSource::SEGMENTATION, false, seed, 1.0, false), nullptr, 0.5);
  }
  CheckBisection(CutBifurcation(vtkVesselPhantomSource::SEGMENTATION, true, 1, 1.0, false), nullptr, 0.5, true);
}

namespace
{
void ExpectOneError(const Run& run, const std::string& part)
{
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors[0].find(part), std::string::npos) << run.Errors[0];
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(run.Output->GetNumberOfCells(), 0);
}
} // namespace

TEST(BisectBifurcation, AnythingButThreeCutContoursGetsOneErrorAndAnEmptyOutput)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM);
  ExpectOneError(Bisect(phantom.Surface, nullptr), "The surface has 0 cut contours");
  const vi::Point3 proximal = Landmark(phantom.Surface, "ProximalPoint");
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Split(phantom.Surface, phantom.Centerlines, proximal, 0));
  append->AddInputData(Split(phantom.Surface, phantom.Centerlines, Landmark(phantom.Surface, "DistalPoint1"), 1));
  append->Update();
  ExpectOneError(Bisect(append->GetOutput(), nullptr), "The surface has 2 cut contours");
}

TEST(BisectBifurcation, LimbsTooWideToStandApartGetOneErrorAndAnEmptyOutput)
{
  const Bifurcation cut = CutBifurcation(vtkVesselPhantomSource::SEGMENTATION);
  ExpectOneError(Bisect(cut.Surface, nullptr, 0.5, 16.0, 16.0), "The limbs overlap beyond the septum");
}

TEST(BisectBifurcation, AChildFacingAwayGetsOneErrorNamingTheSideBranchCase)
{
  // The second iliac's part turned by 100 degrees about its contour's
  // centre, across the plane of the bifurcation.
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM);
  const vi::Point3 distal2 = Landmark(phantom.Surface, "DistalPoint2");
  vtkNew<vtkTransform> turn;
  turn->PostMultiply();
  turn->Translate(-distal2.x(), -distal2.y(), -distal2.z());
  turn->RotateY(-100.0);
  turn->Translate(distal2.x(), distal2.y(), distal2.z());
  vtkNew<vtkTransformPolyDataFilter> turned;
  turned->SetInputData(Split(phantom.Surface, phantom.Centerlines, distal2, 1));
  turned->SetTransform(turn);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Split(phantom.Surface, phantom.Centerlines, Landmark(phantom.Surface, "ProximalPoint"), 0));
  append->AddInputData(Split(phantom.Surface, phantom.Centerlines, Landmark(phantom.Surface, "DistalPoint1"), 1));
  append->AddInputConnection(turned->GetOutputPort());
  append->Update();
  ExpectOneError(Bisect(append->GetOutput(), nullptr), "vtkJoinBranch");
}
