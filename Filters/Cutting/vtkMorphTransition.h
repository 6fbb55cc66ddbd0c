/**
 * @class   vtkMorphTransition
 * @brief   make a cut contour circular and blend it back into the vessel
 *
 * vtkMorphTransition is section 5.2 of the paper on one part of a split
 * vessel (an output of vtkSplitByPlane): the contour marked by the point
 * array `CutContour` (or, among several, the one nearest to ContourPoint) is
 * moved onto a circle (centre c1 the contour's
 * centroid, radius the mean distance to c1, or `Radius`), and every vertex
 * between the cut plane and a second plane, `TransitionLength` along the
 * centerline, is blended from that circle back to its own position with the
 * paper's formula, the weight growing linearly from 0 on the cut plane to 1
 * on the second plane. The second plane has the least section area near
 * there (vtkSplitByPlane's optimizer). Vertices on and beyond it do not move.
 *
 * Port 1 takes a centerline; without one, vtkVesselCenterline computes it.
 * The output is the part with the cell array `InterventionRegion` (1 on
 * triangles of the transition, 0 elsewhere), the input's data, and
 * vtkOriginalPointIds / vtkOriginalCellIds.
 */
#ifndef vtkMorphTransition_h
#define vtkMorphTransition_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkMorphTransition : public vtkVesselEditAlgorithm
{
public:
  static vtkMorphTransition* New();
  vtkTypeMacro(vtkMorphTransition, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Length of the transition along the centerline (default 0: one vessel
   * diameter, twice the contour's radius).
   */
  vtkSetMacro(TransitionLength, double);
  vtkGetMacro(TransitionLength, double);
  ///@}

  ///@{
  /**
   * Radius of the circle (default 0: the contour's mean distance from its
   * centroid).
   */
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * When the part has several cut contours, the one nearest to ContourPoint
   * is morphed (UseContourPoint on; default off: a part must have one).
   */
  vtkSetVector3Macro(ContourPoint, double);
  vtkGetVector3Macro(ContourPoint, double);
  vtkSetMacro(UseContourPoint, bool);
  vtkGetMacro(UseContourPoint, bool);
  vtkBooleanMacro(UseContourPoint, bool);
  ///@}

  /**
   * A ContourPoint on the current input, for user interfaces (ParaView
   * starts its point handle there): the centroid of the input's first cut
   * contour. Worked out by UpdateInformation() on an input that has its
   * data, while ContourPoint is still 0, 0, 0; 0, 0, 0 until then.
   */
  vtkGetVector3Macro(DefaultContourPoint, double);


protected:
  vtkMorphTransition();
  ~vtkMorphTransition() override;

  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;
  bool UpdateDefaults(vtkPolyData* surface, vtkPolyData* line) override;

  double TransitionLength = 0.0;
  double Radius = 0.0;
  double ContourPoint[3] = { 0.0, 0.0, 0.0 };
  bool UseContourPoint = false;
  double DefaultContourPoint[3] = { 0.0, 0.0, 0.0 };

private:
  // The centerline computed for the input, when none is connected, kept
  // for the next update of the same input.
  class vtkInternals;
  vtkInternals* Internals;

  vtkMorphTransition(const vtkMorphTransition&) = delete;
  void operator=(const vtkMorphTransition&) = delete;
};

#endif
