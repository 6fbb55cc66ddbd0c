// The exact closest-triangle search against brute force over every
// triangle: the same distance, to the bit, with and without a bound, from
// the lumen, from the wall and from outside, on a phantom and a real mesh.
#include "viClosestTriangleSearch.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVesselPhantomSource.h>

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
double BruteForceDistance(const vi::TriangleSurface& surface, const vi::Point3& p)
{
  double best2 = std::numeric_limits<double>::infinity();
  for (const vi::Triangle& t : surface.Triangles)
  {
    best2 = std::min(
      best2, vi::SquaredDistanceToTriangle(p, surface.Points[t[0]], surface.Points[t[1]], surface.Points[t[2]]));
  }
  return std::sqrt(best2);
}

// Queries near the surface (points of it moved by up to `spread` along
// random directions) and anywhere in its box grown by `spread`; every query
// also with bounds below, near and above its distance.
void ExpectSameAsBruteForce(const vi::TriangleSurface& surface, int queries, double cellFactor)
{
  vi::Point3 low = surface.Points[0], high = surface.Points[0];
  for (const vi::Point3& p : surface.Points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const double edge = vi::MeanEdgeLength(surface);
  const vi::ClosestTriangleSearch search(surface.Points, surface.Triangles, low, high, cellFactor * edge);
  const double spread = 0.05 * (high - low).norm();
  std::mt19937 random(3);
  std::uniform_int_distribution<std::size_t> vertex(0, surface.Points.size() - 1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> fraction(0.0, 1.0);
  int mismatches = 0;
  for (int q = 0; q < queries; ++q)
  {
    const vi::Point3 direction(unit(random), unit(random), unit(random));
    vi::Point3 p;
    if (q % 2 == 0)
    {
      p = surface.Points[vertex(random)] + spread * fraction(random) * direction;
    }
    else
    {
      const vi::Point3 t(fraction(random), fraction(random), fraction(random));
      p = (low - vi::Point3::Constant(spread)) + t.cwiseProduct(high - low + vi::Point3::Constant(2.0 * spread));
    }
    const double truth = BruteForceDistance(surface, p);
    for (double bound : { vi::ClosestTriangleSearch::Unbounded, 0.5 * truth, truth, 1.000001 * truth + 1e-300,
           2.0 * truth + edge, 0.0 })
    {
      const double found = search.Distance(p, bound);
      mismatches += found == truth ? 0 : 1;
      ASSERT_EQ(found, truth) << "query " << q << " at (" << p.transpose() << "), bound " << bound;
    }
  }
  EXPECT_EQ(mismatches, 0);
}
} // namespace

TEST(ClosestTriangleSearch, SquaredDistanceToTriangleInEachRegion)
{
  const vi::Point3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  // Above the face, beyond an edge, beyond a vertex, on the triangle.
  EXPECT_DOUBLE_EQ(vi::SquaredDistanceToTriangle(vi::Point3(0.5, 0.5, 3), a, b, c), 9.0);
  EXPECT_DOUBLE_EQ(vi::SquaredDistanceToTriangle(vi::Point3(1, -2, 0), a, b, c), 4.0);
  EXPECT_DOUBLE_EQ(vi::SquaredDistanceToTriangle(vi::Point3(-3, -4, 0), a, b, c), 25.0);
  EXPECT_DOUBLE_EQ(vi::SquaredDistanceToTriangle(vi::Point3(0.5, 0.5, 0), a, b, c), 0.0);
  EXPECT_DOUBLE_EQ(vi::SquaredDistanceToTriangle(vi::Point3(2, 2, 0), a, b, c), 2.0);
  // Degenerate: a segment, and a point.
  EXPECT_DOUBLE_EQ(vi::SquaredDistanceToTriangle(vi::Point3(1, 1, 0), a, b, b), 1.0);
  EXPECT_DOUBLE_EQ(vi::SquaredDistanceToTriangle(vi::Point3(0, 0, 2), a, a, a), 4.0);
}

TEST(ClosestTriangleSearch, PhantomDistancesAreTheBruteForceOnes)
{
  const vitest::Phantom phantom = vitest::MakePhantom(vtkVesselPhantomSource::ABDOMINAL_ANEURYSM, 2.0);
  const vi::TriangleSurface surface = vi::ToTriangleSurface(phantom.Surface);
  ASSERT_GT(surface.Triangles.size(), 1000u);
  for (double cellFactor : { 0.7, 4.0, 30.0 })
  {
    ExpectSameAsBruteForce(surface, 300, cellFactor);
  }
}

TEST(ClosestTriangleSearch, RealMeshDistancesAreTheBruteForceOnes)
{
  const vi::TriangleSurface surface = vi::ToTriangleSurface(vitest::ReadTestSurface("abdominal_aorta_open_ends.stl"));
  ASSERT_GT(surface.Triangles.size(), 1000u);
  ExpectSameAsBruteForce(surface, 200, 4.0);
}
