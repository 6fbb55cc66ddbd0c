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

// The border of a set of triangles, as one closed walk, or empty when it
// is not one: a region that meets itself at a vertex (a flat fringe of the
// wall joined to a cap through a corner) passes that vertex twice.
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
  std::multimap<vtkIdType, vtkIdType> next;
  for (const auto& [a, b] : halfEdges)
  {
    if (uses[key(a, b)] == 1)
    {
      // The wall next to the cap runs the other way: follow its direction.
      next.emplace(b, a);
    }
  }
  if (next.empty())
  {
    return BoundaryLoop{};
  }
  const std::size_t edges = next.size();
  // Hierholzer's walk: every border edge once, the detours from a pinched
  // vertex spliced in where they leave.
  std::vector<vtkIdType> stack{ next.begin()->first }, walk;
  while (!stack.empty())
  {
    auto out = next.find(stack.back());
    if (out == next.end())
    {
      walk.push_back(stack.back());
      stack.pop_back();
      continue;
    }
    stack.push_back(out->second);
    next.erase(out);
  }
  if (walk.size() != edges + 1 || walk.front() != walk.back())
  {
    return BoundaryLoop{}; // several loops, or a border that does not close: not a cap
  }
  BoundaryLoop loop;
  loop.PointIds.assign(walk.rbegin(), walk.rend() - 1);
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

// Edge-connected regions of triangles that lie flat in their region's
// plane: a neighbour across an edge joins when its third vertex is within
// 5 degrees of that plane seen from the edge, give or take a tenth of the
// edge. The allowance is for the slivers a hole filler makes when it fans
// a rim that is not quite in one plane (a real vessel's: 3 % of its radius
// out of plane gives slivers tilted by up to 80 degrees, whose normals say
// nothing about the cap); a wall triangle at the crease stands most of its
// height off the plane. The plane is the area-weighted one of the region
// so far, and seeds are taken largest first, so that a region starts from
// a triangle whose normal is its plane's, not from a sliver.
// `region` receives each triangle's region.
std::vector<std::vector<vtkIdType>> FlatRegions(const TriangleSurface& surface, const VertexStars& stars,
  const std::vector<Point3>& normals, std::vector<int>& region)
{
  const vtkIdType count = static_cast<vtkIdType>(surface.Triangles.size());
  const double slope = std::tan(5.0 * Pi / 180.0);
  const double noise = 0.1; // of the shared edge
  std::vector<double> areas(count);
  for (vtkIdType t = 0; t < count; ++t)
  {
    UnitNormal(surface, t, &areas[t]);
  }
  std::vector<vtkIdType> seeds(count);
  for (vtkIdType t = 0; t < count; ++t)
  {
    seeds[t] = t;
  }
  std::stable_sort(seeds.begin(), seeds.end(), [&](vtkIdType a, vtkIdType b) { return areas[a] > areas[b]; });
  std::vector<std::vector<vtkIdType>> groups;
  region.assign(count, -1);
  for (vtkIdType seed : seeds)
  {
    if (region[seed] >= 0 || !(areas[seed] > 0.0))
    {
      continue;
    }
    std::vector<vtkIdType> members{ seed };
    region[seed] = static_cast<int>(groups.size());
    Point3 plane = areas[seed] * normals[seed]; // the region's area-weighted normal
    for (std::size_t i = 0; i < members.size(); ++i)
    {
      const Triangle& tri = surface.Triangles[members[i]];
      for (int k = 0; k < 3; ++k)
      {
        const Point3& a = surface.Points[tri[k]];
        const Point3& b = surface.Points[tri[(k + 1) % 3]];
        EachEdgeNeighbour(surface, stars, members[i], tri[k], tri[(k + 1) % 3], [&](vtkIdType other) {
          if (region[other] >= 0)
          {
            return;
          }
          const Triangle& next = surface.Triangles[other];
          const vtkIdType third = next[0] != tri[k] && next[0] != tri[(k + 1) % 3]
            ? next[0]
            : (next[1] != tri[k] && next[1] != tri[(k + 1) % 3] ? next[1] : next[2]);
          const Point3 edge = b - a;
          const Point3 offset = surface.Points[third] - 0.5 * (a + b);
          const double height = std::abs(offset.dot(plane.normalized()));
          const double across = edge.norm() > 0.0 ? offset.cross(edge).norm() / edge.norm() : offset.norm();
          if (height <= slope * across + noise * edge.norm())
          {
            region[other] = region[seed];
            members.push_back(other);
            plane += areas[other] * normals[other];
          }
        });
      }
    }
    groups.push_back(std::move(members));
  }
  return groups;
}

// Whether the flat region `cells` (region `id`) is a cap: the end of a
// vessel cut square or obliquely and closed flat. Its whole border is a
// convex crease where the wall turns away from the cap's centre and runs on
// behind it, as the vessel does behind its section. A flat patch of the
// wall or a sliver of a segmentation (both occur on real meshes) is met on
// some side by wall that goes on level or turns back, or by a shallow
// crease. Measured on the border's length, so that a jag of the rim's own
// triangulation does not reject a cap (at most a tenth of it may fail);
// and the cap's radius must be at least 0.75 of its mean border edge (a
// section of the vessel, five edges or more around), which a sliver's is
// not. `normals` face outward (FindOpenings flips them otherwise).
bool IsCap(const TriangleSurface& surface, const VertexStars& stars, const std::vector<Point3>& normals,
  const std::vector<int>& region, const std::vector<vtkIdType>& cells, int id)
{
  const double creaseCos = std::cos(60.0 * Pi / 180.0);
  const double outwardSin = std::sin(15.0 * Pi / 180.0);
  Point3 areaNormal = Point3::Zero(), centroid = Point3::Zero();
  double area = 0.0;
  for (vtkIdType c : cells)
  {
    double a = 0.0;
    const Point3 n = UnitNormal(surface, c, &a);
    const Triangle& tri = surface.Triangles[c];
    areaNormal += a * n;
    centroid += a * (surface.Points[tri[0]] + surface.Points[tri[1]] + surface.Points[tri[2]]) / 3.0;
    area += a;
  }
  if (!(area > 0.0) || !(areaNormal.norm() > 0.0))
  {
    return false;
  }
  centroid /= area;
  const Point3 cap = normals[cells.front()].dot(areaNormal) >= 0.0 ? Point3(areaNormal.normalized())
                                                                   : Point3(-areaNormal.normalized());
  double border = 0.0, failing = 0.0;
  int borderEdges = 0;
  bool open = false;
  for (vtkIdType c : cells)
  {
    const Triangle& tri = surface.Triangles[c];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = tri[k], b = tri[(k + 1) % 3];
      int neighbours = 0;
      EachEdgeNeighbour(surface, stars, c, a, b, [&](vtkIdType other) {
        ++neighbours;
        if (region[other] == id)
        {
          return;
        }
        const double length = (surface.Points[b] - surface.Points[a]).norm();
        Point3 radial = 0.5 * (surface.Points[a] + surface.Points[b]) - centroid;
        radial -= radial.dot(cap) * cap;
        const Point3& wall = normals[other];
        const bool creased = wall.dot(cap) <= creaseCos;
        const bool turnsAway = radial.norm() > 0.0 && wall.dot(radial.normalized()) >= outwardSin;
        border += length;
        ++borderEdges;
        failing += creased && turnsAway ? 0.0 : length;
      });
      open = open || neighbours == 0;
    }
  }
  if (open || !(border > 0.0))
  {
    return false; // touches an opening of the surface: part of a rim, not a cap
  }
  const double radius = std::sqrt(area / Pi);
  return failing <= 0.1 * border && radius >= 0.75 * border / borderEdges;
}

// The flat regions that are caps (IsCap). `outward`: -1 when the triangles
// face into the vessel.
std::vector<std::vector<vtkIdType>> PlanarCaps(const TriangleSurface& surface, const VertexStars& stars, double outward)
{
  std::vector<Point3> normals(surface.Triangles.size());
  for (std::size_t c = 0; c < normals.size(); ++c)
  {
    normals[c] = outward * UnitNormal(surface, c);
  }
  std::vector<int> region;
  std::vector<std::vector<vtkIdType>> caps;
  for (auto& g : FlatRegions(surface, stars, normals, region))
  {
    if (IsCap(surface, stars, normals, region, g, region[g.front()]))
    {
      caps.push_back(std::move(g));
    }
  }
  return caps;
}

// Whether a triangle of `cells` has an edge on the surface's boundary.
bool TouchesBoundary(const TriangleSurface& surface, const VertexStars& stars, const std::vector<vtkIdType>& cells)
{
  for (vtkIdType c : cells)
  {
    const Triangle& tri = surface.Triangles[c];
    for (int k = 0; k < 3; ++k)
    {
      int neighbours = 0;
      EachEdgeNeighbour(surface, stars, c, tri[k], tri[(k + 1) % 3], [&](vtkIdType) { ++neighbours; });
      if (neighbours == 0)
      {
        return true;
      }
    }
  }
  return false;
}

// The caps of the surface, as openings, besides its open rims: by their
// labels when it has them, else as flat regions (PlanarCaps). A cap that
// reaches an open rim is no cap. `outward`: -1 when the triangles face into
// the vessel.
void AddCaps(const TriangleSurface& surface, const std::vector<int>* labels, double outward, OpeningsResult& result)
{
  const VertexStars stars = BuildVertexStars(surface.Points.size(), surface.Triangles);
  for (std::vector<vtkIdType>& cells : labels ? LabelledCaps(*labels) : PlanarCaps(surface, stars, outward))
  {
    BoundaryLoop rim = BorderOf(surface, cells);
    if (rim.PointIds.size() < 3 || TouchesBoundary(surface, stars, cells))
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
  // Segmentations come facing either way: ask the volume of the surface
  // with its open rims closed (caps need no closing), before looking for
  // caps, whose test needs to know which side is out.
  result.InwardOriented = SignedVolume(CloseOpenings(surface, result)) < 0.0;
  // A part of a capped vessel (a split of it) has caps and an open cut:
  // both are openings.
  AddCaps(surface, modelFaceIds, result.InwardOriented ? -1.0 : 1.0, result);
  if (result.Openings.empty())
  {
    result.Error = "The surface is closed and has no caps (no ModelFaceID array and no flat ends creased against "
                   "the wall); open it at its inlet and outlets, or cap them flat.";
    return result;
  }
  std::sort(result.Openings.begin(), result.Openings.end(),
    [](const Opening& a, const Opening& b) { return a.Rim.Area > b.Rim.Area; });
  // The normals above assume outward-facing triangles.
  if (result.InwardOriented)
  {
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
  closed.MakeSourcesExplicit();
  for (const Opening& opening : openings.Openings)
  {
    if (!opening.CapCells.empty())
    {
      continue; // closed already
    }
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
