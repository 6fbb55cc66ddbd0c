// Exact distances from points to a set of triangles, for many queries
// against one mesh: the centerline's inscribed-sphere radii. The triangles
// go into cubic cells (each into every cell its bounding box meets); a
// query tests the cells within its bound and, in them, the triangles whose
// bounding sphere comes nearer than the nearest so far. From the middle of
// a lumen most triangles of a ring around the point are about equally near,
// so the bound matters most; a VTK cell locator took four times as long.
// Read-only once built, so that threads may share it.
#ifndef viClosestTriangleSearch_h
#define viClosestTriangleSearch_h

#include "VirtualInterventionFiltersModule.h"

#include "viTypes.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace vi
{

// The squared distance from `p` to the triangle a, b, c: to the point of its
// plane when p projects inside it, else to the nearest edge.
VIRTUALINTERVENTIONFILTERS_EXPORT double SquaredDistanceToTriangle(
  const Point3& p, const Point3& a, const Point3& b, const Point3& c);

class VIRTUALINTERVENTIONFILTERS_EXPORT ClosestTriangleSearch
{
public:
  static constexpr double Unbounded = std::numeric_limits<double>::infinity();

  // `triangles` index `points` (fewer than 2^32 of each). The cells of side
  // `cellSize` tile the box from `low` to `high`, which must hold the
  // triangles, so that a cell's box bounds the distance to its triangles;
  // queries may lie anywhere.
  ClosestTriangleSearch(std::vector<Point3> points, const std::vector<Triangle>& triangles, const Point3& low,
    const Point3& high, double cellSize);

  // The distance from `p` to the nearest triangle, the same as the least
  // SquaredDistanceToTriangle over all of them (square-rooted): searched
  // within `bound` first, and everywhere when nothing lies within it. A
  // bound just above the answer makes the search fastest.
  double Distance(const Point3& p, double bound = Unbounded) const;

private:
  // A triangle with a sphere that holds it, in float to keep the sphere
  // test within one cache line.
  struct BoundedTriangle
  {
    std::uint32_t Vertex[3];
    float Centre[3];
    float Radius;
  };

  int CellOf(double x, int d) const;
  std::size_t CellIndex(int i, int j, int k) const;
  // The squared distance to the nearest triangle within `bound`, or
  // infinity.
  double Search(const Point3& p, double bound) const;

  Point3 Low = Point3::Zero();
  double CellSize = 1.0;
  int Cells[3] = { 0, 0, 0 };
  std::vector<Point3> Points;
  std::vector<BoundedTriangle> Triangles;
  std::vector<std::size_t> CellStart; // the triangles of cell c: CellTriangles[CellStart[c]] ..
  std::vector<std::uint32_t> CellTriangles;
};

} // namespace vi

#endif
