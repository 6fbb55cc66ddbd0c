/**
 * @class   vtkSurfaceIntegrity
 * @brief   measures whether a triangle surface is fit for volume meshing
 *
 * vtkSurfaceIntegrity passes its input through unchanged and adds field data,
 * each a one-tuple array: `NumberOfBoundaryLoops`, `NumberOfNonManifoldEdges`
 * (edges of more than two triangles), `NumberOfSelfIntersections`
 * (intersecting triangle pairs, by CGAL's exact predicates; neighbours count
 * only where they meet beyond their shared vertices), `NumberOfDegenerateTriangles`
 * (repeated or exactly collinear vertices), `MinimumAngle` (degrees),
 * `IsConsistentlyOriented` (1 when every edge shared by two triangles is used
 * in opposite directions), and `NumberOfConnectedComponents`. The same values
 * can be read with the getters after an update.
 *
 * Non-triangle polygons are measured after triangulation, with a warning.
 * Empty input, input without polygons and NaN coordinates give an error and
 * an empty output.
 */
#ifndef vtkSurfaceIntegrity_h
#define vtkSurfaceIntegrity_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkSurfaceIntegrity : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfaceIntegrity* New();
  vtkTypeMacro(vtkSurfaceIntegrity, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Results of the last update.
   */
  vtkGetMacro(NumberOfBoundaryLoops, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  vtkGetMacro(NumberOfSelfIntersections, vtkIdType);
  vtkGetMacro(NumberOfDegenerateTriangles, vtkIdType);
  vtkGetMacro(NumberOfConnectedComponents, vtkIdType);
  vtkGetMacro(MinimumAngle, double);
  vtkGetMacro(IsConsistentlyOriented, bool);
  ///@}

  /**
   * True when the surface is one consistently oriented 2-manifold without
   * self-intersections or degenerate triangles (open boundaries allowed).
   */
  bool IsClean() const;

protected:
  vtkSurfaceIntegrity() = default;
  ~vtkSurfaceIntegrity() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType NumberOfBoundaryLoops = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType NumberOfSelfIntersections = 0;
  vtkIdType NumberOfDegenerateTriangles = 0;
  vtkIdType NumberOfConnectedComponents = 0;
  double MinimumAngle = 0.0;
  bool IsConsistentlyOriented = false;

private:
  vtkSurfaceIntegrity(const vtkSurfaceIntegrity&) = delete;
  void operator=(const vtkSurfaceIntegrity&) = delete;
};

#endif
