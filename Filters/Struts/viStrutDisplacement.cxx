#include "viStrutDisplacement.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace vi
{

std::vector<double> DisplaceStruts(TriangleSurface& surface, const std::vector<char>& stented,
  const std::vector<WallCoordinates>& coordinates, const StrutMapping& mapping, const StrutPattern& pattern,
  double strutDepth)
{
  const std::size_t pointCount = surface.Points.size();
  std::vector<double> depth(pointCount, 0.0);
  // 1 on vertices of stented triangles only, 2 where another triangle
  // meets them too (the rim).
  std::vector<unsigned char> role(pointCount, 0);
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    for (vtkIdType v : surface.Triangles[t])
    {
      if (stented[t])
      {
        role[v] = std::max<unsigned char>(role[v], 1);
      }
    }
  }
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    if (!stented[t])
    {
      for (vtkIdType v : surface.Triangles[t])
      {
        if (role[v] == 1)
        {
          role[v] = 2;
        }
      }
    }
  }
  if (pattern.Empty())
  {
    return depth;
  }
  for (std::size_t v = 0; v < pointCount; ++v)
  {
    if (role[v] != 1)
    {
      continue;
    }
    const Eigen::Vector2d xy = mapping.PatternPoint(coordinates[v]);
    // At most half the way to the axis: a vertex that near it lies where
    // the mapping means little (a bifurcated graft's crotch, seen from the
    // other limb's axis), and a full depth could push it through.
    const double d = std::min(strutDepth * pattern.Interpolate(xy.x(), xy.y()), 0.5 * coordinates[v].Radius);
    if (d == 0.0 || coordinates[v].Radius <= 0.0)
    {
      continue;
    }
    const Point3 inward = (coordinates[v].AxisPoint - surface.Points[v]) / coordinates[v].Radius;
    surface.Points[v] += d * inward;
    depth[v] = d;
  }
  return depth;
}

namespace
{

double Cotangent(const Point3& apex, const Point3& p, const Point3& q)
{
  const Point3 u = p - apex, w = q - apex;
  const double sine = u.cross(w).norm();
  return sine > 0.0 ? u.dot(w) / sine : 0.0;
}

} // namespace

void FairPoints(TriangleSurface& surface, const std::vector<char>& movable, int iterations, bool uniformWeights)
{
  const std::size_t pointCount = surface.Points.size();
  std::vector<vtkIdType> unknown(pointCount, -1);
  vtkIdType count = 0;
  for (std::size_t v = 0; v < pointCount; ++v)
  {
    if (movable[v])
    {
      unknown[v] = count++;
    }
  }
  if (count == 0 || iterations <= 0)
  {
    return;
  }
  using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  for (int iteration = 0; iteration < iterations; ++iteration)
  {
    // The weights of each movable vertex's neighbours, over all points
    // (an edge's two opposite corners each add their cotangent; the
    // triplets of one edge are summed).
    std::vector<Eigen::Triplet<double>> weightEntries;
    for (const Triangle& tri : surface.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType apex = tri[k], p = tri[(k + 1) % 3], q = tri[(k + 2) % 3];
        if (unknown[p] < 0 && unknown[q] < 0)
        {
          continue;
        }
        const double w = uniformWeights
          ? 0.5
          : std::max(0.0, 0.5 * Cotangent(surface.Points[apex], surface.Points[p], surface.Points[q]));
        if (unknown[p] >= 0)
        {
          weightEntries.emplace_back(unknown[p], q, w);
        }
        if (unknown[q] >= 0)
        {
          weightEntries.emplace_back(unknown[q], p, w);
        }
      }
    }
    RowMatrix weights(count, static_cast<Eigen::Index>(pointCount));
    weights.setFromTriplets(weightEntries.begin(), weightEntries.end());
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd right(count, 3);
    for (std::size_t v = 0; v < pointCount; ++v)
    {
      const vtkIdType row = unknown[v];
      if (row < 0)
      {
        continue;
      }
      right.row(row) = surface.Points[v].transpose();
      const double total = weights.row(row).sum();
      entries.emplace_back(row, row, 1.0);
      if (!(total > 0.0))
      {
        continue; // every corner around it degenerate: it stays
      }
      // (1 + dt) x_v - dt sum w_vj / sum w x_j = x_v with dt = 1.
      entries.emplace_back(row, row, 1.0);
      for (RowMatrix::InnerIterator it(weights, row); it; ++it)
      {
        const double a = it.value() / total;
        const vtkIdType neighbour = static_cast<vtkIdType>(it.col());
        if (unknown[neighbour] >= 0)
        {
          entries.emplace_back(row, unknown[neighbour], -a);
        }
        else
        {
          right.row(row) += a * surface.Points[neighbour].transpose();
        }
      }
    }
    Eigen::SparseMatrix<double, Eigen::RowMajor> matrix(count, count);
    matrix.setFromTriplets(entries.begin(), entries.end());
    // Diagonally dominant (2 against off-diagonal rows summing to at most
    // 1): BiCGSTAB converges in a handful of iterations.
    Eigen::BiCGSTAB<Eigen::SparseMatrix<double, Eigen::RowMajor>> solver;
    solver.setTolerance(1e-12);
    solver.compute(matrix);
    Eigen::MatrixXd x(count, 3);
    for (int c = 0; c < 3; ++c)
    {
      x.col(c) = solver.solveWithGuess(right.col(c), right.col(c));
    }
    for (std::size_t v = 0; v < pointCount; ++v)
    {
      if (unknown[v] >= 0 && x.row(unknown[v]).allFinite())
      {
        surface.Points[v] = x.row(unknown[v]).transpose();
      }
    }
  }
}

} // namespace vi
