/**
 * @class   vtkBridgeTube
 * @brief   stitch a tube between the two open contours of a surface
 *
 * vtkBridgeTube is section 5.3 of the paper: the surface has two open
 * contours marked by the point array `CutContour` (as vtkSplitByPlane and
 * vtkMorphTransition leave them). Their vertices are spaced evenly, rings of
 * vertices are laid along the bridge's axis with radius and vertex count
 * varying linearly from one contour to the other, each ring's reference
 * vertex carried from the last by the paper's formula so that the tube
 * does not twist, and neighbouring rings are stitched by angular distance.
 * Ring spacing follows the contours' edge length (wider in bends), so that
 * the triangles are close to equilateral. The tube shares the contours'
 * vertices, so the result is watertight there.
 *
 * Port 1 (optional) takes the bridge's axis as a polyline, for example the
 * centerline of the removed segment; without it the axis is straight. The
 * axis is bent at its ends onto the contours' centres, square to their
 * planes. Tube cells get `InterventionRegion` 2.
 */
#ifndef vtkBridgeTube_h
#define vtkBridgeTube_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkBridgeTube : public vtkVesselEditAlgorithm
{
public:
  static vtkBridgeTube* New();
  vtkTypeMacro(vtkBridgeTube, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Radii at the contour where the axis starts and where it ends (default
   * 0: each contour's mean distance from its centroid).
   */
  vtkSetMacro(FirstRadius, double);
  vtkGetMacro(FirstRadius, double);
  vtkSetMacro(SecondRadius, double);
  vtkGetMacro(SecondRadius, double);
  ///@}

  /**
   * An optional axis (polyline) on port 1.
   */
  void SetAxisConnection(vtkAlgorithmOutput* output);
  void SetAxisData(vtkPolyData* axis);

protected:
  vtkBridgeTube();
  ~vtkBridgeTube() override = default;

  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;

  double FirstRadius = 0.0;
  double SecondRadius = 0.0;

private:
  vtkBridgeTube(const vtkBridgeTube&) = delete;
  void operator=(const vtkBridgeTube&) = delete;
};

#endif
