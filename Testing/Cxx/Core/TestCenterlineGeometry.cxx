// Centerline arithmetic: arc length, projection, frames, resampling, and
// VMTK-style centerline input and output.
#include "viCenterlineGeometry.h"
#include "viTestUtilities.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
std::vector<vi::Point3> Helix(int n, double radius, double pitch, double turns)
{
  std::vector<vi::Point3> points;
  for (int i = 0; i <= n; ++i)
  {
    const double t = 2.0 * vi::Pi * turns * i / n;
    points.emplace_back(radius * std::cos(t), radius * std::sin(t), pitch * t / (2.0 * vi::Pi));
  }
  return points;
}
} // namespace

TEST(CenterlineGeometry, ArcLengthAndProjection)
{
  const std::vector<vi::Point3> points{ { 0, 0, 0 }, { 3, 0, 0 }, { 3, 4, 0 } };
  const std::vector<double> s = vi::ArcLengths(points);
  EXPECT_DOUBLE_EQ(s[1], 3.0);
  EXPECT_DOUBLE_EQ(s[2], 7.0);

  const vi::PolylineLocation at = vi::ClosestPointOnPolyline(points, vi::Point3(4, 1, 2));
  EXPECT_EQ(at.Segment, 1u);
  EXPECT_DOUBLE_EQ(at.T, 0.25);
  EXPECT_TRUE(at.Point.isApprox(vi::Point3(3, 1, 0)));
  EXPECT_DOUBLE_EQ(at.Distance, std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(at.Abscissa, 4.0);

  const vi::PolylineLocation mid = vi::LocateAbscissa(points, s, 1.5);
  EXPECT_TRUE(mid.Point.isApprox(vi::Point3(1.5, 0, 0)));
  EXPECT_DOUBLE_EQ(vi::InterpolateAt({ 1.0, 3.0, 5.0 }, mid), 2.0);
  EXPECT_TRUE(vi::LocateAbscissa(points, s, 100.0).Point.isApprox(points.back())) << "clamped";
}

TEST(CenterlineGeometry, ParallelTransportOfAPlanarCurveKeepsThePlaneNormal)
{
  std::vector<vi::Point3> arc;
  for (int i = 0; i <= 200; ++i)
  {
    const double t = 1.5 * vi::Pi * i / 200;
    arc.emplace_back(5.0 * std::cos(t), 5.0 * std::sin(t), 0.0);
  }
  const std::vector<vi::Frame> frames = vi::ParallelTransportFrames(arc, vi::Point3(0, 0, 1));
  for (const vi::Frame& f : frames)
  {
    EXPECT_NEAR(f.Normal.z(), 1.0, 1e-9);
    EXPECT_NEAR(f.Tangent.dot(f.Normal), 0.0, 1e-12);
  }
}

TEST(CenterlineGeometry, ParallelTransportFramesDoNotTwistAlongAHelix)
{
  // Along a helix (a cos t, a sin t, c t) a rotation-minimizing normal turns
  // against the Frenet frame at the torsion's rate: its angle to the Frenet
  // normal is theta0 - tau s, with tau = c / (a^2 + c^2).
  const double a = 5.0;
  const double pitch = 8.0;
  const double c = pitch / (2.0 * vi::Pi);
  const double turns = 3.0;
  const int n = 3000;
  const std::vector<vi::Point3> helix = Helix(n, a, pitch, turns);
  const std::vector<vi::Frame> frames = vi::ParallelTransportFrames(helix);
  const double tau = c / (a * a + c * c);
  const double speed = std::sqrt(a * a + c * c);
  double theta0 = 0.0;
  double worst = 0.0;
  for (int i = 0; i <= n; ++i)
  {
    const vi::Frame& f = frames[i];
    EXPECT_NEAR(f.Normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(f.Normal.dot(f.Tangent), 0.0, 1e-12);
    EXPECT_NEAR(f.Binormal.dot(f.Tangent.cross(f.Normal)), 1.0, 1e-12);
    const double t = 2.0 * vi::Pi * turns * i / n;
    const vi::Point3 frenetNormal(-std::cos(t), -std::sin(t), 0.0);
    const vi::Point3 tangent = vi::Point3(-a * std::sin(t), a * std::cos(t), c) / speed;
    const vi::Point3 frenetBinormal = tangent.cross(frenetNormal);
    const double theta = std::atan2(f.Normal.dot(frenetBinormal), f.Normal.dot(frenetNormal));
    if (i == 0)
    {
      theta0 = theta;
    }
    const double expected = theta0 - tau * speed * t;
    worst = std::max(worst, std::abs(std::remainder(theta - expected, 2.0 * vi::Pi)));
  }
  EXPECT_LT(worst, 1e-3) << "radians off the rotation-minimizing frame";
}

TEST(CenterlineGeometry, ResamplingIsEvenAndKeepsTheEnds)
{
  vi::CenterlinePath path;
  path.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 5, 0 } };
  path.Radii = { 1.0, 2.0, 7.0 };
  const vi::CenterlinePath resampled = vi::ResamplePath(path, 0.4);
  const std::vector<double> s = vi::ArcLengths(resampled.Points);
  ASSERT_GE(resampled.Points.size(), 16u);
  for (std::size_t i = 1; i < s.size(); ++i)
  {
    EXPECT_LE(s[i] - s[i - 1], 0.4 + 1e-12);
  }
  EXPECT_EQ(resampled.Points.front(), path.Points.front());
  EXPECT_EQ(resampled.Points.back(), path.Points.back());
  // Every sample lies on the original at equal steps of its arc length (6).
  const std::size_t segments = resampled.Points.size() - 1;
  for (std::size_t i = 0; i <= segments; ++i)
  {
    const vi::PolylineLocation at = vi::ClosestPointOnPolyline(path.Points, resampled.Points[i]);
    EXPECT_LT(at.Distance, 1e-12);
    EXPECT_NEAR(at.Abscissa, 6.0 * i / segments, 1e-12);
    // Radius linear in arc length on each leg, which here makes it 1 + s throughout.
    EXPECT_NEAR(resampled.Radii[i], 1.0 + at.Abscissa, 1e-9);
  }
}

TEST(CenterlineGeometry, VmtkCenterlinesReadAndRoundTrip)
{
  vtkSmartPointer<vtkPolyData> vmtk = vitest::ReadTestSurface("thoracic_aorta_arch_centerlines.vtp");
  const std::vector<vi::CenterlinePath> paths = vi::ReadCenterlinePaths(vmtk);
  ASSERT_EQ(paths.size(), 4u);
  for (const auto& path : paths)
  {
    ASSERT_EQ(path.Radii.size(), path.Points.size());
    EXPECT_GT(*std::min_element(path.Radii.begin(), path.Radii.end()), 0.0);
  }
  vtkSmartPointer<vtkPolyData> written = vi::MakeCenterlinePolyData(paths);
  EXPECT_EQ(written->GetNumberOfLines(), 4);
  ASSERT_NE(written->GetCellData()->GetArray("CenterlineIds"), nullptr);
  ASSERT_NE(written->GetPointData()->GetArray("Abscissa"), nullptr);
  const std::vector<vi::CenterlinePath> again = vi::ReadCenterlinePaths(written);
  ASSERT_EQ(again.size(), paths.size());
  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    EXPECT_EQ(again[p].Points, paths[p].Points);
    EXPECT_EQ(again[p].Radii, paths[p].Radii);
  }
  // A point near the aortic root projects onto one of the paths.
  const vi::CenterlineLocation at = vi::ProjectOntoCenterlines(paths, paths[2].Points[10] + vi::Point3(0.5, 0, 0));
  EXPECT_LE(at.Location.Distance, 0.5 + 1e-12);
}
