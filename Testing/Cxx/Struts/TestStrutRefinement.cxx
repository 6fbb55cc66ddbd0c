// Section 9.2's adaptive sqrt(3) refinement on a straight tube with a
// known pattern: exactly the triangles whose image meets a strut pixel get
// a centroid (two more triangles each), across the phi seam too; the mesh
// stays a conforming 2-manifold (no T-junctions, same openings);
// everything else keeps its ids and coordinates bit for bit; refinement
// stays near the struts and stops at MinimumEdgeLength.
#include "StrutTubes.h"
#include "viBoundaryLoops.h"
#include "viMeshIntegrity.h"
#include "viStrutRefinement.h"
#include "viTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace
{
using Point2 = Eigen::Vector2d;

struct Refined
{
  struttest::Tube Tube;
  vi::TriangleSurface Input;
  vi::StrutMapping Mapping;
  std::vector<vi::WallCoordinates> Coordinates;
  vi::StrutRefinementResult Result;
};

vi::StrutPattern Pattern(int width, int height, const std::function<bool(int, int)>& strut)
{
  vi::StrutPattern pattern;
  pattern.Width = width;
  pattern.Height = height;
  pattern.Intensity.resize(static_cast<std::size_t>(width) * height);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      pattern.Intensity[j * width + i] = strut(i, j) ? 1.0 : 0.0;
    }
  }
  return pattern;
}

Refined Refine(const vi::StrutPattern& pattern, int steps, double minimumEdge)
{
  Refined r;
  // 48 around, radius 5: edges of 0.65, rings as far apart; rings 10..30
  // stented (z 6.5..19.6 of 0..26).
  r.Tube = struttest::StraightTube(48, 41, 5.0, 2.0 * vi::Pi * 5.0 / 48, 10, 30);
  r.Input = r.Tube.Surface;
  r.Mapping.Axis = vi::MakeStentAxis(r.Tube.Paths, struttest::RegionPoints(r.Tube), vi::Point3(1.0, 0.0, 0.0));
  r.Mapping.Width = pattern.Width;
  r.Mapping.Height = pattern.Height;
  r.Coordinates.resize(r.Input.Points.size());
  for (std::size_t v = 0; v < r.Input.Points.size(); ++v)
  {
    r.Coordinates[v] = vi::LocateOnAxis(r.Mapping.Axis, r.Input.Points[v]);
  }
  r.Mapping.Start = r.Tube.Z[10 * 48];
  r.Mapping.Length = r.Tube.Z[30 * 48] - r.Mapping.Start;
  vi::StrutRefinementParameters parameters;
  parameters.Steps = steps;
  parameters.MinimumEdgeLength = minimumEdge;
  vi::TriangleSurface& surface = r.Tube.Surface;
  r.Result = vi::RefineAlongStruts(surface, r.Tube.Stented, r.Coordinates, r.Mapping, pattern, parameters);
  return r;
}

// Vertices lying inside an edge they are not an end of (the points
// bucketed in a grid of the shortest edge, so that each edge looks at
// its neighbourhood only).
int CountTJunctions(const vi::TriangleSurface& surface)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  double shortest = 1e300;
  for (const vi::Triangle& tri : surface.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = tri[k], b = tri[(k + 1) % 3];
      edges[{ std::min(a, b), std::max(a, b) }] = 1;
      shortest = std::min(shortest, (surface.Points[a] - surface.Points[b]).norm());
    }
  }
  auto cellOf = [shortest](const vi::Point3& p) {
    return std::array<long long, 3>{ static_cast<long long>(std::floor(p.x() / shortest)),
      static_cast<long long>(std::floor(p.y() / shortest)), static_cast<long long>(std::floor(p.z() / shortest)) };
  };
  std::map<std::array<long long, 3>, std::vector<vtkIdType>> grid;
  for (std::size_t v = 0; v < surface.Points.size(); ++v)
  {
    grid[cellOf(surface.Points[v])].push_back(static_cast<vtkIdType>(v));
  }
  int count = 0;
  for (const auto& [edge, unused] : edges)
  {
    const vi::Point3 &a = surface.Points[edge.first], &b = surface.Points[edge.second];
    const double length = (b - a).norm();
    const std::array<long long, 3> lo = cellOf(a.cwiseMin(b)), hi = cellOf(a.cwiseMax(b));
    for (long long x = lo[0]; x <= hi[0]; ++x)
      for (long long y = lo[1]; y <= hi[1]; ++y)
        for (long long z = lo[2]; z <= hi[2]; ++z)
        {
          const auto found = grid.find({ x, y, z });
          if (found == grid.end())
          {
            continue;
          }
          for (vtkIdType v : found->second)
          {
            if (v == edge.first || v == edge.second)
            {
              continue;
            }
            const vi::Point3& p = surface.Points[v];
            const double t = (p - a).dot(b - a) / (length * length);
            if (t > 1e-6 && t < 1.0 - 1e-6 && ((a + t * (b - a)) - p).norm() < 1e-6 * length)
            {
              ++count;
            }
          }
        }
  }
  return count;
}

void ExpectConformingManifold(const Refined& r)
{
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(r.Tube.Surface);
  EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 2); // the tube's two openings, no crack
  EXPECT_EQ(report.NumberOfSelfIntersections, 0);
  EXPECT_EQ(report.NumberOfDegenerateTriangles, 0);
  EXPECT_TRUE(report.IsConsistentlyOriented());
  EXPECT_EQ(report.NumberOfConnectedComponents, 1);
}

// The original triangle t's image meets a pattern band of rows [lo, hi).
bool MeetsRows(const Refined& r, std::size_t t, double lo, double hi)
{
  double ymin = 1e300, ymax = -1e300;
  for (vtkIdType v : r.Input.Triangles[t])
  {
    const double y = r.Mapping.PatternPoint(r.Coordinates[v]).y();
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
  }
  return ymax >= lo && ymin <= hi;
}

} // namespace

TEST(StrutRefinement, MeetsStrutCoversTheThreeCasesAndTheSeam)
{
  // One strut pixel, (10, 10) to (11, 11).
  const vi::StrutPattern pattern = Pattern(20, 20, [](int i, int j) { return i == 10 && j == 10; });
  // (a) a corner inside the pixel; (b) the pixel inside the triangle;
  // (c) edges crossing, no corner of either inside the other.
  EXPECT_TRUE(vi::MeetsStrut(pattern, { 10.5, 10.5 }, { 14, 10.5 }, { 14, 14 }));
  EXPECT_TRUE(vi::MeetsStrut(pattern, { 5, 5 }, { 16, 5 }, { 10.5, 16 }));
  EXPECT_TRUE(vi::MeetsStrut(pattern, { 9.8, 10.2 }, { 11.2, 10.2 }, { 10.5, 12.5 }));
  EXPECT_TRUE(vi::MeetsStrut(pattern, { 9.0, 10.5 }, { 12.0, 10.4 }, { 10.5, 9.0 }));
  // Near, but apart: beside the pixel's corner, beyond a diagonal edge.
  EXPECT_FALSE(vi::MeetsStrut(pattern, { 11.1, 11.1 }, { 14, 11.1 }, { 14, 14 }));
  EXPECT_FALSE(vi::MeetsStrut(pattern, { 9.0, 11.5 }, { 10.4, 12.9 }, { 8, 14 }));
  EXPECT_FALSE(vi::MeetsStrut(pattern, { 8.9, 9.0 }, { 9.9, 9.0 }, { 9.9, 9.95 }));
  // The image repeats: the same pixel one period away in each direction.
  EXPECT_TRUE(vi::MeetsStrut(pattern, { 30.5, 30.5 }, { 34, 30.5 }, { 34, 34 }));
  EXPECT_TRUE(vi::MeetsStrut(pattern, { -9.5, -9.5 }, { -6, -9.5 }, { -6, -6 }));
}

TEST(StrutRefinement, OneStepRefinesExactlyTheTrianglesOnTheStrut)
{
  // A ring strut, rows 40..59 of 100: the middle fifth of the region.
  const vi::StrutPattern pattern = Pattern(200, 100, [](int, int j) { return j >= 40 && j < 60; });
  const Refined r = Refine(pattern, 1, 0.0);
  ASSERT_EQ(r.Result.RefinedPerStep.size(), 1u);
  const vtkIdType refined = r.Result.RefinedPerStep[0];
  EXPECT_EQ(r.Tube.Surface.Triangles.size(), r.Input.Triangles.size() + 2 * refined);
  EXPECT_EQ(r.Tube.Surface.Points.size(), r.Input.Points.size() + refined);
  vtkIdType expected = 0;
  for (std::size_t t = 0; t < r.Input.Triangles.size(); ++t)
  {
    const bool meets = r.Tube.Stented[t] && MeetsRows(r, t, 40.0, 60.0);
    expected += meets;
    if (!meets)
    {
      EXPECT_EQ(r.Tube.Surface.Triangles[t], r.Input.Triangles[t]) << t; // kept, same place
      EXPECT_EQ(r.Tube.Surface.CellDataSourceOf(t), static_cast<vtkIdType>(t));
    }
    else
    {
      // Its cell data goes to its pieces.
      EXPECT_EQ(r.Tube.Surface.CellDataSourceOf(t), static_cast<vtkIdType>(t));
      EXPECT_EQ(r.Tube.Surface.SourceOf(t), -1);
    }
  }
  EXPECT_EQ(refined, expected);
  EXPECT_GT(refined, 48 * 2 * 3); // a ring of triangles at least three rings high
  for (std::size_t v = 0; v < r.Input.Points.size(); ++v)
  {
    ASSERT_TRUE(vitest::SameBits(r.Tube.Surface.Points[v], r.Input.Points[v]));
  }
  // The new vertices on the tube's wall (pushed out from the centroid).
  for (std::size_t v = r.Input.Points.size(); v < r.Tube.Surface.Points.size(); ++v)
  {
    const vi::Point3& p = r.Tube.Surface.Points[v];
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 5.0, 1e-9);
  }
  ExpectConformingManifold(r);
  EXPECT_EQ(CountTJunctions(r.Tube.Surface), 0);
  EXPECT_GT(r.Result.FlippedPerStep[0], refined); // inside the band every old edge is flipped
}

TEST(StrutRefinement, RefinesAcrossThePhiSeamAndNowhereElse)
{
  // A strut along the whole stent across phi = 0: columns 195..199 and 0..4.
  const vi::StrutPattern pattern = Pattern(200, 100, [](int i, int) { return i < 5 || i >= 195; });
  const Refined r = Refine(pattern, 2, 0.0);
  ExpectConformingManifold(r);
  EXPECT_EQ(CountTJunctions(r.Tube.Surface), 0);
  vtkIdType seamTriangles = 0;
  for (std::size_t t = 0; t < r.Input.Triangles.size(); ++t)
  {
    if (!r.Tube.Stented[t])
    {
      continue;
    }
    // Column of each corner (48 around): the seam's triangles join
    // columns 47 and 0, the far side's lie within 8..40.
    int low = 48, high = -1;
    for (vtkIdType v : r.Input.Triangles[t])
    {
      low = std::min(low, static_cast<int>(v % 48));
      high = std::max(high, static_cast<int>(v % 48));
    }
    const bool seam = low == 0 && high == 47;
    const bool far = low >= 8 && high <= 40;
    if (seam)
    {
      ++seamTriangles;
      EXPECT_NE(r.Tube.Surface.Triangles[t], r.Input.Triangles[t]); // refined
    }
    if (far)
    {
      EXPECT_EQ(r.Tube.Surface.Triangles[t], r.Input.Triangles[t]);
    }
  }
  EXPECT_EQ(seamTriangles, 2 * 20); // two per stented ring gap
  // The strut is 10 pixels of 200 around: every new vertex within the
  // strut or one original triangle (4.2 pixels) of it.
  for (std::size_t v = r.Input.Points.size(); v < r.Tube.Surface.Points.size(); ++v)
  {
    const double x = r.Mapping.PatternPoint(r.Coordinates[v]).x();
    const double fromStrut = std::min(std::abs(x - 0.0), std::abs(x - 200.0));
    EXPECT_LE(fromStrut, 5.0 + 4.2) << x;
  }
}

TEST(StrutRefinement, CountsGrowByTwoPerCentroidAndStayNearTheStruts)
{
  const vi::StrutPattern pattern = Pattern(200, 100, [](int, int j) { return j >= 40 && j < 60; });
  const Refined r = Refine(pattern, 4, 0.0);
  ASSERT_EQ(r.Result.RefinedPerStep.size(), 4u);
  vtkIdType centroids = 0;
  for (vtkIdType n : r.Result.RefinedPerStep)
  {
    centroids += n;
  }
  EXPECT_EQ(r.Tube.Surface.Triangles.size(), r.Input.Triangles.size() + 2 * centroids);
  EXPECT_EQ(r.Tube.Surface.Points.size(), r.Input.Points.size() + centroids);
  // Later steps refine a thinner and thinner seam along the strut's
  // edges... but each step's triangles are a third of their parents: more
  // of them.
  for (std::size_t s = 1; s < 4; ++s)
  {
    EXPECT_GT(r.Result.RefinedPerStep[s], r.Result.RefinedPerStep[s - 1]);
  }
  // Original triangles are 0.65 high: 5 pixels of y (20 rings of 0.65 =
  // 13 over 100 pixels). New vertices only within that of the band.
  for (std::size_t v = r.Input.Points.size(); v < r.Tube.Surface.Points.size(); ++v)
  {
    const double y = r.Mapping.PatternPoint(r.Coordinates[v]).y();
    EXPECT_GE(y, 40.0 - 5.0);
    EXPECT_LE(y, 60.0 + 5.0);
  }
  ExpectConformingManifold(r);
  EXPECT_EQ(CountTJunctions(r.Tube.Surface), 0);
  for (std::size_t v = 0; v < r.Input.Points.size(); ++v)
  {
    ASSERT_TRUE(vitest::SameBits(r.Tube.Surface.Points[v], r.Input.Points[v]));
  }
  std::cout << "triangles " << r.Input.Triangles.size() << " -> " << r.Tube.Surface.Triangles.size() << "\n";
}

TEST(StrutRefinement, StopsAtTheMinimumEdgeLength)
{
  const vi::StrutPattern pattern = Pattern(200, 100, [](int, int j) { return j >= 40 && j < 60; });
  // Edges of 0.65 / sqrt(3)^k: 0.375, 0.217, 0.125, 0.072 ... a minimum of
  // 0.1 allows three generations.
  const Refined eight = Refine(pattern, 8, 0.1);
  const Refined twelve = Refine(pattern, 12, 0.1);
  EXPECT_EQ(eight.Tube.Surface.Triangles.size(), twelve.Tube.Surface.Triangles.size());
  EXPECT_EQ(eight.Result.RefinedPerStep.back(), 0);
  EXPECT_LE(eight.Result.RefinedPerStep.size(), 5u);
  // No triangle was refined whose mean edge was below sqrt(3) times the
  // minimum: new edges average at least the minimum's order.
  double shortest = 1e300;
  for (const vi::Triangle& tri : eight.Tube.Surface.Triangles)
  {
    const auto& p = eight.Tube.Surface.Points;
    shortest = std::min(shortest, ((p[tri[0]] - p[tri[1]]).norm() + (p[tri[1]] - p[tri[2]]).norm() +
                                    (p[tri[2]] - p[tri[0]]).norm()) / 3.0);
  }
  EXPECT_GE(shortest, 0.5 * 0.1);
  // A minimum above the mesh's edges refines nothing.
  const Refined none = Refine(pattern, 3, 1.0);
  EXPECT_EQ(none.Tube.Surface.Triangles, none.Input.Triangles);
}
