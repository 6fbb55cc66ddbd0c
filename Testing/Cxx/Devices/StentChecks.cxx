#include "StentChecks.h"

#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVirtualStent.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

namespace stenttest
{
namespace
{

constexpr double Pi = 3.14159265358979323846;


} // namespace

vi::TubularStentResult PlaceStent(const StentCase& c)
{
  vi::TubularStentParameters parameters;
  parameters.ProximalPoint = c.Proximal;
  parameters.DistalPoint = c.Distal;
  parameters.StentRadius = c.StentRadius;
  parameters.TransitionLength = c.TransitionLength;
  return vi::PlaceTubularStent(vi::ToTriangleSurface(c.Surface), vi::ReadCenterlinePaths(c.Centerlines), parameters);
}

FilterRun RunFilter(const StentCase& c)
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
  return { messages->Errors, stent->GetOutput() };
}

DeviceQuality ExpectEveryPromiseKept(
  const StentCase& c, const vi::TubularStentResult& stent, vtkPolyData* output, bool volumeMesh)
{
  DeviceQuality quality;
  using vitest::PointOf;
  using vitest::SameBits;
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
    quality.WorstRoundness = std::max(quality.WorstRoundness, std::abs(at.Distance - radius) / radius);
    EXPECT_NEAR(at.Distance, radius, 0.01 * radius);
  }
  if (c.StentRadius > 0.0)
  {
    for (double radius : stent.DeviceRadii)
    {
      EXPECT_NEAR(radius, c.StentRadius, 1e-12 * c.StentRadius);
    }
  }

  // New triangles: well shaped, and sized to what they are stitched to:
  // no edge shorter than half the finer cut contour's (the device's end
  // rings: the bridge refines towards the finer, and crowds rings on the
  // inside of a bend), nor longer than twice the wall's next to it (its
  // triangles within two radii of the device's ends) or the coarser
  // contour's, where the morph has stretched a contour onto a larger
  // device. One reference would not do for both: on a lofted mesh the
  // wall's mean edge mixes the ring spacing with axial edges three times as
  // long, and the device rightly takes the ring spacing.
  double finerContourEdge = 1e300, coarserContourEdge = 0.0;
  for (const std::vector<vtkIdType>* contour : { &stent.ProximalContour, &stent.DistalContour })
  {
    double edge = 0.0;
    for (std::size_t k = 0; k < contour->size(); ++k)
    {
      edge += (stent.Points[(*contour)[k]] - stent.Points[(*contour)[(k + 1) % contour->size()]]).norm();
    }
    edge /= static_cast<double>(std::max<std::size_t>(1, contour->size()));
    finerContourEdge = std::min(finerContourEdge, edge);
    coarserContourEdge = std::max(coarserContourEdge, edge);
  }
  double wallEdge = 0.0;
  int wallEdges = 0;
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
  double shortest = 1e300, longest = 0.0;
  for (std::size_t t = 0; t < stent.Triangles.size(); ++t)
  {
    if (stent.Region[t] != 2)
    {
      continue;
    }
    const vi::Triangle& tri = stent.Triangles[t];
    const vi::Point3 &a = stent.Points[tri[0]], &b = stent.Points[tri[1]], &d = stent.Points[tri[2]];
    quality.WorstAngle = std::min(quality.WorstAngle, vitest::MinimumAngle(a, b, d));
    for (const auto& edge : { b - a, d - b, a - d })
    {
      shortest = std::min(shortest, edge.norm());
      longest = std::max(longest, edge.norm());
    }
  }
  quality.ShortestEdge = shortest / finerContourEdge;
  quality.LongestEdge = longest / std::max(wallEdge, coarserContourEdge);
  EXPECT_GE(quality.WorstAngle, 25.0);
  EXPECT_GE(quality.ShortestEdge, 0.5);
  EXPECT_LE(quality.LongestEdge, 2.0);
  if (volumeMesh)
  {
    EXPECT_TRUE(vitest::TetGenMeshes(output, c.Name)) << "TetGen failed";
  }
  return quality;
}

Checked RunAndCheck(const StentCase& c)
{
  SCOPED_TRACE(c.Name);
  Checked checked;
  checked.Stent = PlaceStent(c);
  const vi::TubularStentResult& stent = checked.Stent;
  EXPECT_TRUE(stent.Error.empty()) << stent.Error;
  if (!stent.Error.empty())
  {
    return checked;
  }
  checked.Output = vi::MakeSurfacePart(c.Surface, stent, std::vector<char>(stent.Triangles.size(), 1));
  const DeviceQuality quality = ExpectEveryPromiseKept(c, stent, checked.Output, true);
  std::cout << c.Name << ": " << checked.Output->GetNumberOfCells() << " triangles, device "
            << stent.DevicePoints.size() << " vertices, worst angle " << quality.WorstAngle << " deg, edges "
            << quality.ShortestEdge << " of the finer contour's - " << quality.LongestEdge << " of the wall's or coarser contour's\n";
  return checked;
}

} // namespace stenttest
