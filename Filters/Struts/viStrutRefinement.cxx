#include "viStrutRefinement.h"

#include <algorithm>
#include <cmath>

namespace vi
{

namespace
{
using Point2 = Eigen::Vector2d;

// Per row of the image, how many strut pixels lie before each column, so
// that a run of columns is tested in constant time.
class StrutRows
{
public:
  explicit StrutRows(const StrutPattern& pattern)
    : Width(pattern.Width)
    , Height(pattern.Height)
    , Before(static_cast<std::size_t>(pattern.Height) * (pattern.Width + 1), 0)
  {
    for (int j = 0; j < this->Height; ++j)
    {
      int* row = &this->Before[static_cast<std::size_t>(j) * (this->Width + 1)];
      for (int i = 0; i < this->Width; ++i)
      {
        row[i + 1] = row[i] + (pattern.At(i, j) != 0.0 ? 1 : 0);
      }
    }
  }

  // Whether row j (any integer) has a strut pixel in columns first..last.
  bool AnyIn(long long j, long long first, long long last) const
  {
    const long long jj = ((j % this->Height) + this->Height) % this->Height;
    const int* row = &this->Before[static_cast<std::size_t>(jj) * (this->Width + 1)];
    if (last - first + 1 >= this->Width)
    {
      return row[this->Width] > 0;
    }
    const long long i0 = ((first % this->Width) + this->Width) % this->Width;
    const long long i1 = i0 + (last - first);
    if (i1 < this->Width)
    {
      return row[i1 + 1] - row[i0] > 0;
    }
    return row[this->Width] - row[i0] + row[i1 - this->Width + 1] > 0;
  }

private:
  int Width, Height;
  std::vector<int> Before;
};

bool MeetsStrutRows(const StrutRows& rows, const Point2& a, const Point2& b, const Point2& c)
{
  const Point2 corners[3] = { a, b, c };
  const double ymin = std::min({ a.y(), b.y(), c.y() }), ymax = std::max({ a.y(), b.y(), c.y() });
  for (long long j = static_cast<long long>(std::floor(ymin)); j <= static_cast<long long>(std::floor(ymax)); ++j)
  {
    // The triangle's slice through the row's band is convex: a pixel of
    // the row meets the triangle exactly when its columns meet the slice's
    // x extent, found at the corners inside the band and where the edges
    // cross its two lines.
    const double lo = std::max(static_cast<double>(j), ymin), hi = std::min(static_cast<double>(j + 1), ymax);
    double xmin = 1e300, xmax = -1e300;
    for (int k = 0; k < 3; ++k)
    {
      const Point2& p = corners[k];
      const Point2& q = corners[(k + 1) % 3];
      if (p.y() >= lo && p.y() <= hi)
      {
        xmin = std::min(xmin, p.x());
        xmax = std::max(xmax, p.x());
      }
      if (p.y() == q.y())
      {
        continue;
      }
      for (double line : { lo, hi })
      {
        const double t = (line - p.y()) / (q.y() - p.y());
        if (t >= 0.0 && t <= 1.0)
        {
          const double x = p.x() + t * (q.x() - p.x());
          xmin = std::min(xmin, x);
          xmax = std::max(xmax, x);
        }
      }
    }
    if (xmin <= xmax &&
      rows.AnyIn(j, static_cast<long long>(std::floor(xmin)), static_cast<long long>(std::floor(xmax))))
    {
      return true;
    }
  }
  return false;
}

// How much triangle (a, b, c) faces along `reference` (twice its area
// times the cosine).
double FacingAlong(const Point3& a, const Point3& b, const Point3& c, const Point3& reference)
{
  return TriangleNormal(a, b, c).dot(reference);
}

} // namespace

bool MeetsStrut(const StrutPattern& pattern, const Point2& a, const Point2& b, const Point2& c)
{
  return !pattern.Empty() && MeetsStrutRows(StrutRows(pattern), a, b, c);
}

std::array<Point2, 3> TriangleInPattern(
  const StrutMapping& mapping, const WallCoordinates& a, const WallCoordinates& b, const WallCoordinates& c)
{
  std::array<Point2, 3> corners = { mapping.PatternPoint(a), mapping.PatternPoint(b), mapping.PatternPoint(c) };
  const double period = mapping.PeriodAround();
  const double xmax = std::max({ corners[0].x(), corners[1].x(), corners[2].x() });
  const double xmin = std::min({ corners[0].x(), corners[1].x(), corners[2].x() });
  if (xmax - xmin > 0.5 * period)
  {
    for (Point2& p : corners)
    {
      if (p.x() < 0.5 * period)
      {
        p.x() += period;
      }
    }
  }
  return corners;
}

StrutRefinementResult RefineAlongStruts(TriangleSurface& surface, std::vector<char>& stented,
  std::vector<WallCoordinates>& coordinates, const StrutMapping& mapping, const StrutPattern& pattern,
  const StrutRefinementParameters& parameters, const ProgressCallback& progress)
{
  StrutRefinementResult result;
  if (pattern.Empty())
  {
    return result;
  }
  const StrutRows rows(pattern);
  const double shortestParentEdge = std::sqrt(3.0) * parameters.MinimumEdgeLength;
  surface.MakeSourcesExplicit();
  if (surface.CellDataFrom.empty())
  {
    surface.CellDataFrom = surface.SourceTriangle;
  }
  // A piece whose old edge (its first) was not flipped, because the
  // triangle across it was not refined with it, is "pending" (Kobbelt's
  // odd state): the edge is flipped when that neighbour is refined, and
  // the piece is refined only together with it, so that no piece is cut
  // again and again along a long edge into slivers.
  std::vector<char> pending(surface.Triangles.size(), 0);
  for (int step = 0; step < parameters.Steps; ++step)
  {
    const std::size_t triangleCount = surface.Triangles.size();
    // The mesh as the step found it: whom each old edge joins.
    const std::vector<Triangle> old = surface.Triangles;
    const std::vector<char> wasPending = pending;
    const VertexStars stars = BuildVertexStars(surface.Points.size(), old);
    // The stented triangle with the directed edge a -> b, and that edge's
    // place in it (-1: none).
    auto withEdge = [&](vtkIdType a, vtkIdType b) -> std::pair<vtkIdType, int> {
      for (vtkIdType k = stars.Offsets[a]; k < stars.Offsets[a + 1]; ++k)
      {
        const vtkIdType t = stars.Triangles[k];
        for (int e = 0; e < 3; ++e)
        {
          if (stented[t] && old[t][e] == a && old[t][(e + 1) % 3] == b)
          {
            return { t, e };
          }
        }
      }
      return { -1, -1 };
    };

    std::vector<char> selected(triangleCount, 0);
    std::vector<vtkIdType> queue;
    for (std::size_t t = 0; t < triangleCount; ++t)
    {
      if (!stented[t] || (pending[t] && withEdge(old[t][1], old[t][0]).first < 0))
      {
        continue; // a pending piece at the region's rim cannot be refined with its neighbour
      }
      const Triangle& tri = old[t];
      const Point3 &a = surface.Points[tri[0]], &b = surface.Points[tri[1]], &c = surface.Points[tri[2]];
      // The edge of an equilateral triangle of the same area: a sliver
      // counts as small, so that refinement ends.
      const double size = std::sqrt(2.0 * TriangleNormal(a, b, c).norm() / std::sqrt(3.0));
      if (size < shortestParentEdge)
      {
        continue;
      }
      const std::array<Point2, 3> image =
        TriangleInPattern(mapping, coordinates[tri[0]], coordinates[tri[1]], coordinates[tri[2]]);
      if (MeetsStrutRows(rows, image[0], image[1], image[2]))
      {
        selected[t] = 1;
        queue.push_back(static_cast<vtkIdType>(t));
      }
    }
    while (!queue.empty())
    {
      const vtkIdType t = queue.back();
      queue.pop_back();
      if (pending[t])
      {
        const vtkIdType neighbour = withEdge(old[t][1], old[t][0]).first;
        if (neighbour >= 0 && !selected[neighbour])
        {
          selected[neighbour] = 1;
          queue.push_back(neighbour);
        }
      }
    }
    const vtkIdType refined = static_cast<vtkIdType>(std::count(selected.begin(), selected.end(), 1));
    result.RefinedPerStep.push_back(refined);
    if (refined == 0)
    {
      result.FlippedPerStep.push_back(0);
      break;
    }

    // One centroid per selected triangle, three triangles in its place:
    // piece k has old edge k first, piece 0 where the triangle was, pieces
    // 1 and 2 at firstPiece[t] and after.
    std::vector<vtkIdType> firstPiece(triangleCount, -1);
    for (std::size_t t = 0; t < triangleCount; ++t)
    {
      if (!selected[t])
      {
        continue;
      }
      const Triangle& tri = old[t];
      const Point3 mean = (surface.Points[tri[0]] + surface.Points[tri[1]] + surface.Points[tri[2]]) / 3.0;
      const auto near = static_cast<long long>(coordinates[tri[0]].Segment);
      const WallCoordinates at = LocateOnAxis(mapping.Axis, mean, near);
      const double radius =
        (coordinates[tri[0]].Radius + coordinates[tri[1]].Radius + coordinates[tri[2]].Radius) / 3.0;
      const Point3 out = mean - at.AxisPoint;
      const Point3 m = out.norm() > 0.0 ? Point3(at.AxisPoint + radius * out.normalized()) : mean;
      const vtkIdType id = static_cast<vtkIdType>(surface.Points.size());
      surface.Points.push_back(m);
      surface.Inserted.push_back({ { tri[0], tri[1], tri[2] }, { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 } });
      coordinates.push_back(LocateOnAxis(mapping.Axis, m, static_cast<long long>(at.Segment)));
      const vtkIdType dataFrom = surface.CellDataFrom[t];
      firstPiece[t] = static_cast<vtkIdType>(surface.Triangles.size());
      surface.Triangles[t] = { tri[0], tri[1], id };
      surface.SourceTriangle[t] = -1;
      pending[t] = 1;
      for (int k = 1; k < 3; ++k)
      {
        surface.Triangles.push_back({ tri[k], tri[(k + 1) % 3], id });
        surface.SourceTriangle.push_back(-1);
        surface.CellDataFrom.push_back(dataFrom);
        stented.push_back(1);
        pending.push_back(1);
      }
    }
    auto piece = [&](vtkIdType t, int k) { return k == 0 ? t : firstPiece[t] + k - 1; };

    // Flip the old edges with a centroid on both sides: two pieces of this
    // step, or a piece and a pending piece of an earlier one left as it
    // was. Piece (a, b, m) and its neighbour (b, a, m') become (a, m', m)
    // and (m', b, m), unless the quad a m' b m is not convex on the wall (a
    // centroid beyond the edge's end, next to an obtuse corner): a flip
    // there would fold the two triangles over each other.
    vtkIdType flipped = 0;
    for (std::size_t t = 0; t < triangleCount; ++t)
    {
      if (!selected[t])
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const auto [neighbour, e] = withEdge(old[t][(k + 1) % 3], old[t][k]);
        vtkIdType other = -1;
        if (neighbour >= 0 && selected[neighbour])
        {
          if (static_cast<std::size_t>(neighbour) < t)
          {
            continue; // flipped from its side
          }
          other = piece(neighbour, e);
        }
        else if (neighbour >= 0 && wasPending[neighbour] && e == 0)
        {
          other = neighbour;
        }
        else
        {
          continue;
        }
        const vtkIdType mine = piece(static_cast<vtkIdType>(t), k);
        Triangle& first = surface.Triangles[mine];
        Triangle& second = surface.Triangles[other];
        const vtkIdType a = first[0], b = first[1], m = first[2], m2 = second[2];
        const Point3 reference = TriangleNormal(surface.Points[a], surface.Points[b], surface.Points[m]) +
          TriangleNormal(surface.Points[b], surface.Points[a], surface.Points[m2]);
        if (FacingAlong(surface.Points[a], surface.Points[m2], surface.Points[m], reference) <= 0.0 ||
          FacingAlong(surface.Points[m2], surface.Points[b], surface.Points[m], reference) <= 0.0)
        {
          continue;
        }
        first = { a, m2, m };
        second = { m2, b, m };
        pending[mine] = 0;
        pending[other] = 0;
        ++flipped;
      }
    }
    result.FlippedPerStep.push_back(flipped);
    ReportProgress(progress, static_cast<double>(step + 1) / parameters.Steps);
  }
  return result;
}

} // namespace vi
