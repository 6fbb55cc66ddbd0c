/**
 * @class   vtkBisectBifurcation
 * @brief   stitch a bifurcated device between a parent's and two children's open contours
 *
 * vtkBisectBifurcation is the bisecting algorithm of section 6.1 of the
 * paper: the surface has three open contours marked by the point array
 * `CutContour` (the parent's and the two children's, as vtkSplitByPlane and
 * vtkMorphTransition leave them). From the parent's contour (Pi1) the
 * device's rings are the union of two overlapping circles, one per limb,
 * their centres drawn apart as they near the septum (Pi3); two reference
 * vertices where the circles cross split every ring into halves stitched
 * independently. At Pi3 the bisecting line (the septum) divides the ring in
 * two, and from there two tubes follow the limbs to the children's contours
 * (Pi4), placed and stitched as vtkBridgeTube's rings. The device shares the
 * contours' vertices, so the result is watertight there; its cells get
 * `InterventionRegion` 2.
 *
 * Port 1 (optional) takes the device centerline, a Y: three polylines (the
 * parent's axis from the parent's contour to a branch point, and each
 * limb's axis from that point to a child's contour) or two (each from the
 * parent's contour to a child's). Without it, a Y of straight lines: along
 * the parent's normal to a branch point at BisectionPosition, then to each
 * child's centre. The parent is the contour both paths start at (without a
 * centerline, the largest); limb 1 is the child the first limb axis ends
 * at (without a centerline, the first child contour found).
 *
 * Limbs that leave at a wide angle (the children's contours facing more
 * than 75 degrees apart) are the side-branch case of section 7, for
 * vtkJoinBranch.
 */
#ifndef vtkBisectBifurcation_h
#define vtkBisectBifurcation_h

#include "VirtualInterventionFiltersModule.h"

#include "vtkVesselEditAlgorithm.h"

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkBisectBifurcation : public vtkVesselEditAlgorithm
{
public:
  static vtkBisectBifurcation* New();
  vtkTypeMacro(vtkBisectBifurcation, vtkVesselEditAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Where the septum (Pi3) is, as a fraction of the way along the device
   * centerline from the parent's contour to the children's (default 0.5;
   * between 0 and 1, exclusive).
   */
  vtkSetMacro(BisectionPosition, double);
  vtkGetMacro(BisectionPosition, double);
  ///@}

  ///@{
  /**
   * The body's radius at the parent's contour and each limb's (default 0:
   * the contour's mean distance from its centroid).
   */
  vtkSetMacro(MainRadius, double);
  vtkGetMacro(MainRadius, double);
  vtkSetMacro(LimbRadius1, double);
  vtkGetMacro(LimbRadius1, double);
  vtkSetMacro(LimbRadius2, double);
  vtkGetMacro(LimbRadius2, double);
  ///@}

protected:
  vtkBisectBifurcation();
  ~vtkBisectBifurcation() override = default;

  void EditSurface(vtkPolyData* triangles, vtkPolyData* line, vtkInformationVector* outputVector) override;

  double BisectionPosition = 0.5;
  double MainRadius = 0.0;
  double LimbRadius1 = 0.0;
  double LimbRadius2 = 0.0;

private:
  vtkBisectBifurcation(const vtkBisectBifurcation&) = delete;
  void operator=(const vtkBisectBifurcation&) = delete;
};

#endif
