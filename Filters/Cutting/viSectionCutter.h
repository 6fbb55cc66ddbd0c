// Turning a traced section into a path of mesh edges (paper section 5.1)
// without adding points where the paper does not: each cut edge gets a
// decision (move its nearer end onto the plane, or its other end, or split
// it), the edit is made on the patch, and checks that no triangle folds,
// that the path is simple and that it separates the two sides either pass or
// blame the moves that broke them. Blamed moves are reconsidered and the
// edit is undone and made again, so a cut either comes out clean or not at
// all; splits stay the exception, for slivers.
#ifndef viSectionCutter_h
#define viSectionCutter_h

#include "VirtualInterventionFiltersModule.h"
#include "viExactPlane.h"
#include "viSectionTrace.h"
#include "viSurfacePatch.h"
#include "viTriangleSurface.h"

#include <vtkType.h>

#include <cstddef>
#include <vector>

namespace vi
{

// How a cut was made, for the result and the benchmarks.
struct CutCounters
{
  std::size_t Moved = 0, Split = 0, Flipped = 0;
  std::size_t SplitForFolds = 0; // of Split: where a move would fold or flatten a triangle
};

// Cuts the patch along one section of `plane` through the patch vertex
// `planePoint`, which stays where it is. `frontOfOriginal[v]` is the side of
// each patch vertex before the cut (by the plane's exact test); points the
// cut inserts are appended to `inserted` with their weights.
class VIRTUALINTERVENTIONFILTERS_EXPORT SectionCutter
{
public:
  SectionCutter(SurfacePatch& patch, const ExactPlane& plane, vtkIdType planePoint,
    const std::vector<char>& frontOfOriginal, std::vector<InsertedPoint>& inserted);

  // The contour as vertex ids in the order of the section, closed (the last
  // joins the first); empty, with the patch and `inserted` as they were,
  // when no valid cut was found. `counters` describe the cut returned.
  std::vector<vtkIdType> Cut(const Section& section, CutCounters& counters);

  // Whether the last Cut failed for want of triangles outside the patch.
  bool NeedsLargerPatch() const { return this->LargerPatchNeeded; }

private:
  enum class Decision : unsigned char
  {
    MoveBehind,
    MoveFront,
    Split
  };
  // Why an edge ended up split instead of having a vertex moved.
  enum class SplitCause : unsigned char
  {
    None,
    Fold,    // a move would turn a neighbouring triangle over, or flatten it
    Revisit, // both ends of the edge were already on the path elsewhere
    Other    // a flat triangle no flip repairs, or a contour edge with one side
  };
  struct Attempt; // the state of one Apply, defined where it is used

  // Deciding.
  void ChooseNearerEnds();
  vtkIdType Chosen(std::size_t i) const;
  bool TrySwitch(std::size_t i);
  bool CanSplit(std::size_t i) const;
  bool SwitchOrSplit(std::size_t i, SplitCause cause);
  bool SeparateRuns();
  std::size_t FirstRunStart() const;
  bool ReconsiderBlamed(const std::vector<vtkIdType>& blamed);
  void TakeBack(std::size_t checkpoint, std::size_t insertedBefore);

  // Editing: Apply makes the edit the decisions describe and checks it.
  std::vector<vtkIdType> Apply(std::vector<vtkIdType>& blamed, CutCounters& counters);
  bool ChooseMoveTargets(Attempt& attempt);
  void RememberReferenceNormals(Attempt& attempt) const;
  void InsertSplitPoints(Attempt& attempt, CutCounters& counters);
  void RetriangulateCrossedTriangles(const Attempt& attempt);
  void Retriangulate(int t, const CutEdge& entry, vtkIdType onEntry, const CutEdge& exit, vtkIdType onExit);
  void MoveChosenVertices(Attempt& attempt, CutCounters& counters);
  bool TraceContour(Attempt& attempt) const;

  // Checking: each returns false when the cut fails (with or without
  // moves to blame).
  bool CheckSimplePath(Attempt& attempt, std::vector<vtkIdType>& blamed);
  bool RepairFlatTriangles(const Attempt& attempt, std::vector<vtkIdType>& blamed, CutCounters& counters);
  bool FlipFlatTriangle(int t, const Attempt& attempt);
  bool CheckFolds(const Attempt& attempt, std::vector<vtkIdType>& blamed);
  bool CheckContourSides(const Attempt& attempt, std::vector<vtkIdType>& blamed);
  void BlameMovedOf(const Attempt& attempt, const Triangle& triangle, std::vector<vtkIdType>& blamed) const;

  SurfacePatch& Patch;
  const ExactPlane& Plane;
  vtkIdType PlanePoint;
  const std::vector<char>& FrontOfOriginal;
  std::vector<InsertedPoint>& Inserted;
  bool LargerPatchNeeded = false;

  // Per cut edge of the section.
  std::vector<CutEdge> Edges;
  std::vector<int> Triangles; // Triangles[i] holds Edges[i] and Edges[i + 1]
  std::vector<double> T;      // where the plane meets it, from its Behind end
  std::vector<Decision> Decisions;
  std::vector<char> Switched; // its other end was tried already
  std::vector<SplitCause> Causes;
  SplitCause BlameCause = SplitCause::Other; // of the last failed check
};

} // namespace vi

#endif
