// Section 9.1's mapping on tubes with known coordinates: on a straight and
// on a bent tube every stented vertex's azimuth (parallel-transported
// frames) and abscissa match the formula, and the pattern coordinates
// follow x = phi / 2 pi W, y = z / L H with repeats and phase.
#include "StrutTubes.h"
#include "viStrutMapping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

double AngleBetween(double a, double b)
{
  double d = std::fmod(std::abs(a - b), 2.0 * vi::Pi);
  return std::min(d, 2.0 * vi::Pi - d);
}

void ExpectAnalyticCoordinates(const struttest::Tube& tube, const vi::Point3& referenceNormal, double radius,
  double phiTolerance, double zTolerance)
{
  const vi::StentAxis axis = vi::MakeStentAxis(tube.Paths, struttest::RegionPoints(tube), referenceNormal);
  ASSERT_GE(axis.Points.size(), 2u);
  EXPECT_NEAR(axis.MeanRadius, radius, 0.01 * radius);
  double worstPhi = 0.0, worstZ = 0.0, worstR = 0.0;
  std::vector<char> inRegion(tube.Surface.Points.size(), 0);
  for (std::size_t t = 0; t < tube.Surface.Triangles.size(); ++t)
  {
    for (vtkIdType v : tube.Surface.Triangles[t])
    {
      inRegion[v] = inRegion[v] || tube.Stented[t];
    }
  }
  for (std::size_t v = 0; v < tube.Surface.Points.size(); ++v)
  {
    if (!inRegion[v])
    {
      continue;
    }
    const vi::WallCoordinates at = vi::LocateOnAxis(axis, tube.Surface.Points[v]);
    worstPhi = std::max(worstPhi, AngleBetween(at.Phi, tube.Phi[v]));
    worstZ = std::max(worstZ, std::abs(at.Abscissa - tube.Z[v]));
    worstR = std::max(worstR, std::abs(at.Radius - radius));
    ASSERT_GE(at.Phi, 0.0);
    ASSERT_LT(at.Phi, 2.0 * vi::Pi);
  }
  EXPECT_LE(worstPhi, phiTolerance);
  EXPECT_LE(worstZ, zTolerance);
  EXPECT_LE(worstR, 0.01 * radius);
  std::cout << "worst phi error " << worstPhi << " rad, z error " << worstZ << ", r error " << worstR << "\n";
}

} // namespace

TEST(StrutMapping, StraightTubeHasTheFormulasCoordinates)
{
  const struttest::Tube tube = struttest::StraightTube(64, 41, 5.0, 0.5, 10, 30);
  ExpectAnalyticCoordinates(tube, vi::Point3(1.0, 0.0, 0.0), 5.0, 1e-9, 1e-9);
}

TEST(StrutMapping, BentTubeHasTheFormulasCoordinates)
{
  // Radius 4 about a bend of radius 30: the inner wall is 26 from the
  // bend's centre. The axis is resampled at an eighth of a radius (chords
  // of 0.017 rad, sagitta 1e-3): phi within a milliradian, z within 1e-3
  // of the bend.
  const struttest::Tube tube = struttest::BentTube(64, 61, 4.0, 30.0, 10, 50);
  ExpectAnalyticCoordinates(tube, vi::Point3(std::cos(-0.2), 0.0, std::sin(-0.2)), 4.0, 1e-3, 0.005);
}

TEST(StrutMapping, PatternCoordinatesFollowTheInverseMapping)
{
  const struttest::Tube tube = struttest::StraightTube(64, 41, 5.0, 0.5, 10, 30);
  vi::StrutMapping mapping;
  mapping.Axis = vi::MakeStentAxis(tube.Paths, struttest::RegionPoints(tube), vi::Point3(1.0, 0.0, 0.0));
  mapping.Start = 5.0 + 5.0; // ring 10
  mapping.Length = 10.0;     // to ring 30
  mapping.Width = 200;
  mapping.Height = 100;
  for (double repeats : { 1.0, 3.0 })
  {
    for (double phase : { 0.0, 0.5 })
    {
      mapping.RepeatsAround = repeats;
      mapping.RepeatsAlong = 2.0 * repeats;
      mapping.Phase = phase;
      for (vtkIdType v = 10 * 64; v <= 30 * 64 + 63; v += 7)
      {
        const vi::WallCoordinates at = vi::LocateOnAxis(mapping.Axis, tube.Surface.Points[v]);
        const Eigen::Vector2d xy = mapping.PatternPoint(at);
        double turn = (tube.Phi[v] + phase) / (2.0 * vi::Pi);
        turn -= std::floor(turn);
        const double x = turn * repeats * 200.0;
        const double period = repeats * 200.0;
        EXPECT_NEAR(std::min(std::abs(xy.x() - x), period - std::abs(xy.x() - x)), 0.0, 1e-6);
        EXPECT_NEAR(xy.y(), (tube.Z[v] - 10.0) / 10.0 * 2.0 * repeats * 100.0, 1e-6);
        EXPECT_GE(xy.x(), 0.0);
        EXPECT_LT(xy.x(), period);
      }
    }
  }
  // Region start and end land on y = 0 and y = H times the repeats.
  mapping.RepeatsAlong = 1.0;
  EXPECT_NEAR(mapping.PatternPoint(vi::LocateOnAxis(mapping.Axis, tube.Surface.Points[10 * 64])).y(), 0.0, 1e-9);
  EXPECT_NEAR(mapping.PatternPoint(vi::LocateOnAxis(mapping.Axis, tube.Surface.Points[30 * 64])).y(), 100.0, 1e-9);
}
