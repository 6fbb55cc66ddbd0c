#include "viOpenings.h"
#include "viConventions.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace vi
{
namespace
{
Point3 TriangleNormal(vtkPolyData* surface, vtkIdType cell, double* area = nullptr)
{
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  surface->GetCellPoints(cell, npts, pts);
  Point3 a, b, c;
  surface->GetPoint(pts[0], a.data());
  surface->GetPoint(pts[1], b.data());
  surface->GetPoint(pts[2], c.data());
  const Point3 n = (b - a).cross(c - a);
  if (area)
  {
    *area = 0.5 * n.norm();
  }
  return n.norm() > 0.0 ? Point3(n.normalized()) : Point3::Zero();
}

// The border of a set of cells, as a loop, or empty when it is not one loop.
BoundaryLoop BorderOf(vtkPolyData* surface, const std::vector<vtkIdType>& cells)
{
  auto key = [](vtkIdType a, vtkIdType b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  std::vector<std::pair<vtkIdType, vtkIdType>> halfEdges;
  for (vtkIdType cell : cells)
  {
    vtkIdType npts = 0;
    const vtkIdType* pts = nullptr;
    surface->GetCellPoints(cell, npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      halfEdges.emplace_back(pts[k], pts[(k + 1) % npts]);
      ++uses[key(pts[k], pts[(k + 1) % npts])];
    }
  }
  std::map<vtkIdType, vtkIdType> next;
  for (const auto& [a, b] : halfEdges)
  {
    if (uses[key(a, b)] == 1)
    {
      // The wall next to the cap runs the other way: follow its direction.
      next[b] = a;
    }
  }
  BoundaryLoop loop;
  if (next.empty())
  {
    return loop;
  }
  const vtkIdType start = next.begin()->first;
  vtkIdType current = start;
  do
  {
    loop.PointIds.push_back(current);
    auto it = next.find(current);
    if (it == next.end())
    {
      return BoundaryLoop{};
    }
    current = it->second;
  } while (current != start && loop.PointIds.size() <= next.size());
  if (loop.PointIds.size() != next.size())
  {
    return BoundaryLoop{}; // several loops: not a cap
  }
  MeasureLoop(ToTriangleSurface(surface).Points, loop);
  return loop;
}

// Groups of edge-connected cells: by ModelFaceID when present, otherwise
// planar regions (neighbour normals within a fraction of a degree).
std::vector<std::vector<vtkIdType>> CapCandidates(vtkPolyData* surface)
{
  std::vector<std::vector<vtkIdType>> groups;
  const vtkIdType numberOfCells = surface->GetNumberOfCells();
  vtkDataArray* faceIds = surface->GetCellData()->GetArray(ModelFaceIDArray);
  if (faceIds)
  {
    std::map<long long, std::vector<vtkIdType>> byId;
    for (vtkIdType c = 0; c < numberOfCells; ++c)
    {
      byId[static_cast<long long>(faceIds->GetTuple1(c))].push_back(c);
    }
    auto wall = std::max_element(byId.begin(), byId.end(),
      [](const auto& x, const auto& y) { return x.second.size() < y.second.size(); });
    for (auto& [id, cells] : byId)
    {
      if (id != wall->first)
      {
        groups.push_back(std::move(cells));
      }
    }
    return groups;
  }

  surface->BuildLinks();
  std::vector<Point3> normals(numberOfCells);
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    normals[c] = TriangleNormal(surface, c);
  }
  const double flat = std::cos(0.5 * M_PI / 180.0);
  std::vector<int> region(numberOfCells, -1);
  auto neighbours = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType seed = 0; seed < numberOfCells; ++seed)
  {
    if (region[seed] >= 0)
    {
      continue;
    }
    std::vector<vtkIdType> members{ seed };
    region[seed] = static_cast<int>(groups.size());
    for (std::size_t i = 0; i < members.size(); ++i)
    {
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      surface->GetCellPoints(members[i], npts, pts);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        surface->GetCellEdgeNeighbors(members[i], pts[k], pts[(k + 1) % npts], neighbours);
        for (vtkIdType n = 0; n < neighbours->GetNumberOfIds(); ++n)
        {
          const vtkIdType other = neighbours->GetId(n);
          if (region[other] < 0 && normals[other].dot(normals[seed]) > flat)
          {
            region[other] = region[seed];
            members.push_back(other);
          }
        }
      }
    }
    groups.push_back(std::move(members));
  }
  // A cap meets the wall at a crease; a flat patch of the wall runs on
  // smoothly. Keep the regions whose border creases by more than 45
  // degrees on average.
  std::vector<std::vector<vtkIdType>> caps;
  for (auto& g : groups)
  {
    if (g.size() < 3)
    {
      continue;
    }
    const int id = region[g.front()];
    double crease = 0.0;
    int borderEdges = 0;
    for (vtkIdType c : g)
    {
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      surface->GetCellPoints(c, npts, pts);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        surface->GetCellEdgeNeighbors(c, pts[k], pts[(k + 1) % npts], neighbours);
        for (vtkIdType n = 0; n < neighbours->GetNumberOfIds(); ++n)
        {
          if (region[neighbours->GetId(n)] != id)
          {
            crease += std::acos(std::clamp(normals[c].dot(normals[neighbours->GetId(n)]), -1.0, 1.0));
            ++borderEdges;
          }
        }
      }
    }
    if (borderEdges > 0 && crease / borderEdges > 0.25 * M_PI)
    {
      caps.push_back(std::move(g));
    }
  }
  return caps;
}
} // namespace

OpeningsResult FindOpenings(vtkPolyData* surface)
{
  OpeningsResult result;
  for (BoundaryLoop& loop : ExtractBoundaryLoops(ToTriangleSurface(surface)))
  {
    Opening opening;
    // Loops run with their triangles, so their normal points inward.
    opening.OutwardNormal = -loop.PlaneNormal;
    opening.Rim = std::move(loop);
    result.Openings.push_back(std::move(opening));
  }
  if (result.Openings.empty())
  {
    result.Capped = true;
    for (std::vector<vtkIdType>& cells : CapCandidates(surface))
    {
      BoundaryLoop rim = BorderOf(surface, cells);
      if (rim.PointIds.size() < 3)
      {
        continue;
      }
      Opening opening;
      Point3 areaNormal = Point3::Zero();
      for (vtkIdType c : cells)
      {
        double area = 0.0;
        const Point3 n = TriangleNormal(surface, c, &area);
        areaNormal += area * n;
      }
      opening.OutwardNormal = areaNormal.normalized();
      opening.Rim = std::move(rim);
      opening.CapCells = std::move(cells);
      result.Openings.push_back(std::move(opening));
    }
    if (result.Openings.empty())
    {
      result.Error = "The surface is closed and has no caps (no ModelFaceID array and no planar faces); "
                     "open it at its inlet and outlets, or cap them flat.";
    }
  }
  std::sort(result.Openings.begin(), result.Openings.end(),
    [](const Opening& a, const Opening& b) { return a.Rim.Area > b.Rim.Area; });

  // The normals above assume outward-facing triangles; segmentations come
  // either way, so ask the closed surface's volume.
  if (!result.Openings.empty() && SignedVolume(CloseOpenings(surface, result)) < 0.0)
  {
    result.InwardOriented = true;
    for (Opening& opening : result.Openings)
    {
      opening.OutwardNormal = -opening.OutwardNormal;
    }
  }
  return result;
}

double SignedVolume(vtkPolyData* closed)
{
  double volume = 0.0;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkCellArray* polys = closed->GetPolys();
  Point3 origin;
  closed->GetPoint(0, origin.data());
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    Point3 a, b, c;
    closed->GetPoint(pts[0], a.data());
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      closed->GetPoint(pts[k], b.data());
      closed->GetPoint(pts[k + 1], c.data());
      volume += (a - origin).dot((b - origin).cross(c - origin)) / 6.0;
    }
  }
  return volume;
}

vtkSmartPointer<vtkPolyData> CloseOpenings(vtkPolyData* surface, const OpeningsResult& openings)
{
  auto closed = vtkSmartPointer<vtkPolyData>::New();
  if (openings.Capped)
  {
    closed->ShallowCopy(surface);
    return closed;
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->DeepCopy(surface->GetPoints());
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->DeepCopy(surface->GetPolys());
  for (const Opening& opening : openings.Openings)
  {
    const vtkIdType centre = points->InsertNextPoint(opening.Rim.Centroid.data());
    const std::vector<vtkIdType>& rim = opening.Rim.PointIds;
    for (std::size_t i = 0; i < rim.size(); ++i)
    {
      // The rim runs with the wall's triangles; the cap runs against it.
      const vtkIdType triangle[3] = { rim[(i + 1) % rim.size()], rim[i], centre };
      polys->InsertNextCell(3, triangle);
    }
  }
  closed->SetPoints(points);
  closed->SetPolys(polys);
  return closed;
}

} // namespace vi
