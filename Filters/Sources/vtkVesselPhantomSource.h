/**
 * @class   vtkVesselPhantomSource
 * @brief   synthetic vessel surfaces triangulated the way a segmentation is
 *
 * vtkVesselPhantomSource voxelizes a union of spheres swept along centerline
 * curves with a radius profile, extracts the wall with flying edges, smooths
 * it lightly and cuts the ends open flat, perpendicular to the centerline.
 * The result has the irregular triangles and slivers of a real segmentation,
 * with a known centerline to test against.
 *
 * Output 0 is the open triangle surface (outward normals). Output 1 is the
 * exact centerline: one polyline per inlet-to-outlet path with point data
 * `MaximumInscribedSphereRadius` and `Abscissa` and cell data
 * `CenterlineIds`, its endpoints at the centroids of the openings. Both carry
 * field-data landmarks, each a one-tuple, three-component array named after
 * the device parameter it is meant for: `ProximalPoint`, `DistalPoint` (or
 * `DistalPoint1`, `DistalPoint2`), `SideBranchPoint`, `LesionPoint`,
 * `BifurcationPoint`, as the model has them.
 *
 * Models (in mm, times UnitScale):
 * - Tube: a gently curved 4 mm radius vessel, 105 mm long.
 * - ThoracicAneurysm: aortic arch and descending aorta (12 mm) with a
 *   fusiform aneurysm (22 mm).
 * - Coarctation: aorta (10 mm) narrowed to 40 % of its diameter at the isthmus.
 * - AbdominalAneurysm: infrarenal aneurysm (24 mm) just above an iliac
 *   bifurcation of small angle.
 * - CoronaryStenosis: a 3 mm (diameter) coronary artery with a 70 % stenosis
 *   just proximal to a side branch leaving at about 60 degrees.
 * - CoronaryTree: a left coronary tree, a 4.5 mm left main dividing into two
 *   main branches with four side branches whose outlets go down to 0.4 mm
 *   across, and a 60 % stenosis in the proximal LAD.
 *
 * VoxelSize sets the density (0: a model-specific default of about a tenth
 * of the radius, fine enough for the smallest opening; halve it for four
 * times as many triangles). Seed 0 gives the nominal shape, any other value a
 * reproducible perturbation of the curves and radii.
 *
 * Triangulation chooses how the same vessel is meshed. Segmentation (the
 * default) is the above. Lofted is what SimVascular, CRIMSON and NURBS tools
 * make: rings of vertices square to each branch's centerline, about one
 * VoxelSize apart around (at least 12 per ring), LoftAspect (default 3) times
 * that apart along the axis, so that the long edges run along the vessel;
 * rings follow the centerline's parallel-transport frame and sample the
 * same swept spheres, so the wall, the openings (flat, square to the
 * centerline, at the same places), the landmarks and the centerline output
 * are the Segmentation's. A branched model lofts every branch as its own
 * closed tube, unites the tubes with CGAL's corefinement (each child starts
 * inside its parent), remeshes the irregular seam triangles near each
 * junction and takes the caps off at the openings; elsewhere the rings are
 * untouched.
 *
 * Capped (default off) closes each opening with a flat cap, for either
 * triangulation: a fan of triangles around the opening's centroid, or, where
 * a segmentation's rim folds back so that no fan fits, an ear clipping of
 * the rim. The result is watertight, with the open surface's points and
 * triangles, bit for bit, first (then the fans' centres and the caps), and
 * cell data `ModelFaceID` (SimVascular's labels): 1 on the wall, 2 on the
 * inlet's cap, 3.. on the outlets' caps in the model's order.
 */
#ifndef vtkVesselPhantomSource_h
#define vtkVesselPhantomSource_h

#include "VirtualInterventionFiltersModule.h"

#include <vtkPolyDataAlgorithm.h>

class VIRTUALINTERVENTIONFILTERS_EXPORT vtkVesselPhantomSource : public vtkPolyDataAlgorithm
{
public:
  static vtkVesselPhantomSource* New();
  vtkTypeMacro(vtkVesselPhantomSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Models
  {
    TUBE = 0,
    THORACIC_ANEURYSM,
    COARCTATION,
    ABDOMINAL_ANEURYSM,
    CORONARY_STENOSIS,
    CORONARY_TREE
  };

  ///@{
  /**
   * The vessel to generate (default Tube).
   */
  vtkSetClampMacro(Model, int, TUBE, CORONARY_TREE);
  vtkGetMacro(Model, int);
  void SetModelToTube() { this->SetModel(TUBE); }
  void SetModelToThoracicAneurysm() { this->SetModel(THORACIC_ANEURYSM); }
  void SetModelToCoarctation() { this->SetModel(COARCTATION); }
  void SetModelToAbdominalAneurysm() { this->SetModel(ABDOMINAL_ANEURYSM); }
  void SetModelToCoronaryStenosis() { this->SetModel(CORONARY_STENOSIS); }
  void SetModelToCoronaryTree() { this->SetModel(CORONARY_TREE); }
  const char* GetModelAsString();
  ///@}

  ///@{
  /**
   * Edge length of the voxels, in output units (default 0: about a tenth of
   * the model's radius). At most half the vessel radius.
   */
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /**
   * 0 (default): the nominal shape; otherwise a reproducible perturbation.
   */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Length of one millimetre in output units (default 1; 0.1 for cm,
   * 0.001 for m). Must be positive.
   */
  vtkSetMacro(UnitScale, double);
  vtkGetMacro(UnitScale, double);
  ///@}

  enum Triangulations
  {
    SEGMENTATION = 0,
    LOFTED
  };

  ///@{
  /**
   * How the surface is triangulated (default Segmentation): as a
   * segmentation gives it, or lofted in rings along each branch.
   */
  vtkSetClampMacro(Triangulation, int, SEGMENTATION, LOFTED);
  vtkGetMacro(Triangulation, int);
  void SetTriangulationToSegmentation() { this->SetTriangulation(SEGMENTATION); }
  void SetTriangulationToLofted() { this->SetTriangulation(LOFTED); }
  const char* GetTriangulationAsString();
  ///@}

  ///@{
  /**
   * Lofted only: the rings' spacing along the axis over the vertices'
   * spacing around them (default 3). Must be positive.
   */
  vtkSetMacro(LoftAspect, double);
  vtkGetMacro(LoftAspect, double);
  ///@}

  ///@{
  /**
   * Close the openings with flat caps and label the cells `ModelFaceID`
   * (default off: open at the openings).
   */
  vtkSetMacro(Capped, bool);
  vtkGetMacro(Capped, bool);
  vtkBooleanMacro(Capped, bool);
  ///@}

  /**
   * The voxel size that the last update used.
   */
  vtkGetMacro(VoxelSizeUsed, double);

protected:
  vtkVesselPhantomSource();
  ~vtkVesselPhantomSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Model = TUBE;
  double VoxelSize = 0.0;
  int Seed = 0;
  double UnitScale = 1.0;
  int Triangulation = SEGMENTATION;
  double LoftAspect = 3.0;
  bool Capped = false;
  double VoxelSizeUsed = 0.0;

private:
  vtkVesselPhantomSource(const vtkVesselPhantomSource&) = delete;
  void operator=(const vtkVesselPhantomSource&) = delete;
};

#endif
