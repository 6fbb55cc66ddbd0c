// The plane section through one surface point, found by walking from
// triangle to triangle instead of testing the whole mesh: a vessel surface
// meets a plane in several loops (other vessels, the far side of an arch),
// and only the loop through p_Pi is the cut. The walk decides sides by a
// predicate the caller gives, so that one walk serves both the optimizer
// (rounded, thousands of trial planes) and the cut (exact, once: see
// viExactPlane).
#ifndef viSectionTrace_h
#define viSectionTrace_h

#include "VirtualInterventionFiltersModule.h"
#include "viSurfacePatch.h"
#include "viTypes.h"

#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vi
{

// An edge the plane crosses, by its two ends.
struct CutEdge
{
  vtkIdType Behind = -1;
  vtkIdType Front = -1;
  bool operator==(const CutEdge& other) const { return this->Behind == other.Behind && this->Front == other.Front; }
};

// The cyclic sequence of cut edges met when walking around the plane's
// intersection from p_Pi, and the triangle between consecutive ones.
// p_Pi is a vertex in front of the plane (see TraceSection); its cut edges
// have their intersection at p_Pi.
struct Section
{
  std::vector<CutEdge> Edges;
  std::vector<int> Triangles; // patch triangle Triangles[i] holds Edges[i] and Edges[i + 1]
};

enum class TraceStatus
{
  Closed,
  Tangent,  // the plane only touches the surface at p_Pi
  Opening,  // the section runs into the surface's boundary
  LeftPatch,
  NonManifold
};

// Walks the section of the plane through the patch vertex `planePoint`.
// `inFront(v)` says on which side vertex v lies; it must count a vertex on
// the plane as in front (a symbolic perturbation), so that every triangle
// the plane meets has exactly two cut edges and the walk is well defined.
// `planePoint` is on the plane, so in front. A template, not a
// std::function: the optimizer traces thousands of trial planes and the
// predicate is one dot product.
template <class SideOf>
TraceStatus TraceSection(const SurfacePatch& patch, vtkIdType planePoint, const SideOf& inFront, Section& section)
{
  section.Edges.clear();
  section.Triangles.clear();
  const std::vector<Triangle>& triangles = patch.Triangles();
  int start = -1;
  CutEdge entry;
  for (int t : patch.Star(planePoint))
  {
    for (vtkIdType v : triangles[t])
    {
      if (v != planePoint && !inFront(v))
      {
        start = t;
        entry = { v, planePoint };
        break;
      }
    }
    if (start >= 0)
    {
      break;
    }
  }
  if (start < 0)
  {
    return TraceStatus::Tangent;
  }
  const CutEdge first = entry;
  int t = start;
  const std::size_t limit = triangles.size() + 1;
  while (section.Edges.size() <= limit)
  {
    const Triangle& tri = triangles[t];
    const bool side[3] = { inFront(tri[0]), inFront(tri[1]), inFront(tri[2]) };
    CutEdge exit;
    for (int i = 0; i < 3; ++i)
    {
      const int j = (i + 1) % 3;
      if (side[i] == side[j])
      {
        continue;
      }
      const CutEdge edge = side[i] ? CutEdge{ tri[j], tri[i] } : CutEdge{ tri[i], tri[j] };
      if (!(edge == entry))
      {
        exit = edge;
      }
    }
    section.Edges.push_back(entry);
    section.Triangles.push_back(t);
    if (exit == first)
    {
      return TraceStatus::Closed;
    }
    int next = -1;
    switch (patch.Neighbour(t, exit.Behind, exit.Front, next))
    {
      case SurfacePatch::Across::Found:
        break;
      case SurfacePatch::Across::Opening:
        return TraceStatus::Opening;
      case SurfacePatch::Across::LeftPatch:
        return TraceStatus::LeftPatch;
      case SurfacePatch::Across::NonManifold:
        return TraceStatus::NonManifold;
    }
    t = next;
    entry = exit;
  }
  return TraceStatus::NonManifold; // a walk longer than the patch: the mesh is not a manifold here
}

// The section of the plane through `planePoint` with normal `normal`, sides
// by the rounded dot product (>= 0: in front): what the optimizer needs, and
// enough wherever an ulp of error only moves a trial area.
VIRTUALINTERVENTIONFILTERS_EXPORT TraceStatus TracePlaneSection(
  const SurfacePatch& patch, vtkIdType planePoint, const Point3& normal, Section& section);

// Where the plane (through planePoint, normal n) meets a cut edge, as the
// parameter from its Behind end, clamped because the exact side test and
// this rounded one may disagree by an ulp. Inline: the area function calls
// it for every cut edge of every trial plane.
inline double CutParameter(
  const std::vector<Point3>& points, const CutEdge& edge, const Point3& planePoint, const Point3& n)
{
  const double behind = n.dot(points[edge.Behind] - planePoint);
  const double front = n.dot(points[edge.Front] - planePoint);
  const double denominator = behind - front;
  if (!(std::abs(denominator) > 0.0))
  {
    return 0.0;
  }
  return std::clamp(behind / denominator, 0.0, 1.0);
}

inline Point3 CutPoint(const std::vector<Point3>& points, const CutEdge& edge, double t)
{
  return points[edge.Behind] + t * (points[edge.Front] - points[edge.Behind]);
}

} // namespace vi

#endif
