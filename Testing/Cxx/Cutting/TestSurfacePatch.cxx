// vi::SurfacePatch: which triangles and stars a patch holds, what Neighbour
// and HasEdge answer (across an interior edge, at an opening, outside the
// patch, at a non-manifold edge), and that Undo takes every kind of edit
// back exactly, to a checkpoint in the middle as well as to the start.
#include "SyntheticTube.h"

#include "viSurfacePatch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace
{

constexpr double Everything = std::numeric_limits<double>::infinity();

// All a patch shows, stars as sets (Undo restores membership, not order).
struct PatchState
{
  std::vector<vi::Point3> Points;
  std::vector<vi::Triangle> Triangles;
  std::vector<vtkIdType> Sources;
  std::vector<vtkIdType> Vertices;
  std::vector<std::vector<int>> Stars; // per point id
  std::vector<char> Complete;          // per point id
};

PatchState Snapshot(const vi::SurfacePatch& patch)
{
  PatchState state;
  state.Points = patch.Points();
  state.Triangles = patch.Triangles();
  state.Sources = patch.Sources();
  state.Vertices = patch.PatchVertices();
  for (std::size_t v = 0; v < patch.Points().size(); ++v)
  {
    std::vector<int> star = patch.Star(static_cast<vtkIdType>(v));
    std::sort(star.begin(), star.end());
    state.Stars.push_back(star);
    state.Complete.push_back(patch.HasCompleteStar(static_cast<vtkIdType>(v)));
  }
  return state;
}

void ExpectSameState(const PatchState& expected, const PatchState& actual)
{
  ASSERT_EQ(expected.Points.size(), actual.Points.size());
  for (std::size_t v = 0; v < expected.Points.size(); ++v)
  {
    // Bit for bit: == on every coordinate.
    EXPECT_TRUE(expected.Points[v].x() == actual.Points[v].x() && expected.Points[v].y() == actual.Points[v].y() &&
      expected.Points[v].z() == actual.Points[v].z())
      << "point " << v;
  }
  EXPECT_EQ(expected.Triangles, actual.Triangles);
  EXPECT_EQ(expected.Sources, actual.Sources);
  EXPECT_EQ(expected.Vertices, actual.Vertices);
  EXPECT_EQ(expected.Stars, actual.Stars);
  EXPECT_EQ(expected.Complete, actual.Complete);
}

} // namespace

TEST(SurfacePatch, HoldsTheTrianglesWithAVertexInTheBall)
{
  const vitest::SyntheticTube tube = vitest::MakeSyntheticTube(12, 7, 1.0, 0.5);
  std::vector<vi::Point3> points = tube.Points;
  // Around vertex (0, 3) with a radius that reaches its ring neighbours
  // (0.518 away) and the next rings (0.5 away) but nothing farther (the
  // diagonal neighbours are 0.72 away, (2, 3) is 1.0 away).
  const vtkIdType center = tube.Vertex(0, 3);
  vi::SurfacePatch patch(points, tube.Triangles, tube.Points[center], 0.6);
  EXPECT_EQ(&patch.Points(), &points);

  int inside = 0;
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(tube.Points.size()); ++v)
  {
    const bool expected = (tube.Points[v] - tube.Points[center]).norm() <= 0.6;
    inside += expected;
    EXPECT_EQ(patch.HasCompleteStar(v), expected) << "vertex " << v;
    if (expected)
    {
      // An interior vertex of this triangulation has six triangles.
      EXPECT_EQ(patch.Star(v).size(), 6u) << "vertex " << v;
    }
  }
  EXPECT_EQ(inside, 5); // the center, two around, one above, one below

  // Exactly the triangles with a vertex among those five, in input order.
  std::vector<vtkIdType> expectedSources;
  for (std::size_t t = 0; t < tube.Triangles.size(); ++t)
  {
    for (vtkIdType v : tube.Triangles[t])
    {
      if ((tube.Points[v] - tube.Points[center]).norm() <= 0.6)
      {
        expectedSources.push_back(static_cast<vtkIdType>(t));
        break;
      }
    }
  }
  EXPECT_EQ(patch.Sources(), expectedSources);
  ASSERT_EQ(patch.Triangles().size(), expectedSources.size());
  for (std::size_t t = 0; t < expectedSources.size(); ++t)
  {
    EXPECT_EQ(patch.Triangles()[t], tube.Triangles[expectedSources[t]]);
  }
  // A vertex outside every patch triangle is unknown, with an empty star.
  EXPECT_FALSE(patch.Known(tube.Vertex(6, 0)));
  EXPECT_TRUE(patch.Star(tube.Vertex(6, 0)).empty());
}

TEST(SurfacePatch, NeighbourAcrossInteriorEdgesOpeningsAndThePatchBoundary)
{
  const vitest::SyntheticTube tube = vitest::MakeSyntheticTube(10, 6, 1.0, 0.4);
  std::vector<vi::Point3> points = tube.Points;
  vi::SurfacePatch whole(points, tube.Triangles, tube.Points[0], Everything);

  // The diagonal of quad (3, 2) joins its two triangles.
  const int q = tube.Quad(3, 2);
  int neighbour = -1;
  EXPECT_EQ(whole.Neighbour(2 * q, tube.Vertex(3, 2), tube.Vertex(4, 3), neighbour), vi::SurfacePatch::Across::Found);
  EXPECT_EQ(neighbour, 2 * q + 1);
  // The vertical edge (3, 2)-(3, 3) joins the quad's upper triangle to the
  // lower triangle of the quad on its left, whichever end is asked first.
  neighbour = -1;
  EXPECT_EQ(
    whole.Neighbour(2 * q + 1, tube.Vertex(3, 3), tube.Vertex(3, 2), neighbour), vi::SurfacePatch::Across::Found);
  EXPECT_EQ(neighbour, 2 * tube.Quad(2, 2));
  // Around the seam at column 0.
  neighbour = -1;
  EXPECT_EQ(whole.Neighbour(2 * tube.Quad(0, 1) + 1, tube.Vertex(0, 1), tube.Vertex(0, 2), neighbour),
    vi::SurfacePatch::Across::Found);
  EXPECT_EQ(neighbour, 2 * tube.Quad(9, 1));
  // The bottom ring's edges are the opening.
  EXPECT_EQ(whole.Neighbour(2 * tube.Quad(5, 0), tube.Vertex(5, 0), tube.Vertex(6, 0), neighbour),
    vi::SurfacePatch::Across::Opening);

  // A small patch: edges whose ends both lie outside its ball are unknown;
  // one complete end is enough.
  std::vector<vi::Point3> smallPoints = tube.Points;
  const vtkIdType center = tube.Vertex(4, 2);
  vi::SurfacePatch small(smallPoints, tube.Triangles, tube.Points[center], 0.45);
  ASSERT_TRUE(small.HasCompleteStar(center));
  ASSERT_FALSE(small.HasCompleteStar(tube.Vertex(5, 3)));
  ASSERT_FALSE(small.HasCompleteStar(tube.Vertex(5, 2)));
  const int lower = 2 * tube.Quad(4, 2); // ((4, 2), (5, 2), (5, 3)), patch triangle by its source
  const int inPatch = static_cast<int>(
    std::find(small.Sources().begin(), small.Sources().end(), lower) - small.Sources().begin());
  ASSERT_LT(inPatch, static_cast<int>(small.Sources().size()));
  EXPECT_EQ(small.Neighbour(inPatch, tube.Vertex(5, 2), tube.Vertex(5, 3), neighbour),
    vi::SurfacePatch::Across::LeftPatch);
  neighbour = -1;
  EXPECT_EQ(small.Neighbour(inPatch, tube.Vertex(5, 3), center, neighbour), vi::SurfacePatch::Across::Found);
  ASSERT_GE(neighbour, 0);
  EXPECT_EQ(small.Sources()[neighbour], 2 * tube.Quad(4, 2) + 1);

  // HasEdge: the ring edge and the quad's diagonal, not the other diagonal.
  EXPECT_TRUE(whole.HasEdge(tube.Vertex(3, 2), tube.Vertex(4, 2)));
  EXPECT_TRUE(whole.HasEdge(tube.Vertex(4, 3), tube.Vertex(3, 2)));
  EXPECT_FALSE(whole.HasEdge(tube.Vertex(4, 2), tube.Vertex(3, 3)));
}

TEST(SurfacePatch, NeighbourReportsANonManifoldEdge)
{
  // Three triangles on edge (0, 1), one more on edge (1, 2).
  std::vector<vi::Point3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, -1, 0 }, { 0.5, 0, 1 },
    { 1.5, 1, 0 } };
  const std::vector<vi::Triangle> triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 }, { 2, 1, 5 } };
  vi::SurfacePatch patch(points, triangles, points[0], Everything);
  int neighbour = -1;
  EXPECT_EQ(patch.Neighbour(0, 0, 1, neighbour), vi::SurfacePatch::Across::NonManifold);
  EXPECT_EQ(patch.Neighbour(0, 1, 2, neighbour), vi::SurfacePatch::Across::Found);
  EXPECT_EQ(neighbour, 3);
  EXPECT_EQ(patch.Neighbour(0, 2, 0, neighbour), vi::SurfacePatch::Across::Opening);
  EXPECT_TRUE(patch.HasEdge(1, 4));
  EXPECT_FALSE(patch.HasEdge(2, 3));
}

TEST(SurfacePatch, UndoRestoresPointsTrianglesAndStarsExactly)
{
  const vitest::SyntheticTube tube = vitest::MakeSyntheticTube(8, 5, 2.0, 0.7);
  std::vector<vi::Point3> points = tube.Points;
  vi::SurfacePatch patch(points, tube.Triangles, tube.Points[tube.Vertex(2, 2)], Everything);
  ASSERT_EQ(patch.Triangles(), tube.Triangles); // so that patch and tube triangle indices agree
  const PatchState start = Snapshot(patch);
  const std::size_t checkpoint = patch.Checkpoint();

  // Split the quad's lower triangle at a new point, as the cut does.
  const int t = 2 * tube.Quad(2, 2);
  const vi::Triangle tri = patch.Triangles()[t];
  const vi::Point3 centroid = (points[tri[0]] + points[tri[1]] + points[tri[2]]) / 3.0;
  const vtkIdType added = patch.AddVertex(centroid);
  EXPECT_EQ(added, static_cast<vtkIdType>(tube.Points.size()));
  EXPECT_TRUE(patch.HasCompleteStar(added));
  patch.ReplaceTriangle(t, { tri[0], tri[1], added });
  const int second = patch.AddTriangle({ tri[1], tri[2], added }, patch.Sources()[t]);
  const int third = patch.AddTriangle({ tri[2], tri[0], added }, patch.Sources()[t]);
  EXPECT_EQ(second, static_cast<int>(start.Triangles.size()));
  EXPECT_EQ(third, second + 1);
  std::vector<int> star = patch.Star(added);
  std::sort(star.begin(), star.end());
  EXPECT_EQ(star, (std::vector<int>{ t, second, third }));
  // tri[2] left triangle t and joined the two new ones.
  EXPECT_EQ(std::count(patch.Star(tri[2]).begin(), patch.Star(tri[2]).end(), t), 0);
  EXPECT_EQ(patch.Star(tri[2]).size(), start.Stars[tri[2]].size() + 1);
  const PatchState middle = Snapshot(patch);
  const std::size_t middleCheckpoint = patch.Checkpoint();

  // Then moves (one vertex twice), a vertex added and used, a flip.
  const vtkIdType moved = tube.Vertex(3, 2);
  const vi::Point3 original = points[moved];
  patch.MoveVertex(moved, original + vi::Point3(0.1, -0.2, 0.3));
  patch.MoveVertex(moved, original * 0.5);
  EXPECT_EQ(points[moved], vi::Point3(original * 0.5)); // the caller's array is the one edited
  const vtkIdType another = patch.AddVertex(vi::Point3(9, 9, 9));
  patch.AddTriangle({ tri[0], added, another }, -1);
  const int upper = 2 * tube.Quad(2, 2) + 1;
  patch.ReplaceTriangle(upper, { tri[0], another, tri[2] });
  EXPECT_EQ(patch.Points().size(), tube.Points.size() + 2);

  patch.Undo(middleCheckpoint);
  ExpectSameState(middle, Snapshot(patch));
  patch.Undo(checkpoint);
  ExpectSameState(start, Snapshot(patch));
  EXPECT_EQ(patch.Checkpoint(), checkpoint);
  EXPECT_EQ(points.size(), tube.Points.size());
  EXPECT_EQ(points[moved], original);
}

TEST(SurfacePatch, SampledMeanEdgeLengthOfARegularTube)
{
  // Every triangle has one ring edge, one ring-to-ring edge and one
  // diagonal: with all triangles sampled the mean is their mean.
  const vitest::SyntheticTube tube = vitest::MakeSyntheticTube(6, 3, 1.0, 0.75);
  const double ring = 1.0, diagonal = std::sqrt(1.0 + 0.75 * 0.75);
  EXPECT_NEAR(vi::SampledMeanEdgeLength(tube.Points, tube.Triangles), (ring + 0.75 + diagonal) / 3.0, 1e-14);
  EXPECT_EQ(vi::SampledMeanEdgeLength(tube.Points, {}), 0.0);
}
