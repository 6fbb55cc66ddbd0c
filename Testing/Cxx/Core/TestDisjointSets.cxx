// vi::DisjointSets: each set is represented by its smallest member whatever
// the order of the joins (the split's sides and the integrity check's
// components rely on it), and the sets are the connected components, checked
// against a breadth-first search on random graphs.
#include "viDisjointSets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <queue>
#include <random>
#include <utility>
#include <vector>

namespace
{

using Edge = std::pair<vtkIdType, vtkIdType>;

std::vector<vtkIdType> Roots(std::size_t size, const std::vector<Edge>& edges)
{
  vi::DisjointSets sets(size);
  for (const Edge& edge : edges)
  {
    sets.Join(edge.first, edge.second);
  }
  std::vector<vtkIdType> roots(size);
  for (std::size_t v = 0; v < size; ++v)
  {
    roots[v] = sets.Find(static_cast<vtkIdType>(v));
  }
  return roots;
}

// Per vertex, the smallest vertex of its component, by breadth-first search.
std::vector<vtkIdType> SmallestOfComponent(std::size_t size, const std::vector<Edge>& edges)
{
  std::vector<std::vector<vtkIdType>> neighbours(size);
  for (const Edge& edge : edges)
  {
    neighbours[edge.first].push_back(edge.second);
    neighbours[edge.second].push_back(edge.first);
  }
  std::vector<vtkIdType> smallest(size, -1);
  for (std::size_t start = 0; start < size; ++start)
  {
    if (smallest[start] >= 0)
    {
      continue;
    }
    // Visited in increasing order of start, so start is its component's least.
    std::queue<vtkIdType> open;
    open.push(static_cast<vtkIdType>(start));
    smallest[start] = static_cast<vtkIdType>(start);
    while (!open.empty())
    {
      const vtkIdType v = open.front();
      open.pop();
      for (vtkIdType w : neighbours[v])
      {
        if (smallest[w] < 0)
        {
          smallest[w] = static_cast<vtkIdType>(start);
          open.push(w);
        }
      }
    }
  }
  return smallest;
}

std::size_t CountRoots(const std::vector<vtkIdType>& roots)
{
  std::size_t count = 0;
  for (std::size_t v = 0; v < roots.size(); ++v)
  {
    count += roots[v] == static_cast<vtkIdType>(v);
  }
  return count;
}

} // namespace

TEST(DisjointSets, RootsAreTheSmallestMembers)
{
  vi::DisjointSets sets(10);
  EXPECT_EQ(sets.Size(), 10u);
  for (vtkIdType v = 0; v < 10; ++v)
  {
    EXPECT_EQ(sets.Find(v), v); // alone at first
  }
  sets.Join(7, 3);
  sets.Join(9, 7);
  sets.Join(8, 5);
  sets.Join(5, 2);
  EXPECT_EQ(sets.Find(9), 3);
  EXPECT_EQ(sets.Find(7), 3);
  EXPECT_EQ(sets.Find(3), 3);
  EXPECT_EQ(sets.Find(8), 2);
  EXPECT_EQ(sets.Find(5), 2);
  EXPECT_EQ(sets.Find(4), 4);
  // Joining the two sets: the smaller root wins, from either side.
  sets.Join(9, 8);
  for (vtkIdType v : { 2, 3, 5, 7, 8, 9 })
  {
    EXPECT_EQ(sets.Find(v), 2) << "member " << v;
  }
  sets.Join(3, 9); // already one set: nothing changes
  EXPECT_EQ(sets.Find(3), 2);
  sets.Join(0, 9);
  EXPECT_EQ(sets.Find(8), 0);
  EXPECT_EQ(sets.Find(1), 1);
}

TEST(DisjointSets, RootsDoNotDependOnTheOrderOfTheJoins)
{
  std::mt19937 random(11);
  const std::size_t size = 300;
  std::uniform_int_distribution<vtkIdType> vertex(0, static_cast<vtkIdType>(size) - 1);
  std::vector<Edge> edges;
  for (int k = 0; k < 220; ++k)
  {
    edges.emplace_back(vertex(random), vertex(random));
  }
  const std::vector<vtkIdType> expected = Roots(size, edges);
  for (int trial = 0; trial < 20; ++trial)
  {
    std::vector<Edge> shuffled = edges;
    std::shuffle(shuffled.begin(), shuffled.end(), random);
    if (trial % 2)
    {
      for (Edge& edge : shuffled)
      {
        std::swap(edge.first, edge.second);
      }
    }
    EXPECT_EQ(Roots(size, shuffled), expected) << "trial " << trial;
  }
}

TEST(DisjointSets, SetsAreTheConnectedComponents)
{
  std::mt19937 random(5);
  for (std::size_t size : { 1u, 2u, 50u, 1000u })
  {
    std::uniform_int_distribution<vtkIdType> vertex(0, static_cast<vtkIdType>(size) - 1);
    for (std::size_t edgeCount : { std::size_t(0), size / 4, size / 2, size })
    {
      std::vector<Edge> edges;
      for (std::size_t k = 0; k < edgeCount; ++k)
      {
        edges.emplace_back(vertex(random), vertex(random));
      }
      const std::vector<vtkIdType> roots = Roots(size, edges);
      const std::vector<vtkIdType> smallest = SmallestOfComponent(size, edges);
      EXPECT_EQ(roots, smallest) << size << " vertices, " << edgeCount << " edges";
      EXPECT_EQ(CountRoots(roots), CountRoots(smallest));
    }
  }
  // A known count: a path 0-1-2, a pair 5-6, and the rest alone.
  const std::vector<vtkIdType> roots = Roots(8, { { 2, 1 }, { 0, 1 }, { 6, 5 } });
  EXPECT_EQ(CountRoots(roots), 5u); // {0,1,2}, {3}, {4}, {5,6}, {7}
  EXPECT_EQ(roots, (std::vector<vtkIdType>{ 0, 0, 0, 3, 4, 5, 5, 7 }));
}
