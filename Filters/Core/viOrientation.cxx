#include "viOrientation.h"

#include "viTriangleSurface.h"

#include <array>

namespace vi
{
namespace
{

// Whether `tri` uses the directed edge a -> b.
bool Uses(const Triangle& tri, vtkIdType a, vtkIdType b)
{
  for (int k = 0; k < 3; ++k)
  {
    if (tri[k] == a && tri[(k + 1) % 3] == b)
    {
      return true;
    }
  }
  return false;
}

// The one other triangle with the edge {a, b}, or -1 on a boundary or a
// non-manifold edge.
vtkIdType Across(const VertexStars& stars, const std::vector<Triangle>& triangles, vtkIdType t, vtkIdType a,
  vtkIdType b)
{
  vtkIdType found = -1;
  for (vtkIdType k = stars.Offsets[a]; k < stars.Offsets[a + 1]; ++k)
  {
    const vtkIdType u = stars.Triangles[k];
    const Triangle& tri = triangles[u];
    if (u != t && (tri[0] == b || tri[1] == b || tri[2] == b))
    {
      if (found >= 0)
      {
        return -1;
      }
      found = u;
    }
  }
  return found;
}

bool IsConsistent(const VertexStars& stars, const std::vector<Triangle>& triangles)
{
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Triangle& tri = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = tri[k], b = tri[(k + 1) % 3];
      const vtkIdType u = Across(stars, triangles, static_cast<vtkIdType>(t), a, b);
      if (u >= 0 && Uses(triangles[u], a, b))
      {
        return false;
      }
    }
  }
  return true;
}

double Area(const std::vector<Point3>& points, const Triangle& tri)
{
  return 0.5 * (points[tri[1]] - points[tri[0]]).cross(points[tri[2]] - points[tri[0]]).norm();
}

} // namespace

std::size_t OrientConsistently(const std::vector<Point3>& points, std::vector<Triangle>& triangles)
{
  const VertexStars stars = BuildVertexStars(points.size(), triangles);
  if (IsConsistent(stars, triangles))
  {
    return 0;
  }
  // flip[t]: whether t must turn to agree with its piece's first triangle.
  std::vector<signed char> flip(triangles.size(), -1);
  std::vector<vtkIdType> piece, front;
  std::size_t flipped = 0;
  for (std::size_t seed = 0; seed < triangles.size(); ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    flip[seed] = 0;
    piece.assign(1, static_cast<vtkIdType>(seed));
    front.assign(1, static_cast<vtkIdType>(seed));
    while (!front.empty())
    {
      const vtkIdType t = front.back();
      front.pop_back();
      const Triangle& tri = triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = tri[k], b = tri[(k + 1) % 3];
        const vtkIdType u = Across(stars, triangles, t, a, b);
        if (u < 0 || flip[u] >= 0)
        {
          continue;
        }
        // Agreeing neighbours run the shared edge the other way.
        flip[u] = static_cast<signed char>(flip[t] ^ (Uses(triangles[u], a, b) ? 1 : 0));
        piece.push_back(u);
        front.push_back(u);
      }
    }
    double kept = 0.0, turned = 0.0;
    for (vtkIdType t : piece)
    {
      (flip[t] ? turned : kept) += Area(points, triangles[t]);
    }
    const signed char turn = turned > kept ? 0 : 1;
    for (vtkIdType t : piece)
    {
      if (flip[t] == turn)
      {
        std::swap(triangles[t][1], triangles[t][2]);
        ++flipped;
      }
    }
  }
  return flipped;
}

} // namespace vi
