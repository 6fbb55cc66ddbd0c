// vtkBridgeTube on vessels with a segment removed (split at ProximalPoint,
// split again at DistalPoint, the middle dropped; both sides morphed or
// not), with and without an axis on port 1: watertight (the only openings
// are the input's, no non-manifold edge), the wall bit for bit, the
// contours' vertices shared with the tube and kept on their contours, tube
// rings that are circles at the radius that varies linearly along the axis
// (within 1 %), InterventionRegion 2 on exactly the tube, consistently and
// outward oriented, no self-intersections; bad input; and the core's
// refusal of a radius that makes the tube cut into itself.
#include "viBoundaryLoops.h"
#include "viFilterInput.h"
#include "viBridgeTube.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkBridgeTube.h>
#include <vtkMorphTransition.h>
#include <vtkSplitByPlane.h>
#include <vtkVesselPhantomSource.h>

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
using vitest::Copy;
using vitest::Split;
using vitest::PointOf;
using vitest::SameBits;
using vitest::Landmark;
using vitest::CellPoints;


using vi::Pi;

vtkSmartPointer<vtkPolyData> Morph(vtkPolyData* part, vtkPolyData* centerlines)
{
  vtkNew<vtkMorphTransition> morph;
  morph->SetInputData(part);
  morph->SetCenterlineData(centerlines);
  morph->Update();
  return Copy(morph->GetOutput());
}

// A vessel with the segment between its ProximalPoint and DistalPoint cut
// out: the two sides in one surface, as vtkBridgeTube takes them.
struct RemovedSegment
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Axis; // the phantom's centerline between the cuts
};

RemovedSegment RemoveSegment(int model, int triangulation, bool morph)
{
  const vitest::Phantom phantom = vitest::MakePhantom(model, 1.0, 0, 1.0, { triangulation });
  vtkNew<vtkPolyData> traced;
  traced->DeepCopy(phantom.Surface);
  vtkNew<vtkDoubleArray> tracer;
  tracer->SetName("PointTracer");
  for (vtkIdType v = 0; v < traced->GetNumberOfPoints(); ++v)
  {
    tracer->InsertNextValue(0.25 * static_cast<double>(v));
  }
  traced->GetPointData()->AddArray(tracer);
  const vi::Point3 proximal = Landmark(phantom.Surface, "ProximalPoint");
  const vi::Point3 distal = Landmark(phantom.Surface, "DistalPoint");
  vtkSmartPointer<vtkPolyData> upstream = Split(traced, phantom.Centerlines, proximal, 0);
  vtkSmartPointer<vtkPolyData> downstream =
    Split(Split(traced, phantom.Centerlines, proximal, 1), phantom.Centerlines, distal, 1);
  if (morph)
  {
    upstream = Morph(upstream, phantom.Centerlines);
    downstream = Morph(downstream, phantom.Centerlines);
  }
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(upstream);
  append->AddInputData(downstream);
  append->Update();
  RemovedSegment removed;
  removed.Name = vitest::ModelName(model) + " (" + vitest::TriangulationName(triangulation) + ")" +
    (morph ? ", morphed" : ", as cut");
  removed.Surface = Copy(append->GetOutput());
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  const std::vector<vi::Point3>& line = paths[0].Points;
  vi::CenterlinePath between;
  between.Points = vi::PathBetween(line, vi::ClosestPointOnPolyline(line, proximal).Abscissa,
    vi::ClosestPointOnPolyline(line, distal).Abscissa);
  between.Radii.assign(between.Points.size(), 0.0);
  removed.Axis = vi::MakeCenterlinePolyData({ between });
  return removed;
}

struct BridgeRun
{
  vtkSmartPointer<vtkPolyData> Output;
  std::vector<std::string> Errors;
};

BridgeRun RunBridge(vtkPolyData* surface, vtkPolyData* axis, double firstRadius = 0.0, double secondRadius = 0.0)
{
  vtkNew<vtkBridgeTube> bridge;
  vtkNew<vitest::MessageCapture> messages;
  messages->Watch(bridge);
  bridge->SetInputData(surface);
  if (axis)
  {
    bridge->SetAxisData(axis);
  }
  bridge->SetFirstRadius(firstRadius);
  bridge->SetSecondRadius(secondRadius);
  bridge->Update();
  return { Copy(bridge->GetOutput()), messages->Errors };
}

// The surface's cut contours: its boundary loops that CutContour marks.
std::vector<std::vector<vtkIdType>> CutContours(vtkPolyData* surface)
{
  return vi::MarkedContours(surface, vi::ToTriangleSurface(surface));
}

struct Circle
{
  vi::Point3 Center = vi::Point3::Zero();
  vi::Point3 Normal = vi::Point3::UnitZ();
  double Radius = 0.0;
  double Deviation = 0.0;  // largest |distance from the centre - Radius|
  double Flatness = 0.0;   // largest distance from the plane
};

Circle MeasureRing(vtkPolyData* data, const std::vector<vtkIdType>& ring)
{
  Circle circle;
  for (vtkIdType v : ring)
  {
    circle.Center += PointOf(data, v);
  }
  circle.Center /= static_cast<double>(ring.size());
  vi::Point3 newell = vi::Point3::Zero();
  for (std::size_t k = 0; k < ring.size(); ++k)
  {
    newell += (PointOf(data, ring[k]) - circle.Center).cross(PointOf(data, ring[(k + 1) % ring.size()]) - circle.Center);
  }
  circle.Normal = newell.normalized();
  for (vtkIdType v : ring)
  {
    circle.Radius += (PointOf(data, v) - circle.Center).norm();
  }
  circle.Radius /= static_cast<double>(ring.size());
  for (vtkIdType v : ring)
  {
    const vi::Point3 d = PointOf(data, v) - circle.Center;
    circle.Deviation = std::max(circle.Deviation, std::abs(d.norm() - circle.Radius));
    circle.Flatness = std::max(circle.Flatness, std::abs(d.dot(circle.Normal)));
  }
  return circle;
}

// Everything the bridge promises, for one surface with a removed segment.
// Radii given (> 0) are the tube's at both ends.
void CheckBridge(const RemovedSegment& removed, vtkPolyData* axis, double endRadius = 0.0)
{
  SCOPED_TRACE(removed.Name + (axis ? ", axis on port 1" : ", straight axis"));
  vtkPolyData* input = removed.Surface;
  const std::vector<std::vector<vtkIdType>> contours = CutContours(input);
  ASSERT_EQ(contours.size(), 2u) << "the test needs two cut contours";
  const BridgeRun run = RunBridge(input, axis, endRadius, endRadius);
  ASSERT_TRUE(run.Errors.empty()) << run.Errors.front();
  vtkPolyData* output = run.Output;
  ASSERT_GT(output->GetNumberOfCells(), input->GetNumberOfCells());
  auto* pointIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
  auto* cellIds = vtkIdTypeArray::SafeDownCast(output->GetCellData()->GetArray("vtkOriginalCellIds"));
  ASSERT_TRUE(pointIds && cellIds);

  // Every input vertex once in the output, no contour vertex duplicated.
  std::vector<vtkIdType> outputOf(input->GetNumberOfPoints(), -1);
  std::vector<char> isNew(output->GetNumberOfPoints(), 0);
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = pointIds->GetValue(v);
    if (original < 0)
    {
      isNew[v] = 1;
      continue;
    }
    ASSERT_LT(original, input->GetNumberOfPoints());
    EXPECT_EQ(outputOf[original], -1) << "input vertex " << original << " twice in the output";
    outputOf[original] = v;
  }
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    ASSERT_GE(outputOf[v], 0) << "input vertex " << v << " lost";
  }

  // The wall bit for bit; contour vertices slid along their own contour
  // (to even spacing), in its plane.
  std::vector<char> onContour(input->GetNumberOfPoints(), 0);
  double meanRadius = 0.0;
  for (const std::vector<vtkIdType>& contour : contours)
  {
    const Circle before = MeasureRing(input, contour);
    meanRadius += 0.5 * before.Radius;
    std::vector<vi::Point3> polygon;
    for (vtkIdType v : contour)
    {
      onContour[v] = 1;
      polygon.push_back(PointOf(input, v));
    }
    polygon.push_back(polygon.front());
    for (vtkIdType v : contour)
    {
      const vi::Point3 after = PointOf(output, outputOf[v]);
      EXPECT_LT(vi::ClosestPointOnPolyline(polygon, after).Distance, 1e-9 * before.Radius)
        << "contour vertex " << v << " left its contour";
    }
  }
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    if (!onContour[v])
    {
      EXPECT_TRUE(SameBits(PointOf(input, v), PointOf(output, outputOf[v]))) << "wall vertex " << v << " moved";
    }
  }
  vtkDataArray* tracerBefore = input->GetPointData()->GetArray("PointTracer");
  vtkDataArray* tracerAfter = output->GetPointData()->GetArray("PointTracer");
  ASSERT_TRUE(tracerBefore && tracerAfter);
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    EXPECT_EQ(tracerAfter->GetTuple1(outputOf[v]), tracerBefore->GetTuple1(v)) << "point data of vertex " << v;
  }

  // Wall cells are the input's, with their InterventionRegion; tube cells
  // are new, region 2, and use only new vertices and contour vertices.
  auto* regionBefore = vtkUnsignedCharArray::SafeDownCast(input->GetCellData()->GetArray("InterventionRegion"));
  auto* region = vtkUnsignedCharArray::SafeDownCast(output->GetCellData()->GetArray("InterventionRegion"));
  ASSERT_NE(region, nullptr);
  std::vector<char> inTube(output->GetNumberOfPoints(), 0), inWall(output->GetNumberOfPoints(), 0);
  std::vector<vtkIdType> tubeCells;
  std::map<vtkIdType, std::set<vtkIdType>> tubeNeighbours;
  for (vtkIdType cell = 0; cell < output->GetNumberOfCells(); ++cell)
  {
    const auto ids = CellPoints(output, cell);
    const vtkIdType source = cellIds->GetValue(cell);
    if (source >= 0)
    {
      const auto inputIds = CellPoints(input, source);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(pointIds->GetValue(ids[k]), inputIds[k]) << "wall cell " << source << " changed";
        inWall[ids[k]] = 1;
      }
      EXPECT_EQ(region->GetValue(cell), regionBefore ? regionBefore->GetValue(source) : 0) << "wall cell " << source;
      continue;
    }
    tubeCells.push_back(cell);
    EXPECT_EQ(region->GetValue(cell), 2) << "tube cell " << cell;
    for (int k = 0; k < 3; ++k)
    {
      inTube[ids[k]] = 1;
      EXPECT_TRUE(isNew[ids[k]] || onContour[pointIds->GetValue(ids[k])]) << "a tube cell uses a wall vertex";
      tubeNeighbours[ids[k]].insert(ids[(k + 1) % 3]);
      tubeNeighbours[ids[(k + 1) % 3]].insert(ids[k]);
    }
  }
  for (vtkIdType v = 0; v < input->GetNumberOfPoints(); ++v)
  {
    if (onContour[v])
    {
      EXPECT_TRUE(inTube[outputOf[v]] && inWall[outputOf[v]]) << "contour vertex " << v << " not shared";
    }
  }

  // Watertight: a connected manifold whose only openings are the input's,
  // bit for bit; consistently oriented; no self-intersections.
  vitest::ExpectOneCleanManifold(output);
  std::set<std::set<vtkIdType>> openings;
  for (const vi::BoundaryLoop& loop : vi::ExtractBoundaryLoops(vi::ToTriangleSurface(input)))
  {
    if (!onContour[loop.PointIds.front()])
    {
      openings.insert(std::set<vtkIdType>(loop.PointIds.begin(), loop.PointIds.end()));
    }
  }
  const std::vector<vi::BoundaryLoop> outputLoops = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(output));
  EXPECT_EQ(outputLoops.size(), openings.size());
  for (const vi::BoundaryLoop& loop : outputLoops)
  {
    std::set<vtkIdType> originals;
    for (vtkIdType v : loop.PointIds)
    {
      originals.insert(pointIds->GetValue(v));
    }
    EXPECT_TRUE(openings.count(originals)) << "a boundary loop that is not an opening of the input";
  }

  // The rings: layers of the tube's vertices outward from the first
  // contour (each ring's vertices share triangles with the rings beside it
  // only), the last being the second contour.
  std::vector<std::vector<vtkIdType>> rings;
  std::vector<int> layer(output->GetNumberOfPoints(), -1);
  rings.emplace_back();
  for (vtkIdType v : contours[0])
  {
    rings[0].push_back(outputOf[v]);
    layer[outputOf[v]] = 0;
  }
  while (true)
  {
    std::vector<vtkIdType> next;
    for (vtkIdType v : rings.back())
    {
      for (vtkIdType w : tubeNeighbours[v])
      {
        if (layer[w] < 0)
        {
          layer[w] = static_cast<int>(rings.size());
          next.push_back(w);
        }
      }
    }
    if (next.empty())
    {
      break;
    }
    rings.push_back(next);
  }
  ASSERT_GE(rings.size(), 3u);
  std::set<vtkIdType> secondContour, lastRing(rings.back().begin(), rings.back().end());
  for (vtkIdType v : contours[1])
  {
    secondContour.insert(outputOf[v]);
  }
  EXPECT_EQ(lastRing, secondContour) << "the rings do not end at the second contour";

  // Each ring between: new vertices evenly round a circle, in a plane. The
  // axis through their centres (and the contours' centroids at the ends)
  // and the radius linear along it from one contour's to the other's (or
  // the radius given).
  std::vector<Circle> circles;
  for (std::size_t i = 0; i < rings.size(); ++i)
  {
    std::vector<vtkIdType> ordered = rings[i];
    if (i > 0 && i + 1 < rings.size())
    {
      for (vtkIdType v : ordered)
      {
        EXPECT_TRUE(isNew[v]) << "ring " << i << " holds an input vertex";
      }
      // In order round the ring, for its plane: by angle about its centroid.
      vi::Point3 centre = vi::Point3::Zero();
      for (vtkIdType v : ordered)
      {
        centre += PointOf(output, v) / static_cast<double>(ordered.size());
      }
      const vi::Point3 x = (PointOf(output, ordered[0]) - centre).normalized();
      const vi::Point3 y = (PointOf(output, ordered[1]) - centre).cross(x).cross(x).normalized();
      std::sort(ordered.begin(), ordered.end(), [&](vtkIdType a, vtkIdType b) {
        const vi::Point3 da = PointOf(output, a) - centre, db = PointOf(output, b) - centre;
        return std::atan2(da.dot(y), da.dot(x)) < std::atan2(db.dot(y), db.dot(x));
      });
    }
    else
    {
      ordered = i == 0 ? rings[0] : std::vector<vtkIdType>();
      if (i > 0)
      {
        for (vtkIdType v : contours[1])
        {
          ordered.push_back(outputOf[v]);
        }
      }
    }
    circles.push_back(MeasureRing(output, ordered));
    if (i > 0 && i + 1 < rings.size())
    {
      EXPECT_LT(circles.back().Deviation, 1e-9 * circles.back().Radius) << "ring " << i << " is not a circle";
      EXPECT_LT(circles.back().Flatness, 1e-9 * circles.back().Radius) << "ring " << i << " is not flat";
    }
  }
  std::vector<vi::Point3> centres;
  for (const Circle& circle : circles)
  {
    centres.push_back(circle.Center);
  }
  const std::vector<double> arc = vi::ArcLengths(centres);
  const double length = arc.back();
  const double firstRadius = endRadius > 0.0 ? endRadius : circles.front().Radius;
  const double secondRadius = endRadius > 0.0 ? endRadius : circles.back().Radius;
  auto linearRadius = [&](double s) { return firstRadius + (secondRadius - firstRadius) * s / length; };
  const double firstCount = static_cast<double>(rings.front().size()), secondCount = static_cast<double>(rings.back().size());
  // Distances from the axis through the rings' own centres: the first and
  // last segments, to the contours' centroids, lean (the contours' vertices
  // were moved along them after their centroids gave the axis its ends).
  const std::vector<vi::Point3> innerAxis(centres.begin() + 1, centres.end() - 1);
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < rings.size(); ++i)
  {
    EXPECT_NEAR(circles[i].Radius, linearRadius(arc[i]), 0.01 * linearRadius(arc[i])) << "ring " << i;
    EXPECT_LE(std::abs(static_cast<double>(rings[i].size()) - (firstCount + (secondCount - firstCount) * arc[i] / length)),
      1.5)
      << "ring " << i << " has " << rings[i].size() << " vertices";
    for (vtkIdType v : rings[i])
    {
      const vi::PolylineLocation at = vi::ClosestPointOnPolyline(innerAxis, PointOf(output, v));
      const double expected = linearRadius(arc[1] + at.Abscissa);
      worst = std::max(worst, std::abs(at.Distance - expected) / expected);
      EXPECT_NEAR(at.Distance, expected, 0.01 * expected) << "tube vertex " << v << " off the linear radius";
    }
  }
  // Outward, as the vessel's wall: every tube triangle faces away from the
  // axis.
  for (vtkIdType cell : tubeCells)
  {
    const auto ids = CellPoints(output, cell);
    const vi::Point3 a = PointOf(output, ids[0]), b = PointOf(output, ids[1]), c = PointOf(output, ids[2]);
    const vi::Point3 middle = (a + b + c) / 3.0;
    const vi::Point3 out = middle - vi::ClosestPointOnPolyline(innerAxis, middle).Point;
    EXPECT_GT(vi::TriangleNormal(a, b, c).dot(out), 0.0) << "tube cell " << cell << " faces the axis";
  }
  std::cout << removed.Name << (axis ? ", axis given" : ", straight") << ": " << rings.size() << " rings, "
            << tubeCells.size() << " tube triangles, radius within " << worst << " of linear, mean contour radius "
            << meanRadius << "\n";
}

} // namespace

// Each phantom case on both triangulations: a segmentation's and a lofted
// model's (long axial edges).
class BridgeOfPhantom : public ::testing::TestWithParam<int>
{
};

TEST_P(BridgeOfPhantom, ThoracicAneurysmMorphedOnBothSides)
{
  // As vtkVirtualStent composes it from the public filters.
  const RemovedSegment removed = RemoveSegment(vtkVesselPhantomSource::THORACIC_ANEURYSM, GetParam(), true);
  CheckBridge(removed, nullptr);
  CheckBridge(removed, removed.Axis);
}

TEST_P(BridgeOfPhantom, ThoracicAneurysmWithAGivenRadius)
{
  // The same radius at both ends: which end FirstRadius applies to is the
  // first marked contour the filter finds, not the start of the axis on
  // port 1 (the filter turns a given axis round to start there), so
  // different radii could not be told apart by the axis' direction.
  const RemovedSegment removed = RemoveSegment(vtkVesselPhantomSource::THORACIC_ANEURYSM, GetParam(), true);
  CheckBridge(removed, removed.Axis, 10.0);
}

TEST_P(BridgeOfPhantom, CoarctationAsCut)
{
  // Contours straight from the split: polygons, not circles.
  const RemovedSegment removed = RemoveSegment(vtkVesselPhantomSource::COARCTATION, GetParam(), false);
  CheckBridge(removed, removed.Axis);
  CheckBridge(removed, nullptr);
}

TEST_P(BridgeOfPhantom, TubeAlongItsBend)
{
  const RemovedSegment removed = RemoveSegment(vtkVesselPhantomSource::TUBE, GetParam(), true);
  CheckBridge(removed, removed.Axis);
}

TEST_P(BridgeOfPhantom, TheAxisMayRunEitherWay)
{
  // A centerline may come from either end: the same tube, bit for bit.
  const RemovedSegment removed = RemoveSegment(vtkVesselPhantomSource::COARCTATION, GetParam(), true);
  vtkNew<vtkPolyData> reversed;
  {
    std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(removed.Axis);
    std::reverse(paths[0].Points.begin(), paths[0].Points.end());
    std::reverse(paths[0].Radii.begin(), paths[0].Radii.end());
    reversed->DeepCopy(vi::MakeCenterlinePolyData(paths));
  }
  const BridgeRun forward = RunBridge(removed.Surface, removed.Axis);
  const BridgeRun backward = RunBridge(removed.Surface, reversed);
  ASSERT_TRUE(forward.Errors.empty() && backward.Errors.empty());
  ASSERT_GT(forward.Output->GetNumberOfPoints(), 0);
  ASSERT_EQ(forward.Output->GetNumberOfPoints(), backward.Output->GetNumberOfPoints());
  ASSERT_EQ(forward.Output->GetNumberOfCells(), backward.Output->GetNumberOfCells());
  for (vtkIdType v = 0; v < forward.Output->GetNumberOfPoints(); ++v)
  {
    ASSERT_TRUE(SameBits(PointOf(forward.Output, v), PointOf(backward.Output, v))) << "vertex " << v;
  }
}

INSTANTIATE_TEST_SUITE_P(Triangulations, BridgeOfPhantom, ::testing::Range(0, vitest::NumberOfPhantomTriangulations),
  [](const ::testing::TestParamInfo<int>& info) { return vitest::TriangulationName(info.param); });

namespace
{
void ExpectBridgeError(vtkPolyData* surface, const std::string& sentence)
{
  const BridgeRun run = RunBridge(surface, nullptr);
  ASSERT_EQ(run.Errors.size(), 1u);
  EXPECT_NE(run.Errors[0].find(sentence), std::string::npos) << run.Errors[0];
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(run.Output->GetNumberOfCells(), 0);
}

std::string ContourCountSentence(int count)
{
  return "The surface has " + std::to_string(count) +
    " cut contours (open loops marked by the point array CutContour); a bridge needs exactly two, for example both "
    "sides of a removed segment.";
}
} // namespace

TEST(BridgeTube, AnythingButTwoCutContoursGetsOneErrorAndAnEmptyOutput)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  ExpectBridgeError(tube.Surface, ContourCountSentence(0));
  const vi::Point3 proximal = Landmark(tube.Surface, "ProximalPoint"), distal = Landmark(tube.Surface, "DistalPoint");
  const vtkSmartPointer<vtkPolyData> upstream = Split(tube.Surface, tube.Centerlines, proximal, 0);
  ExpectBridgeError(upstream, ContourCountSentence(1));
  // Three: both sides of a removed segment and the far end of another cut.
  const vtkSmartPointer<vtkPolyData> downstream =
    Split(Split(tube.Surface, tube.Centerlines, proximal, 1), tube.Centerlines, distal, 1);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(upstream);
  append->AddInputData(downstream);
  append->AddInputData(Split(tube.Surface, tube.Centerlines, 0.5 * (proximal + distal), 1));
  append->Update();
  ExpectBridgeError(append->GetOutput(), ContourCountSentence(3));
}

TEST(BridgeTube, SidesFacingOppositeWaysGetOneErrorAndAnEmptyOutput)
{
  const RemovedSegment removed = RemoveSegment(vtkVesselPhantomSource::TUBE, vtkVesselPhantomSource::SEGMENTATION, false);
  // Turn the triangles of the side that holds the second contour inside
  // out.
  const std::vector<std::vector<vtkIdType>> contours = CutContours(removed.Surface);
  ASSERT_EQ(contours.size(), 2u);
  const std::vector<vi::Point3> ends = { PointOf(removed.Surface, contours[0][0]),
    PointOf(removed.Surface, contours[1][0]) };
  vtkNew<vtkCellArray> polys;
  for (vtkIdType cell = 0; cell < removed.Surface->GetNumberOfCells(); ++cell)
  {
    auto ids = CellPoints(removed.Surface, cell);
    const vi::Point3 a = PointOf(removed.Surface, ids[0]);
    if ((a - ends[1]).norm() < (a - ends[0]).norm())
    {
      std::swap(ids[1], ids[2]);
    }
    polys->InsertNextCell(3, ids.data());
  }
  vtkNew<vtkPolyData> inconsistent;
  inconsistent->DeepCopy(removed.Surface);
  inconsistent->SetPolys(polys);
  ExpectBridgeError(inconsistent,
    "The two sides of the cut are oriented inconsistently (their triangles face opposite ways); orient the surface "
    "consistently first, for example with vtkPolyDataNormals.");
}

TEST(BridgeTube, RefusesARadiusThatMakesTheTubeCutIntoItself)
{
  // Two circles of 32 vertices facing up at x = 0 and x = 20, joined by an
  // axis that rises, turns over with a bend radius of 10 and comes down.
  auto bridgeWithRadius = [](double radius) {
    vi::TriangleSurface surface;
    vi::BridgeParameters parameters;
    for (int end = 0; end < 2; ++end)
    {
      std::vector<vtkIdType>& loop = end == 0 ? parameters.First : parameters.Second;
      for (int k = 0; k < 32; ++k)
      {
        // Both ends run the same way seen from above: along the axis, which
        // turns over, that is opposite senses, as for one oriented surface.
        const double angle = 2.0 * Pi * k / 32.0;
        loop.push_back(static_cast<vtkIdType>(surface.Points.size()));
        surface.Points.emplace_back(20.0 * end + radius * std::cos(angle), radius * std::sin(angle), 0.0);
      }
    }
    parameters.Axis.emplace_back(0.0, 0.0, 0.0);
    for (int k = 0; k <= 40; ++k)
    {
      const double a = Pi * k / 40.0;
      parameters.Axis.emplace_back(10.0 - 10.0 * std::cos(a), 0.0, 10.0 + 10.0 * std::sin(a));
    }
    parameters.Axis.emplace_back(20.0, 0.0, 0.0);
    return vi::BuildBridgeTube(surface, parameters);
  };
  EXPECT_TRUE(bridgeWithRadius(4.0).Error.empty()) << bridgeWithRadius(4.0).Error;
  const vi::BridgeResult tooWide = bridgeWithRadius(12.0);
  EXPECT_NE(tooWide.Error.find("cut into itself"), std::string::npos) << tooWide.Error;
  EXPECT_TRUE(tooWide.Triangles.empty());
}
