// Transitions on lofted meshes, as SimVascular or CRIMSON make them: rings
// of vertices along the vessel, edges along the axis several times longer
// than around it. Plane 2 of a transition (paper section 5.2) then often has
// no wall vertex within a contour edge of it; it must still be found, from
// the section at c2 itself. Checked through vtkVirtualStent's core on a
// straight lofted tube and on a gently curved one with a narrowing, for
// several TransitionLengths and two loft aspects, with the stent test's
// promises; and through vtkMorphTransition on a lofted part.
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viMeshIntegrity.h"
#include "viPlaneSplit.h"
#include "viTestUtilities.h"
#include "viTransitionMorph.h"
#include "viTriangleSurface.h"
#include "viTubularStent.h"

#include <vtkMorphTransition.h>
#include <vtkSplitByPlane.h>
#include <vtkVirtualStent.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using vitest::PointOf;
using vitest::SameBits;

using vi::Pi;

// A vessel given by its axis (arc-length parametrised, with a unit frame
// square to it) and its radius along that axis.
struct LoftedVessel
{
  double Length = 60.0;
  double BendRadius = 0.0; // 0: straight along z; else an arc in the x-z plane
  double Radius = 1.5;
  double NarrowingDepth = 0.0; // fraction of the radius removed at the narrowing's middle
  double NarrowingAt = 30.0, NarrowingWidth = 3.0;

  vi::Point3 Axis(double s) const
  {
    if (this->BendRadius <= 0.0)
    {
      return { 0.0, 0.0, s };
    }
    const double angle = s / this->BendRadius;
    return { this->BendRadius * (1.0 - std::cos(angle)), 0.0, this->BendRadius * std::sin(angle) };
  }
  // The frame's first vector; the second is y throughout.
  vi::Point3 Across(double s) const
  {
    if (this->BendRadius <= 0.0)
    {
      return { 1.0, 0.0, 0.0 };
    }
    const double angle = s / this->BendRadius;
    return { std::cos(angle), 0.0, -std::sin(angle) };
  }
  double RadiusAt(double s) const
  {
    const double x = (s - this->NarrowingAt) / this->NarrowingWidth;
    return this->Radius * (1.0 - this->NarrowingDepth * std::exp(-x * x));
  }
};

// Rings of `columns` vertices, `aspect` times the circumferential edge apart
// along the axis, each quad split by the same diagonal (as a loft's
// tessellation does); open at both ends, facing outwards.
vtkSmartPointer<vtkPolyData> MakeLoftedTube(const LoftedVessel& vessel, int columns, double aspect)
{
  const double axialSpacing = aspect * 2.0 * Pi * vessel.Radius / columns;
  const int rings = static_cast<int>(std::round(vessel.Length / axialSpacing)) + 1;
  const double spacing = vessel.Length / (rings - 1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j < rings; ++j)
  {
    const double s = j * spacing;
    const vi::Point3 center = vessel.Axis(s), e1 = vessel.Across(s), e2(0.0, 1.0, 0.0);
    for (int i = 0; i < columns; ++i)
    {
      const double angle = 2.0 * Pi * i / columns;
      const vi::Point3 p = center + vessel.RadiusAt(s) * (std::cos(angle) * e1 + std::sin(angle) * e2);
      points->InsertNextPoint(p.data());
    }
  }
  vtkNew<vtkCellArray> triangles;
  auto id = [columns](int i, int j) { return static_cast<vtkIdType>(j * columns + (i % columns)); };
  for (int j = 0; j + 1 < rings; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const vtkIdType lower[3] = { id(i, j), id(i + 1, j), id(i + 1, j + 1) };
      const vtkIdType upper[3] = { id(i, j), id(i + 1, j + 1), id(i, j + 1) };
      triangles->InsertNextCell(3, lower);
      triangles->InsertNextCell(3, upper);
    }
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  return surface;
}

// The axis as a VMTK-style centerline: a polyline with
// MaximumInscribedSphereRadius (a ring's inscribed radius, r cos(pi / N)).
vtkSmartPointer<vtkPolyData> MakeCenterline(const LoftedVessel& vessel, int columns)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radii;
  radii->SetName("MaximumInscribedSphereRadius");
  const int count = static_cast<int>(std::round(vessel.Length / 0.25)) + 1;
  std::vector<vtkIdType> ids;
  for (int k = 0; k < count; ++k)
  {
    const double s = vessel.Length * k / (count - 1);
    ids.push_back(points->InsertNextPoint(vessel.Axis(s).data()));
    radii->InsertNextValue(vessel.RadiusAt(s) * std::cos(Pi / columns));
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  auto centerline = vtkSmartPointer<vtkPolyData>::New();
  centerline->SetPoints(points);
  centerline->SetLines(lines);
  centerline->GetPointData()->AddArray(radii);
  return centerline;
}

constexpr int Columns = 16; // 0.59 mm around a 1.5 mm vessel, like the real coronary branch's mean edge
const double TransitionLengths[] = { 0.5, 0.885, 1.5, 2.0, 3.0 };
const double LoftAspects[] = { 3.0, 6.0 };

// What the stent test promises (TestVirtualStent.cxx), for one lofted case.
void CheckStent(const LoftedVessel& vessel, double aspect, double transitionLength, double proximalAt,
  double distalAt, std::vector<std::string>& failures)
{
  std::ostringstream name;
  name << (vessel.NarrowingDepth > 0.0 ? "narrowing" : "tube") << ", aspect " << aspect << ", TransitionLength "
       << transitionLength;
  SCOPED_TRACE(name.str());
  const vtkSmartPointer<vtkPolyData> surface = MakeLoftedTube(vessel, Columns, aspect);
  const vtkSmartPointer<vtkPolyData> centerline = MakeCenterline(vessel, Columns);
  const vi::TriangleSurface input = vi::ToTriangleSurface(surface);
  vi::TubularStentParameters parameters;
  parameters.ProximalPoint = vessel.Axis(proximalAt);
  parameters.DistalPoint = vessel.Axis(distalAt);
  parameters.TransitionLength = transitionLength;
  const vi::TubularStentResult stent =
    vi::PlaceTubularStent(input, vi::ReadCenterlinePaths(centerline), parameters);
  EXPECT_TRUE(stent.Error.empty()) << stent.Error;
  if (!stent.Error.empty())
  {
    failures.push_back(name.str() + ": " + stent.Error);
    return;
  }
  const vtkSmartPointer<vtkPolyData> output =
    vi::MakeSurfacePart(surface, stent, std::vector<char>(stent.Triangles.size(), 1));

  // One connected manifold without self-intersections whose openings are
  // the input's, bit for bit.
  vitest::ExpectOneCleanManifold(output);
  auto* originalIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
  ASSERT_NE(originalIds, nullptr);
  vitest::ExpectOpeningsKept(surface, output);

  // Outside the transitions every vertex bit for bit; none on or beyond a
  // plane 2 moved.
  std::set<vtkIdType> edited(stent.ProximalTransitionPoints.begin(), stent.ProximalTransitionPoints.end());
  edited.insert(stent.DistalTransitionPoints.begin(), stent.DistalTransitionPoints.end());
  for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = originalIds->GetValue(v);
    if (original >= 0 && !edited.count(original))
    {
      EXPECT_TRUE(SameBits(PointOf(output, v), PointOf(surface, original))) << "vertex " << original << " moved";
    }
  }
  const vtkIdType inputCount = surface->GetNumberOfPoints();
  auto beforeEnd = [&](const std::vector<vtkIdType>& moved, const vi::Point3& point, const vi::Point3& normal) {
    EXPECT_NEAR(normal.norm(), 1.0, 1e-12);
    for (vtkIdType v : moved)
    {
      if (v < inputCount)
      {
        EXPECT_LT(normal.dot(PointOf(surface, v) - point), 0.0)
          << "a vertex at or beyond plane 2 moved: " << v << " at " << PointOf(surface, v).transpose() << ", plane 2 through "
          << point.transpose() << " normal " << normal.transpose();
      }
    }
  };
  beforeEnd(stent.ProximalTransitionPoints, stent.ProximalEndPoint, stent.ProximalEndNormal);
  beforeEnd(stent.DistalTransitionPoints, stent.DistalEndPoint, stent.DistalEndNormal);

  // Plane 2 crosses the axis about TransitionLength beyond its cut: within
  // an axial edge (a plane through a wall vertex) and its 20-degree tilt.
  const double axialSpacing = aspect * 2.0 * Pi * vessel.Radius / Columns;
  const double slack = axialSpacing + 1.34 * vessel.Radius * std::tan(20.0 * Pi / 180.0);
  auto crossing = [&](const vi::Point3& point, const vi::Point3& normal) {
    // The axis is monotone across the plane near it: bisect.
    double lo = 0.0, hi = vessel.Length;
    const double sign = normal.dot(vessel.Axis(lo) - point) < 0.0 ? 1.0 : -1.0;
    for (int k = 0; k < 80; ++k)
    {
      const double mid = 0.5 * (lo + hi);
      (sign * normal.dot(vessel.Axis(mid) - point) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  EXPECT_NEAR(crossing(stent.ProximalEndPoint, stent.ProximalEndNormal), proximalAt - transitionLength, slack);
  EXPECT_NEAR(crossing(stent.DistalEndPoint, stent.DistalEndNormal), distalAt + transitionLength, slack);

  // The cut contours on their circles.
  for (vtkIdType v : stent.ProximalContour)
  {
    EXPECT_NEAR((stent.Points[v] - stent.DeviceAxis.front()).norm(), stent.ProximalRadius, 1e-9 * stent.ProximalRadius);
  }
  for (vtkIdType v : stent.DistalContour)
  {
    EXPECT_NEAR((stent.Points[v] - stent.DeviceAxis.back()).norm(), stent.DistalRadius, 1e-9 * stent.DistalRadius);
  }
}

void ExpectNoFailures(const std::vector<std::string>& failures)
{
  std::ostringstream all;
  for (const std::string& failure : failures)
  {
    all << "\n  " << failure;
  }
  EXPECT_TRUE(failures.empty()) << failures.size() << " cases failed:" << all.str();
}

// The stent between the two abscissas at every loft aspect and transition
// length, every failure reported at once.
void CheckStentForEveryAspectAndLength(const LoftedVessel& vessel, double proximal, double distal)
{
  std::vector<std::string> failures;
  for (double aspect : LoftAspects)
  {
    for (double length : TransitionLengths)
    {
      CheckStent(vessel, aspect, length, proximal, distal, failures);
    }
  }
  ExpectNoFailures(failures);
}

} // namespace

TEST(LoftedTransition, StentOnAStraightLoftedTubeForEveryTransitionLength)
{
  // Cuts between rings, at no multiple of either axial spacing.
  CheckStentForEveryAspectAndLength(LoftedVessel{}, 22.3, 37.9);
}

TEST(LoftedTransition, StentAcrossANarrowingOfACurvedLoftedTubeForEveryTransitionLength)
{
  LoftedVessel vessel;
  vessel.BendRadius = 40.0;
  vessel.NarrowingDepth = 0.4;
  CheckStentForEveryAspectAndLength(vessel, 21.7, 38.4);
}

TEST(LoftedTransition, VirtualStentFilterWithAVmtkCenterline)
{
  // The pipeline side: vtkVirtualStent with the centerline on port 1.
  LoftedVessel vessel;
  vessel.NarrowingDepth = 0.3;
  const vtkSmartPointer<vtkPolyData> surface = MakeLoftedTube(vessel, Columns, 6.0);
  const vtkSmartPointer<vtkPolyData> centerline = MakeCenterline(vessel, Columns);
  for (double length : { 1.5, 3.0 })
  {
    SCOPED_TRACE(length);
    vtkNew<vtkVirtualStent> stent;
    vtkNew<vitest::MessageCapture> messages;
    messages->Watch(stent);
    stent->SetInputData(surface);
    stent->SetCenterlineData(centerline);
    stent->SetProximalPoint(vessel.Axis(22.3).data());
    stent->SetDistalPoint(vessel.Axis(37.9).data());
    stent->SetTransitionLength(length);
    stent->Update();
    EXPECT_TRUE(messages->Errors.empty()) << messages->Errors.front();
    vtkPolyData* output = stent->GetOutput();
    ASSERT_GT(output->GetNumberOfCells(), 0);
    vitest::ExpectOneCleanManifold(output);
    EXPECT_EQ(vi::ExtractBoundaryLoops(vi::ToTriangleSurface(output)).size(), 2u);
  }
}

TEST(LoftedTransition, MorphTransitionOnALoftedPart)
{
  const LoftedVessel vessel;
  for (double aspect : LoftAspects)
  {
    const vtkSmartPointer<vtkPolyData> surface = MakeLoftedTube(vessel, Columns, aspect);
    const vtkSmartPointer<vtkPolyData> centerline = MakeCenterline(vessel, Columns);
    for (double length : TransitionLengths)
    {
      std::ostringstream name;
      name << "aspect " << aspect << ", TransitionLength " << length;
      SCOPED_TRACE(name.str());
      vtkNew<vtkSplitByPlane> split;
      split->SetInputData(surface);
      split->SetCenterlineData(centerline);
      split->SetOrigin(vessel.Axis(20.3).data());
      split->Update();
      vtkNew<vtkPolyData> part;
      part->DeepCopy(split->GetOutput(1)); // towards the far end, z > 20.3
      ASSERT_GT(part->GetNumberOfCells(), 0) << "the split failed";

      vtkNew<vtkMorphTransition> morph;
      vtkNew<vitest::MessageCapture> messages;
      messages->Watch(morph);
      morph->SetInputData(part);
      morph->SetCenterlineData(centerline);
      morph->SetTransitionLength(length);
      morph->Update();
      ASSERT_TRUE(messages->Errors.empty()) << messages->Errors.front();
      vtkPolyData* output = morph->GetOutput();
      ASSERT_EQ(output->GetNumberOfPoints(), part->GetNumberOfPoints());
      vitest::ExpectOneCleanManifold(output);
      auto* originalIds = vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
      ASSERT_NE(originalIds, nullptr);

      // The same morph through its core, for plane 2: every vertex the
      // filter moved is one the core moved, strictly between the planes;
      // every other is bit for bit.
      const vi::TriangleSurface partSurface = vi::ToTriangleSurface(part);
      std::vector<vtkIdType> contour;
      vtkDataArray* marks = part->GetPointData()->GetArray("CutContour");
      ASSERT_NE(marks, nullptr);
      const std::vector<vi::BoundaryLoop> loops = vi::ExtractBoundaryLoops(partSurface);
      for (const vi::BoundaryLoop& loop : loops)
      {
        if (marks->GetTuple1(loop.PointIds.front()) != 0.0)
        {
          contour = loop.PointIds;
        }
      }
      ASSERT_GE(contour.size(), 3u);
      const vi::MorphedPart core =
        vi::MorphCutContour(partSurface, vi::ReadCenterlinePaths(centerline), contour, 0.0, length);
      ASSERT_TRUE(core.Error.empty()) << core.Error;
      const vi::TransitionResult& transition = core.Transition;
      std::set<vtkIdType> moved(transition.Moved.begin(), transition.Moved.end());
      const std::set<vtkIdType> onContour(contour.begin(), contour.end());
      for (vtkIdType v = 0; v < output->GetNumberOfPoints(); ++v)
      {
        const vtkIdType original = originalIds->GetValue(v);
        const vi::Point3 before = PointOf(part, original), after = PointOf(output, v);
        EXPECT_TRUE(SameBits(after, core.Points[original])) << "filter and core disagree at " << original;
        if (!moved.count(original))
        {
          EXPECT_TRUE(SameBits(before, after)) << "vertex " << original << " outside the transition moved";
        }
        else if (!onContour.count(original))
        {
          EXPECT_GT(transition.FirstNormal.dot(before - transition.FirstCenter), 0.0);
          EXPECT_LT(transition.SecondNormal.dot(before - transition.SecondPoint), 0.0)
            << "a vertex at or beyond plane 2 moved";
        }
      }
      // Plane 2 about TransitionLength beyond the cut (straight axis: z).
      const double axialSpacing = aspect * 2.0 * Pi * vessel.Radius / Columns;
      const double along = transition.SecondPoint.z() - 20.3 +
        (transition.SecondNormal.x() * transition.SecondPoint.x() +
          transition.SecondNormal.y() * transition.SecondPoint.y()) /
          transition.SecondNormal.z();
      EXPECT_NEAR(along, length, axialSpacing + 1.34 * vessel.Radius * std::tan(20.0 * Pi / 180.0));
      for (vtkIdType v : contour)
      {
        EXPECT_NEAR((core.Points[v] - transition.FirstCenter).norm(), transition.Radius, 1e-9 * transition.Radius);
      }
    }
  }
}
