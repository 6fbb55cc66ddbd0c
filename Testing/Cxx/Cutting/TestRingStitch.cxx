// vi::StitchRings, the band of triangles between two rings of a tube
// (section 5.3), on synthetic rings: how many triangles, every ring edge used
// once and in the documented direction, a band that is a consistently
// oriented manifold strip, no degenerate triangle, and the angular-distance
// rule keeping each triangle within a step of each ring, for equal and
// unequal counts, even and jittered spacing, and rings turned against each
// other.
#include "viMeshIntegrity.h"
#include "viRingStitch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{

using vi::Pi;
constexpr double TwoPi = 2.0 * Pi;

// A ring of `count` vertices with ids firstId, firstId + 1, ..., its angles
// increasing from `startAngle` over one turn, each moved off even spacing by
// up to `jitter` of a step (jitter < 0.5 keeps them increasing).
vi::Ring MakeRing(vtkIdType firstId, std::size_t count, double startAngle, double jitter = 0.0, unsigned seed = 1)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  vi::Ring ring;
  const double step = TwoPi / static_cast<double>(count);
  for (std::size_t k = 0; k < count; ++k)
  {
    ring.Ids.push_back(firstId + static_cast<vtkIdType>(k));
    // The first vertex stays where asked, so that the ring starts there.
    ring.Angles.push_back(startAngle + step * (static_cast<double>(k) + (k == 0 ? 0.0 : offset(random))));
  }
  return ring;
}

// The rings placed on a tube about the z axis, `from` at z = 0 with radius
// 1, `to` at z = height with radius `toRadius`: positions by vertex id, so
// that triangles can be measured.
std::map<vtkIdType, vi::Point3> Embed(const vi::Ring& from, const vi::Ring& to, double height, double toRadius)
{
  std::map<vtkIdType, vi::Point3> positions;
  for (std::size_t k = 0; k < from.Ids.size(); ++k)
  {
    positions[from.Ids[k]] = vi::Point3(std::cos(from.Angles[k]), std::sin(from.Angles[k]), 0.0);
  }
  for (std::size_t k = 0; k < to.Ids.size(); ++k)
  {
    positions[to.Ids[k]] = vi::Point3(toRadius * std::cos(to.Angles[k]), toRadius * std::sin(to.Angles[k]), height);
  }
  return positions;
}

double LargestStep(const vi::Ring& ring)
{
  double largest = ring.Angles.front() + TwoPi - ring.Angles.back();
  for (std::size_t k = 1; k < ring.Angles.size(); ++k)
  {
    largest = std::max(largest, ring.Angles[k] - ring.Angles[k - 1]);
  }
  return largest;
}

// Every property of a band that does not depend on how the rings are turned
// against each other: the count, the ring edges (each once, in the header's
// direction), the rungs between the rings (each twice, once each way: a
// consistently oriented strip with the rings as its only boundary), no
// triangle on one ring alone or with a repeated vertex, and no triangle of
// zero area or facing the other way than the rest once the band is put on
// a tube.
void ExpectAWellFormedBand(const vi::Ring& from, const vi::Ring& to, const std::vector<vi::Triangle>& band)
{
  const std::size_t n = from.Ids.size(), m = to.Ids.size();
  ASSERT_EQ(band.size(), n + m) << "one triangle per ring edge";

  std::set<vtkIdType> onFrom(from.Ids.begin(), from.Ids.end()), onTo(to.Ids.begin(), to.Ids.end());
  std::map<std::pair<vtkIdType, vtkIdType>, int> directedEdges;
  for (const vi::Triangle& tri : band)
  {
    EXPECT_TRUE(tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0]) << "a repeated vertex";
    int fromCount = 0, toCount = 0;
    for (int j = 0; j < 3; ++j)
    {
      fromCount += onFrom.count(tri[j]) ? 1 : 0;
      toCount += onTo.count(tri[j]) ? 1 : 0;
      ++directedEdges[{ tri[j], tri[(j + 1) % 3] }];
    }
    EXPECT_EQ(fromCount + toCount, 3) << "a vertex on neither ring";
    EXPECT_TRUE(fromCount >= 1 && toCount >= 1) << "a triangle on one ring alone spans no part of the band";
  }
  auto uses = [&](vtkIdType a, vtkIdType b) {
    const auto found = directedEdges.find({ a, b });
    return found == directedEdges.end() ? 0 : found->second;
  };
  std::set<std::pair<vtkIdType, vtkIdType>> ringEdges;
  for (std::size_t k = 0; k < n; ++k)
  {
    const vtkIdType a = from.Ids[k], b = from.Ids[(k + 1) % n];
    EXPECT_EQ(uses(b, a), 1) << "edge from[" << k + 1 << "] -> from[" << k << "]";
    EXPECT_EQ(uses(a, b), 0) << "edge from[" << k << "] -> from[" << k + 1 << "] runs with the ring";
    ringEdges.insert({ std::min(a, b), std::max(a, b) });
  }
  for (std::size_t k = 0; k < m; ++k)
  {
    const vtkIdType a = to.Ids[k], b = to.Ids[(k + 1) % m];
    EXPECT_EQ(uses(a, b), 1) << "edge to[" << k << "] -> to[" << k + 1 << "]";
    EXPECT_EQ(uses(b, a), 0) << "edge to[" << k + 1 << "] -> to[" << k << "] runs against the ring";
    ringEdges.insert({ std::min(a, b), std::max(a, b) });
  }
  for (const auto& [edge, count] : directedEdges)
  {
    if (ringEdges.count({ std::min(edge.first, edge.second), std::max(edge.first, edge.second) }))
    {
      continue;
    }
    EXPECT_EQ(count, 1) << "rung " << edge.first << " -> " << edge.second << " used " << count << " times";
    EXPECT_EQ(uses(edge.second, edge.first), 1) << "rung " << edge.first << " - " << edge.second
                                                << " is not shared by two triangles facing the same way";
  }

  // On a tube, the band of a `from` ring that turns counter-clockwise about
  // +z below a `to` ring faces the axis (the surface it continues, below
  // `from`, runs from[k] -> from[k + 1] and so faces it too).
  const std::map<vtkIdType, vi::Point3> at = Embed(from, to, 0.5, 1.2);
  for (const vi::Triangle& tri : band)
  {
    const vi::Point3 &a = at.at(tri[0]), &b = at.at(tri[1]), &c = at.at(tri[2]);
    const vi::Point3 normal = vi::TriangleNormal(a, b, c);
    const vi::Point3 centre = (a + b + c) / 3.0;
    const vi::Point3 outward(centre.x(), centre.y(), 0.0);
    EXPECT_GT(normal.norm(), 1e-6) << "a degenerate triangle";
    EXPECT_LT(normal.dot(outward), 0.0) << "a triangle facing away from the rest of the band";
  }
}

// The angle a triangle covers about the axis, its vertices' angles taken
// within half a turn of its first vertex's.
double AngularSpan(const vi::Ring& from, const vi::Ring& to, const vi::Triangle& tri)
{
  std::map<vtkIdType, double> angle;
  for (std::size_t k = 0; k < from.Ids.size(); ++k)
  {
    angle[from.Ids[k]] = from.Angles[k];
  }
  for (std::size_t k = 0; k < to.Ids.size(); ++k)
  {
    angle[to.Ids[k]] = to.Angles[k];
  }
  const double reference = angle.at(tri[0]);
  double lowest = reference, highest = reference;
  for (int j = 1; j < 3; ++j)
  {
    double a = angle.at(tri[j]);
    a -= TwoPi * std::round((a - reference) / TwoPi);
    lowest = std::min(lowest, a);
    highest = std::max(highest, a);
  }
  return highest - lowest;
}

// The angular-distance rule: advancing on the ring whose next vertex comes
// first keeps the two rings' current vertices within a step of each other,
// so no triangle covers more than a step of each ring.
void ExpectTrianglesSpanAtMostAStepOfEachRing(const vi::Ring& from, const vi::Ring& to,
  const std::vector<vi::Triangle>& band)
{
  const double bound = LargestStep(from) + LargestStep(to);
  double widest = 0.0;
  for (const vi::Triangle& tri : band)
  {
    widest = std::max(widest, AngularSpan(from, to, tri));
  }
  EXPECT_LE(widest, bound + 1e-12) << "a triangle spans " << widest << " rad, more than a step of each ring ("
                                   << bound << ")";
}

} // namespace

TEST(RingStitch, EqualCountsGiveTwiceAsManyTrianglesAsVertices)
{
  for (std::size_t n : { 3u, 4u, 16u, 61u })
  {
    SCOPED_TRACE("n = " + std::to_string(n));
    const vi::Ring from = MakeRing(0, n, 0.0);
    // Turned by half a step, as the bridge turns every other ring.
    const vi::Ring to = MakeRing(1000, n, Pi / static_cast<double>(n));
    const std::vector<vi::Triangle> band = vi::StitchRings(from, to);
    EXPECT_EQ(band.size(), 2 * n);
    ExpectAWellFormedBand(from, to, band);
    ExpectTrianglesSpanAtMostAStepOfEachRing(from, to, band);
  }
}

TEST(RingStitch, UnequalCountsGiveOneTrianglePerRingEdge)
{
  const std::vector<std::pair<std::size_t, std::size_t>> counts = { { 12, 17 }, { 17, 12 }, { 20, 40 }, { 3, 50 },
    { 50, 3 }, { 31, 32 } };
  for (const auto& [n, m] : counts)
  {
    SCOPED_TRACE("n = " + std::to_string(n) + ", m = " + std::to_string(m));
    const vi::Ring from = MakeRing(0, n, 0.0);
    const vi::Ring to = MakeRing(500, m, 0.0);
    const std::vector<vi::Triangle> band = vi::StitchRings(from, to);
    EXPECT_EQ(band.size(), n + m);
    ExpectAWellFormedBand(from, to, band);
    ExpectTrianglesSpanAtMostAStepOfEachRing(from, to, band);
  }
}

TEST(RingStitch, UnevenlySpacedRingsKeepTheRule)
{
  // Spacing off by up to 40 % of a step, as contour vertices of a real
  // segmentation are before the bridge evens them out.
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 random(seed);
    std::uniform_int_distribution<std::size_t> count(5, 60);
    const vi::Ring from = MakeRing(0, count(random), 0.0, 0.4, seed);
    const vi::Ring to = MakeRing(100, count(random), 0.0, 0.4, seed + 1000);
    const std::vector<vi::Triangle> band = vi::StitchRings(from, to);
    ExpectAWellFormedBand(from, to, band);
    ExpectTrianglesSpanAtMostAStepOfEachRing(from, to, band);
  }
}

TEST(RingStitch, RingsTurnedAgainstEachOtherWithinAStep)
{
  // The header lets a ring start below zero; the second ring's first vertex
  // anywhere within a step of the first ring's, on either side.
  const std::size_t n = 24, m = 30;
  const double step = TwoPi / static_cast<double>(m);
  for (double offset : { -0.99, -0.5, -0.25, 0.0, 0.25, 0.5, 0.99 })
  {
    for (double fromStart : { 0.0, -0.4, 1.3 })
    {
      SCOPED_TRACE("from starts at " + std::to_string(fromStart) + ", to " + std::to_string(offset) + " of a step on");
      const vi::Ring from = MakeRing(0, n, fromStart);
      const vi::Ring to = MakeRing(100, m, fromStart + offset * step);
      const std::vector<vi::Triangle> band = vi::StitchRings(from, to);
      ExpectAWellFormedBand(from, to, band);
      ExpectTrianglesSpanAtMostAStepOfEachRing(from, to, band);
    }
  }
}

TEST(RingStitch, ArbitraryVertexIdsAreOnlyCarriedThrough)
{
  // Ids need not be consecutive or ordered: the stitch reads only the order
  // of the ring, so the same band comes out under any renaming.
  const vi::Ring from = MakeRing(0, 9, 0.0);
  const vi::Ring to = MakeRing(9, 13, 0.1);
  vi::Ring renamedFrom = from, renamedTo = to;
  auto rename = [](vtkIdType id) { return 7 * (40 - id) + 3; };
  for (vtkIdType& id : renamedFrom.Ids)
  {
    id = rename(id);
  }
  for (vtkIdType& id : renamedTo.Ids)
  {
    id = rename(id);
  }
  const std::vector<vi::Triangle> band = vi::StitchRings(from, to);
  const std::vector<vi::Triangle> renamed = vi::StitchRings(renamedFrom, renamedTo);
  ASSERT_EQ(band.size(), renamed.size());
  for (std::size_t t = 0; t < band.size(); ++t)
  {
    for (int j = 0; j < 3; ++j)
    {
      EXPECT_EQ(rename(band[t][j]), renamed[t][j]);
    }
  }
  ExpectAWellFormedBand(renamedFrom, renamedTo, renamed);
}

TEST(RingStitch, StackedBandsMakeAConsistentTube)
{
  // The header's orientation is what lets bands be stacked: the next band
  // runs each shared ring against the way the last one did. Five rings of
  // different counts and turns, on a tube that narrows, must give one
  // consistently oriented manifold whose only boundary is the two end rings.
  const std::vector<std::size_t> counts = { 12, 17, 9, 30, 30, 5 };
  std::vector<vi::Ring> rings;
  vi::TriangleSurface tube;
  vtkIdType next = 0;
  for (std::size_t i = 0; i < counts.size(); ++i)
  {
    const double step = TwoPi / static_cast<double>(counts[i]);
    rings.push_back(MakeRing(next, counts[i], (i % 2 == 1 ? 0.5 : 0.0) * step - 0.2, 0.3, 7u + static_cast<unsigned>(i)));
    next += static_cast<vtkIdType>(counts[i]);
    const double radius = 1.0 - 0.1 * static_cast<double>(i);
    for (double angle : rings.back().Angles)
    {
      tube.Points.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 0.6 * static_cast<double>(i));
    }
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i)
  {
    const std::vector<vi::Triangle> band = vi::StitchRings(rings[i], rings[i + 1]);
    tube.Triangles.insert(tube.Triangles.end(), band.begin(), band.end());
  }
  const vi::IntegrityReport report = vi::CheckSurfaceIntegrity(tube);
  EXPECT_EQ(report.NumberOfNonManifoldEdges, 0);
  EXPECT_TRUE(report.IsConsistentlyOriented()) << report.NumberOfInconsistentEdges << " inconsistent edges";
  EXPECT_EQ(report.NumberOfBoundaryLoops, 2);
  EXPECT_EQ(report.NumberOfConnectedComponents, 1);
  EXPECT_EQ(report.NumberOfDegenerateTriangles, 0);
  EXPECT_EQ(report.NumberOfSelfIntersections, 0);
}
