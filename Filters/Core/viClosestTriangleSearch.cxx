#include "viClosestTriangleSearch.h"

#include <algorithm>
#include <cmath>

namespace vi
{
namespace
{
double SquaredDistanceToSegment(const Point3& p, const Point3& a, const Point3& b)
{
  const Point3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}
} // namespace

double SquaredDistanceToTriangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c)
{
  const Point3 normal = TriangleNormal(a, b, c);
  const double normal2 = normal.squaredNorm();
  if (normal2 > 0.0)
  {
    const double height = (p - a).dot(normal);
    const Point3 q = p - (height / normal2) * normal;
    if ((b - a).cross(q - a).dot(normal) >= 0.0 && (c - b).cross(q - b).dot(normal) >= 0.0 &&
      (a - c).cross(q - c).dot(normal) >= 0.0)
    {
      return height * height / normal2;
    }
  }
  return std::min(
    { SquaredDistanceToSegment(p, a, b), SquaredDistanceToSegment(p, b, c), SquaredDistanceToSegment(p, c, a) });
}

ClosestTriangleSearch::ClosestTriangleSearch(std::vector<Point3> points, const std::vector<Triangle>& triangles,
  const Point3& low, const Point3& high, double cellSize)
  : Low(low)
  , CellSize(cellSize)
  , Points(std::move(points))
{
  for (int d = 0; d < 3; ++d)
  {
    this->Cells[d] = static_cast<int>(std::floor((high[d] - low[d]) / cellSize)) + 1;
  }
  this->Triangles.reserve(triangles.size());
  for (const Triangle& triangle : triangles)
  {
    BoundedTriangle t;
    Point3 centre = Point3::Zero();
    for (int k = 0; k < 3; ++k)
    {
      t.Vertex[k] = static_cast<std::uint32_t>(triangle[k]);
      centre += this->Points[triangle[k]] / 3.0;
    }
    double radius2 = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      radius2 = std::max(radius2, (this->Points[triangle[k]] - centre).squaredNorm());
    }
    // Widened past the float rounding of the centre, so that the sphere
    // still holds the triangle.
    for (int d = 0; d < 3; ++d)
    {
      t.Centre[d] = static_cast<float>(centre[d]);
    }
    const Point3 rounded(t.Centre[0], t.Centre[1], t.Centre[2]);
    t.Radius = static_cast<float>((std::sqrt(radius2) + (rounded - centre).norm()) * (1.0 + 1e-6) + 1e-6);
    this->Triangles.push_back(t);
  }

  // Counting sort of the triangles into the cells they meet.
  const std::size_t cells = static_cast<std::size_t>(this->Cells[0]) * this->Cells[1] * this->Cells[2];
  this->CellStart.assign(cells + 1, 0);
  auto eachCell = [this](const BoundedTriangle& t, auto&& visit) {
    const Point3& a = this->Points[t.Vertex[0]];
    const Point3& b = this->Points[t.Vertex[1]];
    const Point3& c = this->Points[t.Vertex[2]];
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = this->CellOf(std::min({ a[d], b[d], c[d] }), d);
      hi[d] = this->CellOf(std::max({ a[d], b[d], c[d] }), d);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i)
          visit(this->CellIndex(i, j, k));
  };
  for (const BoundedTriangle& t : this->Triangles)
  {
    eachCell(t, [this](std::size_t c) { ++this->CellStart[c + 1]; });
  }
  for (std::size_t c = 0; c < cells; ++c)
  {
    this->CellStart[c + 1] += this->CellStart[c];
  }
  this->CellTriangles.resize(this->CellStart.back());
  std::vector<std::size_t> fill(this->CellStart.begin(), this->CellStart.end() - 1);
  for (std::size_t t = 0; t < this->Triangles.size(); ++t)
  {
    eachCell(this->Triangles[t], [&](std::size_t c) { this->CellTriangles[fill[c]++] = static_cast<std::uint32_t>(t); });
  }
}

double ClosestTriangleSearch::Distance(const Point3& p, double bound) const
{
  double best2 = this->Search(p, bound);
  if (!(best2 < Unbounded))
  {
    best2 = this->Search(p, Unbounded);
  }
  return std::sqrt(best2);
}

int ClosestTriangleSearch::CellOf(double x, int d) const
{
  return std::clamp(static_cast<int>(std::floor((x - this->Low[d]) / this->CellSize)), 0, this->Cells[d] - 1);
}

std::size_t ClosestTriangleSearch::CellIndex(int i, int j, int k) const
{
  return static_cast<std::size_t>(i) +
    static_cast<std::size_t>(this->Cells[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(this->Cells[1]) * k);
}

double ClosestTriangleSearch::Search(const Point3& p, double bound) const
{
  double best2 = Unbounded;
  double best = bound;
  int lo[3], hi[3];
  for (int d = 0; d < 3; ++d)
  {
    lo[d] = std::isfinite(bound) ? this->CellOf(p[d] - bound, d) : 0;
    hi[d] = std::isfinite(bound) ? this->CellOf(p[d] + bound, d) : this->Cells[d] - 1;
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        const std::size_t c = this->CellIndex(i, j, k);
        if (this->CellStart[c] == this->CellStart[c + 1])
        {
          continue;
        }
        // The distance from p to the cell's box.
        const int ijk[3] = { i, j, k };
        double box2 = 0.0;
        for (int d = 0; d < 3; ++d)
        {
          const double below = (this->Low[d] + ijk[d] * this->CellSize) - p[d];
          const double above = p[d] - (this->Low[d] + (ijk[d] + 1) * this->CellSize);
          const double gap = std::max({ below, above, 0.0 });
          box2 += gap * gap;
        }
        if (box2 > best * best)
        {
          continue;
        }
        for (std::size_t e = this->CellStart[c]; e < this->CellStart[c + 1]; ++e)
        {
          const BoundedTriangle& t = this->Triangles[this->CellTriangles[e]];
          const double reach = best + t.Radius;
          const Point3 offset(p[0] - t.Centre[0], p[1] - t.Centre[1], p[2] - t.Centre[2]);
          if (offset.squaredNorm() > reach * reach)
          {
            continue;
          }
          const double d2 = SquaredDistanceToTriangle(
            p, this->Points[t.Vertex[0]], this->Points[t.Vertex[1]], this->Points[t.Vertex[2]]);
          if (d2 < best2 && d2 <= bound * bound)
          {
            best2 = d2;
            best = std::sqrt(d2);
          }
        }
      }
  return best2;
}

} // namespace vi
