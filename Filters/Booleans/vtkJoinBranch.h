/**
 * @class   vtkJoinBranch
 * @brief   the union of a vessel surface and a side branch, local and exact
 *
 * vtkJoinBranch is section 7.1 of the paper. Port 0 takes the main
 * surface, port 1 the branch: typically a tube whose end inside the main
 * vessel is closed (a planar triangulation), its other end open outside
 * it, or any surface that crosses the main one. Both may be open or
 * closed (a capped model keeps its caps and their `ModelFaceID`); each is
 * turned outward first if it faces inward. The output is their union.
 *
 * Only the main surface's triangles near the branch are touched: those
 * whose bounding boxes meet the branch's, two rings more, and any holes
 * they enclose form a patch that is cut out, united with the branch by an
 * exact boolean and stitched back, so that every other vertex keeps its
 * coordinates bit for bit and the cost hardly grows with the main
 * surface. Both inputs' openings are kept bit for bit. BooleanMethod
 * chooses the boolean: Corefinement (CGAL Polygon Mesh Processing, in
 * exact arithmetic; the default, 5-7 times faster) or Nef (CGAL
 * Nef_polyhedron_3 on the patch closed into a thin solid), which give the
 * same union.
 *
 * Where the two surfaces meet only degenerately (a vertex on the other
 * surface, coplanar triangles, tangent contact) the branch's vertices near
 * the main surface (not those of its openings) are moved by a
 * pseudo-random thousandth of its edge, more at each of three tries
 * (GetNumberOfPerturbations), and the union is tried again.
 *
 * The junction's new triangles (and their neighbours) are improved by
 * edge collapse with Garland-Heckbert quadrics and remeshing of each side
 * with the crease held (JunctionCleanup, on by default: minimum angle 16-26
 * degrees on the tests' junctions, from as little as 0.01), and optionally
 * smoothed (JunctionSmoothing); they get
 * `InterventionRegion` 4, while the branch's other cells keep the value
 * they had (0 without one). Point and cell data of both inputs pass
 * through (an array on one input only is 0 on the other's elements, except
 * ModelFaceID, which takes the main wall's label on the branch);
 * vtkOriginalPointIds below the main surface's point count are main
 * points, above it branch points (id minus that count), -1 new points.
 *
 * Bad input (no branch, an empty input, non-manifold surfaces where they
 * meet, a branch that does not cross the main surface or whose open end
 * lies inside it) gets one error sentence and an empty output.
 */
#ifndef vtkJoinBranch_h
#define vtkJoinBranch_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkJoinBranch : public vtkVesselEditAlgorithm
{
public:
  static vtkJoinBranch* New();
  vtkTypeMacro(vtkJoinBranch, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The branch surface on port 1.
   */
  void SetBranchConnection(vtkAlgorithmOutput* output);
  void SetBranchData(vtkPolyData* branch);

  enum BooleanMethods
  {
    NEF = 0,
    COREFINEMENT = 1
  };

  ///@{
  /**
   * The exact boolean on the patch (default COREFINEMENT).
   */
  vtkSetClampMacro(BooleanMethod, int, NEF, COREFINEMENT);
  vtkGetMacro(BooleanMethod, int);
  void SetBooleanMethodToNef() { this->SetBooleanMethod(NEF); }
  void SetBooleanMethodToCorefinement() { this->SetBooleanMethod(COREFINEMENT); }
  const char* GetBooleanMethodAsString();
  ///@}

  ///@{
  /**
   * Edge collapse and remeshing of the junction's slivers (default on).
   */
  vtkSetMacro(JunctionCleanup, bool);
  vtkGetMacro(JunctionCleanup, bool);
  vtkBooleanMacro(JunctionCleanup, bool);
  ///@}

  ///@{
  /**
   * Angle- and area-based smoothing of the junction after the cleanup
   * (default off: the collapse alone meets the quality the tests ask for,
   * and smoothing moves the junction's vertices off the exact
   * intersection).
   */
  vtkSetMacro(JunctionSmoothing, bool);
  vtkGetMacro(JunctionSmoothing, bool);
  vtkBooleanMacro(JunctionSmoothing, bool);
  ///@}

  ///@{
  /**
   * Rings of main triangles added around those the branch can touch, room
   * for the cleanup (default 2, at least 0).
   */
  vtkSetClampMacro(PatchRings, int, 0, 100);
  vtkGetMacro(PatchRings, int);
  ///@}

  ///@{
  /**
   * After an update: the main triangles cut out and united, the triangles
   * marked as junction, and how many times the branch was perturbed.
   */
  vtkGetMacro(NumberOfPatchTriangles, vtkIdType);
  vtkGetMacro(NumberOfJunctionTriangles, vtkIdType);
  vtkGetMacro(NumberOfPerturbations, int);
  ///@}

protected:
  vtkJoinBranch();
  ~vtkJoinBranch() override = default;

  void ClearResults() override;
  void EditSurface(vtkPolyData* triangles, vtkPolyData* branch, vtkInformationVector* outputVector) override;

  int BooleanMethod = COREFINEMENT;
  bool JunctionCleanup = true;
  bool JunctionSmoothing = false;
  int PatchRings = 2;
  vtkIdType NumberOfPatchTriangles = 0;
  vtkIdType NumberOfJunctionTriangles = 0;
  int NumberOfPerturbations = 0;

private:
  vtkJoinBranch(const vtkJoinBranch&) = delete;
  void operator=(const vtkJoinBranch&) = delete;
};

#endif
