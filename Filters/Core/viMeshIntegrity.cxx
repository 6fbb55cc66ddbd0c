#include "viMeshIntegrity.h"

#include "viBoundaryLoops.h"
#include "viDisjointSets.h"

#include "viCgalKernel.h"

#include <CGAL/Box_intersection_d/Box_with_handle_d.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <vtkSMPTools.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace vi
{
namespace
{
using Point = Kernel::Point_3;

// The surface's triangles (not copied) over its points as CGAL's.
struct TriangleSoup
{
  std::vector<Point> Points;
  const std::vector<Triangle>& Triangles;
};

TriangleSoup ReadTriangles(const TriangleSurface& surface)
{
  TriangleSoup soup{ {}, surface.Triangles };
  soup.Points.reserve(surface.Points.size());
  for (const Point3& p : surface.Points)
  {
    soup.Points.push_back(ToCgal(p));
  }
  return soup;
}

bool IsDegenerate(const TriangleSoup& soup, const Triangle& t)
{
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
    CGAL::collinear(soup.Points[t[0]], soup.Points[t[1]], soup.Points[t[2]]);
}

// Do two non-degenerate triangles meet anywhere other than in the vertices
// they share (by index)?
bool TrianglesIntersect(const TriangleSoup& soup, const Triangle& a, const Triangle& b)
{
  const auto& P = soup.Points;
  int shared = 0;
  int ia = -1;
  int ib = -1; // positions of one shared vertex
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (a[i] == b[j])
      {
        ++shared;
        ia = i;
        ib = j;
      }
    }
  }
  if (shared == 3)
  {
    return true; // the same triangle twice
  }
  if (shared == 0)
  {
    return CGAL::do_intersect(Kernel::Triangle_3(P[a[0]], P[a[1]], P[a[2]]),
      Kernel::Triangle_3(P[b[0]], P[b[1]], P[b[2]]));
  }
  if (shared == 2)
  {
    // They overlap only if the two apexes are coplanar with the common edge
    // and on the same side of it.
    vtkIdType apexA = -1;
    vtkIdType apexB = -1;
    for (int i = 0; i < 3; ++i)
    {
      if (a[i] != b[0] && a[i] != b[1] && a[i] != b[2])
      {
        apexA = a[i];
      }
      if (b[i] != a[0] && b[i] != a[1] && b[i] != a[2])
      {
        apexB = b[i];
      }
    }
    const vtkIdType e0 = (apexA == a[0]) ? a[1] : a[0];
    const vtkIdType e1 = (apexA == a[2]) ? a[1] : a[2];
    const Point &p = P[e0], &q = P[e1], &r = P[apexA], &s = P[apexB];
    return CGAL::coplanar(p, q, r, s) && CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
  }
  // One shared vertex v: the opposite edge of each must miss the other, and,
  // when both lie in one plane, neither wedge may reach into the other.
  const Point& v = P[a[ia]];
  const Point& a1 = P[a[(ia + 1) % 3]];
  const Point& a2 = P[a[(ia + 2) % 3]];
  const Point& b1 = P[b[(ib + 1) % 3]];
  const Point& b2 = P[b[(ib + 2) % 3]];
  // Most neighbours around a vertex are settled here: when the other two
  // vertices of one triangle lie strictly on one side of the other's plane,
  // the two meet in that plane only at v.
  auto strictlyOnOneSide = [](const Point& p, const Point& q, const Point& r, const Point& x, const Point& y) {
    const CGAL::Orientation side = CGAL::orientation(p, q, r, x);
    return side != CGAL::COPLANAR && side == CGAL::orientation(p, q, r, y);
  };
  if (strictlyOnOneSide(v, a1, a2, b1, b2) || strictlyOnOneSide(v, b1, b2, a1, a2))
  {
    return false;
  }
  if (CGAL::do_intersect(Kernel::Segment_3(a1, a2), Kernel::Triangle_3(v, b1, b2)) ||
    CGAL::do_intersect(Kernel::Segment_3(b1, b2), Kernel::Triangle_3(v, a1, a2)))
  {
    return true;
  }
  if (CGAL::coplanar(v, a1, a2, b1) && CGAL::coplanar(v, a1, a2, b2))
  {
    auto insideWedge = [&v](const Point& p1, const Point& p2, const Point& x) {
      return CGAL::coplanar_orientation(v, p1, p2, x) == CGAL::POSITIVE &&
        CGAL::coplanar_orientation(v, p2, p1, x) == CGAL::POSITIVE;
    };
    return insideWedge(a1, a2, b1) || insideWedge(a1, a2, b2) || insideWedge(b1, b2, a1) ||
      insideWedge(b1, b2, a2);
  }
  return false;
}

// A triangle's box in floats, rounded outwards, with the triangle as its
// handle and identity: 32 bytes instead of 64, and the box intersection
// moves them about more than it compares them.
using TriangleBox = CGAL::Box_intersection_d::Box_with_handle_d<float, 3, const Triangle*,
  CGAL::Box_intersection_d::ID_FROM_HANDLE>;

TriangleBox FloatBox(const CGAL::Bbox_3& box, const Triangle* triangle)
{
  float lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = static_cast<float>(box.min(k));
    hi[k] = static_cast<float>(box.max(k));
    if (static_cast<double>(lo[k]) > box.min(k))
    {
      lo[k] = std::nextafter(lo[k], -std::numeric_limits<float>::infinity());
    }
    if (static_cast<double>(hi[k]) < box.max(k))
    {
      hi[k] = std::nextafter(hi[k], std::numeric_limits<float>::infinity());
    }
  }
  return TriangleBox(lo, hi, triangle);
}

// Sequential box intersection as CGAL's PMP calls it: its parallel
// version copies the boxes and measured slower here on two cores, and a
// large cutoff leaves small subproblems to the quadratic scan, which is
// faster on meshes whose boxes are all small.
constexpr std::ptrdiff_t BoxCutoff = 2000;

// The intersecting pairs among the non-degenerate triangles, counted on
// as many slabs across the longest side as VTK's SMP backend has threads.
// A slab holds every box that reaches into it, and counts a pair only
// where the two boxes' overlap along that side begins in it: so each pair
// is counted once, by the one slab that holds both.
vtkIdType CountIntersectingPairs(const TriangleSoup& soup, const std::vector<bool>& degenerate)
{
  std::vector<TriangleBox> boxes;
  boxes.reserve(soup.Triangles.size());
  CGAL::Bbox_3 all;
  for (std::size_t f = 0; f < soup.Triangles.size(); ++f)
  {
    if (degenerate[f])
    {
      continue;
    }
    const Triangle& t = soup.Triangles[f];
    const CGAL::Bbox_3 box = soup.Points[t[0]].bbox() + soup.Points[t[1]].bbox() + soup.Points[t[2]].bbox();
    boxes.push_back(FloatBox(box, &t));
    all += box;
  }
  auto intersecting = [&](const TriangleBox& a, const TriangleBox& b) {
    return TrianglesIntersect(soup, *a.handle(), *b.handle());
  };
  // Below ten thousand triangles a slab the threads cost more than they
  // save.
  const std::size_t slabs = std::max<std::size_t>(1,
    std::min<std::size_t>(static_cast<std::size_t>(vtkSMPTools::GetEstimatedNumberOfThreads()), boxes.size() / 10000));
  if (slabs == 1)
  {
    vtkIdType count = 0;
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(),
      [&](const TriangleBox& a, const TriangleBox& b) { count += intersecting(a, b) ? 1 : 0; }, BoxCutoff);
    return count;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (all.max(k) - all.min(k) > all.max(axis) - all.min(axis))
    {
      axis = k;
    }
  }
  // Slab s spans [bounds[s], bounds[s + 1]) along the axis, each holding
  // about as many boxes' lower ends.
  std::vector<double> lower(boxes.size());
  for (std::size_t b = 0; b < boxes.size(); ++b)
  {
    lower[b] = boxes[b].min_coord(axis);
  }
  std::vector<double> bounds(slabs + 1);
  bounds.front() = -std::numeric_limits<double>::infinity();
  bounds.back() = std::numeric_limits<double>::infinity();
  for (std::size_t s = 1; s < slabs; ++s)
  {
    auto at = lower.begin() + static_cast<std::ptrdiff_t>(s * lower.size() / slabs);
    std::nth_element(lower.begin(), at, lower.end());
    bounds[s] = *at;
  }
  std::vector<vtkIdType> counts(slabs, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(slabs), 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType s = begin; s < end; ++s)
    {
      const double from = bounds[s], to = bounds[s + 1];
      std::vector<TriangleBox> held;
      for (const TriangleBox& box : boxes)
      {
        if (box.min_coord(axis) < to && box.max_coord(axis) >= from)
        {
          held.push_back(box);
        }
      }
      vtkIdType& count = counts[s];
      CGAL::box_self_intersection_d(held.begin(), held.end(),
        [&](const TriangleBox& a, const TriangleBox& b) {
          const double overlapBegins = std::max(a.min_coord(axis), b.min_coord(axis));
          if (overlapBegins >= from && overlapBegins < to)
          {
            count += intersecting(a, b) ? 1 : 0;
          }
        },
        BoxCutoff);
    }
  });
  return std::accumulate(counts.begin(), counts.end(), vtkIdType{ 0 });
}

double MinimumAngleDegrees(const TriangleSoup& soup, const Triangle& t)
{
  double smallest = 180.0;
  for (int k = 0; k < 3; ++k)
  {
    const Kernel::Vector_3 u = soup.Points[t[(k + 1) % 3]] - soup.Points[t[k]];
    const Kernel::Vector_3 w = soup.Points[t[(k + 2) % 3]] - soup.Points[t[k]];
    const double crossLength = std::sqrt(CGAL::cross_product(u, w).squared_length());
    smallest = std::min(smallest, std::atan2(crossLength, u * w) * 180.0 / Pi);
  }
  return smallest;
}

// Union-find over point ids, for components of triangles sharing vertices.
vtkIdType CountComponents(DisjointSets& components, const std::vector<bool>& used)
{
  vtkIdType count = 0;
  for (std::size_t p = 0; p < used.size(); ++p)
  {
    if (used[p] && components.Find(static_cast<vtkIdType>(p)) == static_cast<vtkIdType>(p))
    {
      ++count;
    }
  }
  return count;
}

} // namespace

vtkIdType CountConnectedComponents(const TriangleSurface& surface)
{
  const TriangleSoup soup = ReadTriangles(surface);
  DisjointSets components(soup.Points.size());
  std::vector<bool> used(soup.Points.size(), false);
  for (const Triangle& t : soup.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      used[t[k]] = true;
      components.Join(t[k], t[(k + 1) % 3]);
    }
  }
  return CountComponents(components, used);
}

vtkIdType CountSelfIntersections(const TriangleSurface& surface)
{
  const TriangleSoup soup = ReadTriangles(surface);
  std::vector<bool> degenerate(soup.Triangles.size());
  for (std::size_t f = 0; f < soup.Triangles.size(); ++f)
  {
    degenerate[f] = IsDegenerate(soup, soup.Triangles[f]);
  }
  return CountIntersectingPairs(soup, degenerate);
}

IntegrityReport CheckSurfaceIntegrity(const TriangleSurface& surface, const ProgressCallback& progress)
{
  auto report = [&progress](double fraction) {
    if (progress)
    {
      progress(fraction);
    }
  };
  IntegrityReport result;
  const TriangleSoup soup = ReadTriangles(surface);
  result.NumberOfTriangles = static_cast<vtkIdType>(soup.Triangles.size());

  std::vector<bool> degenerate(soup.Triangles.size());
  result.MinimumAngle = soup.Triangles.empty() ? 0.0 : 180.0;
  for (std::size_t f = 0; f < soup.Triangles.size(); ++f)
  {
    degenerate[f] = IsDegenerate(soup, soup.Triangles[f]);
    if (degenerate[f])
    {
      ++result.NumberOfDegenerateTriangles;
    }
    else
    {
      result.MinimumAngle = std::min(result.MinimumAngle, MinimumAngleDegrees(soup, soup.Triangles[f]));
    }
  }
  report(0.1);

  // Sort half-edges by their undirected key: runs of equal keys are the
  // triangles around one edge.
  struct HalfEdge
  {
    vtkIdType Low, High;
    bool Forward; // low -> high in its triangle
  };
  std::vector<HalfEdge> halfEdges;
  halfEdges.reserve(3 * soup.Triangles.size());
  DisjointSets components(soup.Points.size());
  std::vector<bool> used(soup.Points.size(), false);
  for (const Triangle& t : soup.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = t[k];
      const vtkIdType b = t[(k + 1) % 3];
      used[a] = true;
      components.Join(a, b);
      if (a != b)
      {
        halfEdges.push_back({ std::min(a, b), std::max(a, b), a < b });
      }
    }
  }
  std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.Low != y.Low ? x.Low < y.Low : x.High < y.High;
  });
  for (std::size_t i = 0; i < halfEdges.size();)
  {
    std::size_t j = i;
    while (j < halfEdges.size() && halfEdges[j].Low == halfEdges[i].Low && halfEdges[j].High == halfEdges[i].High)
    {
      ++j;
    }
    if (j - i > 2)
    {
      ++result.NumberOfNonManifoldEdges;
    }
    else if (j - i == 2 && halfEdges[i].Forward == halfEdges[i + 1].Forward)
    {
      ++result.NumberOfInconsistentEdges;
    }
    i = j;
  }
  result.NumberOfConnectedComponents = CountComponents(components, used);
  result.NumberOfBoundaryLoops = static_cast<vtkIdType>(ExtractBoundaryLoops(surface).size());
  report(0.3);

  result.NumberOfSelfIntersections = CountIntersectingPairs(soup, degenerate);
  report(1.0);
  return result;
}

} // namespace vi
