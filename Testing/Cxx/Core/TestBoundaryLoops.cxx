// Ordered boundary loops: centroid, radius and plane of uneven polygons, and
// the openings of phantoms and real meshes.
#include "viBoundaryLoops.h"
#include "viCenterlineGeometry.h"
#include "viTestUtilities.h"
#include "viTriangleSurface.h"

#include <vtkVesselPhantomSource.h>

#include <vtkPolyData.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

TEST(BoundaryLoops, UnevenlySampledCircleHasItsCentreRadiusAndPlane)
{
  const Eigen::Vector3d centre(1.0, -2.0, 3.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 2.0).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal();
  const Eigen::Vector3d w = axis.cross(u);
  const double radius = 3.0;
  std::vector<Eigen::Vector3d> points;
  const int n = 400;
  for (int i = 0; i < n; ++i)
  {
    // Crowded on one side: the vertex average would be pulled there.
    const double t = 2.0 * vi::Pi * i / n;
    const double angle = t + 0.8 * std::sin(t);
    points.push_back(centre + radius * (std::cos(angle) * u + std::sin(angle) * w));
  }
  Eigen::Vector3d vertexAverage = Eigen::Vector3d::Zero();
  for (const auto& p : points)
  {
    vertexAverage += p / n;
  }
  ASSERT_GT((vertexAverage - centre).norm(), 0.1 * radius) << "the test needs a biased sample";

  const vi::BoundaryLoop loop = vi::MeasureLoop(points);
  EXPECT_LT((loop.Centroid - centre).norm(), 1e-3 * radius);
  EXPECT_NEAR(loop.MeanRadius, radius, 1e-3 * radius);
  EXPECT_GT(loop.PlaneNormal.dot(axis), 1.0 - 1e-9); // counter-clockwise about the axis
  EXPECT_LT(loop.PlaneDeviation, 1e-12 * radius);
  EXPECT_NEAR(loop.Area, vi::Pi * radius * radius, 1e-3 * vi::Pi * radius * radius);
  EXPECT_NEAR(loop.Perimeter, 2.0 * vi::Pi * radius, 1e-3 * radius);

  std::reverse(points.begin(), points.end());
  EXPECT_LT(vi::MeasureLoop(points).PlaneNormal.dot(axis), -1.0 + 1e-9) << "the normal follows the order";
}

TEST(BoundaryLoops, TubeOpeningNormalsPointIntoTheVessel)
{
  const vitest::Phantom tube = vitest::MakePhantom(vtkVesselPhantomSource::TUBE);
  const std::vector<vi::BoundaryLoop> loops = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(tube.Surface));
  ASSERT_EQ(loops.size(), 2u);
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(tube.Centerlines);
  ASSERT_EQ(paths.size(), 1u);
  const std::vector<vi::Point3> tangents = vi::Tangents(paths[0].Points);
  for (const vi::BoundaryLoop& loop : loops)
  {
    const bool isInlet = (loop.Centroid - paths[0].Points.front()).norm() < 1e-9;
    const vi::Point3 inward = isInlet ? tangents.front() : vi::Point3(-tangents.back());
    EXPECT_GT(loop.PlaneNormal.dot(inward), 0.99);
    EXPECT_NEAR(loop.MeanRadius, 4.0, 0.04 * 4.0);
    EXPECT_LT(loop.PlaneDeviation, 1e-6 * 4.0) << "the phantom's ends are cut flat";
    std::set<vtkIdType> distinct(loop.PointIds.begin(), loop.PointIds.end());
    EXPECT_EQ(distinct.size(), loop.PointIds.size());
    EXPECT_GT(loop.PointIds.size(), 20u);
  }
}

TEST(BoundaryLoops, ConsecutiveLoopPointsShareABoundaryEdge)
{
  vtkSmartPointer<vtkPolyData> surface = vitest::ReadTestSurface("abdominal_aorta_open_ends.stl");
  const std::vector<vi::BoundaryLoop> loops = vi::ExtractBoundaryLoops(vi::ToTriangleSurface(surface));
  ASSERT_EQ(loops.size(), 3u);
  surface->BuildLinks();
  for (const vi::BoundaryLoop& loop : loops)
  {
    for (std::size_t i = 0; i < loop.PointIds.size(); ++i)
    {
      const vtkIdType a = loop.PointIds[i];
      const vtkIdType b = loop.PointIds[(i + 1) % loop.PointIds.size()];
      vtkNew<vtkIdList> cells;
      surface->GetCellEdgeNeighbors(-1, a, b, cells);
      ASSERT_EQ(cells->GetNumberOfIds(), 1) << "edge " << a << "-" << b << " is not a boundary edge";
    }
    EXPECT_GT(loop.MeanRadius, 1.0);
  }
}
