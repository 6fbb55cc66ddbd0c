#include "JoinChecks.h"

#include "viBranchTube.h"
#include "viTestUtilities.h"

#include "viBoundaryLoops.h"
#include "viConventions.h"
#include "viJoinInputs.h"
#include "vtkVesselPhantomSource.h"

#include <vtkCellData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSelectEnclosedPoints.h>
#include <vtkStaticCellLocator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace jointest
{

using vi::Point3;

JoinCase PhantomCase(int triangulation, bool capped, double degrees)
{
  vitest::PhantomMesh mesh;
  mesh.Triangulation = triangulation;
  mesh.Capped = capped;
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::CORONARY_STENOSIS, 1.0, 0, 1.0, mesh);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(phantom.Centerlines);
  // Past the distal landmark, leaving the bend's plane (z = 0) away from
  // the phantom's own side branch.
  const vitest::BranchPlace place = vitest::PlaceBranch(paths[0], 38.0, degrees, Point3::UnitZ());
  JoinCase c;
  c.Name = vitest::TriangulationName(triangulation) + (capped ? "Capped" : "Open") + std::to_string(int(degrees));
  c.Main = phantom.Surface;
  c.BranchRadius = 0.35 * place.VesselRadius;
  c.Branch = vitest::MakeBranchTube(place.Start, place.Axis, c.BranchRadius, 3.0 * place.VesselRadius);
  return c;
}

vtkSmartPointer<vtkPolyData> BranchPolyData(const JoinCase& c)
{
  return vi::ToPolyData(c.Branch);
}

Joined Join(const JoinCase& c, const vi::JoinParameters& parameters)
{
  Joined joined;
  joined.Stacked = vi::StackJoinInputs(c.Main, BranchPolyData(c));
  joined.Surface = vi::JoinBranch(vi::ToTriangleSurface(c.Main), c.Branch, parameters);
  if (joined.Surface.Error.empty())
  {
    joined.Output = vi::MakeSurfacePart(
      joined.Stacked, joined.Surface, std::vector<char>(joined.Surface.Triangles.size(), 1));
  }
  return joined;
}

// Which of `points` lie inside the closed surface `closed`.
std::vector<char> Enclosed(vtkPolyData* closed, const std::vector<Point3>& points)
{
  vtkNew<vtkPoints> query;
  for (const Point3& p : points)
  {
    query->InsertNextPoint(p.data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(query);
  vtkNew<vtkSelectEnclosedPoints> select;
  select->SetInputData(cloud);
  select->SetSurfaceData(closed);
  select->CheckSurfaceOff();
  select->SetTolerance(1e-9);
  select->Update();
  std::vector<char> inside(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    inside[i] = static_cast<char>(select->IsInside(static_cast<vtkIdType>(i)));
  }
  return inside;
}

double Distance(vtkStaticCellLocator* locator, const Point3& p)
{
  double closest[3], distance2 = 0.0;
  vtkIdType cell = -1;
  int sub = 0;
  locator->FindClosestPoint(p.data(), closest, cell, sub, distance2);
  return std::sqrt(distance2);
}

vtkSmartPointer<vtkPolyData> Closed(vtkPolyData* surface)
{
  const bool open = !vi::ExtractBoundaryLoops(vi::ToTriangleSurface(surface)).empty();
  return open ? vitest::FillHoles(surface) : vitest::Copy(surface);
}

// The promises of a union: one clean manifold; both inputs' openings bit
// for bit; every main vertex farther than two branch radii from the
// junction there, bit for bit; every input vertex kept exactly when it
// lies outside the other input (up to the junction's cleanup).
double ExpectValidUnion(const JoinCase& c, const Joined& joined, bool cleaned)
{
  EXPECT_TRUE(joined.Surface.Error.empty()) << joined.Surface.Error;
  if (!joined.Surface.Error.empty())
  {
    return 0.0;
  }
  const vi::JoinedSurface& s = joined.Surface;
  vitest::ExpectOneCleanManifold(joined.Output);
  vitest::ExpectOpeningsKept(joined.Stacked, joined.Output);
  EXPECT_GT(s.JunctionTriangles, 0);

  auto* originalIds =
    vtkIdTypeArray::SafeDownCast(joined.Output->GetPointData()->GetArray(vi::OriginalPointIdsArray));
  if (!originalIds)
  {
    ADD_FAILURE() << "no " << vi::OriginalPointIdsArray;
    return 0.0;
  }
  const vtkIdType stackedPoints = joined.Stacked->GetNumberOfPoints();
  std::vector<char> inOutput(stackedPoints, 0), moved(stackedPoints, 0);
  for (vtkIdType v = 0; v < joined.Output->GetNumberOfPoints(); ++v)
  {
    const vtkIdType original = originalIds->GetValue(v);
    if (original >= 0)
    {
      inOutput[original] = 1;
      moved[original] = !vitest::SameBits(vitest::PointOf(joined.Output, v), vitest::PointOf(joined.Stacked, original));
    }
  }
  // Only the junction's vertices move (the cleanup's, and branch vertices
  // perturbed off a degenerate contact).
  std::vector<char> onJunction(s.Points.size(), 0);
  for (std::size_t t = 0; t < s.Triangles.size(); ++t)
  {
    if (s.Region[t] == vi::RegionValue(vi::Region::Junction))
    {
      for (vtkIdType v : s.Triangles[t])
      {
        onJunction[v] = 1;
      }
    }
  }
  for (vtkIdType v = 0; v < stackedPoints; ++v)
  {
    if (moved[v] && !(v >= s.MainPointCount && s.Perturbations > 0))
    {
      EXPECT_TRUE(onJunction[v]) << "vertex " << v << " moved off the junction";
    }
  }
  // The junction: the intersection points the join inserted.
  std::vector<Point3> junction(s.Points.begin() + s.InputPointCount(), s.Points.end());
  EXPECT_FALSE(junction.empty());
  vtkIdType far = 0;
  for (vtkIdType v = 0; v < s.MainPointCount; ++v)
  {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Point3& p : junction)
    {
      nearest = std::min(nearest, (p - s.Points[v]).norm());
    }
    if (nearest > 2.0 * c.BranchRadius)
    {
      ++far;
      EXPECT_TRUE(inOutput[v] && !moved[v]) << "main vertex " << v << " far from the junction is gone or moved";
    }
  }
  EXPECT_GT(far, s.MainPointCount / 2);

  // Kept exactly when outside the other input: main vertices against the
  // closed branch, branch vertices against the closed main surface.
  std::vector<Point3> mainPoints(s.Points.begin(), s.Points.begin() + s.MainPointCount);
  // The branch as joined (moved a little where contact was degenerate).
  vi::TriangleSurface branch = c.Branch;
  branch.Points.assign(s.Points.begin() + s.MainPointCount, s.Points.begin() + stackedPoints);
  const std::vector<Point3>& branchPoints = branch.Points;
  const vtkSmartPointer<vtkPolyData> closedBranch = Closed(vi::ToPolyData(branch));
  const vtkSmartPointer<vtkPolyData> closedMain = Closed(c.Main);
  const std::vector<char> mainInBranch = Enclosed(closedBranch, mainPoints);
  const std::vector<char> branchInMain = Enclosed(closedMain, branchPoints);
  vtkNew<vtkStaticCellLocator> branchLocator, mainLocator;
  branchLocator->SetDataSet(closedBranch);
  branchLocator->BuildLocator();
  mainLocator->SetDataSet(closedMain);
  mainLocator->BuildLocator();
  vtkIdType dropped[2] = { 0, 0 };
  for (vtkIdType v = 0; v < stackedPoints; ++v)
  {
    const bool isMain = v < s.MainPointCount;
    const bool inside = isMain ? mainInBranch[v] : branchInMain[v - s.MainPointCount];
    // A vertex on the other surface (degenerate contact, which Nef unites
    // as it is) may count as inside or not; where the branch was perturbed
    // off such a contact, so may those that near it.
    const double onSurface = (s.Perturbations > 0 ? 1e-2 : 1e-9) * c.BranchRadius;
    if (inside && Distance(isMain ? branchLocator : mainLocator, s.Points[v]) >= onSurface)
    {
      EXPECT_FALSE(inOutput[v]) << (isMain ? "main" : "branch") << " vertex " << v << " inside the other kept";
      ++dropped[isMain ? 0 : 1];
    }
  }
  // The branch's closed end is inside the main vessel.
  EXPECT_GT(dropped[1], 0);

  // The junction's worst angle.
  double worst = 180.0;
  for (std::size_t t = 0; t < s.Triangles.size(); ++t)
  {
    if (s.Region[t] != vi::RegionValue(vi::Region::Junction))
    {
      continue;
    }
    const vi::Triangle& tri = s.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const Point3 u = (s.Points[tri[(k + 1) % 3]] - s.Points[tri[k]]).normalized();
      const Point3 w = (s.Points[tri[(k + 2) % 3]] - s.Points[tri[k]]).normalized();
      const double angle = std::acos(std::clamp(u.dot(w), -1.0, 1.0)) * 180.0 / vi::Pi;
      worst = std::min(worst, angle);
    }
  }
  if (cleaned)
  {
    EXPECT_GE(worst, 15.0) << "junction triangles";
  }
  std::cout << c.Name << ": patch " << s.PatchTriangles << " triangles, junction " << s.JunctionTriangles
            << " (worst angle " << worst << " deg), perturbations " << s.Perturbations << ", dropped " << dropped[0]
            << " main and " << dropped[1] << " branch vertices\n";
  return worst;
}

bool VolumeMeshes(const Joined& joined, const std::string& name)
{
  return joined.Output && vitest::TetGenMeshes(joined.Output, "join_" + name);
}


} // namespace jointest
