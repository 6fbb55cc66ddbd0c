/**
 * @class   vtkVesselCenterline
 * @brief   multi-branch centerlines of a vessel surface
 *
 * vtkVesselCenterline computes one centerline path from the inlet to every
 * outlet of a vessel surface, as in section 3 of the paper: on a voxel grid
 * of the model, the distance to the wall (Euclidean distance transform) and
 * the distance to the inlet (fast marching); slabs of equal inlet distance
 * cut the lumen into regions, the regions linked by adjacency form a tree
 * with the model's branching, and the node paths are smoothed with cubic
 * B-splines and resampled at the voxel size.
 *
 * The input is a triangle surface open at its inlet and outlets, or capped:
 * caps are recognized by a `ModelFaceID` cell array (the wall being the face
 * with the most cells) or as planar regions. The output follows VMTK's
 * convention, so that VMTK tools and ours exchange centerlines: one polyline
 * per inlet-to-outlet path, point data `MaximumInscribedSphereRadius` (the
 * distance to the wall) and `Abscissa`, cell data `CenterlineIds`; each path
 * starts exactly at the centroid of the inlet and ends exactly at that of
 * its outlet.
 *
 * Bad input gets one error and an empty output: no opening and no caps,
 * several disconnected parts, a single opening, an InletPoint far from every
 * opening.
 */
#ifndef vtkVesselCenterline_h
#define vtkVesselCenterline_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkVesselCenterline : public vtkPolyDataAlgorithm
{
public:
  static vtkVesselCenterline* New();
  vtkTypeMacro(vtkVesselCenterline, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A point at the inlet; the opening nearest to it is the inlet (it must
   * lie within two opening radii of its centroid). Used only when
   * UseInletPoint is on (default off: the opening of largest area).
   */
  vtkSetVector3Macro(InletPoint, double);
  vtkGetVector3Macro(InletPoint, double);
  vtkSetMacro(UseInletPoint, bool);
  vtkGetMacro(UseInletPoint, bool);
  vtkBooleanMacro(UseInletPoint, bool);
  ///@}

  ///@{
  /**
   * Edge length of the voxels in input units (default 0: the mean edge
   * length of the surface).
   */
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  /**
   * The voxel size the last update used.
   */
  vtkGetMacro(VoxelSizeUsed, double);

protected:
  vtkVesselCenterline();
  ~vtkVesselCenterline() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double InletPoint[3] = { 0.0, 0.0, 0.0 };
  bool UseInletPoint = false;
  double VoxelSize = 0.0;
  double VoxelSizeUsed = 0.0;

private:
  vtkVesselCenterline(const vtkVesselCenterline&) = delete;
  void operator=(const vtkVesselCenterline&) = delete;
};

#endif
