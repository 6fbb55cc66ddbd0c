/**
 * @class   vtkVesselCenterline
 * @brief   multi-branch centerlines of a vessel surface
 *
 * vtkVesselCenterline computes one centerline path from the inlet to every
 * outlet of a vessel surface (section 3 of the paper, with minimal paths in
 * place of its slabs, which measured worse): on a voxel grid of the model,
 * the distance to the wall (Euclidean distance transform) and a
 * fast-marching front from the inlet moving at the squared wall distance;
 * the minimal path from each outlet back to the inlet, centred in its
 * cross-sections, smoothed with a cubic B-spline and resampled at the voxel
 * size. The grid is counted in voxels from the bounding box, so the same
 * surface in other units gives the same centerline, scaled.
 *
 * The input is a triangle surface open at its inlet and outlets, capped, or
 * both (a part of a capped vessel cut by a plane): caps are recognized by a
 * `ModelFaceID` cell array (the wall being the face with the most cells) or
 * as flat regions bounded all around by a convex crease. The output follows VMTK's
 * convention, so that VMTK tools and ours exchange centerlines: one polyline
 * per inlet-to-outlet path, point data `MaximumInscribedSphereRadius` (the
 * distance to the wall) and `Abscissa`, cell data `CenterlineIds`; each path
 * starts exactly at the centroid of the inlet and ends exactly at that of
 * its outlet.
 *
 * Bad input gets one error and an empty output: no opening and no caps,
 * several disconnected parts, a single opening, an InletPoint far from every
 * opening, an outlet that the front from the inlet does not reach.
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

  /**
   * An InletPoint on the current input, for user interfaces (ParaView
   * starts its point handle there): the centroid of the opening of largest
   * area, the inlet taken without UseInletPoint. Worked out by
   * UpdateInformation() on an input that has its data, while InletPoint is
   * still 0, 0, 0; 0, 0, 0 until then.
   */
  vtkGetVector3Macro(DefaultInletPoint, double);
  ///@}

  ///@{
  /**
   * Edge length of the voxels in input units, used as given. Default 0:
   * the mean edge length of the surface, or less where the smallest
   * opening would be fewer than 2.5 voxels across, halved until every
   * outlet is reached, down to a quarter of the mean edge or the size at
   * which the lumen takes 3e7 voxels (0.75 GB and about a minute).
   */
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  /**
   * The voxel size the last update used (with VoxelSize 0, the last of
   * its refinements).
   */
  vtkGetMacro(VoxelSizeUsed, double);

protected:
  vtkVesselCenterline();
  ~vtkVesselCenterline() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double InletPoint[3] = { 0.0, 0.0, 0.0 };
  bool UseInletPoint = false;
  double DefaultInletPoint[3] = { 0.0, 0.0, 0.0 };
  vtkMTimeType DefaultsInputTime = 0;
  double VoxelSize = 0.0;
  double VoxelSizeUsed = 0.0;

private:
  vtkVesselCenterline(const vtkVesselCenterline&) = delete;
  void operator=(const vtkVesselCenterline&) = delete;
};

#endif
