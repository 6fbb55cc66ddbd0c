#include "viBoundaryLoops.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <unordered_map>

namespace vi
{
BoundaryLoop MeasureLoop(const std::vector<Eigen::Vector3d>& points)
{
  BoundaryLoop loop;
  const std::size_t n = points.size();
  if (n < 2)
  {
    if (n == 1)
    {
      loop.Centroid = points[0];
    }
    return loop;
  }

  // Weight every vertex by half of its two incident edges: the centroid and
  // covariance of the polygon's outline rather than of its vertex sample.
  std::vector<double> weight(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double length = (points[(i + 1) % n] - points[i]).norm();
    loop.Perimeter += length;
    weight[i] += 0.5 * length;
    weight[(i + 1) % n] += 0.5 * length;
  }
  if (loop.Perimeter <= 0.0)
  {
    std::fill(weight.begin(), weight.end(), 1.0); // all points coincide
  }
  const double totalWeight = loop.Perimeter > 0.0 ? loop.Perimeter : static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    loop.Centroid += weight[i] * points[i];
  }
  loop.Centroid /= totalWeight;

  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Eigen::Vector3d vectorArea = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3d d = points[i] - loop.Centroid;
    covariance += weight[i] * d * d.transpose();
    loop.MeanRadius += weight[i] * d.norm();
    vectorArea += 0.5 * d.cross(points[(i + 1) % n] - loop.Centroid);
  }
  loop.MeanRadius /= totalWeight;
  loop.Area = vectorArea.norm();

  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (normal.dot(vectorArea) < 0.0)
  {
    normal = -normal;
  }
  loop.PlaneNormal = normal.normalized();
  for (const auto& p : points)
  {
    loop.PlaneDeviation = std::max(loop.PlaneDeviation, std::abs((p - loop.Centroid).dot(normal)));
  }
  return loop;
}

void MeasureLoop(const std::vector<Point3>& surfacePoints, BoundaryLoop& loop)
{
  std::vector<Eigen::Vector3d> points(loop.PointIds.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    points[i] = surfacePoints[loop.PointIds[i]];
  }
  std::vector<vtkIdType> ids = std::move(loop.PointIds);
  loop = MeasureLoop(points);
  loop.PointIds = std::move(ids);
}

std::vector<BoundaryLoop> ExtractBoundaryLoops(const TriangleSurface& surface)
{
  std::vector<BoundaryLoop> loops;
  if (surface.Points.empty())
  {
    return loops;
  }

  // Half-edges grouped by their first vertex (a counting sort), so that
  // the twin of a -> b is found among the few half-edges leaving b.
  const vtkIdType numberOfPoints = static_cast<vtkIdType>(surface.Points.size());
  std::vector<vtkIdType> first(numberOfPoints + 1, 0);
  std::vector<vtkIdType> target;
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<vtkIdType> fill;
    if (pass == 1)
    {
      for (vtkIdType p = 0; p < numberOfPoints; ++p)
      {
        first[p + 1] += first[p];
      }
      target.resize(first[numberOfPoints]);
      fill.assign(first.begin(), first.end() - 1);
    }
    for (const Triangle& tri : surface.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = tri[k];
        const vtkIdType b = tri[(k + 1) % 3];
        if (a == b)
        {
          continue;
        }
        if (pass == 0)
        {
          ++first[a + 1];
        }
        else
        {
          target[fill[a]++] = b;
        }
      }
    }
  }
  auto count = [&](vtkIdType from, vtkIdType to) {
    return std::count(target.begin() + first[from], target.begin() + first[from + 1], to);
  };

  // A boundary edge is used by exactly one triangle; its loop runs in the
  // direction of that triangle.
  std::unordered_multimap<vtkIdType, vtkIdType> next;
  for (vtkIdType a = 0; a < numberOfPoints; ++a)
  {
    for (vtkIdType h = first[a]; h < first[a + 1]; ++h)
    {
      const vtkIdType b = target[h];
      if (count(a, b) + count(b, a) == 1)
      {
        next.emplace(a, b);
      }
    }
  }

  while (!next.empty())
  {
    BoundaryLoop loop;
    const vtkIdType start = next.begin()->first;
    vtkIdType current = start;
    while (true)
    {
      auto it = next.find(current);
      if (it == next.end())
      {
        break; // an open chain: only on an inconsistently oriented mesh
      }
      loop.PointIds.push_back(current);
      current = it->second;
      next.erase(it);
      if (current == start)
      {
        break;
      }
    }
    MeasureLoop(surface.Points, loop);
    loops.push_back(std::move(loop));
  }
  return loops;
}

} // namespace vi
