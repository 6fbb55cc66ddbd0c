// A plane cut edits a handful of triangles of a mesh that may have millions:
// building vertex stars for the whole mesh, or copying it to try a cut and
// throw it away, would cost more than the cut. A patch holds only the
// triangles near the cut, with stars for their vertices, and records every
// edit so that an attempt that fails its checks is taken back exactly
// (points and triangles bit for bit) instead of being rebuilt.
#ifndef viSurfacePatch_h
#define viSurfacePatch_h

#include "VirtualInterventionFiltersModule.h"
#include "viTypes.h"

#include <vtkType.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace vi
{

// The triangles of a surface that have a vertex inside a ball. A vertex
// inside the ball has its whole star here ("complete"); one outside may not,
// and Neighbour says LeftPatch rather than guess across an edge whose stars
// are both partial. Patch triangles are numbered 0, 1, ... in the order of
// the surface's triangles, then in the order they are added.
//
// The patch edits the caller's point array in place (moved and added
// points); its triangles are its own, each with the surface triangle it is
// (part of). Every edit goes to an undo log: Undo(Checkpoint()) restores the
// points, the triangles, their sources and the star memberships. A star's
// order after an Undo may differ from before it (a replaced triangle is
// relinked at the end of its vertices' stars).
class VIRTUALINTERVENTIONFILTERS_EXPORT SurfacePatch
{
public:
  // Every triangle of `triangles` with a vertex within `radius` of `center`
  // (+infinity: the whole surface). `points` must outlive the patch.
  SurfacePatch(
    std::vector<Point3>& points, const std::vector<Triangle>& triangles, const Point3& center, double radius);

  // The point array being edited: the surface's points, some moved, then
  // the added ones.
  const std::vector<Point3>& Points() const { return this->EditedPoints; }
  const std::vector<Triangle>& Triangles() const { return this->PatchTriangles; }
  // The surface triangle each patch triangle is, or was cut from.
  const std::vector<vtkIdType>& Sources() const { return this->SourceTriangles; }

  // Every vertex of a patch triangle, in the order first met.
  const std::vector<vtkIdType>& PatchVertices() const { return this->Vertices; }

  bool Known(vtkIdType v) const { return v < static_cast<vtkIdType>(this->SlotOf.size()) && this->SlotOf[v] >= 0; }
  bool HasCompleteStar(vtkIdType v) const { return this->Known(v) && this->Complete[this->SlotOf[v]]; }
  // The patch triangles around v (empty if v is in none).
  const std::vector<int>& Star(vtkIdType v) const
  {
    static const std::vector<int> none;
    return this->Known(v) ? this->Stars[this->SlotOf[v]] : none;
  }

  // Edits, each logged. Returns the new triangle's index.
  int AddTriangle(const Triangle& triangle, vtkIdType source);
  void ReplaceTriangle(int t, const Triangle& triangle);
  // A new point, whose star is complete by construction (only the patch
  // can give it triangles). Returns its id in Points().
  vtkIdType AddVertex(const Point3& position);
  void MoveVertex(vtkIdType v, const Point3& position);

  std::size_t Checkpoint() const { return this->Log.size(); }
  // Takes back every edit made since `checkpoint`, latest first.
  void Undo(std::size_t checkpoint);

  // What lies across edge (a, b) from triangle t.
  enum class Across
  {
    Found,      // exactly one other triangle, in `neighbour`
    Opening,    // none: the edge is on the surface's boundary
    LeftPatch,  // neither end has its complete star here: unknown
    NonManifold // two or more
  };
  Across Neighbour(int t, vtkIdType a, vtkIdType b, int& neighbour) const
  {
    // Inline: the section trace asks this once per triangle it crosses.
    if (!this->HasCompleteStar(a))
    {
      if (!this->HasCompleteStar(b))
      {
        return Across::LeftPatch;
      }
      std::swap(a, b);
    }
    int found = 0;
    for (int s : this->Star(a))
    {
      const Triangle& tri = this->PatchTriangles[s];
      if (s != t && (tri[0] == b || tri[1] == b || tri[2] == b))
      {
        neighbour = s;
        ++found;
      }
    }
    return found == 0 ? Across::Opening : (found == 1 ? Across::Found : Across::NonManifold);
  }

  // Whether some patch triangle has both a and b (as far as a's star here
  // tells).
  bool HasEdge(vtkIdType a, vtkIdType b) const;

private:
  struct Edit
  {
    enum Type
    {
      AddedTriangle,
      ReplacedTriangle,
      AddedVertex,
      MovedVertex
    } Kind;
    int Index;
    Triangle Old;
  };

  // v's star, made (empty, incomplete) if v had none.
  std::vector<int>& StarOf(vtkIdType v);
  void Relink(int t, const Triangle& from, const Triangle& to);

  std::vector<Point3>& EditedPoints;
  std::vector<Triangle> PatchTriangles;
  std::vector<vtkIdType> SourceTriangles;
  std::vector<int> SlotOf;         // vertex id -> slot, -1: not in the patch
  std::vector<vtkIdType> Vertices; // slot -> vertex id
  std::vector<std::vector<int>> Stars;
  std::vector<char> Complete;
  std::vector<Edit> Log;
  std::vector<std::pair<vtkIdType, Point3>> Moves; // each moved vertex with where it was
};

// The mean edge length over a sample of about 2000 triangles: enough to
// size a patch, without a pass over a large mesh.
VIRTUALINTERVENTIONFILTERS_EXPORT double SampledMeanEdgeLength(
  const std::vector<Point3>& points, const std::vector<Triangle>& triangles);

} // namespace vi

#endif
