#include "viOpenings.h"
#include "viConventions.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace vi
{
namespace
{
// The unit normal of triangle t (zero when degenerate), and its area.
Point3 UnitNormal(const TriangleSurface& surface, std::size_t t, double* area = nullptr)
{
  const Triangle& tri = surface.Triangles[t];
  const Point3 n = TriangleNormal(surface.Points[tri[0]], surface.Points[tri[1]], surface.Points[tri[2]]);
  if (area)
  {
    *area = 0.5 * n.norm();
  }
  return n.norm() > 0.0 ? Point3(n.normalized()) : Point3::Zero();
}

bool HasVertex(const Triangle& tri, vtkIdType v)
{
  return tri[0] == v || tri[1] == v || tri[2] == v;
}

// Calls visit(other) for every triangle other than t that has the edge a-b,
// in increasing order (as often as it lists a).
template <typename Visit>
void EachEdgeNeighbour(const TriangleSurface& surface, const VertexStars& stars, vtkIdType t, vtkIdType a,
  vtkIdType b, Visit&& visit)
{
  for (vtkIdType s = stars.Offsets[a]; s < stars.Offsets[a + 1]; ++s)
  {
    const vtkIdType other = stars.Triangles[s];
    if (other != t && HasVertex(surface.Triangles[other], b))
    {
      visit(other);
    }
  }
}

// The border of a set of triangles, as a loop, or empty when it is not one
// loop.
BoundaryLoop BorderOf(const TriangleSurface& surface, const std::vector<vtkIdType>& cells)
{
  auto key = [](vtkIdType a, vtkIdType b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  std::vector<std::pair<vtkIdType, vtkIdType>> halfEdges;
  for (vtkIdType cell : cells)
  {
    const Triangle& tri = surface.Triangles[cell];
    for (int k = 0; k < 3; ++k)
    {
      halfEdges.emplace_back(tri[k], tri[(k + 1) % 3]);
      ++uses[key(tri[k], tri[(k + 1) % 3])];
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
  MeasureLoop(surface.Points, loop);
  return loop;
}

// The triangles of each face label but the wall's (the label with the most
// triangles), by increasing label.
std::vector<std::vector<vtkIdType>> LabelledCaps(const std::vector<int>& labels)
{
  std::map<long long, std::vector<vtkIdType>> byId;
  for (std::size_t c = 0; c < labels.size(); ++c)
  {
    byId[labels[c]].push_back(static_cast<vtkIdType>(c));
  }
  auto wall = std::max_element(
    byId.begin(), byId.end(), [](const auto& x, const auto& y) { return x.second.size() < y.second.size(); });
  std::vector<std::vector<vtkIdType>> groups;
  for (auto& [id, cells] : byId)
  {
    if (id != wall->first)
    {
      groups.push_back(std::move(cells));
    }
  }
  return groups;
}

// Edge-connected regions of triangles whose normals are within half a
// degree of their seed's; `region` receives each triangle's region.
std::vector<std::vector<vtkIdType>> PlanarRegions(const TriangleSurface& surface, const VertexStars& stars,
  const std::vector<Point3>& normals, std::vector<int>& region)
{
  const vtkIdType count = static_cast<vtkIdType>(surface.Triangles.size());
  const double flat = std::cos(0.5 * M_PI / 180.0);
  std::vector<std::vector<vtkIdType>> groups;
  region.assign(count, -1);
  for (vtkIdType seed = 0; seed < count; ++seed)
  {
    if (region[seed] >= 0)
    {
      continue;
    }
    std::vector<vtkIdType> members{ seed };
    region[seed] = static_cast<int>(groups.size());
    for (std::size_t i = 0; i < members.size(); ++i)
    {
      const Triangle& tri = surface.Triangles[members[i]];
      for (int k = 0; k < 3; ++k)
      {
        EachEdgeNeighbour(surface, stars, members[i], tri[k], tri[(k + 1) % 3], [&](vtkIdType other) {
          if (region[other] < 0 && normals[other].dot(normals[seed]) > flat)
          {
            region[other] = region[seed];
            members.push_back(other);
          }
        });
      }
    }
    groups.push_back(std::move(members));
  }
  return groups;
}

// Planar regions that meet the rest at a crease: a cap meets the wall at a
// crease, a flat patch of the wall runs on smoothly. Keeps the regions of
// three or more triangles whose border creases by more than 45 degrees on
// average.
std::vector<std::vector<vtkIdType>> PlanarCaps(const TriangleSurface& surface)
{
  const VertexStars stars = BuildVertexStars(surface.Points.size(), surface.Triangles);
  std::vector<Point3> normals(surface.Triangles.size());
  for (std::size_t c = 0; c < normals.size(); ++c)
  {
    normals[c] = UnitNormal(surface, c);
  }
  std::vector<int> region;
  std::vector<std::vector<vtkIdType>> caps;
  for (auto& g : PlanarRegions(surface, stars, normals, region))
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
      const Triangle& tri = surface.Triangles[c];
      for (int k = 0; k < 3; ++k)
      {
        EachEdgeNeighbour(surface, stars, c, tri[k], tri[(k + 1) % 3], [&](vtkIdType other) {
          if (region[other] != id)
          {
            crease += std::acos(std::clamp(normals[c].dot(normals[other]), -1.0, 1.0));
            ++borderEdges;
          }
        });
      }
    }
    if (borderEdges > 0 && crease / borderEdges > 0.25 * M_PI)
    {
      caps.push_back(std::move(g));
    }
  }
  return caps;
}

// The caps of a closed surface, as openings.
void AddCaps(const TriangleSurface& surface, const std::vector<int>* labels, OpeningsResult& result)
{
  result.Capped = true;
  for (std::vector<vtkIdType>& cells : labels ? LabelledCaps(*labels) : PlanarCaps(surface))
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
      const Point3 n = UnitNormal(surface, c, &area);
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
} // namespace

OpeningsResult FindOpenings(const TriangleSurface& surface, const std::vector<int>* modelFaceIds)
{
  if (modelFaceIds && modelFaceIds->size() != surface.Triangles.size())
  {
    modelFaceIds = nullptr; // not a label per triangle: no labels
  }
  OpeningsResult result;
  for (BoundaryLoop& loop : ExtractBoundaryLoops(surface))
  {
    Opening opening;
    // Loops run with their triangles, so their normal points inward.
    opening.OutwardNormal = -loop.PlaneNormal;
    opening.Rim = std::move(loop);
    result.Openings.push_back(std::move(opening));
  }
  if (result.Openings.empty())
  {
    AddCaps(surface, modelFaceIds, result);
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

double SignedVolume(const TriangleSurface& closed)
{
  if (closed.Points.empty())
  {
    return 0.0;
  }
  double volume = 0.0;
  const Point3& origin = closed.Points[0];
  for (const Triangle& tri : closed.Triangles)
  {
    const Point3& a = closed.Points[tri[0]];
    const Point3& b = closed.Points[tri[1]];
    const Point3& c = closed.Points[tri[2]];
    volume += (a - origin).dot((b - origin).cross(c - origin)) / 6.0;
  }
  return volume;
}

TriangleSurface CloseOpenings(const TriangleSurface& surface, const OpeningsResult& openings)
{
  TriangleSurface closed = surface;
  if (openings.Capped)
  {
    return closed;
  }
  closed.MakeSourcesExplicit();
  for (const Opening& opening : openings.Openings)
  {
    const std::vector<vtkIdType>& rim = opening.Rim.PointIds;
    // The centroid weighs each rim point by half its two edges, as
    // MeasureLoop does.
    InsertedPoint centroid;
    centroid.From = rim;
    centroid.Weights.assign(rim.size(), 0.0);
    double perimeter = 0.0;
    for (std::size_t i = 0; i < rim.size(); ++i)
    {
      const double length = (surface.Points[rim[(i + 1) % rim.size()]] - surface.Points[rim[i]]).norm();
      perimeter += length;
      centroid.Weights[i] += 0.5 * length;
      centroid.Weights[(i + 1) % rim.size()] += 0.5 * length;
    }
    for (double& w : centroid.Weights)
    {
      w = perimeter > 0.0 ? w / perimeter : 1.0 / static_cast<double>(rim.size());
    }
    const vtkIdType centre = static_cast<vtkIdType>(closed.Points.size());
    closed.Points.push_back(opening.Rim.Centroid);
    closed.Inserted.push_back(std::move(centroid));
    for (std::size_t i = 0; i < rim.size(); ++i)
    {
      // The rim runs with the wall's triangles; the cap runs against it.
      closed.Triangles.push_back({ rim[(i + 1) % rim.size()], rim[i], centre });
      closed.SourceTriangle.push_back(-1);
      if (!closed.CellDataFrom.empty())
      {
        closed.CellDataFrom.push_back(-1);
      }
    }
  }
  return closed;
}

std::optional<std::vector<int>> ReadModelFaceIds(vtkPolyData* surface)
{
  vtkDataArray* array = surface->GetCellData()->GetArray(ModelFaceIDArray);
  const vtkIdType cells = surface->GetNumberOfCells();
  if (!array || array->GetNumberOfTuples() != cells)
  {
    return std::nullopt;
  }
  std::vector<int> labels(cells);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    labels[c] = static_cast<int>(static_cast<long long>(array->GetTuple1(c)));
  }
  return labels;
}

} // namespace vi
