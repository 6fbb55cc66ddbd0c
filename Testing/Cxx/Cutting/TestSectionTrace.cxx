// The section walk on a regular tube, where every answer is known: a plane
// square to the axis through a ring vertex gives a closed section of
// exactly the edges between that ring and the next one behind it (the ring
// itself lies on the plane and counts as in front, whichever way the normal
// points), with the rounded and with the exact side test; a tangent plane,
// a plane along the axis (into the open ends) and a patch too small each
// give their status; the exact plane's test is exact where rounding is not.
#include "SyntheticTube.h"

#include "viExactPlane.h"
#include "viSectionArea.h"
#include "viSectionTrace.h"
#include "viSurfacePatch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace
{

using vi::Pi;
constexpr double Everything = std::numeric_limits<double>::infinity();

constexpr int Columns = 16;
constexpr int Rings = 9;
constexpr int PlaneRing = 4; // at z = 2.0, exactly

vitest::SyntheticTube Tube()
{
  return vitest::MakeSyntheticTube(Columns, Rings, 1.0, 0.5);
}

std::pair<vtkIdType, vtkIdType> Unordered(vtkIdType a, vtkIdType b)
{
  return { std::min(a, b), std::max(a, b) };
}

// The 2 * Columns edges between ring j and ring j + 1: the verticals and the
// diagonals of the quads.
std::set<std::pair<vtkIdType, vtkIdType>> EdgesBetweenRings(const vitest::SyntheticTube& tube, int j)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (int i = 0; i < tube.Columns; ++i)
  {
    edges.insert(Unordered(tube.Vertex(i, j), tube.Vertex(i, j + 1)));
    edges.insert(Unordered(tube.Vertex(i, j), tube.Vertex(i + 1, j + 1)));
  }
  return edges;
}

bool HasVertex(const vi::Triangle& tri, vtkIdType v)
{
  return tri[0] == v || tri[1] == v || tri[2] == v;
}

// Everything a closed square section must be, for the normal +z (sign 1) or
// -z (sign -1).
void ExpectSquareSection(const vitest::SyntheticTube& tube, const vi::SurfacePatch& patch, vtkIdType planePoint,
  double sign, const vi::Section& section)
{
  const int behindRing = sign > 0 ? PlaneRing - 1 : PlaneRing + 1;
  ASSERT_EQ(section.Edges.size(), static_cast<std::size_t>(2 * Columns));
  ASSERT_EQ(section.Triangles.size(), section.Edges.size());
  EXPECT_EQ(section.Edges.front().Front, planePoint); // the walk starts at p_Pi
  std::set<std::pair<vtkIdType, vtkIdType>> met;
  const std::size_t count = section.Edges.size();
  for (std::size_t k = 0; k < count; ++k)
  {
    const vi::CutEdge& edge = section.Edges[k];
    // Straddles: behind strictly, in front on the plane.
    EXPECT_EQ(tube.Ring(edge.Behind), behindRing) << "edge " << k;
    EXPECT_EQ(tube.Ring(edge.Front), PlaneRing) << "edge " << k;
    EXPECT_LT(sign * (tube.Points[edge.Behind].z() - 2.0), 0.0);
    EXPECT_EQ(tube.Points[edge.Front].z(), 2.0);
    met.insert(Unordered(edge.Behind, edge.Front));
    // The triangle between this cut edge and the next holds both.
    const vi::Triangle& tri = patch.Triangles()[section.Triangles[k]];
    const vi::CutEdge& next = section.Edges[(k + 1) % count];
    EXPECT_TRUE(HasVertex(tri, edge.Behind) && HasVertex(tri, edge.Front) && HasVertex(tri, next.Behind) &&
      HasVertex(tri, next.Front))
      << "triangle " << k;
    // The plane meets each cut edge at its front end.
    const double t = vi::CutParameter(patch.Points(), edge, tube.Points[planePoint], vi::Point3(0, 0, sign));
    EXPECT_EQ(t, 1.0);
  }
  EXPECT_EQ(met, EdgesBetweenRings(tube, std::min(behindRing, PlaneRing)));
}

} // namespace

TEST(SectionTrace, SquarePlaneGivesAClosedSectionOfTheEdgesBelowTheRing)
{
  const vitest::SyntheticTube tube = Tube();
  std::vector<vi::Point3> points = tube.Points;
  vi::SurfacePatch patch(points, tube.Triangles, tube.Points[0], Everything);
  const vtkIdType planePoint = tube.Vertex(0, PlaneRing);
  for (double sign : { 1.0, -1.0 })
  {
    SCOPED_TRACE(sign > 0 ? "normal +z" : "normal -z");
    const vi::Point3 normal(0, 0, sign);
    vi::Section rounded;
    ASSERT_EQ(vi::TracePlaneSection(patch, planePoint, normal, rounded), vi::TraceStatus::Closed);
    ExpectSquareSection(tube, patch, planePoint, sign, rounded);

    const vi::ExactPlane plane(tube.Points[planePoint], normal, 1.0);
    vi::Section exact;
    ASSERT_EQ(vi::TraceSection(
                patch, planePoint, [&](vtkIdType v) { return plane.InFront(points[v]); }, exact),
      vi::TraceStatus::Closed);
    ExpectSquareSection(tube, patch, planePoint, sign, exact);
    EXPECT_EQ(exact.Edges, rounded.Edges);
    EXPECT_EQ(exact.Triangles, rounded.Triangles);
  }
}

TEST(SectionTrace, SquareSectionAreaIsTheRingPolygons)
{
  // Every cut point is a vertex of the ring on the plane: the section is the
  // regular 16-gon inscribed in the unit circle.
  const vitest::SyntheticTube tube = Tube();
  vi::TriangleSurface surface;
  surface.Points = tube.Points;
  surface.Triangles = tube.Triangles;
  const double polygon = 0.5 * Columns * std::sin(2.0 * Pi / Columns);
  const vtkIdType planePoint = tube.Vertex(5, PlaneRing);
  EXPECT_NEAR(vi::SectionArea(surface, planePoint, vi::Point3(0, 0, 1)), polygon, 1e-13);
  EXPECT_NEAR(vi::SectionArea(surface, planePoint, vi::Point3(0, 0, -3)), polygon, 1e-13);
  // Along the axis the section is open: no area.
  EXPECT_EQ(vi::SectionArea(surface, planePoint, vi::Point3(-std::sin(10 * Pi / 16), std::cos(10 * Pi / 16), 0)),
    std::numeric_limits<double>::infinity());
}

TEST(SectionTrace, TangentPlaneOnlyTouchesThePlanePoint)
{
  // The plane x = 1 touches the tube along column 0; its normal points into
  // the tube, so that every vertex is in front or on it.
  const vitest::SyntheticTube tube = Tube();
  std::vector<vi::Point3> points = tube.Points;
  vi::SurfacePatch patch(points, tube.Triangles, tube.Points[0], Everything);
  const vtkIdType planePoint = tube.Vertex(0, PlaneRing);
  const vi::Point3 inwards(-1, 0, 0);
  vi::Section section;
  EXPECT_EQ(vi::TracePlaneSection(patch, planePoint, inwards, section), vi::TraceStatus::Tangent);
  EXPECT_TRUE(section.Edges.empty());
  const vi::ExactPlane plane(tube.Points[planePoint], inwards, 1.0);
  EXPECT_EQ(vi::TraceSection(
              patch, planePoint, [&](vtkIdType v) { return plane.InFront(points[v]); }, section),
    vi::TraceStatus::Tangent);
  // Outwards, the plane cuts: the section leaves the tube through its ends.
  EXPECT_EQ(vi::TracePlaneSection(patch, planePoint, -inwards, section), vi::TraceStatus::Opening);
}

TEST(SectionTrace, PlaneAlongTheAxisRunsIntoAnOpening)
{
  const vitest::SyntheticTube tube = Tube();
  std::vector<vi::Point3> points = tube.Points;
  vi::SurfacePatch patch(points, tube.Triangles, tube.Points[0], Everything);
  const vtkIdType planePoint = tube.Vertex(0, PlaneRing);
  vi::Section section;
  EXPECT_EQ(vi::TracePlaneSection(patch, planePoint, vi::Point3(0, 1, 0), section), vi::TraceStatus::Opening);
  // It walked down the seam between columns 15 (behind) and 0 (in front,
  // y = 0 exactly): from the lower triangle of quad (15, 3) at p_Pi through
  // both triangles of the three quads below, one cut edge entering each, to
  // the bottom ring's edge.
  EXPECT_EQ(section.Edges.size(), static_cast<std::size_t>(2 * PlaneRing - 1));
  for (const vi::CutEdge& edge : section.Edges)
  {
    EXPECT_EQ(tube.Column(edge.Front), 0);
    EXPECT_EQ(tube.Column(edge.Behind), Columns - 1);
  }
}

TEST(SectionTrace, TooSmallAPatchIsLeft)
{
  // Only p_Pi has its whole star in a ball of 0.3 (its neighbours are 0.39
  // and 0.5 away): the walk leaves the patch after its star.
  const vitest::SyntheticTube tube = Tube();
  std::vector<vi::Point3> points = tube.Points;
  const vtkIdType planePoint = tube.Vertex(0, PlaneRing);
  vi::SurfacePatch patch(points, tube.Triangles, tube.Points[planePoint], 0.3);
  vi::Section section;
  EXPECT_EQ(vi::TracePlaneSection(patch, planePoint, vi::Point3(0, 0, 1), section), vi::TraceStatus::LeftPatch);
  EXPECT_FALSE(section.Edges.empty());
  EXPECT_LE(section.Edges.size(), patch.Star(planePoint).size());
}

TEST(SectionTrace, ExactPlaneCountsAPointOnItAsInFront)
{
  const vi::ExactPlane plane(vi::Point3(0, 0, 2), vi::Point3(0, 0, 7), 1.0);
  EXPECT_EQ(plane.Normal(), vi::Point3(0, 0, 1));
  EXPECT_TRUE(plane.InFront(vi::Point3(5, -3, 2)));
  EXPECT_TRUE(plane.InFront(vi::Point3(-1e10, 1e-10, 2)));
  EXPECT_FALSE(plane.InFront(vi::Point3(5, -3, std::nextafter(2.0, 0.0))));
  EXPECT_TRUE(plane.InFront(vi::Point3(5, -3, std::nextafter(2.0, 3.0))));
  const vi::ExactPlane flipped(vi::Point3(0, 0, 2), vi::Point3(0, 0, -1), 1.0);
  EXPECT_TRUE(flipped.InFront(vi::Point3(5, -3, 2)));
  EXPECT_FALSE(flipped.InFront(vi::Point3(5, -3, std::nextafter(2.0, 3.0))));
}

TEST(SectionTrace, ExactPlaneIsRightWhereTheRoundedTestIsNot)
{
  // The plane x + y = 0 (its spanning points are exact for this normal). A
  // point one ulp behind it whose rounded dot product comes out 0 would
  // count as in front by rounding; the exact test says behind.
  const vi::Point3 normal = vi::Point3(1, 1, 0).normalized();
  const vi::ExactPlane plane(vi::Point3::Zero(), normal, 1.0);
  ASSERT_TRUE(plane.InFront(vi::Point3(3, -3, 1)));
  int found = 0;
  for (int k = 0; k < 1000 && found < 5; ++k)
  {
    const double b = 1.0 + k / 1024.0;
    const vi::Point3 p(std::nextafter(b, 0.0), -b, 0.25);
    if (normal.dot(p) >= 0.0)
    {
      ++found;
      EXPECT_FALSE(plane.InFront(p)) << "b = " << b;
    }
  }
  EXPECT_GT(found, 0) << "no point where rounding errs: the test proves nothing";
}
