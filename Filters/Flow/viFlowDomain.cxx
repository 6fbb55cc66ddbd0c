#include "viFlowDomain.h"

#include "viOpenings.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace vi
{
namespace
{

// The rim's points in the order the wall's triangles run along it (they
// use the directed edges rim[k] -> rim[k + 1]), so that what is built on
// it continues the wall's orientation.
std::vector<vtkIdType> OrientedRim(
  const std::vector<vtkIdType>& rim, const std::set<std::pair<vtkIdType, vtkIdType>>& wallEdges)
{
  std::vector<vtkIdType> oriented = rim;
  if (rim.size() >= 2 && !wallEdges.count({ rim[0], rim[1] }))
  {
    std::reverse(oriented.begin(), oriented.end());
  }
  return oriented;
}

// A point inserted on the rim's data: each rim point weighs the same.
InsertedPoint FromRim(const std::vector<vtkIdType>& rim)
{
  InsertedPoint inserted;
  inserted.From = rim;
  inserted.Weights.assign(rim.size(), 1.0 / static_cast<double>(rim.size()));
  return inserted;
}

// A fan triangle's rim edge must stand at least this (the sine of ten
// degrees) off the direction to the centre.
constexpr double MinimumFanTurn = 0.17364817766693033;

// A triangulation of the polygon `ring` (counterclockwise about `normal`,
// in its plane up to a little) by clipping corners: each time the convex
// corner holding no other vertex whose triangle has the largest smallest
// angle, so that slivers come last if at all. Triangles in the ring's
// direction.
std::vector<Triangle> ClipCorners(const std::vector<Point3>& points, std::vector<vtkIdType> ring, const Point3& normal)
{
  const Point3 e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
  auto plane = [&](vtkIdType v) { return Eigen::Vector2d(points[v].dot(e1), points[v].dot(e2)); };
  auto turn = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const Eigen::Vector2d u = b - a, w = c - a;
    return u.x() * w.y() - u.y() * w.x();
  };
  auto smallestAngle = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    auto angle = [](const Eigen::Vector2d& u, const Eigen::Vector2d& w) {
      return std::atan2(std::abs(u.x() * w.y() - u.y() * w.x()), u.dot(w));
    };
    return std::min({ angle(b - a, c - a), angle(c - b, a - b), angle(a - c, b - c) });
  };
  std::vector<Triangle> triangles;
  while (ring.size() > 3)
  {
    const std::size_t n = ring.size();
    std::size_t chosen = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t before = (i + n - 1) % n, after = (i + 1) % n;
      const Eigen::Vector2d a = plane(ring[before]), b = plane(ring[i]), c = plane(ring[after]);
      if (!(turn(a, b, c) > 0.0))
      {
        continue; // a reflex or straight corner
      }
      bool holdsVertex = false;
      for (std::size_t k = 0; k < n && !holdsVertex; ++k)
      {
        if (k != before && k != i && k != after)
        {
          const Eigen::Vector2d p = plane(ring[k]);
          holdsVertex = turn(a, b, p) >= 0.0 && turn(b, c, p) >= 0.0 && turn(c, a, p) >= 0.0;
        }
      }
      const double quality = holdsVertex ? -1.0 : smallestAngle(a, b, c);
      if (quality > best)
      {
        best = quality;
        chosen = i;
      }
    }
    triangles.push_back({ ring[(chosen + n - 1) % n], ring[chosen], ring[(chosen + 1) % n] });
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(chosen));
  }
  triangles.push_back({ ring[0], ring[1], ring[2] });
  return triangles;
}

class DomainBuilder
{
public:
  DomainBuilder(FlowDomain& domain, const std::vector<vtkIdType>& inputRim)
    : Domain(domain)
    , InputRim(inputRim)
  {
  }

  vtkIdType AddPoint(const Point3& position, InsertedPoint from)
  {
    this->Domain.Surface.Points.push_back(position);
    this->Domain.Surface.Inserted.push_back(std::move(from));
    return static_cast<vtkIdType>(this->Domain.Surface.Points.size() - 1);
  }

  void AddTriangle(const Triangle& triangle, int faceId)
  {
    this->Domain.Surface.Triangles.push_back(triangle);
    this->Domain.Surface.SourceTriangle.push_back(-1);
    this->Domain.FaceIds.push_back(faceId);
  }

  // A straight extension of `rim` along `normal` over `length`: rings one
  // rim edge apart whose shape goes from the rim's to a circle of its mean
  // radius in the plane square to `normal`, so that the far end is flat
  // and round. Returns the last ring, oriented as `rim`.
  std::vector<vtkIdType> Extend(const std::vector<vtkIdType>& rim, const BoundaryLoop& loop, const Point3& normal,
    double length, int faceId)
  {
    const std::vector<Point3>& points = this->Domain.Surface.Points;
    const double edge = loop.Perimeter / static_cast<double>(rim.size());
    const int rings = std::max(1, static_cast<int>(std::ceil(length / edge)));
    std::vector<Point3> offsets;
    for (vtkIdType v : rim)
    {
      offsets.push_back(points[v] - loop.Centroid);
    }
    // The round end places each rim point at the angle of its share of
    // the perimeter (not at its own angle, which goes back where the rim
    // folds), in the sense the rim turns about the normal.
    const Point3 e1 = (offsets[0] - normal.dot(offsets[0]) * normal).normalized(), e2 = normal.cross(e1);
    Point3 turning = Point3::Zero();
    std::vector<double> arc(rim.size(), 0.0);
    for (std::size_t i = 0; i < rim.size(); ++i)
    {
      const std::size_t next = (i + 1) % rim.size();
      turning += offsets[i].cross(offsets[next]);
      if (next > 0)
      {
        arc[next] = arc[i] + (offsets[next] - offsets[i]).norm();
      }
    }
    const double sense = turning.dot(normal) >= 0.0 ? 1.0 : -1.0;
    std::vector<Point3> round;
    for (std::size_t i = 0; i < rim.size(); ++i)
    {
      const double angle = sense * 2.0 * Pi * arc[i] / loop.Perimeter;
      round.push_back(loop.MeanRadius * (std::cos(angle) * e1 + std::sin(angle) * e2));
    }
    std::vector<vtkIdType> previous = rim;
    for (int j = 1; j <= rings; ++j)
    {
      const double u = static_cast<double>(j) / rings;
      const double blend = u * u * (3.0 - 2.0 * u); // smooth at both ends
      std::vector<vtkIdType> ring;
      for (std::size_t i = 0; i < rim.size(); ++i)
      {
        const double along = normal.dot(offsets[i]);
        const Point3 inPlane = offsets[i] - along * normal;
        const Point3 position = loop.Centroid + (u * length + (1.0 - blend) * along) * normal +
          (1.0 - blend) * inPlane + blend * round[i];
        ring.push_back(this->AddPoint(position, FromRim({ this->InputRim[i] })));
      }
      for (std::size_t i = 0; i < rim.size(); ++i)
      {
        const std::size_t next = (i + 1) % rim.size();
        this->AddTriangle({ previous[next], previous[i], ring[i] }, faceId);
        this->AddTriangle({ previous[next], ring[i], ring[next] }, faceId);
      }
      previous = std::move(ring);
    }
    return previous;
  }

  // A flat cap over the ring, against its direction: a fan around its
  // centroid where every fan triangle turns the ring's way by a margin,
  // else (a segmentation's rim can fold back a little where the cut met a
  // vertex near its plane) triangles clipped off the ring one corner at a
  // time.
  void Cap(const std::vector<vtkIdType>& ring, int faceId)
  {
    const std::vector<Point3>& points = this->Domain.Surface.Points;
    const std::size_t n = ring.size();
    Point3 centre = Point3::Zero(), turning = Point3::Zero();
    for (vtkIdType v : ring)
    {
      centre += points[v];
    }
    centre /= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      turning += (points[ring[i]] - centre).cross(points[ring[(i + 1) % n]] - centre);
    }
    const Point3 normal = turning.normalized(); // the ring runs counterclockwise about it
    bool fanFits = true;
    for (std::size_t i = 0; i < n && fanFits; ++i)
    {
      const Point3 a = points[ring[i]] - centre, b = points[ring[(i + 1) % n]] - centre;
      fanFits = a.cross(b).dot(normal) > MinimumFanTurn * a.norm() * (b - a).norm();
    }
    if (fanFits)
    {
      const vtkIdType c = this->AddPoint(centre, FromRim(this->InputRim));
      for (std::size_t i = 0; i < n; ++i)
      {
        this->AddTriangle({ ring[(i + 1) % n], ring[i], c }, faceId);
      }
      return;
    }
    for (const Triangle& corner : ClipCorners(points, ring, normal))
    {
      this->AddTriangle({ corner[2], corner[1], corner[0] }, faceId);
    }
  }

private:
  FlowDomain& Domain;
  const std::vector<vtkIdType>& InputRim; // the input points whose data new points take
};

void MeasureCaps(FlowDomain& domain)
{
  const std::vector<Point3>& points = domain.Surface.Points;
  for (FlowCap& cap : domain.Caps)
  {
    Point3 normal = Point3::Zero(), centre = Point3::Zero();
    double area = 0.0;
    for (std::size_t t = 0; t < domain.Surface.Triangles.size(); ++t)
    {
      if (domain.FaceIds[t] != cap.FaceId)
      {
        continue;
      }
      const Triangle& tri = domain.Surface.Triangles[t];
      const Point3 n = 0.5 * TriangleNormal(points[tri[0]], points[tri[1]], points[tri[2]]);
      normal += n;
      area += n.norm();
      centre += n.norm() * (points[tri[0]] + points[tri[1]] + points[tri[2]]) / 3.0;
    }
    cap.Area = area;
    cap.Center = area > 0.0 ? Point3(centre / area) : centre;
    cap.OutwardNormal = normal.norm() > 0.0 ? Point3(normal.normalized()) : cap.OutwardNormal;
    cap.EquivalentRadius = std::sqrt(area / Pi);
  }
}

} // namespace

FlowDomain MakeFlowDomain(
  const TriangleSurface& surface, const std::vector<int>* modelFaceIds, const FlowDomainParameters& parameters)
{
  FlowDomain domain;
  if (!(parameters.FlowExtensionLength >= 0.0) || !std::isfinite(parameters.FlowExtensionLength))
  {
    domain.Error = "FlowExtensionLength is negative or not finite; set it to 0 (no extensions) or more, in radii "
                   "of each opening.";
    return domain;
  }
  const OpeningsResult openings = FindOpenings(surface, modelFaceIds);
  if (!openings.Error.empty())
  {
    domain.Error = openings.Error;
    return domain;
  }
  if (openings.Openings.size() < 2)
  {
    domain.Error = "The surface has one opening; a flow domain needs an inlet and at least one outlet, so open "
                   "(or cap) the vessel at both ends.";
    return domain;
  }
  // Label order: the inlet, then the others as FindOpenings sorts them
  // (largest first).
  std::vector<std::size_t> order(openings.Openings.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    order[k] = k;
  }
  if (parameters.InletPoint)
  {
    const auto nearest = std::min_element(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return (openings.Openings[a].Rim.Centroid - *parameters.InletPoint).norm() <
        (openings.Openings[b].Rim.Centroid - *parameters.InletPoint).norm();
    });
    std::rotate(order.begin(), nearest, nearest + 1);
  }
  const bool extend = parameters.FlowExtensionLength > 0.0;
  const int capCount = static_cast<int>(order.size());

  // The input's triangles but the caps an extension moves to its end.
  std::vector<char> dropped(surface.Triangles.size(), 0);
  std::vector<int> label(surface.Triangles.size(), WallFaceId);
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    for (vtkIdType t : openings.Openings[order[k]].CapCells)
    {
      dropped[t] = extend ? 1 : 0;
      label[t] = InletFaceId + static_cast<int>(k);
    }
  }
  domain.Surface.Points = surface.Points;
  domain.Surface.Inserted = surface.Inserted;
  std::set<std::pair<vtkIdType, vtkIdType>> wallEdges;
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    if (dropped[t])
    {
      continue;
    }
    const Triangle& tri = surface.Triangles[t];
    domain.Surface.Triangles.push_back(tri);
    domain.Surface.SourceTriangle.push_back(surface.SourceOf(t));
    domain.FaceIds.push_back(label[t]);
    if (label[t] == WallFaceId)
    {
      for (int e = 0; e < 3; ++e)
      {
        wallEdges.insert({ tri[e], tri[(e + 1) % 3] });
      }
    }
  }

  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const Opening& opening = openings.Openings[order[k]];
    FlowCap cap;
    cap.FaceId = InletFaceId + static_cast<int>(k);
    cap.Kept = !opening.CapCells.empty() && !extend;
    domain.Caps.push_back(cap);
    if (cap.Kept)
    {
      continue;
    }
    const std::vector<vtkIdType> rim = OrientedRim(opening.Rim.PointIds, wallEdges);
    DomainBuilder builder(domain, rim);
    const std::vector<vtkIdType> end = extend
      ? builder.Extend(rim, opening.Rim, opening.OutwardNormal,
          parameters.FlowExtensionLength * opening.Rim.MeanRadius, cap.FaceId + capCount)
      : rim;
    builder.Cap(end, cap.FaceId);
  }
  if (openings.InwardOriented)
  {
    for (Triangle& tri : domain.Surface.Triangles)
    {
      std::swap(tri[1], tri[2]);
    }
  }
  MeasureCaps(domain);
  return domain;
}

int EntityId(int faceId, std::size_t capCount)
{
  return faceId >= InletFaceId + static_cast<int>(capCount) ? WallFaceId : faceId;
}

} // namespace vi
