// Section 9.3 through the whole core (MapStruts) on a straight and a bent
// tube: before smoothing every vertex inside the region sits deeper by the
// interpolated intensity times StrutDepth, radially; the struts' share of
// the stented area (where the depth is at least half) matches the image's
// within 5 %; no self-intersections; outside the region, and on its rim,
// every vertex and triangle as it was; smoothing moves only the struts'
// vertices and keeps the mesh clean.
#include "StrutTubes.h"
#include "viMeshIntegrity.h"
#include "viStrutDisplacement.h"
#include "viStrutMap.h"
#include "viTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{

vi::StrutPattern Diamonds(int around, int along)
{
  vi::StrutPatternParameters parameters;
  parameters.Width = 240;
  parameters.Height = 240;
  parameters.CellsAround = around;
  parameters.CellsAlong = along;
  parameters.StrutWidth = 12.0;
  return vi::MakeStrutPattern(parameters).Pattern;
}

// The area of triangle (a, b, c) where the linear interpolation of its
// corners' values is at least `level`.
double AreaAtLeast(const vi::Point3& a, const vi::Point3& b, const vi::Point3& c, double da, double db, double dc,
  double level)
{
  std::vector<std::pair<vi::Point3, double>> polygon = { { a, da }, { b, db }, { c, dc } }, clipped;
  for (std::size_t k = 0; k < polygon.size(); ++k)
  {
    const auto& [p, dp] = polygon[k];
    const auto& [q, dq] = polygon[(k + 1) % polygon.size()];
    if (dp >= level)
    {
      clipped.push_back({ p, dp });
    }
    if ((dp >= level) != (dq >= level))
    {
      const double t = (level - dp) / (dq - dp);
      clipped.push_back({ p + t * (q - p), level });
    }
  }
  double area = 0.0;
  for (std::size_t k = 1; k + 1 < clipped.size(); ++k)
  {
    area += 0.5 * vi::TriangleNormal(clipped[0].first, clipped[k].first, clipped[k + 1].first).norm();
  }
  return area;
}

struct Measured
{
  double WorstDepthError = 0.0; // relative to StrutDepth
  double Share = 0.0, PatternShare = 0.0;
  std::size_t Triangles = 0;
};

Measured RunAndCheck(const struttest::Tube& tube, const vi::StrutPattern& pattern, vi::StrutMapParameters parameters,
  vi::StrutMapResult* kept = nullptr)
{
  Measured measured;
  vi::StrutMapResult local;
  vi::StrutMapResult& result = kept ? *kept : local;
  result = vi::MapStruts(tube.Surface, tube.Stented, tube.Paths, pattern, parameters);
  EXPECT_TRUE(result.Error.empty()) << result.Error;
  if (!result.Error.empty())
  {
    return measured;
  }
  measured.Triangles = result.Triangles.size();
  const std::size_t inputPoints = tube.Surface.Points.size();
  // Outside the region: the same triangles at the same places, the same
  // vertices bit for bit; and the region's rim (vertices a triangle
  // outside shares) stays too.
  std::vector<char> outside(result.Points.size(), 0);
  for (std::size_t t = 0; t < tube.Surface.Triangles.size(); ++t)
  {
    if (!tube.Stented[t])
    {
      EXPECT_EQ(result.Triangles[t], tube.Surface.Triangles[t]);
      for (vtkIdType v : tube.Surface.Triangles[t])
      {
        outside[v] = 1;
      }
    }
  }
  for (std::size_t v = 0; v < inputPoints; ++v)
  {
    if (outside[v])
    {
      EXPECT_TRUE(vitest::SameBits(result.Points[v], tube.Surface.Points[v])) << v;
      EXPECT_EQ(result.Depth[v], 0.0);
    }
  }
  // The depth: intensity at the vertex's place in the pattern times
  // StrutDepth, radially inwards.
  const double depth = result.StrutDepthUsed;
  double strutArea = 0.0, area = 0.0;
  for (std::size_t v = 0; v < result.Points.size(); ++v)
  {
    if (outside[v])
    {
      continue;
    }
    const vi::WallCoordinates at = vi::LocateOnAxis(result.Mapping.Axis, result.RefinedPoints[v]);
    const Eigen::Vector2d xy = result.Mapping.PatternPoint(at);
    const double expected = depth * pattern.Interpolate(xy.x(), xy.y());
    if (parameters.SmoothingIterations == 0)
    {
      const double moved = (result.Points[v] - result.RefinedPoints[v]).norm();
      const double deeper = at.Radius - (result.Points[v] - at.AxisPoint).norm();
      measured.WorstDepthError = std::max(
        { measured.WorstDepthError, std::abs(moved - expected) / depth, std::abs(deeper - expected) / depth,
          std::abs(result.Depth[v] - expected) / depth });
    }
  }
  for (std::size_t t = 0; t < result.Triangles.size(); ++t)
  {
    if (!result.Stented[t])
    {
      continue;
    }
    const vi::Triangle& tri = result.Triangles[t];
    const auto& p = result.RefinedPoints;
    area += 0.5 * vi::TriangleNormal(p[tri[0]], p[tri[1]], p[tri[2]]).norm();
    strutArea += AreaAtLeast(p[tri[0]], p[tri[1]], p[tri[2]], result.Depth[tri[0]], result.Depth[tri[1]],
      result.Depth[tri[2]], 0.5 * depth);
  }
  measured.Share = strutArea / area;
  measured.PatternShare = pattern.StrutShare();
  vi::TriangleSurface output;
  output.Points = result.Points;
  output.Triangles = result.Triangles;
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(output);
  EXPECT_EQ(report.NumberOfSelfIntersections, 0);
  EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
  EXPECT_EQ(report.NumberOfBoundaryLoops, 2);
  EXPECT_EQ(report.NumberOfDegenerateTriangles, 0);
  EXPECT_TRUE(report.IsConsistentlyOriented());
  std::cout << tube.Surface.Triangles.size() << " -> " << result.Triangles.size() << " triangles; depth error "
            << measured.WorstDepthError << " of StrutDepth; strut share " << measured.Share << " (image "
            << measured.PatternShare << "); minimum angle " << report.MinimumAngle << "\n";
  return measured;
}

vi::StrutMapParameters Parameters(int smoothing)
{
  vi::StrutMapParameters parameters;
  parameters.StrutDepth = 0.15;
  parameters.RefinementSteps = 4;
  parameters.MinimumEdgeLength = 0.04;
  parameters.SmoothingIterations = smoothing;
  parameters.ReferenceNormal = vi::Point3(1.0, 0.0, 0.0);
  return parameters;
}

} // namespace

TEST(StrutDisplacement, StraightTubeDepthAndCoverage)
{
  // Radius 5, 48 around (edges 0.65); the region z 6.5..19.6; diamonds of
  // 12 pixels on a 240 x 240 image: struts 1.57 wide.
  const struttest::Tube tube = struttest::StraightTube(48, 41, 5.0, 2.0 * vi::Pi * 5.0 / 48, 10, 30);
  const Measured m = RunAndCheck(tube, Diamonds(4, 2), Parameters(0));
  EXPECT_LE(m.WorstDepthError, 0.05);
  EXPECT_NEAR(m.Share, m.PatternShare, 0.05 * m.PatternShare);
}

TEST(StrutDisplacement, BentTubeDepthAndCoverage)
{
  const struttest::Tube tube = struttest::BentTube(48, 61, 4.0, 30.0, 8, 52);
  vi::StrutMapParameters parameters = Parameters(0);
  parameters.ReferenceNormal = vi::Point3(1.0, 0.0, 0.0);
  parameters.RepeatsAlong = 2.0;
  const Measured m = RunAndCheck(tube, Diamonds(4, 2), parameters);
  EXPECT_LE(m.WorstDepthError, 0.05);
  EXPECT_NEAR(m.Share, m.PatternShare, 0.05 * m.PatternShare);
}

TEST(StrutDisplacement, SmoothingMovesOnlyTheStrutsAndKeepsTheMeshClean)
{
  const struttest::Tube tube = struttest::StraightTube(48, 41, 5.0, 2.0 * vi::Pi * 5.0 / 48, 10, 30);
  const vi::StrutPattern pattern = Diamonds(4, 2);
  vi::StrutMapParameters parameters = Parameters(0);
  const vi::StrutMapResult sharp = vi::MapStruts(tube.Surface, tube.Stented, tube.Paths, pattern, parameters);
  for (bool uniform : { false, true })
  {
    parameters.SmoothingIterations = 3;
    parameters.UniformLaplacian = uniform;
    vi::StrutMapResult smooth;
    RunAndCheck(tube, pattern, parameters, &smooth); // the checks outside the region and of integrity
    ASSERT_EQ(smooth.Points.size(), sharp.Points.size());
    int moved = 0;
    double deepest = 0.0;
    for (std::size_t v = 0; v < sharp.Points.size(); ++v)
    {
      if (sharp.Depth[v] == 0.0)
      {
        ASSERT_TRUE(vitest::SameBits(smooth.Points[v], sharp.Points[v])); // off the struts nothing moves
      }
      else
      {
        moved += !vitest::SameBits(smooth.Points[v], sharp.Points[v]);
      }
      const vi::WallCoordinates at = vi::LocateOnAxis(smooth.Mapping.Axis, smooth.Points[v]);
      deepest = std::max(deepest, 5.0 - at.Radius);
    }
    EXPECT_GT(moved, 100);
    // Smoothing rounds the struts' edges; it neither digs them deeper (but
    // for the flow's own shrinking of the strut's floor, a percent) nor
    // lifts them out of the lumen.
    EXPECT_LE(deepest, 0.15 * 1.01);
    EXPECT_GT(deepest, 0.5 * 0.15);
    std::cout << (uniform ? "uniform" : "cotangent") << " smoothing: deepest " << deepest << "\n";
  }
}
